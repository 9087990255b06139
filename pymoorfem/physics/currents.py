"""Currents: MoorDyn-C's steady, dynamic and 4-D current profiles as grids of velocity.

Every current is a :class:`~pymoorfem.physics.grid_interpolation.GridTables` with 6 components per node
(u [m/s], then the fluid acceleration [m/s²], which MoorDyn sets to 0 for every current mode: a time-
varying current adds no Froude–Krylov or added-mass load in MoorDyn-C 2.7, and none here). Points
outside the grid take the nearest value in x, y and z, also above the free surface (MoorDyn-C
interpolates the raw z of the point, without stretching; its documentation's "zero above the
surface" is not what the code does).

* Currents 1 and 3 (``current_profile.txt``): U(z), one time. The "node" variant 3 (not implemented by
  MoorDyn-C 2.7, which gives still water) is the same interpolation evaluated at the node.
* Currents 2 (``current_profile_dynamic.txt``) and 5 (``current_profile_4d.txt``): resampled, as MoorDyn
  does, at the smallest step dt of the file's times, at t = i·dt for i = 0 … ⌊t_last/dt⌋ (clamped linear
  interpolation in time), then sampled periodically with MoorDyn's rule (period nt·dt, see
  :mod:`pymoorfem.physics.grid_interpolation`).
* Currents 4 (the "node" variant of 2): the file's table interpolated directly in (z, t), clamped in
  time, as MoorDyn's documentation describes the dynamic profile.

:func:`merged_into_waves` is MoorDyn's ``UnifyCurrentGrid``: the current sampled at the wave grid's
nodes and sample times and added to the wave kinematics (and then read at the stretched z).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from pymoorfem.physics.grid_interpolation import GridTables, grid_tables, sample

__all__ = ["steady_current", "dynamic_current", "dynamic_current_at_nodes", "current_4d", "uniform_current",
           "merged_into_waves"]

_COMPONENTS = 6


def _with_zero_acceleration(velocity: np.ndarray) -> np.ndarray:
    data = np.zeros(velocity.shape[:-1] + (_COMPONENTS,))
    data[..., :3] = velocity
    return data


def uniform_current(velocity) -> GridTables:
    """The same current velocity (3,) [m/s] everywhere."""
    u = np.asarray(velocity, dtype=float).reshape(1, 1, 1, 1, 3)
    return grid_tables([0.0], [0.0], [0.0], _with_zero_acceleration(u), t=[0.0])


def steady_current(profile) -> GridTables:
    """Currents 1/3: a :class:`~pymoorfem.io.water_kinematics.SteadyCurrentProfile` U(z)."""
    u = np.asarray(profile.velocity, dtype=float)[None, None, :, None, :]
    return grid_tables([0.0], [0.0], profile.z, _with_zero_acceleration(u), t=[0.0])


def _resampled_times(times) -> tuple[float, np.ndarray]:
    """MoorDyn's uniform time axis for a tabulated current: (dt, i·dt for i = 0 … ⌊t_last/dt⌋)."""
    times = np.asarray(times, dtype=float)
    if times.size == 1:
        return 0.0, times
    dt = float(np.min(np.diff(times)))
    n_t = int(math.floor(times[-1] / dt)) + 1
    return dt, np.arange(n_t) * dt


def _resample_in_time(times, values, new_times) -> np.ndarray:
    """Clamped linear interpolation of ``values`` (…, nt, c) from ``times`` to ``new_times``."""
    flat = values.reshape(-1, values.shape[-2], values.shape[-1])
    out = np.empty((flat.shape[0], new_times.size, flat.shape[-1]))
    for i in range(flat.shape[0]):
        for c in range(flat.shape[-1]):
            out[i, :, c] = np.interp(new_times, times, flat[i, :, c])
    return out.reshape(values.shape[:-2] + (new_times.size, values.shape[-1]))


def dynamic_current(profile) -> GridTables:
    """Currents 2: a :class:`~pymoorfem.io.water_kinematics.DynamicCurrentProfile`, resampled in time."""
    u = np.swapaxes(np.asarray(profile.velocity, dtype=float), 0, 1)          # (nz, nt, 3)
    dt, times = _resampled_times(profile.time)
    if dt == 0.0:
        return grid_tables([0.0], [0.0], profile.z, _with_zero_acceleration(u[None, None]), t=[0.0])
    u = _resample_in_time(profile.time, u, times)
    return grid_tables([0.0], [0.0], profile.z, _with_zero_acceleration(u[None, None]), dt)


def dynamic_current_at_nodes(profile) -> GridTables:
    """Currents 4: the dynamic profile interpolated directly in (z, t), clamped in time."""
    u = np.swapaxes(np.asarray(profile.velocity, dtype=float), 0, 1)[None, None]
    return grid_tables([0.0], [0.0], profile.z, _with_zero_acceleration(u), t=profile.time)


def current_4d(grid) -> GridTables:
    """Currents 5: a :class:`~pymoorfem.io.water_kinematics.CurrentGrid4D`, resampled in time."""
    u = np.asarray(grid.velocity, dtype=float)
    dt, times = _resampled_times(grid.t)
    if dt == 0.0:
        return grid_tables(grid.x, grid.y, grid.z, _with_zero_acceleration(u), t=[0.0])
    u = _resample_in_time(grid.t, u, times)
    return grid_tables(grid.x, grid.y, grid.z, _with_zero_acceleration(u), dt)


def merged_into_waves(wave_kinematics: GridTables, current: GridTables) -> GridTables:
    """The wave grid (data u, a, p_dyn) with ``current`` added at its nodes and sample times, in place (the
    wave grid's data array is changed and returned). A current uniform in x and y (one point on each
    axis: Currents 1 and 2) is sampled along z and t only and added to every (x, y)."""
    data = wave_kinematics.data
    g = wave_kinematics
    if current.x.size == 1 and current.y.size == 1:
        column = np.zeros((1, 1, g.z.size, g.t.size, _COMPONENTS))
        _add_current(current.x[:1], current.y[:1], g.z, g.t, current, column)
        data[..., :_COMPONENTS] += column
    else:
        _add_current(g.x, g.y, g.z, g.t, current, data)
    return wave_kinematics


@njit(cache=True)
def _add_current(x, y, z, t, current, data):
    """data[i, j, k, n, :6] += the current at (x_i, y_j, z_k, t_n)."""
    value = np.empty(_COMPONENTS)
    for i in range(x.shape[0]):
        for j in range(y.shape[0]):
            for k in range(z.shape[0]):
                for n in range(t.shape[0]):
                    sample(current, x[i], y[j], z[k], t[n], value)
                    for m in range(_COMPONENTS):
                        data[i, j, k, n, m] += value[m]
