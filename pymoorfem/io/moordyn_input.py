"""Reader for MoorDyn input files: sections → rows → :class:`~pymoorfem.io.model.Model`. No physics.

Lexing (MoorDyn-C v2 rules, reference §4.1, made a little more lenient):

* The file is read as bytes and decoded as UTF-8 with ``errors="replace"``; CRLF, CR and a missing
  final newline are all fine.
* A line containing ``---`` ends the current section. If its words (dashes removed, upper-cased)
  contain a section keyword from :data:`SECTION_KEYWORDS` (whole words, e.g. ``LINE TYPES``,
  ``SOLVER OPTIONS``; text may follow the keyword), it starts that section. Text before the first
  section and after a dashed line without a keyword (``need this line``) is free text.
* The last section must be closed by a ``---`` line (MoorDyn crashes otherwise; we raise).
* Fields are separated by any run of spaces **or tabs** (MoorDyn-C accepts spaces only).
* The first token containing ``#`` and everything after it is a comment.
* Table sections skip exactly 2 header rows (names, units) after the header line, whatever they say;
  blank data rows are skipped (MoorDyn fails on them). A row whose only token is ``END`` ends a section.
* Numbers must parse completely (Fortran ``D`` exponents accepted): where MoorDyn's ``atof`` reads
  junk as 0, we raise :class:`~pymoorfem.errors.InputError` naming file, line and column.

Format detection (``model.format_version``):

* ``"v1"`` when the line-type rows have exactly 9 fields (``Name Diam MassDen EA BA Can Cat Cdn Cdt``:
  v2 requires at least 10, so 9 fields cannot be v2). Mixing 9-field and 10+-field rows is an error.
* The LINES table uses the v1 column order ``ID LineType UnstrLen NumSegs NodeAnch NodeFair Flags``
  when the file is v1, or when its column-name row says so (3rd name contains ``LEN`` and 5th starts
  with ``NODE``/``ANCH``, as in transitional MoorDyn-F v2-dev files). Column names are otherwise
  ignored: MoorDyn reads columns by position, and e.g. md_case2 labels v2 columns ``AttachAnch NodeFair``.

MoorDyn-F-only sections (CONTROL, EXTERNAL LOADS) are kept verbatim in ``model.extra_sections``
(:mod:`pymoorfem.io.features` reports them).
"""
from __future__ import annotations

import enum
import logging
import math
import os
import re
import types
from dataclasses import dataclass, field
from pathlib import Path

from pymoorfem.errors import InputError, InputFileError
from pymoorfem.io.model import (
    Attachment, AttachmentKind, AxialDamping, AxialStiffness, BendingStiffness, Body, BodyKind,
    CurrentProfile, Curve, DampingKind, ExtraSection, Failure, Line, LineType, Model, OutputChannel,
    OutputObject, OutputQuantity, Point, PointKind, Rod, RodEnd, RodKind, RodType, StiffnessKind,
    SyropeIC,
)
from pymoorfem.io.options import (
    Dialect, Options, OptionValue, UnknownOption, lookup, parse_float, parse_option_value,
)

__all__ = ["read", "read_text", "SectionKind", "SECTION_KEYWORDS"]

_log = logging.getLogger(__name__)


class SectionKind(enum.Enum):
    """Sections of a MoorDyn input file (values are the canonical names)."""

    LINE_TYPES = "LINE TYPES"
    ROD_TYPES = "ROD TYPES"
    BODIES = "BODIES"
    RODS = "RODS"
    POINTS = "POINTS"
    LINES = "LINES"
    SYROPE_IC = "SYROPE IC"
    FAILURE = "FAILURE"
    OPTIONS = "OPTIONS"
    OUTPUTS = "OUTPUTS"
    CONTROL = "CONTROL"
    EXTERNAL_LOADS = "EXTERNAL LOADS"


_SK = SectionKind
SECTION_KEYWORDS: tuple[tuple[tuple[str, ...], SectionKind], ...] = (
    (("LINE", "DICTIONARY"), _SK.LINE_TYPES), (("LINE", "TYPES"), _SK.LINE_TYPES),
    (("ROD", "DICTIONARY"), _SK.ROD_TYPES), (("ROD", "TYPES"), _SK.ROD_TYPES),
    (("BODIES",), _SK.BODIES), (("BODY", "LIST"), _SK.BODIES), (("BODY", "PROPERTIES"), _SK.BODIES),
    (("RODS",), _SK.RODS), (("ROD", "LIST"), _SK.RODS), (("ROD", "PROPERTIES"), _SK.RODS),
    (("POINTS",), _SK.POINTS), (("POINT", "LIST"), _SK.POINTS), (("POINT", "PROPERTIES"), _SK.POINTS),
    (("CONNECTION", "PROPERTIES"), _SK.POINTS), (("NODE", "PROPERTIES"), _SK.POINTS),
    (("LINES",), _SK.LINES), (("LINE", "LIST"), _SK.LINES), (("LINE", "PROPERTIES"), _SK.LINES),
    (("SYROPE", "IC"), _SK.SYROPE_IC),
    (("FAILURE",), _SK.FAILURE), (("FAILURES",), _SK.FAILURE),
    (("OPTIONS",), _SK.OPTIONS),
    (("OUTPUTS",), _SK.OUTPUTS), (("OUTPUT",), _SK.OUTPUTS),
    (("CONTROL",), _SK.CONTROL),
    (("EXTERNAL", "LOADS"), _SK.EXTERNAL_LOADS),
)
_TABLES = frozenset(SectionKind) - {SectionKind.OPTIONS, SectionKind.OUTPUTS}

