/* MoorDyn 2.7's cross-flow VIV lift on lines (line type Cl > 0; Thorsen, Sævik and Larsen, J. Fluids Struct.
 * 2016, as MoorDyn's Line::getStateDeriv implements it), per unit reference length at a quadrature point:
 *
 *   v_r = U − ẋ,  v_n = v_r − (v_r·t) t        the water's velocity relative to the line, its normal part
 *   f_L = ½ ρ_w d Cl |v_n| cos φ (t × v_n)      the lift, across the flow and the line                 (L1)
 *   ŷ = (t × v_n)/|v_n|,  ẏ = ẋ·ŷ,  ÿ = ẍ·ŷ   the line's cross-flow velocity and acceleration
 *   φ_ẏ = atan2(−ÿ/σ_ÿ, ẏ/σ_ẏ)                 the phase of the cross-flow velocity                    (L2)
 *   φ̇ = 2π f̂ |v_n|/d,  f̂ = cF + dF sin(φ_ẏ − φ)  the synchronisation model                           (L3)
 *
 * φ [rad] is the phase of the lift, one state per quadrature point; f̂ stays in [cF − dF, cF + dF] (the
 * non-dimensional frequencies of vortex shedding that lock in: 0.10 … 0.26 with MoorDyn's defaults dF = 0.08,
 * cF = 0.18): the lift speeds up when it lags the motion, slows down when it leads, and locks in with it.
 * σ_ẏ², σ_ÿ² are running mean squares of ẏ and ÿ (two more states per point), each relaxing towards its
 * square with the memory τ [s]: dσ²/dt = (y² − σ²)/τ; when they are still 0 (the first step) σ_ÿ/σ_ẏ is
 * the harmonic ratio 2π cF |v_n|/d.
 *
 * The state is integrated implicitly with the step: backward Euler over h [s] from the committed φⁿ,
 *   φ = φⁿ + h 2π (|v_n|/d) (cF + dF sin(φ_ẏ − φ)),                                                    (L4)
 * solved by a safeguarded scalar Newton; the consistent tangent follows by the implicit function theorem,
 * dφ = h dg / (1 + h 2π (|v_n|/d) dF cos(φ_ẏ − φ)), and the lift's derivatives by j = x' (through t), by
 * z (through the current profile U(z)), by ẋ and ẍ are carried as dual numbers (viv.c). The mean squares
 * are the committed ones within a step (their memory τ is long beside a step) and move on at commit.
 * h = 0 evaluates (L1) at the committed φ (the outputs); h = ∞ (statics) has no lift (MoorDyn has none
 * while it finds its initial conditions). */
#ifndef PYMOORFEM_VIV_H
#define PYMOORFEM_VIV_H

#include <stdint.h>

#include "loads.h"
#include "vec3.h"

/* >>> python */
/* one cable's VIV parameters */
typedef struct {
    double lift;       /* ½ ρ_w d Cl [kg/m²] (0: no VIV on this cable) */
    double diameter;   /* d [m] */
    double centre;     /* cF [-] */
    double spread;     /* dF [-] */
} VivLaw;

/* the VIV of stacked cables: laws per cable and the committed state of every quadrature point */
typedef struct {
    const VivLaw *laws;                 /* (n_cables,), or NULL: no cable has VIV */
    const double *phase;                /* (n_elements, n_quad) φⁿ [rad] */
    const double *velocity_square;      /* (n_elements, n_quad) σ_ẏ² [m²/s²] */
    const double *acceleration_square;  /* (n_elements, n_quad) σ_ÿ² [m²/s⁴] */
    const double *start_phase;          /* (n_elements, n_quad) φ at the start of a run [rad] */
    const double *active;               /* (n_elements, n_quad) 1: the lift acts; 0: MoorDyn's end half-segments */
    double memory;                      /* τ of the mean squares [s] */
} VivLines;

/* (L1) at n points: the lift per unit length f_L [N/m] into out[3k..3k+2], from unit tangents t (n, 3),
 * relative velocities v_r = U − ẋ (n, 3) [m/s] and phases φ (n,) [rad] */
void viv_lift_at(const VivLaw *law, const double *tangent, const double *relative_velocity, const double *phase,
                 int64_t n, double *out);
/* the phase φ of (L4) over h [s] from φⁿ at n points (for tests and Python): tangents, water velocities U,
 * line velocities and accelerations (n, 3), σ_ẏ², σ_ÿ² (n,) */
void viv_phase_at(const VivLaw *law, const double *tangent, const double *water, const double *velocity,
                  const double *acceleration, const double *phase, const double *velocity_square,
                  const double *acceleration_square, int64_t n, double h, double *out);
/* <<< python */

/* the kinematics of a point the lift reads */
typedef struct {
    Vec3 j;        /* x' [-] */
    Vec3 v, a;     /* ẋ [m/s], ẍ [m/s²] */
    Vec3 U;        /* the water's velocity [m/s] */
    Vec3 dU_dz;    /* its derivative by the point's height [1/s] */
} VivKinematics;

/* the committed state of a point */
typedef struct {
    double phase, velocity_square, acceleration_square;
} VivState;

/* the lift's term at a point: f_φ = −scale f_L (an external force; scale = the wetted reference measure
 * [m]), its blocks G_φφ (c_K ∂/∂x through z, c_C ∂/∂ẋ, c_M ∂/∂ẍ) and G_φψ (c_K ∂/∂j), and the phase of (L4) */
PointLoad viv_load(const VivLaw *law, VivState state, VivKinematics k, double h, double scale, Coefficients c,
                   double *phase);
/* the state after a step: φ of (L4) and the mean squares relaxed over h towards ẏ², ÿ² */
VivState viv_advance(const VivLaw *law, VivState state, VivKinematics k, double h, double memory);

#endif
