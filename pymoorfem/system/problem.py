"""One generalised-α step of a mooring system's lines and free points, compiled whole.

This is :meth:`pymoorfem.solvers.generalised_alpha.GeneralisedAlpha.step` (same predictor, balance at
the α-levels, Newton with the factorised Jacobian of the first iterate reused while it contracts by
10, halving back-tracks, the residual and correction-size tests) for the one problem where the
Python loop costs more than the arithmetic: the lines of a mooring system with every end on a fixed,
coupled, body or free point (a host's coupled step, every 10 ms or so). Everything between the
predictor and the converged state is one compiled call: assembly
(:func:`pymoorfem.physics.cable.assemble_cables`), the free points' own terms, the banded LU of the
lines and the free points' Schur complement.

Used by :class:`pymoorfem.system.system.System` (every mooring system) and by
:class:`pymoorfem.system.line.LineProblem` when both ends are prescribed (there with the Python loop's own
iterates: no factors kept across steps, the same-acceleration predictor). The Python loop remains for
lines with a force end and whenever ``compiled_step`` is set to None.
``tests/system/test_compiled_step.py`` checks that both give the same states.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from ..errors import ConvergenceError, NaNError
from ..fem.banded import band_constrain, band_factor_nopivot, band_factor_pivot, band_substitute
from ..physics.cable import CableStack, assemble_cables
from ..physics.loads import current_at
from ..solvers.generalised_alpha import GeneralisedAlpha, State

__all__ = ["CompiledStackStep", "FreePoints"]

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
def _point_terms(qa, va, aa, R, nl, slaved, slave_point, pt, cur_z, cur_u, cC, cM, want, pjac):
    """Free points (unknowns nl + 3p…): the residual of their lines' ends moved onto them, then their
    inertia (mass plus added mass), constant load and drag ½ρ CdA |u| u against the current; with
    ``want`` their 3×3 Jacobian blocks c_M M I + c_C ∂(drag)/∂v in ``pjac``.

    ``pt[p]`` = (M [kg], constant load f0 (3) [N], ½ρ CdA [kg/m])."""
    for e in range(slaved.size):
        s = slaved[e]
        u = nl + 3 * slave_point[e]
        for c in range(3):
            R[u + c] += R[s + c]
            R[s + c] = 0.0
    has_current = cur_z.size > 1 or cur_u[0, 0] != 0.0 or cur_u[0, 1] != 0.0 or cur_u[0, 2] != 0.0
    for p in range(pt.shape[0]):
        u = nl + 3 * p
        M = pt[p, 0]
        cd = pt[p, 4]
        for c in range(3):
            R[u + c] += M * aa[u + c] - pt[p, 1 + c]
        if want:
            for c in range(3):
                for d in range(3):
                    pjac[p, c, d] = cM * M if c == d else 0.0
        if cd > 0.0:
            U = (0.0, 0.0, 0.0)
            if has_current:
                U, _ = current_at(qa[u + 2], cur_z, cur_u)
            ur = (U[0] - va[u], U[1] - va[u + 1], U[2] - va[u + 2])
            un = np.sqrt(ur[0] * ur[0] + ur[1] * ur[1] + ur[2] * ur[2])
            for c in range(3):
                R[u + c] -= cd * un * ur[c]
            if want:
                for c in range(3):
                    for d in range(3):
                        dd = un if c == d else 0.0
                        if un > 0.0:
                            dd += ur[c] * ur[d] / un
                        pjac[p, c, d] += cC * cd * dd


@njit(cache=True, error_model="numpy")
def _dense_lu(A, piv):
    """LU with partial pivoting of a small dense matrix, in place. Returns 0, or 1 if singular."""
    n = A.shape[0]
    for k in range(n):
        p = k
        for i in range(k + 1, n):
            if abs(A[i, k]) > abs(A[p, k]):
                p = i
        if A[p, k] == 0.0:
            return 1
        piv[k] = p
        if p != k:
            for j in range(n):
                tmp = A[k, j]
                A[k, j] = A[p, j]
                A[p, j] = tmp
        for i in range(k + 1, n):
            A[i, k] /= A[k, k]
            for j in range(k + 1, n):
                A[i, j] -= A[i, k] * A[k, j]
    return 0


@njit(cache=True, error_model="numpy")
def _dense_solve(A, piv, b):
    """Overwrite b with A⁻¹ b from :func:`_dense_lu`'s factors."""
    n = A.shape[0]
    for k in range(n):
        p = piv[k]
        if p != k:
            tmp = b[k]
            b[k] = b[p]
            b[p] = tmp
    for i in range(n):
        for j in range(i):
            b[i] -= A[i, j] * b[j]
    for i in range(n - 1, -1, -1):
        for j in range(i + 1, n):
            b[i] -= A[i, j] * b[j]
        b[i] /= A[i, i]


