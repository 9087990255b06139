"""Output files in MoorDyn-C's layout: ``<base>.out``, ``<base>_Line<n>.out``, ``<base>_Body<n>.out``.

The writers take plain numbers and arrays (they know nothing of the mooring ``System``), and
reproduce what MoorDyn-C v2.7.2 writes byte for byte in layout (verified by running the real
library, see ``tests/io/test_outputs.py``):

Main file ``<base>.out``
    Header ``Time`` right-aligned in 10 columns, then each channel name *as typed* in the input file
    right-aligned in 20 columns (no other separator, so a name of 20+ characters touches its
    neighbour, as in MoorDyn). When ``WriteUnits`` is 1 a units row follows: ``(s)`` in 10 columns,
    then each unit in 20 columns (:func:`units_of`; only the time unit has parentheses). Data rows:
    time as ``%10.4f``, each value as ``%20.7e``. Lines end with ``\\n`` and carry no trailing blanks.
    Without OUTPUTS the file still exists, with the ``Time`` column only.

Line file ``<base>_Line<n>.out``
    Same widths and number format; columns in the fixed flag order ``p K v U D V t c s d b`` whatever
    the order of the flags in the input (see :data:`LINE_FLAG_ORDER`); units in parentheses; the units
    row obeys ``WriteUnits`` too. MoorDyn creates the file only when the flags contain one of
    ``pvUDVKctsd`` (:func:`line_file_wanted`; ``b`` alone gives no file).

Body file ``<base>_Body<n>.out``
    Always created, with **no header and no units row** (whatever ``WriteUnits``): each row is
    ``t x y z roll pitch yaw`` (position [m], Euler angles [deg]) in C++'s default stream format
    (``%g``, 6 significant digits), separated by a tab and a blank (``"\\t "``).

Throttling (``dtOut``)
    MoorDyn-C writes every file in one call made by ``Init`` (at t = 0 with dt = 0) and after each
    ``Step`` (with the internal time t reached and the caller's coupling step dt). With
    ``dtOut > 0`` the call writes nothing when ``t < (floor((t - dt) / dtOut) + 1) * dtOut``, i.e. it
    writes when a multiple of dtOut falls in ``(t - dt, t]``. There is no memory of the last written
    time. Consequences: with dtOut > 0 **the t = 0 row of Init is never written**; a row is written
    at the first step that reaches or passes each multiple of dtOut. Because the test is evaluated on
    MoorDyn's accumulated floating-point time, the rows it picks depend on the last bits of t (with
    dtM = 1 ms and dt = 0.1 s, MoorDyn's t after the first step is 0.09999999999999999, so that step
    *is* written as if it covered t = 0). :func:`output_due` evaluates exactly this expression, in the
    same order of floating-point operations; feed it the same t and dt and it picks the same rows.
    With dtOut = 0 every call writes.

File names (:func:`output_paths`)
    ``<dir of input>/<basename>.out`` etc., where basename is the input file name up to its *last*
    dot: ``lines.txt`` → ``lines``, ``a.b.txt`` → ``a.b``, ``noext`` → ``noext``, ``trail.`` →
    ``trail``, and ``.hidden`` → ``""`` (MoorDyn then writes ``.out``, ``_Line1.out``…). Dots in the
    directory part do not count.

Python users who want arrays instead of files can use :class:`OutputRecorder`.
"""
from __future__ import annotations

import math
from typing import Mapping, Sequence

import numpy as np

from pymoorfem.io.model import OutputChannel, OutputQuantity
from pymoorfem.io.output_files import FileWriter, output_base, output_paths

__all__ = [
    "TIME_WIDTH",
    "COLUMN_WIDTH",
    "LINE_FLAG_ORDER",
    "LINE_QUANTITIES",
    "BODY_COLUMNS",
    "BODY_UNITS",
    "units_of",
    "output_due",
    "line_file_wanted",
    "line_columns",
    "output_base",
    "output_paths",
    "MainOutputWriter",
    "LineOutputWriter",
    "BodyOutputWriter",
]

TIME_WIDTH = 10
"""Width of the time column (header ``Time``, units ``(s)``, values ``%10.4f``)."""
COLUMN_WIDTH = 20
"""Width of every other column (values ``%20.7e``)."""

_UNITS = {
    "P": "m", "R": "deg", "V": "m/s", "RV": "deg/s", "A": "m/s^2", "RA": "deg/s^2",
    "TEN": "N", "TENA": "N", "TENB": "N", "F": "N", "M": "N*m", "SUB": "(frac)",
}


