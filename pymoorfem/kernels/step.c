/* The residual, the tangent and the generalised-α Newton step of an implicit problem (see step.h). */
#include <math.h>
#include <string.h>

#include "step.h"

void problem_residual(const ImplicitProblem *problem, const NodalLoads *loads, double cK, double cC, double cM)
{
    Workspace *w = problem->work;
    NodalState state = {w->qa, w->va, w->aa};
    clamp_tangents(problem->border, problem->lines, w->qa);
    assemble_cables(problem->lines, &state, cK, cC, cM, w->R, w->matrix);
    for (int64_t i = w->n_line_dof; i < w->n; i++)
        w->R[i] = 0.0;
    if (problem->border->n_border > 0)
        object_terms(problem->border, problem->lines, w, cK, cC, cM, cK != 0.0 || cC != 0.0 || cM != 0.0);
    for (int64_t k = 0; k < loads->n; k++)
        w->R[loads->index[k]] -= loads->force[k];
}

double force_scale(const double *R, const int64_t *prescribed, int64_t n_prescribed, const NodalLoads *loads,
                   double floor)
{
    double scale = floor;
    for (int64_t k = 0; k < n_prescribed; k++)
        if (fabs(R[prescribed[k]]) > scale)
            scale = fabs(R[prescribed[k]]);
    for (int64_t k = 0; k < loads->n; k++)
        if (fabs(loads->force[k]) > scale)
            scale = fabs(loads->force[k]);
    return scale > 0.0 ? scale : 1.0;
}

void problem_end_residual(const ImplicitProblem *problem, const double *q, const double *v, const double *a)
{
    NodalState state = {q, v, a};
    clamp_tangents(problem->border, problem->lines, q);
    cable_end_residual(problem->lines, &state, problem->work->R_end);
}

int problem_solve(const ImplicitProblem *problem, const double *rhs, double *dq)
{
    bool pivoted;
    int64_t kl = problem->lines->bandwidth;
    if (factorize_newton(problem->border, kl, problem->work, &pivoted) != 0)
        return 1;
    substitute_newton(problem->border, kl, problem->work, pivoted, rhs, dq);
    return 0;
}

EndForcesStatus line_end_forces(const EndForces *spec, const double *R_end, double *out, double *low, double *high)
{
    EndForcesStatus status = END_FORCES_OK;
    int64_t n_ends = spec->n_ends;
    double *ends = out, *net = out + 3 * n_ends, *magnitudes = net + 3 * spec->n_points;
    double *f = magnitudes + n_ends;
    memset(net, 0, sizeof(double) * 3 * spec->n_points);
    for (int64_t k = 0; k < n_ends; k++) {
        double *e = ends + 3 * k, *p = net + 3 * spec->end_point[k];
        for (int c = 0; c < 3; c++) {
            e[c] = -R_end[spec->rows[3 * k + c]];
            p[c] += e[c];
        }
        double m = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
        magnitudes[k] = m;
        if (!isfinite(m))
            status = END_FORCES_NON_FINITE;
        else if (!(m <= spec->limits[k]) && status == END_FORCES_OK)
            status = END_FORCES_IMPLAUSIBLE;
    }
    for (int64_t i = 0; i < 3 * spec->n_points; i++)
        net[i] = spec->point_loads[i] + net[i];
    if (status == END_FORCES_NON_FINITE)
        return status;
    if (spec->coupled != NULL)
        for (int64_t i = 0; i < spec->n_coupled; i++) {
            f[i] = net[spec->coupled[i]];
            if (!isfinite(f[i]))
                status = END_FORCES_IMPLAUSIBLE;
        }
    if (low != NULL)
        for (int64_t k = 0; k < n_ends; k++) {
            double m = magnitudes[k];
            low[k] = m < low[k] ? m : low[k];
            high[k] = m > high[k] ? m : high[k];
        }
    return status;
}

void coupled_held_values(int64_t n, const int64_t *dofs, const double *x0, const double *xd, const double *acc,
                         double s, double *q, double *v, double *a)
{
    for (int64_t k = 0; k < n; k++) {
        int64_t d = dofs[k];
        v[k] = xd[d];
        a[k] = acc[d];
        q[k] = x0[d] + xd[d] * s;
    }
}

/* a_{n+1} extrapolated from a_n and the n_before accelerations before it (step.h) */
static ALWAYS_INLINE double guess_acceleration(const StepStates *s, int64_t i)
{
    const double *const *p = s->a_before;
    switch (s->n_before) {
    case 0:
        return s->a[i];
    case 1:
        return 2.0 * s->a[i] - p[0][i];
    case 2:
        return 3.0 * (s->a[i] - p[0][i]) + p[1][i];
    default:
        return 4.0 * (s->a[i] + p[1][i]) - 6.0 * p[0][i] - p[2][i];
    }
}

