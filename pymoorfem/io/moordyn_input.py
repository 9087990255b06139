"""Reader for MoorDyn input files: sections → rows → :class:`~pymoorfem.io.model.Model`. No physics.

Lexing follows MoorDyn-C v2 (reference §4.1), a little more lenient, in :mod:`pymoorfem.io.lexer`:

* The file is read as bytes and decoded as UTF-8 with ``errors="replace"``; CRLF, CR and a missing
  final newline are all fine.
* A line containing ``---`` ends the current section. If its words (dashes removed, upper-cased)
  contain a section keyword (whole words, e.g. ``LINE TYPES``, ``SOLVER OPTIONS``; text may follow the
  keyword), it starts that section. Text before the first section and after a dashed line without a
  keyword (``need this line``) is free text.
* The last section must be closed by a ``---`` line (MoorDyn crashes otherwise; we raise).
* Fields are separated by any run of spaces **or tabs** (MoorDyn-C accepts spaces only).
* The first token containing ``#`` and everything after it is a comment.
* Table sections skip exactly 2 header rows (names, units) after the header line, whatever they say;
  blank data rows are skipped (MoorDyn fails on them). A row whose only token is ``END`` ends a section.
* Numbers are read as :mod:`pymoorfem.io.numbers` says: where MoorDyn's ``atof`` would misread a field
  (junk as 0, ``1_000`` as 1, non-ASCII digits as 0, ``1.0D9`` as 1), we raise
  :class:`~pymoorfem.errors.InputError` naming file, line and column.

Value domains (parse time; the system builder checks consistency across objects): line types have
Diam > 0 [m] (with a finite cross-section area), Mass/m > 0 [kg/m], and EA, BA, EI as
:mod:`pymoorfem.io.curves` says; every drag and added-mass coefficient and Cl, dF, cF are >= 0; rod
types have Diam, Mass/m and coefficients >= 0; point and body masses, volumes, CdA, Ca and body inertias
are >= 0 (0 is allowed); lines have UnstrLen > 0 [m], NumSegs >= 1 and two different ends; rods have
NumSegs >= 0; failure times and tensions and Syrope IC tensions are >= 0; every number is finite.

Format detection (``model.format_version``):

* ``"v1"`` when the line-type rows have exactly 9 fields (``Name Diam MassDen EA BA Can Cat Cdn Cdt``:
  v2 requires at least 10, so 9 fields cannot be v2). Mixing 9-field and 10+-field rows is an error.
* The LINES table uses the v1 column order ``ID LineType UnstrLen NumSegs NodeAnch NodeFair Flags``
  when the file is v1, or when its column-name row says so (3rd name contains ``LEN`` and 5th starts
  with ``NODE``/``ANCH``, as in transitional MoorDyn-F v2-dev files). Column names are otherwise
  ignored: MoorDyn reads columns by position, and e.g. md_case2 labels v2 columns ``AttachAnch NodeFair``.

MoorDyn-F-only sections (CONTROL, EXTERNAL LOADS) are kept verbatim in ``model.extra_sections``
(:mod:`pymoorfem.io.features` reports them); they also mark the file as MoorDyn-F's for the options
(:func:`pymoorfem.io.option_rows.read_options`).
"""
from __future__ import annotations

import logging
import math
import os
import re
import types
from pathlib import Path

from pymoorfem.errors import InputError, InputFileError
from pymoorfem.io.curves import axial_damping, axial_stiffness, bending_stiffness
from pymoorfem.io.water_inputs import read_water_inputs, steady_current_profile
from pymoorfem.io.files import read_limited
from pymoorfem.io.lexer import (
    SECTION_KEYWORDS, Fields, Row, Section, SectionKind, ascii_strip, ascii_upper, split_sections, tokens,
)
from pymoorfem.io.model import (
    Attachment, AttachmentKind, AxialDamping, AxialStiffness, BendingStiffness, Body, BodyKind, ExtraSection,
    Failure, Line, LineType, Model, Point, PointKind, Rod, RodEnd, RodKind, RodType, SyropeIC,
)
from pymoorfem.io.option_rows import read_options
from pymoorfem.io.options import Options
from pymoorfem.io.output_channels import ObjectCounts, read_outputs

