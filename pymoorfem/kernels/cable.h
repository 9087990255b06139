/* The weak form of cables (paper Eqs. 45 and 48): what one quadrature point contributes, and the assembly
 * of one or several stacked cables into a residual and a banded Jacobian.
 *
 * At a quadrature point of reference measure dm = |J| dr the residual of node a is
 *
 *     R_a += φ_a f_φ + ψ_a f_ψ,     f_ψ = N t dr,     f_φ = (inertia − weight − seabed − drag) dm,
 *
 * and the Jacobian block (a, b), combined as c_K ∂/∂x + c_C ∂/∂v + c_M ∂/∂a, is
 * ψ_aψ_b G_ψψ + φ_aφ_b G_φφ + φ_aψ_b G_φψ (loads.h defines the terms and their derivatives, materials.h
 * the axial force N(Λ)). The hydrodynamic terms act on the wetted fraction s_q of the point (surface.h);
 * in an element cut by the free surface, s_q depends on the nodal heights above it, which adds
 * φ_a (∂f_φ/∂s) ∂s_q/∂z_b to the column z of block (a, b). The internal term is (∇_r w·Qᵀ) : K |J| dr with Q = J/|J|² and
 * K = (N/A)(j/|j|) ⊗ T, which reduces to ψ_a N t.
 *
 * Kinematics (§2.1–2.2, Eqs. 2–14): the deformed tangent j = x' = Σ ψ_a x_a, the stretch Λ = |j|/|J|
 * (Eq. 10), the unit tangent t = j/|j| (Eq. 7), the stretch rate dΛ/dt = (j̇·t)/|J|.
 *
 * A line with EI > 0 adds the bending terms of bending.h (element terms here, vertex terms after its elements),
 * and takes its axial term at p Gauss points instead of p + 1: with the full rule, curved quadratic elements
 * lock (the inextensibility they enforce at three points stiffens their bending: membrane locking); in 1-D
 * the p-point rule still gives the axial term its full rank.
 *
 * Symbols: φ_a, ψ_a = dφ_a/dr shape functions; |J| the reference tangent's length [-]; dr [m].
 *
 * The arrays are the numpy arrays of pymoorfem.physics.cable_stack.CableStack, not copies: code that edits a
 * mesh or a section in place (a line's unstretched length changed at run time) is seen by the next call. */
#ifndef PYMOORFEM_CABLE_H
#define PYMOORFEM_CABLE_H

#include <stdbool.h>
#include <stdint.h>

#include "loads.h"
#include "surface.h"
#include "viscoelastic.h"
#include "viv.h"

/* >>> python */
/* the stacked discretisation of cables: cable k owns elements first_element[k] … first_element[k+1] − 1 */
typedef struct {
    int64_t n_cables;
    int64_t n_nodes;
    int64_t nodes_per_element;     /* p + 1 */
    int64_t n_quad;
    const int64_t *first_element;  /* (n_cables + 1,) */
    const int64_t *connectivity;   /* (n_elements, p + 1) global node numbers, consecutive in an element */
    const double *phi;             /* (n_quad, p + 1) φ_a at the quadrature points [-] */
    const double *dphi_dr;         /* (n_elements, n_quad, p + 1) ψ_a [1/m] */
    const double *weight_r;        /* (n_elements, n_quad) quadrature weight × dr/dξ [m] */
    const double *J_norm;          /* (n_elements, n_quad) |J| [-] */
    /* for the bending terms (bending.h) */
    const double *d2phi_dr2;       /* (n_elements, n_quad, p + 1) χ_a = d²φ_a/dr² [1/m²] */
    const double *dphi_dr_ends;    /* (n_elements, 2, p + 1) ψ_a at ξ = −1 and +1 [1/m] */
    const double *d2phi_dr2_ends;  /* (n_elements, 2, p + 1) χ_a at ξ = −1 and +1 [1/m²] */
    const double *J_ends;          /* (n_elements, 2) |J| at ξ = −1 and +1 [-] */
    const double *element_length;  /* (n_elements,) reference length ∫_e |J| dr [m] */
    /* the axial term of lines with bending at p Gauss points (no membrane locking; cable.c) */
    int64_t n_quad_reduced;          /* p */
    const double *dphi_dr_reduced;   /* (n_elements, p, p + 1) ψ_a [1/m] */
    const double *weight_r_reduced;  /* (n_elements, p) [m] */
    const double *J_norm_reduced;    /* (n_elements, p) |J| [-] */
} LineMesh;