# --- attachment keyword sets (case-insensitive, compared upper-cased) ---
_FIXED = frozenset({"FIXED", "FIX", "ANCHOR"})
_COUPLED = frozenset({"VESSEL", "VES", "COUPLED", "CPLD", "FAIRLEAD"})
_COUPLED_PINNED = frozenset({"VESSELPINNED", "VESPIN", "CPLDPIN", "COUPLEDPINNED"})
_FREE = frozenset({"POINT", "CONNECT", "CON", "FREE"})
_PINNED = frozenset({"PINNED", "PIN"})

_BODY_RE = re.compile(r"BODY(\d+)")
_BODY_PINNED_RE = re.compile(r"BODY(\d+)PIN(?:NED)?")
_TURBINE_RE = re.compile(r"TURBINE(\d+)")
_POINT_REF_RE = re.compile(r"(?:POINT|CONNECT|CON|P|C)?(\d+)")
_ROD_END_RE = re.compile(r"(?:ROD|R)(\d+)([AB])")

# --- column names, used in error messages (fields) ---
_LT_V2 = ("Name", "Diam", "MassDen", "EA", "BA", "EI", "Cd", "Ca", "CdAx", "CaAx", "Cl", "dF", "cF")
_LT_V1 = ("Name", "Diam", "MassDen", "EA", "BA", "Can", "Cat", "Cdn", "Cdt")
_RT = ("Name", "Diam", "MassDen", "Cd", "Ca", "CdEnd", "CaEnd")
_BODY = ("ID", "Attachment", "X0", "Y0", "Z0", "r0", "p0", "y0", "Mass", "CG", "I", "Volume", "CdA", "Ca")
_ROD = ("ID", "RodType", "Attachment", "Xa", "Ya", "Za", "Xb", "Yb", "Zb", "NumSegs", "RodOutputs")
_PT9 = ("ID", "Attachment", "X", "Y", "Z", "Mass", "Volume", "CdA", "Ca")
_PT12 = ("ID", "Attachment", "X", "Y", "Z", "Mass", "Volume", "FX", "FY", "FZ", "CdA", "Ca")
_LN_V2 = ("ID", "LineType", "AttachA", "AttachB", "UnstrLen", "NumSegs", "LineOutputs")
_LN_V1 = ("ID", "LineType", "UnstrLen", "NumSegs", "NodeAnch", "NodeFair", "Flags", "Control")
_FAIL = ("ID", "Attachment", "Lines", "FailTime", "FailTen")
_SYR = ("Lines", "Tmax0", "Tmean0")

_VIV_DF_DEFAULT = 0.08
_VIV_CF_DEFAULT = 0.18
_MAX_CURVE_POINTS = 30  # MoorDyn's nCoef


# ----------------------------------------------------------------------------------------- lexing
@dataclass(frozen=True)
class _Row:
    line: int
    tokens: tuple[str, ...]
    text: str


@dataclass
class _Section:
    kind: SectionKind
    line: int
    header_text: str
    rows: list[_Row] = field(default_factory=list)

    @property
    def name(self) -> str:
        return self.kind.value

    def data_rows(self, path) -> list[_Row]:
        """Rows after the 2 header rows (tables) or all rows (OPTIONS, OUTPUTS), blank rows skipped, up to END."""
        rows = self.rows
        if self.kind in _TABLES:
            if len(rows) < 2:
                raise InputError(f"section {self.name} needs 2 header rows (column names and units) "
                                 f"before its data, found {len(rows)}", path, self.line, self.name)
            _check_units_row(rows[1], self, path)
            rows = rows[2:]
        out = []
        for row in rows:
            if not row.tokens:
                continue
            if len(row.tokens) == 1 and row.tokens[0].upper() == "END":
                break
            out.append(row)
        return out


def _check_units_row(row: _Row, section: _Section, path) -> None:
    toks = row.tokens
    if len(toks) >= 3 and sum(parse_float(t) is not None for t in toks) >= len(toks) - 1:
        _log.warning("%s:%d: the second header row of %s looks like data; MoorDyn always skips 2 header "
                     "rows (names, units), so this row is ignored", path, row.line, section.name)


def _tokens(text: str) -> tuple[str, ...]:
    toks = text.split()
    for i, tok in enumerate(toks):
        if "#" in tok:
            return tuple(toks[:i])
    return tuple(toks)


def _header_kind(text: str) -> SectionKind | None:
    words = text.replace("-", " ").upper().split()
    for start in range(len(words)):
        best = None
        for keyword, kind in SECTION_KEYWORDS:
            if tuple(words[start:start + len(keyword)]) == keyword and (best is None or len(keyword) > best[0]):
                best = (len(keyword), kind)
        if best is not None:
            return best[1]
    return None


