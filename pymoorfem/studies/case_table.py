"""The load-case table of a campaign (``CASES.csv``): one run per row, every cell checked.

The first row names the columns; blank rows and rows whose first cell starts with ``#`` are skipped.
Columns (every cell is text; an empty cell takes the default):

=============  ==========================================================================================
``input``      the MoorDyn input file, relative to the table's folder (required)
``motion``     a motion file as ``pymoorfem run --motion`` reads (time surge sway heave roll pitch yaw)
``angles``     the angle unit of ``motion``: ``deg`` (default) or ``rad``
``harmonic``   ``DOF:AMP:PERIOD`` specs as ``run --harmonic``, several separated by spaces
``ramp``       ramp of the harmonic amplitudes [periods] (default 5)
``tmax``       simulated time [s] (required)
``dt``         coupling time step [s] (required); the run makes round(tmax / dt) steps
``name``       the run's name (default ``row<N>``, N the table line); unique
``remove_line``  line IDs (of the input file) to remove for a damaged case, separated by spaces
``transient``  statistics and fatigue use t >= transient [s] (default 0)
``sn_slope``   inverse slope m of the S–N curve (default: the campaign's, 3)
``n_eq``       number of equivalent cycles of the DEL (default: 1 per second of the analysed window)
any option     a MoorDyn option (``kBot``, ``WtrDpth``, ``Currents``…, any spelling MoorDyn accepts) or a
               pymoorfem option (``pmf_order``, ``pmf_material``…): overrides the input file's value
=============  ==========================================================================================

A row gives ``motion``, ``harmonic`` or both (the harmonic terms add to the motion file's). Options
MoorDyn reads but pymoorfem does not act on (``dtM``, ``tScheme``…) are refused as columns: they would
change nothing. Every error is an :class:`~pymoorfem.errors.InputError` naming the table, the line and
the column.
"""
from __future__ import annotations

import csv
import math
import re
from dataclasses import dataclass
from pathlib import Path

from ..errors import InputError
from ..io.motion import HarmonicSpec, parse_harmonic
from ..io.options import OptionSpec, Support, lookup, parse_float, parse_option_value

__all__ = ["CASE_COLUMNS", "Case", "read_case_table"]

#: the columns that are not options
CASE_COLUMNS = ("input", "motion", "angles", "harmonic", "ramp", "tmax", "dt", "name", "remove_line", "transient",
                "sn_slope", "n_eq")


@dataclass(frozen=True)
class Case:
    """One row of the table, checked.

    Attributes
    ----------
    table : Path        the table (absolute)
    line : int          the row's line in the table (1-based)
    name : str
    input : Path        the MoorDyn file (absolute)
    motion : Path or None
    angles : str        ``deg`` or ``rad``
    harmonic : tuple of HarmonicSpec
    ramp : float        [periods]
    tmax, dt, transient : float   [s]
    remove_line : tuple of int
    sn_slope : float or None      None: the campaign's default
    n_eq : float or None          None: one per second of the analysed window
    options : tuple of (column, OptionSpec, value, text)
        The option columns of the row with a value, in column order: the column as written, the option,
        its value (converted and checked) and its text.
    cells : tuple of (str, str)
        Every column and its text as written, in table order (echoed in the summary).
    """

    table: Path
    line: int
    name: str
    input: Path
    motion: Path | None
    angles: str
    harmonic: tuple[HarmonicSpec, ...]
    ramp: float
    tmax: float
    dt: float
    transient: float
    remove_line: tuple[int, ...]
    sn_slope: float | None
    n_eq: float | None
    options: tuple[tuple[str, OptionSpec, object, str], ...]
    cells: tuple[tuple[str, str], ...]


class _Row:
    """The cells of one row, with errors that name the table, the line and the column."""

    def __init__(self, path: Path, line: int, cells: dict[str, str]):
        self.path, self.line, self.cells = path, line, cells

    def error(self, column: str, message: str) -> InputError:
        return InputError(message, self.path, self.line, column)

    def text(self, column: str) -> str:
        return self.cells.get(column, "").strip()

    def number(self, column: str, default: float | None = None, *, positive: bool = False,
               required: bool = False) -> float | None:
        text = self.text(column)
        if not text:
            if required:
                raise self.error(column, f"{column} is required (a number > 0)")
            return default
        value = parse_float(text)
        if value is None or not math.isfinite(value):
            raise self.error(column, f"{text!r} is not a number")
        if value < 0 or (positive and value == 0):
            raise self.error(column, f"{text!r}: expected a number {'> 0' if positive else '>= 0'}")
        return value

    def file(self, column: str) -> Path | None:
        text = self.text(column)
        if not text:
            if column == "input":
                raise self.error(column, "the MoorDyn input file is required")
            return None
        path = Path(text) if Path(text).is_absolute() else self.path.parent / text
        if not path.is_file():
            raise self.error(column, f"file not found: {path}")
        return path.resolve()


