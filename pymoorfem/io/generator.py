"""``moordyn.Generator``: build a MoorDyn v2 input file from Python objects and create the system from it.

The names and constructor arguments are those of the ``moordyn`` package's ``Generator`` submodule, so
scripts written for it run unchanged::

    mooring = Mooring()
    chain = LineMaterial("chain", 0.09, 77.7, 384.2e6, -0.8, 0, 1.6, 1.0, 0.1, 0.0)
    mooring.AddLineMaterial(chain)
    anchor, fairlead = Point("Fixed", [853.9, 0, -320], 0, 0, 0, 0), Point("Coupled", [5.2, 0, -70], 0, 0, 0, 0)
    mooring.AddPoint(anchor)
    mooring.AddPoint(fairlead)
    mooring.AddLine(Line(chain, LinePoint(anchor), LinePoint(fairlead), 902.2, 20))
    mooring.AddOption(Option("dtM", 0.002))
    system = mooring.Create()          # a pymoorfem.moordyn system

``Mooring.Add*`` numbers the objects 1, 2, … in the order added (their ``name``); the file is written in
MoorDyn's section order (LINE TYPES, ROD TYPES, BODIES, RODS, POINTS, LINES, FAILURE, OPTIONS) with a
names row and a units row per table, and ends with the closing ``---`` line. Units: lengths [m], masses
[kg], mass per length [kg/m], EA [N], BA [N·s] (or −ζ), EI [N·m²], inertia [kg·m²], volume [m³], CdA [m²],
angles [rad] in Python and degrees in the file (MoorDyn's unit), times [s], tensions [N].

Like the moordyn package's, the generator does not check values: the reader does, when ``Create`` reads the
file back (an :class:`~pymoorfem.errors.InputError` then names the generated file's line). It does refuse
what cannot be written at all (a field with white space, an object not added to the mooring). Where the
moordyn package's generator writes a file MoorDyn cannot read, this one writes MoorDyn's format: a body's
columns are ``Mass CG I Volume CdA Ca`` and its angles are converted to degrees (and ``Body`` takes ``ca``,
which the package's ``Body`` references without taking), a line end on a rod is ``R<n>A``/``R<n>B``, and a
failure has its ID column. ``Create`` logs the file's path instead of printing the file.
"""
from __future__ import annotations

import logging
import math
import numbers
import os
import tempfile
from pathlib import Path

from pymoorfem.errors import ParameterError

__all__ = ["Mooring", "LineMaterial", "RodMaterial", "Body", "BodyPoint", "Rod", "RodPoint", "Point", "Line",
           "LinePoint", "Failure", "Option"]

_log = logging.getLogger(__name__)

INPUT_FILE_NAME = "moordyn.txt"


def _text(value, what: str) -> str:
    """One field as the file writes it: ints as ints, floats in their shortest exact form, names as given."""
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    text = str(value)
    if not text or any(ch.isspace() for ch in text) or "#" in text:
        raise ParameterError(what, text, "a non-empty field without white space or '#'")
    return text


def _bars(value, what: str) -> str:
    """A scalar, or a sequence written as MoorDyn's '|'-separated list (CG, I, CdA, Ca)."""
    if isinstance(value, (str, numbers.Real)):
        return _text(value, what)
    return "|".join(_text(v, what) for v in value)


def _xyz(value, what: str) -> list[str]:
    parts = list(value)
    if len(parts) != 3:
        raise ParameterError(what, value, "3 components")
    return [_text(v, what) for v in parts]


def _id(obj, what: str) -> int:
    number = getattr(obj, "name", 0)
    if not isinstance(number, numbers.Integral) or number < 1:
        raise ParameterError(what, type(obj).__name__, "an object added to the Mooring (it gets its ID there)")
    return int(number)


