"""The water's motion at any point and time: waves + currents over the seabed, one evaluation API.

:func:`build_water_kinematics` turns MoorDyn's ``WaveKin`` / ``Currents`` modes and their files
(:mod:`pymoorfem.io.water_kinematics`) into a :class:`WaterKinematics`, whose

* :meth:`WaterKinematics.kinematics_at` (points (n, 3) [m], t [s]) returns U (n, 3) [m/s],
  dU/dt (n, 3) [m/s²], ζ (n,) [m] and p_dyn (n,) [Pa] (plus the host's values for WaveKin 1);
* :attr:`WaterKinematics.tables` is the same field as plain arrays (:class:`WaterTables`, a namedtuple
  of arrays) for compiled code: :func:`water_at_point` ``(tables, x, y, z, t, out)`` fills
  ``out`` (8,) = [U (3), dU/dt (3), p_dyn, ζ] (indices in :mod:`pymoorfem.physics.waves`, ``OUT_*``)
  and can be called from any ``@njit`` kernel.

How MoorDyn's modes map (details in :mod:`~pymoorfem.physics.waves` and :mod:`~pymoorfem.physics.currents`):
WaveKin 0 and 1 have no wave field (1: :class:`ExternalWaveKinematics` holds the host's U and dU/dt at
its node list, added by :meth:`~WaterKinematics.kinematics_at`; ζ = p_dyn = 0 as in MoorDyn); 2 and 3
are a wave grid; 4, 5 and 7 are components summed at the point; 6 has no file format (refused). A grid
current (Currents 1, 2, 5) is merged into a wave grid (WaveKin 2, 3) when ``unify_current_grid`` is set,
as MoorDyn's default ``UnifyCurrentGrid = 1`` does; otherwise currents are added at the point's own z.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numba import njit

from pymoorfem.errors import InputError, ParameterError, UnsupportedFeatureError
from pymoorfem.io.water_kinematics import Currents, WaveKin, WaterKinematicsFiles
from pymoorfem.physics import currents as cur
from pymoorfem.physics import waves
from pymoorfem.physics.grid_interpolation import GridTables, accumulate, grid_tables
from pymoorfem.physics.seafloor import Seafloor, seabed_z

__all__ = ["WaterTables", "WaterKinematics", "Kinematics", "ExternalWaveKinematics", "water_at_point",
           "water_at_points", "build_water_kinematics", "water_kinematics_from_waterkin_file", "WAVES_NONE",
           "WAVES_GRID", "WAVES_COMPONENTS"]

_log = logging.getLogger(__name__)

WAVES_NONE, WAVES_GRID, WAVES_COMPONENTS = 0, 1, 2
"""The kinds of wave field in :attr:`WaterTables.wave_kind`."""


class WaterTables(NamedTuple):
    """The water field as plain arrays for compiled kernels (unused parts are 1-point zero grids)."""

    wave_kind: int
    wave_grid: GridTables         # u (3), a (3), p_dyn
    elevation: GridTables         # ζ
    components: waves.ComponentTables
    has_current: bool
    current: GridTables           # u (3), a (3)
    seafloor: GridTables          # b(x, y)
    mean_depth: float             # h̄ [m]: WtrDpth or −(mean 3-D seabed elevation); waves and stretching


@njit(cache=True)
def water_at_point(tables, x, y, z, t, out):
    """U, dU/dt, p_dyn, ζ at (x, y, z) [m], t [s] into ``out`` (8,)."""
    out[:] = 0.0
    if tables.wave_kind != WAVES_NONE:
        bottom = seabed_z(tables.seafloor, x, y)
        if tables.wave_kind == WAVES_GRID:
            waves.grid_wave_at(tables.wave_grid, tables.elevation, x, y, z, t, bottom, tables.mean_depth, out)
        else:
            waves.component_wave_at(tables.components, x, y, z, t, bottom, tables.mean_depth, out)
    if tables.has_current:
        accumulate(tables.current, x, y, z, t, out[0:6])


@njit(cache=True)
def water_at_points(tables, points, t, out):
    """:func:`water_at_point` for each row of ``points`` (n, 3), into ``out`` (n, 8)."""
    for i in range(points.shape[0]):
        water_at_point(tables, points[i, 0], points[i, 1], points[i, 2], t, out[i])


class Kinematics(NamedTuple):
    """The water's motion at n points: velocity (n, 3) [m/s], acceleration (n, 3) [m/s²], elevation (n,)
    [m] of the free surface above each point, dynamic pressure (n,) [Pa]."""

    velocity: np.ndarray
    acceleration: np.ndarray
    elevation: np.ndarray
    dynamic_pressure: np.ndarray


class ExternalWaveKinematics:
    """The host's water velocity and acceleration at a fixed list of nodes (MoorDyn's WaveKin = 1).

    MoorDyn's ``ExternalWaveKinInit`` fixes the nodes (line nodes, rod nodes, points, bodies, at their
    positions then); ``ExternalWaveKinSet(U, Ud, t)`` stores one value per node, used until set again.
    """

    def __init__(self, coordinates):
        coords = np.array(coordinates, dtype=float).reshape(-1, 3)
        coords.setflags(write=False)
        self._coordinates = coords
        self._velocity = np.zeros(coords.shape)
        self._acceleration = np.zeros(coords.shape)
        self.time: float | None = None

    @property
    def n(self) -> int:
        return self._coordinates.shape[0]

    @property
    def coordinates(self) -> np.ndarray:
        """The node positions (n, 3) [m] given at initialisation (read-only)."""
        return self._coordinates

    @property
    def velocity(self) -> np.ndarray:
        return self._velocity

    @property
    def acceleration(self) -> np.ndarray:
        return self._acceleration

    def set(self, velocity, acceleration, t: float) -> None:
        """Store the host's U (n, 3) [m/s] and dU/dt (n, 3) [m/s²] for time t [s]."""
        if self.n == 0:
            raise ParameterError("external wave kinematics", 0, "nodes (call the initialisation first)")
        u = np.array(velocity, dtype=float)
        ud = np.array(acceleration, dtype=float)
        for name, arr in (("U", u), ("Ud", ud)):
            if arr.size != 3 * self.n or not np.all(np.isfinite(arr)):
                raise ParameterError(name, arr.shape, f"{3 * self.n} finite values ({self.n} nodes × 3)")
        self._velocity = u.reshape(self.n, 3)
        self._acceleration = ud.reshape(self.n, 3)
        self.time = float(t)


