"""Multilinear interpolation on a rectilinear (x, y, z, t) grid with MoorDyn's rules, compiled once.

Every tabulated water field (wave grid, wave elevation, current grid, seabed) is a :class:`GridTables`:
axes and a data array ``(nx, ny, nz, nt, n_components)``; :func:`sample` interpolates it at a point.

The rules are MoorDyn-C's (``Util/Interp.hpp``, ``WaveGrid::getWaveKin``):

* in x, y, z (and t when the time axis is tabulated) the interpolation is linear between the two
  neighbouring samples and **clamped** outside the axis (the end value is used); a one-point axis is
  constant;
* a **uniform periodic** time axis (``dt > 0``, samples at ``i·dt``, i = 0 … nt−1) is sampled as MoorDyn
  does: with q = t/dt, i = ⌊q⌋ and f = q − i, the upper sample is j = (i + 1) mod nt and the value is
  ``(1 − f)·v[j−1] + f·v[j]``, except that j = 0 gives ``v[0]``. The period is nt·dt, and over the last
  interval [(nt−1)·dt, nt·dt) of each period the value is held at ``v[0]`` (MoorDyn's sampling,
  reproduced). Times before 0 give ``v[0]``.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

__all__ = ["GridTables", "grid_tables", "axis_weights", "periodic_time_weights", "sample", "accumulate",
           "sample_points"]


class GridTables(NamedTuple):
    """A field on a rectilinear grid, as plain arrays for the compiled kernels.

    Attributes
    ----------
    x, y, z : ndarray (n,)
        Strictly increasing axes [m] (a one-point axis makes the field constant along it).
    t : ndarray (nt,)
        Tabulated times [s] (used when ``dt == 0``; clamped outside).
    dt : float
        Time step [s] of a uniform periodic time axis with MoorDyn's sampling; 0 for a tabulated axis.
    data : ndarray (nx, ny, nz, nt, n_components)
        Samples, C-contiguous float64.
    """

    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    t: np.ndarray
    dt: float
    data: np.ndarray


def _axis(values, name: str) -> np.ndarray:
    arr = np.ascontiguousarray(np.asarray(values, dtype=np.float64).reshape(-1))
    if arr.size < 1 or not np.all(np.isfinite(arr)) or np.any(np.diff(arr) <= 0):
        raise ValueError(f"grid axis {name} must be finite and strictly increasing, got {arr}")
    return arr


def grid_tables(x, y, z, data, dt: float = 0.0, t=None) -> GridTables:
    """Check and pack a grid. ``data`` has shape (nx, ny, nz, nt, n_components); ``dt > 0`` makes the
    time axis uniform and periodic (``t`` then defaults to ``i·dt``), otherwise ``t`` is tabulated."""
    data = np.ascontiguousarray(np.asarray(data, dtype=np.float64))
    x, y, z = _axis(x, "x"), _axis(y, "y"), _axis(z, "z")
    if data.ndim != 5:
        raise ValueError(f"grid data must be 5-D (nx, ny, nz, nt, n_components), got shape {data.shape}")
    nt = data.shape[3]
    if dt > 0:
        times = np.arange(nt, dtype=np.float64) * dt if t is None else _axis(t, "t")
    elif t is None:
        raise ValueError("a grid with a tabulated time axis needs t (or dt > 0 for a periodic axis)")
    else:
        times = _axis(t, "t")
    if data.shape[:4] != (x.size, y.size, z.size, times.size):
        raise ValueError(f"grid data of shape {data.shape} does not match the axes "
                         f"({x.size}, {y.size}, {z.size}, {times.size})")
    if not np.all(np.isfinite(data)):
        raise ValueError("grid data must be finite")
    return GridTables(x, y, z, times, float(dt), data)


@njit(cache=True)
def axis_weights(axis, x):
    """(lower index, upper index, fraction of the upper) of x on an increasing axis, clamped."""
    n = axis.shape[0]
    if n == 1 or x <= axis[0]:
        return 0, 0, 0.0
    if x >= axis[n - 1]:
        return n - 1, n - 1, 0.0
    lo, hi = 0, n - 1
    while hi - lo > 1:  # invariant: axis[lo] < x <= axis[hi]
        mid = (lo + hi) // 2
        if axis[mid] < x:
            lo = mid
        else:
            hi = mid
    return lo, hi, (x - axis[lo]) / (axis[hi] - axis[lo])


@njit(cache=True)
def periodic_time_weights(nt, dt, t):
    """(lower index, upper index, fraction) of time t on MoorDyn's periodic axis (module docstring)."""
    if nt == 1 or t <= 0.0:
        return 0, 0, 0.0
    q = t / dt
    i = math.floor(q)
    frac = q - i
    upper = (int(i) + 1) % nt
    if upper == 0:
        return 0, 0, 0.0
    return upper - 1, upper, frac


@njit(cache=True)
def sample(grid, x, y, z, t, out):
    """Interpolate ``grid`` at (x, y, z, t) into ``out`` (n_components,)."""
    out[:] = 0.0
    accumulate(grid, x, y, z, t, out)


@njit(cache=True)
def accumulate(grid, x, y, z, t, out):
    """Add the interpolation of ``grid`` at (x, y, z, t) to ``out`` (n_components,)."""
    ix0, ix1, fx = axis_weights(grid.x, x)
    iy0, iy1, fy = axis_weights(grid.y, y)
    iz0, iz1, fz = axis_weights(grid.z, z)
    if grid.dt > 0.0:
        it0, it1, ft = periodic_time_weights(grid.data.shape[3], grid.dt, t)
    else:
        it0, it1, ft = axis_weights(grid.t, t)
    data = grid.data
    for a in range(2):
        wa = fx if a else 1.0 - fx
        ia = ix1 if a else ix0
        if wa == 0.0:
            continue
        for b in range(2):
            wb = wa * (fy if b else 1.0 - fy)
            ib = iy1 if b else iy0
            if wb == 0.0:
                continue
            for c in range(2):
                wc = wb * (fz if c else 1.0 - fz)
                ic = iz1 if c else iz0
                if wc == 0.0:
                    continue
                for d in range(2):
                    w = wc * (ft if d else 1.0 - ft)
                    if w == 0.0:
                        continue
                    idx = it1 if d else it0
                    for m in range(out.shape[0]):
                        out[m] += w * data[ia, ib, ic, idx, m]


@njit(cache=True)
def sample_points(grid, points, t, out):
    """:func:`sample` at each row of ``points`` (n, 3) [m] at time t [s], into ``out`` (n, n_components)."""
    for i in range(points.shape[0]):
        sample(grid, points[i, 0], points[i, 1], points[i, 2], t, out[i])
