/* The implicit problem of a mooring system and THE generalised-α Newton step (Chung & Hulbert 1993).
 *
 * Unknowns: the stacked nodal positions of the lines (one banded block per line), then the border of
 * object unknowns (3 or 6 per rigid object, border.h, rigid.h). Line ends are held: prescribed (their values at the end
 * of a step are given, HeldValues) or slaved to an object.
 *
 * A step (newton_alpha_step):
 *   - predictor: the Newmark update from a guessed end-of-step acceleration, extrapolated from the steps
 *     before of the same Δt: a_{n+1} = 4a_n − 6a_{n−1} + 4a_{n−2} − a_{n−3} (cubic) after three of them,
 *     3a_n − 3a_{n−1} + a_{n−2} after two, 2a_n − a_{n−1} after one, a_n after none (on OC4 at Δt = 12.5 ms the
 *     cubic guess leaves a median first residual of 0.4 N where the linear one left 15 N);
 *   - the balance is enforced at q_{n+1−αf}, v_{n+1−αf}, a_{n+1−αm} by Newton on q_{n+1}, with the combined
 *     Jacobian (1 − αf)K + (1 − αf)γ/(βΔt) C + (1 − αm)/(βΔt²) M;
 *   - simplified Newton: the factors of the first iterate (or of an earlier step of the same Δt) are kept
 *     while the residual contracts by 10 per correction, refreshed otherwise; a correction that does not
 *     reduce the residual is halved (up to max_backtracks times), which carries Newton over the kinks of
 *     tension-only laws and seabed contact;
 *   - stopping rule: the residual of the free unknowns is within rtol·(force scale) + atol; or, right after
 *     a correction from fresh factors that is below step_tolerance and ten times smaller than the one
 *     before, Newton is quadratic and what is left is of the order of its square; or, with kept factors
 *     contracting linearly by θ ≤ 0.1, the corrections still to come sum to θ/(1 − θ)·|R| (Hairer &
 *     Wanner IV.8), within the tolerance, θ taken at least 0.01 (step.c: CONTRACTION_FLOOR). */
#ifndef PYMOORFEM_STEP_H
#define PYMOORFEM_STEP_H

#include <stdbool.h>
#include <stdint.h>

#include "border.h"
#include "cable.h"

/* >>> python */
typedef enum { STEP_OK = 0, STEP_NOT_CONVERGED = 1, STEP_NON_FINITE = 2, STEP_SINGULAR = 3 } StepStatus;

/* generalised-α coefficients and Newton's settings for one step */
typedef struct {
    double alpha_m, alpha_f, gamma, beta;
    double rtol;              /* relative tolerance on the residual of the free unknowns [-] */
    double atol;              /* absolute residual floor [N] */
    int64_t max_iterations;
    int64_t max_backtracks;
    bool reuse;               /* simplified Newton with kept factors */
    double step_tolerance;    /* correction size that ends a quadratically converging Newton [m] */
    double force_floor;       /* smallest force scale of the residual test [N] */
} Scheme;

/* the prescribed line unknowns and their values at the end of a step */
typedef struct {
    int64_t n;
    const int64_t *index;
    const double *q, *v, *a;  /* [m], [m/s], [m/s²] */
} HeldValues;

/* forces applied to free unknowns (a line's force end), at t_{n+1−αf} for a step */
typedef struct {
    int64_t n;
    const int64_t *index;
    const double *force;      /* [N] */
} NodalLoads;

/* the lines and the objects of a system as one implicit problem */
typedef struct {
    const Lines *lines;
    const Border *border;
    Workspace *work;
    int64_t n_free;
    const int64_t *free_index;   /* the free unknowns, whose residual Newton drives to zero */
} ImplicitProblem;

/* the state at the start of a step and the arrays of its end state, each (n,) */
typedef struct {
    const double *q, *v, *a;
    /* for the predictor: a_{n−1}, a_{n−2}, a_{n−3} of the steps before (same Δt), the first n_before set */
    int64_t n_before;
    const double *a_before[3];
    double *q_end, *v_end, *a_end;
} StepStates;

