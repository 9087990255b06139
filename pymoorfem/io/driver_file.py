"""The MoorDyn-F standalone driver's input file (``md_driver.inp`` / ``.dvr``) → :class:`DriverInput`.

Read leniently, as the driver reads it: ``value name [- description]`` lines matched by name, the
"Initial Positions" table, SI values (m, rad, s); what cannot be read is listed, not raised (see
:func:`read_driver_file`). Its motion file (``InputsMode = 1``) is :func:`pymoorfem.io.motion.read_motion_file`.
"""
from __future__ import annotations

import logging
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

from pymoorfem.errors import InputError, InputFileError

from .files import read_limited
from .motion import angle_factor, parse_float

__all__ = ["DriverInput", "read_driver_file"]

log = logging.getLogger(__name__)

# canonical field -> accepted names (lower case)
_DRIVER_KEYS: Mapping[str, tuple[str, ...]] = {
    "gravity": ("gravity", "g"),
    "water_density": ("rhow", "wtrdens", "wtrdnsty", "rho"),
    "water_depth": ("wtrdpth", "wtrdepth", "depth"),
    "md_input_file": ("mdinputfile",),
    "out_root_name": ("outrootname",),
    "t_max": ("tmax",),
    "dt_c": ("dtc",),
    "inputs_mode": ("inputsmode", "inputsmod"),
    "inputs_file": ("inputsfile",),
    "num_turbines": ("numturbines",),
    "echo": ("echo",),
}
_REQUIRED = ("md_input_file", "t_max", "dt_c")


@dataclass(frozen=True)
class DriverInput:
    """Fields of a MoorDyn-F standalone driver file that a standalone run can use.

    Attributes
    ----------
    path : str
        The driver file (absolute).
    md_input_file : str or None
        MoorDyn input file, resolved against the driver's directory.
    out_root_name : str or None
    t_max : float or None
        Total simulated time [s].
    dt_c : float or None
        Coupling time step [s].
    inputs_mode : int
        0: all coupled inputs zero; 1: time series from ``inputs_file``.
    inputs_file : str or None
        Motion file resolved against the driver's directory (None when empty).
    num_turbines : int
        0: OpenFAST mode (one platform); ≥ 1: FAST.Farm mode.
    gravity : float or None [m/s²]
    water_density : float or None [kg/m³]
    water_depth : float or None [m]
    initial_positions : tuple of tuple of float
        ``max(1, num_turbines)`` rows ``(ref_x, ref_y, surge, sway, heave, roll, pitch, yaw)`` in
        [m] and [rad].
    angle_unit : {"deg", "rad"}
        Unit the initial angles were read in (from the units row when it says ``(deg)`` or
        ``(rad)``, else the ``angle_unit`` argument).
    echo : bool
        Value of an ``Echo`` line (older driver revisions), False when absent.
    extra : Mapping[str, str]
        Other ``value name`` lines, keyed by name as written.
    unread : tuple of str
        What could not be read, each as ``"line N: why"`` (also logged as warnings), including
        missing required fields.
    """

    path: str
    md_input_file: str | None
    out_root_name: str | None
    t_max: float | None
    dt_c: float | None
    inputs_mode: int
    inputs_file: str | None
    num_turbines: int
    gravity: float | None
    water_density: float | None
    water_depth: float | None
    initial_positions: tuple[tuple[float, ...], ...]
    angle_unit: str
    echo: bool = False
    extra: Mapping[str, str] = field(default_factory=dict)
    unread: tuple[str, ...] = ()

    @property
    def initial_platform_position(self) -> tuple[float, ...]:
        """(surge, sway, heave, roll, pitch, yaw) [m, rad] of the first platform (zeros if none)."""
        if not self.initial_positions:
            return (0.0,) * 6
        row = self.initial_positions[0]
        return tuple(row[2:8])


def _unquote(tok: str) -> str:
    tok = tok.strip()
    if len(tok) >= 2 and tok[0] == tok[-1] and tok[0] in "\"'":
        return tok[1:-1]
    return tok


def _value_and_name(line: str) -> tuple[str, str] | None:
    """``"value" name - description`` → (value, name); a quoted value may hold blanks."""
    s = line.strip()
    if not s:
        return None
    if s[0] in "\"'":
        end = s.find(s[0], 1)
        if end < 0:
            return None
        value, rest = s[1:end], s[end + 1:].split()
    else:
        toks = s.split()
        value, rest = toks[0], toks[1:]
    if not rest:
        return None
    return value, rest[0]


@dataclass
class _DriverScan:
    """What a pass over a driver file's lines found: the ``value name`` fields by canonical key
    (text, line number), the other named values, the problems, and the initial-position rows."""

    fields: dict[str, tuple[str, int]] = field(default_factory=dict)
    extra: dict[str, str] = field(default_factory=dict)
    unread: list[str] = field(default_factory=list)
    initial_rows: list[tuple[int, str]] = field(default_factory=list)
    initial_units: str = ""


def _scan_driver_lines(lines: list[str]) -> _DriverScan:
    """Sort the lines of a driver file into :class:`_DriverScan` (see :func:`read_driver_file`)."""
    lookup = {alias: key for key, aliases in _DRIVER_KEYS.items() for alias in aliases}
    scan = _DriverScan()
    i, n = 0, len(lines)
    while i < n:
        line = lines[i].strip()
        lineno = i + 1
        i += 1
        if not line or line.startswith("!") or line.startswith("#"):
            continue
        if "---" in line:
            if "INITIAL POSITION" in line.upper():
                i = _scan_initial_positions(lines, i, scan)
            continue
        if line.upper().startswith("END"):
            break
        if lineno <= 2:  # the two free-text title lines
            continue
        vn = _value_and_name(line)
        if vn is None:
            scan.unread.append(f"line {lineno}: not a 'value name' line: {line[:60]!r}")
            continue
        value, name = vn
        key = lookup.get(name.lower())
        if key is None:
            scan.extra[name] = value
        else:
            scan.fields[key] = (value, lineno)
    return scan


