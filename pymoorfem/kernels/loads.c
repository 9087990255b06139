/* External and inertial loads at a quadrature point (see loads.h). */
#include <math.h>

#include "loads.h"

/* ρ₀A ü plus the added mass m_n (I − t⊗t) + m_t t⊗t acting on the acceleration ``aq`` [m/s²] */
ALWAYS_INLINE PointLoad inertia(Vec3 aq, Vec3 t, double jn, double m, double m_n, double m_t, double dm, Coefficients c)
{
    PointLoad r;
    double ta = dot3(t, aq);
    double dmt = m_t - m_n;
    r.f_phi = axpy3(dm * (m + m_n), aq, scale3(dm * dmt * ta, t));
    Mat3 tt = outer3(t, t);
    r.G_pp = mscale3(c.cM * dm, madd3(dmt, tt, identity3(m + m_n)));
    if (dmt == 0.0 || c.cK == 0.0) {
        r.G_px = ZERO9;
        return r;
    }
    /* ∂/∂t of (t·a) t, projected by (I − t⊗t)/|j|: t_c a_d + (t·a) δ_cd − 2 (t·a) t_c t_d */
    Mat3 S = madd3(-2.0 * ta, tt, madd3(1.0, outer3(t, aq), identity3(ta)));
    r.G_px = mscale3(c.cK * dm * dmt / jn, S);
    return r;
}

/* Eq. 21: f_z = k δ − c ż s(δ) for the penetration δ = z_bed − z, rounded off over ``smoothing`` δ_s so
 * that Newton does not cycle between contact states: the damping is phased in by the C¹ step
 * s(δ) = 3u² − 2u³, u = min(δ/δ_s, 1), and the spring is the C¹ blend k (δ + δ_s/2)²/(2δ_s) for
 * |δ| < δ_s/2 (exactly k δ deeper than δ_s/2). */
ALWAYS_INLINE SeabedNormal seabed_normal(double z, double vz, double z_bed, double k, double c, double smoothing)
{
    SeabedNormal r = {0.0, 0.0, 0.0};
    double pen = z_bed - z;
    double h = 0.5 * smoothing;
    if (pen <= -h || (smoothing == 0.0 && pen <= 0.0))
        return r;
    double fk, dk, s, ds;
    if (pen < h) {
        double d = pen + h;
        fk = k * d * d / (2.0 * smoothing);
        dk = k * d / smoothing;
    } else {
        fk = k * pen;
        dk = k;
    }
    if (pen <= 0.0) {
        s = 0.0;
        ds = 0.0;
    } else if (smoothing > 0.0 && pen < smoothing) {
        double u = pen / smoothing;
        s = u * u * (3.0 - 2.0 * u);
        ds = 6.0 * u * (1.0 - u) / smoothing;
    } else {
        s = 1.0;
        ds = 0.0;
    }
    r.force = fk - c * vz * s;
    r.d_penetration = dk - c * vz * ds;
    r.d_velocity = -c * s;
    return r;
}

/* MoorDyn's seabed friction (saturated damping) per unit reference length, horizontal:
 * f = −F v_h/|v_h| with F = a |v_h| while a |v_h| ≤ s μ |f_z|, else F = μ |f_z| (MoorDyn's
 * StatDynFricScale s: the static limit s μ |f_z| held by the damping, the kinetic one beyond; s = 1 is
 * F = min(a |v_h|, μ |f_z|)), v_h = (u̇_x, u̇_y, 0), f_z the seabed normal force [N/m]; ``a`` =
 * μ·FricDamp / (MoorDyn's node length) [N·s/m²]. The switch is rounded off (C¹) over ±FRICTION_BLEND
 * (of μ |f_z|) about s (over ±s/2 when s is below 2 FRICTION_BLEND). Returns f_φ and G_φφ. */