typedef struct {
    int64_t iterations;
    int64_t history_length;      /* entries of work->history that were written */
    bool factors_held;           /* work->factors hold this step's factors, reusable by the next */
    bool pivoted;
} StepResult;

/* Advance states->(q, v, a) by dt into states->(q_end, v_end, a_end). ``kept``: work->factors hold the
 * factors of an earlier step of the same dt and scheme (``kept_pivoted``: with row interchanges). On
 * success the residual at the lines' end nodes of the new state goes to work->R_end. */
StepStatus newton_alpha_step(const ImplicitProblem *problem, const Scheme *scheme, double dt,
                             const HeldValues *held, const NodalLoads *loads, const StepStates *states,
                             bool kept, bool kept_pivoted, StepResult *result);
/* the residual at work->(qa, va, aa) into work->R and, with non-zero coefficients, the tangent
 * cK K + cC C + cM M into work->matrix and work->object_jac */
void problem_residual(const ImplicitProblem *problem, const NodalLoads *loads, double cK, double cC, double cM);
/* the largest support reaction or applied load, or ``floor`` [N] */
double force_scale(const double *R, const int64_t *prescribed, int64_t n_prescribed, const NodalLoads *loads,
                   double floor);
/* the residual at the lines' end nodes of (q, v, a) into work->R_end */
void problem_end_residual(const ImplicitProblem *problem, const double *q, const double *v, const double *a);
/* J⁻¹ rhs into dq with the tangent of the last problem_residual. Returns 0, or 1 if singular. */
int problem_solve(const ImplicitProblem *problem, const double *rhs, double *dq);

/* The lines' forces on their end points from the residual at the end nodes, and the points' net forces,
 * into ``out`` = [ends (3 n_ends) | net (3 n_points) | magnitudes (n_ends) | f (n_coupled)]:
 * ends[3k..3k+2] = −R_end[rows[3k..3k+2]] for each line end k, magnitudes[k] = |ends_k| [N],
 * net[3p..3p+2] = point_loads[3p..3p+2] + Σ of the ends on point p (end k on point end_point[k]) [N];
 * with ``coupled``, f[i] = net[coupled[i]] (the loads on the coupled points) [N]; with ``low`` and
 * ``high`` (n_ends each, and every end finite), low[k] = min(low[k], magnitudes[k]), high[k] likewise with
 * max. Returns END_FORCES_OK, END_FORCES_NON_FINITE (an end's force is not finite) or END_FORCES_IMPLAUSIBLE
 * (a magnitude above limits[k] [N], or an f not finite). */
typedef enum { END_FORCES_OK = 0, END_FORCES_NON_FINITE = 1, END_FORCES_IMPLAUSIBLE = 2 } EndForcesStatus;
typedef struct {
    int64_t n_ends, n_points, n_coupled;
    const int64_t *rows;          /* (3 n_ends,) rows of R_end */
    const int64_t *end_point;     /* (n_ends,) the point each end is on */
    const double *limits;         /* (n_ends,) the largest plausible force [N] */
    const double *point_loads;    /* (3 n_points,) the points' own constant loads [N] */
    const int64_t *coupled;       /* (n_coupled,) the entries of net that make f, or NULL */
} EndForces;
EndForcesStatus line_end_forces(const EndForces *spec, const double *R_end, double *out, double *low, double *high);

/* The held values of line ends on coupled points moving linearly over a coupling step, s [s] after its
 * start: q[k] = x0[d] + ẋ[d] s, v[k] = ẋ[d], a[k] = acc[d] for d = dofs[k], k < n (entries of the host's
 * coupled vectors x0 [m], ẋ [m/s], acc [m/s²]). */
void coupled_held_values(int64_t n, const int64_t *dofs, const double *x0, const double *xd, const double *acc,
                         double s, double *q, double *v, double *a);
/* <<< python */

#endif