def _scan_initial_positions(lines: list[str], i: int, scan: _DriverScan) -> int:
    """The "Initial Positions" section from line index ``i`` on: two header lines (names, units),
    then rows until END or the next section. Returns the index of the line after it."""
    n = len(lines)
    if i < n:
        i += 1
    if i < n:
        scan.initial_units = lines[i]
        i += 1
    while i < n:
        row = lines[i].strip()
        if "---" in row or row.upper().startswith("END"):
            break
        if row:
            scan.initial_rows.append((i + 1, row))
        i += 1
    return i


def _driver_number(scan: _DriverScan, key: str, kind=float):
    """The field ``key`` as a number (None when absent; noted in ``unread`` when not a number)."""
    if key not in scan.fields:
        return None
    text, lineno = scan.fields[key]
    value = parse_float(text)
    if value is None or (kind is int and value != int(value)):
        scan.unread.append(f"line {lineno}: {key} {text!r} is not {'an integer' if kind is int else 'a number'}")
        return None
    return kind(value)


def _driver_path(scan: _DriverScan, key: str, folder: Path) -> str | None:
    """The file named by field ``key``, resolved against the driver's ``folder`` (None when empty)."""
    if key not in scan.fields:
        return None
    text = _unquote(scan.fields[key][0])
    if not text:
        return None
    p = Path(text)
    return os.path.normpath(p if p.is_absolute() else (folder / p))


def _initial_positions(scan: _DriverScan, n_rows: int, factor: float) -> tuple[tuple[float, ...], ...]:
    """The first ``n_rows`` initial-position rows (ref_X ref_Y surge sway heave roll pitch yaw), the
    angles times ``factor`` (to radians); bad or missing rows are noted in ``unread``."""
    positions = []
    for lineno, row in scan.initial_rows[:n_rows]:
        vals = [parse_float(tok) for tok in row.split()]
        if len(vals) < 8 or any(v is None for v in vals[:8]):
            scan.unread.append(f"line {lineno}: initial position row needs 8 numbers "
                               f"(ref_X ref_Y surge sway heave roll pitch yaw): {row[:60]!r}")
            continue
        v = [float(x) for x in vals[:8]]
        v[5:8] = [a * factor for a in v[5:8]]
        positions.append(tuple(v))
    if len(scan.initial_rows) < n_rows:
        scan.unread.append(f"{len(scan.initial_rows)} initial position rows for max(1, NumTurbines) = {n_rows}")
    return tuple(positions)


def read_driver_file(path, *, angle_unit: str | None = None) -> DriverInput:
    """Read a MoorDyn-F driver input file (``md_driver.inp``, ``md_driver.dvr``), leniently.

    Parameters
    ----------
    path : str or os.PathLike
    angle_unit : {"deg", "rad"}, optional
        Unit of the initial angles. Default: what the units row under "Initial Positions" says
        (``(deg)`` / ``(rad)``), and degrees (current OpenFAST) when it says neither.

    Lines ``value name [- description]`` are matched by name, case-insensitively, wherever they are;
    an unparsable value, an unknown name or a missing required field (MDInputFile, TMax, dtC) is
    listed in :attr:`DriverInput.unread` rather than raised. Raises InputFileError when the file
    cannot be read and InputError when it holds none of the driver fields.
    """
    path = Path(path).resolve()
    try:
        lines = read_limited(path).decode("utf-8", errors="replace").splitlines()
    except OSError as exc:
        raise InputFileError(f"cannot read driver file: {exc.strerror or exc}", path=path) from None
    if angle_unit is not None:
        angle_factor(angle_unit, str(path))
    scan = _scan_driver_lines(lines)
    if not scan.fields:
        raise InputError("no MoorDyn driver fields found (expected lines such as "
                         "'\"moordyn.dat\" MDInputFile' and '60 TMax')", path=path)
    for key in _REQUIRED:
        if key not in scan.fields:
            scan.unread.append(f"missing required field {_DRIVER_KEYS[key][0]}")
    fields = scan.fields
    echo_text = _unquote(fields["echo"][0]).lower() if "echo" in fields else "false"
    num_turbines = _driver_number(scan, "num_turbines", int)
    num_turbines = 0 if num_turbines is None else num_turbines
    inputs_mode = _driver_number(scan, "inputs_mode", int)
    if angle_unit is None:
        angle_unit = "rad" if "(rad)" in scan.initial_units.lower() else "deg"
    positions = _initial_positions(scan, max(1, num_turbines), angle_factor(angle_unit, str(path)))
    numbers = {key: _driver_number(scan, key) for key in ("t_max", "dt_c", "gravity", "water_density", "water_depth")}
    for msg in scan.unread:
        log.warning("%s: %s", path, msg)
    return DriverInput(
        path=str(path),
        md_input_file=_driver_path(scan, "md_input_file", path.parent),
        out_root_name=_unquote(fields["out_root_name"][0]) if "out_root_name" in fields else None,
        inputs_mode=0 if inputs_mode is None else inputs_mode,
        inputs_file=_driver_path(scan, "inputs_file", path.parent),
        num_turbines=num_turbines,
        initial_positions=positions,
        angle_unit=angle_unit.lower(),
        echo=echo_text in ("true", "t", "1"),
        extra=dict(scan.extra),
        unread=tuple(scan.unread),
        **numbers,
    )
