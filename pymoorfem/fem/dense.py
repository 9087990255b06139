"""Small dense LU with partial pivoting, in compiled code (the condensed border of a mooring system:
3 unknowns per free point, 6 per free body)."""
from __future__ import annotations

from numba import njit

__all__ = ["dense_lu", "dense_solve"]


@njit(cache=True, error_model="numpy")
def dense_lu(A, piv):
    """LU with partial pivoting of a small square matrix, in place (L unit lower, U upper, the row
    interchanges in ``piv``). Returns 0, or 1 when the matrix is singular."""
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
def dense_solve(A, piv, b):
    """Overwrite b with A⁻¹ b from :func:`dense_lu`'s factors."""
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
