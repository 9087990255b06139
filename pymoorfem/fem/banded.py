"""Banded matrices in LAPACK's general band storage, factorised and solved in compiled code.

A matrix A (n × n) with kl sub- and ku super-diagonals is stored in ``ab`` of shape
(2·kl + ku + 1, n), column-major, as ``ab[kl + ku + i − j, j] = A[i, j]``; the top kl rows hold the
fill-in of partial pivoting. The factorisations are unblocked LUs (as LAPACK's dgbtf2/dgbtrs): for
the small bandwidths of 1-D elements they are as fast as LAPACK and run without leaving numba.
"""
from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["band_zeros", "band_factor_nopivot", "band_factor_pivot", "band_factor", "band_substitute", "band_solve",
           "band_lu_solve", "band_to_dense", "band_constrain", "band_get"]


def band_zeros(n: int, kl: int, ku: int) -> np.ndarray:
    """Zeroed band storage (column-major, so that each column is contiguous) with pivoting room."""
    return np.zeros((2 * kl + ku + 1, n), order="F")


@njit(cache=True)
def band_factor_nopivot(ab, kl, ku):
    """LU without row interchanges, in place. Returns 0, or −1 (``ab`` destroyed) when a pivot is small
    relative to its column (then rebuild the matrix and use :func:`band_factor_pivot`).

    The matrices of mooring lines are dominated by their symmetric positive definite part, for which
    no pivoting is needed; skipping it halves the work.
    """
    n = ab.shape[1]
    kv = kl + ku
    for j in range(n):
        piv = ab[kv, j]
        km = min(kl, n - 1 - j)
        colmax = 0.0
        for i in range(1, km + 1):
            colmax = max(colmax, abs(ab[kv + i, j]))
        if piv == 0.0 or abs(piv) <= 1e-3 * colmax:
            return -1
        inv = 1.0 / piv
        for i in range(1, km + 1):
            ab[kv + i, j] *= inv
        ju = min(j + ku, n - 1)
        for c in range(j + 1, ju + 1):
            base = kv + j - c
            ajc = ab[base, c]
            if ajc != 0.0:
                for i in range(1, km + 1):
                    ab[base + i, c] -= ab[kv + i, j] * ajc
    return 0


@njit(cache=True)
def band_factor_pivot(ab, kl, ku, ipiv):
    """LU with partial pivoting, in place (dgbtf2). Returns 0, or j + 1 if U[j, j] = 0."""
    n = ab.shape[1]
    kv = kl + ku
    ju = 0
    for j in range(n):
        km = min(kl, n - 1 - j)
        p = 0
        best = abs(ab[kv, j])
        for i in range(1, km + 1):
            val = abs(ab[kv + i, j])
            if val > best:
                best = val
                p = i
        ipiv[j] = j + p
        if best == 0.0:
            return j + 1
        ju = max(ju, min(j + ku + p, n - 1))
        if p != 0:
            for c in range(j, ju + 1):
                r1 = kv + j + p - c
                r0 = kv + j - c
                tmp = ab[r1, c]
                ab[r1, c] = ab[r0, c]
                ab[r0, c] = tmp
        inv = 1.0 / ab[kv, j]
        for i in range(1, km + 1):
            ab[kv + i, j] *= inv
        for c in range(j + 1, ju + 1):
            ajc = ab[kv + j - c, c]
            if ajc != 0.0:
                base = kv + j - c
                for i in range(1, km + 1):
                    ab[base + i, c] -= ab[kv + i, j] * ajc
    return 0


@njit(cache=True)
def band_factor(matrix, factors, ipiv, constrained, kl):
    """LU factors of ``matrix`` (square band, kl = ku) into ``factors``, with the rows and columns of the
    ``constrained`` unknowns replaced by the identity: without row interchanges when every pivot is
    large enough, else again with partial pivoting. ``matrix`` is kept.

    Returns (status, pivoted): status 0, or 1 when the matrix is singular."""
    factors[:, :] = matrix
    _identity_rows(factors, constrained, kl, kl)
    if band_factor_nopivot(factors, kl, kl) == 0:
        return 0, False
    factors[:, :] = matrix
    _identity_rows(factors, constrained, kl, kl)
    if band_factor_pivot(factors, kl, kl, ipiv) != 0:
        return 1, True
    return 0, True


