"""The line-type fields that may name a table (EA, BA, EI). No physics.

EA, BA and EI are a number, ``|``-separated numbers (viscoelastic), ``SYROPE:<file>|…`` (EA only) or
the name of an ``x y`` curve file, resolved relative to the input file's folder. As in MoorDyn-C, a
field that starts like a number is a number (MoorDyn's ``strtold`` reads a prefix): ``5mm_rope.txt``
or ``1.0D9`` are read by MoorDyn as 5 and 1, so we refuse them rather than open a file (see
:mod:`pymoorfem.io.numbers`).

Value domains checked here: a constant EA > 0 [N]; viscoelastic EA parts: static > 0 and dynamic
>= 0; BA >= 0 [N·s] or −ζ < 0 (a fraction of critical damping), also as the static part of a viscoelastic
BA, whose dynamic part is >= 0; a constant EI >= 0 [N·m²]; curve abscissae strictly increasing; every
number finite.
"""
from __future__ import annotations

import logging
from pathlib import Path

from pymoorfem.errors import InputError, InputFileError
from pymoorfem.io.files import read_limited, resolve_inside
from pymoorfem.io.lexer import Fields, ascii_strip, ascii_upper, split_lines, tokens
from pymoorfem.io.model import (
    AxialDamping, AxialStiffness, BendingStiffness, Curve, DampingKind, StiffnessKind,
)
from pymoorfem.io.numbers import NumberSyntaxError, foreign_digit, is_float, looks_numeric, read_float
from pymoorfem.io.syrope_file import read_syrope_config

__all__ = ["axial_stiffness", "axial_damping", "bending_stiffness", "read_curve"]

_log = logging.getLogger(__name__)

_MAX_CURVE_POINTS = 30  # MoorDyn's nCoef


def _read_text(full: Path) -> str:
    return read_limited(full).decode("utf-8", errors="replace")


def _row_numbers(toks: tuple[str, ...], count: int, full: Path, number: int, what: str) -> list[float]:
    try:
        return [read_float(t) for t in toks[:count]]
    except NumberSyntaxError as exc:
        raise InputError(f"{what}: {exc.text!r} is not a number: {exc.reason}", full, number, what) from None


def read_curve(base_dir: Path, name: str, f: Fields, i: int) -> Curve:
    """Read an ``x y`` table: leading header lines (MoorDyn skips 3; corpus files have 2 or 3) are the
    lines before the first row starting with two numbers."""
    full = resolve_inside(base_dir, name, f"{f.section}: curve file", f.path, f.row.line, f.column(i))
    try:
        data = _read_text(full)
    except OSError as exc:
        digit = foreign_digit(name)
        hint = f"; note that {digit} is not a digit to MoorDyn, so the field is not a number" if digit else ""
        raise InputFileError(f"{f.section}: cannot read curve file {name!r} ({full}): {exc.strerror or exc}{hint}",
                             f.path, f.row.line, f.column(i)) from None
    xs, ys, rows = [], [], []
    started = False
    for number, raw in enumerate(split_lines(data), start=1):
        toks = tokens(raw)
        if not started:
            if len(toks) >= 2 and is_float(toks[0]) and is_float(toks[1]):
                started = True
            else:
                continue
        if not toks:
            continue
        if len(toks) < 2:
            raise InputError(f"curve file row must hold two numbers 'x y', got {ascii_strip(raw)!r}", full,
                             number, "x y")
        x, y = _row_numbers(toks, 2, full, number, "x y")
        xs.append(x)
        ys.append(y)
        rows.append(number)
    if not xs:
        raise InputError(f"curve file {name!r} holds no 'x y' rows", full, None, "x y")
    if any(b <= a for a, b in zip(xs, xs[1:])):
        raise InputError(f"curve file {name!r}: x must be strictly increasing", full, None, "x")
    if len(xs) > _MAX_CURVE_POINTS:
        _log.warning("%s: %d points; MoorDyn reads at most %d", full, len(xs), _MAX_CURVE_POINTS)
    return Curve.from_points(xs, ys, str(full.resolve()), rows)


