"""The free objects of a system (today: free points) as the border of its Newton matrix.

The unknowns are the lines' nodal positions (one banded block per line, ends held) followed by 3 per
free point. The residual of a line end slaved to a point is moved onto the point's rows, where the point
adds its own inertia, constant load and drag (:func:`object_terms`). The Newton matrix is factorised once
per refresh: the banded LU of the lines with their ends held, then the border's Schur complement
A = blockdiag(object terms) + Σ K_bb' + K_bI Z over the slaved line-end unknowns b, with
Z = −W⁻¹ K_Ib (:func:`factorize_newton`); a solve substitutes through both (:func:`substitute_newton`).

Symbols: W the lines' matrix with held ends; K_bI, K_Ib its rows and columns of the slaved end unknowns;
M = m + ρVCa a point's mass and added mass [kg]; f₀ its constant load [N]; ½ρCdA its drag factor [kg/m].
"""
from typing import NamedTuple

import numpy as np
from numba import njit

from ..fem.banded import band_factor, band_substitute
from ..fem.dense import dense_lu, dense_solve
from ..physics.loads import current_at

__all__ = ["Border", "Workspace", "object_terms", "factorize_newton", "substitute_newton"]


class Border(NamedTuple):
    """The free objects (today: free points) whose unknowns follow the lines' in the state vector.

    ``slaved_dof[k]`` is the first line unknown of the k-th line end that moves with object
    ``slaved_object[k]``; object p owns the unknowns ``object_dof[p]…+3``. A point's own terms are its
    mass plus added mass M [kg], its constant load f₀ (weight, buoyancy, the file's force) [N] and its
    drag factor ½ρ CdA [kg/m].
    """

    slaved_dof: np.ndarray      # (k,) int64
    slaved_object: np.ndarray   # (k,) int64
    object_dof: np.ndarray      # (n_objects,) int64
    mass: np.ndarray            # (n_objects,) [kg]
    load: np.ndarray            # (n_objects, 3) [N]
    drag: np.ndarray            # (n_objects,) [kg/m]



class Workspace(NamedTuple):
    """Arrays a step writes into (allocated once per problem)."""

    matrix: np.ndarray      # band Jacobian of the lines
    factors: np.ndarray     # its LU factors, held rows and columns replaced by the identity
    ipiv: np.ndarray
    held: np.ndarray        # (n_line_dof,) bool: prescribed or slaved line unknowns
    qa: np.ndarray          # α-level state and work vectors (n,)
    va: np.ndarray
    aa: np.ndarray
    R: np.ndarray
    dq: np.ndarray
    history: np.ndarray     # residual norm per iteration
    counts: np.ndarray      # [factorisations, residual evaluations]
    object_jac: np.ndarray  # (n_objects, 3, 3) the objects' own Newton blocks
    Z: np.ndarray           # (3k, n_line_dof) −W⁻¹ K[:, b] per slaved line-end unknown b
    A: np.ndarray           # (3n_objects, 3n_objects) condensed border matrix (LU)
    A_piv: np.ndarray
    b: np.ndarray           # (3n_objects,) border right-hand side
    R_end: np.ndarray       # residual at the lines' end nodes of the last converged state


@njit(cache=True, error_model="numpy")
def object_terms(qa, va, aa, R, border, water, cC, cM, want, object_jac):
    """Move the residual of slaved line ends onto their objects, then add each object's inertia
    M a, constant load −f₀ and drag −½ρCdA|u|u against the current (u = U(z) − v); with ``want`` the
    objects' 3×3 Newton blocks c_M M I + c_C ∂(drag)/∂v go to ``object_jac``."""
    for k in range(border.slaved_dof.size):
        s = border.slaved_dof[k]
        u = border.object_dof[border.slaved_object[k]]
        for c in range(3):
            R[u + c] += R[s + c]
            R[s + c] = 0.0
    uz = water.current_velocity
    has_current = water.current_z.size > 1 or uz[0, 0] != 0.0 or uz[0, 1] != 0.0 or uz[0, 2] != 0.0
    for p in range(border.object_dof.size):
        u = border.object_dof[p]
        M = border.mass[p]
        cd = border.drag[p]
        for c in range(3):
            R[u + c] += M * aa[u + c] - border.load[p, c]
        if want:
            for c in range(3):
                for d in range(3):
                    object_jac[p, c, d] = cM * M if c == d else 0.0
        if cd > 0.0:
            U = (0.0, 0.0, 0.0)
            if has_current:
                U, _ = current_at(qa[u + 2], water.current_z, water.current_velocity)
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
                        object_jac[p, c, d] += cC * cd * dd



