"""Static equilibrium: one strategy for a single line and for a whole mooring system.

1. **Warm start** (optional): when the start is crude and the material is tension-only, the energy
   descent can settle in a folded local minimum; a problem that resists compression (the Saint
   Venant–Kirchhoff law, within ~0.1 % of the tension-only equilibrium of a hanging line) is solved
   first and its equilibrium taken as the start.
2. **Damped Newton** (:func:`pymoorfem.solvers.newton.damped_newton`) from the start.
3. **Dynamic relaxation** when Newton fails (slack or buoyant lines, whose tangent has no transverse
   stiffness): implicit time steps from rest with everything held that is held, until the unknowns stop
   moving or ``t_max`` passes; then Newton again from where the system settled. A state the relaxation
   reached whose residual is within 1e-3 of the force scale is accepted (with a warning) when Newton
   still fails from it: a slack line resting on the seabed.
4. **Fold check** (optional): a converged line that turns back on itself is reported, not returned.

The solver sees algebra only: a static problem (the protocol of :mod:`pymoorfem.solvers.newton`), and
optional callables for the warm start, the relaxation step and the fold check.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..errors import ConvergenceError
from ..limits import Deadline
from .generalised_alpha import State
from .newton import NewtonOptions, damped_newton

__all__ = ["StaticResult", "solve_static", "relax"]

log = logging.getLogger(__name__)


@dataclass
class StaticResult:
    """The equilibrium q, Newton's iterations (warm start included), and whether relaxation was used
    (``relaxed``) and accepted without a converged Newton (``settled_only``)."""

    q: np.ndarray
    iterations: int
    relaxed: bool = False
    settled_only: bool = False


def relax(step: Callable[[State, float], State], q0, free, t_max: float, dt: float,
          deadline: Deadline | None = None) -> np.ndarray:
    """Implicit dynamics from rest at q0 with steps of ``dt`` [s] up to ``t_max`` [s], until the largest
    speed of the free unknowns stays below 1e-6 m/s for two steps; returns the positions reached.
    ConvergenceError when the ``deadline`` passes first."""
    state = State(0.0, np.array(q0, dtype=float), np.zeros_like(q0), np.zeros_like(q0))
    previous = np.inf
    t = 0.0
    while t < t_max:
        _check_deadline(deadline, f"the dynamic relaxation (at t = {t:g} s of {t_max:g} s)")
        state = step(state, dt)
        state.t = 0.0  # held objects stay where they are
        t += dt
        speed = float(np.max(np.abs(state.v[free]))) if np.any(free) else 0.0
        if speed < 1e-6 and previous < 1e-6:
            break
        previous = speed
    return state.q


def _check_deadline(deadline: Deadline | None, where: str) -> None:
    if deadline is not None and deadline.expired():
        raise ConvergenceError(f"the static solve took longer than its wall-time limit of {deadline.seconds:g} s "
                               f"(option pmf_static_wall_time), in {where}")


class _Timed:
    """A static problem whose every linearisation first checks a deadline (ConvergenceError once past)."""

    def __init__(self, problem, deadline: Deadline, what: str):
        self._problem, self._deadline, self._what = problem, deadline, what
        self.free = problem.free

    def linearize(self, q, shift):
        _check_deadline(self._deadline, f"{self._what}, in a Newton iteration")
        return self._problem.linearize(q, shift)

    def solve(self, J, rhs):
        return self._problem.solve(J, rhs)

    def force_scale(self, R):
        return self._problem.force_scale(R)

    def merit(self, q):
        return self._problem.merit(q)


def solve_static(problem, q0, options: NewtonOptions = NewtonOptions(), *, warm_start=None,
                 relax_step=None, relax_time: float = 120.0, relax_dt: float = 0.25, is_folded=None,
                 what: str = "static equilibrium", wall_time: float | None = None) -> StaticResult:
    """The equilibrium of ``problem`` (the protocol of :func:`damped_newton`) from ``q0``.

    Parameters
    ----------
    warm_start : problem or None
        A problem with the same unknowns that resists compression, solved first (step 1).
    relax_step : callable (State, dt) -> State, or None
        One implicit step with everything held (step 3); None: no relaxation.
    relax_time, relax_dt : float
        Relaxation span and step [s].
    is_folded : callable q -> bool, or None
        The fold check (step 4).
    what : str
        Names the problem in messages (a file path).
    wall_time : float or None
        A limit on the wall time of the whole solve [s] (checked between Newton solves and at every
        relaxation step); ConvergenceError when it passes.
    """
    deadline = None if wall_time is None else Deadline(wall_time)
    if deadline is not None:
        problem = _Timed(problem, deadline, what)
        warm_start = None if warm_start is None else _Timed(warm_start, deadline, what)
    iterations = 0
    start = np.array(q0, dtype=float)
    if warm_start is not None:
        first = damped_newton(warm_start, start, options)
        start, iterations = first.q, first.iterations
    try:
        result = damped_newton(problem, start, options)
        out = StaticResult(result.q, iterations + result.iterations)
    except ConvergenceError as exc:
        if relax_step is None:
            raise
        log.info("%s: static Newton failed (%s); relaxing dynamically", what, exc)
        _check_deadline(deadline, f"{what}, after Newton failed")
        settled = relax(relax_step, start, problem.free, relax_time, relax_dt, deadline)
        out = _after_relaxation(problem, settled, options, what)
    if is_folded is not None and is_folded(out.q):
        raise ConvergenceError("static Newton converged to a folded configuration (the line turns back on "
                               "itself); start from initial='catenary' or 'straight'", residual_history=[])
    return out


def _after_relaxation(problem, q, options, what) -> StaticResult:
    try:
        result = damped_newton(problem, q, options)
        return StaticResult(result.q, result.iterations, relaxed=True)
    except ConvergenceError as exc:
        R, _ = problem.linearize(q, 0.0)
        residual = float(np.max(np.abs(R[problem.free]))) if np.any(problem.free) else 0.0
        if residual <= 1e-3 * problem.force_scale(R):
            log.warning("%s: static equilibrium found by dynamic relaxation only (residual %.2e N); the line "
                        "is slack where it rests on the seabed", what, residual)
            return StaticResult(q, -1, relaxed=True, settled_only=True)
        raise ConvergenceError(f"{what}: no static equilibrium found (Newton and dynamic relaxation failed; set "
                               f"TmaxIC 0 to start from the initial shape)",
                               residual_history=exc.residual_history) from exc