def _split_sections(text: str, path) -> tuple[str, dict[SectionKind, _Section]]:
    sections: dict[SectionKind, _Section] = {}
    current: _Section | None = None
    title = ""
    for number, raw in enumerate(text.splitlines(), start=1):
        if "---" in raw:
            current = None
            kind = _header_kind(raw)
            if kind is not None:
                if kind in sections:
                    raise InputError(f"section {kind.value} appears twice (first at line "
                                     f"{sections[kind].line})", path, number, kind.value)
                current = _Section(kind, number, raw.strip())
                sections[kind] = current
            continue
        if current is not None:
            current.rows.append(_Row(number, _tokens(raw), raw))
        elif not sections and not title and raw.strip():
            title = raw.strip()
    if current is not None:
        raise InputError(f"section {current.name} is not closed: the last section must be followed by a "
                         f"'---' line", path, current.line, current.name)
    return title, sections


# ------------------------------------------------------------------------------------ row readers
class _Fields:
    """Typed access to the fields of one row, raising InputError with file, line and column name."""

    def __init__(self, row: _Row, columns: tuple[str, ...], section: str, path):
        self.row = row
        self.tokens = row.tokens
        self.columns = columns
        self.section = section
        self.path = path

    def column(self, i: int) -> str:
        return self.columns[i] if i < len(self.columns) else f"column {i + 1}"

    def error(self, message: str, i: int | None = None) -> InputError:
        return InputError(f"{self.section}: {message}", self.path, self.row.line,
                          None if i is None else self.column(i))

    def need(self, n: int) -> None:
        k = len(self.tokens)
        if k < n:
            raise self.error(f"{n} fields are required, but only {k} are given", k)

    def str(self, i: int) -> str:
        return self.tokens[i]

    def float(self, i: int) -> float:
        value = parse_float(self.tokens[i])
        if value is None:
            raise self.error(f"expected a number, got {self.tokens[i]!r}", i)
        return value

    def int(self, i: int) -> int:
        value = parse_float(self.tokens[i])
        if value is None or value != int(value):
            raise self.error(f"expected an integer, got {self.tokens[i]!r}", i)
        return int(value)

    def floats(self, i: int, counts: tuple[int, ...]) -> tuple[float, ...]:
        parts = self.tokens[i].split("|")
        if len(parts) not in counts:
            raise self.error(f"expected {' or '.join(map(str, counts))} '|'-separated values, got "
                             f"{self.tokens[i]!r}", i)
        values = tuple(parse_float(p) for p in parts)
        if any(v is None for v in values):
            raise self.error(f"expected numbers, got {self.tokens[i]!r}", i)
        return values

    def id_list(self, i: int) -> tuple[int, ...]:
        parts = [p for p in self.tokens[i].split(",") if p]
        values = tuple(parse_float(p) for p in parts)
        if not parts or any(v is None or v != int(v) for v in values):
            raise self.error(f"expected a comma-separated list of IDs, got {self.tokens[i]!r}", i)
        return tuple(int(v) for v in values)


def _check_sequential(f: _Fields, expected: int) -> int:
    got = f.int(0)
    if got != expected:
        raise f.error(f"ID must be sequential starting from 1: expected {expected}, got {got}", 0)
    return got


def _vec3(f: _Fields, i: int) -> tuple[float, float, float]:
    return (f.float(i), f.float(i + 1), f.float(i + 2))


# ---------------------------------------------------------------------------------------- curves
def _resolve(base_dir: Path, name: str) -> Path:
    p = Path(name)
    return p if p.is_absolute() else base_dir / p


def _read_curve(base_dir: Path, name: str, f: _Fields, i: int) -> Curve:
    """Read an ``x y`` table: leading header lines (MoorDyn skips 3; corpus files have 2 or 3) are the
    lines before the first row starting with two numbers."""
    full = _resolve(base_dir, name)
    try:
        data = full.read_bytes().decode("utf-8", errors="replace")
    except OSError as exc:
        raise InputFileError(f"{f.section}: cannot read curve file {name!r} ({full}): {exc.strerror or exc}",
                             f.path, f.row.line, f.column(i)) from None
    xs, ys = [], []
    started = False
    for number, raw in enumerate(data.splitlines(), start=1):
        toks = _tokens(raw)
        nums = [parse_float(t) for t in toks[:2]]
        if not started:
            if len(nums) == 2 and None not in nums:
                started = True
            else:
                continue
        if not toks:
            continue
        if len(nums) < 2 or None in nums:
            raise InputError(f"curve file row must hold two numbers 'x y', got {raw.strip()!r}", full, number,
                             "x y")
        xs.append(nums[0])
        ys.append(nums[1])
    if not xs:
        raise InputError(f"curve file {name!r} holds no 'x y' rows", full, None, "x y")
    if any(b <= a for a, b in zip(xs, xs[1:])):
        raise InputError(f"curve file {name!r}: x must be strictly increasing", full, None, "x")
    if len(xs) > _MAX_CURVE_POINTS:
        _log.warning("%s: %d points; MoorDyn reads at most %d", full, len(xs), _MAX_CURVE_POINTS)
    return Curve.from_points(xs, ys, str(full.resolve()))


def _is_number(text: str) -> bool:
    return parse_float(text) is not None


