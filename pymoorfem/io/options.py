"""The OPTIONS section of a MoorDyn input file, as data.

Each option row reads ``value name [free text]``. Names are matched case-insensitively against an
explicit set of aliases per option (no substring matching). The table below holds, for every option
MoorDyn-C v2 knows, its canonical MoorDyn name, aliases, type, unit and default; MoorDyn-F-only
options (which MoorDyn-C only warns about) and pymoorfem's own ``pmf_*`` options live in the same
table, so an input file carrying them stays valid for MoorDyn.

Behaviour, as in MoorDyn:

* an unknown option name draws a ``logging`` warning and is kept in :attr:`Options.unknown`;
* a MoorDyn-F-only option is stored (so :mod:`pymoorfem.io.features` can report it) and draws a warning;
* a repeated option overrides the earlier value, with a warning.

Unlike MoorDyn (``atof``/``atoi`` turn junk into 0), a value that does not parse as its type, or is
out of range, raises :class:`~pymoorfem.errors.InputError` naming the file, line and option.
"""
from __future__ import annotations

import enum
import logging
import math
import re
import types
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping

from pymoorfem.errors import InputError

__all__ = [
    "OptionType",
    "Dialect",
    "Material",
    "OptionSpec",
    "OptionValue",
    "UnknownOption",
    "Options",
    "OPTIONS",
    "lookup",
    "parse_option_value",
    "TIME_SCHEMES",
    "parse_float",
    "spec_by_name",
]

_log = logging.getLogger(__name__)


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


class Material(enum.Enum):
    """Axial material law of the finite-element line (option ``pmf_material``)."""

    MOORDYN = "moordyn"
    """MoorDyn's tension-only law T = EA·(Λ − 1) for Λ > 1, 0 otherwise (Λ: stretch)."""
    SVK = "svk"
    """Saint Venant–Kirchhoff law of the paper (second Piola–Kirchhoff stress ∝ Green strain)."""


_TIME_SCHEME_RE = re.compile(r"^(EULER|LEULER|HEUN|RK2|RK4|AB[234]|LAB[234]|(BEULER|MIDPOINT|ACA|WILSON)\d+)$",
                             re.IGNORECASE)