def _columns(path: Path, header: list[str], line: int) -> list[tuple[str, OptionSpec | None]]:
    """The columns of the header: (name as written, option spec or None for a case column)."""
    columns, seen = [], {}
    for raw in header:
        name = raw.strip()
        if name in CASE_COLUMNS:
            spec, key = None, name
        else:
            spec = lookup(name)
            if spec is None:
                raise InputError(f"unknown column {name!r}: expected one of {', '.join(CASE_COLUMNS)} or the name of "
                                 f"a MoorDyn or pmf_ option", path, line, name)
            if spec.support is Support.NOT_HONOURED:
                raise InputError(f"option {spec.name} is not honoured by pymoorfem ({spec.note}), so a column of it "
                                 f"would change nothing", path, line, name)
            key = spec.name
        if key in seen:
            raise InputError(f"column {name!r} repeats column {seen[key]!r}", path, line, name)
        seen[key] = name
        columns.append((name, spec))
    if "input" not in seen:
        raise InputError("the table needs an 'input' column (the MoorDyn file of each run)", path, line, "input")
    return columns


def _harmonics(row: _Row, ramp: float) -> tuple[HarmonicSpec, ...]:
    specs = []
    for text in row.text("harmonic").split():
        try:
            specs.append(parse_harmonic(text, ramp_cycles=ramp))
        except InputError as exc:
            raise row.error("harmonic", exc.message) from None
    return tuple(specs)


def _remove_line(row: _Row) -> tuple[int, ...]:
    ids = []
    for tok in re.split(r"[\s,;]+", row.text("remove_line")):
        if tok:
            if not re.fullmatch(r"\d+", tok) or int(tok) < 1:
                raise row.error("remove_line", f"{tok!r} is not a line ID (an integer >= 1)")
            ids.append(int(tok))
    return tuple(sorted(set(ids)))


def _options(row: _Row, columns) -> tuple[tuple[str, OptionSpec, object, str], ...]:
    options = []
    for name, spec in columns:
        text = row.text(name)
        if spec is None or not text:
            continue
        try:
            value = parse_option_value(spec, text, row.path, row.line)
        except InputError as exc:
            raise row.error(name, exc.message) from None
        options.append((name, spec, value, text))
    return tuple(options)


def _case(row: _Row, columns) -> Case:
    angles = row.text("angles").lower() or "deg"
    if angles not in ("deg", "rad"):
        raise row.error("angles", f"{angles!r}: expected deg or rad")
    ramp = row.number("ramp", 5.0)
    motion = row.file("motion")
    harmonic = _harmonics(row, ramp)
    if motion is None and not harmonic:
        raise row.error("motion", "a run needs a motion file (column 'motion') or harmonic specs (column "
                                  "'harmonic', e.g. point4_x:2:10)")
    tmax = row.number("tmax", positive=True, required=True)
    dt = row.number("dt", positive=True, required=True)
    if dt > tmax:
        raise row.error("dt", f"dt = {dt} s is longer than tmax = {tmax} s")
    transient = row.number("transient", 0.0)
    if transient >= tmax:
        raise row.error("transient", f"transient = {transient} s leaves nothing of tmax = {tmax} s")
    return Case(row.path, row.line, row.text("name") or f"row{row.line}", row.file("input"), motion, angles, harmonic,
                ramp, tmax, dt, transient, _remove_line(row), row.number("sn_slope", None, positive=True),
                row.number("n_eq", None, positive=True), _options(row, columns),
                tuple((name, row.text(name)) for name, _ in columns))


def read_case_table(path) -> list[Case]:
    """Read and check a campaign table (see the module docstring)."""
    path = Path(path).resolve()
    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise InputError(f"cannot read the case table: {exc.strerror or exc}", path) from None
    reader = csv.reader(text.splitlines())
    columns, cases, names = None, [], {}
    for cells in reader:
        line = reader.line_num
        if not any(c.strip() for c in cells) or cells[0].strip().startswith("#"):
            continue
        if columns is None:
            columns = _columns(path, cells, line)
            continue
        if len(cells) > len(columns):
            raise InputError(f"{len(cells)} cells, but the header has {len(columns)} columns", path, line)
        case = _case(_Row(path, line, dict(zip((n for n, _ in columns), cells))), columns)
        if case.name in names:
            raise InputError(f"run name {case.name!r} is already the name of line {names[case.name]}", path, line,
                             "name")
        names[case.name] = line
        cases.append(case)
    if not cases:
        raise InputError("the table has no run (a header row, then one row per run)", path)
    return cases