class LineMaterial:
    """A line type: name, d [m], w (mass per length) [kg/m], ea [N], ba [N·s] or −ζ, ei [N·m²], then the
    transverse drag cdn, transverse added mass can, tangential drag cdt and tangential added mass cat [-]."""

    columns = ("TypeName", "Diam", "Mass/m", "EA", "BA/-zeta", "EI", "Cd", "Ca", "CdAx", "CaAx")
    units = ("(name)", "(m)", "(kg/m)", "(N)", "(N-s/-)", "(N-m^2)", "(-)", "(-)", "(-)", "(-)")

    def __init__(self, name, d, w, ea, ba, ei, cdn, can, cdt, cat):
        self.name, self.d, self.w, self.ea, self.ba, self.ei = name, d, w, ea, ba, ei
        self.cdn, self.can, self.cdt, self.cat = cdn, can, cdt, cat

    def row(self) -> list[str]:
        return [_text(v, f"line material {self.name!r}") for v in
                (self.name, self.d, self.w, self.ea, self.ba, self.ei, self.cdn, self.can, self.cdt, self.cat)]


class RodMaterial:
    """A rod type: name, d [m], w [kg/m], cdn, can (transverse), cdt, cat (end) coefficients [-]."""

    columns = ("TypeName", "Diam", "Mass/m", "Cd", "Ca", "CdEnd", "CaEnd")
    units = ("(name)", "(m)", "(kg/m)", "(-)", "(-)", "(-)", "(-)")

    def __init__(self, name, d, w, cdn, can, cdt, cat):
        self.name, self.d, self.w, self.cdn, self.can, self.cdt, self.cat = name, d, w, cdn, can, cdt, cat

    def row(self) -> list[str]:
        return [_text(v, f"rod material {self.name!r}") for v in
                (self.name, self.d, self.w, self.cdn, self.can, self.cdt, self.cat)]


class _Held:
    """Fixed (the default) or coupled to the host; setting one clears the other; neither means free."""

    def __init__(self):
        self._fixed, self._coupled = True, False

    @property
    def fixed(self) -> bool:
        return self._fixed

    @fixed.setter
    def fixed(self, value: bool):
        self._fixed = bool(value)
        if value:
            self._coupled = False

    @property
    def coupled(self) -> bool:
        return self._coupled

    @coupled.setter
    def coupled(self, value: bool):
        self._coupled = bool(value)
        if value:
            self._fixed = False


class BodyPoint(_Held):
    """How a body is attached: fixed (default), coupled (to the host), or free when neither."""

    def __str__(self) -> str:
        return "FIXED" if self._fixed else ("COUPLED" if self._coupled else "FREE")


class Body:
    """A rigid body: attachment t (BodyPoint or keyword), reference point p [m], angles r [rad], mass m [kg],
    centre of gravity cog [m] (a number means (0, 0, cog)), inertia [kg·m²] (one or 3 values), drag areas
    cda [m²] (1, 2, 3 or 6 values), volume v [m³], added-mass coefficients ca [-] (one or 3 values)."""

    columns = ("ID", "Attachment", "X0", "Y0", "Z0", "r0", "p0", "y0", "Mass", "CG", "I", "Volume", "CdA", "Ca")
    units = ("(#)", "(word)", "(m)", "(m)", "(m)", "(deg)", "(deg)", "(deg)", "(kg)", "(m)", "(kg-m^2)", "(m^3)",
             "(m^2)", "(-)")

    def __init__(self, t, p, r, m, cog, inertia, cda, v, ca=0.0):
        self.name = 0
        self.type, self.p, self.r, self.mass, self.cog = t, p, r, m, cog
        self.inertia, self.cda, self.vol, self.ca = inertia, cda, v, ca

    def row(self) -> list[str]:
        what = f"body {self.name}"
        angles = [_text(math.degrees(float(a)), what) for a in self.r]
        if len(angles) != 3:
            raise ParameterError(what, self.r, "3 angles [rad]")
        return [str(_id(self, what)), _text(self.type, what), *_xyz(self.p, what), *angles,
                _text(self.mass, what), _bars(self.cog, what), _bars(self.inertia, what), _text(self.vol, what),
                _bars(self.cda, what), _bars(self.ca, what)]