def _axial_stiffness(f: _Fields, i: int, base_dir: Path) -> AxialStiffness:
    text = f.str(i)
    if text.upper().startswith("SYROPE:"):
        parts = text[len("SYROPE:"):].split("|")
        cfg = _resolve(base_dir, parts[0])
        if not cfg.is_file():
            raise InputFileError(f"{f.section}: Syrope configuration file {parts[0]!r} not found ({cfg})",
                                 f.path, f.row.line, f.column(i))
        dyn = tuple(parse_float(p) for p in parts[1:])
        if any(v is None for v in dyn):
            raise f.error(f"expected numbers after the Syrope file, got {text!r}", i)
        return AxialStiffness(StiffnessKind.SYROPE, 0.0, text, dynamic=dyn, syrope_file=str(cfg.resolve()))
    if "|" in text:
        values = f.floats(i, (2, 3))
        return AxialStiffness(StiffnessKind.VISCOELASTIC, values[0], text, dynamic=values[1:])
    if _is_number(text):
        return AxialStiffness(StiffnessKind.CONSTANT, f.float(i), text)
    curve = _read_curve(base_dir, text, f, i)
    return AxialStiffness(StiffnessKind.CURVE, curve.secant_last, text, curve=curve)


def _axial_damping(f: _Fields, i: int, base_dir: Path) -> AxialDamping:
    text = f.str(i)
    if "|" in text:
        values = f.floats(i, (2, 3))
        return AxialDamping(DampingKind.VISCOELASTIC, values[0], text, dynamic=values[1:])
    if _is_number(text):
        value = f.float(i)
        if value < 0:
            return AxialDamping(DampingKind.CRITICAL_FRACTION, -value, text)
        return AxialDamping(DampingKind.CONSTANT, value, text)
    curve = _read_curve(base_dir, text, f, i)
    return AxialDamping(DampingKind.CURVE, 0.0, text, curve=curve)


def _bending(f: _Fields, i: int, base_dir: Path) -> BendingStiffness:
    text = f.str(i)
    if _is_number(text):
        return BendingStiffness(f.float(i), text)
    return BendingStiffness(0.0, text, curve=_read_curve(base_dir, text, f, i))


# ------------------------------------------------------------------------------------- sections
def _line_type_v2(f: _Fields, base_dir: Path) -> LineType:
    f.need(10)
    n = len(f.tokens)
    if n == 12:
        raise f.error("12 fields given: a line type has 10, 11 (Cl) or 13 (Cl, dF, cF) fields", 11)
    if n > 13:
        _log.warning("%s:%d: LINE TYPES: %d fields, the last %d are ignored", f.path, f.row.line, n, n - 13)
    ea = _axial_stiffness(f, 3, base_dir)
    ba = _axial_damping(f, 4, base_dir)
    _check_parts(f, ea, ba)
    cl = f.float(10) if n >= 11 else 0.0
    df = f.float(11) if n >= 13 else _VIV_DF_DEFAULT
    cf = f.float(12) if n >= 13 else _VIV_CF_DEFAULT
    return LineType(name=f.str(0), diameter=f.float(1), mass_per_length=f.float(2), ea=ea, ba=ba,
                    ei=_bending(f, 5, base_dir), cd=f.float(6), ca=f.float(7), cdax=f.float(8),
                    caax=f.float(9), cl=cl, df=df, cf=cf, line=f.row.line)


def _line_type_v1(f: _Fields, base_dir: Path) -> LineType:
    f.need(9)
    ea = _axial_stiffness(f, 3, base_dir)
    ba = _axial_damping(f, 4, base_dir)
    _check_parts(f, ea, ba)
    # v1 order: Can Cat Cdn Cdt = normal added mass, axial added mass, normal drag, axial drag
    return LineType(name=f.str(0), diameter=f.float(1), mass_per_length=f.float(2), ea=ea, ba=ba,
                    ei=BendingStiffness(0.0, "0"), cd=f.float(7), ca=f.float(5), cdax=f.float(8),
                    caax=f.float(6), cl=0.0, df=_VIV_DF_DEFAULT, cf=_VIV_CF_DEFAULT, line=f.row.line)


def _check_parts(f: _Fields, ea: AxialStiffness, ba: AxialDamping) -> None:
    n_ea = f.str(3).count("|") + 1
    n_ba = f.str(4).count("|") + 1
    if n_ba > n_ea:
        raise f.error(f"BA has {n_ba} '|'-parts but EA only {n_ea}", 4)


def _rod_type(f: _Fields) -> RodType:
    f.need(7)
    return RodType(f.str(0), f.float(1), f.float(2), f.float(3), f.float(4), f.float(5), f.float(6), f.row.line)


def _body(f: _Fields, expected_id: int) -> Body:
    f.need(14)
    body_id = _check_sequential(f, expected_id)
    word = f.str(1)
    w = word.upper()
    if w in _FIXED:
        kind = BodyKind.FIXED
    elif w in _COUPLED:
        kind = BodyKind.COUPLED
    elif w in _COUPLED_PINNED:
        kind = BodyKind.COUPLED_PINNED
    elif w in _FREE:
        kind = BodyKind.FREE
    else:
        raise f.error(f"unknown body attachment {word!r}: expected Fixed|Anchor|Fix, "
                      f"Vessel|Ves|Coupled|Cpld, VesselPinned|VesPin|CpldPin|CoupledPinned or Free|Point", 1)
    cg = f.floats(9, (1, 3))
    inertia = f.floats(10, (1, 3))
    cda = f.floats(12, (1, 2, 3, 6))
    ca = f.floats(13, (1, 3))
    return Body(
        id=body_id, kind=kind, position=_vec3(f, 2),
        angles_rad=tuple(math.radians(f.float(k)) for k in (5, 6, 7)),
        mass=f.float(8), cg=(0.0, 0.0, cg[0]) if len(cg) == 1 else cg,
        inertia=inertia * 3 if len(inertia) == 1 else inertia, volume=f.float(11), cda=cda,
        ca=ca * 3 if len(ca) == 1 else ca, attachment_text=word, line=f.row.line)


