"""Small dense LU with partial pivoting (in C: ``pymoorfem/kernels/dense.c``): the condensed border of
a mooring system, 3 unknowns per free point, 6 per free body."""
from __future__ import annotations

import numpy as np

from ..kernels import ffi, lib

__all__ = ["dense_lu", "dense_solve"]


def _square(A):
    if not (isinstance(A, np.ndarray) and A.dtype == np.float64 and A.ndim == 2 and A.shape[0] == A.shape[1]
            and A.flags.c_contiguous):
        raise ValueError("expected a square C-contiguous float64 matrix")
    return A.shape[0]


def _pivots(piv, n):
    if not (isinstance(piv, np.ndarray) and piv.dtype == np.int64 and piv.size >= n and piv.flags.c_contiguous):
        raise ValueError(f"piv: expected a contiguous int64 vector of {n} entries")
    return ffi.from_buffer("int64_t[]", piv)


def dense_lu(A: np.ndarray, piv: np.ndarray) -> int:
    """LU with partial pivoting of a small square matrix, in place (L unit lower, U upper, the row
    interchanges in ``piv``). Returns 0, or 1 when the matrix is singular."""
    n = _square(A)
    return int(lib.dense_lu(ffi.from_buffer("double[]", A), n, _pivots(piv, n)))


def dense_solve(A: np.ndarray, piv: np.ndarray, b: np.ndarray) -> None:
    """Overwrite b with A⁻¹ b from :func:`dense_lu`'s factors."""
    n = _square(A)
    if not (isinstance(b, np.ndarray) and b.dtype == np.float64 and b.size == n and b.flags.c_contiguous):
        raise ValueError(f"b: expected a contiguous float64 vector of {n} entries")
    lib.dense_solve(ffi.from_buffer("double[]", A), n, _pivots(piv, n), ffi.from_buffer("double[]", b))
