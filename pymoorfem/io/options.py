"""The OPTIONS section of a MoorDyn input file, as data.

Each option row reads ``value name [free text]``. Names are matched case-insensitively (ASCII case
folding, as MoorDyn-C v2.7 and MoorDyn-F do) against an explicit set of spellings per option. The
table :data:`OPTIONS` holds every option MoorDyn-C v2.7 or MoorDyn-F (OpenFAST) reads, and
pymoorfem's own ``pmf_*`` options, with canonical name, aliases, type, unit, default and meaning.
Where the two MoorDyn codes name the same quantity differently, the names are aliases of one option
(MoorDyn-F's ``rhoW``, ``WaterDepth``/``depth``, ``CV`` and ``MC`` are MoorDyn-C's ``rho``,
``WtrDpth``, ``FricDamp`` and ``StatDynFricScale``), so the value reaches the model under the
canonical name the system reads (``options["rho"]``).

Every option says how pymoorfem treats it (:class:`Support`): honoured (the system acts on the value),
checked (only the values the model supports are accepted; the system builder refuses others as an
unsupported feature) or not honoured (accepted, but the value has no effect). An option that is not
honoured draws a warning naming file:line when the file sets it to a value whose MoorDyn meaning
pymoorfem does not reproduce, and is listed in :attr:`Options.not_honoured`, so no setting that changes
MoorDyn's physics is silently ignored.

Dialects: a MoorDyn-F spelling or option draws a warning that MoorDyn-C does not read it (the file
then describes two systems: MoorDyn-C keeps its default). A MoorDyn-F file takes ``g``, ``rho`` and
``WtrDpth`` from its host (OpenFAST or the MoorDyn-F driver file) when it does not set them; pymoorfem
cannot know the host's values and uses MoorDyn-C's defaults, and says so (also in ``not_honoured``).

As in MoorDyn, an unknown option name draws a warning (kept in :attr:`Options.unknown`) and a repeated
option overrides the earlier value, with a warning. :func:`pymoorfem.io.option_rows.read_options` turns
the rows of a file into :class:`Options` with these warnings and notes. Unlike MoorDyn (``atof`` turns
junk into 0), a value that is not a number as :mod:`pymoorfem.io.numbers` reads it, or is out of range,
raises :class:`~pymoorfem.errors.InputError` naming the file, line and option.

The table's vocabulary (:class:`OptionType`, :class:`Dialect`, :class:`Support`, :class:`Material`,
:class:`OptionSpec` and the range checks) is :mod:`pymoorfem.io.option_types`, whose names this module also
gives.
"""
from __future__ import annotations

import logging
import types
from dataclasses import dataclass, field
from typing import Any, Mapping

from pymoorfem.errors import InputError
from pymoorfem.io.lexer import ascii_lower
from pymoorfem.io.numbers import NumberSyntaxError, is_float, read_float, read_int
from pymoorfem.io.option_types import (Dialect, Material, OptionSpec, OptionType, Support, at_least, between,
                                       current_mode, flag, wave_kin_mode)
from pymoorfem.io.time_schemes import TIME_SCHEMES, parse_time_scheme
from pymoorfem.limits import MAX_DENSITY, MAX_ELEMENT_ORDER, MAX_GRAVITY, STATIC_WALL_TIME

__all__ = [
    "OptionType", "Dialect", "Support", "Material", "OptionSpec", "OptionValue", "UnknownOption", "OptionNote",
    "Options", "OPTIONS", "MOORDYN_F_NAMES", "lookup", "parse_option_value", "TIME_SCHEMES",
    "parse_float", "spec_by_name", "is_bathymetry_file_name",
]

_log = logging.getLogger(__name__)


def _spec(name, kind, default, unit, doc, aliases=(), dialect=Dialect.MOORDYN, check=None, *,
          support=Support.HONOURED, note="", agrees=None, f_aliases=()) -> OptionSpec:
    """One row of :data:`OPTIONS` (the table's shorthand): every spelling lower-cased into ``aliases``."""
    f_names = frozenset(a.lower() for a in f_aliases)
    names = frozenset({name.lower(), *(a.lower() for a in aliases)}) | f_names
    return OptionSpec(name, names, kind, default, unit, doc, dialect, check, support, note, agrees, f_names)