TIME_SCHEMES = "Euler, LEuler, Heun, RK2, RK4, AB2..4, LAB2..4, BEuler<N>, Midpoint<N>, ACA<N>, Wilson<N>"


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
    """

    name: str
    aliases: frozenset
    kind: OptionType
    default: Any
    unit: str
    doc: str
    dialect: Dialect = Dialect.MOORDYN
    check: Callable[[Any], str | None] | None = None


def _at_least(lo: float, strict: bool = False) -> Callable[[Any], str | None]:
    def check(v):
        ok = v > lo if strict else v >= lo
        return None if ok else (f"a value > {lo}" if strict else f"a value >= {lo}")
    return check


def _between(lo: float, hi: float) -> Callable[[Any], str | None]:
    def check(v):
        return None if lo <= v <= hi else f"a value in [{lo}, {hi}]"
    return check


def _flag(v):
    return None if v in (0, 1) else "0 or 1"


def _currents(v):
    return None if 0 <= v <= 5 else "an integer in 0..5"


def _wavekin(v):
    return None if 0 <= v <= 7 else "an integer in 0..7"


def _spec(name, kind, default, unit, doc, aliases=(), dialect=Dialect.MOORDYN, check=None) -> OptionSpec:
    names = frozenset({name.lower(), *(a.lower() for a in aliases)})
    return OptionSpec(name, names, kind, default, unit, doc, dialect, check)


_I, _F, _S = OptionType.INT, OptionType.FLOAT, OptionType.STRING
_MF, _PM = Dialect.MOORDYN_F, Dialect.PYMOORFEM

OPTIONS: tuple[OptionSpec, ...] = (
    # --- MoorDyn-C v2 (reference §4.5) ---
    _spec("dtM", _F, None, "s", "maximum internal time step; when set, CFL is ignored", ("dt",),
          check=_at_least(0, True)),
    _spec("CFL", _F, 0.5, "-", "target Courant number, used only when dtM is unset", (), check=_at_least(0, True)),
    _spec("tScheme", _S, "RK2", "-", f"time integration scheme ({TIME_SCHEMES})"),
    _spec("g", _F, 9.80665, "m/s^2", "gravitational acceleration", ("gravity",)),
    _spec("rho", _F, 1025.0, "kg/m^3", "water density", ("WtrDnsty",), check=_at_least(0)),
    _spec("WtrDpth", _F, 0.0, "m", "water depth (raised to the deepest point)", ("depth",),
          check=_at_least(0)),
    _spec("kBot", _F, 3.0e6, "Pa/m", "seabed stiffness", ("kb",), check=_at_least(0)),
    _spec("cBot", _F, 3.0e5, "Pa*s/m", "seabed damping", ("cb",), check=_at_least(0)),
    _spec("dtIC", _F, 1.0, "s", "IC convergence window", ("ICdt",), check=_at_least(0)),
    _spec("TmaxIC", _F, 120.0, "s", "maximum IC time", ("ICTmax",), check=_at_least(0)),
    _spec("CdScaleIC", _F, 5.0, "-", "drag scale during dynamic IC", ("ICDfac",), check=_at_least(0)),
    _spec("threshIC", _F, 0.001, "-", "IC convergence threshold", ("ICthresh",), check=_at_least(0)),
    _spec("ICgenDynamic", _I, 0, "-", "0 stationary IC solver, 1 legacy dynamic relaxation", ("genDynamicIC",),
          check=_flag),
    _spec("fileIC", _S, "", "-", "binary state file loaded before the IC solve", ("ICfile",)),
    _spec("WaveKin", _I, 0, "-", "wave kinematics mode 0..7", (), check=_wavekin),
    _spec("dtWave", _F, 0.25, "s", "wave grid time step", (), check=_at_least(0)),
    _spec("Currents", _I, 0, "-", "current mode 0..5", (), check=_currents),
    _spec("UnifyCurrentGrid", _I, 1, "-", "merge the current grid with the wave grid", (), check=_flag),
    _spec("WriteUnits", _I, 1, "-", "write the units row in .out files", (), check=_flag),
    _spec("writeLog", _I, 0, "-", "> 0 writes <base>.log (1 warnings, 2 messages, >= 3 debug)", (),
          check=_at_least(0)),
    _spec("FrictionCoefficient", _F, 0.0, "-", "seabed friction coefficient", (), check=_at_least(0)),
    _spec("FricDamp", _F, 200.0, "-", "seabed friction damping", (), check=_at_least(0)),
    _spec("StatDynFricScale", _F, 1.0, "-", "static/dynamic friction ratio", (), check=_at_least(0)),
    _spec("dtOut", _F, 0.0, "s", "output period (0: every coupling step)", (), check=_at_least(0)),
    _spec("SeafloorFile", _S, "", "-", "3-D bathymetry grid file"),
    _spec("disableOutput", _I, 0, "-", "1 suppresses file and console output", (), check=_flag),
    _spec("disableOutTime", _I, 0, "-", "1 suppresses the console time print", (), check=_flag),
    # --- MoorDyn-F only (MoorDyn-C warns "Unrecognized option") ---
    _spec("WaterKin", _S, "", "-", "MoorDyn-F water kinematics file or SEASTATE", (), _MF),
    _spec("MU_KT", _F, 0.0, "-", "MoorDyn-F transverse seabed friction coefficient", (), _MF, _at_least(0)),
    _spec("MU_KA", _F, 0.0, "-", "MoorDyn-F axial seabed friction coefficient", (), _MF, _at_least(0)),
    _spec("MC", _F, 0.0, "-", "MoorDyn-F static/dynamic friction ratio", (), _MF),
    _spec("inertialF", _I, 0, "-", "MoorDyn-F inertial coupling forces flag", (), _MF),
    _spec("inertialF_rampT", _F, 0.0, "s", "MoorDyn-F inertial force ramp time", (), _MF),
    _spec("OutSwitch", _I, 1, "-", "MoorDyn-F switch for the MD.out file", (), _MF),
    _spec("Echo", _S, "", "-", "MoorDyn-F echo flag", (), _MF),
    # --- pymoorfem's own options ---
    _spec("pmf_order", _I, 2, "-", "Lagrange element order p", (), _PM, _at_least(1)),
    _spec("pmf_elements_per_segment", _I, 1, "-", "finite elements (of order p) per MoorDyn segment", (), _PM,
          _at_least(1)),
    _spec("pmf_rho_inf", _F, 0.0, "-", "generalised-alpha spectral radius at infinite frequency", (), _PM,
          _between(0.0, 1.0)),
    _spec("pmf_material", OptionType.MATERIAL, Material.MOORDYN, "-",
          "axial law: moordyn (EA*(stretch-1), tension only) or svk (Saint Venant-Kirchhoff)", (), _PM),
    _spec("pmf_newton_tol", _F, 1e-8, "-", "relative Newton tolerance", (), _PM, _at_least(0, True)),
    _spec("pmf_newton_maxit", _I, 25, "-", "maximum Newton iterations", (), _PM, _at_least(1)),
    _spec("pmf_dt", _F, 0.0, "s", "internal time step (0: one step per coupling step)", (), _PM, _at_least(0)),
    _spec("pmf_seabed_smoothing", _F, 1e-3, "m", "seabed contact smoothing length", (), _PM, _at_least(0)),
)

_LOOKUP: Mapping[str, OptionSpec] = types.MappingProxyType(
    {alias: spec for spec in OPTIONS for alias in spec.aliases})
_BY_NAME: Mapping[str, OptionSpec] = types.MappingProxyType({spec.name: spec for spec in OPTIONS})
if len(_LOOKUP) != sum(len(s.aliases) for s in OPTIONS):  # pragma: no cover - table consistency
    raise RuntimeError("duplicate option alias in OPTIONS")


def lookup(name: str) -> OptionSpec | None:
    """Option spec for a name or alias (case-insensitive), or None when unknown."""
    return _LOOKUP.get(name.lower())


_FLOAT_RE = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eEdD][+-]?\d+)?$")


def parse_float(text: str) -> float | None:
    """A finite float from ``text`` (Fortran ``D`` exponents accepted), or None."""
    if not _FLOAT_RE.match(text):
        return None
    value = float(text.replace("d", "e").replace("D", "e"))
    return value if math.isfinite(value) else None


def parse_option_value(spec: OptionSpec, text: str, path=None, line: int | None = None):
    """Convert and validate the text of an option value.

    Raises
    ------
    InputError
        When the text is not of the option's type or is out of range (names file, line and option).
    """
    def bad(expected):
        return InputError(f"invalid value {text!r} for option {spec.name}: expected {expected}",
                          path=path, line=line, field=spec.name)

    if spec.kind is OptionType.STRING:
        value: Any = text
    elif spec.kind is OptionType.MATERIAL:
        try:
            value = Material(text.lower())
        except ValueError:
            raise bad(" or ".join(m.value for m in Material)) from None
    else:
        number = parse_float(text)
        if number is None:
            raise bad("an integer" if spec.kind is OptionType.INT else "a number")
        if spec.kind is OptionType.INT:
            if number != int(number):
                raise bad("an integer")
            value = int(number)
        else:
            value = number
    if spec.check is not None:
        problem = spec.check(value)
        if problem is not None:
            raise bad(problem)
    if spec.name == "tScheme" and not _TIME_SCHEME_RE.match(value):
        _log.warning("%s:%s: unknown time scheme %r (MoorDyn falls back to RK2; expected one of %s)",
                     path, line, value, TIME_SCHEMES)
    return value


@dataclass(frozen=True)
class OptionValue:
    """An option given in the file.

    Attributes
    ----------
    spec : OptionSpec
    value : Any
        Converted value (SI units as in the table).
    text : str
        The value exactly as written (quotes removed).
    name_as_typed : str
    line : int
        1-based line number in the input file.
    """

    spec: OptionSpec
    value: Any
    text: str
    name_as_typed: str
    line: int


@dataclass(frozen=True)
class UnknownOption:
    """An option row whose name is not in the table (MoorDyn warns and ignores it)."""

    name: str
    text: str
    line: int


@dataclass(frozen=True)
class Options:
    """The options of one input file: the values given, with the defaults of everything else.

    ``options["kBot"]``, ``options["kb"]`` and ``options.get("KBOT")`` all give the same value (the
    given one, else the default). ``options.given`` maps canonical names to :class:`OptionValue`
    (with the file line); ``options.is_set(name)`` tells whether the file sets it.
    """

    given: Mapping[str, OptionValue] = field(default_factory=lambda: types.MappingProxyType({}))
    unknown: tuple[UnknownOption, ...] = ()

    def _spec(self, name: str) -> OptionSpec:
        spec = lookup(name)
        if spec is None:
            raise KeyError(f"unknown option {name!r}")
        return spec

    def __getitem__(self, name: str):
        spec = self._spec(name)
        given = self.given.get(spec.name)
        return spec.default if given is None else given.value

    def get(self, name: str, default=None):
        """Value of an option (given or table default); ``default`` only for names not in the table."""
        if lookup(name) is None:
            return default
        return self[name]

    def is_set(self, name: str) -> bool:
        """True when the input file sets this option (under any alias)."""
        return self._spec(name).name in self.given

    def line_of(self, name: str) -> int | None:
        """Input-file line that sets the option, or None."""
        given = self.given.get(self._spec(name).name)
        return None if given is None else given.line

    def as_dict(self) -> dict[str, Any]:
        """Canonical name → value for every option in the table."""
        return {spec.name: self[spec.name] for spec in OPTIONS}

    # typed accessors for the pymoorfem options (what the system builder needs)
    @property
    def pmf_order(self) -> int:
        return self["pmf_order"]

    @property
    def pmf_elements_per_segment(self) -> int:
        return self["pmf_elements_per_segment"]

    @property
    def pmf_rho_inf(self) -> float:
        return self["pmf_rho_inf"]

    @property
    def pmf_material(self) -> Material:
        return self["pmf_material"]

    @property
    def pmf_newton_tol(self) -> float:
        return self["pmf_newton_tol"]

    @property
    def pmf_newton_maxit(self) -> int:
        return self["pmf_newton_maxit"]

    @property
    def pmf_dt(self) -> float:
        return self["pmf_dt"]

    @property
    def pmf_seabed_smoothing(self) -> float:
        return self["pmf_seabed_smoothing"]


def spec_by_name(name: str) -> OptionSpec:
    """The spec with this canonical name (KeyError otherwise)."""
    return _BY_NAME[name]