/* the Newmark update from the guessed end-of-step acceleration; held unknowns take their values, slaved
 * line ends their objects' rigid maps */
static void predict(const ImplicitProblem *problem, const StepStates *s, int64_t n, double dt, const Scheme *scheme,
                    const HeldValues *held)
{
    double g = scheme->gamma, b = scheme->beta;
    for (int64_t i = 0; i < n; i++) {
        double guess = guess_acceleration(s, i);
        s->a_end[i] = guess;
        s->v_end[i] = s->v[i] + dt * ((1.0 - g) * s->a[i] + g * guess);
        s->q_end[i] = s->q[i] + dt * s->v[i] + dt * dt * ((0.5 - b) * s->a[i] + b * guess);
    }
    for (int64_t k = 0; k < held->n; k++) {
        int64_t i = held->index[k];
        s->q_end[i] = held->q[k];
        s->v_end[i] = held->v[k];
        s->a_end[i] = held->a[k];
    }
    slave_ends(problem->border, s->q_end, s->v_end, s->a_end, g / (b * dt), 1.0 / (b * dt * dt));
}

/* q_{n+1−αf}, v_{n+1−αf}, a_{n+1−αm} into the workspace */
static void alpha_levels(const StepStates *s, const Scheme *scheme, Workspace *w)
{
    double af = scheme->alpha_f, am = scheme->alpha_m;
    for (int64_t i = 0; i < w->n; i++) {
        if (af == 0.0) {
            w->qa[i] = s->q_end[i];
            w->va[i] = s->v_end[i];
        } else {
            w->qa[i] = (1.0 - af) * s->q_end[i] + af * s->q[i];
            w->va[i] = (1.0 - af) * s->v_end[i] + af * s->v[i];
        }
        w->aa[i] = (1.0 - am) * s->a_end[i] + am * s->a[i];
    }
    memcpy(w->qe, s->q_end, sizeof(double) * w->n);
}

/* q += α dq with the Newmark-consistent v and a, the slaved line ends back on their rigid maps; returns
 * max |α dq| [m] */
static double correct(const ImplicitProblem *problem, const StepStates *s, const double *dq, int64_t n,
                      double alpha, double dt, const Scheme *scheme)
{
    double cv = scheme->gamma / (scheme->beta * dt);
    double ca = 1.0 / (scheme->beta * dt * dt);
    double size = 0.0;
    for (int64_t i = 0; i < n; i++) {
        double d = alpha * dq[i];
        s->q_end[i] += d;
        s->v_end[i] += cv * d;
        s->a_end[i] += ca * d;
        if (fabs(d) > size)
            size = fabs(d);
    }
    slave_ends(problem->border, s->q_end, s->v_end, s->a_end, cv, ca);
    return size;
}

/* max |R| over the free unknowns, or −1 when one is not finite */
static double free_norm(const ImplicitProblem *problem)
{
    const double *R = problem->work->R;
    double r = 0.0;
    for (int64_t k = 0; k < problem->n_free; k++) {
        double x = fabs(R[problem->free_index[k]]);
        if (!isfinite(x))
            return -1.0;
        if (x > r)
            r = x;
    }
    return r;
}

/* the smallest contraction the stopping rule believes: a first residual that the kept factors reduce by
 * far more than this was mostly what they resolve exactly, and says little of the rate of the corrections
 * after it (RM3's body at the start of its ramp: r1/r0 = 2e-4, while the next corrections contract by
 * 0.05; believed, the step stopped with an error of 3e-6 of the force scale at rtol = 1e-8) */
#define CONTRACTION_FLOOR 0.01

/* what Newton remembers within a step */
typedef struct {
    bool have_factors;   /* work->factors hold usable factors */
    bool pivoted;
    bool fresh;          /* factorised in this step (Newton proper) rather than kept from an earlier one */
    double previous;     /* size of the last correction [m] */
    double r_accepted;   /* residual before the last correction [N] */
    double alpha;        /* the fraction of the last correction still applied */
    int64_t backtracks;
} Newton;

/* one correction from the residual in work->R (factorised first when no factors are held); sets *size.
 * Returns STEP_OK or STEP_SINGULAR. */
