"""The water-kinematics and bathymetry input files of MoorDyn-C and MoorDyn-F, as data.

Text in, frozen dataclasses out; no physics here. Every reader raises
:class:`~pymoorfem.errors.InputFileError` for a missing file and :class:`~pymoorfem.errors.InputError`
naming the file, the 1-based line and the field for bad content. Fields are separated by blanks or
commas (MoorDyn-C splits on blanks; MoorDyn-F's list-directed reads also take commas).

MoorDyn-C v2.7 looks the water files up by fixed name in the input file's directory
(``Waves.cpp``, ``Waves/WaveGrid.cpp``, ``Waves/WaveSpectrum.cpp``; ``docs/waterkinematics.rst``):

=======================================  ==========================================================
``WaveKin``                              files read
=======================================  ==========================================================
0 none, 1 external (host's kinematics)   —
2 FFT grid, 4 FFT at the nodes           ``wave_frequencies.txt`` (+ ``water_grid.txt`` for 2)
3 time-series grid, 5 at the nodes       ``wave_elevation.txt`` (+ ``water_grid.txt`` for 3)
6 kinematics grid                        none defined by MoorDyn (refused, see :func:`files_needed`)
7 components summed at the nodes         ``wave_frequencies.txt``
=======================================  ==========================================================

``Currents``: 1 and 3 read ``current_profile.txt``, 2 and 4 ``current_profile_dynamic.txt``, 5
``current_profile_4d.txt``. MoorDyn-C 2.7 accepts WaveKin 4, 5, 6 and Currents 3, 4 but computes still
water for them (checked against the ``moordyn`` package in the tests); pymoorfem reads their files.

The 3-D seafloor (``SeafloorFile``) and MoorDyn-F's ``WtrDpth`` bathymetry are read by
:mod:`pymoorfem.io.bathymetry`, MoorDyn-F's ``WaterKin`` file by :mod:`pymoorfem.io.waterkin_file`.
Where a reader is stricter than MoorDyn (a grid node missing or given twice, an axis not increasing, a
row with the wrong number of fields), MoorDyn would silently use 0 or an undefined value; here it is an
error.
"""
from __future__ import annotations

import enum
import logging
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pymoorfem.errors import InputError, InputFileError, UnsupportedFeatureError
from pymoorfem.io.files import read_limited
from pymoorfem.io.options import parse_float

_log = logging.getLogger(__name__)

__all__ = [
    "WaveKin", "Currents", "WAVE_ELEVATION", "WAVE_FREQUENCIES", "WATER_GRID", "CURRENT_PROFILE",
    "CURRENT_PROFILE_DYNAMIC", "CURRENT_PROFILE_4D", "files_needed",
    "WaterGrid", "ElevationSeries", "FrequencyComponents", "SteadyCurrentProfile",
    "DynamicCurrentProfile", "CurrentGrid4D", "WaterKinematicsFiles", "read_lines", "tokens", "number",
    "integer", "numbers", "grid_axis", "index_on_axis", "frozen", "increasing",
    "read_water_grid", "read_wave_elevation", "read_wave_frequencies", "read_current_profile",
    "read_current_profile_dynamic", "read_current_profile_4d", "read_water_kinematics_files",
]

WAVE_ELEVATION = "wave_elevation.txt"
WAVE_FREQUENCIES = "wave_frequencies.txt"
WATER_GRID = "water_grid.txt"
CURRENT_PROFILE = "current_profile.txt"
CURRENT_PROFILE_DYNAMIC = "current_profile_dynamic.txt"
CURRENT_PROFILE_4D = "current_profile_4d.txt"


class WaveKin(enum.IntEnum):
    """MoorDyn-C's ``WaveKin`` option (``Waves/WaveOptions.hpp``)."""

    NONE = 0
    EXTERNAL = 1
    FFT_GRID = 2
    ELEVATION_GRID = 3
    FFT_NODE = 4
    ELEVATION_NODE = 5
    KINEMATICS_GRID = 6
    COMPONENTS_NODE = 7


class Currents(enum.IntEnum):
    """MoorDyn-C's ``Currents`` option."""

    NONE = 0
    STEADY_GRID = 1
    DYNAMIC_GRID = 2
    STEADY_NODE = 3
    DYNAMIC_NODE = 4
    GRID_4D = 5


