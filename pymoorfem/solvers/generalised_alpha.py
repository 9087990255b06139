"""Generalised-α time integration (Chung & Hulbert 1993; Gobat & Grosenbaugh 2001): the scheme's
coefficients, Newton's settings, and the retry of a failed step in halves.

For M ü + F(u, u̇, t) = 0 the method enforces the balance at intermediate times,

    R(u_{n+1−αf}, u̇_{n+1−αf}, ü_{n+1−αm}, t_{n+1−αf}) = 0,    y_{n+1−α} = (1 − α) y_{n+1} + α y_n,

with the Newmark updates u_{n+1} = u_n + Δt u̇_n + Δt²[(½ − β) ü_n + β ü_{n+1}] and
u̇_{n+1} = u̇_n + Δt[(1 − γ) ü_n + γ ü_{n+1}]. From the high-frequency spectral radius ρ∞ ∈ [0, 1]:

    αm = (2ρ∞ − 1)/(ρ∞ + 1),  αf = ρ∞/(ρ∞ + 1),  γ = ½ − αm + αf,  β = ¼(1 − αm + αf)².

The scheme is second-order accurate and unconditionally stable; ρ∞ = 0 (the paper's choice)
annihilates the highest frequencies in one step, ρ∞ = 1 is the trapezoidal rule. Newton solves for
u_{n+1} with the consistent Jacobian (1 − αf)·K + (1 − αf)γ/(βΔt)·C + (1 − αm)/(βΔt²)·M.

The step itself (predictor, Newton, stopping rule) is compiled, with the kernels of the problem it solves:
``newton_alpha_step`` in C (``pymoorfem/kernels/step.c``, called by :meth:`pymoorfem.system.problem.Problem.step`).
This module holds what it is given and what is independent of any problem: :class:`GeneralisedAlpha`
(coefficients and settings) and :func:`advance` (a step that fails is retried as two half steps).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, NamedTuple

import numpy as np

from ..errors import ConvergenceError, ParameterError

__all__ = ["GeneralisedAlpha", "Scheme", "State", "advance"]


class Scheme(NamedTuple):
    """Generalised-α coefficients and Newton's settings for one step, as the compiled step reads them."""

    alpha_m: float
    alpha_f: float
    gamma: float
    beta: float
    rtol: float             # relative tolerance on the residual of the free unknowns [-]
    atol: float             # absolute residual floor [N]
    max_iterations: int
    max_backtracks: int
    reuse: bool             # simplified Newton with kept factors
    step_tolerance: float   # correction size that ends a quadratically converging Newton [m]
    force_floor: float      # smallest force scale of the residual test [N]


@dataclass
class State:
    """Time t [s] and the unknowns q, their rates v and accelerations a; ``frames`` the orientations of
    the rotating objects (row-major 3×3 each) from which their rotation unknowns in q are increments
    (None when there are none); ``internal`` the internal variables of the problem's materials (None when
    it has none), advanced by the problem's step."""

    t: float
    q: np.ndarray
    v: np.ndarray
    a: np.ndarray
    frames: np.ndarray | None = None
    internal: np.ndarray | None = None

    def copy(self) -> "State":
        return State(self.t, self.q.copy(), self.v.copy(), self.a.copy(),
                     None if self.frames is None else self.frames.copy(),
                     None if self.internal is None else self.internal.copy())


class GeneralisedAlpha:
    """The generalised-α scheme for a spectral radius ``rho_inf`` and Newton's settings.

    Parameters
    ----------
    rho_inf : float
        High-frequency spectral radius ρ∞ ∈ [0, 1] (default 0, as in the paper).
    rtol : float
        Newton stops when max|R_free| ≤ rtol·(force scale) + atol.
    atol : float
        Absolute residual floor [N].
    max_iterations : int

    Attributes
    ----------
    reuse_jacobian : bool
        Simplified Newton: keep the factorised Jacobian of the first iterate (and of the step before,
        of the same Δt) while Newton contracts by 10 per correction (default); False factorises at
        every iteration (exact Newton, for convergence studies).
    max_backtracks : int
        Halvings of a correction that does not reduce the residual.
    max_halvings : int
        How often :func:`advance` halves a step whose Newton fails.
    last_iterations : int
        Newton iterations of the last step (set by the step).
    """

    max_backtracks = 8
    max_halvings = 6

    def __init__(self, rho_inf: float = 0.0, rtol: float = 1e-8, atol: float = 0.0, max_iterations: int = 25):
        if not (0.0 <= rho_inf <= 1.0):
            raise ParameterError("rho_inf", rho_inf, "a spectral radius in [0, 1]")
        if not rtol >= 0 or not atol >= 0 or (rtol == 0 and atol == 0):
            raise ParameterError("rtol/atol", (rtol, atol), "non-negative tolerances, not both zero")
        if int(max_iterations) != max_iterations or max_iterations < 1:
            raise ParameterError("max_iterations", max_iterations, "an integer >= 1")
        self.rho_inf = float(rho_inf)
        self.alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0)
        self.alpha_f = rho_inf / (rho_inf + 1.0)
        self.gamma = 0.5 - self.alpha_m + self.alpha_f
        self.beta = 0.25 * (1.0 - self.alpha_m + self.alpha_f) ** 2
        self.rtol = float(rtol)
        self.atol = float(atol)
        self.max_iterations = int(max_iterations)
        self.reuse_jacobian = True
        self.last_iterations = 0
        self.last_halvings = 0

    def scheme(self, step_tolerance: float, force_floor: float) -> Scheme:
        """The coefficients and settings of one step; ``step_tolerance`` [m] and ``force_floor`` [N] come
        from the problem (an element's length and load)."""
        return Scheme(float(self.alpha_m), float(self.alpha_f), float(self.gamma), float(self.beta),
                      float(self.rtol), float(self.atol), int(self.max_iterations), int(self.max_backtracks),
                      bool(self.reuse_jacobian), float(step_tolerance), float(force_floor))


def advance(step: Callable[[State, float], State], state: State, dt: float, integrator: GeneralisedAlpha) -> State:
    """``step(state, dt)`` once, or, when its Newton fails, as two half steps, recursively down to
    dt/2^max_halvings (a stiff, short-lived event such as a line slapping the seabed).

    Raises the first ConvergenceError when even the smallest steps fail (NaNError is never retried).
    ``integrator.last_iterations`` sums the iterations of every step taken; ``last_halvings`` is the
    depth reached."""
    if not (dt > 0 and math.isfinite(dt)):
        raise ParameterError("dt", dt, "a positive, finite time step [s]")
    integrator.last_halvings = 0
    return _advance(step, state, dt, integrator, 0)


def _advance(step, state, dt, integrator, depth):
    try:
        return step(state, dt)
    except ConvergenceError:
        if depth >= integrator.max_halvings:
            raise
    return halve(step, state, dt, integrator, depth)


def halve(step: Callable[[State, float], State], state: State, dt: float, integrator: GeneralisedAlpha,
          depth: int = 0) -> State:
    """After ``step(state, dt)`` failed at halving depth ``depth`` (below ``max_halvings``): the step as two
    half steps, each as :func:`advance` takes it. ``integrator.last_iterations`` sums their iterations."""
    integrator.last_halvings = max(integrator.last_halvings, depth + 1)
    mid = _advance(step, state, 0.5 * dt, integrator, depth + 1)
    iterations = integrator.last_iterations
    end = _advance(step, mid, dt - 0.5 * dt, integrator, depth + 1)
    integrator.last_iterations += iterations
    return end
