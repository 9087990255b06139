"""The implicit problem of a mooring system: its residual, its tangent, the condensation of the border of
object unknowns, and THE generalised-α Newton step, compiled whole.

Unknowns (:class:`pymoorfem.system.dofmap.DofMap`): the stacked nodal positions of the lines (one banded
block per line), then a border of object unknowns (3 per free point). Line ends are *held*: either
prescribed (they follow a fixed, coupled or body point; their values at the end of a step are given as
data) or slaved to an object (they move with a free point). The Newton matrix of the lines with their
ends held is factorised once (banded LU); each object's unknowns are then coupled to it through the
Schur complement of the slaved ends, a small dense matrix (:mod:`pymoorfem.system.border`).

A step (:func:`newton_alpha_step`) is the generalised-α method of Chung & Hulbert (1993):

* predictor: the Newmark update from a guessed end-of-step acceleration, a_{n+1} = 2a_n − a_{n−1}
  (linear extrapolation from the step before, of the same Δt) or a_n when there is no such step;
* the balance is enforced at q_{n+1−αf}, v_{n+1−αf}, a_{n+1−αm} by Newton on q_{n+1}, with the combined
  Jacobian (1 − αf)K + (1 − αf)γ/(βΔt) C + (1 − αm)/(βΔt²) M;
* simplified Newton: the factors of the first iterate (or of an earlier step of the same Δt) are kept
  while the residual contracts by 10 per correction, refreshed otherwise; a correction that does not
  reduce the residual is halved (up to ``max_backtracks`` times), which carries Newton over the kinks
  of tension-only laws and seabed contact;
* stopping rule: the residual of the free unknowns is within rtol·(force scale) + atol; or, right
  after a correction from fresh factors that is below ``step_tolerance`` and ten times smaller than
  the one before, Newton is quadratic and what is left is of the order of its square; or, with kept
  factors contracting linearly by θ ≤ 0.1, the corrections still to come sum to θ/(1 − θ)·|R|
  (Hairer & Wanner IV.8), within the tolerance.

The same kernels give the static Newton its residual, tangent and solve (:class:`Problem`).
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from ..errors import ConvergenceError, NaNError
from ..physics.cable import CableStack
from ..physics.cable_kernel import NodalState, assemble_cables
from ..solvers.compiled import CompiledCall, as_vector
from ..solvers.generalised_alpha import GeneralisedAlpha, State
from .border import Border, Workspace, factorize_newton, object_terms, substitute_newton

__all__ = ["Problem", "StaticView", "Border", "HeldValues", "NodalLoads", "Lines"]

#: status codes of :func:`newton_alpha_step`
OK, NOT_CONVERGED, NON_FINITE, SINGULAR = 0, 1, 2, 3


class Lines(NamedTuple):
    """The stacked cables as the kernels read them (:class:`pymoorfem.physics.cable.CableStack`)."""

    mesh: object
    sections: object
    water: object
    end_mesh: object
    bandwidth: int


class HeldValues(NamedTuple):
    """The prescribed line unknowns and their values at the end of a step (1-D float64 arrays, C order,
    as :class:`~pymoorfem.system.dofmap.DofMap` and :class:`~pymoorfem.system.line.LineProblem` make them)."""

    index: np.ndarray   # (m,) int64
    q: np.ndarray       # (m,) [m]
    v: np.ndarray       # (m,) [m/s]
    a: np.ndarray       # (m,) [m/s²]


class NodalLoads(NamedTuple):
    """Forces applied to free unknowns (a line's force end), taken at t_{n+1−αf} for a step (1-D float64
    arrays, C order)."""

    index: np.ndarray   # (m,) int64
    force: np.ndarray   # (m,) [N]


# ---------------------------------------------------------------------------------- residual, tangent
@njit(cache=True, inline="always", error_model="numpy")
def _residual(lines, border, loads, coefficients, work):
    """Residual (and, with non-zero coefficients, the tangent) at the state in work.qa/va/aa."""
    nl = work.matrix.shape[1]
    state = NodalState(work.qa[:nl].reshape(-1, 3), work.va[:nl].reshape(-1, 3), work.aa[:nl].reshape(-1, 3))
    assemble_cables(state, lines.mesh, lines.sections, lines.water, coefficients, work.R, work.matrix,
                    lines.bandwidth)
    if border.object_dof.size > 0:
        want = coefficients[0] != 0.0 or coefficients[1] != 0.0 or coefficients[2] != 0.0
        object_terms(work.qa, work.va, work.aa, work.R, border, lines.water, coefficients[1], coefficients[2],
                      want, work.object_jac)
    for k in range(loads.index.size):
        work.R[loads.index[k]] -= loads.force[k]


@njit(cache=True, inline="always", error_model="numpy")
def _force_scale(R, prescribed_index, loads, floor):
    """The largest support reaction or applied load, or the load on one element [N]."""
    scale = floor
    for k in range(prescribed_index.size):
        scale = max(scale, abs(R[prescribed_index[k]]))
    for k in range(loads.force.size):
        scale = max(scale, abs(loads.force[k]))
    return scale if scale > 0.0 else 1.0


# ---------------------------------------------------------------------------------- the step
@njit(cache=True, inline="always", error_model="numpy")
def _predict(start, a_guess, dt, scheme, held, end):
    """The Newmark update from the guessed end-of-step acceleration; held unknowns take their values."""
    q0, v0, a0 = start
    q1, v1, a1 = end
    g, b = scheme.gamma, scheme.beta
    for i in range(q0.size):
        a1[i] = a_guess[i]
        v1[i] = v0[i] + dt * ((1.0 - g) * a0[i] + g * a_guess[i])
        q1[i] = q0[i] + dt * v0[i] + dt * dt * ((0.5 - b) * a0[i] + b * a_guess[i])
    for k in range(held.index.size):
        i = held.index[k]
        q1[i] = held.q[k]
        v1[i] = held.v[k]
        a1[i] = held.a[k]


@njit(cache=True, inline="always", error_model="numpy")
def _alpha_levels(start, end, scheme, work):
    """q_{n+1−αf}, v_{n+1−αf}, a_{n+1−αm} into the workspace."""
    q0, v0, a0 = start
    q1, v1, a1 = end
    af, am = scheme.alpha_f, scheme.alpha_m
    for i in range(q0.size):
        if af == 0.0:
            work.qa[i] = q1[i]
            work.va[i] = v1[i]
        else:
            work.qa[i] = (1.0 - af) * q1[i] + af * q0[i]
            work.va[i] = (1.0 - af) * v1[i] + af * v0[i]
        work.aa[i] = (1.0 - am) * a1[i] + am * a0[i]


@njit(cache=True, inline="always", error_model="numpy")
def _correct(end, dq, alpha, dt, scheme):
    """q += α dq with the Newmark-consistent v and a; returns max |α dq|."""
    q1, v1, a1 = end
    cv = scheme.gamma / (scheme.beta * dt)
    ca = 1.0 / (scheme.beta * dt * dt)
    size = 0.0
    for i in range(q1.size):
        d = alpha * dq[i]
        q1[i] += d
        v1[i] += cv * d
        a1[i] += ca * d
        size = max(size, abs(d))
    return size


@njit(cache=True, inline="always", error_model="numpy")
def _free_norm(R, free_index):
    """max |R| over the free unknowns, or −1 when one is not finite."""
    r = 0.0
    for k in range(free_index.size):
        x = abs(R[free_index[k]])
        if not np.isfinite(x):
            return -1.0
        r = max(r, x)
    return r


@njit(cache=True, error_model="numpy")
def newton_alpha_step(scheme, dt, lines, border, held, loads, free_index, start, a_guess, end, work, kept):
    """Advance ``start`` = (q0, v0, a0) by dt into ``end`` = (q1, v1, a1) (see the module docstring).

    ``kept`` = (held, pivoted): ``work.factors`` holds the factors of an earlier step of the same dt and
    scheme. On success the residual at the lines' end nodes of the new state goes to ``work.R_end`` (the
    end reactions). Returns (status, iterations, history length, factors held, pivoted)."""
    kl = lines.bandwidth
    _predict(start, a_guess, dt, scheme, held, end)
    coefficients = ((1.0 - scheme.alpha_f), (1.0 - scheme.alpha_f) * scheme.gamma / (scheme.beta * dt),
                    (1.0 - scheme.alpha_m) / (scheme.beta * dt * dt))
    none = (0.0, 0.0, 0.0)
    have_F = kept[0] and scheme.reuse
    pivoted = kept[1]
    fresh = False          # factorised in this step (Newton proper) rather than kept from an earlier one
    previous = np.inf      # size of the last correction
    r_accepted = np.inf    # residual before the last correction
    backtracks = 0
    alpha = 0.0
    converged = False
    it = 0
    scale = 1.0
    for it in range(scheme.max_iterations + 1):
        _alpha_levels(start, end, scheme, work)
        work.counts[1] += 1
        _residual(lines, border, loads, none if (have_F and scheme.reuse) else coefficients, work)
        rnorm = _free_norm(work.R, free_index)
        if rnorm < 0.0:
            return NON_FINITE, it, it, False, False
        work.history[it] = rnorm
        scale = _force_scale(work.R, held.index, loads, scheme.force_floor)
        tol = scheme.rtol * scale + scheme.atol
        if rnorm <= tol:
            converged = True
            break
        if it == scheme.max_iterations:
            break
        if rnorm >= r_accepted and backtracks < scheme.max_backtracks and alpha > 0.0:
            # the last correction did not reduce the residual (a kink of the tension-only law or of the
            # seabed lies in between): take back half of it and look again
            alpha *= 0.5
            _correct(end, work.dq, -alpha, dt, scheme)
            backtracks += 1
            continue
        if have_F and rnorm > 0.1 * r_accepted:
            # the kept factors no longer contract fast: refresh them here
            _residual(lines, border, loads, coefficients, work)
            have_F = False
        theta = rnorm / r_accepted if r_accepted < np.inf else np.inf
        r_accepted = rnorm
        if not have_F:
            status, pivoted = factorize_newton(work, border, kl)
            if status != 0:
                return SINGULAR, it, it + 1, False, False
            have_F = True
            fresh = True
        for i in range(work.R.size):
            work.R[i] = -work.R[i]
        substitute_newton(work, pivoted, border, kl, work.R, work.dq)
        alpha = 1.0
        size = _correct(end, work.dq, 1.0, dt, scheme)
        if fresh and size <= scheme.step_tolerance and size <= 0.1 * previous:
            it += 1
            converged = True
            break
        if not fresh and backtracks == 0 and theta <= 0.1 and theta / (1.0 - theta) * rnorm <= tol:
            it += 1
            converged = True
            break
        if not scheme.reuse:
            have_F = False
        previous = size
    if not converged:
        return NOT_CONVERGED, scheme.max_iterations, scheme.max_iterations + 1, False, False
    q1, v1, a1 = end
    nl = work.matrix.shape[1]
    state = NodalState(q1[:nl].reshape(-1, 3), v1[:nl].reshape(-1, 3), a1[:nl].reshape(-1, 3))
    assemble_cables(state, lines.end_mesh, lines.sections, lines.water, none, work.R_end, work.matrix, kl)
    return OK, it, min(it + 1, scheme.max_iterations + 1), have_F and scheme.reuse, pivoted


@njit(cache=True, error_model="numpy")
def _end_residual(q, v, a, lines, work):
    nl = work.matrix.shape[1]
    state = NodalState(q[:nl].reshape(-1, 3), v[:nl].reshape(-1, 3), a[:nl].reshape(-1, 3))
    assemble_cables(state, lines.end_mesh, lines.sections, lines.water, (0.0, 0.0, 0.0), work.R_end,
                    work.matrix, lines.bandwidth)


# ---------------------------------------------------------------------------------- the Python face
class Problem:
    """The cables of a :class:`CableStack` and the objects of a :class:`Border`, as one implicit problem.

    Parameters
    ----------
    stack : CableStack
    prescribed : array of int
        The line unknowns given as data at each step (3 per line end on a fixed, coupled or body point).
    border : Border or None
        The free objects and the line ends slaved to them.
    loaded : array of int
        The free line unknowns that carry an applied force (a line's force end).
    element_load : float
        The force floor of the residual test [N] (the weight of one element).
    step_tolerance : float
        Correction size that ends a quadratically converging Newton [m].
    """

    def __init__(self, stack: CableStack, prescribed, border: Border | None = None, loaded=(),
                 element_load: float = 1.0, step_tolerance: float = 0.0):
        self.stack = stack
        self.lines = Lines(stack.mesh, stack.sections, stack.water, stack.end_mesh, stack.bandwidth)
        self.border = border if border is not None else Border(
            np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0), np.zeros((0, 3)),
            np.zeros(0))
        nl = stack.n_dof
        n_obj = self.border.object_dof.size
        self.n = nl + 3 * n_obj
        self.prescribed = np.asarray(prescribed, dtype=np.int64)
        self.loaded = np.asarray(loaded, dtype=np.int64)
        held = np.zeros(nl, dtype=bool)
        held[self.prescribed] = True
        for s in self.border.slaved_dof:
            held[s:s + 3] = True
        self.free = np.ones(self.n, dtype=bool)
        self.free[:nl] = ~held
        self.free_index = np.flatnonzero(self.free)
        self.constrained_index = np.flatnonzero(~self.free)
        self.element_load = float(element_load)
        self.step_tolerance = float(step_tolerance)
        ns3 = 3 * self.border.slaved_dof.size
        self.work = Workspace(stack.new_matrix(), stack.new_matrix(), np.zeros(nl, np.int64), held,
                              np.zeros(self.n), np.zeros(self.n), np.zeros(self.n), np.zeros(self.n),
                              np.zeros(self.n), np.zeros(1), np.zeros(2, np.int64), np.zeros((n_obj, 3, 3)),
                              np.zeros((ns3, nl)), np.zeros((3 * n_obj, 3 * n_obj)), np.zeros(3 * n_obj, np.int64),
                              np.zeros(3 * n_obj), np.zeros(nl))
        self._no_loads = NodalLoads(self.loaded, np.zeros(self.loaded.size))
        self._kept = None     # (dt, αm, αf, pivoted) of the factors held in work.factors
        self._last = None     # ((dt, αm, αf), a_n, a_{n+1}) of the last step
        #: the state whose end reactions ``work.R_end`` holds
        self.end_state = None
        self._newton_alpha_step = CompiledCall(newton_alpha_step)
        self._end_residual = CompiledCall(_end_residual)

    @property
    def counts(self) -> np.ndarray:
        """Factorisations and residual evaluations since construction (for benchmarks)."""
        return self.work.counts

    def forget(self):
        """Forget the factors and accelerations kept from earlier steps (after a jump of the state, and
        when a state is saved or restored, so that a continuation repeats bit for bit)."""
        self._kept = None
        self._last = None
        self.end_state = None

    # ------------------------------------------------------------------ dynamics
    def step(self, integrator: GeneralisedAlpha, state: State, dt: float, held: HeldValues,
             loads: NodalLoads | None = None) -> State:
        """One generalised-α step of ``dt`` [s] from ``state``; ``held`` gives the prescribed unknowns
        at t + dt, ``loads`` the applied forces at t + (1 − αf) dt. Sets ``integrator.last_iterations``.
        Raises ConvergenceError, NaNError or numpy.linalg.LinAlgError (singular Jacobian)."""
        if self.work.history.size < integrator.max_iterations + 1:
            self.work = self.work._replace(history=np.zeros(integrator.max_iterations + 1))
            self._newton_alpha_step = CompiledCall(newton_alpha_step)
        dt = float(dt)
        key = (dt, integrator.alpha_m, integrator.alpha_f)
        kept = integrator.reuse_jacobian and self._kept is not None and self._kept[0] == key
        q0, v0, a0 = as_vector(state.q), as_vector(state.v), as_vector(state.a)
        last = self._last
        if last is not None and last[0] == key and state.a is last[2]:
            a_guess = 2.0 * a0 - last[1]   # linear in time from the step before, of the same dt
        else:
            a_guess = a0
        n = self.n
        q1, v1, a1 = np.empty(n), np.empty(n), np.empty(n)
        loads = self._no_loads if loads is None else loads
        status, iterations, nh, factors_held, pivoted = self._newton_alpha_step(
            integrator.scheme(self.step_tolerance, self.element_load), dt, self.lines, self.border, held, loads,
            self.free_index, (q0, v0, a0), a_guess, (q1, v1, a1), self.work, (kept, kept and self._kept[1]))
        self._kept = (key, bool(pivoted)) if factors_held else None
        integrator.last_iterations = int(iterations)
        t1 = state.t + dt
        if status == OK:
            self._last = (key, a0, a1)
            self.end_state = State(t1, q1, v1, a1)
            return self.end_state
        self._last = None
        if status == NON_FINITE:
            raise NaNError("non-finite residual in a generalised-α step", time=t1)
        if status == SINGULAR:
            raise np.linalg.LinAlgError("singular line Jacobian")
        raise ConvergenceError("generalised-α Newton did not converge",
                               residual_history=list(self.work.history[:nh]), time=t1)

    def end_residual(self, state: State) -> np.ndarray:
        """The residual at the lines' end nodes of ``state`` [N] (other entries are partial sums)."""
        if self.end_state is not state:
            self._end_residual(as_vector(state.q), as_vector(state.v), as_vector(state.a), self.lines, self.work)
            self.end_state = state
        return self.work.R_end

    # ------------------------------------------------------------------ residual, tangent, solve
    def residual(self, q, v, a, coefficients=(1.0, 0.0, 0.0), loads: NodalLoads | None = None) -> np.ndarray:
        """R(q, v, a) (a copy) and, with non-zero ``coefficients`` = (c_K, c_C, c_M), the tangent
        c_K K + c_C C + c_M M for :meth:`solve`."""
        w = self.work
        w.qa[:] = q
        w.va[:] = v
        w.aa[:] = a
        _residual(self.lines, self.border, self._no_loads if loads is None else loads,
                  tuple(float(c) for c in coefficients), w)
        return w.R.copy()

    def tangent(self, q, v, a, coefficients=(1.0, 0.0, 0.0), loads: NodalLoads | None = None):
        """The residual and the combined tangent c_K K + c_C C + c_M M at (q, v, a), as copies:
        (R (n,), the lines' band matrix (2·kl + kl + 1, n_line_dof) in LAPACK band storage with
        kl = ku = ``stack.bandwidth`` (held rows and columns included, nothing condensed), and the free
        objects' own 3×3 blocks (n_objects, 3, 3)). The residual of line ends slaved to an object is
        already moved onto the object's rows, as the step sees it."""
        R = self.residual(q, v, a, coefficients, loads)
        return R, self.work.matrix.copy(order="F"), self.work.object_jac.copy()

    def static_residual(self, q, shift: float = 0.0, loads: NodalLoads | None = None) -> np.ndarray:
        """R(q) of the static problem (no velocity, no acceleration) and the tangent K + shift·M."""
        zero = np.zeros(self.n)
        return self.residual(q, zero, zero, (1.0, 0.0, float(shift)), loads)

    def solve(self, rhs) -> np.ndarray:
        """J⁻¹ rhs with the tangent of the last :meth:`residual` (held unknowns get 0, slaved line ends
        move with their objects)."""
        status, pivoted = factorize_newton(self.work, self.border, self.lines.bandwidth)
        if status != 0:
            raise np.linalg.LinAlgError("singular tangent")
        dq = np.zeros(self.n)
        substitute_newton(self.work, pivoted, self.border, self.lines.bandwidth, np.ascontiguousarray(rhs, dtype=float), dq)
        self._kept = None  # these factors are not a step's
        return dq

    def force_scale(self, R, loads=None) -> float:
        """The largest support reaction or applied load, or the load on one element [N]."""
        return float(_force_scale(R, self.prescribed, self._no_loads if loads is None else loads,
                                  self.element_load))

    def potential_energy(self, q, loads=None) -> float:
        """Σ cable potential (strain, body force, seabed) − Σ f₀·x of the objects − Σ applied loads·q [J]:
        the merit of the static Newton when the water is still."""
        e = 0.0
        for cable, o in zip(self.stack.cables, self.stack.node_offsets):
            e += cable.potential_energy(q[3 * o:3 * o + cable.n_dof].reshape(-1, 3))
        for u, f in zip(self.border.object_dof, self.border.load):
            e -= float(f @ q[u:u + 3])
        if loads is not None and loads.index.size:
            e -= float(loads.force @ q[loads.index])
        return e


class StaticView:
    """The static problem R(q) = 0 of a :class:`Problem` (with optional applied loads), in the protocol
    of :func:`pymoorfem.solvers.newton.damped_newton`: the merit is the potential energy when the water
    is still (the problem is then conservative), else ½|R|²."""

    def __init__(self, problem: Problem, loads: NodalLoads | None = None):
        self.problem = problem
        self.loads = loads
        self.free = problem.free
        water = problem.lines.water
        self.conservative = not np.any(water.current_velocity)

    def linearize(self, q, shift):
        return self.problem.static_residual(q, shift, self.loads), None

    def solve(self, J, rhs):
        return self.problem.solve(rhs)

    def force_scale(self, R):
        return self.problem.force_scale(R, self.loads)

    def merit(self, q):
        return self.problem.potential_energy(q, self.loads) if self.conservative else None