@dataclass(frozen=True, eq=False)
class WaterKinematics:
    """Waves and currents over a seabed, evaluated by :meth:`kinematics_at` or, compiled, :func:`water_at_point`.

    Attributes
    ----------
    tables : WaterTables
    seafloor : Seafloor
    external : ExternalWaveKinematics or None    the host's kinematics (WaveKin 1)
    description : str                            what the field is made of, for logs and ``check``
    """

    tables: WaterTables
    seafloor: Seafloor
    external: ExternalWaveKinematics | None = None
    description: str = "still water"

    @property
    def is_still(self) -> bool:
        return self.tables.wave_kind == WAVES_NONE and not self.tables.has_current and self.external is None

    def kinematics_at(self, points, t: float) -> Kinematics:
        """The water's motion at ``points`` (n, 3) [m] at time t [s].

        With external kinematics, ``points`` must be the external node list (same count, same order).
        """
        pts = np.ascontiguousarray(np.asarray(points, dtype=float).reshape(-1, 3))
        out = np.empty((pts.shape[0], waves.OUT_SIZE))
        water_at_points(self.tables, pts, float(t), out)
        u, ud = out[:, waves.OUT_U], out[:, waves.OUT_UD]
        if self.external is not None:
            if pts.shape[0] != self.external.n:
                raise ParameterError("points", pts.shape[0], f"the {self.external.n} external wave-kinematics nodes")
            u, ud = u + self.external.velocity, ud + self.external.acceleration
        return Kinematics(np.ascontiguousarray(u), np.ascontiguousarray(ud),
                          out[:, waves.OUT_ZETA].copy(), out[:, waves.OUT_PDYN].copy())

    def with_external(self, coordinates) -> "WaterKinematics":
        """The same field plus an :class:`ExternalWaveKinematics` at ``coordinates`` (n, 3) [m]."""
        return WaterKinematics(self.tables, self.seafloor, ExternalWaveKinematics(coordinates),
                               self.description + " + the host's wave kinematics")


