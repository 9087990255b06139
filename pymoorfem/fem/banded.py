"""Banded matrices in LAPACK's general band storage, assembled and factorised in compiled code.

A matrix A (n × n) with kl sub- and ku super-diagonals is stored in ``ab`` of shape
(2·kl + ku + 1, n) as ``ab[kl + ku + i − j, j] = A[i, j]``; the top kl rows hold the fill-in of
partial pivoting. The solver is an unblocked LU with partial pivoting (as LAPACK's dgbtf2/dgbtrs):
for the small bandwidths of 1-D elements it is as fast as LAPACK and runs without leaving numba.
"""
from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["band_zeros", "band_lu_solve", "band_solve", "band_to_dense", "band_constrain"]


def band_zeros(n: int, kl: int, ku: int) -> np.ndarray:
    """Zeroed band storage (column-major, so that each column is contiguous) with pivoting room."""
    return np.zeros((2 * kl + ku + 1, n), order="F")


@njit(cache=True)
def band_solve(ab, b, kl, ku):
    """Solve A x = b in place by an LU factorisation without row interchanges.

    The matrices of mooring lines are dominated by their symmetric positive definite part, for
    which no pivoting is needed, and skipping it halves the work. ``ab`` is overwritten by the
    factors and ``b`` by x. Returns 0 on success, or −1 (with ``ab`` and ``b`` destroyed) when a
    pivot is small relative to its column: the caller then rebuilds the matrix and calls
    :func:`band_lu_solve`, which pivots.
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
    for j in range(n - 1):
        km = min(kl, n - 1 - j)
        bj = b[j]
        if bj != 0.0:
            for i in range(1, km + 1):
                b[j + i] -= ab[kv + i, j] * bj
    for j in range(n - 1, -1, -1):
        b[j] /= ab[kv, j]
        bj = b[j]
        if bj != 0.0:
            for i in range(max(0, j - ku), j):
                b[i] -= ab[kv + i - j, j] * bj
    return 0


@njit(cache=True)
def band_lu_solve(ab, b, kl, ku, ipiv):
    """Factorise ``ab`` in place and overwrite ``b`` (n,) with A⁻¹ b. Returns 0, or j + 1 if U[j, j] = 0."""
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
    # forward substitution with the row interchanges
    for j in range(n - 1):
        km = min(kl, n - 1 - j)
        p = ipiv[j]
        if p != j:
            tmp = b[p]
            b[p] = b[j]
            b[j] = tmp
        bj = b[j]
        if bj != 0.0:
            for i in range(1, km + 1):
                b[j + i] -= ab[kv + i, j] * bj
    # back substitution with U (kl + ku super-diagonals)
    for j in range(n - 1, -1, -1):
        b[j] /= ab[kv, j]
        bj = b[j]
        if bj != 0.0:
            for i in range(max(0, j - kv), j):
                b[i] -= ab[kv + i - j, j] * bj
    return 0


@njit(cache=True)
def band_constrain(ab, rhs, constrained, kl, ku):
    """Replace the rows and columns of the ``constrained`` dofs by the identity and zero their rhs."""
    n = ab.shape[1]
    kv = kl + ku
    for j in range(n):
        if constrained[j]:
            for i in range(max(0, j - ku), min(n, j + kl + 1)):
                ab[kv + i - j, j] = 0.0
            for c in range(max(0, j - ku), min(n, j + kl + 1)):
                # row j, column c
                ab[kv + j - c, c] = 0.0
            ab[kv, j] = 1.0
            rhs[j] = 0.0


def band_to_dense(ab: np.ndarray, kl: int, ku: int) -> np.ndarray:
    """The dense matrix held in band storage (for tests and small problems)."""
    n = ab.shape[1]
    kv = kl + ku
    A = np.zeros((n, n))
    for j in range(n):
        for i in range(max(0, j - ku), min(n, j + kl + 1)):
            A[i, j] = ab[kv + i - j, j]
    return A
