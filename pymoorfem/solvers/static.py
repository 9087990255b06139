"""Static equilibrium: one strategy for a single line and for a whole mooring system.

1. **Warm start**: a tension-only line started in compression (straight between ends closer than its
   length, a neutrally buoyant or weightless line whose catenary is degenerate) has no stiffness at all:
   the energy descent unfolds it one element per iteration, or settles in a folded local minimum. Problems
   with the same unknowns that resist compression (the Saint Venant–Kirchhoff law, within ~0.1 % of the
   tension-only equilibrium of a hanging line; first, for a start in compression, with the lines as long
   as their chords, so that the start is stress-free) are solved in turn, each from the last one's
   equilibrium, and the last equilibrium taken as the start (``warm_start_first``); otherwise they are
   the second attempt, after Newton from the start fails. A stage that fails is skipped.
2. **Damped Newton** (:func:`pymoorfem.solvers.newton.damped_newton`) from the start.
3. **Dynamic relaxation** when Newton fails (slack or buoyant lines, whose tangent has no transverse
   stiffness): implicit time steps from rest with everything held that is held, until the unknowns stop
   moving, ``t_max`` passes or a step fails; then Newton again from where the system settled. A state
   the relaxation reached whose residual is within 1e-3 of the force scale is accepted (with a warning)
   when Newton still fails from it: a slack line resting on the seabed.

A wall-time limit (``wall_time``, the option ``pmf_static_wall_time``) is checked at every Newton
linearisation and relaxation step; past it the solve stops with :class:`StaticTimeLimit`.
4. **Fold check** (optional): a converged line that turns back on itself is reported, not returned.

The solver sees algebra only: a static problem (the protocol of :mod:`pymoorfem.solvers.newton`), and
optional callables for the warm start, the relaxation step and the fold check.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..errors import ConvergenceError, NaNError
from ..limits import Deadline
from .generalised_alpha import State
from .newton import NewtonOptions, damped_newton

__all__ = ["StaticResult", "StaticSettings", "StaticTimeLimit", "solve_static", "relax"]

log = logging.getLogger(__name__)

#: relaxation steps that succeed in a row before the step doubles (up to its largest)
GROW_AFTER = 4


@dataclass
class StaticResult:
    """The equilibrium q, Newton's iterations (warm start included), and whether relaxation was used
    (``relaxed``) and accepted without a converged Newton (``settled_only``)."""

    q: np.ndarray
    iterations: int
    relaxed: bool = False
    settled_only: bool = False


class StaticTimeLimit(ConvergenceError):
    """The static solve took longer than its wall-time limit."""


def _check_deadline(deadline: Deadline | None, where: str) -> None:
    if deadline is not None and deadline.expired():
        raise StaticTimeLimit(f"the static solve took longer than its wall-time limit of {deadline.seconds:g} s "
                              f"(option pmf_static_wall_time), in {where}")


class _Timed:
    """A static problem whose every linearisation first checks a deadline (StaticTimeLimit once past)."""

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


def relax(step: Callable[[State, float], State], q0, free, t_max: float, dt: float,
          deadline: Deadline | None = None, dt_max: float | None = None,
          settled: Callable[[np.ndarray], bool] | None = None, check_every: int = 20) -> np.ndarray:
    """Implicit dynamics from rest at q0 with steps of ``dt`` [s] up to ``t_max`` [s], with kinetic
    damping (Barnes 1977): whenever Σ|v|² over the free unknowns falls, a peak of kinetic energy has just
    been passed (a swinging pendulum at the bottom of its arc), and the motion restarts from rest there.
    Stops when the largest speed stays below 1e-6 m/s for two steps, or when a step fails; returns the
    positions reached. StaticTimeLimit when the ``deadline`` passes first.

    With ``dt_max`` > ``dt`` the step doubles after every :data:`GROW_AFTER` steps that succeed, up to
    ``dt_max``, and a step that fails is tried again at half the size, down to ``dt`` (a floating body on
    slack lines swings with periods of many minutes: steps of seconds follow it once its first plunge is
    over). ``settled(q)``, called every ``check_every`` steps, stops the relaxation when it answers True
    (a Newton from q converges)."""
    state = State(0.0, np.array(q0, dtype=float), np.zeros_like(q0), np.zeros_like(q0))
    previous_speed = np.inf
    previous_energy = 0.0
    t, h, dt_max = 0.0, dt, dt if dt_max is None else max(dt, dt_max)
    steps = successes = 0
    while t < t_max:
        _check_deadline(deadline, f"the dynamic relaxation (at t = {t:g} s of {t_max:g} s)")
        try:
            new = step(state, h)
        except StaticTimeLimit:
            raise
        except (ConvergenceError, NaNError, np.linalg.LinAlgError) as exc:
            if h > dt:
                h, successes = max(0.5 * h, dt), 0
                continue
            log.info("dynamic relaxation stopped at t = %.3g s: %s", t, exc)
            break
        state = new
        state.t = 0.0  # held objects stay where they are
        t += h
        steps, successes = steps + 1, successes + 1
        if successes >= GROW_AFTER and h < dt_max:
            h, successes = min(2.0 * h, dt_max), 0
        v = state.v[free]
        speed = float(np.max(np.abs(v))) if v.size else 0.0
        if speed < 1e-6 and previous_speed < 1e-6:
            break
        previous_speed = speed
        energy = float(v @ v)
        if energy < previous_energy:
            state = State(0.0, state.q, np.zeros_like(state.q), np.zeros_like(state.q))
            energy = 0.0
        previous_energy = energy
        if settled is not None and steps % check_every == 0 and settled(state.q):
            log.info("dynamic relaxation: Newton converges from the state at t = %.4g s", t)
            break
    return state.q


@dataclass(frozen=True)
class StaticSettings:
    """The settings of :func:`solve_static`.

    Attributes
    ----------
    newton : NewtonOptions
        Tolerances and limits of every Newton solve.
    warm_start_first : bool
        Solve the warm start before the first Newton (a start in compression), or only when Newton from
        ``q0`` fails.
    relax_time, relax_dt : float
        Relaxation span and step [s].
    relax_dt_max : float or None
        The largest relaxation step [s]: steps grow from ``relax_dt`` up to it (:func:`relax`).
    what : str
        Names the problem in messages (a file path).
    wall_time : float or None
        A limit on the wall time of the whole solve [s]; StaticTimeLimit when it passes.
    """

    newton: NewtonOptions = NewtonOptions()
    warm_start_first: bool = True
    relax_time: float = 120.0
    relax_dt: float = 0.25
    relax_dt_max: float | None = None
    what: str = "static equilibrium"
    wall_time: float | None = None


def solve_static(problem, q0, settings: StaticSettings = StaticSettings(), *, warm_start=None, relax_step=None,
                 relax_settled=None, is_folded=None) -> StaticResult:
    """The equilibrium of ``problem`` (the protocol of :func:`damped_newton`) from ``q0``.

    Parameters
    ----------
    settings : StaticSettings
        Newton's options, the order of the stages, the relaxation's span and steps, the wall-time limit.
    warm_start : callable () -> sequence of problems, or None
        Makes the problems with the same unknowns that resist compression, solved in turn (step 1);
        called only when they are needed.
    relax_step : callable (State, dt) -> State, or None
        One implicit step with everything held (step 3); None: no relaxation.
    relax_settled : callable q -> bool, or None
        Stops the relaxation early when it answers True (:func:`relax`).
    is_folded : callable q -> bool, or None
        The fold check (step 4).
    """
    options, what = settings.newton, settings.what
    deadline = None if settings.wall_time is None else Deadline(settings.wall_time)
    if deadline is not None:
        problem = _Timed(problem, deadline, what)
        if warm_start is not None:
            stages = warm_start
            warm_start = lambda: [_Timed(p, deadline, what) for p in stages()]  # noqa: E731
    start = np.array(q0, dtype=float)
    iterations = 0
    if warm_start is not None and settings.warm_start_first:
        start, iterations = _warm_start(warm_start(), start, options, what)
    out, failure = _try_newton(problem, start, options, iterations)
    if out is None and warm_start is not None and not settings.warm_start_first:
        log.info("%s: static Newton failed (%s); trying again from a compression-resisting warm start",
                 what, failure)
        warm, iterations = _warm_start(warm_start(), start, options, what)
        out, _ = _try_newton(problem, warm, options, iterations)
        if out is None:
            start = warm
    if out is None:
        if relax_step is None:
            raise failure
        log.info("%s: static Newton failed (%s); relaxing dynamically", what, failure)
        _check_deadline(deadline, f"{what}, after Newton failed")
        settled = relax(relax_step, start, problem.free, settings.relax_time, settings.relax_dt, deadline,
                        dt_max=settings.relax_dt_max, settled=relax_settled)
        out = _after_relaxation(problem, settled, options, what)
    if is_folded is not None and is_folded(out.q):
        raise ConvergenceError("static Newton converged to a folded configuration (the line turns back on "
                               "itself); start from initial='catenary' or 'straight'", residual_history=[])
    return out


def _try_newton(problem, q0, options, iterations: int) -> tuple[StaticResult | None, ConvergenceError | None]:
    """Newton from ``q0``: (its result, with ``iterations`` added, None), or (None, why it failed); a
    StaticTimeLimit is raised, not returned."""
    try:
        result = damped_newton(problem, q0, options)
    except StaticTimeLimit:
        raise
    except ConvergenceError as exc:
        return None, exc
    return StaticResult(result.q, iterations + result.iterations), None


def _warm_start(stages, q0, options, what) -> tuple[np.ndarray, int]:
    """The equilibrium of the last compression-resisting stage, each solved from the one before (a stage
    that does not converge is skipped), and the iterations they took."""
    q = np.array(q0, dtype=float)
    iterations = 0
    for k, stage in enumerate(stages):
        result, failure = _try_newton(stage, q, options, iterations)
        if result is None:
            log.info("%s: compression-resisting warm start %d did not converge (%s); skipped", what, k + 1, failure)
            continue
        q, iterations = result.q, result.iterations
    return q, iterations


def _after_relaxation(problem, q, options, what) -> StaticResult:
    result, failure = _try_newton(problem, q, options, 0)
    if result is not None:
        return StaticResult(result.q, result.iterations, relaxed=True)
    R, _ = problem.linearize(q, 0.0)
    residual = float(np.max(np.abs(R[problem.free]))) if np.any(problem.free) else 0.0
    if residual <= 1e-3 * problem.force_scale(R):
        log.warning("%s: static equilibrium found by dynamic relaxation only (residual %.2e N); the line "
                    "is slack where it rests on the seabed", what, residual)
        return StaticResult(q, -1, relaxed=True, settled_only=True)
    raise ConvergenceError(f"{what}: no static equilibrium found (Newton and dynamic relaxation failed; set "
                           f"TmaxIC 0 to start from the initial shape)",
                           residual_history=failure.residual_history) from failure