def _empty_grid(n_components: int) -> GridTables:
    return grid_tables([0.0], [0.0], [0.0], np.zeros((1, 1, 1, 1, n_components)), t=[0.0])


def _no_components() -> waves.ComponentTables:
    return waves.ComponentTables(np.zeros((6, 0)), 1.0, 0.0)


@dataclass(frozen=True)
class _Sea:
    gravity: float
    water_density: float
    depth: float        # h̄ [m]: WtrDpth, or minus the mean elevation of a 3-D seabed


def _need(value, what: str, files: WaterKinematicsFiles):
    if value is None:
        raise InputError(f"WaveKin = {int(files.wave_kin)}, Currents = {int(files.currents)} need {what}",
                         None, None, what)
    return value


def _wave_field(files: WaterKinematicsFiles, sea: _Sea, dt_wave: float):
    """(kind, wave grid or None, components or None) for the wave mode."""
    mode = files.wave_kin
    if mode in (WaveKin.NONE, WaveKin.EXTERNAL):
        return WAVES_NONE, None, None
    if mode is WaveKin.KINEMATICS_GRID:
        raise UnsupportedFeatureError("wave kinematics", field="WaveKin", detail=(
            "WaveKin = 6 has no input file format in MoorDyn-C 2.7; use WaveGrid.from_arrays"))
    if mode in (WaveKin.FFT_GRID, WaveKin.FFT_NODE):
        bins = waves.bins_from_frequencies(_need(files.frequencies, "wave_frequencies.txt", files))
    elif mode in (WaveKin.ELEVATION_GRID, WaveKin.ELEVATION_NODE):
        bins = waves.bins_from_elevation(_need(files.elevation, "wave_elevation.txt", files), dt_wave)
    else:  # WaveKin.COMPONENTS_NODE
        comps = waves.components_from_frequencies(_need(files.frequencies, "wave_frequencies.txt", files),
                                                  sea.gravity, sea.depth, sea.water_density)
        return WAVES_COMPONENTS, None, comps
    if mode in (WaveKin.FFT_GRID, WaveKin.ELEVATION_GRID):
        axes = _need(files.grid, "water_grid.txt", files)
        grid = waves.wave_grid(bins, axes.x, axes.y, axes.z, sea.gravity, sea.depth, sea.water_density)
        return WAVES_GRID, grid, None
    return WAVES_COMPONENTS, None, waves.components_from_bins(bins, sea.gravity, sea.depth, sea.water_density)


def _current_field(files: WaterKinematicsFiles) -> GridTables | None:
    mode = files.currents
    if mode is Currents.NONE:
        return None
    if mode in (Currents.STEADY_GRID, Currents.STEADY_NODE):
        return cur.steady_current(_need(files.steady_current, "current_profile.txt", files))
    if mode is Currents.DYNAMIC_GRID:
        return cur.dynamic_current(_need(files.dynamic_current, "current_profile_dynamic.txt", files))
    if mode is Currents.DYNAMIC_NODE:
        return cur.dynamic_current_at_nodes(_need(files.dynamic_current, "current_profile_dynamic.txt", files))
    return cur.current_4d(_need(files.current_4d, "current_profile_4d.txt", files))