class RodPoint(_Held):
    """How a rod is attached: fixed (default) or coupled or free, pinned or not, or to a body."""

    def __init__(self):
        super().__init__()
        self._pinned, self._body = False, None

    @property
    def pinned(self) -> bool:
        return self._pinned

    @pinned.setter
    def pinned(self, value: bool):
        self._pinned = bool(value)

    @property
    def body(self):
        return self._body

    @body.setter
    def body(self, value):
        self._body = value
        if value:
            self._coupled, self._fixed = False, True

    def __str__(self) -> str:
        if self._body:
            return f"BODY{_id(self._body, 'rod attachment body')}" + ("PINNED" if self._pinned else "")
        if self._fixed:
            return "PINNED" if self._pinned else "FIXED"
        if not self._coupled:
            return "FREE"
        return "CPLDPIN" if self._pinned else "COUPLED"


class Rod:
    """A rod: material (RodMaterial), attachment point (RodPoint), ends p0 (A) and p1 (B) [m], n segments."""

    columns = ("ID", "RodType", "Attachment", "Xa", "Ya", "Za", "Xb", "Yb", "Zb", "NumSegs", "RodOutputs")
    units = ("(#)", "(name)", "(word)", "(m)", "(m)", "(m)", "(m)", "(m)", "(m)", "(-)", "(-)")

    def __init__(self, material, point, p0, p1, n, outputs="-"):
        self.name = 0
        self.material, self.point, self.p0, self.p1, self.n, self.outputs = material, point, p0, p1, n, outputs

    def row(self) -> list[str]:
        what = f"rod {self.name}"
        return [str(_id(self, what)), _text(self.material.name, what), _text(self.point, what),
                *_xyz(self.p0, what), *_xyz(self.p1, what), _text(self.n, what), _text(self.outputs, what)]


class Point:
    """A point: attachment t ("Fixed", "Coupled", "Free", or a Body it is fixed to), position p [m] (in the
    body frame for a body point), mass m [kg], volume v [m³], drag area cda [m²], added mass ca [-]."""

    columns = ("ID", "Attachment", "X", "Y", "Z", "Mass", "Volume", "CdA", "Ca")
    units = ("(#)", "(word)", "(m)", "(m)", "(m)", "(kg)", "(m^3)", "(m^2)", "(-)")

    def __init__(self, t, p, m, v, cda, ca):
        self.name = 0
        self.type, self.p, self.mass, self.vol, self.cda, self.ca = t, p, m, v, cda, ca

    def row(self) -> list[str]:
        what = f"point {self.name}"
        attachment = f"Body{_id(self.type, what)}" if isinstance(self.type, Body) else _text(self.type, what)
        return [str(_id(self, what)), attachment, *_xyz(self.p, what),
                *(_text(v, what) for v in (self.mass, self.vol, self.cda, self.ca))]


class LinePoint:
    """A line end: a Point, or end ``end_point`` ("A" or "B") of a Rod."""

    def __init__(self, obj, end_point="A"):
        self.obj, self.end_point = obj, end_point

    def __str__(self) -> str:
        if isinstance(self.obj, Rod):
            end = str(self.end_point).upper()
            if end not in ("A", "B"):
                raise ParameterError("rod end", self.end_point, "'A' or 'B'")
            return f"R{_id(self.obj, 'line end rod')}{end}"
        return str(_id(self.obj, "line end point"))


class Line:
    """A line: material (LineMaterial), ends point0 (A, anchor) and point1 (B, fairlead) as LinePoint,
    unstretched length l [m], n segments; ``outputs`` the line output flags ("-": none)."""

    columns = ("ID", "LineType", "AttachA", "AttachB", "UnstrLen", "NumSegs", "LineOutputs")
    units = ("(#)", "(name)", "(#)", "(#)", "(m)", "(-)", "(-)")

    def __init__(self, material, point0, point1, l, n, outputs="-"):  # noqa: E741 - the moordyn package's name
        self.name = 0
        self.material, self.point0, self.point1, self.l, self.n, self.outputs = material, point0, point1, l, n, outputs

    def row(self) -> list[str]:
        what = f"line {self.name}"
        return [str(_id(self, what)), _text(self.material.name, what), _text(self.point0, what),
                _text(self.point1, what), _text(self.l, what), _text(self.n, what), _text(self.outputs, what)]