_WAVE_FILES = {
    WaveKin.NONE: (), WaveKin.EXTERNAL: (),
    WaveKin.FFT_GRID: (WAVE_FREQUENCIES, WATER_GRID), WaveKin.ELEVATION_GRID: (WAVE_ELEVATION, WATER_GRID),
    WaveKin.FFT_NODE: (WAVE_FREQUENCIES,), WaveKin.ELEVATION_NODE: (WAVE_ELEVATION,),
    WaveKin.COMPONENTS_NODE: (WAVE_FREQUENCIES,),
}
_CURRENT_FILES = {
    Currents.NONE: (), Currents.STEADY_GRID: (CURRENT_PROFILE,), Currents.STEADY_NODE: (CURRENT_PROFILE,),
    Currents.DYNAMIC_GRID: (CURRENT_PROFILE_DYNAMIC,), Currents.DYNAMIC_NODE: (CURRENT_PROFILE_DYNAMIC,),
    Currents.GRID_4D: (CURRENT_PROFILE_4D,),
}


def files_needed(wave_kin: WaveKin, currents: Currents) -> tuple[str, ...]:
    """The file names MoorDyn-C reads for these modes (in the input file's directory).

    Raises
    ------
    UnsupportedFeatureError
        For ``WaveKin = 6``: MoorDyn-C defines no file for a velocity/acceleration/elevation grid
        ("TBD" in its sources, "Not implemented" in its docs).
    """
    wave_kin, currents = WaveKin(wave_kin), Currents(currents)
    if wave_kin is WaveKin.KINEMATICS_GRID:
        raise UnsupportedFeatureError("wave kinematics", field="WaveKin", detail=(
            "WaveKin = 6 (velocity, acceleration and elevation grid) has no input file format in MoorDyn-C "
            "2.7; give a precomputed grid through pymoorfem.physics.waves.WaveGrid instead"))
    names = _WAVE_FILES[wave_kin] + _CURRENT_FILES[currents]
    return tuple(dict.fromkeys(names))


# ------------------------------------------------------------------------------------------- data
def frozen(values, dtype=float) -> np.ndarray:
    arr = np.array(values, dtype=dtype)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class WaterGrid:
    """``water_grid.txt``: the x, y, z axes [m] of a wave grid (each strictly increasing)."""

    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    path: str


@dataclass(frozen=True, eq=False)
class ElevationSeries:
    """A wave-elevation time series at (0, 0): time [s] (strictly increasing), elevation [m]."""

    time: np.ndarray
    elevation: np.ndarray
    path: str


@dataclass(frozen=True, eq=False)
class FrequencyComponents:
    """``wave_frequencies.txt``: rows ``omega re im [heading]``.

    Attributes
    ----------
    omega : ndarray (n,)       angular frequency [rad/s], in file order
    amplitude : ndarray (n,)   complex amplitude re + i·im [m]
    heading : ndarray (n,)     propagation direction β [rad] (0 when the column is absent)
    lines : tuple of int       the file line of each row
    """

    omega: np.ndarray
    amplitude: np.ndarray
    heading: np.ndarray
    lines: tuple[int, ...]
    path: str


@dataclass(frozen=True, eq=False)
class SteadyCurrentProfile:
    """``current_profile.txt`` (or MoorDyn-F's CURRENT table): z [m] increasing → velocity (n, 3) [m/s]."""

    z: np.ndarray
    velocity: np.ndarray
    path: str


@dataclass(frozen=True, eq=False)
class DynamicCurrentProfile:
    """``current_profile_dynamic.txt``: depths z (nz,) [m], times (nt,) [s], velocity (nt, nz, 3) [m/s]."""

    z: np.ndarray
    time: np.ndarray
    velocity: np.ndarray
    path: str


@dataclass(frozen=True, eq=False)
class CurrentGrid4D:
    """``current_profile_4d.txt``: axes x, y, z [m], t [s] and velocity (nx, ny, nz, nt, 3) [m/s]."""

    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    t: np.ndarray
    velocity: np.ndarray
    path: str


@dataclass(frozen=True, eq=False)
class WaterKinematicsFiles:
    """The files one (WaveKin, Currents) pair reads; ``None`` for the files it does not use."""

    wave_kin: WaveKin
    currents: Currents
    grid: WaterGrid | None = None
    elevation: ElevationSeries | None = None
    frequencies: FrequencyComponents | None = None
    steady_current: SteadyCurrentProfile | None = None
    dynamic_current: DynamicCurrentProfile | None = None
    current_4d: CurrentGrid4D | None = None


