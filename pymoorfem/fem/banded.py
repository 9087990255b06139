"""Banded matrices in LAPACK's general band storage, and their LU (in C: ``pymoorfem/kernels/banded.c``).

A matrix A (n × n) with kl sub- and ku super-diagonals is stored in ``ab`` of shape
(2·kl + ku + 1, n), column-major, as ``ab[kl + ku + i − j, j] = A[i, j]``; the top kl rows hold the
fill-in of partial pivoting. The factorisations are unblocked LUs (as LAPACK's dgbtf2/dgbtrs): for
the small bandwidths of 1-D elements they are as fast as LAPACK. The functions here check their
arguments and call the C kernels that the solvers use.
"""
from __future__ import annotations

import numpy as np

from ..kernels import ffi, lib

__all__ = ["band_zeros", "band_factor_nopivot", "band_factor_pivot", "band_factor", "band_substitute", "band_solve",
           "band_lu_solve", "band_to_dense", "band_get"]


def band_zeros(n: int, kl: int, ku: int) -> np.ndarray:
    """Zeroed band storage (column-major, so that each column is contiguous) with pivoting room."""
    return np.zeros((2 * kl + ku + 1, n), order="F")


def _band(ab, kl, ku):
    """``ab`` checked as band storage of (kl, ku), in column-major order (itself, or a column-major copy
    to be written back with :func:`_write_back`)."""
    if not (isinstance(ab, np.ndarray) and ab.dtype == np.float64 and ab.ndim == 2
            and ab.shape[0] == 2 * kl + ku + 1):
        raise ValueError(f"expected float64 band storage of {2 * kl + ku + 1} rows, got "
                         f"{getattr(ab, 'dtype', type(ab).__name__)} {getattr(ab, 'shape', '')}")
    return ab if ab.flags.f_contiguous else np.asfortranarray(ab)


def _pointer(band):
    return ffi.from_buffer("double[]", band.T)


def _write_back(ab, band):
    if band is not ab:
        ab[...] = band


def _vector(name, array, dtype, n, writable=True):
    if not (isinstance(array, np.ndarray) and array.dtype == dtype and array.ndim == 1 and array.size >= n
            and array.flags.c_contiguous and (array.flags.writeable or not writable)):
        raise ValueError(f"{name}: expected a contiguous {np.dtype(dtype).name} vector of {n} entries")
    ctype = {np.dtype(np.float64): "double[]", np.dtype(np.int64): "int64_t[]", np.dtype(np.bool_): "bool[]"}
    return ffi.from_buffer(ctype[np.dtype(dtype)], array)


def band_factor_nopivot(ab: np.ndarray, kl: int, ku: int) -> int:
    """LU without row interchanges, in place. Returns 0, or −1 (``ab`` destroyed) when a pivot is small
    relative to its column (then rebuild the matrix and use :func:`band_factor_pivot`).

    The matrices of mooring lines are dominated by their symmetric positive definite part, for which
    no pivoting is needed; skipping it halves the work.
    """
    band = _band(ab, kl, ku)
    status = int(lib.band_factor_nopivot(_pointer(band), band.shape[1], kl, ku))
    _write_back(ab, band)
    return status


def band_factor_pivot(ab: np.ndarray, kl: int, ku: int, ipiv: np.ndarray) -> int:
    """LU with partial pivoting, in place (dgbtf2). Returns 0, or j + 1 if U[j, j] = 0."""
    band = _band(ab, kl, ku)
    n = band.shape[1]
    status = int(lib.band_factor_pivot(_pointer(band), n, kl, ku, _vector("ipiv", ipiv, np.int64, n)))
    _write_back(ab, band)
    return status


def band_factor(matrix: np.ndarray, factors: np.ndarray, ipiv: np.ndarray, constrained: np.ndarray, kl: int):
    """LU factors of ``matrix`` (square band, kl = ku) into ``factors``, with the rows and columns of the
    ``constrained`` unknowns replaced by the identity: without row interchanges when every pivot is
    large enough, else again with partial pivoting. ``matrix`` is kept.

    Returns (status, pivoted): status 0, or 1 when the matrix is singular."""
    band = _band(matrix, kl, kl)
    out = _band(factors, kl, kl)
    n = band.shape[1]
    if out.shape != band.shape:
        raise ValueError(f"factors: expected the shape {band.shape} of the matrix, got {out.shape}")
    pivoted = ffi.new("bool *")
    status = lib.band_factor(_pointer(band), _pointer(out), n, kl, _vector("ipiv", ipiv, np.int64, n),
                             _vector("constrained", constrained, np.bool_, n, writable=False), pivoted)
    _write_back(factors, out)
    return int(status), bool(pivoted[0])


def band_substitute(ab: np.ndarray, kl: int, ku: int, ipiv: np.ndarray, pivoted: bool, b: np.ndarray) -> None:
    """Overwrite ``b`` (n,) with A⁻¹ b from the factors in ``ab`` (``pivoted``: from band_factor_pivot)."""
    band = _band(ab, kl, ku)
    n = band.shape[1]
    piv = _vector("ipiv", ipiv, np.int64, n if pivoted else 0, writable=False)
    lib.band_substitute(_pointer(band), n, kl, ku, piv, bool(pivoted), _vector("b", b, np.float64, n))


def band_solve(ab: np.ndarray, b: np.ndarray, kl: int, ku: int) -> int:
    """Solve A x = b in place without pivoting (``ab`` overwritten by its factors, ``b`` by x).
    Returns 0, or −1 when a pivot is too small (``ab`` and ``b`` are then unusable)."""
    status = band_factor_nopivot(ab, kl, ku)
    if status == 0:
        band_substitute(ab, kl, ku, np.zeros(0, dtype=np.int64), False, b)
    return status


def band_lu_solve(ab: np.ndarray, b: np.ndarray, kl: int, ku: int, ipiv: np.ndarray) -> int:
    """Solve A x = b in place with partial pivoting. Returns 0, or j + 1 if the matrix is singular."""
    status = band_factor_pivot(ab, kl, ku, ipiv)
    if status == 0:
        band_substitute(ab, kl, ku, ipiv, True, b)
    return status


def band_get(ab: np.ndarray, kl: int, ku: int, rows, cols) -> np.ndarray:
    """The dense block A[rows, cols] (zero outside the band)."""
    rows = np.asarray(rows, dtype=np.int64).reshape(-1, 1)
    cols = np.asarray(cols, dtype=np.int64).reshape(1, -1)
    d = rows - cols
    inside = (d >= -ku) & (d <= kl)
    return np.where(inside, ab[np.where(inside, kl + ku + d, 0), np.broadcast_to(cols, d.shape)], 0.0)


def band_to_dense(ab: np.ndarray, kl: int, ku: int) -> np.ndarray:
    """The dense matrix held in band storage (for tests and small problems)."""
    n = ab.shape[1]
    return band_get(ab, kl, ku, np.arange(n), np.arange(n))