@njit(cache=True, error_model="numpy")
def _condense(work, pivoted, border, kl):
    """The border's Schur complement: Z[j] = −W⁻¹ K[:, b_j] for every slaved line-end unknown b_j (W the
    lines' matrix with their ends held), A = blockdiag(object_jac) + Σ K[b, b'] + K[b, :] Z[j'],
    LU-factorised. Returns 0, or 1 if A is singular."""
    mat, Z, A = work.matrix, work.Z, work.A
    nl = mat.shape[1]
    kv = 2 * kl
    held = work.held
    ns3 = 3 * border.slaved_dof.size
    for j in range(ns3):
        b = border.slaved_dof[j // 3] + j % 3
        z = Z[j]
        z[:] = 0.0
        for i in range(max(0, b - kl), min(nl, b + kl + 1)):
            if not held[i]:
                z[i] = -mat[kv + i - b, b]
        band_substitute(work.factors, kl, kl, work.ipiv, pivoted, z)
    A[:, :] = 0.0
    for p in range(border.object_dof.size):
        for c in range(3):
            for d in range(3):
                A[3 * p + c, 3 * p + d] = work.object_jac[p, c, d]
    for jr in range(ns3):
        br = border.slaved_dof[jr // 3] + jr % 3
        rr = 3 * border.slaved_object[jr // 3] + jr % 3
        for jc in range(ns3):
            bc = border.slaved_dof[jc // 3] + jc % 3
            rc = 3 * border.slaved_object[jc // 3] + jc % 3
            val = mat[kv + br - bc, bc] if abs(br - bc) <= kl else 0.0
            for i in range(max(0, br - kl), min(nl, br + kl + 1)):
                if not held[i]:
                    val += mat[kv + br - i, i] * Z[jc, i]
            A[rr, rc] += val
    return dense_lu(A, work.A_piv)


@njit(cache=True, error_model="numpy")
def factorize_newton(work, border, kl):
    """LU of the held-end line matrix, then the border's Schur complement: (status, pivoted)."""
    status, pivoted = band_factor(work.matrix, work.factors, work.ipiv, work.held, kl)
    work.counts[0] += 1
    if status == 0 and border.object_dof.size > 0:
        status = _condense(work, pivoted, border, kl)
    return status, pivoted


@njit(cache=True, inline="always", error_model="numpy")
def substitute_newton(work, pivoted, border, kl, rhs, dq):
    """dq = J⁻¹ rhs: the lines' interiors by the banded factors, the objects by their Schur complement;
    line ends slaved to an object move with it, prescribed ends stay put."""
    mat = work.matrix
    nl = mat.shape[1]
    kv = 2 * kl
    held = work.held
    for i in range(nl):
        dq[i] = 0.0 if held[i] else rhs[i]
    y = dq[:nl]
    band_substitute(work.factors, kl, kl, work.ipiv, pivoted, y)
    b = work.b
    if b.size == 0:
        return
    for r in range(b.size):
        b[r] = rhs[nl + r]
    ns3 = 3 * border.slaved_dof.size
    for jr in range(ns3):
        br = border.slaved_dof[jr // 3] + jr % 3
        rr = 3 * border.slaved_object[jr // 3] + jr % 3
        acc = 0.0
        for i in range(max(0, br - kl), min(nl, br + kl + 1)):
            if not held[i]:
                acc += mat[kv + br - i, i] * y[i]
        b[rr] -= acc
    dense_solve(work.A, work.A_piv, b)
    for j in range(ns3):
        dB = b[3 * border.slaved_object[j // 3] + j % 3]
        for i in range(nl):
            y[i] += work.Z[j, i] * dB
    for j in range(ns3):
        y[border.slaved_dof[j // 3] + j % 3] = b[3 * border.slaved_object[j // 3] + j % 3]
    for r in range(b.size):
        dq[nl + r] = b[r]


