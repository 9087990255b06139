"""Prescribed motion for a standalone run: motion time series, harmonic specs, MoorDyn-F driver files.

Three readers, all returning SI values (m, rad, s) and raising :class:`~pymoorfem.errors.InputError`
that names the file, the line and the field (or the spec text):

* :func:`read_motion_file` — the MoorDyn-F driver's motion file (``InputsMode = 1``): ``#`` comment
  lines, then rows ``time surge sway heave roll pitch yaw`` (e.g.
  ``r-test-cases/mdc_example_driver/MoorDynF_example/PtfmMotions.dat``). Separators may be blanks,
  tabs or commas, line ends LF or CRLF. Angles are in **degrees** in the current OpenFAST driver;
  older revisions used radians, so the unit is an explicit argument.
  → :class:`MotionSeries` with linear interpolation.
* :func:`parse_harmonic` — ``"DOF:AMP:PERIOD"`` specs of the CLI → :class:`HarmonicSpec`.
* :func:`read_driver_file` — the MoorDyn-F driver input (``md_driver.inp`` / ``.dvr``)
  → :class:`DriverInput`.

Nothing here knows the mooring ``System``: a DOF name such as ``body1_x`` is kept as
(object kind, id, component) for the caller to map onto its coupled-DOF vector.
"""
from __future__ import annotations

import logging
import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np

from pymoorfem.errors import InputError, InputFileError

__all__ = [
    "PLATFORM_DOFS",
    "MotionSeries",
    "read_motion_file",
    "HarmonicSpec",
    "parse_harmonic",
    "DriverInput",
    "read_driver_file",
]

log = logging.getLogger(__name__)

PLATFORM_DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
"""Column names of a 6-DOF motion row after the time."""

_ANGLE_UNITS = {"deg": math.pi / 180.0, "rad": 1.0}


def _angle_factor(angle_unit: str, where: str) -> float:
    try:
        return _ANGLE_UNITS[str(angle_unit).lower()]
    except KeyError:
        raise ValueError(f"{where}: angle_unit must be 'deg' or 'rad', got {angle_unit!r}") from None


# ----------------------------------------------------------------------------------------------
# motion time series
# ----------------------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class MotionSeries:
    """A tabulated motion, linearly interpolated.

    Attributes
    ----------
    time : numpy.ndarray, shape (n,)
        Strictly increasing times [s].
    values : numpy.ndarray, shape (n, k)
        Positions in SI units: [m] for translations, [rad] for the angle columns.
    names : tuple of str
        Column names (k of them), from the header when it has k+1 names, else ``PLATFORM_DOFS``
        (k = 6) or ``q0, q1, …``.
    path : str or None
        Source file.

    :meth:`at` returns the piecewise-linear interpolant and its derivative. The velocity is the slope
    of the interval containing t (half-open ``[t_i, t_i+1)``; the last interval includes its right end),
    so it is piecewise constant and jumps at the samples: it is the exact derivative of the position
    returned, which keeps position and velocity consistent for a host that integrates them. Outside
    ``[time[0], time[-1]]`` the position is held at the end value and the velocity is 0 (so a host
    starting at ``time[0]`` gets the first slope, not 0). A one-row series is a constant position.
    """

    time: np.ndarray
    values: np.ndarray
    names: tuple[str, ...] = ()
    path: str | None = None

    def __post_init__(self):
        t = np.array(self.time, dtype=float).reshape(-1)
        v = np.array(self.values, dtype=float)
        if v.ndim == 1:
            v = v.reshape(-1, 1)
        if v.shape[0] != t.size or t.size == 0:
            raise ValueError(f"MotionSeries: {t.size} times for values of shape {v.shape}")
        if t.size > 1 and not np.all(np.diff(t) > 0):
            raise ValueError("MotionSeries: time must be strictly increasing")
        t.setflags(write=False)
        v.setflags(write=False)
        object.__setattr__(self, "time", t)
        object.__setattr__(self, "values", v)
        names = tuple(self.names) or _default_names(v.shape[1])
        if len(names) != v.shape[1]:
            raise ValueError(f"MotionSeries: {len(names)} names for {v.shape[1]} columns")
        object.__setattr__(self, "names", names)

    @property
    def n_dofs(self) -> int:
        return self.values.shape[1]

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """(position (k,), velocity (k,)) at time t [s]; see the class notes."""
        time, vals = self.time, self.values
        if time.size == 1 or t < time[0]:
            return vals[0].copy(), np.zeros(self.n_dofs)
        if t >= time[-1]:
            if t == time[-1]:
                slope = (vals[-1] - vals[-2]) / (time[-1] - time[-2])
                return vals[-1].copy(), slope
            return vals[-1].copy(), np.zeros(self.n_dofs)
        i = int(np.searchsorted(time, t, side="right")) - 1
        h = time[i + 1] - time[i]
        slope = (vals[i + 1] - vals[i]) / h
        return vals[i] + (t - time[i]) * slope, slope


