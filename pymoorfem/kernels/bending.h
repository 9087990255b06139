/* Bending stiffness of lines: a torsion-free Kirchhoff rod on the C⁰ Lagrange elements of the cables, with a
 * symmetric interior penalty (C⁰-IP) on the jumps of the tangent at element boundaries.
 *
 * With a = x' and b = x'' (r-derivatives), t = a/|a| and the curvature per unit reference arc length
 * S (dS = |J| dr)
 *
 *     κ = dt/dS = (I − t tᵀ) b / (|a| |J|) = ((a × b) × a) / (|a|³ |J|),    |κ|² = |a × b|² / (|a|⁴ |J|²),
 *
 * the bending energy of a line is
 *
 *     Π_b = Σ_e ∫_e EI/2 |κ|² dS  +  Σ_vertices EI ( {κ}·[t] + σ/(2 h̄) |[t]|² ),
 *
 * where at a vertex between elements L and R (in the direction A → B) [t] = t_R − t_L is the jump of the
 * tangent, {κ} = (κ_L + κ_R)/2 the mean of the two sides' end curvatures and h̄ = (h_L + h_R)/2 the mean
 * reference length of the two elements. The middle term makes the broken energy consistent (its variation
 * cancels the moment EI κ·δ[t] that integrating the element terms by parts leaves at each vertex: the sign
 * follows from [t] = t_R − t_L), the last one makes it coercive for σ large enough (about p²; for p = 1,
 * κ = 0 inside the elements and σ = 1 is the hinge energy EI |[t]|²/(2h̄) ≈ EI θ²/(2h̄) of a discrete
 * elastic rod). A pinned end (MoorDyn's default) has no term: the natural condition is a zero moment. A
 * cantilevered end (a prescribed unit tangent t₀, MoorDyn's line end on a rod) takes the same term with
 * the outer side replaced by t₀, the curvature of its one element, and h̄ = h_e/2.
 *
 * The residual is ∂Π_b/∂x and the tangent its exact Hessian (symmetric), added with the coefficient c_K.
 * A vertex term couples the 2p + 1 nodes of two elements, which is why a line with EI > 0 needs the band
 * kl = ku = 3(2p + 1) − 1 (pymoorfem.physics.cable.bandwidth_of).
 *
 * The fluid a line conveys at pressure P (MoorDyn's SetLinePressBend, SetLinePressInt) pushes it outwards
 * where it bends: f = −P A dt/dS per unit reference length, A = π d²/4. Its nodal load is
 * R_a += P A ∫ φ_a dt, the smooth part ∫_e φ_a (dt/dr) dr inside the elements (P of the element the mean of
 * its vertices') and the kink P_v A [t] at each inside vertex; not conservative: its tangent is not
 * symmetric.
 *
 * A nonlinear bending stiffness (MoorDyn's EI table: bending moment M [N·m] against curvature k [1/m], linear
 * between its points and constant beyond its ends, M(0) = 0) is the material law of the same energy: with
 * W(k) = ∫₀^k M(s) ds,
 *
 *     Π_b = Σ_e ∫_e W(|κ|) dS  +  Σ_vertices [ h̄ (W(|κ_v|) − W(|{κ}|)) + (σ − 1) EI₀/(2h̄) |[t]|² ],
 *
 * κ_v = {κ} + [t]/h̄ the vertex curvature and EI₀ the reference stiffness of the penalty (the table's steepest
 * slope). For M = EI k it is the energy above; for p = 1 (κ = 0 inside, σ = 1) each vertex carries
 * h̄ W(|[t]|/h̄), MoorDyn's moment M(k) at its node curvature k = |[t]|/h̄, and for any p the variation of
 * the vertex term is the consistency term M({κ})·δ[t] where [t] = 0. The curvature is per unit reference
 * length, as EI's is. Residual and tangent are the exact derivatives (the tangent of the law, M', jumps at the
 * table's points).
 *
 * Symbols: ψ_a = dφ_a/dr [1/m], χ_a = d²φ_a/dr² [1/m²]; |J| reference tangent length [-]; EI [N·m²]. */
#ifndef PYMOORFEM_BENDING_H
#define PYMOORFEM_BENDING_H

#include <stdbool.h>
#include <stdint.h>

#include "cable.h"

/* >>> python */
/* the fields of bending_vertex_fields per vertex */
#define BENDING_VERTEX_FIELDS 10
/* per vertex i = 0 … n_elements of cable ``cable``: out[10 i …] = (κ (3), Λ, t (3), M (3)): inside, the nodal
 * curvature per unit reference length κ_v = {κ} + [t]/h̄ [1/m], the unit tangent (t_L + t_R)/|t_L + t_R| [-]
 * and the bending moment M = t × M(|κ_v|) κ_v/|κ_v| [N·m] (the part towards B on the part towards A); at a
 * cantilevered end the ones conjugate to its tangent t₀: M = t₀ × ∂E/∂[t] (what balances the line's loads about
 * the clamp: −t₀ × g of bending_clamp at A, t₀ × g at B), κ the law's curvature of that moment along ∂E/∂[t]
 * ({κ} + σ[t]/h̄ for a constant EI, and where a table never reaches the moment) and t = t₀; at a pinned
 * end κ = M = 0 and t the end element's; Λ the mean stretch of the vertex's elements at the points of their
 * axial term [-] */
void bending_vertex_fields(const Lines *lines, int64_t cable, const NodalState *state, double *out);
/* Π_b of cable ``cable`` [J] */
double bending_energy(const Lines *lines, int64_t cable, const NodalState *state);
/* the fields of bending_clamp's output: g (3), K_tt (9), then 9 per node of the end element (up to 16) */
#define BENDING_CLAMP_FIELDS 156
/* the clamp of cantilevered end ``end`` (0: A, 1: B) of cable ``cable`` as a function of its tangent t₀:
 * out[0:3] = g = ∂Π_b/∂t₀ [N·m], out[3:12] = cK ∂g/∂t₀ (row-major, symmetric) and, for node i of the end
 * element (global node *first_node + i), out[12 + 9 i + 3 d + c] = cK ∂g_d/∂x_ic [N]; returns 0, or 1 when
 * the end is not cantilevered (out untouched) */
int bending_clamp(const Lines *lines, int64_t cable, const NodalState *state, int64_t end, double cK, double *out,
                  int64_t *first_node);
/* <<< python */

/* the element term of element e of cable ``cable``: Re[3a + c] += ∂/∂x_ac, and with cK ≠ 0
 * Ke[(a (p+1) + b) 9 + 3c + d] += cK ∂²/∂x_ac∂x_bd of ∫_e EI/2 |κ|² dS */
void bending_element(const Lines *lines, int64_t cable, const NodalState *state, int64_t e, double cK,
                     double *Re, double *Ke);
/* the internal pressure's load inside element e of cable ``cable`` into Re and cK × its derivative into Ke */
void pressure_element(const Lines *lines, int64_t cable, const NodalState *state, int64_t e, double cK,
                      double *Re, double *Ke);
/* the vertex terms of cable ``cable`` added into R and, with cK ≠ 0, cK × their Hessian into the band ab
 * (kl = ku = lines->bandwidth); ``ends_only``: only the vertices whose terms reach the end nodes */
void bending_vertices(const Lines *lines, int64_t cable, const NodalState *state, double cK, bool ends_only,
                      double *R, double *ab);

#endif