def units_of(quantity: OutputQuantity | str) -> str:
    """Units MoorDyn-C prints for an output quantity in the ``.out`` units row.

    ``PX..PZ`` m, ``RX..RZ`` deg, ``VX..VZ`` m/s, ``RVX..`` deg/s, ``AX..`` m/s^2, ``RAX..`` deg/s^2,
    ``TEN``/``TENA``/``TENB`` and ``FX..`` N, ``MX..`` N*m, ``SUB`` (frac) (submerged fraction; the
    only channel unit in parentheses). Accepts the enum or its name (case-insensitive; ``T`` = TEN).
    """
    name = quantity.value if isinstance(quantity, OutputQuantity) else str(quantity).upper()
    if name == "T":
        name = "TEN"
    if name in _UNITS:
        return _UNITS[name]
    if name[-1:] in ("X", "Y", "Z") and name[:-1] in _UNITS:
        return _UNITS[name[:-1]]
    raise ValueError(f"unknown MoorDyn output quantity {quantity!r}")


def output_due(t: float, dt: float, dt_out: float) -> bool:
    """MoorDyn-C's output throttle: does the output call at time ``t`` after a step ``dt`` write?

    Parameters
    ----------
    t : float
        Time reached [s] (0 for the Init call).
    dt : float
        Coupling step that led to ``t`` [s] (0 for the Init call).
    dt_out : float
        Output period ``dtOut`` [s]; ``<= 0`` means every call writes.
    """
    if dt_out <= 0.0:
        return True
    return not (t < (math.floor((t - dt) / dt_out) + 1.0) * dt_out)


class _Throttle:
    """Remembers the previous call's time so that ``dt`` may be omitted."""

    def __init__(self, dt_out: float):
        dt_out = float(dt_out)
        if not math.isfinite(dt_out) or dt_out < 0.0:
            raise ValueError(f"dt_out must be a finite number >= 0 [s], got {dt_out!r}")
        self.dt_out = dt_out
        self._t_prev: float | None = None

    def due(self, t: float, dt: float | None) -> bool:
        t = float(t)
        if dt is None:
            dt = t - (0.0 if self._t_prev is None else self._t_prev)
        self._t_prev = t
        return output_due(t, float(dt), self.dt_out)


def _header_row(first: str, cells: Sequence[str]) -> str:
    return f"{first:>{TIME_WIDTH}}" + "".join(f"{c:>{COLUMN_WIDTH}}" for c in cells) + "\n"


_ROW_FORMATS: dict[int, str] = {}


def _data_row(t: float, values) -> str:
    """The time and the values in MoorDyn's widths (one printf-style format per row length)."""
    values = tuple(values.tolist()) if type(values) is np.ndarray else tuple(float(v) for v in values)
    fmt = _ROW_FORMATS.get(len(values))
    if fmt is None:
        fmt = _ROW_FORMATS[len(values)] = f"%{TIME_WIDTH}.4f" + f"%{COLUMN_WIDTH}.7e" * len(values) + "\n"
    return fmt % ((float(t),) + values)


class _ThrottledWriter(FileWriter):
    """An output file whose rows pass the dtOut throttle (:func:`output_due`)."""

    def __init__(self, path, dt_out: float):
        self._throttle = _Throttle(dt_out)
        super().__init__(path)

    @property
    def dt_out(self) -> float:
        return self._throttle.dt_out


class _TableWriter(_ThrottledWriter):
    """An output file of columns: the header row of ``names`` and, with ``write_units``, the units row are
    written on construction (MoorDyn's main, line and rod files)."""

    def __init__(self, path, names: Sequence[str], units: Sequence[str], write_units: bool, dt_out: float):
        self.names, self.units = tuple(names), tuple(units)
        self.write_units = bool(write_units)
        super().__init__(path, dt_out)
        self._emit(_header_row("Time", self.names))
        if self.write_units:
            self._emit(_header_row("(s)", self.units))


