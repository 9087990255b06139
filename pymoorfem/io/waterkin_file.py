"""MoorDyn-F's ``WaterKin`` option and water-kinematics input file, as data.

The option (``MoorDyn_Misc.f90``, ``setupWaterKin``) is empty (no water kinematics), the keyword
``SEASTATE`` (the host's SeaState module supplies the kinematics: an external source), or the name of a
file relative to the MoorDyn input file. A number is an error in MoorDyn-F.

The file has a fixed line layout (``r-test-cases/md_VIV/WaterKin.dat``)::

    1-2  free text
    3    WAVES header
    4    WaveKinMod   0 none, 1 elevation time series on the grid below, 2 SeaState spectrum on it
    5    WaveKinFile  the elevation series (time, elevation; text header lines allowed), quotes removed
    6    dtWave [s]
    7    WaveDir [deg]
    8-13 the x, y, z grid axes: a type line (0 single point, 1 list, 2 first/last/n) and an entries line
    14   CURRENT header
    15   CurrentMod   0 none, 1 the profile below, 2 SeaState's current on the z axis below
    then, for CurrentMod 1: up to 4 header lines and rows ``z ux uy`` until a row that is not numeric
    (z in any monotonic order: MoorDyn-F flips a decreasing table); for CurrentMod 2: a z axis.

The first field of lines 4-7 and 15 is the value, the rest is comment.
"""
from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pymoorfem.errors import InputError
from pymoorfem.io.options import parse_float
from pymoorfem.io.water_kinematics import (
    SteadyCurrentProfile, WaterGrid, frozen, grid_axis, increasing, integer, number, read_lines, tokens,
)

__all__ = ["WaterKinSource", "parse_waterkin_option", "WaterKinFile", "read_waterkin_file"]


class WaterKinSource(enum.Enum):
    """Where MoorDyn-F's water kinematics come from."""

    NONE = "none"
    SEASTATE = "SeaState (the host's kinematics)"
    FILE = "a WaterKin input file"


def parse_waterkin_option(text: str, path=None, line: int | None = None) -> tuple[WaterKinSource, str]:
    """(source, file name or '') for the text of MoorDyn-F's ``WaterKin`` option."""
    value = text.strip().strip('"').strip("'")
    if not value:
        return WaterKinSource.NONE, ""
    if value.upper() == "SEASTATE":
        return WaterKinSource.SEASTATE, ""
    if parse_float(value) is not None:
        raise InputError(f"WaterKin must be a file name or SEASTATE, got the number {value!r} (MoorDyn-F refuses "
                         "numeric entries)", path, line, "WaterKin")
    return WaterKinSource.FILE, value


@dataclass(frozen=True, eq=False)
class WaterKinFile:
    """A MoorDyn-F water-kinematics file.

    Attributes
    ----------
    wave_mode : int            WaveKinMod (0, 1 or 2)
    wave_kin_file : str        WaveKinFile as written ('' when empty)
    dt_wave : float            [s]
    heading : float            WaveDir [rad]
    grid : WaterGrid           the wave grid axes [m]
    current_mode : int         CurrentMod (0, 1 or 2)
    current : SteadyCurrentProfile or None   the table of CurrentMod 1 (z increasing, uz = 0)
    current_z : ndarray or None               the z axis of CurrentMod 2 [m]
    path : str
    lines : dict               field name → file line, for errors raised later
    """

    wave_mode: int
    wave_kin_file: str
    dt_wave: float
    heading: float
    grid: WaterGrid
    current_mode: int
    current: SteadyCurrentProfile | None
    current_z: np.ndarray | None
    path: str
    lines: dict


def _value(lines: list[str], index: int, path, field: str) -> str:
    fields = tokens(lines[index]) if index < len(lines) else []
    if not fields:
        raise InputError(f"expected the value of {field} first on this line", path, index + 1, field)
    return fields[0]


def _current_table(lines: list[str], start: int, path) -> SteadyCurrentProfile:
    """Rows ``z ux uy`` after up to 4 header lines, until a row that is not numeric (or the end)."""
    index = start
    while index < len(lines) and index < start + 4 and not _is_data(lines[index]):
        index += 1
    rows, lines_of = [], []
    while index < len(lines) and _is_data(lines[index]):
        values = [number(t, path, index + 1, "z ux uy") for t in tokens(lines[index])[:3]]
        rows.append(values)
        lines_of.append(index + 1)
        index += 1
    if not rows:
        raise InputError("CurrentMod 1 needs a table of rows 'z ux uy' after the current header lines", path,
                         start + 1, "z ux uy")
    data = np.array(rows)
    if data.shape[0] > 1 and data[0, 0] > data[-1, 0]:
        data, lines_of = data[::-1], lines_of[::-1]
    z = increasing(data[:, 0], path, lines_of[0], "z")
    velocity = np.column_stack([data[:, 1], data[:, 2], np.zeros(len(data))])
    return SteadyCurrentProfile(z, frozen(velocity), str(path))


def _is_data(text: str) -> bool:
    fields = tokens(text)
    return len(fields) >= 3 and all(parse_float(t) is not None for t in fields[:3])


def read_waterkin_file(path) -> WaterKinFile:
    """Read a MoorDyn-F water-kinematics file (layout in the module docstring)."""
    lines = read_lines(path)
    if len(lines) < 15:
        raise InputError(f"a WaterKin file needs at least 15 lines (waves and current sections), found "
                         f"{len(lines)}", path, None, "WaveKinMod")
    at = {"WaveKinMod": 4, "WaveKinFile": 5, "dtWave": 6, "WaveDir": 7, "CurrentMod": 15}
    wave_mode = integer(_value(lines, 3, path, "WaveKinMod"), path, 4, "WaveKinMod")
    wave_file = _value(lines, 4, path, "WaveKinFile").strip('"').strip("'")
    dt_wave = number(_value(lines, 5, path, "dtWave"), path, 6, "dtWave")
    heading = math.radians(number(_value(lines, 6, path, "WaveDir"), path, 7, "WaveDir"))
    axes = [grid_axis(tokens(lines[7 + 2 * k]), tokens(lines[8 + 2 * k]), path, 8 + 2 * k, name)
            for k, name in enumerate("xyz")]
    current_mode = integer(_value(lines, 14, path, "CurrentMod"), path, 15, "CurrentMod")
    for name, value, allowed in (("WaveKinMod", wave_mode, (0, 1, 2)), ("CurrentMod", current_mode, (0, 1, 2))):
        if value not in allowed:
            raise InputError(f"{name} must be 0, 1 or 2, got {value}", path, at[name], name)
    current, current_z = None, None
    if current_mode == 1:
        current = _current_table(lines, 15, path)
    elif current_mode == 2:
        if len(lines) < 17:
            raise InputError("CurrentMod 2 needs a z axis (type line and entries line)", path, 16, "z")
        current_z = grid_axis(tokens(lines[15]), tokens(lines[16]), path, 16, "current z")
    return WaterKinFile(wave_mode, wave_file, dt_wave, heading, WaterGrid(*axes, path=str(path)), current_mode,
                        current, current_z, str(Path(path)), at)