static void friction_profile(double ratio, double scale, double *h, double *dh)
{
    double w = scale < 2.0 * FRICTION_BLEND ? 0.5 * scale : FRICTION_BLEND;
    if (ratio >= scale + w) {
        *h = 1.0;
        *dh = 0.0;
    } else if (scale == 1.0) {  /* the quadratic blend of min(r, 1) */
        double e = ratio - (1.0 - w);
        *h = ratio - e * e / (4.0 * w);
        *dh = 1.0 - e / (2.0 * w);
    } else {  /* the cubic Hermite from (s − w, s − w, slope 1) to (s + w, 1, slope 0) */
        double L = 2.0 * w, u = (ratio - (scale - w)) / L, y0 = scale - w;
        *h = (2 * u * u * u - 3 * u * u + 1) * y0 + (u * u * u - 2 * u * u + u) * L + (-2 * u * u * u + 3 * u * u);
        *dh = ((6 * u * u - 6 * u) * y0 + (3 * u * u - 4 * u + 1) * L + (-6 * u * u + 6 * u)) / L;
    }
}

ALWAYS_INLINE PointLoad seabed_friction(Vec3 vq, SeabedNormal fz, double mu, double a, double scale, double dm,
                                        Coefficients c)
{
    PointLoad r = {ZERO3, ZERO9, ZERO9};
    double fmax = mu * fabs(fz.force);
    if (fmax <= 0.0 || a <= 0.0)
        return r;
    double sgn = fz.force > 0.0 ? 1.0 : -1.0;
    double sh = sqrt(vq.c[0] * vq.c[0] + vq.c[1] * vq.c[1]);
    double ratio = a * sh / fmax;
    double lo = scale - (scale < 2.0 * FRICTION_BLEND ? 0.5 * scale : FRICTION_BLEND);
    if (ratio <= lo) {  /* linear damping: f = −a v_h, smooth through v_h = 0 */
        r.f_phi = vec3(dm * a * vq.c[0], dm * a * vq.c[1], 0.0);
        r.G_pp.m[0] = r.G_pp.m[4] = c.cC * dm * a;
        return r;
    }
    double h, dh;
    friction_profile(ratio, scale, &h, &dh);
    double F = fmax * h;
    double dF_ds = a * dh;              /* ∂F/∂|v_h| */
    double dF_dfmax = h - ratio * dh;   /* ∂F/∂F_max */
    double ex = vq.c[0] / sh, ey = vq.c[1] / sh;
    r.f_phi = vec3(dm * F * ex, dm * F * ey, 0.0);  /* −(−F ê) per reference length: residual sign */
    /* ∂(F ê)/∂v_h = F'(s) ê êᵀ + (F/s)(I − ê êᵀ);  through F_max = μ|f_z|: ∂/∂z and ∂/∂ż of f_z */
    double Fs = F / sh;
    double gxx = dF_ds * ex * ex + Fs * (1.0 - ex * ex);
    double gxy = dF_ds * ex * ey - Fs * ex * ey;
    double gyy = dF_ds * ey * ey + Fs * (1.0 - ey * ey);
    double cz = dF_dfmax * mu * sgn;
    double dfz = c.cK * -fz.d_penetration + c.cC * fz.d_velocity;   /* ∂f_z/∂z = −∂f_z/∂δ */
    r.G_pp.m[0] = c.cC * dm * gxx;
    r.G_pp.m[1] = c.cC * dm * gxy;
    r.G_pp.m[2] = dm * cz * ex * dfz;
    r.G_pp.m[3] = c.cC * dm * gxy;
    r.G_pp.m[4] = c.cC * dm * gyy;
    r.G_pp.m[5] = dm * cz * ey * dfz;
    return r;
}

/* whether the water has a current (a still profile is one row of zero velocity) */
bool water_moves(const Water *water)
{
    const double *u = water->velocity;
    return water->n > 1 || u[0] != 0.0 || u[1] != 0.0 || u[2] != 0.0;
}