class MainOutputWriter(_TableWriter):
    """Writer of the main ``<base>.out`` file.

    Parameters
    ----------
    path : str or os.PathLike
        File to create (truncated if present); see :func:`output_paths`.
    channels : sequence of OutputChannel
        The OUTPUTS channels in file order; the header prints ``name_as_typed``.
    write_units : bool
        The ``WriteUnits`` option: write the units row.
    dt_out : float
        The ``dtOut`` option [s] (0: every call writes).

    The header (and units row) are written on construction. Call :meth:`write` once after Init
    (``t = 0``, ``dt = 0``) and once after every coupling step, as MoorDyn does.
    """

    def __init__(self, path, channels: Sequence[OutputChannel], write_units: bool, dt_out: float):
        self.channels = tuple(channels)
        super().__init__(path, [c.name_as_typed for c in self.channels], [units_of(c.quantity) for c in self.channels],
                         write_units, dt_out)

    def write(self, t: float, values: Sequence[float], dt: float | None = None) -> bool:
        """Append a row if the dtOut throttle lets it through; return whether it was written.

        Parameters
        ----------
        t : float
            Time [s].
        values : sequence of float
            One value per channel, in the units of :func:`units_of` (angles in degrees).
        dt : float, optional
            The coupling step that led to ``t`` [s]; default: ``t`` minus the previous call's ``t``
            (0 at the first call when it is made at t = 0, as for Init).
        """
        values = np.asarray(values, dtype=float).reshape(-1)
        if values.size != len(self.channels):
            raise ValueError(f"{self.path.name}: {values.size} values given for "
                             f"{len(self.channels)} channels {list(self.names)}")
        if not self._throttle.due(t, dt):
            return False
        self._emit(_data_row(t, values))
        return True


LINE_FLAG_ORDER = "pKvUDVtcsdb"
"""The order of the column groups in a line file, whatever the order of the flags in the input."""

# flag -> (keyword of LineOutputWriter.write, per "node"/"seg", name suffixes, unit)
_LINE_FLAGS: Mapping[str, tuple[str, str, tuple[str, ...], str]] = {
    "p": ("positions", "node", ("px", "py", "pz"), "(m)"),
    "K": ("curvature", "node", ("Ku",), "(1/m)"),
    "v": ("velocities", "node", ("vx", "vy", "vz"), "(m/s)"),
    "U": ("fluid_velocity", "node", ("Ux", "Uy", "Uz"), "(m/s)"),
    "D": ("drag", "node", ("Dx", "Dy", "Dz"), "(N)"),
    "V": ("viv", "node", ("Vx", "Vy", "Vz"), "(N)"),
    "t": ("segment_tension", "seg", ("Te",), "(N)"),
    "c": ("damping", "seg", ("cx", "cy", "cz"), "(N)"),
    "s": ("strain", "seg", ("St",), "(-)"),
    "d": ("strain_rate", "seg", ("dSt",), "(-/s)"),
    "b": ("seabed", "node", ("bx", "by", "bz"), "(N)"),
}

#: the keywords of :meth:`LineOutputWriter.write`: the quantity of each flag
LINE_QUANTITIES = frozenset(key for key, _, _, _ in _LINE_FLAGS.values())


def line_file_wanted(flags: str) -> bool:
    """Whether MoorDyn-C creates ``<base>_Line<n>.out`` for these LineOutputs flags.

    True when the flags contain any of ``pvUDVKctsd``; ``b`` alone (or ``-``) gives no file.
    """
    return any(ch in "pvUDVKctsd" for ch in (flags or ""))


