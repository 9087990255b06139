"""Lines, sections, rows and typed fields of a MoorDyn input file (MoorDyn-C v2 rules, reference §4.1).

* Lines end at ``\\n``, ``\\r\\n`` or a lone ``\\r`` and nowhere else: the other characters Python treats
  as line breaks (U+2028, U+0085, ``\\v``, ``\\f`` …) stay inside their line, as in MoorDyn, so line numbers
  agree with MoorDyn's.
* A line containing ``---`` ends the current section; if its words (dashes removed, upper-cased) hold a
  keyword of :data:`SECTION_KEYWORDS` it starts that section.
* Fields are separated by runs of ASCII spaces or tabs (MoorDyn-C: spaces only). A non-ASCII space is
  part of its field, as in MoorDyn, so ``1\\u2003000`` is one (invalid) number, not two fields.
* The first token containing ``#`` and everything after it is a comment.
* Keywords (sections, attachments, options, output channels) are compared after ASCII-only case
  folding: Python's ``str.upper`` turns ``ﬁxed`` into ``FIXED`` and ``ı`` into ``I``, MoorDyn's
  ``toupper`` does not, so neither do we.
* :class:`Fields` reads numbers with :mod:`pymoorfem.io.numbers` and checks each field's domain
  (``positive``, ``non_negative``), raising :class:`~pymoorfem.errors.InputError` with file, line and
  column name.
"""
from __future__ import annotations

import enum
import logging
import re
from dataclasses import dataclass, field

from pymoorfem.errors import InputError
from pymoorfem.io.numbers import NumberSyntaxError, is_float, read_float, read_int

__all__ = [
    "SectionKind", "SECTION_KEYWORDS", "TABLE_SECTIONS", "Row", "Section", "Fields",
    "split_lines", "tokens", "ascii_upper", "ascii_lower", "ascii_strip", "split_sections",
]

_log = logging.getLogger(__name__)

_UPPER = str.maketrans("abcdefghijklmnopqrstuvwxyz", "ABCDEFGHIJKLMNOPQRSTUVWXYZ")
_LOWER = str.maketrans("ABCDEFGHIJKLMNOPQRSTUVWXYZ", "abcdefghijklmnopqrstuvwxyz")
_LINE_BREAK_RE = re.compile(r"\r\n|\r|\n")
_FIELD_SEP_RE = re.compile(r"[ \t]+")
_ASCII_SPACE = " \t\v\f\r\n"


def ascii_upper(text: str) -> str:
    """Upper-case the ASCII letters only (C's ``toupper``)."""
    return text.translate(_UPPER)


def ascii_lower(text: str) -> str:
    """Lower-case the ASCII letters only (C's ``tolower``)."""
    return text.translate(_LOWER)


def ascii_strip(text: str) -> str:
    """Strip ASCII white space only."""
    return text.strip(_ASCII_SPACE)


def split_lines(text: str) -> list[str]:
    """The lines of ``text``, broken at ``\\n``, ``\\r\\n`` and ``\\r`` only."""
    lines = _LINE_BREAK_RE.split(text)
    if lines and lines[-1] == "":
        lines.pop()
    return lines


def tokens(text: str) -> tuple[str, ...]:
    """The fields of one line, comment removed."""
    stripped = text.strip(" \t")
    toks = _FIELD_SEP_RE.split(stripped) if stripped else []
    for i, tok in enumerate(toks):
        if "#" in tok:
            return tuple(toks[:i])
    return tuple(toks)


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
TABLE_SECTIONS = frozenset(SectionKind) - {SectionKind.OPTIONS, SectionKind.OUTPUTS}


@dataclass(frozen=True)
class Row:
    """One line of a section: its number, fields and raw text."""

    line: int
    tokens: tuple[str, ...]
    text: str


@dataclass
class Section:
    """A section and its rows (header rows included)."""

    kind: SectionKind
    line: int
    header_text: str
    rows: list[Row] = field(default_factory=list)

    @property
    def name(self) -> str:
        return self.kind.value

    def data_rows(self, path) -> list[Row]:
        """Rows after the 2 header rows (tables) or all rows (OPTIONS, OUTPUTS), blank rows skipped, up to END."""
        rows = self.rows
        if self.kind in TABLE_SECTIONS:
            if len(rows) < 2:
                raise InputError(f"section {self.name} needs 2 header rows (column names and units) "
                                 f"before its data, found {len(rows)}", path, self.line, self.name)
            _check_units_row(rows[1], self, path)
            rows = rows[2:]
        out = []
        for row in rows:
            if not row.tokens:
                continue
            if len(row.tokens) == 1 and ascii_upper(row.tokens[0]) == "END":
                break
            out.append(row)
        return out