/* the steady current U(z) and dU/dz, linear between table rows and constant outside */
ALWAYS_INLINE CurrentSample current_at(const Water *water, double z)
{
    int64_t n = water->n;
    const double *zs = water->z, *u = water->velocity;
    CurrentSample r = {ZERO3, ZERO3};
    if (n == 1 || z <= zs[0]) {
        r.U = vec3(u[0], u[1], u[2]);
        return r;
    }
    if (z >= zs[n - 1]) {
        r.U = vec3(u[3 * (n - 1)], u[3 * (n - 1) + 1], u[3 * (n - 1) + 2]);
        return r;
    }
    int64_t k = 0;
    while (zs[k + 1] < z)
        k++;
    double h = zs[k + 1] - zs[k];
    double w = (z - zs[k]) / h;
    const double *lo = u + 3 * k, *hi = u + 3 * (k + 1);
    for (int c = 0; c < 3; c++) {
        r.U.c[c] = (1.0 - w) * lo[c] + w * hi[c];
        r.dU_dz.c[c] = (hi[c] - lo[c]) / h;
    }
    return r;
}

/* Morison drag against the relative velocity v_r = U − u̇ (Eqs. 22–26), normal and tangential:
 * f = c_n |v_rn| v_rn + c_t |v_rt| v_rt per unit deformed length when ``stretched`` (MoorDyn's choice:
 * drag on the stretched segment), else per unit reference length (the paper's weak form). */
ALWAYS_INLINE PointLoad drag(Vec3 vq, CurrentSample current, Vec3 t, double stretch, double jn, double J,
                             double c_n, double c_t, bool stretched, double dm, Coefficients c)
{
    PointLoad r = {ZERO3, ZERO9, ZERO9};
    Vec3 vr = axpy3(-1.0, vq, current.U);
    double s = dot3(vr, t);
    Vec3 w = axpy3(-s, t, vr);
    double wn = sqrt(dot3(w, w));
    double abs_s = fabs(s);
    Vec3 f = axpy3(c_n * wn, w, scale3(c_t * abs_s * s, t));
    double meas = dm * (stretched ? stretch : 1.0);
    r.f_phi = scale3(-meas, f);
    if (c.cK == 0.0 && c.cC == 0.0)
        return r;
    Mat3 ww = wn > 0.0 ? mscale3(1.0 / wn, outer3(w, w)) : ZERO9;
    Mat3 tt = outer3(t, t);
    Mat3 Dw = mscale3(c_n, madd3(1.0, ww, identity3(wn)));                             /* ∂f/∂w */
    Mat3 Dvr = madd3(2.0 * c_t * abs_s, tt,
                     mscale3(c_n, madd3(1.0, ww, madd3(-wn, tt, identity3(wn)))));    /* ∂f/∂v_r */
    /* v_r = U(z) − u̇: ∂/∂u̇ = −Dvr, ∂/∂z = Dvr dU/dz (column z) */
    Vec3 DvrdU = matvec3(Dvr, current.dU_dz);
    r.G_pp = madd3(c.cC * meas, Dvr, mscale3(-c.cK * meas, outer3(DvrdU, vec3(0.0, 0.0, 1.0))));
    if (c.cK == 0.0)
        return r;
    /* ∂f/∂t = −(Dw t) ⊗ v_r − s Dw + c_t (2|s| t ⊗ v_r + |s| s I), then projected by (I − t⊗t)/|j| */
    Mat3 dfdt = madd3(c_t, madd3(2.0 * abs_s, outer3(t, vr), identity3(abs_s * s)),
                      madd3(-1.0, outer3(matvec3(Dw, t), vr), mscale3(-s, Dw)));
    Mat3 proj = madd3(-1.0, outer3(matvec3(dfdt, t), t), dfdt);
    r.G_px = mscale3(-c.cK * meas / jn, proj);
    if (stretched)
        r.G_px = madd3(-c.cK * dm / J, outer3(f, t), r.G_px);
    return r;
}