static StepStatus newton_correction(const ImplicitProblem *problem, const StepStates *s, double dt,
                                    const Scheme *scheme, Newton *nw, double *size)
{
    Workspace *w = problem->work;
    int64_t kl = problem->lines->bandwidth;
    if (!nw->have_factors) {
        if (factorize_newton(problem->border, kl, w, &nw->pivoted) != 0)
            return STEP_SINGULAR;
        nw->have_factors = true;
        nw->fresh = true;
    }
    for (int64_t i = 0; i < w->n; i++)
        w->R[i] = -w->R[i];
    substitute_newton(problem->border, kl, w, nw->pivoted, w->R, w->dq);
    nw->alpha = 1.0;
    *size = correct(problem, s, w->dq, w->n, 1.0, dt, scheme);
    return STEP_OK;
}

/* Newton's loop of a step (see step.h); returns its status and sets result->iterations/history_length */
static StepStatus newton_loop(const ImplicitProblem *problem, const Scheme *scheme, double dt,
                              const HeldValues *held, const NodalLoads *loads, const StepStates *s,
                              Newton *nw, StepResult *result)
{
    Workspace *w = problem->work;
    double cK = 1.0 - scheme->alpha_f, cC = (1.0 - scheme->alpha_f) * scheme->gamma / (scheme->beta * dt);
    double cM = (1.0 - scheme->alpha_m) / (scheme->beta * dt * dt);
    int64_t it;
    for (it = 0; it <= scheme->max_iterations; it++) {
        alpha_levels(s, scheme, w);
        w->counts[1] += 1;
        bool residual_only = nw->have_factors && scheme->reuse;
        problem_residual(problem, loads, residual_only ? 0.0 : cK, residual_only ? 0.0 : cC,
                         residual_only ? 0.0 : cM);
        double rnorm = free_norm(problem);
        result->iterations = result->history_length = it;
        if (rnorm < 0.0)
            return STEP_NON_FINITE;
        w->history[it] = rnorm;
        double tol = scheme->rtol * force_scale(w->R, held->index, held->n, loads, scheme->force_floor)
                     + scheme->atol;
        if (rnorm <= tol)
            break;
        if (it == scheme->max_iterations)
            return STEP_NOT_CONVERGED;
        if (rnorm >= nw->r_accepted && nw->backtracks < scheme->max_backtracks && nw->alpha > 0.0) {
            /* the last correction did not reduce the residual (a kink of the tension-only law or of the
             * seabed lies in between): take back half of it and look again */
            nw->alpha *= 0.5;
            correct(problem, s, w->dq, w->n, -nw->alpha, dt, scheme);
            nw->backtracks += 1;
            continue;
        }
        if (nw->have_factors && rnorm > 0.1 * nw->r_accepted) {
            /* the kept factors no longer contract fast: refresh them here */
            problem_residual(problem, loads, cK, cC, cM);
            nw->have_factors = false;
        }
        double theta = nw->r_accepted < INFINITY ? rnorm / nw->r_accepted : INFINITY;
        nw->r_accepted = rnorm;
        double size;
        result->history_length = it + 1;
        if (newton_correction(problem, s, dt, scheme, nw, &size) != STEP_OK)
            return STEP_SINGULAR;
        if (nw->fresh && size <= scheme->step_tolerance && size <= 0.1 * nw->previous) {
            it += 1;
            break;
        }
        double rate = theta > CONTRACTION_FLOOR ? theta : CONTRACTION_FLOOR;
        if (!nw->fresh && nw->backtracks == 0 && rate <= 0.1 && rate / (1.0 - rate) * rnorm <= tol) {
            it += 1;
            break;
        }
        if (!scheme->reuse)
            nw->have_factors = false;
        nw->previous = size;
    }
    result->iterations = it;
    result->history_length = it + 1 < scheme->max_iterations + 1 ? it + 1 : scheme->max_iterations + 1;
    return STEP_OK;
}

StepStatus newton_alpha_step(const ImplicitProblem *problem, const Scheme *scheme, double dt,
                             const HeldValues *held, const NodalLoads *loads, const StepStates *states,
                             bool kept, bool kept_pivoted, StepResult *result)
{
    Workspace *w = problem->work;
    Newton nw = {kept && scheme->reuse, kept_pivoted, false, INFINITY, INFINITY, 0.0, 0};
    result->factors_held = false;
    result->pivoted = false;
    predict(problem, states, w->n, dt, scheme, held);
    StepStatus status = newton_loop(problem, scheme, dt, held, loads, states, &nw, result);
    if (status == STEP_NOT_CONVERGED) {
        result->iterations = scheme->max_iterations;
        result->history_length = scheme->max_iterations + 1;
    }
    if (status != STEP_OK)
        return status;
    problem_end_residual(problem, states->q_end, states->v_end, states->a_end);
    result->factors_held = nw.have_factors && scheme->reuse;
    result->pivoted = nw.pivoted;
    return STEP_OK;
}
