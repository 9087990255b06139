"""3-vectors and 3×3 matrices as tuples of floats, for the compiled quadrature-point kernels.

A vector is a 3-tuple, a matrix a row-major 9-tuple (A[3c + d] = A_cd). Tuples are values: a
compiled function that takes and returns them keeps everything in registers, where one that takes
small scratch arrays pays a reference-count update per array and per call (that was 40–70 ns per
load term per quadrature point, more than the arithmetic).
"""
from __future__ import annotations

from numba import njit

__all__ = ["dot", "axpy", "scale", "outer", "madd", "mscale", "identity", "matvec", "ZERO3", "ZERO9"]

ZERO3 = (0.0, 0.0, 0.0)
ZERO9 = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


@njit(cache=True, inline="always")
def dot(a, b):
    """a · b"""
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@njit(cache=True, inline="always")
def axpy(s, a, b):
    """s a + b"""
    return (s * a[0] + b[0], s * a[1] + b[1], s * a[2] + b[2])


@njit(cache=True, inline="always")
def scale(s, a):
    """s a"""
    return (s * a[0], s * a[1], s * a[2])


@njit(cache=True, inline="always")
def outer(a, b):
    """a ⊗ b"""
    return (a[0] * b[0], a[0] * b[1], a[0] * b[2],
            a[1] * b[0], a[1] * b[1], a[1] * b[2],
            a[2] * b[0], a[2] * b[1], a[2] * b[2])


@njit(cache=True, inline="always")
def madd(s, A, B):
    """s A + B"""
    return (s * A[0] + B[0], s * A[1] + B[1], s * A[2] + B[2],
            s * A[3] + B[3], s * A[4] + B[4], s * A[5] + B[5],
            s * A[6] + B[6], s * A[7] + B[7], s * A[8] + B[8])


@njit(cache=True, inline="always")
def mscale(s, A):
    """s A"""
    return (s * A[0], s * A[1], s * A[2], s * A[3], s * A[4], s * A[5], s * A[6], s * A[7], s * A[8])


@njit(cache=True, inline="always")
def identity(s):
    """s I"""
    return (s, 0.0, 0.0, 0.0, s, 0.0, 0.0, 0.0, s)


@njit(cache=True, inline="always")
def matvec(A, v):
    """A v"""
    return (A[0] * v[0] + A[1] * v[1] + A[2] * v[2],
            A[3] * v[0] + A[4] * v[1] + A[5] * v[2],
            A[6] * v[0] + A[7] * v[1] + A[8] * v[2])