_I, _F, _S = OptionType.INT, OptionType.FLOAT, OptionType.STRING
_MF, _PM = Dialect.MOORDYN_F, Dialect.PYMOORFEM
_NO, _CHK = Support.NOT_HONOURED, Support.CHECKED
_IMPLICIT = ("pymoorfem integrates with its implicit generalised-alpha scheme: fixed steps (one per coupling "
             "step, or pmf_dt) or the steps its error control chooses (pmf_time_tol)")
_IC = "MoorDyn's dynamic-relaxation setting; pymoorfem solves the static equilibrium with Newton instead"
_REFUSED = "any other value is refused when the system is built (unsupported feature)"

OPTIONS: tuple[OptionSpec, ...] = (
    # --- MoorDyn-C v2.7 (reference §4.5); the MoorDyn-F spellings of the same quantity are aliases ---
    _spec("dtM", _F, None, "s", "maximum internal time step; when set, CFL is ignored", ("dt",),
          check=at_least(0, True), support=_NO,
          note="MoorDyn's explicit-scheme step, set for its stability; pymoorfem's implicit scheme takes one step "
               "per coupling step, or the steps its error control chooses (pmf_time_tol), or pmf_dt, or the step "
               "a host sets with MoorDyn_SetDt/SetCFL"),
    _spec("CFL", _F, 0.5, "-", "target Courant number, used only when dtM is unset", (), check=at_least(0, True),
          support=_NO,
          note="MoorDyn's stability target for its explicit step; pymoorfem reports the CFL of its own internal "
               "step (MoorDyn_GetCFL) and a host's MoorDyn_SetCFL sets that step"),
    _spec("tScheme", _S, "RK2", "-", f"time integration scheme ({TIME_SCHEMES})", support=_NO,
          note=f"{_IMPLICIT}, whatever tScheme names"),
    _spec("g", _F, 9.80665, "m/s^2", "gravitational acceleration", ("gravity",), check=between(0, MAX_GRAVITY)),
    _spec("rho", _F, 1025.0, "kg/m^3", "water density", ("WtrDnsty",), check=between(0, MAX_DENSITY),
          f_aliases=("rhoW",)),
    _spec("WtrDpth", _F, 0.0, "m", "water depth (raised to the deepest point); MoorDyn-F: or a bathymetry file", check=at_least(0),
          f_aliases=("WaterDepth", "depth")),
    _spec("kBot", _F, 3.0e6, "Pa/m", "seabed stiffness", ("kb",), check=at_least(0)),
    _spec("cBot", _F, 3.0e5, "Pa*s/m", "seabed damping", ("cb",), check=at_least(0)),
    _spec("dtIC", _F, 1.0, "s", "IC convergence window (MoorDyn-F default 2); 0 skips the IC", ("ICdt",),
          check=at_least(0), support=_NO,
          note=f"{_IC} (dtIC only sets the step of its dynamic-relaxation fallback; 0 skips the static solve, "
               f"as MoorDyn's IC loop then runs for no time)"),
    _spec("TmaxIC", _F, 120.0, "s", "maximum IC time (MoorDyn-F default 60); 0 skips the IC", ("ICTmax",),
          check=at_least(0), note="0 skips the static solve, as in MoorDyn; otherwise it bounds the "
                                   "dynamic-relaxation fallback of the static solve"),
    _spec("CdScaleIC", _F, 5.0, "-", "drag scale during dynamic IC (MoorDyn-F default 4)", ("ICDfac",),
          check=at_least(0), support=_NO, note=_IC),
    _spec("threshIC", _F, 0.001, "-", "IC convergence threshold (MoorDyn-F default 0.01)", ("ICthresh",),
          check=at_least(0), support=_NO, note=f"{_IC}, converged to its own tolerance"),
    _spec("ICgenDynamic", _I, 0, "-", "0 stationary IC solver, 1 legacy dynamic relaxation", ("genDynamicIC",),
          check=flag, support=_NO, note=_IC, agrees=lambda v: v == 0),
    _spec("fileIC", _S, "", "-", "binary state file loaded before the IC solve", ("ICfile",), support=_NO,
          note="the state file is not loaded; pymoorfem computes its own static equilibrium",
          agrees=lambda v: not v),
    _spec("WaveKin", _I, 0, "-", "wave kinematics mode 0..7", (), check=wave_kin_mode, support=_CHK,
          note="every mode but 6 (MoorDyn-C defines no file for a kinematics grid); 6 is refused when the system "
               "is built (unsupported feature)"),
    _spec("dtWave", _F, 0.25, "s", "wave grid time step", (), check=at_least(0)),
    _spec("WaveKin_rampT", _F, 0.0, "s", "ramp time of the wave kinematics (0: no ramp)", (), check=at_least(0),
          support=_NO, note="the wave kinematics are not ramped (as MoorDyn-C 2.7 computes them)",
          agrees=lambda v: v == 0),
    _spec("Currents", _I, 0, "-", "current mode 0..5", (), check=current_mode),
    _spec("UnifyCurrentGrid", _I, 1, "-", "merge the current grid with the wave grid", (), check=flag),
    _spec("WriteUnits", _I, 1, "-", "write the units row in .out files", (), check=flag),
    _spec("writeLog", _I, 0, "-", "> 0 writes <base>.log (1 warnings, 2 messages, >= 3 debug; MoorDyn-F "
          "default -1)", (), support=_NO, agrees=lambda v: v <= 0,
          note="no <base>.log file is written; pymoorfem reports through Python's logging"),
    _spec("FrictionCoefficient", _F, 0.0, "-", "seabed friction coefficient", (), check=at_least(0)),
    _spec("FricDamp", _F, 200.0, "-", "seabed friction damping", (), check=at_least(0), f_aliases=("CV",)),
    _spec("StatDynFricScale", _F, 1.0, "-", "static/dynamic friction ratio", (), check=at_least(0),
          f_aliases=("MC",), support=_CHK, note="any positive ratio is modelled when there is friction; 0 is refused"),
    _spec("dtOut", _F, 0.0, "s", "output period (0: every coupling step)", (), check=at_least(0)),
    _spec("SeafloorFile", _S, "", "-", "3-D bathymetry grid file"),
    _spec("disableOutput", _I, 0, "-", "1 suppresses file and console output", (), check=flag),
    _spec("disableOutTime", _I, 0, "-", "1 suppresses the console time print", (), check=flag,
          note="pymoorfem never prints the time to the console"),
    # --- MoorDyn-F only (MoorDyn-C warns "Unrecognized option") ---
    _spec("WaterKin", _S, "", "-", "MoorDyn-F water kinematics file or SEASTATE", (), _MF, support=_CHK,
          note="SEASTATE (the host's kinematics) and files with WaveKinMod 0 and CurrentMod 0 or 1 are modelled; "
               f"{_REFUSED}"),
    # MU_KT/MU_KA: MoorDyn-F's friction of the transverse and axial parts of the velocity along the seabed
    # (with CV = FricDamp, MC = StatDynFricScale); the builder refuses them with FrictionCoefficient > 0
    _spec("MU_KT", _F, 0.0, "-", "MoorDyn-F transverse seabed friction coefficient", (), _MF, at_least(0)),
    _spec("MU_KA", _F, 0.0, "-", "MoorDyn-F axial seabed friction coefficient", (), _MF, at_least(0)),
    _spec("inertialF", _I, 0, "-", "MoorDyn-F: include inertial terms in coupled-object forces (0, 1, 2 ramped)",
          (), _MF, between(0, 2), support=_NO, note="the coupled forces are MoorDyn-C's"),
    _spec("inertialF_rampT", _F, 30.0, "s", "MoorDyn-F ramp time of the inertial forces (inertialF = 2)", (), _MF,
          at_least(0), support=_NO, note="the coupled forces are MoorDyn-C's"),
    _spec("OutSwitch", _I, 1, "-", "MoorDyn-F: 0 suppresses the MD.out main output file", (), _MF, flag,
          support=_NO, agrees=lambda v: v == 1, note="the main .out file is written, as MoorDyn-C does"),
    _spec("Echo", _S, "", "-", "MoorDyn-F echo flag (MoorDyn-F ignores it too)", (), _MF, support=_NO,
          agrees=lambda v: True, note="the input is not echoed; MoorDyn-F ignores Echo too"),
    # --- pymoorfem's own options ---
    _spec("pmf_order", _I, 2, "-", "Lagrange element order p", (), _PM, between(1, MAX_ELEMENT_ORDER)),
    _spec("pmf_elements_per_segment", _I, 1, "-", "finite elements (of order p) per MoorDyn segment", (), _PM,
          at_least(1)),
    _spec("pmf_rho_inf", _F, 0.0, "-", "generalised-alpha spectral radius at infinite frequency", (), _PM,
          between(0.0, 1.0)),
    _spec("pmf_material", OptionType.MATERIAL, Material.MOORDYN, "-",
          "axial law: moordyn (EA*(stretch-1), tension only) or svk (Saint Venant-Kirchhoff)", (), _PM),
    _spec("pmf_newton_tol", _F, 1e-8, "-", "relative Newton tolerance", (), _PM, at_least(0, True)),
    _spec("pmf_newton_maxit", _I, 25, "-", "maximum Newton iterations", (), _PM, at_least(1)),
    _spec("pmf_dt", _F, 0.0, "s", "fixed internal time step, overriding dtM and CFL: a coupling step is split "
          "into equal steps no longer than it (0: the steps pmf_time_tol asks for)", (), _PM, at_least(0)),
    _spec("pmf_time_tol", _F, 0.0, "-", "time-step error tolerance: the estimated error of the line-end "
          "forces, as a fraction of their range, e.g. 1e-3 (0, the default: fixed steps, pmf_dt or one per "
          "coupling step, whose error is reported)", (), _PM,
          at_least(0)),
    _spec("pmf_seabed_smoothing", _F, 1e-3, "m", "seabed contact smoothing length", (), _PM, at_least(0)),
    _spec("pmf_seabed_contact", _S, "normal", "-", "contact with a sloped 3-D seabed: along its normal (normal, "
          "MoorDyn-F) or vertical (vertical, MoorDyn-C)", (), _PM,
          lambda v: None if v.lower() in ("normal", "vertical") else "normal or vertical"),
    _spec("pmf_static_wall_time", _F, STATIC_WALL_TIME, "s", "wall-time limit of the static solve of Init", (),
          _PM, at_least(0, True)),
)