def _rod(f: _Fields, expected_id: int, rod_types: dict[str, RodType], n_bodies: int) -> Rod:
    f.need(11)
    rod_id = _check_sequential(f, expected_id)
    type_name = f.str(1)
    if type_name not in rod_types:
        raise f.error(f"unknown rod type {type_name!r} (defined: {', '.join(rod_types) or 'none'})", 1)
    word = f.str(2)
    w = word.upper()
    body_id = None
    m_pin = _BODY_PINNED_RE.fullmatch(w)
    m_body = _BODY_RE.fullmatch(w)
    if w in _FIXED:
        kind = RodKind.FIXED
    elif w in _PINNED:
        kind = RodKind.PINNED
    elif w in _COUPLED:
        kind = RodKind.COUPLED
    elif w in _COUPLED_PINNED:
        kind = RodKind.COUPLED_PINNED
    elif w in _FREE:
        kind = RodKind.FREE
    elif m_pin or m_body:
        kind = RodKind.BODY_PINNED if m_pin else RodKind.BODY
        body_id = int((m_pin or m_body).group(1))
        if not 1 <= body_id <= n_bodies:
            raise f.error(f"attachment {word!r}: body {body_id} does not exist ({n_bodies} bodies)", 2)
    else:
        raise f.error(f"unknown rod attachment {word!r}: expected Fixed, Pinned, Body<n>, Body<n>Pinned, "
                      f"Vessel|Coupled, VesselPinned|CoupledPinned or Free|Point", 2)
    n_seg = f.int(9)
    if n_seg < 0:
        raise f.error(f"NumSegs must be >= 0, got {n_seg}", 9)
    flags = f.str(10)
    return Rod(rod_id, rod_types[type_name], kind, body_id, _vec3(f, 3), _vec3(f, 6), n_seg,
               "" if flags == "-" else flags, word, f.row.line)


def _point(f: _Fields, expected_id: int, n_bodies: int) -> Point:
    f.need(9)
    n = len(f.tokens)
    columns = _PT12 if n >= 12 else _PT9
    f.columns = columns
    if 9 < n < 12:
        _log.warning("%s:%d: POINTS: %d fields; reading the 9-field layout, the rest is ignored",
                     f.path, f.row.line, n)
    point_id = _check_sequential(f, expected_id)
    word = f.str(1)
    w = word.upper()
    body_id = turbine_id = None
    m_body = _BODY_RE.fullmatch(w)
    m_turb = _TURBINE_RE.fullmatch(w)
    if w in _FIXED:
        kind = PointKind.FIXED
    elif w in _COUPLED:
        kind = PointKind.COUPLED
    elif w in _FREE:
        kind = PointKind.FREE
    elif m_body:
        kind = PointKind.BODY
        body_id = int(m_body.group(1))
        if not 1 <= body_id <= n_bodies:
            raise f.error(f"attachment {word!r}: body {body_id} does not exist ({n_bodies} bodies)", 1)
    elif m_turb:
        kind = PointKind.TURBINE
        turbine_id = int(m_turb.group(1))
    else:
        raise f.error(f"unknown point attachment {word!r}: expected Fixed|Anchor|Fix, "
                      f"Vessel|Ves|Coupled|Cpld|Fairlead, Free|Point|Connect|Con, Body<n> or Turbine<n>", 1)
    if n >= 12:
        force = _vec3(f, 7)
        cda, ca = f.float(10), f.float(11)
    else:
        force = (0.0, 0.0, 0.0)
        cda, ca = f.float(7), f.float(8)
    return Point(point_id, kind, body_id, turbine_id, _vec3(f, 2), f.float(5), f.float(6), force, cda, ca,
                 word, f.row.line)


def _end_ref(f: _Fields, i: int, n_points: int, n_rods: int) -> Attachment:
    word = f.str(i)
    w = word.upper()
    m_pt = _POINT_REF_RE.fullmatch(w)
    m_rod = _ROD_END_RE.fullmatch(w)
    if m_pt:
        pid = int(m_pt.group(1))
        if not 1 <= pid <= n_points:
            raise f.error(f"attachment {word!r}: point {pid} does not exist ({n_points} points)", i)
        return Attachment(AttachmentKind.POINT, pid, None, word)
    if m_rod:
        rid = int(m_rod.group(1))
        if not 1 <= rid <= n_rods:
            raise f.error(f"attachment {word!r}: rod {rid} does not exist ({n_rods} rods)", i)
        return Attachment(AttachmentKind.ROD_END, rid, RodEnd(m_rod.group(2)), word)
    raise f.error(f"unknown attachment {word!r}: expected a point ID (n, Pn, Pointn, Cn, Conn) or a rod end "
                  f"(R<n>A, R<n>B, Rod<n>A, Rod<n>B)", i)