def build_water_kinematics(files: WaterKinematicsFiles, *, depth: float, gravity: float = 9.80665,
                           water_density: float = 1025.0, dt_wave: float = 0.25, unify_current_grid: bool = True,
                           seafloor: Seafloor | None = None, external_nodes=None) -> WaterKinematics:
    """The water field of MoorDyn's (WaveKin, Currents) modes.

    Parameters
    ----------
    files : WaterKinematicsFiles       what :func:`~pymoorfem.io.water_kinematics.read_water_kinematics_files` read
    depth : float                      WtrDpth [m]: the flat seabed when ``seafloor`` is None
    gravity, water_density : float     g [m/s²], ρ_w [kg/m³]
    dt_wave : float                    dtWave [s] (WaveKin 3 and 5)
    unify_current_grid : bool          UnifyCurrentGrid: merge a grid current into a wave grid
    seafloor : Seafloor or None        the 3-D seabed (default: flat at −depth). Its mean depth h̄ is the
                                       depth of the dispersion relation and of the depth functions, and
                                       the stretching uses the local seabed (as MoorDyn-C 2.7)
    external_nodes : (n, 3) or None    the host's node list for WaveKin 1 (also settable later through
                                       :meth:`WaterKinematics.with_external`)
    """
    seafloor = Seafloor.flat(depth) if seafloor is None else seafloor
    sea = _Sea(float(gravity), float(water_density), -seafloor.mean_z)
    kind, grid, comps = _wave_field(files, sea, dt_wave)
    current = _current_field(files)
    parts = [f"WaveKin {int(files.wave_kin)} ({files.wave_kin.name})"] if files.wave_kin else []
    if current is not None:
        parts.append(f"Currents {int(files.currents)} ({files.currents.name})")
    if grid is not None and current is not None and unify_current_grid and files.currents in (
            Currents.STEADY_GRID, Currents.DYNAMIC_GRID, Currents.GRID_4D):
        grid = waves.WaveGrid(cur.merged_into_waves(grid.kinematics, current), grid.elevation)
        current = None
        parts.append("current merged into the wave grid")
    tables = WaterTables(
        kind, grid.kinematics if grid else _empty_grid(7), grid.elevation if grid else _empty_grid(1),
        comps if comps is not None else _no_components(), current is not None,
        current if current is not None else _empty_grid(6), seafloor.tables, sea.depth)
    water = WaterKinematics(tables, seafloor, None, ", ".join(parts) or "still water")
    if files.wave_kin is WaveKin.EXTERNAL and external_nodes is not None:
        water = water.with_external(external_nodes)
    _log.debug("water kinematics: %s", water.description)
    return water


def water_kinematics_from_waterkin_file(waterkin, *, depth: float, seafloor: Seafloor | None = None) -> WaterKinematics:
    """The water field of a MoorDyn-F WaterKin file (:class:`~pymoorfem.io.waterkin_file.WaterKinFile`).

    Supported: WaveKinMod 0 with CurrentMod 0 or 1 (the steady profile, U = (ux, uy, 0) at the point's
    z, clamped at the table's ends, as MoorDyn-F's ``getWaterKin``). WaveKinMod 1 and 2 and CurrentMod 2
    (MoorDyn-F's own FFT grid, or SeaState's spectrum and current) are refused, naming the file line.
    """
    for name, value in (("WaveKinMod", waterkin.wave_mode), ("CurrentMod", waterkin.current_mode)):
        if (name == "WaveKinMod" and value != 0) or (name == "CurrentMod" and value == 2):
            raise UnsupportedFeatureError("MoorDyn-F water kinematics", waterkin.path, waterkin.lines[name], name,
                                          f"{name} = {value}; only WaveKinMod 0 with CurrentMod 0 or 1 is supported")
    seafloor = Seafloor.flat(depth) if seafloor is None else seafloor
    current = cur.steady_current(waterkin.current) if waterkin.current_mode == 1 else None
    tables = WaterTables(WAVES_NONE, _empty_grid(7), _empty_grid(1), _no_components(), current is not None,
                         current if current is not None else _empty_grid(6), seafloor.tables, -seafloor.mean_z)
    description = "MoorDyn-F current profile" if current is not None else "still water"
    return WaterKinematics(tables, seafloor, None, f"{description} ({waterkin.path})")