def _default_names(k: int) -> tuple[str, ...]:
    return PLATFORM_DOFS if k == 6 else tuple(f"q{i}" for i in range(k))


_SPLIT = re.compile(r"[\s,;]+")


def _tokens(text: str) -> list[str]:
    return [tok.strip('"\'') for tok in _SPLIT.split(text.strip()) if tok.strip('"\'')]


def _as_float(tok: str) -> float | None:
    try:
        x = float(tok.replace("D", "E").replace("d", "e"))
    except ValueError:
        return None
    return x


def read_motion_file(path, *, angle_unit: str = "deg", angle_columns=None) -> MotionSeries:
    """Read a MoorDyn-F driver motion file (InputsMode 1) or a similar time-series table.

    Parameters
    ----------
    path : str or os.PathLike
    angle_unit : {"deg", "rad"}
        Unit of the angle columns in the file (current OpenFAST: degrees; old revisions: radians).
        Angles are returned in radians.
    angle_columns : iterable of int, optional
        0-based indices (after the time column) of the angle columns. Default: ``(3, 4, 5)`` when a
        row has 6 values (surge sway heave roll pitch yaw), else none.

    Lines that are blank or start with ``#`` or ``!`` are comments; lines before the first data row
    in which no field is a number are header lines (the last one with the right number of names
    names the columns). After the first data row every row must hold the same number of numbers.
    Time must be strictly increasing.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise InputFileError(f"cannot read motion file: {exc.strerror or exc}", path=path) from None
    factor = _angle_factor(angle_unit, str(path))
    header_names: list[list[str]] = []
    rows: list[list[float]] = []
    row_lines: list[int] = []
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line:
            continue
        if line[0] in "#!":
            if not rows:
                header_names.append(_tokens(line.lstrip("#!")))
            continue
        toks = _tokens(line)
        nums = [_as_float(tok) for tok in toks]
        if not rows and all(x is None for x in nums):
            header_names.append(toks)
            continue
        for j, (tok, x) in enumerate(zip(toks, nums)):
            if x is None or not math.isfinite(x):
                name = "time" if j == 0 else f"column {j + 1}"
                raise InputError(f"not a finite number: {tok!r}", path=path, line=lineno, field=name)
        if rows and len(nums) != len(rows[0]):
            raise InputError(f"{len(nums)} fields, but the first data row (line {row_lines[0]}) "
                             f"has {len(rows[0])}", path=path, line=lineno)
        if len(nums) < 2:
            raise InputError("a row needs a time and at least one value", path=path, line=lineno)
        if rows and not nums[0] > rows[-1][0]:
            raise InputError(f"time {nums[0]!r} does not increase (previous row, line "
                             f"{row_lines[-1]}: {rows[-1][0]!r})", path=path, line=lineno,
                             field="time")
        rows.append(nums)
        row_lines.append(lineno)
    if not rows:
        raise InputError("no data rows (expected 'time value…' rows)", path=path)
    data = np.array(rows, dtype=float)
    k = data.shape[1] - 1
    if angle_columns is None:
        angle_columns = (3, 4, 5) if k == 6 else ()
    angle_columns = tuple(int(c) for c in angle_columns)
    for c in angle_columns:
        if not 0 <= c < k:
            raise ValueError(f"{path}: angle column {c} out of range for {k} values per row")
    values = data[:, 1:].copy()
    if angle_columns:
        values[:, list(angle_columns)] *= factor
    names: tuple[str, ...] = ()
    for cand in reversed(header_names):
        if len(cand) == k + 1:
            names = tuple(cand[1:])
            break
    return MotionSeries(data[:, 0], values, names, str(path))


# ----------------------------------------------------------------------------------------------
# harmonic specs
# ----------------------------------------------------------------------------------------------

_COMPONENTS = {"x": 0, "y": 1, "z": 2, "rx": 3, "ry": 4, "rz": 5,
               "surge": 0, "sway": 1, "heave": 2, "roll": 3, "pitch": 4, "yaw": 5}
_DOF_RE = re.compile(r"^(body|point|rod)(\d+)_([a-z]+)$", re.IGNORECASE)


@dataclass(frozen=True)
class HarmonicSpec:
    """A parsed ``DOF:AMP:PERIOD`` spec: a sinusoid of one coupled DOF, ramped in over some periods.

    Only the data: the motion it stands for, d(t) = A·r(t)·sin(2π t / period) added to the DOF's
    initial value, is evaluated outside ``io`` (:class:`pymoorfem.studies.driver.PrescribedMotion`,
    with the cosine ramp of :class:`pymoorfem.physics.ends.HarmonicMotion`).

    Attributes
    ----------
    spec : str
        The text parsed.
    dof : str
        The DOF as written (``body1_x``, ``point4_z``, ``3`` …).
    object_kind : {"body", "point", "rod"} or None
        None when the DOF was given as an index.
    object_id : int or None
        1-based object number.
    component : int or None
        0..5 = x, y, z, rx, ry, rz (also surge…yaw; points have only 0..2).
    index : int or None
        0-based coupled-DOF index when the DOF was given as a number.
    amplitude : float
        [m] for translations, [rad] for rotations (the spec gives degrees).
    period : float [s]
    ramp_cycles : float [-]
        Periods of the amplitude ramp (0: none).
    """

    spec: str
    dof: str
    object_kind: str | None
    object_id: int | None
    component: int | None
    index: int | None
    amplitude: float
    period: float
    ramp_cycles: float = 0.0

    @property
    def is_angle(self) -> bool:
        return self.component is not None and self.component >= 3


def parse_harmonic(spec: str, ramp_cycles: float = 0.0) -> HarmonicSpec:
    """Parse ``"DOF:AMP:PERIOD"``.

    DOF is ``body<n>_<x|y|z|rx|ry|rz|surge|sway|heave|roll|pitch|yaw>``, ``rod<n>_…`` (same
    components), ``point<n>_<x|y|z>`` or a 0-based coupled-DOF index. AMP is in m, or in degrees for a
    rotation (stored in radians; an index DOF is taken as given, in SI). PERIOD > 0 in s.
    ``ramp_cycles`` ≥ 0 is the ramp length in periods.
    """
    text = str(spec)
    parts = [p.strip() for p in text.split(":")]
    if len(parts) != 3 or not all(parts):
        raise InputError(f"harmonic motion spec {text!r} must be DOF:AMP:PERIOD, "
                         f"e.g. body1_x:2.0:12", field="spec")
    dof, amp_s, per_s = parts
    kind = obj_id = comp = index = None
    m = _DOF_RE.match(dof)
    if m:
        kind, obj_id, comp_name = m.group(1).lower(), int(m.group(2)), m.group(3).lower()
        comp = _COMPONENTS.get(comp_name)
        if comp is None or (kind == "point" and comp > 2) or obj_id < 1:
            allowed = "x, y, z" if kind == "point" else "x, y, z, rx, ry, rz (or surge … yaw)"
            raise InputError(f"harmonic motion spec {text!r}: bad DOF {dof!r} (object numbers "
                             f"start at 1; components: {allowed})", field="DOF")
    elif re.fullmatch(r"\d+", dof):
        index = int(dof)
    else:
        raise InputError(f"harmonic motion spec {text!r}: DOF {dof!r} is neither body<n>_<c>, "
                         f"point<n>_<c>, rod<n>_<c> nor a 0-based index", field="DOF")
    amp = _as_float(amp_s)
    if amp is None or not math.isfinite(amp):
        raise InputError(f"harmonic motion spec {text!r}: AMP {amp_s!r} is not a number",
                         field="AMP")
    period = _as_float(per_s)
    if period is None or not math.isfinite(period) or period <= 0.0:
        raise InputError(f"harmonic motion spec {text!r}: PERIOD {per_s!r} must be a number > 0 [s]",
                         field="PERIOD")
    ramp = float(ramp_cycles)
    if not math.isfinite(ramp) or ramp < 0.0:
        raise InputError(f"harmonic motion spec {text!r}: ramp cycles {ramp_cycles!r} must be >= 0",
                         field="ramp")
    if comp is not None and comp >= 3:
        amp = math.radians(amp)
    return HarmonicSpec(text, dof, kind, obj_id, comp, index, amp, period, ramp)


# ----------------------------------------------------------------------------------------------
# MoorDyn-F driver file
# ----------------------------------------------------------------------------------------------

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
    try:
        return kind(float(text)) if kind is int else kind(text)
    except ValueError:
        scan.unread.append(f"line {lineno}: {key} {text!r} is not a number")
        return None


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
        vals = [_as_float(tok) for tok in row.split()]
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
        lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
    except OSError as exc:
        raise InputFileError(f"cannot read driver file: {exc.strerror or exc}", path=path) from None
    if angle_unit is not None:
        _angle_factor(angle_unit, str(path))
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
    positions = _initial_positions(scan, max(1, num_turbines), _ANGLE_UNITS[angle_unit.lower()])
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