def _lines_layout_is_v1(section: _Section, format_version: str) -> bool:
    if format_version == "v1":
        return True
    if not section.rows:
        return False
    names = [t.upper() for t in section.rows[0].tokens]
    return len(names) >= 5 and "LEN" in names[2] and names[4].startswith(("NODE", "ANCH"))


def _line(f: _Fields, expected_id: int, line_types: dict[str, LineType], n_points: int, n_rods: int,
          v1: bool) -> Line:
    f.need(7)
    line_id = _check_sequential(f, expected_id)
    type_name = f.str(1)
    if type_name not in line_types:
        raise f.error(f"unknown line type {type_name!r} (defined: {', '.join(line_types) or 'none'}; "
                      f"names are case-sensitive)", 1)
    i_a, i_b, i_len, i_seg = (4, 5, 2, 3) if v1 else (2, 3, 4, 5)
    end_a = _end_ref(f, i_a, n_points, n_rods)
    end_b = _end_ref(f, i_b, n_points, n_rods)
    length = f.float(i_len)
    n_seg = f.int(i_seg)
    if n_seg < 1:
        raise f.error(f"NumSegs must be >= 1, got {n_seg}", i_seg)
    flags = f.str(6)
    return Line(line_id, line_types[type_name], end_a, end_b, length, n_seg, "" if flags == "-" else flags,
                f.row.line)


def _failure(f: _Fields, n_points: int, n_rods: int, n_lines: int) -> Failure:
    f.need(5)
    attachment = _end_ref(f, 1, n_points, n_rods)
    line_ids = f.id_list(2)
    for lid in line_ids:
        if not 1 <= lid <= n_lines:
            raise f.error(f"line {lid} does not exist ({n_lines} lines)", 2)
    return Failure(f.int(0), attachment, line_ids, f.float(3), f.float(4), f.row.line)


def _syrope_ic(f: _Fields, n_lines: int) -> SyropeIC:
    f.need(3)
    line_ids = f.id_list(0)
    for lid in line_ids:
        if not 1 <= lid <= n_lines:
            raise f.error(f"line {lid} does not exist ({n_lines} lines)", 0)
    return SyropeIC(line_ids, f.float(1), f.float(2), f.row.line)


# -------------------------------------------------------------------------------------- options
def _split_option(row: _Row) -> tuple[str, list[str]] | None:
    text = row.text.strip()
    if text[:1] in ("'", '"'):
        end = text.find(text[0], 1)
        if end > 0:
            return text[1:end], list(_tokens(text[end + 1:]))
    if len(row.tokens) < 2:
        return None
    value = row.tokens[0]
    if len(value) >= 2 and value[0] == value[-1] and value[0] in ("'", '"'):
        value = value[1:-1]
    return value, list(row.tokens[1:])


def _options(section: _Section | None, path) -> Options:
    given: dict[str, OptionValue] = {}
    unknown: list[UnknownOption] = []
    if section is None:
        return Options(types.MappingProxyType(given), ())
    for row in section.data_rows(path):
        split = _split_option(row)
        if split is None or not split[1]:
            _log.warning("%s:%d: option row %r is not 'value name [description]'; ignored",
                         path, row.line, row.text.strip())
            continue
        value_text, rest = split
        name = rest[0]
        spec = lookup(name)
        if spec is None:
            _log.warning("%s:%d: unrecognized option %r (ignored, as MoorDyn does)", path, row.line, name)
            unknown.append(UnknownOption(name, value_text, row.line))
            continue
        if spec.dialect is Dialect.MOORDYN_F:
            _log.warning("%s:%d: option %r is MoorDyn-F only (MoorDyn-C ignores it)", path, row.line, name)
        value = parse_option_value(spec, value_text, path, row.line)
        if spec.name in given:
            _log.warning("%s:%d: option %s set again (line %d); the later value %r is used", path, row.line,
                         spec.name, given[spec.name].line, value_text)
        given[spec.name] = OptionValue(spec, value, value_text, name, row.line)
    return Options(types.MappingProxyType(given), tuple(unknown))


# -------------------------------------------------------------------------------------- outputs
_QUANTITY_ALIASES = {q.value: q for q in OutputQuantity}
_QUANTITY_ALIASES.update({"T": OutputQuantity.TEN, "TA": OutputQuantity.TENA, "TB": OutputQuantity.TENB})
_TEN_RE = re.compile(r"(FAIRTEN|ANCHTEN)(\d+)")
_LINE_CH_RE = re.compile(r"(?:LINE|L)(\d+)(?:N(\d+|A|B))?([A-Z]*)")
_POINT_CH_RE = re.compile(r"(?:POINT|CONNECT|CON|P)(\d+)([A-Z]*)")
_ROD_CH_RE = re.compile(r"(?:ROD|R)(\d+)(?:N(\d+|A|B))?([A-Z]*)")
_BODY_CH_RE = re.compile(r"(?:BODY|B)(\d+)([A-Z]*)")


@dataclass(frozen=True)
class _Counts:
    lines: dict[int, int]  # line id → segments
    points: int
    rods: dict[int, int]
    bodies: int


def _node_spec(spec: str | None) -> tuple[int | None, RodEnd | None]:
    if spec is None:
        return None, None
    if spec in ("A", "B"):
        return None, RodEnd(spec)
    return int(spec), None