__all__ = ["read", "read_text", "SectionKind", "SECTION_KEYWORDS"]

_log = logging.getLogger(__name__)

# --- attachment keyword sets (case-insensitive, compared upper-cased) ---
_FIXED = frozenset({"FIXED", "FIX", "ANCHOR"})
_COUPLED = frozenset({"VESSEL", "VES", "COUPLED", "CPLD", "FAIRLEAD"})
_COUPLED_PINNED = frozenset({"VESSELPINNED", "VESPIN", "CPLDPIN", "COUPLEDPINNED"})
_FREE = frozenset({"POINT", "CONNECT", "CON", "FREE"})
_PINNED = frozenset({"PINNED", "PIN"})

_BODY_RE = re.compile(r"BODY([0-9]+)")
_BODY_PINNED_RE = re.compile(r"BODY([0-9]+)PIN(?:NED)?")
_TURBINE_RE = re.compile(r"TURBINE([0-9]+)")
_POINT_REF_RE = re.compile(r"(?:POINT|CONNECT|CON|P|C)?([0-9]+)")
_ROD_END_RE = re.compile(r"(?:ROD|R)([0-9]+)([AB])")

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


def _check_sequential(f: Fields, expected: int) -> int:
    got = f.int(0)
    if got != expected:
        raise f.error(f"ID must be sequential starting from 1: expected {expected}, got {got}", 0)
    return got


def _vec3(f: Fields, i: int) -> tuple[float, float, float]:
    return (f.float(i), f.float(i + 1), f.float(i + 2))


def _diameter(f: Fields, i: int, strict: bool) -> float:
    """A diameter [m] whose circle has a finite area (1e300 m has not)."""
    d = f.check(f.float(i), i, 0.0, strict, "m")
    if not math.isfinite(math.pi / 4.0 * d * d):
        raise f.error(f"{f.column(i)} = {d:g} m gives an infinite cross-section area", i)
    return d


# ------------------------------------------------------------------------------------- sections
def _line_type_v2(f: Fields, base_dir: Path) -> LineType:
    f.need(10)
    n = len(f.tokens)
    if n == 12:
        raise f.error("12 fields given: a line type has 10, 11 (Cl) or 13 (Cl, dF, cF) fields", 11)
    if n > 13:
        _log.warning("%s:%d: LINE TYPES: %d fields, the last %d are ignored", f.path, f.row.line, n, n - 13)
    ea, ba = _ea_ba(f, base_dir)
    cl = f.non_negative(10) if n >= 11 else 0.0
    df = f.non_negative(11) if n >= 13 else _VIV_DF_DEFAULT
    cf = f.non_negative(12) if n >= 13 else _VIV_CF_DEFAULT
    return LineType(name=f.str(0), diameter=_diameter(f, 1, True), mass_per_length=f.positive(2, "kg/m"), ea=ea,
                    ba=ba, ei=bending_stiffness(f, 5, base_dir), cd=f.non_negative(6), ca=f.non_negative(7),
                    cdax=f.non_negative(8), caax=f.non_negative(9), cl=cl, df=df, cf=cf, line=f.row.line)


def _line_type_v1(f: Fields, base_dir: Path) -> LineType:
    f.need(9)
    ea, ba = _ea_ba(f, base_dir)
    # v1 order: Can Cat Cdn Cdt = normal added mass, axial added mass, normal drag, axial drag
    return LineType(name=f.str(0), diameter=_diameter(f, 1, True), mass_per_length=f.positive(2, "kg/m"), ea=ea,
                    ba=ba, ei=BendingStiffness(0.0, "0"), cd=f.non_negative(7), ca=f.non_negative(5),
                    cdax=f.non_negative(8), caax=f.non_negative(6), cl=0.0, df=_VIV_DF_DEFAULT, cf=_VIV_CF_DEFAULT,
                    line=f.row.line)