def line_columns(flags: str, n_segments: int) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(names, units) of the data columns (without Time) of a line file.

    Nodes are numbered 0..N, segments 1..N. Flags outside ``pKvUDVtcsdb`` (e.g. ``-``) are ignored.
    """
    n = _check_segments(n_segments)
    names: list[str] = []
    units: list[str] = []
    for flag in LINE_FLAG_ORDER:
        if flag not in flags:
            continue
        _, where, suffixes, unit = _LINE_FLAGS[flag]
        items = [f"Node{i}" for i in range(n + 1)] if where == "node" else \
            [f"Seg{j}" for j in range(1, n + 1)]
        for item in items:
            for suffix in suffixes:
                names.append(item + suffix)
                units.append(unit)
    return tuple(names), tuple(units)


def _check_segments(n_segments) -> int:
    n = int(n_segments)
    if n != n_segments or n < 1:
        raise ValueError(f"n_segments must be an integer >= 1, got {n_segments!r}")
    return n


class LineOutputWriter(_TableWriter):
    """Writer of ``<base>_Line<n>.out``.

    Parameters
    ----------
    path : str or os.PathLike
    line_id : int
        1-based line number (for messages).
    flags : str
        The LineOutputs field, e.g. ``"pt"``; see :data:`LINE_FLAG_ORDER`.
    n_segments : int
        N: nodes 0..N, segments 1..N.
    write_units : bool
        ``WriteUnits`` (default True, MoorDyn's default).
    dt_out : float
        ``dtOut`` [s] (default 0: every call writes).
    """

    def __init__(self, path, line_id: int, flags: str, n_segments: int, *,
                 write_units: bool = True, dt_out: float = 0.0):
        self.line_id = int(line_id)
        self.flags = "".join(f for f in LINE_FLAG_ORDER if f in (flags or ""))
        self.n_segments = _check_segments(n_segments)
        super().__init__(path, *line_columns(self.flags, self.n_segments), write_units, dt_out)

    def write(self, t: float, *, dt: float | None = None, **quantities) -> bool:
        """Append a row (if the dtOut throttle lets it through) with the columns the flags ask for.

        The quantities are keywords, one per flag (:data:`LINE_QUANTITIES`). Per node (N+1 rows):
        ``positions`` [m], ``velocities`` [m/s], ``fluid_velocity`` [m/s], ``drag`` [N], ``viv`` [N],
        ``seabed`` [N] as (N+1, 3); ``curvature`` [1/m] as (N+1,). Per segment (N rows):
        ``segment_tension`` [N] (|T| without damping), ``strain`` [-], ``strain_rate`` [1/s] as (N,);
        ``damping`` [N] as (N, 3). Quantities the flags do not ask for are ignored; a missing requested
        one raises ValueError, an unknown keyword TypeError. ``dt`` as in :meth:`MainOutputWriter.write`.
        Returns whether a row was written.
        """
        for key in quantities:
            if key not in LINE_QUANTITIES:
                raise TypeError(f"{type(self).__qualname__}.write() got an unexpected keyword argument {key!r}")
        given = quantities
        n = self.n_segments
        parts = []
        for flag in self.flags:
            key, where, suffixes, _ = _LINE_FLAGS[flag]
            arr = given.get(key)
            if arr is None:
                raise ValueError(f"line {self.line_id}: output flag '{flag}' needs {key}, "
                                 f"which was not given")
            rows = n + 1 if where == "node" else n
            shape = (rows, 3) if len(suffixes) == 3 else (rows,)
            arr = np.asarray(arr, dtype=float)
            if arr.shape != shape:
                raise ValueError(f"line {self.line_id}: {key} must have shape {shape} "
                                 f"({rows} {where}s), got {arr.shape}")
            parts.append(arr.reshape(-1))
        if not self._throttle.due(t, dt):
            return False
        self._emit(_data_row(t, np.concatenate(parts) if parts else ()))
        return True


BODY_COLUMNS = ("Time", "X", "Y", "Z", "Roll", "Pitch", "Yaw")
"""Names :func:`read_out_file` gives the (headerless) columns of a body file."""
BODY_UNITS = ("(s)", "(m)", "(m)", "(m)", "(deg)", "(deg)", "(deg)")


def _fmt_g(v: float) -> str:
    # C++ ostream default for double: %g with 6 significant digits ("-0", "1e-05", "inf", "nan").
    return f"{v:g}"


class BodyOutputWriter(_ThrottledWriter):
    """Writer of ``<base>_Body<n>.out``: no header, rows ``t x y z roll pitch yaw``.

    Parameters
    ----------
    path : str or os.PathLike
    body_id : int
        1-based body number (for messages).
    dt_out : float
        ``dtOut`` [s] (default 0: every call writes).
    """

    def __init__(self, path, body_id: int, *, dt_out: float = 0.0):
        self.body_id = int(body_id)
        super().__init__(path, dt_out)

    def write(self, t: float, position, angles_rad, dt: float | None = None) -> bool:
        """Append ``t x y z roll pitch yaw`` (if the throttle lets it through).

        Parameters
        ----------
        t : float
            Time [s].
        position : array_like, shape (3,)
            Reference-point position [m].
        angles_rad : array_like, shape (3,)
            Euler angles roll, pitch, yaw [rad]; written in degrees, as MoorDyn does.
        dt : float, optional
            As in :meth:`MainOutputWriter.write`.
        """
        pos = np.asarray(position, dtype=float).reshape(-1)
        ang = np.asarray(angles_rad, dtype=float).reshape(-1)
        if pos.size != 3 or ang.size != 3:
            raise ValueError(f"body {self.body_id}: position and angles_rad need 3 values each, "
                             f"got {pos.size} and {ang.size}")
        if not self._throttle.due(t, dt):
            return False
        cells = [float(t), *pos.tolist(), *np.degrees(ang).tolist()]
        self._emit("\t ".join(_fmt_g(c) for c in cells) + "\n")
        return True
