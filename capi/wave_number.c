/*
 * wave_number.c -- WaveNumber() of MoorDyn's Waves.h, the one export of
 * libmoordyn.so.2 written in plain C (it needs no model, so it never starts
 * the embedded Python).  #included at the end of the C source that
 * pymoorfem.abi.capi_build generates.
 *
 * It solves the linear dispersion relation of gravity waves
 *
 *     Omega^2 = g k tanh(k h)
 *
 * for the wave number k [rad/m], given the angular frequency Omega [rad/s],
 * the gravity g [m/s^2] and the water depth h [m], by Newton's method from the
 * deep-water value Omega^2/g (or the shallow-water value Omega/sqrt(g h) when
 * that is the better start).  k has the sign of Omega, as in MoorDyn (which
 * inherited FAST's WaveNumber); Omega = 0 or a non-positive g give 0, and a
 * non-positive or infinite depth is deep water.
 */
#include <math.h>

#include "Waves.h"

double DECLDIR WaveNumber(double Omega, double g, double h)
{
    double w = fabs(Omega), w2 = w * w, k, th, f, df, dk;
    int it;
    if (w == 0.0 || !(g > 0.0))
        return 0.0;
    if (!(h > 0.0) || isinf(h))
        return Omega < 0.0 ? -w2 / g : w2 / g;       /* deep water */
    k = w2 / g;
    if (k * h < 1.0)
        k = w / sqrt(g * h);                         /* shallow-water start */
    for (it = 0; it < 200; ++it) {
        th = tanh(k * h);
        f = g * k * th - w2;
        df = g * th + g * k * h * (1.0 - th * th);
        dk = f / df;
        k -= dk;
        if (k <= 0.0)
            k = 0.5 * (k + dk);
        if (fabs(dk) <= 1e-15 * k)
            break;
    }
    return Omega < 0.0 ? -k : k;
}