def _output_channel(token: str, line: int, counts: _Counts, path) -> OutputChannel | None:
    t = token.upper()

    def missing(kind: str, oid: int, have: int) -> InputError:
        return InputError(f"output channel {token!r}: {kind} {oid} does not exist ({have} {kind}s)", path, line,
                          token)

    def unknown_quantity(q: str) -> None:
        _log.warning("%s:%d: output channel %r: unknown quantity %r; channel dropped (as MoorDyn does)",
                     path, line, token, q)

    m = _TEN_RE.fullmatch(t)
    if m:
        lid = int(m.group(2))
        if lid not in counts.lines:
            raise missing("line", lid, len(counts.lines))
        end = RodEnd.B if m.group(1) == "FAIRTEN" else RodEnd.A
        return OutputChannel(token, OutputObject.LINE, lid, None, end, OutputQuantity.TEN, line)
    for regex, kind in ((_LINE_CH_RE, OutputObject.LINE), (_POINT_CH_RE, OutputObject.POINT),
                        (_ROD_CH_RE, OutputObject.ROD), (_BODY_CH_RE, OutputObject.BODY)):
        m = regex.fullmatch(t)
        if not m:
            continue
        oid = int(m.group(1))
        node_text = m.group(2) if kind in (OutputObject.LINE, OutputObject.ROD) else None
        q_text = m.group(m.lastindex)
        node, end = _node_spec(node_text)
        if kind is OutputObject.LINE:
            if oid not in counts.lines:
                raise missing("line", oid, len(counts.lines))
            n_max = counts.lines[oid]
        elif kind is OutputObject.ROD:
            if oid not in counts.rods:
                raise missing("rod", oid, len(counts.rods))
            n_max = counts.rods[oid]
        elif kind is OutputObject.POINT:
            if not 1 <= oid <= counts.points:
                raise missing("point", oid, counts.points)
            n_max = None
        else:
            if not 1 <= oid <= counts.bodies:
                raise missing("body", oid, counts.bodies)
            n_max = None
        quantity = _QUANTITY_ALIASES.get(q_text)
        if kind is OutputObject.LINE and node is None and end is None and quantity in (
                OutputQuantity.TENA, OutputQuantity.TENB):
            end = RodEnd.A if quantity is OutputQuantity.TENA else RodEnd.B
            quantity = OutputQuantity.TEN
        if quantity is None:
            unknown_quantity(q_text)
            return None
        if kind is OutputObject.LINE and node is None and end is None:
            _log.warning("%s:%d: output channel %r: a line channel needs a node (N<k>, NA or NB); dropped",
                         path, line, token)
            return None
        if node is not None and not 0 <= node <= n_max:
            raise InputError(f"output channel {token!r}: node {node} is out of range 0..{n_max}", path, line,
                             token)
        return OutputChannel(token, kind, oid, node, end, quantity, line)
    _log.warning("%s:%d: cannot parse output channel %r; dropped", path, line, token)
    return None


def _outputs(section: _Section | None, counts: _Counts, path) -> tuple[OutputChannel, ...]:
    if section is None:
        return ()
    channels = []
    for row in section.data_rows(path):
        for token in row.tokens:
            if token.upper() == "END":
                return tuple(channels)
            channel = _output_channel(token, row.line, counts, path)
            if channel is not None:
                channels.append(channel)
    return tuple(channels)


# ------------------------------------------------------------------------------- current profile
_CURRENT_PROFILE = "current_profile.txt"


def _current_profile(options: Options, base_dir: Path, path) -> CurrentProfile | None:
    if options["Currents"] not in (1, 3):
        return None
    full = base_dir / _CURRENT_PROFILE
    try:
        data = full.read_bytes().decode("utf-8", errors="replace")
    except OSError as exc:
        raise InputFileError(f"Currents = {options['Currents']} needs {_CURRENT_PROFILE} next to the input file "
                             f"({full}): {exc.strerror or exc}", path, options.line_of("Currents"),
                             "Currents") from None
    rows: list[list[float]] = []
    for number, raw in enumerate(data.splitlines(), start=1):
        if number <= 3:  # MoorDyn: 3 header lines
            continue
        toks = _tokens(raw.replace(",", " "))
        if not toks:
            continue
        nums = [parse_float(t) for t in toks[:4]]
        if len(nums) < 2 or None in nums:
            raise InputError(f"current profile row must hold 'z ux [uy [uz]]', got {raw.strip()!r}", full,
                             number, "z ux uy uz")
        rows.append(nums + [0.0] * (4 - len(nums)))
    if not rows:
        raise InputError("current profile holds no rows", full, None, "z ux uy uz")
    cols = list(zip(*rows))
    as_arr = [Curve.from_points(c, c, "").x for c in cols]  # read-only float arrays
    return CurrentProfile(as_arr[0], as_arr[1], as_arr[2], as_arr[3], str(full.resolve()))


# ------------------------------------------------------------------------------------ entry points
def read(path: str | os.PathLike) -> Model:
    """Read a MoorDyn input file (v1 or v2) into a :class:`~pymoorfem.io.model.Model`.

    Parameters
    ----------
    path : str or path-like
        The main input file. Curve files, Syrope files and ``current_profile.txt`` are looked up
        relative to its directory.

    Raises
    ------
    InputFileError
        The main file (or a file it needs) is missing or unreadable.
    InputError
        Bad content; ``err.path``, ``err.line`` and ``err.field`` locate it.
    """
    p = Path(path)
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise InputFileError(f"cannot read MoorDyn input file: {exc.strerror or exc}", p) from None
    return read_text(data.decode("utf-8", errors="replace"), p)


