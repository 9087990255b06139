/* The moment–curvature law of a line's bending term (bending.h): M = EI k, or MoorDyn's EI table (bending
 * moment [N·m] against curvature [1/m], linear between its points and constant beyond its ends, as materials.c's
 * clamped_interpolation reads it), its energy W(k) = ∫₀^k M, its vector form G(κ) = ∂W/∂κ, and the energy of a
 * vertex term of the interior penalty with its derivatives. */
#ifndef PYMOORFEM_BENDING_LAW_H
#define PYMOORFEM_BENDING_LAW_H

#include <stdbool.h>
#include <stdint.h>

#include "cable.h"
#include "vec3.h"

/* the moment–curvature law of a cable: M = EI k, or MoorDyn's EI table (n ≥ 2 points, M linear between them,
 * constant beyond its ends: materials.c's clamped_interpolation) */
typedef struct {
    double ei;                       /* EI [N·m²]; with a table, the reference stiffness of the penalty */
    const double *curvature, *moment;
    int64_t n;                       /* 0: M = EI k */
} BendingLaw;

/* M(k) [N·m], the secant S = M/k and the tangent M' = dM/dk [N·m²] at a curvature k ≥ 0 [1/m] */
typedef struct {
    double moment, secant, stiffness;
} Moment;

/* a vertex term E(m, v) of the mean curvature m = {κ} and the jump v = [t]: with κ_v = m + v/h̄ (the vertex
 * curvature) and the reference stiffness EI₀ of the law,
 *     E = h̄ (W(|κ_v|) − W(|m|)) + (σ − 1) EI₀/(2h̄) |v|²,
 * which for M = EI k is EI (m·v + σ/(2h̄) |v|²) (computed so); its first and second derivatives */
typedef struct {
    double energy;
    Vec3 Em, Ev;          /* ∂E/∂m [N·m²], ∂E/∂v [N·m] */
    Mat3 Emm, Emv, Evv;   /* ∂²E/∂m∂m, ∂²E/∂m∂v (symmetric), ∂²E/∂v∂v */
} VertexEnergy;

/* the law of cable ``cable`` of ``lines`` */
BendingLaw bending_law(const Lines *lines, int64_t cable);
/* M(k), M/k and dM/dk at a curvature k ≥ 0 [1/m] */
Moment moment_at(const BendingLaw *law, double k);
/* W(k) = ∫₀^k M(s) ds [J/m] */
double moment_energy(const BendingLaw *law, double k);
/* the smallest k ≥ 0 with M(k) = moment [1/m], or −1 when the law never reaches it */
double curvature_of_moment(const BendingLaw *law, double moment);
/* G(κ) = M(|κ|) κ/|κ| [N·m] and, when H is not NULL, H = ∂G/∂κ [N·m²] */
void moment_vector(const BendingLaw *law, Vec3 kappa, Vec3 *G, Mat3 *H);
/* the vertex term E(m, v) of the mean curvature m and the tangent's jump v, over h̄ [m] with the penalty σ [-] */
void vertex_energy(const BendingLaw *law, Vec3 m, Vec3 v, double h_bar, double sigma, bool want_hessian,
                   VertexEnergy *out);

#endif