def _ea_ba(f: Fields, base_dir: Path) -> tuple[AxialStiffness, AxialDamping]:
    n_ea = f.str(3).count("|") + 1
    n_ba = f.str(4).count("|") + 1
    if n_ba > n_ea:
        raise f.error(f"BA has {n_ba} '|'-parts but EA only {n_ea}", 4)
    return axial_stiffness(f, 3, base_dir), axial_damping(f, 4, base_dir)


def _rod_type(f: Fields) -> RodType:
    f.need(7)
    return RodType(f.str(0), _diameter(f, 1, False), f.non_negative(2, "kg/m"), f.non_negative(3),
                   f.non_negative(4), f.non_negative(5), f.non_negative(6), f.row.line)


def _body_kind(f: Fields) -> BodyKind:
    w = ascii_upper(f.str(1))
    if w in _FIXED:
        return BodyKind.FIXED
    if w in _COUPLED:
        return BodyKind.COUPLED
    if w in _COUPLED_PINNED:
        return BodyKind.COUPLED_PINNED
    if w in _FREE:
        return BodyKind.FREE
    raise f.error(f"unknown body attachment {f.str(1)!r}: expected Fixed|Anchor|Fix, "
                  f"Vessel|Ves|Coupled|Cpld, VesselPinned|VesPin|CpldPin|CoupledPinned or Free|Point", 1)


def _body(f: Fields, expected_id: int) -> Body:
    f.need(14)
    body_id = _check_sequential(f, expected_id)
    kind = _body_kind(f)
    cg = f.floats(9, (1, 3))
    inertia = f.floats(10, (1, 3), non_negative=True)
    cda = f.floats(12, (1, 2, 3, 6), non_negative=True)
    ca = f.floats(13, (1, 3), non_negative=True)
    return Body(
        id=body_id, kind=kind, position=_vec3(f, 2),
        angles_rad=tuple(math.radians(f.float(k)) for k in (5, 6, 7)),
        mass=f.non_negative(8, "kg"), cg=(0.0, 0.0, cg[0]) if len(cg) == 1 else cg,
        inertia=inertia * 3 if len(inertia) == 1 else inertia, volume=f.non_negative(11, "m^3"), cda=cda,
        ca=ca * 3 if len(ca) == 1 else ca, attachment_text=f.str(1), line=f.row.line)


def _rod_kind(f: Fields, n_bodies: int) -> tuple[RodKind, int | None]:
    word = f.str(2)
    w = ascii_upper(word)
    simple = ((_FIXED, RodKind.FIXED), (_PINNED, RodKind.PINNED), (_COUPLED, RodKind.COUPLED),
              (_COUPLED_PINNED, RodKind.COUPLED_PINNED), (_FREE, RodKind.FREE))
    for words, kind in simple:
        if w in words:
            return kind, None
    m = _BODY_PINNED_RE.fullmatch(w) or _BODY_RE.fullmatch(w)
    if m is None:
        raise f.error(f"unknown rod attachment {word!r}: expected Fixed, Pinned, Body<n>, Body<n>Pinned, "
                      f"Vessel|Coupled, VesselPinned|CoupledPinned or Free|Point", 2)
    body_id = int(m.group(1))
    if not 1 <= body_id <= n_bodies:
        raise f.error(f"attachment {word!r}: body {body_id} does not exist ({n_bodies} bodies)", 2)
    return (RodKind.BODY_PINNED if m.re is _BODY_PINNED_RE else RodKind.BODY), body_id


def _rod(f: Fields, expected_id: int, rod_types: dict[str, RodType], n_bodies: int) -> Rod:
    f.need(11)
    rod_id = _check_sequential(f, expected_id)
    type_name = f.str(1)
    if type_name not in rod_types:
        raise f.error(f"unknown rod type {type_name!r} (defined: {', '.join(rod_types) or 'none'})", 1)
    kind, body_id = _rod_kind(f, n_bodies)
    n_seg = f.int(9)
    if n_seg < 0:
        raise f.error(f"NumSegs must be >= 0, got {n_seg}", 9)
    flags = f.str(10)
    return Rod(rod_id, rod_types[type_name], kind, body_id, _vec3(f, 3), _vec3(f, 6), n_seg,
               "" if flags == "-" else flags, f.str(2), f.row.line)


