/* External and inertial loads per unit reference length at one quadrature point (paper Eqs. 19–26).
 *
 * Each function returns its contribution in the split used by cable.c: the residual of node a is
 * φ_a f_φ + ψ_a f_ψ and the Jacobian block (a, b) is ψ_aψ_b G_ψψ + φ_aφ_b G_φφ + φ_aψ_b G_φψ, already
 * combined as c_K ∂/∂x + c_C ∂/∂v + c_M ∂/∂a. The residual is "inertia + internal − external", so an
 * external force f enters as −f. ``dm`` is the reference length measure |J| dr of the point [m].
 *
 * Symbols: m mass per unit reference length [kg/m]; m_n = ρ_w A_d Ca, m_t = ρ_w A_d CaAx added mass per
 * unit reference length [kg/m]; c_n = ½ρ_w Cd d and c_t = ½ρ_w CdAx π d drag factors [kg/m²]; k, c seabed
 * stiffness and damping per unit length (MoorDyn's kBot·d [N/m²], cBot·d [N·s/m²]); t the unit tangent,
 * |j| the length of the deformed tangent j = x', Λ the stretch. */
#ifndef PYMOORFEM_LOADS_H
#define PYMOORFEM_LOADS_H

#include <stdbool.h>
#include <stdint.h>

#include "vec3.h"

/* >>> python */
/* the water's velocity: a steady current profile U(z), linear between rows, constant beyond them */
typedef struct {
    int64_t n;                /* rows */
    const double *z;          /* (n,) strictly increasing z [m] */
    const double *velocity;   /* (n, 3) U [m/s] */
} Water;
/* <<< python */

/* half-width of the C¹ blend between linear and saturated seabed friction, relative to saturation */
#define FRICTION_BLEND 0.02

/* a term's f_φ [N] (per unit r) and its blocks G_φφ, G_φψ */
typedef struct {
    Vec3 f_phi;
    Mat3 G_pp;
    Mat3 G_px;
} PointLoad;

/* the combination c_K ∂/∂x + c_C ∂/∂v + c_M ∂/∂a of a Jacobian */
typedef struct {
    double cK, cC, cM;
} Coefficients;

/* the seabed normal force per unit reference length f_z [N/m] and its derivatives by the penetration
 * [N/m²] and by the vertical velocity [N·s/m²] */
typedef struct {
    double force, d_penetration, d_velocity;
} SeabedNormal;

typedef struct {
    Vec3 U;       /* current [m/s] */
    Vec3 dU_dz;   /* its derivative by z [1/s] */
} CurrentSample;

PointLoad inertia(Vec3 aq, Vec3 t, double jn, double m, double m_n, double m_t, double dm, Coefficients c);
SeabedNormal seabed_normal(double z, double vz, double z_bed, double k, double c, double smoothing);
PointLoad seabed_friction(Vec3 vq, SeabedNormal fz, double mu, double a, double scale, double dm, Coefficients c);
bool water_moves(const Water *water);
CurrentSample current_at(const Water *water, double z);
PointLoad drag(Vec3 vq, CurrentSample current, Vec3 t, double stretch, double jn, double J, double c_n,
               double c_t, bool stretched, double dm, Coefficients c);

#endif
