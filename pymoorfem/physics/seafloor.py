"""The seabed: flat at z = −h, or MoorDyn's 3-D bathymetry, with its elevation and normal at (x, y).

Symbols: b(x, y) seabed elevation [m] (negative below the mean free surface; MoorDyn's ``GetDepthAt``
returns this number), n the unit normal pointing up out of the seabed.

The elevation is the bilinear interpolation of the grid, clamped outside it (MoorDyn-C ``Seafloor.cpp``,
``getDepthAt``). The normal is that of the same bilinear surface, n ∝ (−∂b/∂x, −∂b/∂y, 1), with the
slope taken as 0 along an axis where the point lies outside the grid (MoorDyn-F ``getDepthFromBathymetry``).

MoorDyn's summaries are kept with their meaning: ``GetAverageDepth`` is the mean of the grid values
(:attr:`Seafloor.mean_z`), ``GetMinDepth`` the highest grid value, i.e. the shallowest point
(:attr:`Seafloor.highest_z`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from pymoorfem.errors import ParameterError
from pymoorfem.physics.grid_interpolation import GridTables, axis_weights, grid_tables

__all__ = ["Seafloor", "seabed_z", "seabed_z_and_normal"]


@dataclass(frozen=True, eq=False)
class Seafloor:
    """A seabed elevation b(x, y) on a rectilinear grid (a 1×1 grid is a flat seabed).

    Attributes
    ----------
    tables : GridTables
        The grid (x, y axes [m], data (nx, ny, 1, 1, 1) = b [m]) for the compiled kernels.
    is_flat : bool
        True for ``Seafloor.flat(depth)``.
    path : str or None
        The bathymetry file, when read from one.
    """

    tables: GridTables
    is_flat: bool = False
    path: str | None = None

    @classmethod
    def flat(cls, depth: float) -> "Seafloor":
        """The plane z = −depth [m]."""
        if not (depth > 0 and math.isfinite(depth)):
            raise ParameterError("depth", depth, "a positive, finite water depth [m]")
        return cls(grid_tables([0.0], [0.0], [0.0], np.full((1, 1, 1, 1, 1), -float(depth)), t=[0.0]), True)

    @classmethod
    def from_grid(cls, x, y, z, path: str | None = None) -> "Seafloor":
        """A bathymetry: axes x (nx,), y (ny,) [m] and seabed elevations z (nx, ny) [m]."""
        z = np.asarray(z, dtype=float)
        if z.shape != (np.size(x), np.size(y)):
            raise ParameterError("seabed elevations", z.shape, f"shape ({np.size(x)}, {np.size(y)})")
        return cls(grid_tables(x, y, [0.0], z.reshape(z.shape + (1, 1, 1)), t=[0.0]), False, path)

    @classmethod
    def from_bathymetry(cls, bathymetry) -> "Seafloor":
        """From :class:`pymoorfem.io.bathymetry.Bathymetry` (MoorDyn-C or MoorDyn-F file)."""
        return cls.from_grid(bathymetry.x, bathymetry.y, bathymetry.z, bathymetry.path)

    @property
    def grid_z(self) -> np.ndarray:
        """Seabed elevations at the grid nodes, (nx, ny) [m]."""
        return self.tables.data[:, :, 0, 0, 0]

    @property
    def mean_z(self) -> float:
        """Mean of the grid elevations [m] (MoorDyn's ``GetAverageDepth``)."""
        return float(np.mean(self.grid_z))

    @property
    def highest_z(self) -> float:
        """Highest grid elevation [m], the shallowest point (MoorDyn's ``GetMinDepth``)."""
        return float(np.max(self.grid_z))

    def z_at(self, x, y) -> np.ndarray:
        """Seabed elevation b [m] at each (x, y) (MoorDyn's ``GetDepthAt``)."""
        x, y = (np.array(a, dtype=float) for a in np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float)))
        out = np.empty(x.shape)
        _z_many(self.tables, x.reshape(-1), y.reshape(-1), out.reshape(-1))
        return out

    def normal_at(self, x, y) -> np.ndarray:
        """Unit upward normal of the seabed at each (x, y), shape (…, 3)."""
        x, y = (np.array(a, dtype=float) for a in np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float)))
        out = np.empty(x.shape + (3,))
        _normal_many(self.tables, x.reshape(-1), y.reshape(-1), out.reshape(-1, 3))
        return out


@njit(cache=True)
def _bilinear(sea, x, y):
    """(b, ∂b/∂x, ∂b/∂y) of the bilinear seabed at (x, y); slopes are 0 along an axis outside the grid."""
    ix0, ix1, fx = axis_weights(sea.x, x)
    iy0, iy1, fy = axis_weights(sea.y, y)
    b = sea.data
    c00, c01, c10, c11 = b[ix0, iy0, 0, 0, 0], b[ix0, iy1, 0, 0, 0], b[ix1, iy0, 0, 0, 0], b[ix1, iy1, 0, 0, 0]
    at_x0, at_x1 = c00 * (1.0 - fy) + c01 * fy, c10 * (1.0 - fy) + c11 * fy
    at_y0, at_y1 = c00 * (1.0 - fx) + c10 * fx, c01 * (1.0 - fx) + c11 * fx
    dx = sea.x[ix1] - sea.x[ix0]
    dy = sea.y[iy1] - sea.y[iy0]
    slope_x = (at_x1 - at_x0) / dx if dx > 0.0 else 0.0
    slope_y = (at_y1 - at_y0) / dy if dy > 0.0 else 0.0
    return at_y0 * (1.0 - fy) + at_y1 * fy, slope_x, slope_y


@njit(cache=True)
def seabed_z(sea, x, y):
    """Seabed elevation b(x, y) [m] of the seabed tables ``sea`` (GridTables)."""
    return _bilinear(sea, x, y)[0]


@njit(cache=True)
def seabed_z_and_normal(sea, x, y, normal):
    """b(x, y) [m], and the unit upward normal into ``normal`` (3,)."""
    b, slope_x, slope_y = _bilinear(sea, x, y)
    norm = math.sqrt(slope_x * slope_x + slope_y * slope_y + 1.0)
    normal[0] = -slope_x / norm
    normal[1] = -slope_y / norm
    normal[2] = 1.0 / norm
    return b


@njit(cache=True)
def _z_many(sea, x, y, out):
    for i in range(x.shape[0]):
        out[i] = seabed_z(sea, x[i], y[i])


@njit(cache=True)
def _normal_many(sea, x, y, out):
    for i in range(x.shape[0]):
        seabed_z_and_normal(sea, x[i], y[i], out[i])