def _check_units_row(row: Row, section: Section, path) -> None:
    toks = row.tokens
    if len(toks) >= 3 and sum(is_float(t) for t in toks) >= len(toks) - 1:
        _log.warning("%s:%d: the second header row of %s looks like data; MoorDyn always skips 2 header "
                     "rows (names, units), so this row is ignored", path, row.line, section.name)


def _header_kind(text: str) -> SectionKind | None:
    words = ascii_upper(text.replace("-", " ")).split()
    for start in range(len(words)):
        best = None
        for keyword, kind in SECTION_KEYWORDS:
            if tuple(words[start:start + len(keyword)]) == keyword and (best is None or len(keyword) > best[0]):
                best = (len(keyword), kind)
        if best is not None:
            return best[1]
    return None


def split_sections(text: str, path) -> tuple[str, dict[SectionKind, Section]]:
    """The title (first free-text line) and the sections of a file."""
    sections: dict[SectionKind, Section] = {}
    current: Section | None = None
    title = ""
    for number, raw in enumerate(split_lines(text), start=1):
        if "---" in raw:
            current = None
            kind = _header_kind(raw)
            if kind is not None:
                if kind in sections:
                    raise InputError(f"section {kind.value} appears twice (first at line "
                                     f"{sections[kind].line})", path, number, kind.value)
                current = Section(kind, number, raw.strip())
                sections[kind] = current
            continue
        if current is not None:
            current.rows.append(Row(number, tokens(raw), raw))
        elif not sections and not title and raw.strip():
            title = raw.strip()
    if current is not None:
        raise InputError(f"section {current.name} is not closed: the last section must be followed by a "
                         f"'---' line", path, current.line, current.name)
    return title, sections


class Fields:
    """Typed access to the fields of one row, raising InputError with file, line and column name."""

    def __init__(self, row: Row, columns: tuple[str, ...], section: str, path):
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

    def number(self, text: str, i: int) -> float:
        """``text`` (the field or a '|' part of it) as a finite float."""
        try:
            return read_float(text)
        except NumberSyntaxError as exc:
            raise self.error(f"{self.column(i)} = {text!r} is not a number: {exc.reason}", i) from None

    def float(self, i: int) -> float:
        return self.number(self.tokens[i], i)

    def int(self, i: int) -> int:
        try:
            return read_int(self.tokens[i])
        except NumberSyntaxError as exc:
            raise self.error(f"{self.column(i)} = {self.tokens[i]!r} is not an integer: {exc.reason}", i) from None

    def check(self, value: float, i: int, minimum: float, strict: bool, unit: str = "") -> float:
        """``value`` of column i, checked to be > minimum (strict) or >= minimum."""
        if value > minimum if strict else value >= minimum:
            return value
        bound = f"{'>' if strict else '>='} {minimum:g}" + (f" [{unit}]" if unit else "")
        raise self.error(f"{self.column(i)} must be {bound}, got {value:g}", i)

    def positive(self, i: int, unit: str = "") -> float:
        return self.check(self.float(i), i, 0.0, True, unit)

    def non_negative(self, i: int, unit: str = "") -> float:
        return self.check(self.float(i), i, 0.0, False, unit)

    def floats(self, i: int, counts: tuple[int, ...], non_negative: bool = False) -> tuple[float, ...]:
        parts = self.tokens[i].split("|")
        if len(parts) not in counts:
            raise self.error(f"expected {' or '.join(map(str, counts))} '|'-separated values, got "
                             f"{self.tokens[i]!r}", i)
        values = tuple(self.number(p, i) for p in parts)
        if non_negative:
            for v in values:
                self.check(v, i, 0.0, False)
        return values

    def id_list(self, i: int) -> tuple[int, ...]:
        parts = [p for p in self.tokens[i].split(",") if p]
        if not parts:
            raise self.error(f"expected a comma-separated list of IDs, got {self.tokens[i]!r}", i)
        out = []
        for p in parts:
            try:
                out.append(read_int(p))
            except NumberSyntaxError as exc:
                raise self.error(f"expected a comma-separated list of IDs, got {self.tokens[i]!r} "
                                 f"({p!r}: {exc.reason})", i) from None
        return tuple(out)

