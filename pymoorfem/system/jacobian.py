"""The tangent matrices K, C, M of a whole system at a state, as sparse matrices over its unknowns.

:meth:`pymoorfem.system.problem.Problem.tangent` gives the lines' band matrix (held rows and columns
included) and the free points' own 3×3 blocks. Here they become one matrix over the unknowns of the
system, the way the step sees them: a line end slaved to a free point *is* that point's unknowns, so its
rows and columns are added onto the point's (and left empty); a prescribed line end keeps its own rows
and columns (its residual is minus its support reaction).

With that, the unknowns split in two sets (:class:`SystemMatrices`):

* F, the free unknowns (:attr:`Problem.free_index`: line interiors and free points);
* P, the prescribed line unknowns (:attr:`Problem.prescribed`: 3 per line end on a fixed, coupled or body
  point), which the coupled DOFs move.

Symbols: K = ∂R/∂q [N/m], C = ∂R/∂v [N·s/m], M = ∂R/∂a [kg] for the residual R = inertia + internal −
external of the problem (:mod:`pymoorfem.system.problem`).
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np
import scipy.sparse as sp

from ..errors import UnsupportedFeatureError

__all__ = ["SystemMatrices", "system_matrices", "band_to_sparse"]


class SystemMatrices(NamedTuple):
    """K, C, M (scipy CSR, n × n) of a system at a state and the sets they split into.

    Attributes
    ----------
    K, C, M : scipy.sparse.csr_matrix
        ∂R/∂q [N/m], ∂R/∂v [N·s/m], ∂R/∂a [kg]; rows and columns of slaved line ends are empty.
    residual : ndarray (n,)
        R at the state [N] (slaved ends moved onto their points).
    free : ndarray of int
        The free unknowns F.
    prescribed : ndarray of int
        The prescribed line unknowns P, in :attr:`Problem.prescribed` order.
    """

    K: sp.csr_matrix
    C: sp.csr_matrix
    M: sp.csr_matrix
    residual: np.ndarray
    free: np.ndarray
    prescribed: np.ndarray


def band_to_sparse(band: np.ndarray, kl: int) -> sp.coo_matrix:
    """A square matrix in LAPACK band storage (kl = ku, ``band`` of shape (3kl + 1, n), entry (i, j) at
    ``band[2kl + i − j, j]``) as a COO matrix."""
    n = band.shape[1]
    rows, cols, vals = [], [], []
    for offset in range(-kl, kl + 1):       # i − j
        j = np.arange(max(0, -offset), min(n, n - offset))
        v = band[2 * kl + offset, j]
        keep = v != 0.0
        rows.append(j[keep] + offset)
        cols.append(j[keep])
        vals.append(v[keep])
    return sp.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))


def _merge_slaved(problem) -> np.ndarray:
    """target[i]: the unknown that line unknown i is (a slaved end's is its point's)."""
    nl = problem.stack.n_dof
    target = np.arange(nl)
    b = problem.border
    if not b.translation_only:
        raise UnsupportedFeatureError("linearisation of a system with free bodies or rods", detail=(
            "the rotating objects' slaved line ends are not a renaming of unknowns"))
    for s, obj in zip(b.slaved_dof, b.slaved_object):
        target[s:s + 3] = b.object_dof[obj] + np.arange(3)
    return target


def _one(problem, q, v, a, coefficients, target) -> tuple[np.ndarray, sp.csr_matrix]:
    R, band, blocks = problem.tangent(q, v, a, coefficients)
    n = problem.n
    lines = band_to_sparse(band, problem.lines.bandwidth)
    rows, cols, vals = [target[lines.row]], [target[lines.col]], [lines.data]
    nl, nb = problem.stack.n_dof, problem.border.n_border
    r, c = np.meshgrid(np.arange(nb), np.arange(nb), indexing="ij")
    rows.append(nl + r.ravel())
    cols.append(nl + c.ravel())
    vals.append(blocks.ravel())
    matrix = sp.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))
    return R, matrix.tocsr()


def system_matrices(problem, q, v, a) -> SystemMatrices:
    """K, C and M of ``problem`` (a :class:`~pymoorfem.system.problem.Problem`) at the state (q, v, a)."""
    target = _merge_slaved(problem)
    q, v, a = (np.ascontiguousarray(x, dtype=float) for x in (q, v, a))
    R, K = _one(problem, q, v, a, (1.0, 0.0, 0.0), target)
    _, C = _one(problem, q, v, a, (0.0, 1.0, 0.0), target)
    _, M = _one(problem, q, v, a, (0.0, 0.0, 1.0), target)
    return SystemMatrices(K, C, M, R, np.asarray(problem.free_index), np.asarray(problem.prescribed))