/* one cable's section, environment and loads, per unit reference length unless stated (the numpy record
 * dtype pymoorfem.physics.cable_kernel.SECTION is made from this layout) */
typedef struct {
    int64_t law;                  /* MaterialLaw */
    double ea;                    /* axial stiffness EA [N] */
    double ba;                    /* internal damping BA [N·s] */
    double mass;                  /* structural mass m [kg/m] */
    double added_mass_normal;     /* ρ_w A_d Ca [kg/m] */
    double added_mass_axial;      /* ρ_w A_d CaAx [kg/m] */
    double drag_normal;           /* ½ ρ_w Cd d [kg/m²] */
    double drag_axial;            /* ½ ρ_w CdAx π d [kg/m²] */
    int64_t drag_on_stretched;    /* 1: drag per unit stretched length (MoorDyn), 0: per reference length */
    double seabed_z;              /* seabed plane z [m] (−inf: none) */
    double seabed_stiffness;      /* kBot·d [N/m²] */
    double seabed_damping;        /* cBot·d [N·s/m²] */
    double seabed_smoothing;      /* penetration over which contact is phased in [m] */
    int64_t seabed_vertical;      /* 1: MoorDyn-C's vertical contact on a sloped seabed, 0: along its normal */
    double friction_coefficient;  /* seabed friction μ [-] */
    double friction_damping;      /* μ·FricDamp per unit length [N·s/m²] */
    double friction_static_scale; /* StatDynFricScale: static over kinetic friction [-] (1: MoorDyn's default) */
    int64_t friction_split;       /* 1: MoorDyn-F's friction, transverse (μ = MU_KT) and axial (MU_KA) apart */
    double friction_axial_coefficient;  /* MU_KA [-] (friction_split) */
    double friction_axial_damping;      /* MU_KA·CV per unit length [N·s/m²] (friction_split) */
    double body_force_x;          /* constant body force (weight and buoyancy) [N/m] */
    double body_force_y;
    double body_force_z;
    double displaced_mass;        /* ρ_w A_d [kg/m]: Froude–Krylov on the water's acceleration */
    double buoyancy;              /* ρ_w g A_d [N/m]: the upward part of the body force that acts on the wetted part */
    double ei;                    /* bending stiffness EI [N·m²] (0: a cable, no bending term) */
    double bending_penalty;       /* σ of the interior-penalty terms [-] (bending.h) */
    int64_t clamped_a;            /* 1: end A is cantilevered (its tangent prescribed), 0: pinned */
    int64_t clamped_b;
    double tangent_a_x;           /* the prescribed unit tangent at end A, pointing from A to B [-] */
    double tangent_a_y;
    double tangent_a_z;
    double tangent_b_x;           /* the prescribed unit tangent at end B, pointing from A to B [-] */
    double tangent_b_y;
    double tangent_b_z;
    int64_t pressure_bending;     /* 1: the internal pressure's bending load (MoorDyn's SetLinePressBend) */
    double wet_radius;            /* R = d/2, the radius of the section the free surface cuts (surface.h) [m] */
} Section;

/* per-cable sections and the tabulated-EA and EI curves of all cables, concatenated */
typedef struct {
    const Section *properties;     /* (n_cables,) */
    const double *curve_strain;    /* engineering strain [-] */
    const double *curve_tension;   /* tension [N] */
    const int64_t *curve_start;    /* (n_cables + 1,): cable k's curve is [curve_start[k], curve_start[k+1]) */
    /* P_i A of the fluid conveyed inside, at every vertex of every cable (cable k's vertices are
     * first_element[k] + k … first_element[k+1] + k) [N]: read for cables with pressure_bending (bending.h) */
    const double *vertex_pressure_force;
    /* the EI tables of all cables, concatenated: cable k's is [bending_start[k], bending_start[k+1]), empty for
     * a constant EI (bending.h) */
    const double *bending_curvature;  /* curvature [1/m] */
    const double *bending_moment;     /* bending moment [N·m] */
    const int64_t *bending_start;     /* (n_cables + 1,) */
} LineSections;