# ----------------------------------------------------------------------------------------- lexing
def read_lines(path) -> list[str]:
    """The lines of a text file (LF or CRLF), or InputFileError naming it."""
    try:
        data = read_limited(path)
    except OSError as exc:
        raise InputFileError(f"cannot read file: {exc.strerror or exc}", path) from None
    return data.decode("utf-8", errors="replace").splitlines()


def tokens(text: str) -> list[str]:
    """Fields of a row, split on blanks and commas."""
    return text.replace(",", " ").split()


def number(text: str, path, line: int, field: str) -> float:
    """A finite float, or InputError naming path:line and the field."""
    value = parse_float(text)
    if value is None:
        raise InputError(f"expected a number, got {text!r}", path, line, field)
    return value


def integer(text: str, path, line: int, field: str) -> int:
    value = number(text, path, line, field)
    if value != int(value):
        raise InputError(f"expected an integer, got {text!r}", path, line, field)
    return int(value)


def numbers(fields, path, line: int, name: str) -> list[float]:
    return [number(t, path, line, name) for t in fields]


def increasing(values, path, line: int, field: str) -> np.ndarray:
    arr = np.asarray(values, dtype=float)
    if arr.size > 1 and not np.all(np.diff(arr) > 0):
        raise InputError(f"values must be strictly increasing, got {[float(v) for v in arr]}", path, line, field)
    return frozen(arr)


def _row_or_none(lines: list[str], index: int) -> list[str] | None:
    return tokens(lines[index]) if index < len(lines) else None


def grid_axis(kind_text: list[str], entries: list[str], path, line: int, field: str) -> np.ndarray:
    """One axis of a wave grid: type 0 (a single point at 0), 1 (a list), 2 (``first last n``).

    ``line`` is the file line of the type row; the entries are on the next line.
    """
    if not kind_text:
        raise InputError("missing grid axis type (0 single point, 1 list, 2 first/last/n)", path, line, field)
    kind = integer(kind_text[0], path, line, field)
    if kind == 0:
        return frozen([0.0])
    if kind == 1:
        if not entries:
            raise InputError("an axis of type 1 needs a list of coordinates", path, line + 1, field)
        return increasing(numbers(entries, path, line + 1, field), path, line + 1, field)
    if kind == 2:
        if len(entries) < 3:
            raise InputError(f"an axis of type 2 needs 'first last n', got {entries}", path, line + 1, field)
        first, last = (number(t, path, line + 1, field) for t in entries[:2])
        n = integer(entries[2], path, line + 1, field)
        if n < 2 or not last > first:
            raise InputError(f"an axis of type 2 needs n >= 2 and last > first, got {entries[:3]}",
                             path, line + 1, field)
        step = (last - first) / (n - 1)
        return frozen([first] + [first + i * step for i in range(1, n - 1)] + [last])
    raise InputError(f"grid axis type must be 0, 1 or 2, got {kind}", path, line, field)


# ---------------------------------------------------------------------------------------- readers
def read_water_grid(path) -> WaterGrid:
    """``water_grid.txt``: 3 header lines, then for x, y and z a type line and an entries line."""
    lines = read_lines(path)
    if len(lines) < 9:
        raise InputError(f"the water grid file needs 9 lines (3 headers, then type and entries for x, y, z), "
                         f"found {len(lines)}", path, len(lines) or None, "grid")
    axes = [grid_axis(tokens(lines[3 + 2 * k]), tokens(lines[4 + 2 * k]), path, 4 + 2 * k, name)
            for k, name in enumerate("xyz")]
    return WaterGrid(*axes, path=str(path))


def read_wave_elevation(path, skip_text_header: bool = False) -> ElevationSeries:
    """Rows ``time elevation`` (MoorDyn-C: no header; MoorDyn-F's WaveKinFile: text header lines allowed)."""
    rows, lines_of = [], []
    for number_, raw in enumerate(read_lines(path), start=1):
        fields = tokens(raw)
        if not fields:
            continue
        if skip_text_header and not rows and parse_float(fields[0]) is None:
            continue
        if len(fields) < 2:
            raise InputError(f"a row must hold 'time elevation', got {raw.strip()!r}", path, number_, "time elevation")
        rows.append(numbers(fields[:2], path, number_, "time elevation"))
        lines_of.append(number_)
    if len(rows) < 2:
        raise InputError("the wave elevation series needs at least 2 rows", path, None, "time elevation")
    data = np.array(rows)
    bad = np.flatnonzero(np.diff(data[:, 0]) <= 0)
    if bad.size:
        raise InputError("times must be strictly increasing", path, lines_of[bad[0] + 1], "time")
    return ElevationSeries(frozen(data[:, 0]), frozen(data[:, 1]), str(path))


