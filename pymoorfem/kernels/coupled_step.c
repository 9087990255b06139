/* One coupling step in one call (see coupled_step.h). */
#include <math.h>

#include "coupled_step.h"

/* whether Σx + Σẋ of the n coupled DOFs is finite */
static bool motion_finite(int64_t n, const double *x, const double *xd)
{
    double sum_x = 0.0, sum_xd = 0.0;
    for (int64_t i = 0; i < n; i++) {
        sum_x += x[i];
        sum_xd += xd[i];
    }
    return isfinite(sum_x + sum_xd);
}

/* acc = (ẋ − ẋ_prev)/Δt of the n coupled DOFs (as numpy's subtract, then divide) */
static void coupled_accelerations(int64_t n, const double *xd, const double *xd_prev, double dt, double *acc)
{
    for (int64_t i = 0; i < n; i++)
        acc[i] = (xd[i] - xd_prev[i]) / dt;
}

StepStatus coupled_step(const CoupledSystem *system, double *motion, const double *xd_prev, double dt, double s,
                        const StepStates *states, bool kept, bool kept_pivoted, CoupledResult *result,
                        double *forces)
{
    int64_t n = system->n_dof;
    const double *x0 = motion, *xd = motion + n;
    double *acc = motion + 2 * n;
    result->motion_finite = motion_finite(n, x0, xd);
    if (!result->motion_finite)
        return STEP_NON_FINITE;
    coupled_accelerations(n, xd, xd_prev, dt, acc);
    coupled_held_values(system->n_coupled_ends, system->dofs, x0, xd, acc, s, system->held_q,
                        system->held_v, system->held_a);
    StepStatus status = newton_alpha_step(system->problem, system->scheme, dt, system->held, system->loads, states,
                                          kept, kept_pivoted, &result->step);
    if (status == STEP_OK)
        result->forces = line_end_forces(system->end_forces, system->problem->work->R_end, forces, system->low,
                                         system->high);
    return status;
}
