"""Prescribed motion for a standalone run: motion time series and harmonic specs.

Two readers, all returning SI values (m, rad, s) and raising :class:`~pymoorfem.errors.InputError`
that names the file, the line and the field (or the spec text):

* :func:`read_motion_file` — the MoorDyn-F driver's motion file (``InputsMode = 1``): ``#`` comment
  lines, then rows ``time surge sway heave roll pitch yaw`` (e.g.
  ``r-test-cases/mdc_example_driver/MoorDynF_example/PtfmMotions.dat``). Separators may be blanks,
  tabs or commas, line ends LF or CRLF. Angles are in **degrees** in the current OpenFAST driver;
  older revisions used radians, so the unit is an explicit argument.
  → :class:`MotionSeries` with linear interpolation.
* :func:`parse_harmonic` — ``"DOF:AMP:PERIOD"`` specs of the CLI → :class:`HarmonicSpec`.

The MoorDyn-F driver's own input file (``md_driver.inp``) is read by :mod:`pymoorfem.io.driver_file`.

Nothing here knows the mooring ``System``: a DOF name such as ``body1_x`` is kept as
(object kind, id, component) for the caller to map onto its coupled-DOF vector.
"""
from __future__ import annotations

import logging
import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pymoorfem.errors import InputError, InputFileError
from pymoorfem.io.files import read_limited
from pymoorfem.io.numbers import NumberSyntaxError, read_float

__all__ = [
    "PLATFORM_DOFS",
    "MotionSeries",
    "read_motion_file",
    "HarmonicSpec",
    "parse_harmonic",
    "angle_factor",
    "parse_float",
]

log = logging.getLogger(__name__)

PLATFORM_DOFS = ("surge", "sway", "heave", "roll", "pitch", "yaw")
"""Column names of a 6-DOF motion row after the time."""

_ANGLE_UNITS = {"deg": math.pi / 180.0, "rad": 1.0}


def angle_factor(angle_unit: str, where: str) -> float:
    """Radians per unit of ``angle_unit`` ("deg" or "rad"); ValueError naming ``where`` otherwise."""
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
_FORTRAN_D = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)[dD][+-]?[0-9]+")


def _tokens(text: str) -> list[str]:
    return [tok.strip('"\'') for tok in _SPLIT.split(text.strip()) if tok.strip('"\'')]


def _number(tok: str) -> float:
    """The finite number a token holds, as :func:`pymoorfem.io.numbers.read_float` reads it (ASCII digits
    only: ``٧٩٦.٧`` or ``１٠٠`` are refused), a Fortran ``D`` exponent accepted (MoorDyn-F's driver reads
    these files with Fortran, which reads ``1.0D3`` as 1000); NumberSyntaxError otherwise."""
    if _FORTRAN_D.fullmatch(tok):
        tok = tok.replace("D", "E").replace("d", "e")
    return read_float(tok)


def parse_float(tok: str) -> float | None:
    """The number a token holds (:func:`_number`), or None."""
    try:
        return _number(tok)
    except NumberSyntaxError:
        return None


def _not_a_number(tok: str) -> str:
    """Why ``tok`` is not a number of a motion or driver file."""
    try:
        _number(tok)
    except NumberSyntaxError as exc:
        return exc.reason
    return "not a number"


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
        text = read_limited(path).decode("utf-8", errors="replace")
    except OSError as exc:
        raise InputFileError(f"cannot read motion file: {exc.strerror or exc}", path=path) from None
    factor = angle_factor(angle_unit, str(path))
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
        nums = [parse_float(tok) for tok in toks]
        if not rows and all(x is None for x in nums):
            header_names.append(toks)
            continue
        for j, (tok, x) in enumerate(zip(toks, nums)):
            if x is None:
                name = "time" if j == 0 else f"column {j + 1}"
                raise InputError(f"not a finite number: {tok!r} ({_not_a_number(tok)})", path=path, line=lineno,
                                 field=name)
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
    amp = parse_float(amp_s)
    if amp is None or not math.isfinite(amp):
        raise InputError(f"harmonic motion spec {text!r}: AMP {amp_s!r} is not a number",
                         field="AMP")
    period = parse_float(per_s)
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