def read_wave_frequencies(path) -> FrequencyComponents:
    """Rows ``omega re im [heading]``: ω [rad/s], complex amplitude [m], heading [rad] within ±2π."""
    omega, amp, heading, lines_of = [], [], [], []
    for number_, raw in enumerate(read_lines(path), start=1):
        fields = tokens(raw)
        if not fields:
            continue
        if len(fields) < 3:
            raise InputError(f"a row must hold 'omega re im [heading]', got {raw.strip()!r}", path, number_,
                             "omega re im heading")
        w, re, im = numbers(fields[:3], path, number_, "omega re im")
        beta = number(fields[3], path, number_, "heading") if len(fields) > 3 else 0.0
        if abs(beta) > 2.0 * math.pi:
            raise InputError(f"the heading is in radians and must lie within ±2π, got {beta}", path, number_,
                             "heading")
        if w < 0:
            raise InputError(f"frequencies must be >= 0 rad/s, got {w}", path, number_, "omega")
        omega.append(w)
        amp.append(complex(re, im))
        heading.append(beta)
        lines_of.append(number_)
    if len(omega) < 2:
        raise InputError("at least 2 frequency components are needed", path, None, "omega")
    return FrequencyComponents(frozen(omega), frozen(amp, complex), frozen(heading), tuple(lines_of),
                               str(path))


def read_current_profile(path) -> SteadyCurrentProfile:
    """``current_profile.txt``: 3 header lines, then rows ``z ux [uy [uz]]`` with z increasing."""
    rows, lines_of = [], []
    for number_, raw in enumerate(read_lines(path), start=1):
        fields = tokens(raw)
        if number_ <= 3 or not fields:
            continue
        if len(fields) < 2:
            raise InputError(f"a row must hold 'z ux [uy [uz]]', got {raw.strip()!r}", path, number_, "z ux uy uz")
        values = numbers(fields[:4], path, number_, "z ux uy uz")
        rows.append(values + [0.0] * (4 - len(values)))
        lines_of.append(number_)
    if not rows:
        raise InputError("the current profile holds no rows after its 3 header lines", path, None, "z ux uy uz")
    data = np.array(rows)
    bad = np.flatnonzero(np.diff(data[:, 0]) <= 0)
    if bad.size:
        raise InputError("z must be strictly increasing", path, lines_of[bad[0] + 1], "z")
    return SteadyCurrentProfile(frozen(data[:, 0]), frozen(data[:, 1:]), str(path))


def read_current_profile_dynamic(path) -> DynamicCurrentProfile:
    """``current_profile_dynamic.txt``: 4 headers, the depths (line 5), a header, then rows
    ``t ux(z1..zn) [uy(z1..zn) [uz(z1..zn)]]`` with t increasing."""
    lines = read_lines(path)
    if len(lines) < 7:
        raise InputError(f"the dynamic current file needs at least 7 lines, found {len(lines)}", path, None, "z")
    z = increasing(numbers(tokens(lines[4]), path, 5, "z"), path, 5, "z")
    nz = z.size
    if nz == 0:
        raise InputError("line 5 must list the depths z [m]", path, 5, "z")
    times, rows, lines_of = [], [], []
    for number_, raw in enumerate(lines[6:], start=7):
        fields = tokens(raw)
        if not fields:
            continue
        if len(fields) not in (nz + 1, 2 * nz + 1, 3 * nz + 1):
            raise InputError(f"a row must hold the time and {nz}, {2 * nz} or {3 * nz} velocities (ux, then uy, "
                             f"then uz at each depth), got {len(fields)} fields", path, number_, "t ux uy uz")
        values = numbers(fields, path, number_, "t ux uy uz")
        comps = np.zeros((3, nz))
        comps.flat[:len(values) - 1] = values[1:]
        times.append(values[0])
        rows.append(comps.T)
        lines_of.append(number_)
    if not rows:
        raise InputError("the dynamic current file holds no time rows", path, None, "t")
    bad = np.flatnonzero(np.diff(times) <= 0)
    if bad.size:
        raise InputError("times must be strictly increasing", path, lines_of[bad[0] + 1], "t")
    return DynamicCurrentProfile(z, frozen(times), frozen(np.array(rows)), str(path))