class Failure:
    """Lines detached from a point or rod end (a LinePoint) at time [s] or tension ten [N]."""

    columns = ("ID", "Attachment", "Lines", "FailTime", "FailTen")
    units = ("(#)", "(-)", "(#,#)", "(s)", "(N)")

    def __init__(self, point, lines, time, ten):
        self.name = 0
        self.point, self.lines, self.time, self.ten = point, lines, time, ten

    def row(self) -> list[str]:
        what = f"failure {self.name}"
        ids = ",".join(str(n if isinstance(n, numbers.Integral) else _id(n, what)) for n in self.lines)
        return [str(_id(self, what)), _text(self.point, what), ids, _text(self.time, what), _text(self.ten, what)]


class Option:
    """An OPTIONS row: ``value name``."""

    def __init__(self, name, value):
        self.name, self.value = name, value

    def row(self) -> list[str]:
        return [_text(self.value, f"option {self.name}"), _text(self.name, "option name")]


def _header(title: str) -> str:
    return f" {title} ".center(80, "-")


def _table(title: str, objects, with_header_rows: bool = True) -> list[str]:
    """A section: header line, names and units rows (tables), rows aligned in columns."""
    rows = [obj.row() for obj in objects]
    if with_header_rows:
        rows = [list(objects[0].columns), list(objects[0].units)] + rows
    widths = [max(len(r[i]) for r in rows if i < len(r)) for i in range(max(len(r) for r in rows))]
    lines = [_header(title)]
    lines += ["  ".join(cell.ljust(widths[i]) for i, cell in enumerate(r)).rstrip() for r in rows]
    return lines


class Mooring:
    """A mooring system built in Python: add materials, objects and options, then ``Create`` it.

    Parameters
    ----------
    folder : path-like, optional
        Where ``Create`` writes ``moordyn.txt`` (the system's output files go there too); a new temporary
        folder by default.
    """

    def __init__(self, folder=None):
        self._folder = None if folder is None else Path(folder)
        self._line_materials, self._rod_materials, self._options = [], [], []
        self._bodies, self._rods, self._points, self._lines, self._failures = [], [], [], [], []

    @staticmethod
    def _number(obj, into: list):
        into.append(obj)
        obj.name = len(into)

    def AddLineMaterial(self, mat):
        self._line_materials.append(mat)

    def AddRodMaterial(self, mat):
        self._rod_materials.append(mat)

    def AddBody(self, body):
        self._number(body, self._bodies)

    def AddRod(self, rod):
        self._number(rod, self._rods)

    def AddPoint(self, point):
        self._number(point, self._points)

    def AddLine(self, line):
        self._number(line, self._lines)

    def AddFailure(self, failure):
        self._number(failure, self._failures)

    def AddOption(self, option):
        self._options.append(option)

    def text(self) -> str:
        """The MoorDyn v2 input file of this mooring."""
        out = [_header("MoorDyn Input File"), "Generated by pymoorfem (moordyn.Generator)"]
        for title, objects in (("LINE TYPES", self._line_materials), ("ROD TYPES", self._rod_materials),
                               ("BODIES", self._bodies), ("RODS", self._rods), ("POINTS", self._points),
                               ("LINES", self._lines), ("FAILURE", self._failures)):
            if objects:
                out += _table(title, objects)
        if self._options:
            out += _table("OPTIONS", self._options, with_header_rows=False)
        out.append("-" * 80)
        return "\n".join(out) + "\n"

    def write(self, filepath) -> Path:
        """Write the input file to ``filepath``; returns its path."""
        path = Path(filepath)
        path.write_text(self.text(), encoding="utf-8")
        return path

    @property
    def input_file(self) -> Path:
        """The file ``Create`` writes."""
        if self._folder is None:
            self._folder = Path(tempfile.mkdtemp(prefix="pymoorfem_generator_"))
        return self._folder / INPUT_FILE_NAME

    def Create(self, filepath: str | os.PathLike | None = None):
        """Write the input file (to ``filepath``, else :attr:`input_file`) and create the system from it.

        Returns
        -------
        The system of :func:`pymoorfem.moordyn.Create` on the written file.
        """
        from pymoorfem.moordyn import Create  # the edge imports io, not the other way round

        path = self.write(self.input_file if filepath is None else filepath)
        _log.info("moordyn.Generator wrote the MoorDyn input file %s", path)
        return Create(str(path))