def axial_stiffness(f: Fields, i: int, base_dir: Path) -> AxialStiffness:
    """EA of a line type (column i)."""
    text = f.str(i)
    if ascii_upper(text).startswith("SYROPE:"):
        parts = text[len("SYROPE:"):].split("|")
        cfg = resolve_inside(base_dir, parts[0], f"{f.section}: Syrope configuration file", f.path, f.row.line,
                             f.column(i))
        if not cfg.is_file():
            raise InputFileError(f"{f.section}: Syrope configuration file {parts[0]!r} not found ({cfg})",
                                 f.path, f.row.line, f.column(i))
        if len(parts) != 3:
            raise InputError(f"{f.section}: a Syrope EA is SYROPE:<file>|alpha|beta (3 bar-separated values, as "
                             f"MoorDyn), got {text!r}", f.path, f.row.line, f.column(i))
        dyn = tuple(f.check(f.number(p, i), i, 0.0, False) for p in parts[1:])
        config = read_syrope_config(cfg, base_dir, (f.path, f.row.line, f.column(i)))
        return AxialStiffness(StiffnessKind.SYROPE, 0.0, text, dynamic=dyn, syrope_file=str(cfg.resolve()),
                              syrope=config)
    if "|" in text:
        values = f.floats(i, (2, 3), non_negative=True)
        f.check(values[0], i, 0.0, True, "N")
        return AxialStiffness(StiffnessKind.VISCOELASTIC, values[0], text, dynamic=values[1:])
    if looks_numeric(text):
        return AxialStiffness(StiffnessKind.CONSTANT, f.positive(i, "N"), text)
    curve = read_curve(base_dir, text, f, i)
    return AxialStiffness(StiffnessKind.CURVE, curve.secant_last, text, curve=curve)


def axial_damping(f: Fields, i: int, base_dir: Path) -> AxialDamping:
    """BA of a line type (column i): BA >= 0 [N·s], or −ζ (fraction of critical damping)."""
    text = f.str(i)
    if "|" in text:
        values = f.floats(i, (2, 3))
        for v in values[1:]:
            f.check(v, i, 0.0, False, "N*s")
        return AxialDamping(DampingKind.VISCOELASTIC, values[0], text, dynamic=values[1:])
    if looks_numeric(text):
        value = f.float(i)
        if value < 0:
            return AxialDamping(DampingKind.CRITICAL_FRACTION, -value, text)
        return AxialDamping(DampingKind.CONSTANT, value, text)
    curve = read_curve(base_dir, text, f, i)
    return AxialDamping(DampingKind.CURVE, 0.0, text, curve=curve)


def bending_stiffness(f: Fields, i: int, base_dir: Path) -> BendingStiffness:
    """EI of a line type (column i): a constant >= 0 [N·m²] or a curvature [1/m] → bending moment [N·m]
    table (MoorDyn-C's ``Line::getNonlinearEI``: linear between the points, constant beyond them) of at
    least two points, curvatures >= 0, moments >= 0 and a zero first moment (MoorDyn holds the first moment
    down to zero curvature, which would bend a straight line)."""
    text = f.str(i)
    if looks_numeric(text):
        return BendingStiffness(f.non_negative(i, "N*m^2"), text)
    curve = read_curve(base_dir, text, f, i)
    full = Path(curve.path)
    if curve.x.size < 2:
        raise InputError(f"EI curve file {text!r}: a moment-curvature table needs at least two rows, got "
                         f"{curve.x.size}", full, curve.rows[0], "curvature moment")
    for x, y, row in zip(curve.x, curve.y, curve.rows):
        if x < 0:
            raise InputError(f"EI curve file {text!r}: curvature {x:g} must be >= 0 [1/m]", full, row, "curvature")
        if y < 0:
            raise InputError(f"EI curve file {text!r}: bending moment {y:g} must be >= 0 [N*m]", full, row, "moment")
    if curve.y[0] != 0.0:
        raise InputError(f"EI curve file {text!r}: the first bending moment must be 0 (got {curve.y[0]:g} N*m at "
                         f"curvature {curve.x[0]:g} 1/m): MoorDyn holds it down to zero curvature, a moment on a "
                         f"straight line; start the table with '0 0'", full, curve.rows[0], "moment")
    return BendingStiffness(0.0, text, curve=curve)
