"""Numbers in MoorDyn input files, read so that the file means one thing.

MoorDyn-C reads numbers with C's ``atof``/``atoi`` (``strtod``/``strtol``): they skip leading ASCII
white space, read the longest prefix that is a number and ignore the rest, and give 0 when there is
no such prefix. Python's ``float``/``int`` accept more (Unicode digits such as ``٧٩٦.٧`` or
``１٠٠``, ``1_000``, surrounding Unicode spaces). The rule here:

* what MoorDyn reads correctly, we read: ASCII decimal numbers (``420``, ``+4.2e2``, ``.5``, ``5.``),
  hexadecimal floats (``0x1A4``, ``0x1.8p3``: ``strtod`` reads them), and a number followed by
  invisible trailing white space (``420`` + U+00A0: ``atof`` reads 420); an integer field also takes
  ``20.`` or ``20.0`` (``atoi`` reads 20);
* where MoorDyn silently misreads, we raise: non-ASCII digits (MoorDyn reads 0), leading Unicode
  spaces (0), ``1_000`` (1), trailing text ``1.5m`` (1.5), a Fortran ``D`` exponent ``1.0D9``
  (MoorDyn-C reads 1, MoorDyn-F 1e9), an integer field holding ``20.5`` or ``2e1`` (``atoi``: 20, 2)
  or ``0x14`` (0);
* ``inf``, ``infinity``, ``nan`` and overflowing literals (``1e400``) are not finite: no quantity of an
  input file may be, so they are refused too.

:func:`read_float` and :func:`read_int` raise :class:`NumberSyntaxError` with the reason (what MoorDyn
would read included); callers add the file, line and field.
"""
from __future__ import annotations

import math
import re
import unicodedata

__all__ = ["NumberSyntaxError", "read_float", "read_int", "is_float", "looks_numeric", "foreign_digit", "c_atof",
           "c_atoi"]

_DECIMAL = r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
_HEX = r"[+-]?0[xX](?:[0-9a-fA-F]+(?:\.[0-9a-fA-F]*)?|\.[0-9a-fA-F]+)(?:[pP][+-]?[0-9]+)?"
_NONFINITE = r"[+-]?(?:inf(?:inity)?|nan(?:\([0-9A-Za-z_]*\))?)"
_DECIMAL_RE = re.compile(_DECIMAL)
_HEX_RE = re.compile(_HEX)
_NONFINITE_RE = re.compile(_NONFINITE, re.IGNORECASE)
_FORTRAN_RE = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)[dD][+-]?[0-9]+")
_INT_RE = re.compile(r"[+-]?[0-9]+(?:\.0*)?")
_C_FLOAT_PREFIX_RE = re.compile(f"{_HEX}|{_NONFINITE}|{_DECIMAL}", re.IGNORECASE)
_C_INT_PREFIX_RE = re.compile(r"[+-]?[0-9]+")
_C_SPACE = " \t\n\v\f\r"


class NumberSyntaxError(ValueError):
    """A field that is not a number as MoorDyn would read it; :attr:`reason` says why."""

    def __init__(self, text: str, reason: str):
        self.text = text
        self.reason = reason
        super().__init__(f"{text!r}: {reason}")


def c_atof(text: str) -> float:
    """The value C's ``atof`` gives for ``text`` (MoorDyn-C's reading), for messages and tests."""
    body = text.lstrip(_C_SPACE)
    m = _C_FLOAT_PREFIX_RE.match(body)
    if m is None:
        return 0.0
    token = m.group(0)
    if _HEX_RE.fullmatch(token):
        try:
            return float.fromhex(token)
        except OverflowError:
            return -math.inf if token.startswith("-") else math.inf
    if _NONFINITE_RE.fullmatch(token):
        return float(token.split("(")[0])
    return float(token)


def c_atoi(text: str) -> int:
    """The value C's ``atoi`` gives for ``text`` (MoorDyn-C's reading of an integer field)."""
    m = _C_INT_PREFIX_RE.match(text.lstrip(_C_SPACE))
    return int(m.group(0)) if m else 0