def index_on_axis(axis: np.ndarray, value: float, path, line: int, field: str) -> int:
    i = int(np.argmin(np.abs(axis - value)))
    span = float(axis[-1] - axis[0]) if axis.size > 1 else 1.0
    if abs(axis[i] - value) > 1e-6 * max(span, 1.0):
        raise InputError(f"{field} = {value} is not on the grid axis ({axis.size} values from {float(axis[0])} to "
                         f"{float(axis[-1])})", path, line, field)
    return i


def read_current_profile_4d(path) -> CurrentGrid4D:
    """``current_profile_4d.txt``: ``nx ny nz nt``, the x, y, z, t axes, then one row
    ``x y z t ux uy uz`` per grid point (each point exactly once).

    MoorDyn-C 2.7 skips the first data row (line 6) and leaves that point at 0; this reader reads it, and warns
    when that row is not zero: the velocity differs from MoorDyn's in the cells around that point, and below (or
    beside) the grid next to it, where both hold the edge value.
    """
    lines = read_lines(path)
    if len(lines) < 6:
        raise InputError("the 4-D current file needs the counts, 4 axes and data rows", path, None, "nx ny nz nt")
    counts = tokens(lines[0])
    if len(counts) < 4:
        raise InputError(f"line 1 must hold 'nx ny nz nt', got {lines[0].strip()!r}", path, 1, "nx ny nz nt")
    shape = [integer(t, path, 1, "nx ny nz nt") for t in counts[:4]]
    axes = []
    for k, name in enumerate("xyzt"):
        values = numbers(tokens(lines[1 + k]), path, 2 + k, name)
        if len(values) != shape[k] or shape[k] < 1:
            raise InputError(f"expected {shape[k]} {name} values, got {len(values)}", path, 2 + k, name)
        axes.append(increasing(values, path, 2 + k, name))
    velocity = np.zeros(tuple(shape) + (3,))
    seen = np.zeros(tuple(shape), dtype=np.int64)
    first_row = True
    for number_, raw in enumerate(lines[5:], start=6):
        fields = tokens(raw)
        if not fields:
            continue
        if len(fields) != 7:
            raise InputError(f"a row must hold 'x y z t ux uy uz', got {raw.strip()!r}", path, number_,
                             "x y z t ux uy uz")
        values = numbers(fields, path, number_, "x y z t ux uy uz")
        index = tuple(index_on_axis(axes[k], values[k], path, number_, name) for k, name in enumerate("xyzt"))
        if seen[index]:
            raise InputError(f"grid point {tuple(values[:4])} given twice (first at line {seen[index]})",
                             path, number_, "x y z t")
        seen[index] = number_
        velocity[index] = values[4:]
        if first_row and any(values[4:]):
            _log.warning("%s:%d: MoorDyn-C 2.7 skips this first row of the 4-D current (leaves (x, y, z, t) = %s "
                         "at 0 m/s); pymoorfem reads it, so the currents near that point, and below or beside the "
                         "grid next to it, differ from MoorDyn's", path, number_, tuple(values[:4]))
        first_row = False
    missing = np.argwhere(seen == 0)
    if missing.size:
        where = tuple(float(axes[k][i]) for k, i in enumerate(missing[0]))
        raise InputError(f"{len(missing)} grid points have no row, e.g. (x, y, z, t) = {where}", path, None,
                         "x y z t")
    return CurrentGrid4D(*axes, velocity=frozen(velocity), path=str(path))


def read_water_kinematics_files(folder, wave_kin: WaveKin, currents: Currents) -> WaterKinematicsFiles:
    """Read every file MoorDyn-C reads for this (WaveKin, Currents) pair from ``folder`` (the input
    file's directory)."""
    wave_kin, currents = WaveKin(wave_kin), Currents(currents)
    names = files_needed(wave_kin, currents)
    folder = Path(folder)
    readers = {
        WATER_GRID: ("grid", read_water_grid), WAVE_ELEVATION: ("elevation", read_wave_elevation),
        WAVE_FREQUENCIES: ("frequencies", read_wave_frequencies),
        CURRENT_PROFILE: ("steady_current", read_current_profile),
        CURRENT_PROFILE_DYNAMIC: ("dynamic_current", read_current_profile_dynamic),
        CURRENT_PROFILE_4D: ("current_4d", read_current_profile_4d),
    }
    found = {readers[name][0]: readers[name][1](folder / name) for name in names}
    return WaterKinematicsFiles(wave_kin, currents, **found)