@njit(cache=True)
def band_substitute(ab, kl, ku, ipiv, pivoted, b):
    """Overwrite ``b`` (n,) with A⁻¹ b from the factors in ``ab`` (``pivoted``: from band_factor_pivot)."""
    n = ab.shape[1]
    kv = kl + ku
    for j in range(n - 1):
        km = min(kl, n - 1 - j)
        if pivoted:
            p = ipiv[j]
            if p != j:
                tmp = b[p]
                b[p] = b[j]
                b[j] = tmp
        bj = b[j]
        if bj != 0.0:
            for i in range(1, km + 1):
                b[j + i] -= ab[kv + i, j] * bj
    reach = kv if pivoted else ku
    for j in range(n - 1, -1, -1):
        b[j] /= ab[kv, j]
        bj = b[j]
        if bj != 0.0:
            for i in range(max(0, j - reach), j):
                b[i] -= ab[kv + i - j, j] * bj


@njit(cache=True)
def band_solve(ab, b, kl, ku):
    """Solve A x = b in place without pivoting (``ab`` overwritten by its factors, ``b`` by x).
    Returns 0, or −1 when a pivot is too small (``ab`` and ``b`` are then unusable)."""
    status = band_factor_nopivot(ab, kl, ku)
    if status != 0:
        return status
    band_substitute(ab, kl, ku, np.zeros(1, dtype=np.int64), False, b)
    return 0


@njit(cache=True)
def band_lu_solve(ab, b, kl, ku, ipiv):
    """Solve A x = b in place with partial pivoting. Returns 0, or j + 1 if the matrix is singular."""
    status = band_factor_pivot(ab, kl, ku, ipiv)
    if status != 0:
        return status
    band_substitute(ab, kl, ku, ipiv, True, b)
    return 0


@njit(cache=True)
def _identity_rows(ab, constrained, kl, ku):
    """Replace the rows and columns of the ``constrained`` dofs by the identity."""
    n = ab.shape[1]
    kv = kl + ku
    for j in range(n):
        if constrained[j]:
            for i in range(max(0, j - ku), min(n, j + kl + 1)):
                ab[kv + i - j, j] = 0.0
            for c in range(max(0, j - kl), min(n, j + ku + 1)):
                ab[kv + j - c, c] = 0.0
            ab[kv, j] = 1.0


@njit(cache=True)
def band_constrain(ab, rhs, constrained, kl, ku):
    """Replace the rows and columns of the ``constrained`` dofs by the identity and zero their rhs."""
    _identity_rows(ab, constrained, kl, ku)
    for j in range(ab.shape[1]):
        if constrained[j]:
            rhs[j] = 0.0


@njit(cache=True)
def _band_block(ab, kl, ku, rows, cols, out):
    kv = kl + ku
    for a in range(rows.size):
        i = rows[a]
        for b in range(cols.size):
            j = cols[b]
            d = i - j
            out[a, b] = ab[kv + d, j] if -ku <= d <= kl else 0.0


def band_get(ab: np.ndarray, kl: int, ku: int, rows, cols) -> np.ndarray:
    """The dense block A[rows, cols] (zero outside the band)."""
    rows = np.ascontiguousarray(rows, dtype=np.int64)
    cols = np.ascontiguousarray(cols, dtype=np.int64)
    out = np.empty((rows.size, cols.size))
    _band_block(ab, kl, ku, rows, cols, out)
    return out


def band_to_dense(ab: np.ndarray, kl: int, ku: int) -> np.ndarray:
    """The dense matrix held in band storage (for tests and small problems)."""
    n = ab.shape[1]
    return band_get(ab, kl, ku, np.arange(n), np.arange(n))