def _strip_trailing_space(text: str) -> str:
    """Drop trailing white space (any Unicode space: ``atof`` stops before it and reads the number)."""
    end = len(text)
    while end > 0 and text[end - 1].isspace():
        end -= 1
    return text[:end]


def foreign_digit(text: str) -> str | None:
    """The first non-ASCII digit of ``text``, described (``'٧' (U+0667 ARABIC-INDIC DIGIT SEVEN)``), or None."""
    for ch in text:
        if not ch.isascii() and (ch.isdecimal() or ch.isdigit()):
            return f"{ch!r} (U+{ord(ch):04X} {unicodedata.name(ch, 'DIGIT')})"
    return None


def _reason(text: str, integer: bool) -> str:
    """Why ``text`` is refused, with what MoorDyn-C would read."""
    core = _strip_trailing_space(text)
    read_as = c_atoi(text) if integer else c_atof(text)
    moordyn = f"MoorDyn would read it as {read_as:g}"
    digit = foreign_digit(core)
    if digit is not None:
        return f"it holds the non-ASCII digit {digit}; only the digits 0-9 are numbers ({moordyn})"
    if core != core.lstrip():
        return f"it starts with white space MoorDyn does not skip ({moordyn})"
    if "_" in core and _DECIMAL_RE.fullmatch(core.replace("_", "")):
        return f"'_' digit separators are not part of a number ({moordyn})"
    if _FORTRAN_RE.fullmatch(core):
        return (f"a Fortran 'D' exponent: MoorDyn-C reads it as {c_atof(core):g}, MoorDyn-F as "
                f"{float(core.replace('d', 'e').replace('D', 'e')):g}; write it with 'e'")
    if _NONFINITE_RE.fullmatch(core):
        return f"it is not finite ({moordyn}); every quantity of an input file must be a finite number"
    return f"expected {'an integer' if integer else 'a number'} ({moordyn})"


def read_float(text: str) -> float:
    """A finite float from a field as MoorDyn reads it correctly (see the module docstring).

    Raises
    ------
    NumberSyntaxError
        When MoorDyn would misread the field, or its value is not finite.
    """
    core = _strip_trailing_space(text)
    if _DECIMAL_RE.fullmatch(core):
        value = float(core)
        if not math.isfinite(value):
            raise NumberSyntaxError(text, "it overflows a double (|x| > 1.8e308)")
        return value
    if _HEX_RE.fullmatch(core):
        try:
            value = float.fromhex(core)
        except OverflowError:
            raise NumberSyntaxError(text, "it overflows a double (|x| > 1.8e308)") from None
        return value
    raise NumberSyntaxError(text, _reason(text, integer=False))


def read_int(text: str) -> int:
    """An integer from a field: ASCII digits with an optional sign, and optionally ``.`` and zeros.

    Raises
    ------
    NumberSyntaxError
        For anything ``atoi`` would misread (``20.5``, ``2e1``, ``0x14``, non-ASCII digits ...).
    """
    core = _strip_trailing_space(text)
    if _INT_RE.fullmatch(core):
        return int(core.split(".")[0])
    raise NumberSyntaxError(text, _reason(text, integer=True))


def is_float(text: str) -> bool:
    """True when :func:`read_float` accepts ``text``."""
    try:
        read_float(text)
    except NumberSyntaxError:
        return False
    return True


def looks_numeric(text: str) -> bool:
    """True when MoorDyn-C takes the field for a number rather than a file name.

    MoorDyn decides "number or curve file" for EA, BA and EI by whether the field starts with a number
    (``strtold`` reads a prefix), so ``1.0D9`` or ``5mm_rope.txt`` are numbers to it (1 and 5).
    """
    body = text.lstrip(_C_SPACE)
    m = _C_FLOAT_PREFIX_RE.match(body)
    return m is not None and m.end() > 0
