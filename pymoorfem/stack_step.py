"""One generalised-α step of a stack of cables whose end nodes are prescribed, compiled whole.

This is :meth:`pymoorfem.solvers.generalised_alpha.GeneralisedAlpha.step` (same predictor, balance at
the α-levels, Newton with the factorised Jacobian of the first iterate reused while it contracts by
10, halving back-tracks, the residual and correction-size tests) for the one problem where the
Python loop costs more than the arithmetic: the lines of a mooring system with every end on a fixed,
coupled or body point (a host's coupled step, every 10 ms or so). Everything between the predictor
and the converged state is one compiled call, assembly (:func:`pymoorfem.physics.cable.assemble_cables`)
and banded LU included. Problems with other unknowns (free points) take the Python loop.

``tests/system/test_compiled_step.py`` checks that both give the same states.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .errors import ConvergenceError, NaNError
from .fem.banded import band_constrain, band_factor_nopivot, band_factor_pivot, band_substitute
from .physics.cable import CableStack, assemble_cables
from .solvers.generalised_alpha import GeneralisedAlpha, State

__all__ = ["CompiledStackStep"]

#: status codes of :func:`_alpha_step`
OK, NOT_CONVERGED, NON_FINITE, SINGULAR = 0, 1, 2, 3


@njit(cache=True, error_model="numpy")
def _factorize(mat, work, ipiv, constrained, zero, kl):
    """LU of the Jacobian with the prescribed rows/columns replaced by the identity: (status, pivoted)."""
    work[:, :] = mat
    band_constrain(work, zero, constrained, kl, kl)
    if band_factor_nopivot(work, kl, kl) == 0:
        return 0, False
    work[:, :] = mat
    band_constrain(work, zero, constrained, kl, kl)
    if band_factor_pivot(work, kl, kl, ipiv) != 0:
        return 1, True
    return 0, True


@njit(cache=True, error_model="numpy")
def _alpha_step(q0, v0, a0, dt, qc, vc, ac, a_prev, extrapolate, kept, kept_pivoted, q1, v1, a1,
                am, af, g, b, rtol, atol, max_iterations, max_backtracks, reuse,
                cidx, constrained, free_idx, element_load, xtol,
                elements, conn, phi, dphi, wr, Jn, par, cx, cy, curves, cur_z, cur_u, kl,
                mat, work, ipiv, zero, qa, va, aa, R, dq, history, counts,
                end_elements, end_conn, end_dphi, end_wr, end_Jn, R_end):
    """:func:`_newton` and, when it converged, the residual at the end nodes of the new state in
    ``R_end`` (entries of other nodes are partial sums): the lines' end reactions."""
    out = _newton(q0, v0, a0, dt, qc, vc, ac, a_prev, extrapolate, kept, kept_pivoted, q1, v1, a1,
                  am, af, g, b, rtol, atol, max_iterations, max_backtracks, reuse,
                  cidx, constrained, free_idx, element_load, xtol,
                  elements, conn, phi, dphi, wr, Jn, par, cx, cy, curves, cur_z, cur_u, kl,
                  mat, work, ipiv, zero, qa, va, aa, R, dq, history, counts)
    if out[0] == OK:
        assemble_cables(q1.reshape(-1, 3), v1.reshape(-1, 3), a1.reshape(-1, 3), end_elements, end_conn, phi,
                        end_dphi, end_wr, end_Jn, par, cx, cy, curves, cur_z, cur_u, 0.0, 0.0, 0.0, False, R_end,
                        mat, kl, kl)
    return out