def read_text(text: str, path: str | os.PathLike) -> Model:
    """Parse the text of a MoorDyn input file; ``path`` names it (errors, relative files)."""
    path = Path(path).absolute()
    base_dir = path.parent
    title, sections = _split_sections(text, path)
    sec = sections.get
    options = _options(sec(SectionKind.OPTIONS), path)

    # line types, with v1/v2 detection
    lt_section = sec(SectionKind.LINE_TYPES)
    lt_rows = lt_section.data_rows(path) if lt_section else []
    nine = [r for r in lt_rows if len(r.tokens) == 9]
    format_version = "v1" if lt_rows and len(nine) == len(lt_rows) else "v2"
    if nine and format_version == "v2":
        raise InputError("LINE TYPES: 9-field (v1) and 10+-field (v2) rows mixed; a v2 line type needs at least "
                         "10 fields", path, nine[0].line, _LT_V2[9])
    line_types: dict[str, LineType] = {}
    for row in lt_rows:
        f = _Fields(row, _LT_V1 if format_version == "v1" else _LT_V2, SectionKind.LINE_TYPES.value, path)
        lt = _line_type_v1(f, base_dir) if format_version == "v1" else _line_type_v2(f, base_dir)
        if lt.name in line_types:
            raise f.error(f"line type {lt.name!r} defined twice (first at line {line_types[lt.name].line})", 0)
        line_types[lt.name] = lt

    rod_types: dict[str, RodType] = {}
    for row in sec(SectionKind.ROD_TYPES).data_rows(path) if sec(SectionKind.ROD_TYPES) else []:
        f = _Fields(row, _RT, SectionKind.ROD_TYPES.value, path)
        rt = _rod_type(f)
        if rt.name in rod_types:
            raise f.error(f"rod type {rt.name!r} defined twice (first at line {rod_types[rt.name].line})", 0)
        rod_types[rt.name] = rt

    def rows_of(kind: SectionKind) -> list[_Row]:
        s = sec(kind)
        return s.data_rows(path) if s else []

    bodies = tuple(_body(_Fields(r, _BODY, SectionKind.BODIES.value, path), k)
                   for k, r in enumerate(rows_of(SectionKind.BODIES), start=1))
    rods = tuple(_rod(_Fields(r, _ROD, SectionKind.RODS.value, path), k, rod_types, len(bodies))
                 for k, r in enumerate(rows_of(SectionKind.RODS), start=1))
    points = tuple(_point(_Fields(r, _PT9, SectionKind.POINTS.value, path), k, len(bodies))
                   for k, r in enumerate(rows_of(SectionKind.POINTS), start=1))

    lines_section = sec(SectionKind.LINES)
    if lines_section is None:
        raise InputError("no LINES (LINE LIST, LINE PROPERTIES) section", path, None, SectionKind.LINES.value)
    line_rows = lines_section.data_rows(path)
    if line_rows and lt_section is None:
        raise InputError("LINES are given but there is no LINE TYPES (LINE DICTIONARY) section", path,
                         lines_section.line, SectionKind.LINE_TYPES.value)
    v1_lines = _lines_layout_is_v1(lines_section, format_version)
    if v1_lines:
        _log.debug("%s: LINES read in the v1 column order (UnstrLen NumSegs NodeAnch NodeFair)", path)
    lines = tuple(_line(_Fields(r, _LN_V1 if v1_lines else _LN_V2, SectionKind.LINES.value, path), k,
                        line_types, len(points), len(rods), v1_lines)
                  for k, r in enumerate(line_rows, start=1))

    failures = tuple(_failure(_Fields(r, _FAIL, SectionKind.FAILURE.value, path), len(points), len(rods),
                              len(lines)) for r in rows_of(SectionKind.FAILURE))
    syrope_ic = tuple(_syrope_ic(_Fields(r, _SYR, SectionKind.SYROPE_IC.value, path), len(lines))
                      for r in rows_of(SectionKind.SYROPE_IC))

    extra = []
    for kind in (SectionKind.CONTROL, SectionKind.EXTERNAL_LOADS):
        s = sec(kind)
        if s is not None:
            extra.append(ExtraSection(kind.value, s.header_text, s.line,
                                      tuple((r.line, r.tokens) for r in s.data_rows(path))))
            _log.warning("%s:%d: section %s is MoorDyn-F only; kept but not modelled", path, s.line, kind.value)

    counts = _Counts({ln.id: ln.n_segments for ln in lines}, len(points),
                     {rd.id: rd.n_segments for rd in rods}, len(bodies))
    outputs = _outputs(sec(SectionKind.OUTPUTS), counts, path)
    current = _current_profile(options, base_dir, path)

    return Model(
        path=str(path), title=title, format_version=format_version,
        line_types=tuple(line_types.values()), rod_types=tuple(rod_types.values()), bodies=bodies, rods=rods,
        points=points, lines=lines, failures=failures, syrope_ic=syrope_ic, options=options, outputs=outputs,
        extra_sections=tuple(extra), current_profile=current,
        section_lines=types.MappingProxyType({k.value: s.line for k, s in sections.items()}),
    )
