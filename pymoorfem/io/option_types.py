"""The vocabulary of the option table (:data:`pymoorfem.io.options.OPTIONS`): an option's type, dialect and
support (:class:`OptionType`, :class:`Dialect`, :class:`Support`), the material law it may name
(:class:`Material`), one table row (:class:`OptionSpec`) and the range checks rows carry.
"""
from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Any, Callable

__all__ = ["OptionType", "Dialect", "Support", "Material", "OptionSpec",
           "at_least", "between", "flag", "current_mode", "wave_kin_mode"]


class OptionType(enum.Enum):
    """Value type of an option."""

    INT = "int"
    FLOAT = "float"
    STRING = "string"
    MATERIAL = "material"


class Dialect(enum.Enum):
    """Who defines an option."""

    MOORDYN = "MoorDyn-C"
    MOORDYN_F = "MoorDyn-F only"
    PYMOORFEM = "pymoorfem"


class Support(enum.Enum):
    """How pymoorfem treats an option."""

    HONOURED = "honoured"
    """The value reaches the model and the system acts on it as MoorDyn does."""
    CHECKED = "checked"
    """Only the values the model supports are accepted; the system builder refuses any other."""
    NOT_HONOURED = "not honoured"
    """Accepted, but the value has no effect: a warning names file:line, and Options.not_honoured lists it."""


class Material(enum.Enum):
    """Axial material law of the finite-element line (option ``pmf_material``)."""

    MOORDYN = "moordyn"
    """MoorDyn's tension-only law T = EA·(Λ − 1) for Λ > 1, 0 otherwise (Λ: stretch)."""
    SVK = "svk"
    """Saint Venant–Kirchhoff law of the paper (second Piola–Kirchhoff stress ∝ Green strain)."""


@dataclass(frozen=True)
class OptionSpec:
    """One row of the option table.

    Attributes
    ----------
    name : str
        Canonical name (MoorDyn's spelling, or ``pmf_*``).
    aliases : frozenset of str
        Every accepted spelling, lower case, including ``name.lower()``.
    kind : OptionType
        Value type.
    default : Any
        Value when the option is absent (``None`` means "unset", e.g. ``dtM``).
    unit : str
        SI unit, ``"-"`` for dimensionless or flags.
    doc : str
        One-line meaning.
    dialect : Dialect
        MoorDyn-C, MoorDyn-F only, or pymoorfem.
    check : callable or None
        ``check(value) -> str | None``: returns a description of the valid range when the value is invalid.
    support : Support
        How pymoorfem treats the option.
    note : str
        For CHECKED and NOT_HONOURED options: what pymoorfem does instead.
    agrees : callable or None
        For NOT_HONOURED options: ``agrees(value)`` is True for the values whose MoorDyn meaning pymoorfem's
        behaviour already matches (``writeLog 0``: no log file), which draw no warning.
    f_aliases : frozenset of str
        The spellings (lower case) only MoorDyn-F reads; MoorDyn-C ignores them.
    """

    name: str
    aliases: frozenset
    kind: OptionType
    default: Any
    unit: str
    doc: str
    dialect: Dialect = Dialect.MOORDYN
    check: Callable[[Any], str | None] | None = None
    support: Support = Support.HONOURED
    note: str = ""
    agrees: Callable[[Any], bool] | None = None
    f_aliases: frozenset = frozenset()


def at_least(lo: float, strict: bool = False) -> Callable[[Any], str | None]:
    """The check of a value >= ``lo`` (> ``lo`` when ``strict``)."""
    def check(v):
        ok = v > lo if strict else v >= lo
        return None if ok else (f"a value > {lo}" if strict else f"a value >= {lo}")
    return check


def between(lo: float, hi: float) -> Callable[[Any], str | None]:
    """The check of a value in [``lo``, ``hi``]."""
    def check(v):
        return None if lo <= v <= hi else f"a value in [{lo}, {hi}]"
    return check


def flag(v):
    """The check of a 0/1 flag."""
    return None if v in (0, 1) else "0 or 1"


def current_mode(v):
    """The check of MoorDyn's ``Currents`` mode."""
    return None if 0 <= v <= 5 else "an integer in 0..5"


def wave_kin_mode(v):
    """The check of MoorDyn's ``WaveKin`` mode."""
    return None if 0 <= v <= 7 else "an integer in 0..7"
