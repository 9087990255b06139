"""Newton's method for the algebraic problems of pymoorfem, seen only through a small protocol.

A problem provides (all arrays over its n unknowns):

* ``linearize(q, shift) -> (R, J)``: the residual R(q) (entries of constrained unknowns hold their
  reactions and are ignored) and a Jacobian ∂R/∂q + shift·M in the problem's own matrix format;
* ``solve(J, rhs) -> dq``: J⁻¹ rhs with dq = 0 on constrained unknowns (raises ``numpy.linalg.LinAlgError``
  when J is singular);
* ``free``: a boolean mask of the unconstrained unknowns;
* ``force_scale(R) -> float``: the size of the forces in play, for relative tolerances;
* ``merit(q) -> float or None``: a function that decreases along good steps (the total potential
  energy for conservative problems), or None to use ½|R|².

:func:`damped_newton` is Newton with a Levenberg–Marquardt shift J + μM: μ = 0 (plain, quadratically
convergent Newton) whenever steps are accepted, raised when a step fails to decrease the merit or J is
singular. A tension-free start, whose tangent has no transverse stiffness, needs exactly this (physics
notes: plain Newton and load stepping both fail there).

With the energy as merit, a step that would climb it (R·dq > 0, an indefinite tangent) is not tried;
a rejected step gets a watchdog (one more Newton step from the trial point, accepted when the two
together descend: a line swinging about an end, whose tangent step stretches it) and then halvings
along its direction, before the shift is raised.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, field

import numpy as np

from ..errors import ConvergenceError, NaNError, ParameterError

__all__ = ["NewtonOptions", "NewtonResult", "damped_newton", "check_finite"]

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class NewtonOptions:
    """Tolerances and limits of Newton's method.

    Attributes
    ----------
    rtol : float        converged when max|R_free| ≤ rtol·force_scale + atol
    atol : float        absolute residual floor [N]
    max_iterations : int
    shift0 : float      first Levenberg–Marquardt shift μ when plain Newton fails [1/s²]
    """

    rtol: float = 1e-10
    atol: float = 0.0
    max_iterations: int = 200
    shift0: float = 1.0

    def __post_init__(self):
        if not (self.rtol >= 0 and self.atol >= 0 and (self.rtol > 0 or self.atol > 0)):
            raise ParameterError("rtol/atol", (self.rtol, self.atol), "non-negative tolerances, not both zero")
        if int(self.max_iterations) != self.max_iterations or self.max_iterations < 1:
            raise ParameterError("max_iterations", self.max_iterations, "an integer >= 1")
        if not self.shift0 > 0:
            raise ParameterError("shift0", self.shift0, "a positive shift")


@dataclass
class NewtonResult:
    q: np.ndarray
    residual: np.ndarray
    iterations: int
    residual_history: list = field(default_factory=list)


def check_finite(array, what: str, time=None):
    if not np.all(np.isfinite(array)):
        raise NaNError(f"non-finite value in {what}", time=time)


#: plain Newton steps the watchdog may take past a rejected step when the merit is ½|R|² (the water moves:
#: no energy), whose first steps from a near-solution of a stiff line can raise |R| by 10³ before it falls
WATCHDOG_STEPS_RESIDUAL = 6


def damped_newton(problem, q0, options: NewtonOptions = NewtonOptions()) -> NewtonResult:
    """Solve R(q) = 0 on the free unknowns from ``q0`` (constrained entries of ``q0`` are kept)."""
    q = np.array(q0, dtype=float)
    free = problem.free
    history = []
    shift = 0.0
    merit_of = problem.merit
    energy = merit_of(q) is not None

    def merit(qq, RR):
        m = merit_of(qq)
        return 0.5 * float(RR[free] @ RR[free]) if m is None else m

    R, J = problem.linearize(q, shift)
    check_finite(R, "the static residual")
    current = merit(q, R)
    for it in range(options.max_iterations):
        rnorm = float(np.max(np.abs(R[free]))) if np.any(free) else 0.0
        history.append(rnorm)
        tol = options.rtol * problem.force_scale(R) + options.atol
        if rnorm <= tol:
            return _polish(problem, q, R, J if shift == 0.0 else problem.linearize(q, 0.0)[1], it, history)
        if rnorm <= 1000.0 * tol and len(history) > 6 and min(history[-6:-1]) <= 1.5 * rnorm:
            # stagnating within a factor 1000 of the tolerance: the round-off floor of the residual of a
            # fine mesh or a stiff line with large coordinates (K·ε·|x|) has been reached
            log.debug("static Newton stopped at its round-off floor, |R| = %.3e (tolerance %.3e)", rnorm, tol)
            return NewtonResult(q, R, it, history)
        try:
            dq = problem.solve(J, -R)
            singular = not np.all(np.isfinite(dq))
        except np.linalg.LinAlgError:
            singular = True
        # with the energy as merit, a step that climbs it at first (R·dq > 0: the tangent is indefinite,
        # e.g. a line in compression) is not tried: the shift is raised until the step descends
        uphill = energy and not singular and float(R[free] @ dq[free]) > 0.0
        if not (singular or uphill):
            q_trial = q + dq
            R_trial, J_trial = problem.linearize(q_trial, 0.0)
            if np.all(np.isfinite(R_trial)):
                trial = merit(q_trial, R_trial)
                r_trial = float(np.max(np.abs(R_trial[free])))
                if energy:  # descend the potential energy: never climb to a saddle
                    accept = trial <= current + 1e-12 * abs(current)
                else:
                    accept = trial < current or r_trial <= 0.5 * rnorm
                if not accept:
                    # the watchdog: a step along the tangent of a rotation (a line swinging about an end)
                    # stretches the stiff axial direction and is rejected however good its direction;
                    # one Newton step from the trial point takes the stretch back out (with ½|R|² as the
                    # merit, in moving water, up to WATCHDOG_STEPS_RESIDUAL). Accept them all when they
                    # descend together.
                    second = (q_trial, R_trial, J_trial, trial)
                    for _ in range(1 if energy else WATCHDOG_STEPS_RESIDUAL):
                        second = _watchdog(problem, *second[:3], merit)
                        if second is None:
                            break
                        if second[3] <= current + 1e-12 * abs(current):
                            q_trial, R_trial, J_trial, trial = second
                            accept = True
                            break
                alpha = 1.0
                while not accept and energy and alpha > 0.2:
                    alpha *= 0.5
                    q_trial = q + alpha * dq
                    R_trial, J_trial = problem.linearize(q_trial, 0.0)
                    if not np.all(np.isfinite(R_trial)):
                        break
                    trial = merit(q_trial, R_trial)
                    accept = trial <= current + 1e-12 * abs(current)
                if accept:
                    q, R, current = q_trial, R_trial, trial
                    shift = 0.0 if shift <= options.shift0 * 1e-6 else shift / 3.0
                    J = J_trial if shift == 0.0 else problem.linearize(q, shift)[1]
                    continue
        shift = options.shift0 if shift == 0.0 else 4.0 * shift
        log.debug("Newton step rejected at iteration %d; shift -> %.3e", it, shift)
        R, J = problem.linearize(q, shift)
    raise ConvergenceError(f"static Newton did not converge in {options.max_iterations} iterations",
                           residual_history=history)


def _watchdog(problem, q, R, J, merit):
    """One plain Newton step from q (residual R, tangent J, the last linearisation): (q₂, R₂, J₂, merit₂),
    or None when it is singular or not finite. Leaves the problem linearised at q₂."""
    try:
        dq = problem.solve(J, -R)
    except np.linalg.LinAlgError:
        return None
    if not np.all(np.isfinite(dq)):
        return None
    q2 = q + dq
    R2, J2 = problem.linearize(q2, 0.0)
    if not np.all(np.isfinite(R2)):
        return None
    return q2, R2, J2, merit(q2, R2)


def _polish(problem, q, R, J, iterations, history, max_extra=2):
    """Two plain (unshifted) Newton steps past the tolerance.

    The residual cannot see an error along the softest modes of a cable (its transverse stiffness
    N/L can be 10⁷ times smaller than its axial one), and a Levenberg–Marquardt-shifted last step
    leaves such an error behind. Plain Newton steps remove it; they are kept unless they make the
    residual grow beyond its round-off level.
    """
    free = problem.free
    rnorm = history[-1]
    for _ in range(max_extra):
        try:
            dq = problem.solve(J, -R)
        except np.linalg.LinAlgError:
            break
        q_new = q + dq
        R_new, J_new = problem.linearize(q_new, 0.0)
        r_new = float(np.max(np.abs(R_new[free]))) if np.any(free) else 0.0
        if not np.isfinite(r_new) or r_new > 2.0 * rnorm:
            break
        q, R, J, rnorm = q_new, R_new, J_new, r_new
        iterations += 1
        history.append(rnorm)
    return NewtonResult(q, R, iterations, history)
