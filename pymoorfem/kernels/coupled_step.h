/* One coupling step of a system whose prescribed line ends are all on fixed or coupled points (no bodies,
 * rods or free points, one implicit step per coupling step): the whole of it in one call.
 *
 * From the host's coupled motion over the coupling step, x₀ [m] and ẋ [m/s] (the rows of ``motion``),
 * when it is finite (the sums Σx₀ + Σẋ are: a NaN or an infinity, or values beyond 1e308, make them not;
 * nothing is done then):
 *   - the acceleration of the coupled DOFs, acc = (ẋ − ẋ_prev)/Δt, into the third row of ``motion``;
 *   - the held values of the line ends on coupled points s [s] after the start, q = x₀ + ẋ s, v = ẋ,
 *     a = acc (coupled_held_values of step.h; those on fixed points are set once);
 *   - the generalised-α step (newton_alpha_step of step.h);
 *   - on success, the lines' forces on their end points, the points' net forces and f (line_end_forces of
 *     step.h) into ``forces``, the bounds of the ends' magnitudes widened when the system has them.
 * The same arithmetic as those calls made one by one, bit for bit. */
#ifndef PYMOORFEM_COUPLED_STEP_H
#define PYMOORFEM_COUPLED_STEP_H

#include "step.h"

/* >>> python */
/* what stays the same from one coupling step to the next */
typedef struct {
    const ImplicitProblem *problem;
    const Scheme *scheme;
    const HeldValues *held;       /* the held values a step fills, the ends on coupled points first */
    double *held_q, *held_v, *held_a;   /* held's arrays, which the step writes */
    int64_t n_coupled_ends;       /* entries of held on coupled points */
    const int64_t *dofs;          /* (n_coupled_ends,) the coupled DOF each takes */
    int64_t n_dof;                /* the host's coupled DOFs */
    const NodalLoads *loads;      /* (none) */
    const EndForces *end_forces;
    double *low, *high;           /* the bounds of the ends' magnitudes to widen, or NULL */
} CoupledSystem;

/* what a coupling step returns besides the new state */
typedef struct {
    StepResult step;
    bool motion_finite;           /* false: the motion was not finite, and nothing was done */
    EndForcesStatus forces;       /* of line_end_forces, after a successful step */
} CoupledResult;

/* Advance states->(q, v, a) by dt [s] into states->(q_end, v_end, a_end), the coupled ends s [s] after the
 * start of the coupling step (s = dt up to the rounding of the system's clock); ``motion`` (3, n_dof):
 * x₀, ẋ given, acc written; ``forces`` receives line_end_forces' block. ``kept``, ``kept_pivoted`` as
 * newton_alpha_step. */
StepStatus coupled_step(const CoupledSystem *system, double *motion, const double *xd_prev, double dt, double s,
                        const StepStates *states, bool kept, bool kept_pivoted, CoupledResult *result,
                        double *forces);
/* <<< python */

#endif