_LOOKUP: Mapping[str, OptionSpec] = types.MappingProxyType(
    {alias: spec for spec in OPTIONS for alias in spec.aliases})
_BY_NAME: Mapping[str, OptionSpec] = types.MappingProxyType({spec.name: spec for spec in OPTIONS})
if len(_LOOKUP) != sum(len(s.aliases) for s in OPTIONS):  # pragma: no cover - table consistency
    raise RuntimeError("duplicate option alias in OPTIONS")

#: every option spelling MoorDyn-F (OpenFAST, MoorDyn.f90) reads; it warns about any other and ignores it
MOORDYN_F_NAMES = frozenset({
    "writelog", "dtm", "g", "rhow", "rho", "wtrdpth", "depth", "waterdepth", "kbot", "kb", "cbot", "cb", "dtic",
    "tmaxic", "cdscaleic", "threshic", "waterkin", "dtout", "mu_kt", "mu_ka", "mc", "cv", "inertialf",
    "inertialf_rampt", "outswitch"})


def lookup(name: str) -> OptionSpec | None:
    """Option spec for a name or alias (ASCII case-insensitive, as MoorDyn), or None when unknown."""
    return _LOOKUP.get(ascii_lower(name)) if name.isascii() else None


def parse_float(text: str) -> float | None:
    """A finite float from ``text`` as :func:`pymoorfem.io.numbers.read_float` reads it, or None."""
    return read_float(text) if is_float(text) else None