@njit(cache=True, error_model="numpy")
def _newton(q0, v0, a0, dt, qc, vc, ac, a_prev, extrapolate, kept, kept_pivoted, q1, v1, a1,
            am, af, g, b, rtol, atol, max_iterations, max_backtracks, reuse,
            cidx, constrained, free_idx, element_load, xtol,
            elements, conn, phi, dphi, wr, Jn, par, cx, cy, curves, cur_z, cur_u, kl,
            mat, work, ipiv, zero, qa, va, aa, R, dq, history, counts):
    """Advance (q0, v0, a0) by dt into (q1, v1, a1).

    ``kept``: ``work`` holds the factors of an earlier step with the same dt and scheme (pivoted or not),
    used as the first iterate's. The predicted end-of-step acceleration is a0 (the same-acceleration
    predictor) or, with ``extrapolate``, 2 a0 − ``a_prev`` (linear in time from the step before, of the
    same dt); q and v are predicted from it by the Newmark updates. ``counts[0]``
    is incremented per factorisation, ``counts[1]`` per residual evaluation. Returns (status,
    iterations, history length, factors held, pivoted)."""
    n = q0.size
    for i in range(n):
        guess = 2.0 * a0[i] - a_prev[i] if extrapolate else a0[i]
        a1[i] = guess
        v1[i] = v0[i] + dt * ((1.0 - g) * a0[i] + g * guess)
        q1[i] = q0[i] + dt * v0[i] + dt * dt * ((0.5 - b) * a0[i] + b * guess)
    for k in range(cidx.size):
        i = cidx[k]
        q1[i] = qc[k]
        v1[i] = vc[k]
        a1[i] = ac[k]
    cK = 1.0 - af
    cC = (1.0 - af) * g / (b * dt)
    cM = (1.0 - am) / (b * dt * dt)
    cv = g / (b * dt)
    ca = 1.0 / (b * dt * dt)
    previous = np.inf
    r_accepted = np.inf
    backtracks = 0
    alpha = 0.0
    have_dq = False
    have_F = kept and reuse
    pivoted = kept_pivoted
    fresh = False  # factorised in this step (Newton proper) rather than kept from an earlier one
    x = qa.reshape(-1, 3)
    xv = va.reshape(-1, 3)
    xa = aa.reshape(-1, 3)
    for it in range(max_iterations + 1):
        for i in range(n):
            if af == 0.0:
                qa[i] = q1[i]
                va[i] = v1[i]
            else:
                qa[i] = (1.0 - af) * q1[i] + af * q0[i]
                va[i] = (1.0 - af) * v1[i] + af * v0[i]
            aa[i] = (1.0 - am) * a1[i] + am * a0[i]
        want = (not have_F) or (not reuse)
        counts[1] += 1
        assemble_cables(x, xv, xa, elements, conn, phi, dphi, wr, Jn, par, cx, cy, curves, cur_z, cur_u,
                        cK, cC, cM, want, R, mat, kl, kl)
        rnorm = 0.0
        for k in range(free_idx.size):
            r = abs(R[free_idx[k]])
            if not np.isfinite(r):
                return NON_FINITE, it, it, False, False
            if r > rnorm:
                rnorm = r
        history[it] = rnorm
        scale = element_load
        for k in range(cidx.size):
            r = abs(R[cidx[k]])
            if r > scale:
                scale = r
        if rnorm <= rtol * scale + atol:
            return OK, it, it + 1, have_F, pivoted
        if it == max_iterations:
            break
        if rnorm >= r_accepted and backtracks < max_backtracks and have_dq:
            # the last correction did not reduce the residual (a kink of the tension-only law or of the
            # seabed lies in between): take back half of it and look again
            alpha *= 0.5
            for i in range(n):
                d = -alpha * dq[i]
                q1[i] += d
                v1[i] += cv * d
                a1[i] += ca * d
            backtracks += 1
            continue
        if reuse and have_F and rnorm > 0.1 * r_accepted:
            # the factors of an earlier iterate no longer contract fast: refresh them here
            assemble_cables(x, xv, xa, elements, conn, phi, dphi, wr, Jn, par, cx, cy, curves, cur_z, cur_u,
                            cK, cC, cM, True, R, mat, kl, kl)
            have_F = False
        # contraction of the residual by the last correction (0 before the first one)
        theta = rnorm / r_accepted if r_accepted < np.inf else np.inf
        r_accepted = rnorm
        if not have_F:
            status, pivoted = _factorize(mat, work, ipiv, constrained, zero, kl)
            counts[0] += 1
            if status != 0:
                return SINGULAR, it, it + 1, False, False
            have_F = True
            fresh = True
        for i in range(n):
            dq[i] = 0.0 if constrained[i] else -R[i]
        band_substitute(work, kl, kl, ipiv, pivoted, dq)
        have_dq = True
        alpha = 1.0
        dq_norm = 0.0
        for i in range(n):
            d = dq[i]
            q1[i] += d
            v1[i] += cv * d
            a1[i] += ca * d
            if abs(d) > dq_norm:
                dq_norm = abs(d)
        if fresh and dq_norm <= xtol and dq_norm <= 0.1 * previous:
            # Newton contracts quadratically: what remains is of the order of this correction's square
            return OK, it + 1, it + 1, have_F, pivoted
        if not fresh and backtracks == 0 and theta <= 0.1 \
                and theta / (1.0 - theta) * rnorm <= rtol * scale + atol:
            # kept factors contract linearly, by theta per correction: the residual after this one is
            # about theta·rnorm, and the corrections still to come sum to theta/(1 − theta)·rnorm, which
            # is within the tolerance (the stopping rule of simplified Newton iterations, Hairer &
            # Wanner IV.8, with the residual for the error)
            return OK, it + 1, it + 1, have_F, pivoted
        previous = dq_norm
    return NOT_CONVERGED, max_iterations, max_iterations + 1, False, False