def _point_kind(f: Fields, n_bodies: int) -> tuple[PointKind, int | None, int | None]:
    word = f.str(1)
    w = ascii_upper(word)
    for words, kind in ((_FIXED, PointKind.FIXED), (_COUPLED, PointKind.COUPLED), (_FREE, PointKind.FREE)):
        if w in words:
            return kind, None, None
    m_body = _BODY_RE.fullmatch(w)
    if m_body:
        body_id = int(m_body.group(1))
        if not 1 <= body_id <= n_bodies:
            raise f.error(f"attachment {word!r}: body {body_id} does not exist ({n_bodies} bodies)", 1)
        return PointKind.BODY, body_id, None
    m_turb = _TURBINE_RE.fullmatch(w)
    if m_turb:
        return PointKind.TURBINE, None, int(m_turb.group(1))
    raise f.error(f"unknown point attachment {word!r}: expected Fixed|Anchor|Fix, "
                  f"Vessel|Ves|Coupled|Cpld|Fairlead, Free|Point|Connect|Con, Body<n> or Turbine<n>", 1)


def _point(f: Fields, expected_id: int, n_bodies: int) -> Point:
    f.need(9)
    n = len(f.tokens)
    f.columns = _PT12 if n >= 12 else _PT9
    if 9 < n < 12:
        _log.warning("%s:%d: POINTS: %d fields; reading the 9-field layout, the rest is ignored",
                     f.path, f.row.line, n)
    point_id = _check_sequential(f, expected_id)
    kind, body_id, turbine_id = _point_kind(f, n_bodies)
    if n >= 12:
        force = _vec3(f, 7)
        cda, ca = f.non_negative(10, "m^2"), f.non_negative(11)
    else:
        force = (0.0, 0.0, 0.0)
        cda, ca = f.non_negative(7, "m^2"), f.non_negative(8)
    return Point(point_id, kind, body_id, turbine_id, _vec3(f, 2), f.non_negative(5, "kg"),
                 f.non_negative(6, "m^3"), force, cda, ca, f.str(1), f.row.line)


def _end_ref(f: Fields, i: int, n_points: int, n_rods: int) -> Attachment:
    word = f.str(i)
    w = ascii_upper(word)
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


def _lines_layout_is_v1(section: Section, format_version: str) -> bool:
    if format_version == "v1":
        return True
    if not section.rows:
        return False
    names = [ascii_upper(t) for t in section.rows[0].tokens]
    return len(names) >= 5 and "LEN" in names[2] and names[4].startswith(("NODE", "ANCH"))