def _number(spec: OptionSpec, text: str) -> int | float:
    """The number of an INT or FLOAT option; raises NumberSyntaxError."""
    if spec.kind is OptionType.INT:
        return read_int(text)
    if spec.name == "WtrDpth" and is_bathymetry_file_name(text):
        return 0.0   # MoorDyn-F's bathymetry file (pymoorfem.io.water_inputs reads it; the text keeps its name)
    return read_float(text)


_NOT_A_NUMBER = frozenset("abcdfghijklmnopqrstuvwxyzABCDFGHIJKLMNOPQRSTUVWXYZ")


_FLOAT_WORDS = frozenset({"inf", "infinity", "nan"})


def is_bathymetry_file_name(text: str) -> bool:
    """MoorDyn-F's reading of a ``WtrDpth`` value: a bathymetry file name when the text holds a letter
    other than ``e``/``E`` (and is not a word for a non-finite number, refused as one), otherwise a
    depth [m]."""
    word = text.strip().strip('"')
    return not _NOT_A_NUMBER.isdisjoint(word) and word.lstrip("+-").lower() not in _FLOAT_WORDS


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
        try:
            value = _number(spec, text)
        except NumberSyntaxError as exc:
            kind = "an integer" if spec.kind is OptionType.INT else "a number"
            raise bad(f"{kind}; {exc.reason}") from None
    if spec.check is not None:
        problem = spec.check(value)
        if problem is not None:
            raise bad(problem)
    if spec.name == "tScheme":
        try:
            parse_time_scheme(value)
        except ValueError:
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
class OptionNote:
    """An option whose MoorDyn meaning pymoorfem does not reproduce.

    Attributes
    ----------
    name : str
        Canonical option name.
    path : str
        The input file.
    line : int or None
        The line setting it; None when the note is about an option the file does not set (a MoorDyn-F
        host default).
    text : str
        The value as written ("" when not set).
    reason : str
        What pymoorfem does instead.
    """

    name: str
    path: str
    line: int | None
    text: str
    reason: str

    def __str__(self) -> str:
        where = self.path if self.line is None else f"{self.path}:{self.line}"
        what = f"option {self.name} = {self.text}" if self.line is not None else f"option {self.name} (not set)"
        return f"{where}: {what} is not honoured: {self.reason}"