class CompiledStackStep:
    """The compiled generalised-α step of a :class:`CableStack` with the nodes ``constrained`` prescribed.

    ``prescribed(t) -> (q, v, a)`` gives the constrained unknowns' values at t (in ``constrained``
    order); ``element_load`` [N] is the force floor of the convergence test (as ``force_scale``) and
    ``step_tolerance`` [m] the correction size that ends a quadratically converging Newton.

    With ``keep_factors`` (the default) the factorised Jacobian of one step starts the next step of the
    same dt, and is refreshed, as within a step, when a correction does not reduce the residual by 10:
    a coupled run at a host's fixed step then factorises a few times per hundred steps. The converged
    states are those of the Python loop to its tolerance; :meth:`reset` forgets the factors (after a
    jump of the state, and when a state is saved or restored, so that a continuation from a saved state
    repeats bit for bit).
    """

    keep_factors = True
    #: predict a step's acceleration by linear extrapolation from the two before it (same dt), rather
    #: than the same-acceleration predictor of the Python loop: the first residual is smaller
    extrapolate = True

    def __init__(self, stack: CableStack, constrained: np.ndarray, prescribed, element_load: float,
                 step_tolerance: float):
        self.stack = stack
        n = stack.n_dof
        self.constrained = np.zeros(n, dtype=bool)
        self.constrained[constrained] = True
        self.cidx = np.flatnonzero(self.constrained)
        self.free_idx = np.flatnonzero(~self.constrained)
        self.prescribed = prescribed
        self.element_load = float(element_load)
        self.step_tolerance = float(step_tolerance)
        self.mat = stack.new_matrix()
        self.work = stack.new_matrix()
        self.ipiv = np.zeros(n, dtype=np.int64)
        self.zero = np.zeros(n)
        self._scratch = [np.empty(n) for _ in range(4)]   # qa, va, aa and dq
        self._R = np.empty(n)
        self._history = np.empty(1)
        self._kept = None  # (dt, scheme, pivoted) of the factors held in ``work``
        self._last = None  # (dt, scheme), start and end accelerations of the last step
        #: factorisations and residual evaluations since construction (for benchmarks)
        self.counts = np.zeros(2, dtype=np.int64)
        #: the residual at the lines' end nodes of ``end_state``, the last state returned [N]
        self.end_R = np.zeros(n)
        self.end_state = None
        self._const = self._constants(0)

    def reset(self):
        """Forget the factors and the accelerations kept from earlier steps."""
        self._kept = None
        self._last = None
        self.end_state = None

    def _constants(self, max_iterations: int) -> tuple:
        """The kernel's arguments that stay from step to step (built again when the history grows)."""
        s = self.stack
        if self._history.size < max_iterations + 1:
            self._history = np.empty(max_iterations + 1)
        return (self.cidx, self.constrained, self.free_idx, self.element_load, self.step_tolerance,
                s._elements, s._conn, s._phi, s._dphi, s._wr, s._Jn, s._par, s._cx, s._cy, s._curves,
                s._cur_z, s._cur_u, s.bandwidth, self.mat, self.work, self.ipiv, self.zero, *self._scratch[:3],
                self._R, self._scratch[3], self._history, self.counts, s._end_elements, s._end_conn, s._end_dphi, s._end_wr,
                s._end_Jn, self.end_R)

    def step(self, integrator: GeneralisedAlpha, state: State, dt: float) -> State:
        """Advance ``state`` by ``dt`` [s] with the scheme and Newton settings of ``integrator``."""
        t1 = state.t + dt
        qc, vc, ac = self.prescribed(t1)
        n = self.stack.n_dof
        q1, v1, a1 = np.empty(n), np.empty(n), np.empty(n)
        if self._history.size < integrator.max_iterations + 1:
            self._const = self._constants(integrator.max_iterations)
        reuse = bool(integrator.reuse_jacobian)
        key = (float(dt), integrator.alpha_m, integrator.alpha_f)
        kept = self.keep_factors and reuse and self._kept is not None and self._kept[0] == key
        last = self._last
        # right after the last step, of the same dt: extrapolate the acceleration linearly
        extrapolate = self.extrapolate and last is not None and last[0] == key and state.a is last[2]
        status, iterations, nh, held, pivoted = _alpha_step(
            state.q, state.v, state.a, float(dt), qc, vc, ac, last[1] if extrapolate else state.a,
            extrapolate, kept, kept and self._kept[1], q1, v1, a1,
            integrator.alpha_m, integrator.alpha_f, integrator.gamma, integrator.beta, integrator.rtol,
            integrator.atol, integrator.max_iterations, integrator.max_backtracks, reuse, *self._const)
        self._kept = (key, bool(pivoted)) if held and self.keep_factors else None
        self._last = (key, state.a, a1) if status == OK else None
        integrator.last_iterations = int(iterations)
        if status == OK:
            self.end_state = State(t1, q1, v1, a1)
            return self.end_state
        if status == NON_FINITE:
            raise NaNError("non-finite residual in a generalised-α step", time=t1)
        if status == SINGULAR:
            raise np.linalg.LinAlgError("singular line Jacobian")
        raise ConvergenceError("generalised-α Newton did not converge",
                               residual_history=list(self._history[:nh]), time=t1)