@njit(cache=True, error_model="numpy")
def _condense(mat, work, ipiv, pivoted, constrained, kl, slaved, slave_point, pjac, Z, A, Apiv):
    """The free points' Schur complement: Z[j] = −W⁻¹ K[:, b_j] for every slaved line-end unknown b_j
    (W the lines' matrix with their ends held), A = blockdiag(pjac) + Σ K[b, b'] + K[b, :] Z[j'],
    LU-factorised. Returns 0, or 1 if A is singular."""
    nl = mat.shape[1]
    kv = 2 * kl
    ns3 = 3 * slaved.size
    for j in range(ns3):
        b = slaved[j // 3] + j % 3
        z = Z[j]
        z[:] = 0.0
        for i in range(max(0, b - kl), min(nl, b + kl + 1)):
            if not constrained[i]:
                z[i] = -mat[kv + i - b, b]
        band_substitute(work, kl, kl, ipiv, pivoted, z)
    A[:, :] = 0.0
    for p in range(pjac.shape[0]):
        for c in range(3):
            for d in range(3):
                A[3 * p + c, 3 * p + d] = pjac[p, c, d]
    for jr in range(ns3):
        br = slaved[jr // 3] + jr % 3
        rr = 3 * slave_point[jr // 3] + jr % 3
        for jc in range(ns3):
            bc = slaved[jc // 3] + jc % 3
            rc = 3 * slave_point[jc // 3] + jc % 3
            val = mat[kv + br - bc, bc] if abs(br - bc) <= kl else 0.0
            for i in range(max(0, br - kl), min(nl, br + kl + 1)):
                if not constrained[i]:
                    val += mat[kv + br - i, i] * Z[jc, i]
            A[rr, rc] += val
    return _dense_lu(A, Apiv)


@njit(cache=True, error_model="numpy")
def _substitute(work, mat, kl, ipiv, pivoted, constrained, R, dq, slaved, slave_point, Z, A, Apiv, bvec):
    """dq = −J⁻¹ R: the lines' interiors by the banded factors, the free points by their Schur complement
    (the line ends at a free point move with it; prescribed ends stay put)."""
    nl = mat.shape[1]
    kv = 2 * kl
    for i in range(nl):
        dq[i] = 0.0 if constrained[i] else -R[i]
    y = dq[:nl]
    band_substitute(work, kl, kl, ipiv, pivoted, y)
    if bvec.size == 0:
        return
    for r in range(bvec.size):
        bvec[r] = -R[nl + r]
    ns3 = 3 * slaved.size
    for jr in range(ns3):
        br = slaved[jr // 3] + jr % 3
        rr = 3 * slave_point[jr // 3] + jr % 3
        acc = 0.0
        for i in range(max(0, br - kl), min(nl, br + kl + 1)):
            if not constrained[i]:
                acc += mat[kv + br - i, i] * y[i]
        bvec[rr] -= acc
    _dense_solve(A, Apiv, bvec)
    for j in range(ns3):
        dB = bvec[3 * slave_point[j // 3] + j % 3]
        for i in range(nl):
            y[i] += Z[j, i] * dB
    for j in range(ns3):
        y[slaved[j // 3] + j % 3] = bvec[3 * slave_point[j // 3] + j % 3]
    for r in range(bvec.size):
        dq[nl + r] = bvec[r]


@njit(cache=True, error_model="numpy")
def _alpha_step(q0, v0, a0, dt, qc, vc, ac, a_prev, extrapolate, kept, kept_pivoted, q1, v1, a1,
                am, af, g, b, rtol, atol, max_iterations, max_backtracks, reuse,
                cidx, constrained, free_idx, element_load, xtol,
                elements, conn, phi, dphi, wr, Jn, par, cx, cy, curves, cur_z, cur_u, kl,
                mat, work, ipiv, zero, qa, va, aa, R, dq, history, counts,
                slaved, slave_point, pt, pjac, Z, A, Apiv, bvec,
                end_elements, end_conn, end_dphi, end_wr, end_Jn, R_end):
    """Advance (q0, v0, a0) by dt into (q1, v1, a1); when it converged, the residual at the end nodes
    of the new state goes to ``R_end`` (entries of other nodes are partial sums): the end reactions.

    ``kept``: ``work`` holds the factors of an earlier step with the same dt and scheme (pivoted or not),
    used as the first iterate's. The predicted end-of-step acceleration is a0 (the same-acceleration
    predictor) or, with ``extrapolate``, 2 a0 − ``a_prev`` (linear in time from the step before, of the
    same dt); q and v are predicted from it by the Newmark updates. ``counts[0]``
    is incremented per factorisation, ``counts[1]`` per residual evaluation. Returns (status,
    iterations, history length, factors held, pivoted). The unknowns are the lines' (``mat`` columns,
    nl) followed by 3 per free point (``pt`` rows; none for a system of lines alone)."""
    n = q0.size
    nl = mat.shape[1]
    has_points = pt.shape[0] > 0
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
    status_out, iterations, n_history = NOT_CONVERGED, max_iterations, max_iterations + 1
    x = qa[:nl].reshape(-1, 3)
    xv = va[:nl].reshape(-1, 3)
    xa = aa[:nl].reshape(-1, 3)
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
        if has_points:
            _point_terms(qa, va, aa, R, nl, slaved, slave_point, pt, cur_z, cur_u, cC, cM, want, pjac)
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
        if scale <= 0.0:
            scale = 1.0
        if rnorm <= rtol * scale + atol:
            status_out, iterations, n_history = OK, it, it + 1
            break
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
            if has_points:
                _point_terms(qa, va, aa, R, nl, slaved, slave_point, pt, cur_z, cur_u, cC, cM, True, pjac)
            have_F = False
        # contraction of the residual by the last correction (0 before the first one)
        theta = rnorm / r_accepted if r_accepted < np.inf else np.inf
        r_accepted = rnorm
        if not have_F:
            status, pivoted = _factorize(mat, work, ipiv, constrained, zero, kl)
            counts[0] += 1
            if status == 0 and has_points:
                status = _condense(mat, work, ipiv, pivoted, constrained, kl, slaved, slave_point, pjac, Z, A,
                                   Apiv)
            if status != 0:
                return SINGULAR, it, it + 1, False, False
            have_F = True
            fresh = True
        _substitute(work, mat, kl, ipiv, pivoted, constrained, R, dq, slaved, slave_point, Z, A, Apiv, bvec)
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
            status_out, iterations, n_history = OK, it + 1, it + 1
            break
        if not fresh and backtracks == 0 and theta <= 0.1 \
                and theta / (1.0 - theta) * rnorm <= rtol * scale + atol:
            # kept factors contract linearly, by theta per correction: the residual after this one is
            # about theta·rnorm, and the corrections still to come sum to theta/(1 − theta)·rnorm, which
            # is within the tolerance (the stopping rule of simplified Newton iterations, Hairer &
            # Wanner IV.8, with the residual for the error)
            status_out, iterations, n_history = OK, it + 1, it + 1
            break
        previous = dq_norm
    if status_out != OK:
        return NOT_CONVERGED, max_iterations, max_iterations + 1, False, False
    assemble_cables(q1[:nl].reshape(-1, 3), v1[:nl].reshape(-1, 3), a1[:nl].reshape(-1, 3), end_elements, end_conn,
                    phi, end_dphi, end_wr, end_Jn, par, cx, cy, curves, cur_z, cur_u, 0.0, 0.0, 0.0, False, R_end,
                    mat, kl, kl)
    return OK, iterations, n_history, have_F, pivoted


@dataclass(frozen=True)
class FreePoints:
    """The free points of a system for :class:`CompiledStackStep`: unknowns 3p… after the lines'.

    ``slaved`` (k,): first line unknown of each line end attached to a free point, ``slave_point`` (k,)
    its point; ``properties`` (n_points, 5): M = m + ρ V Ca [kg], constant load f0 (3) (weight,
    buoyancy and the file's force) [N], ½ ρ CdA [kg/m].
    """

    slaved: np.ndarray
    slave_point: np.ndarray
    properties: np.ndarray

    @classmethod
    def none(cls) -> "FreePoints":
        return cls(np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64), np.zeros((0, 5)))


class CompiledStackStep:
    """The compiled generalised-α step of the lines of a :class:`CableStack` and of free points.

    The unknowns are the stack's, then three per free point (``points``). ``line_ends``: the line
    unknowns held in the banded solve (every line end: prescribed, or moving with a free point);
    ``prescribed_index`` those of them prescribed, whose values at t ``prescribed(t) -> (q, v, a)``
    gives in that order; ``free_index`` the unknowns whose residual must vanish; ``element_load`` [N] is
    the force floor of the convergence test (as ``force_scale``) and ``step_tolerance`` [m] the
    correction size that ends a quadratically converging Newton.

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

    def __init__(self, stack: CableStack, line_ends, prescribed_index, free_index, prescribed,
                 element_load: float, step_tolerance: float, points: FreePoints | None = None):
        self.stack = stack
        nl = stack.n_dof
        self.points = FreePoints.none() if points is None else points
        n_fp = self.points.properties.shape[0]
        self.n = nl + 3 * n_fp
        self.constrained = np.zeros(nl, dtype=bool)
        self.constrained[np.asarray(line_ends, dtype=np.int64)] = True
        self.cidx = np.asarray(prescribed_index, dtype=np.int64)
        self.free_idx = np.asarray(free_index, dtype=np.int64)
        self.prescribed = prescribed
        self.element_load = float(element_load)
        self.step_tolerance = float(step_tolerance)
        self.mat = stack.new_matrix()
        self.work = stack.new_matrix()
        self.ipiv = np.zeros(nl, dtype=np.int64)
        self.zero = np.zeros(nl)
        n = self.n
        self._scratch = [np.empty(n) for _ in range(4)]   # qa, va, aa and dq
        self._R = np.empty(n)
        self._history = np.empty(1)
        ns3 = 3 * self.points.slaved.size
        self._condensed = (np.zeros((n_fp, 3, 3)), np.zeros((ns3, nl)), np.zeros((3 * n_fp, 3 * n_fp)),
                           np.zeros(3 * n_fp, dtype=np.int64), np.zeros(3 * n_fp))
        self._kept = None  # (dt, scheme, pivoted) of the factors held in ``work``
        self._last = None  # (dt, scheme), start and end accelerations of the last step
        #: factorisations and residual evaluations since construction (for benchmarks)
        self.counts = np.zeros(2, dtype=np.int64)
        #: the residual at the lines' end nodes of ``end_state``, the last state returned [N]
        self.end_R = np.zeros(nl)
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
        qa, va, aa, dq = self._scratch
        fp = self.points
        return (self.cidx, self.constrained, self.free_idx, self.element_load, self.step_tolerance,
                s._elements, s._conn, s._phi, s._dphi, s._wr, s._Jn, s._par, s._cx, s._cy, s._curves,
                s._cur_z, s._cur_u, s.bandwidth, self.mat, self.work, self.ipiv, self.zero, qa, va, aa,
                self._R, dq, self._history, self.counts, fp.slaved, fp.slave_point, fp.properties,
                *self._condensed, s._end_elements, s._end_conn, s._end_dphi, s._end_wr, s._end_Jn, self.end_R)

    def step(self, integrator: GeneralisedAlpha, state: State, dt: float) -> State:
        """Advance ``state`` by ``dt`` [s] with the scheme and Newton settings of ``integrator``."""
        t1 = state.t + dt
        qc, vc, ac = self.prescribed(t1)
        n = self.n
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