@dataclass(frozen=True)
class Options:
    """The options of one input file: the values given, with the defaults of everything else.

    ``options["kBot"]``, ``options["kb"]`` and ``options.get("KBOT")`` all give the same value (the
    given one, else the default). ``options.given`` maps canonical names to :class:`OptionValue`
    (with the file line); ``options.is_set(name)`` tells whether the file sets it;
    ``options.not_honoured`` lists the settings pymoorfem accepts but does not act on (each already
    logged once as a warning by the reader).
    """

    given: Mapping[str, OptionValue] = field(default_factory=lambda: types.MappingProxyType({}))
    unknown: tuple[UnknownOption, ...] = ()
    not_honoured: tuple[OptionNote, ...] = ()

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
    def pmf_time_tol(self) -> float:
        return self["pmf_time_tol"]

    @property
    def pmf_seabed_smoothing(self) -> float:
        return self["pmf_seabed_smoothing"]

    @property
    def pmf_vertical_seabed_contact(self) -> bool:
        """MoorDyn-C's vertical contact on a sloped seabed (``pmf_seabed_contact vertical``)."""
        return self["pmf_seabed_contact"].lower() == "vertical"

    @property
    def pmf_static_wall_time(self) -> float:
        return self["pmf_static_wall_time"]


def spec_by_name(name: str) -> OptionSpec:
    """The spec with this canonical name (KeyError otherwise)."""
    return _BY_NAME[name]