def _line(f: Fields, expected_id: int, line_types: dict[str, LineType], n_points: int, n_rods: int,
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
    if (end_a.kind, end_a.id, end_a.rod_end) == (end_b.kind, end_b.id, end_b.rod_end):
        raise f.error(f"both ends of line {line_id} are attached to {end_a}; a line needs two different ends",
                      i_b)
    length = f.positive(i_len, "m")
    n_seg = f.int(i_seg)
    if n_seg < 1:
        raise f.error(f"NumSegs must be >= 1, got {n_seg}", i_seg)
    flags = f.str(6)
    return Line(line_id, line_types[type_name], end_a, end_b, length, n_seg, "" if flags == "-" else flags,
                f.row.line)


def _line_ids(f: Fields, i: int, n_lines: int) -> tuple[int, ...]:
    line_ids = f.id_list(i)
    for lid in line_ids:
        if not 1 <= lid <= n_lines:
            raise f.error(f"line {lid} does not exist ({n_lines} lines)", i)
    return line_ids


def _failure(f: Fields, n_points: int, n_rods: int, n_lines: int) -> Failure:
    f.need(5)
    attachment = _end_ref(f, 1, n_points, n_rods)
    line_ids = _line_ids(f, 2, n_lines)
    return Failure(f.int(0), attachment, line_ids, f.non_negative(3, "s"), f.non_negative(4, "N"), f.row.line)


def _syrope_ic(f: Fields, n_lines: int) -> SyropeIC:
    f.need(3)
    return SyropeIC(_line_ids(f, 0, n_lines), f.non_negative(1, "N"), f.non_negative(2, "N"), f.row.line)


# -------------------------------------------------------------------------------------- options
def _split_option(row: Row) -> tuple[str, list[str]] | None:
    text = ascii_strip(row.text)
    if text[:1] in ("'", '"'):
        end = text.find(text[0], 1)
        if end > 0:
            return text[1:end], list(tokens(text[end + 1:]))
    if len(row.tokens) < 2:
        return None
    value = row.tokens[0]
    if len(value) >= 2 and value[0] == value[-1] and value[0] in ("'", '"'):
        value = value[1:-1]
    return value, list(row.tokens[1:])


def _options(section: Section | None, path, moordyn_f_file: bool) -> Options:
    entries = []
    for row in section.data_rows(path) if section is not None else ():
        split = _split_option(row)
        if split is None or not split[1]:
            _log.warning("%s:%d: option row %r is not 'value name [description]'; ignored",
                         path, row.line, ascii_strip(row.text))
            continue
        entries.append((row.line, split[0], split[1][0]))
    return read_options(entries, path, moordyn_f_file)


# ------------------------------------------------------------------------------------ entry points
def read(path: str | os.PathLike) -> Model:
    """Read a MoorDyn input file (v1 or v2) into a :class:`~pymoorfem.io.model.Model`.

    Parameters
    ----------
    path : str or path-like
        The main input file. Curve files, Syrope files and the water files (``current_profile.txt``,
        ``wave_frequencies.txt`` …, a WaterKin file) are looked up relative to its directory.

    Raises
    ------
    InputFileError
        The main file (or a file it needs) is missing or unreadable.
    InputError
        Bad content; ``err.path``, ``err.line`` and ``err.field`` locate it.
    """
    p = Path(path)
    try:
        data = read_limited(p)
    except OSError as exc:
        raise InputFileError(f"cannot read MoorDyn input file: {exc.strerror or exc}", p) from None
    return read_text(data.decode("utf-8", errors="replace"), p)


def _rows(sections: dict[SectionKind, Section], kind: SectionKind, path) -> list[Row]:
    section = sections.get(kind)
    return section.data_rows(path) if section is not None else []


def _line_types(sections: dict[SectionKind, Section], path, base_dir: Path) -> tuple[str, dict[str, LineType]]:
    """The format version ("v1" when every line-type row has 9 fields) and the line types by name."""
    lt_rows = _rows(sections, SectionKind.LINE_TYPES, path)
    nine = [r for r in lt_rows if len(r.tokens) == 9]
    format_version = "v1" if lt_rows and len(nine) == len(lt_rows) else "v2"
    if nine and format_version == "v2":
        raise InputError("LINE TYPES: 9-field (v1) and 10+-field (v2) rows mixed; a v2 line type needs at least "
                         "10 fields", path, nine[0].line, _LT_V2[9])
    line_types: dict[str, LineType] = {}
    for row in lt_rows:
        f = Fields(row, _LT_V1 if format_version == "v1" else _LT_V2, SectionKind.LINE_TYPES.value, path)
        lt = _line_type_v1(f, base_dir) if format_version == "v1" else _line_type_v2(f, base_dir)
        if lt.name in line_types:
            raise f.error(f"line type {lt.name!r} defined twice (first at line {line_types[lt.name].line})", 0)
        line_types[lt.name] = lt
    return format_version, line_types


def _rod_types(sections: dict[SectionKind, Section], path) -> dict[str, RodType]:
    rod_types: dict[str, RodType] = {}
    for row in _rows(sections, SectionKind.ROD_TYPES, path):
        f = Fields(row, _RT, SectionKind.ROD_TYPES.value, path)
        rt = _rod_type(f)
        if rt.name in rod_types:
            raise f.error(f"rod type {rt.name!r} defined twice (first at line {rod_types[rt.name].line})", 0)
        rod_types[rt.name] = rt
    return rod_types


def _lines(sections, path, format_version: str, line_types: dict[str, LineType], n_points: int,
           n_rods: int) -> tuple[Line, ...]:
    lines_section = sections.get(SectionKind.LINES)
    if lines_section is None:  # MoorDyn reads a system of bodies, rods and points only
        return ()
    line_rows = lines_section.data_rows(path)
    if line_rows and SectionKind.LINE_TYPES not in sections:
        raise InputError("LINES are given but there is no LINE TYPES (LINE DICTIONARY) section", path,
                         lines_section.line, SectionKind.LINE_TYPES.value)
    v1_lines = _lines_layout_is_v1(lines_section, format_version)
    if v1_lines:
        _log.debug("%s: LINES read in the v1 column order (UnstrLen NumSegs NodeAnch NodeFair)", path)
    columns = _LN_V1 if v1_lines else _LN_V2
    return tuple(_line(Fields(r, columns, SectionKind.LINES.value, path), k, line_types, n_points, n_rods, v1_lines)
                 for k, r in enumerate(line_rows, start=1))


def _extra_sections(sections: dict[SectionKind, Section], path) -> tuple[ExtraSection, ...]:
    extra = []
    for kind in (SectionKind.CONTROL, SectionKind.EXTERNAL_LOADS):
        s = sections.get(kind)
        if s is not None:
            extra.append(ExtraSection(kind.value, s.header_text, s.line,
                                      tuple((r.line, r.tokens) for r in s.data_rows(path))))
            if kind is SectionKind.CONTROL:   # EXTERNAL LOADS are modelled (pymoorfem.system.bodies)
                _log.warning("%s:%d: section %s is MoorDyn-F only; kept but not modelled", path, s.line, kind.value)
    return tuple(extra)


def read_text(text: str, path: str | os.PathLike) -> Model:
    """Parse the text of a MoorDyn input file; ``path`` names it (errors, relative files)."""
    path = Path(path).absolute()
    base_dir = path.parent
    title, sections = split_sections(text, path)
    extra = _extra_sections(sections, path)
    options = _options(sections.get(SectionKind.OPTIONS), path, moordyn_f_file=bool(extra))
    format_version, line_types = _line_types(sections, path, base_dir)
    rod_types = _rod_types(sections, path)

    def table(kind: SectionKind, columns: tuple[str, ...], reader, *args):
        return tuple(reader(Fields(r, columns, kind.value, path), k, *args)
                     for k, r in enumerate(_rows(sections, kind, path), start=1))

    bodies = table(SectionKind.BODIES, _BODY, _body)
    rods = table(SectionKind.RODS, _ROD, _rod, rod_types, len(bodies))
    points = table(SectionKind.POINTS, _PT9, _point, len(bodies))
    lines = _lines(sections, path, format_version, line_types, len(points), len(rods))
    failures = tuple(_failure(Fields(r, _FAIL, SectionKind.FAILURE.value, path), len(points), len(rods), len(lines))
                     for r in _rows(sections, SectionKind.FAILURE, path))
    syrope_ic = tuple(_syrope_ic(Fields(r, _SYR, SectionKind.SYROPE_IC.value, path), len(lines))
                      for r in _rows(sections, SectionKind.SYROPE_IC, path))
    water = read_water_inputs(options, base_dir, path)
    counts = ObjectCounts({ln.id: ln.n_segments for ln in lines}, len(points),
                          {rd.id: rd.n_segments for rd in rods}, len(bodies))
    return Model(
        path=str(path), title=title, format_version=format_version,
        line_types=tuple(line_types.values()), rod_types=tuple(rod_types.values()), bodies=bodies, rods=rods,
        points=points, lines=lines, failures=failures, syrope_ic=syrope_ic, options=options,
        outputs=read_outputs(sections.get(SectionKind.OUTPUTS), counts, path), extra_sections=extra,
        current_profile=steady_current_profile(water), water=water,
        section_lines=types.MappingProxyType({k.value: s.line for k, s in sections.items()}),
    )
