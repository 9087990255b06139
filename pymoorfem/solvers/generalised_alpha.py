"""Generalised-α time integration (Chung & Hulbert 1993; Gobat & Grosenbaugh 2001) with Newton.

For M ü + F(u, u̇, t) = 0 the method enforces the balance at intermediate times,

    R(u_{n+1−αf}, u̇_{n+1−αf}, ü_{n+1−αm}, t_{n+1−αf}) = 0,    y_{n+1−α} = (1 − α) y_{n+1} + α y_n,

with the Newmark updates u_{n+1} = u_n + Δt u̇_n + Δt²[(½ − β) ü_n + β ü_{n+1}] and
u̇_{n+1} = u̇_n + Δt[(1 − γ) ü_n + γ ü_{n+1}]. From the high-frequency spectral radius ρ∞ ∈ [0, 1]:

    αm = (2ρ∞ − 1)/(ρ∞ + 1),  αf = ρ∞/(ρ∞ + 1),  γ = ½ − αm + αf,  β = ¼(1 − αm + αf)².

The scheme is second-order accurate and unconditionally stable; ρ∞ = 0 (the paper's choice)
annihilates the highest frequencies in one step, ρ∞ = 1 is the trapezoidal rule. Newton solves for
u_{n+1} with the consistent Jacobian (1 − αf)·K + (1 − αf)γ/(βΔt)·C + (1 − αm)/(βΔt²)·M; a correction
that does not reduce the residual is halved (up to 8 times), which carries Newton over the kinks of
tension-only laws and seabed contact.

The integrator sees a problem through four members (it never sees physics):
``prescribe(t, q, v, a)`` overwrites the constrained unknowns with their prescribed motion;
``linearize(t, q, v, a, cK, cC, cM) -> (R, J)``; ``solve(J, rhs) -> dq``; ``free`` (mask) and
``force_scale(R)``; optionally ``factorize(J) -> F`` and ``substitute(F, rhs) -> dq`` (with a
``want_matrix`` keyword on ``linearize``) to reuse a factorisation within a step; optionally ``step_tolerance``, a correction size below which a Newton
correction that is also ten times smaller than the one before ends the step without another
residual evaluation (what remains after it is of the order of its square); optionally
``compiled_step(integrator, state, dt) -> State``, the whole step compiled for that problem with this
integrator's coefficients and settings (it must behave as :meth:`GeneralisedAlpha.step`: same
iterates, ``last_iterations`` set, ConvergenceError/NaNError raised).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ConvergenceError, NaNError, ParameterError

__all__ = ["GeneralisedAlpha", "State"]


@dataclass
class State:
    """Time t [s] and the unknowns q, their rates v and accelerations a."""

    t: float
    q: np.ndarray
    v: np.ndarray
    a: np.ndarray

    def copy(self) -> "State":
        return State(self.t, self.q.copy(), self.v.copy(), self.a.copy())


class GeneralisedAlpha:
    """The generalised-α scheme for a spectral radius ``rho_inf`` and Newton's settings.

    Parameters
    ----------
    rho_inf : float
        High-frequency spectral radius ρ∞ ∈ [0, 1] (default 0, as in the paper).
    rtol : float
        Newton stops when max|R_free| ≤ rtol·force_scale(R) + atol.
    atol : float
        Absolute residual floor [N].
    max_iterations : int
    """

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
        self.last_iterations = 0

    max_backtracks = 8
    max_halvings = 6
    #: reuse the factorised Jacobian of the first iterate of a step while Newton contracts by 10 per
    #: iteration (the Jacobian barely changes within a step); needs ``factorize``/``substitute`` on the
    #: problem and ``want_matrix`` in its ``linearize``
    reuse_jacobian = True

    def advance(self, problem, state: State, dt: float) -> State:
        """Advance by ``dt`` [s]; a step whose Newton fails is retried as two half steps, down to
        dt/2⁶ (a stiff, short-lived event such as a line slapping the seabed). Raises the first
        ConvergenceError when even the smallest steps fail; NaNError is never retried."""
        self.last_halvings = 0
        return self._advance(problem, state, dt, 0)

    def _advance(self, problem, state, dt, depth):
        try:
            return self.step(problem, state, dt)
        except ConvergenceError:
            if depth >= self.max_halvings:
                raise
        self.last_halvings = max(self.last_halvings, depth + 1)
        iterations = 0
        mid = self._advance(problem, state, 0.5 * dt, depth + 1)
        iterations += self.last_iterations
        end = self._advance(problem, mid, dt - 0.5 * dt, depth + 1)
        self.last_iterations += iterations
        return end

    @staticmethod
    def _update(q1, v1, a1, dq, g, b, dt):
        q1 += dq
        v1 += (g / (b * dt)) * dq
        a1 += dq / (b * dt * dt)

    def step(self, problem, state: State, dt: float) -> State:
        """Advance ``state`` by ``dt`` [s]; returns the new state (``state`` is not modified)."""
        if not (dt > 0 and np.isfinite(dt)):
            raise ParameterError("dt", dt, "a positive, finite time step [s]")
        compiled = getattr(problem, "compiled_step", None)
        if compiled is not None:
            return compiled(self, state, dt)
        am, af, g, b = self.alpha_m, self.alpha_f, self.gamma, self.beta
        q0, v0, a0 = state.q, state.v, state.a
        t1 = state.t + dt
        # same-acceleration predictor
        a1 = a0.copy()
        v1 = v0 + dt * a0
        q1 = q0 + dt * v0 + 0.5 * dt * dt * a0
        problem.prescribe(t1, q1, v1, a1)
        cK = 1.0 - af
        cC = (1.0 - af) * g / (b * dt)
        cM = (1.0 - am) / (b * dt * dt)
        ta = state.t + (1.0 - af) * dt
        free_index = getattr(problem, "free_index", None)
        if free_index is None:
            free_index = np.flatnonzero(problem.free)
        xtol = getattr(problem, "step_tolerance", 0.0)
        previous = np.inf
        r_accepted = np.inf
        backtracks = 0
        alpha = 0.0
        dq = None
        history = []
        reuse = self.reuse_jacobian and hasattr(problem, "factorize")
        F = None
        for it in range(self.max_iterations + 1):
            if af == 0.0:  # ρ∞ = 0: the balance is taken at t_{n+1} itself
                qa, va = q1, v1
            else:
                qa = (1.0 - af) * q1 + af * q0
                va = (1.0 - af) * v1 + af * v0
            aa = (1.0 - am) * a1 + am * a0
            if reuse:
                R, J = problem.linearize(ta, qa, va, aa, cK, cC, cM, want_matrix=F is None)
            else:
                R, J = problem.linearize(ta, qa, va, aa, cK, cC, cM)
            rnorm = float(np.max(np.abs(R[free_index]))) if free_index.size else 0.0
            if not np.isfinite(rnorm):
                raise NaNError("non-finite residual in a generalised-α step", time=t1)
            history.append(rnorm)
            if rnorm <= self.rtol * problem.force_scale(R) + self.atol:
                self.last_iterations = it
                return State(t1, q1, v1, a1)
            if it == self.max_iterations:
                break
            if rnorm >= r_accepted and backtracks < self.max_backtracks and dq is not None:
                # the last correction did not reduce the residual (a kink of the tension-only law or of
                # the seabed lies in between): take back half of it and look again
                alpha *= 0.5
                self._update(q1, v1, a1, -alpha * dq, g, b, dt)
                backtracks += 1
                continue
            if reuse and F is not None and rnorm > 0.1 * r_accepted:
                # the factorised Jacobian of an earlier iterate no longer contracts fast: refresh it here
                R, J = problem.linearize(ta, qa, va, aa, cK, cC, cM, want_matrix=True)
                F = None
            r_accepted = rnorm
            if reuse:
                if F is None:
                    F = problem.factorize(J)
                dq = problem.substitute(F, -R)
            else:
                dq = problem.solve(J, -R)
            alpha = 1.0
            self._update(q1, v1, a1, dq, g, b, dt)
            dq_norm = float(np.max(np.abs(dq)))
            if dq_norm <= xtol and dq_norm <= 0.1 * previous:
                # Newton is contracting quadratically: what remains after this correction is of the
                # order of its square, far below the tolerance, so no residual check is needed
                self.last_iterations = it + 1
                return State(t1, q1, v1, a1)
            previous = dq_norm
        raise ConvergenceError("generalised-α Newton did not converge", residual_history=history, time=t1)