/* stacked cables as one problem's lines; kl = ku = bandwidth of their band matrix */
typedef struct {
    LineMesh mesh;
    LineSections sections;
    Water water;
    WetRule wet;                  /* the wetted part of elements cut by the free surface */
    int64_t bandwidth;
    RateLaws rate_laws;           /* the rate-dependent parts of the axial laws (viscoelastic.h) */
    VivLines viv;                 /* the VIV lift and its state (viv.h); over the step rate_laws.relaxation_step */
} Lines;

/* nodal positions x [m], velocities v [m/s], accelerations a [m/s²], each (n_nodes, 3) */
typedef struct {
    const double *x, *v, *a;
} NodalState;

/* R (3 n_nodes,) [N] and, when (cK, cC, cM) are not all zero, the band ab (3 kl + 1, 3 n_nodes),
 * column-major, of cK ∂R/∂x + cC ∂R/∂v + cM ∂R/∂a */
void assemble_cables(const Lines *lines, const NodalState *state, double cK, double cC, double cM, double *R,
                     double *ab);
/* R at every cable's end nodes from its end elements only (other entries are partial sums) [N] */
void cable_end_residual(const Lines *lines, const NodalState *state, double *R);
/* per quadrature point of cable k: out[e, q] = (Λ, N, W, kinetic energy density, x, y, z)
 * [-, N, J/m, J/m, m, m, m] */
void cable_fields(const Lines *lines, int64_t cable, const NodalState *state, double *out);
/* out[s] = the mean of N t over the quadrature points (weights in r) of elements s·k … s·k + k − 1 of
 * cable ``cable`` [N]: a MoorDyn segment's tension vector, material law plus damping (at the points of
 * the axial term: the reduced rule of a line with bending) */
void segment_axial_forces(const Lines *lines, int64_t cable, const NodalState *state,
                          int64_t elements_per_segment, double *out);
/* the committed state of the rate laws of every quadrature point after a step: slow_out[e, q] = the
 * static-branch strain ε₁ of a viscoelastic rope (V3 of viscoelastic.h) or the slow strain s of a Syrope rope
 * (S5 of syrope.h), from the committed one over h at the state ``state`` (the step's α-level), moved on by
 * ``extrapolation`` (1/(1 − αf)) to the end of the step; peak_out[e, q] = a Syrope rope's T_max [N], raised to
 * the mean tension of the new s. When h = ∞, the state at the start under ``state`` (after the static
 * solve). 0 where the cable has no rate law */
void rate_laws_commit(const Lines *lines, const NodalState *state, double h, double extrapolation,
                      double *slow_out, double *peak_out);
/* the VIV state of every quadrature point after a step (viv_advance of viv.h over h at the step's α-level
 * ``state``, moved on by ``extrapolation`` to its end), or at the start of a run when h = ∞; phase_out,
 * velocity_square_out, acceleration_square_out (n_elements, n_quad); 0 where the cable has no VIV */
void viv_commit(const Lines *lines, const NodalState *state, double h, double extrapolation, double *phase_out,
                double *velocity_square_out, double *acceleration_square_out);
/* ∫ W(Λ) |J| dr of cable ``cable`` with the rule of its axial term (the reduced one with bending) [J] */
double cable_strain_energy(const Lines *lines, int64_t cable, const NodalState *state);
/* the potential of the buoyancy the dry part of cable ``cable`` does not have, Π = B ∫ e(g, h) |J| dr of
 * surface.h, B = ρ_w g A_d [J] (0 without a free surface). Its gradient is that buoyancy's term of the
 * residual, the dry part's B (1 − s_q) plus the buoyancy couple of sections cut by the surface (straight
 * reference elements). */
double cable_dry_potential(const Lines *lines, int64_t cable, const NodalState *state);
/* <<< python */

#endif
