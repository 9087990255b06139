"""The Python side of pymoorfem's co-simulation FMUs (FMI 2.0 and 3.0), built by :mod:`pymoorfem.abi.fmu_build`.

An FMU wraps one mooring system read from a MoorDyn input file (shipped in the FMU's
``resources/``).  Its binary is a cffi-embedded library (``capi/fmu/``): every FMI function is a
small C function that starts the embedded interpreter if needed (``capi/embed_common.c``), checks
the instance pointer and calls one ``extern "Python"`` callback ``_pmf_*`` declared in
``capi/fmu/callbacks.h``.  :func:`bind` attaches the implementations below to those callbacks.  No
exception ever crosses the ABI: each callback catches everything, logs it through the host's
logger and returns an FMI status (0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal; same numbers in
FMI 2 and 3).

Variables (single source of truth)
----------------------------------
:func:`variables` computes the variable list from the parsed :class:`~pymoorfem.io.model.Model`.
The build writes ``modelDescription.xml`` from it, and the binary recomputes it at instantiation
from the input file in ``resources/``; the instantiation token (:func:`token`, the FMI 2 GUID) is a
hash of that list, so an XML, a binary and resources that do not belong together are refused.

* value reference 0: ``time`` (FMI 3 only: the independent variable);
* inputs, in MoorDyn's coupled-DOF order (bodies, then points, each in file order):
  positions ``body<i>_x, _y, _z, _roll, _pitch, _yaw`` (m, rad; start = the file's values) and
  ``point<j>_x, _y, _z``; then the velocities ``body<i>_vx … _vyaw``, ``point<j>_vx …`` (start 0);
* outputs: the load of the mooring on each coupled DOF, ``body<i>_fx, _fy, _fz, _mroll, _mpitch,
  _myaw``, ``point<j>_fx, _fy, _fz`` (N, N·m, global frame), then ``line<k>_fairlead_tension`` and
  ``line<k>_anchor_tension`` for every line (N);
* parameters: every pymoorfem option of the option table (:data:`pymoorfem.io.options.OPTIONS`,
  dialect ``pymoorfem``), start = the file's value or the table default, checked with the table's
  own range check when set.  ``pmf_material`` is a String parameter.

Coupling semantics (MoorDyn's, ``moordyn-reference.md`` §1.5)
-------------------------------------------------------------
* The system is created and initialised when initialisation mode is left (or when an output is
  read during initialisation mode): ``Create(input)``, ``SetOption(s, name, value)`` for each
  parameter whose value differs from the file's, ``Init(s, x, xd)`` with the current inputs, then
  ``Step(s, x, xd, t0, 0)`` for the initial loads.
* ``DoStep(t, h)``: ``f = Step(s, x, xd, t, h)`` with x, xd the inputs as set before the call (the
  state at the start of the interval; MoorDyn moves the coupled objects with xd), then the outputs
  are refreshed: f, ``GetLineFairTen(line)`` and ``|GetLineNodeTen(line, 0)|``.  The FMU's time
  becomes t + h.
* A backend exception during a step returns Error with the message (and, for unexpected
  exceptions, the traceback) in the log; the instance then refuses further steps until
  ``SetFMUstate`` or ``Reset``.
* FMU state: ``GetFMUstate`` snapshots the backend's ``Serialize(s)`` plus the FMU's own values
  (time, every variable, mode); ``SetFMUstate`` restores it with ``Deserialize`` (re-creating the
  system first if it is missing or was created with other parameters).  A serialized state is
  ``b"PMFFMUS1"``, the token, then the snapshot in a fixed binary layout (no pickle, no JSON).

Backend
-------
A module with the functions of the ``moordyn`` PyPI package: ``pymoorfem.moordyn`` unless
``$PYMOORFEM_FMU_BACKEND`` names another importable module or a ``.py`` file; ``$PYMOORFEM_FMU_PATH``
(``os.pathsep``-separated) is put in front of ``sys.path`` by the binary's start-up code.  Used:
``Create, NCoupledDOF, Init, Step, Close, GetNumberLines, GetLine, GetLineFairTen,
GetLineNodeTen, Serialize, Deserialize``, optionally ``SetOption(s, name, value)`` (``value`` as
:class:`~pymoorfem.io.options.Options` gives it: int, float or
:class:`~pymoorfem.io.options.Material`) and ``Init_NoIC`` (used before ``Deserialize`` when a
state is restored into a fresh system).
"""
from __future__ import annotations

import enum
import functools
import hashlib
import importlib
import importlib.util
import itertools
import math
import os
import struct
import sys
import traceback
import urllib.parse
import urllib.request
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pymoorfem.errors import PymoorfemError, UnsupportedFeatureError
from pymoorfem.io.model import BodyKind, Model, PointKind, RodKind
from pymoorfem.system.dofmap import CoupledLayout
from pymoorfem.io.options import OPTIONS, Dialect, Material, OptionSpec, OptionType

__all__ = ["Variable", "Causality", "variables", "coupled_dof_names", "parameter_specs", "token",
           "bind", "Binding", "Status", "FmuError", "BACKEND_ENV", "PATH_ENV", "DEFAULT_BACKEND",
           "LOG_CATEGORIES", "STATE_MAGIC", "load_backend"]

BACKEND_ENV = "PYMOORFEM_FMU_BACKEND"
PATH_ENV = "PYMOORFEM_FMU_PATH"
DEFAULT_BACKEND = "pymoorfem.moordyn"
STATE_MAGIC = b"PMFFMUS1"

#: Log categories declared in modelDescription.xml (and accepted by SetDebugLogging).
LOG_CATEGORIES = {
    "logStatusWarning": "warnings",
    "logStatusError": "errors (always reported)",
    "logStatusFatal": "fatal errors (always reported)",
    "logEvents": "life-cycle calls: instantiation, initialisation, system creation, state restore",
}


class Status(enum.IntEnum):
    """FMI status values (identical in FMI 2 and FMI 3)."""

    OK = 0
    WARNING = 1
    DISCARD = 2
    ERROR = 3
    FATAL = 4


class FmuError(Exception):
    """An error detected by the FMU layer; ``status`` is what the FMI call returns."""

    def __init__(self, message: str, status: Status = Status.ERROR):
        self.status = Status(status)
        super().__init__(message)


# ================================================================================== variables
class Causality(str, enum.Enum):
    INDEPENDENT = "independent"
    INPUT = "input"
    OUTPUT = "output"
    PARAMETER = "parameter"


@dataclass(frozen=True)
class Variable:
    """One FMU variable.

    ``type`` is ``"Real"``, ``"Integer"`` or ``"String"`` (FMI 3: Float64, Int32, String).
    ``role`` says where the value lives: ``"time"``, ``"x"`` / ``"xd"`` (coupled position /
    velocity ``index``), ``"f"`` (load ``index``), ``"fairlead"`` / ``"anchor"`` (line ``index``,
    0-based) or ``"option"`` (the option ``option``).
    """

    name: str
    vr: int
    type: str
    causality: Causality
    variability: str
    start: Any
    unit: str | None
    description: str
    role: str
    index: int = -1
    option: str | None = None

    @property
    def initial(self) -> str | None:
        if self.causality is Causality.OUTPUT:
            return "calculated"
        if self.causality is Causality.PARAMETER:
            return "exact"
        return None


_BODY_POS = (("x", "m", "surge position"), ("y", "m", "sway position"), ("z", "m", "heave position"),
             ("roll", "rad", "roll angle"), ("pitch", "rad", "pitch angle"), ("yaw", "rad", "yaw angle"))
_BODY_VEL = (("vx", "m/s", "surge velocity"), ("vy", "m/s", "sway velocity"), ("vz", "m/s", "heave velocity"),
             ("vroll", "rad/s", "roll rate"), ("vpitch", "rad/s", "pitch rate"), ("vyaw", "rad/s", "yaw rate"))
_BODY_LOAD = (("fx", "N", "force x"), ("fy", "N", "force y"), ("fz", "N", "force z"),
              ("mroll", "N.m", "moment about x"), ("mpitch", "N.m", "moment about y"),
              ("myaw", "N.m", "moment about z"))
_UNITS = {"m": "m", "s": "s", "-": None}


def _coupled_objects(model: Model) -> list[tuple[str, int, tuple[float, ...]]]:
    """(prefix, number of DOFs, start positions) of each coupled object, in MoorDyn's DOF order
    (:class:`pymoorfem.system.dofmap.CoupledLayout`)."""
    for r in model.rods:
        if r.kind in (RodKind.COUPLED, RodKind.COUPLED_PINNED):
            raise UnsupportedFeatureError("coupled rods in an FMU", model.path, r.line,
                                          detail=f"rod {r.id} is {r.kind.value}")
    return [(f"{o.kind.value}{o.id}", o.size, o.start) for o in CoupledLayout.from_model(model).objects]


def coupled_dof_names(model: Model) -> list[str]:
    """The position input names, in coupled-DOF order (``body1_x`` … ``point6_z``)."""
    return CoupledLayout.from_model(model).names


def parameter_specs() -> tuple[OptionSpec, ...]:
    """The options exposed as FMU parameters: pymoorfem's own rows of the option table."""
    return tuple(s for s in OPTIONS if s.dialect is Dialect.PYMOORFEM)


def _option_start(spec: OptionSpec, value) -> Any:
    if spec.kind is OptionType.MATERIAL:
        return value.value if isinstance(value, Material) else str(value)
    if spec.kind is OptionType.INT:
        return int(value)
    if spec.kind is OptionType.FLOAT:
        return float(value)
    return str(value)


_FMI_TYPE = {OptionType.INT: "Integer", OptionType.FLOAT: "Real", OptionType.MATERIAL: "String",
             OptionType.STRING: "String"}


def variables(model: Model) -> tuple[Variable, ...]:
    """Every variable of the FMU of ``model``, ordered by value reference (vr 0 is ``time``)."""
    objs = _coupled_objects(model)
    out = [Variable("time", 0, "Real", Causality.INDEPENDENT, "continuous", None, "s",
                    "simulation time", "time")]
    vr = itertools.count(1)
    dof = 0
    for prefix, n, start in objs:
        for j in range(n):
            name, unit, what = _BODY_POS[j]
            out.append(Variable(f"{prefix}_{name}", next(vr), "Real", Causality.INPUT, "continuous",
                                start[j], unit, f"{prefix} {what} (global frame)", "x", dof))
            dof += 1
    dof = 0
    for prefix, n, _ in objs:
        for j in range(n):
            name, unit, what = _BODY_VEL[j]
            out.append(Variable(f"{prefix}_{name}", next(vr), "Real", Causality.INPUT, "continuous",
                                0.0, unit, f"{prefix} {what} (global frame)", "xd", dof))
            dof += 1
    dof = 0
    for prefix, n, _ in objs:
        for j in range(n):
            name, unit, what = _BODY_LOAD[j]
            out.append(Variable(f"{prefix}_{name}", next(vr), "Real", Causality.OUTPUT, "continuous",
                                None, unit, f"mooring load on {prefix}: {what} (global frame)", "f", dof))
            dof += 1
    for k, line in enumerate(model.lines):
        out.append(Variable(f"line{line.id}_fairlead_tension", next(vr), "Real", Causality.OUTPUT,
                            "continuous", None, "N", f"line {line.id} tension at end B (fairlead)",
                            "fairlead", k))
    for k, line in enumerate(model.lines):
        out.append(Variable(f"line{line.id}_anchor_tension", next(vr), "Real", Causality.OUTPUT,
                            "continuous", None, "N", f"line {line.id} tension at end A (anchor)",
                            "anchor", k))
    for spec in parameter_specs():
        out.append(Variable(spec.name, next(vr), _FMI_TYPE[spec.kind], Causality.PARAMETER, "fixed",
                            _option_start(spec, model.options[spec.name]), _UNITS.get(spec.unit),
                            spec.doc, "option", option=spec.name))
    return tuple(out)


def token(model_identifier: str, fmi_version: int, variables_: tuple[Variable, ...]) -> str:
    """The FMI 2 GUID / FMI 3 instantiation token: a hash of everything the binary relies on."""
    h = hashlib.sha256(f"pymoorfem-fmu/1|{model_identifier}|{int(fmi_version)}".encode())
    for v in variables_:
        h.update(f"\n{v.vr}|{v.name}|{v.type}|{v.causality.value}|{v.variability}|{v.start!r}".encode())
    return "{" + str(uuid.UUID(bytes=h.digest()[:16], version=4)) + "}"


# ================================================================================== instances
class Mode(enum.IntEnum):
    INSTANTIATED = 0
    INITIALIZATION = 1
    STEP = 2
    TERMINATED = 3
    FAILED = 4        # a step failed: only Get*, SetFMUstate, Reset, Terminate, Free


_MODE_TEXT = {Mode.INSTANTIATED: "instantiated", Mode.INITIALIZATION: "initialization mode",
              Mode.STEP: "step mode", Mode.TERMINATED: "terminated", Mode.FAILED: "failed (after an error)"}

# kinds of value references, for the fast paths of get/set
_K_NONE, _K_TIME, _K_INPUT, _K_OUTPUT, _K_PARAM = range(5)


@dataclass
class _Snapshot:
    mode: Mode
    time: float
    start_time: float
    stop_time: float | None
    values: list
    blob: bytes | None              # backend Serialize(), None when no system existed
    encoded: bytes | None = None    # cache of the serialized form


class _Layout:
    """Per-FMU constants: the variables and the value-reference tables derived from them."""

    def __init__(self, model: Model, model_identifier: str, fmi_version: int):
        self.model = model
        self.variables = variables(model)
        self.token = token(model_identifier, fmi_version, self.variables)
        vs = self.variables
        self.n = sum(1 for v in vs if v.role == "x")
        self.nlines = len(model.lines)
        self.x0 = 1
        self.xd0 = 1 + self.n
        self.f0 = 1 + 2 * self.n
        self.fair0 = 1 + 3 * self.n
        self.anch0 = self.fair0 + self.nlines
        self.nvr = len(vs)
        self.type = [v.type for v in vs]
        self.kind = [_K_TIME if v.role == "time" else
                     _K_INPUT if v.causality is Causality.INPUT else
                     _K_OUTPUT if v.causality is Causality.OUTPUT else _K_PARAM for v in vs]
        self.starts = [0.0 if v.start is None else v.start for v in vs]
        self.by_type = {t: frozenset(v.vr for v in vs if v.type == t) for t in ("Real", "Integer", "String")}
        self.inputs = frozenset(v.vr for v in vs if v.causality is Causality.INPUT)
        self.outputs = frozenset(v.vr for v in vs if v.causality is Causality.OUTPUT)
        self.params = [v for v in vs if v.role == "option"]
        self.spec = {s.name: s for s in parameter_specs()}
        self.file_values = {v.option: v.start for v in self.params}
        assert all(v.vr == i for i, v in enumerate(vs))


def _option_value(spec: OptionSpec, value):
    """The Python value handed to the backend (as Options would give it)."""
    return Material(value) if spec.kind is OptionType.MATERIAL else value


class _Instance:
    def __init__(self, binding: "Binding", iid: int, cdata, name: str, layout: _Layout, input_path: Path):
        self.b = binding
        self.id = iid
        self.cdata = cdata
        self.name = name
        self.L = layout
        self.input_path = input_path
        self.values = list(layout.starts)
        self.mode = Mode.INSTANTIATED
        self.start_time = 0.0
        self.stop_time = None
        self.system = None
        self.system_params = None     # parameter values the system was created with
        self.dirty = True             # inputs or parameters changed since the system was initialised
        self.lines = []
        self.strings = []             # keeps GetString results alive
        self.states = set()

    # -------------------------------------------------------------- helpers
    @property
    def time(self) -> float:
        return self.values[0]

    def params(self) -> dict:
        L = self.L
        return {v.option: self.values[v.vr] for v in L.params}

    def log(self, status: Status, message: str, category: str | None = None) -> None:
        self.b.log(self.cdata, status, message, category)

    def _close_system(self) -> None:
        s, self.system, self.lines, self.system_params = self.system, None, [], None
        if s is not None:
            try:
                self.b.fn("Close")(s)
            except Exception as exc:   # closing must not fail a Reset/Free
                self.log(Status.WARNING, f"backend Close failed: {type(exc).__name__}: {exc}")

    def _create_system(self, params: dict):
        """Create the backend system with ``params``; the caller initialises it."""
        b = self.b
        self._close_system()
        self.log(Status.OK, f"creating the mooring system from {self.input_path}", "logEvents")
        s = b.fn("Create")(str(self.input_path))
        if s is None:
            raise FmuError(f"the backend returned no system for {self.input_path}")
        try:
            ndof = int(b.fn("NCoupledDOF")(s))
            if ndof != self.L.n:
                raise FmuError(f"the backend reports {ndof} coupled DOFs, the FMU was built for {self.L.n}")
            changed = {k: v for k, v in params.items() if v != self.L.file_values[k]}
            if changed:
                set_option = getattr(b.backend, "SetOption", None)
                if set_option is None:
                    raise FmuError(f"parameters {sorted(changed)} differ from the input file, but the backend "
                                   f"{b.backend.__name__} has no SetOption(system, name, value)")
                for k, v in changed.items():
                    set_option(s, k, _option_value(self.L.spec[k], v))
            nl = int(b.fn("GetNumberLines")(s))
            if nl != self.L.nlines:
                raise FmuError(f"the backend reports {nl} lines, the FMU was built for {self.L.nlines}")
        except BaseException:
            try:
                b.fn("Close")(s)
            except Exception:
                pass
            raise
        self.system = s
        self.system_params = dict(params)
        get_line = b.fn("GetLine")
        self.lines = [get_line(s, i) for i in range(1, self.L.nlines + 1)]
        return s

    def _status_of(self, result, what: str) -> None:
        if isinstance(result, int) and not isinstance(result, bool) and result != 0:
            raise FmuError(f"backend {what} returned error code {result}")

    def ensure_initialized(self) -> None:
        """Create/initialise the system with the current inputs and parameters if needed."""
        if self.system is not None and not self.dirty:
            return
        L, v = self.L, self.values
        s = self._create_system(self.params())
        x, xd = v[L.x0:L.xd0], v[L.xd0:L.f0]
        self._status_of(self.b.fn("Init")(s, x, xd), "Init")
        self.refresh(self.b.fn("Step")(s, x, xd, v[0], 0.0))
        self.dirty = False

    def refresh(self, forces) -> None:
        """Store the loads returned by Step and read the line tensions."""
        L, v, b = self.L, self.values, self.b
        f = list(forces)
        if len(f) != L.n:
            raise FmuError(f"the backend returned {len(f)} loads, expected {L.n}")
        if not math.isfinite(math.fsum(f)):
            raise FmuError(f"non-finite load returned by the backend: {f}")
        v[L.f0:L.fair0] = f
        if L.nlines:
            fair, node_ten, hypot = b.fn("GetLineFairTen"), b.fn("GetLineNodeTen"), math.hypot
            lines = self.lines
            v[L.fair0:L.anch0] = [float(fair(ln)) for ln in lines]
            v[L.anch0:L.anch0 + L.nlines] = [hypot(*node_ten(ln, 0)) for ln in lines]

    # -------------------------------------------------------------- snapshots
    def snapshot(self) -> _Snapshot:
        blob = None
        if self.system is not None:
            blob = self.b.fn("Serialize")(self.system)
            if not isinstance(blob, (bytes, bytearray)):
                blob = bytes(blob)
            blob = bytes(blob)
        return _Snapshot(self.mode, self.values[0], self.start_time, self.stop_time, list(self.values), blob)

    def restore(self, snap: _Snapshot) -> None:
        self.values = list(snap.values)
        self.start_time, self.stop_time = snap.start_time, snap.stop_time
        if snap.blob is None:
            self._close_system()
            self.dirty = True
        else:
            L, v = self.L, self.values
            params = self.params()
            if self.system is None or self.system_params != params:
                s = self._create_system(params)
                init = getattr(self.b.backend, "Init_NoIC", None) or self.b.fn("Init")
                self._status_of(init(s, v[L.x0:L.xd0], v[L.xd0:L.f0]), "Init")
            self._status_of(self.b.fn("Deserialize")(self.system, snap.blob), "Deserialize")
            self.dirty = False
        self.mode = Mode.STEP if snap.mode is Mode.FAILED else snap.mode
        self.log(Status.OK, f"state restored at t = {self.values[0]!r}", "logEvents")

    def encode(self, snap: _Snapshot) -> bytes:
        if snap.encoded is None:
            L = self.L
            tok = L.token.encode()
            parts = [STATE_MAGIC, struct.pack("<I", len(tok)), tok,
                     struct.pack("<Bddd?I", int(snap.mode), snap.time, snap.start_time,
                                 0.0 if snap.stop_time is None else snap.stop_time,
                                 snap.stop_time is not None, len(snap.values))]
            for t, value in zip(L.type, snap.values):
                if t == "Real":
                    parts.append(struct.pack("<d", value))
                elif t == "Integer":
                    parts.append(struct.pack("<q", value))
                else:
                    raw = str(value).encode()
                    parts.append(struct.pack("<I", len(raw)) + raw)
            if snap.blob is None:
                parts.append(struct.pack("<q", -1))
            else:
                parts.append(struct.pack("<q", len(snap.blob)) + snap.blob)
            snap.encoded = b"".join(parts)
        return snap.encoded

    def decode(self, data: bytes) -> _Snapshot:
        L = self.L
        try:
            if data[:8] != STATE_MAGIC:
                raise FmuError("not a serialized pymoorfem FMU state (bad magic)")
            pos = 8
            (ntok,) = struct.unpack_from("<I", data, pos)
            pos += 4
            tok = data[pos:pos + ntok].decode()
            pos += ntok
            if tok != L.token:
                raise FmuError(f"the serialized state belongs to another FMU (token {tok}, this FMU is {L.token})")
            mode, t, t0, t1, has_stop, nval = struct.unpack_from("<Bddd?I", data, pos)
            pos += struct.calcsize("<Bddd?I")
            if nval != L.nvr:
                raise FmuError(f"the serialized state holds {nval} values, expected {L.nvr}")
            values = []
            for ty in L.type:
                if ty == "Real":
                    values.append(struct.unpack_from("<d", data, pos)[0])
                    pos += 8
                elif ty == "Integer":
                    values.append(struct.unpack_from("<q", data, pos)[0])
                    pos += 8
                else:
                    (n,) = struct.unpack_from("<I", data, pos)
                    pos += 4
                    values.append(data[pos:pos + n].decode())
                    pos += n
            (nblob,) = struct.unpack_from("<q", data, pos)
            pos += 8
            blob = None
            if nblob >= 0:
                blob = bytes(data[pos:pos + nblob])
                if len(blob) != nblob:
                    raise FmuError("truncated serialized state")
                pos += nblob
            if pos != len(data):
                raise FmuError(f"serialized state has {len(data) - pos} trailing bytes")
        except struct.error as exc:
            raise FmuError(f"truncated or corrupt serialized state: {exc}") from None
        snap = _Snapshot(Mode(mode), t, t0, t1 if has_stop else None, values, blob)
        snap.encoded = bytes(data)
        return snap


# ================================================================================== binding
def _resource_dir(location: str, fmi_version: int) -> Path:
    """The resources directory from FMI 2's URI (``file:///…``) or FMI 3's native path."""
    if fmi_version == 2 or location.startswith("file:"):
        parsed = urllib.parse.urlparse(location)
        if parsed.scheme != "file":
            raise FmuError(f"fmuResourceLocation must be a file URI, got {location!r}")
        if parsed.netloc not in ("", "localhost"):
            raise FmuError(f"fmuResourceLocation on a remote host is not supported: {location!r}")
        return Path(urllib.request.url2pathname(parsed.path))
    return Path(location)


def _names(fmi_version: int) -> dict:
    if fmi_version == 2:
        return {"instantiate": "fmi2Instantiate", "setup": "fmi2SetupExperiment", "get_real": "fmi2GetReal",
                "set_real": "fmi2SetReal", "get_integer": "fmi2GetInteger", "set_integer": "fmi2SetInteger",
                "get_string": "fmi2GetString", "set_string": "fmi2SetString",
                "get_state": "fmi2GetFMUstate", "set_state": "fmi2SetFMUstate", "free_state": "fmi2FreeFMUstate",
                "state_size": "fmi2SerializedFMUstateSize", "serialize": "fmi2SerializeFMUstate",
                "deserialize": "fmi2DeSerializeFMUstate"}
    return {"instantiate": "fmi3InstantiateCoSimulation", "setup": "fmi3EnterInitializationMode",
            "get_real": "fmi3GetFloat64", "set_real": "fmi3SetFloat64", "get_integer": "fmi3GetInt32",
            "set_integer": "fmi3SetInt32", "get_string": "fmi3GetString", "set_string": "fmi3SetString",
            "get_state": "fmi3GetFMUState", "set_state": "fmi3SetFMUState", "free_state": "fmi3FreeFMUState",
            "state_size": "fmi3SerializedFMUStateSize", "serialize": "fmi3SerializeFMUState",
            "deserialize": "fmi3DeserializeFMUState"}


def load_backend(name: str):
    """The backend module: an importable module name, or the path of a ``.py`` file (loaded once per
    process under a name derived from its path, so it cannot clash with another module)."""
    if not name.endswith(".py"):
        return importlib.import_module(name)
    path = Path(name).resolve()
    key = "_pmf_fmu_backend_" + hashlib.sha1(str(path).encode()).hexdigest()[:12]
    mod = sys.modules.get(key)
    if mod is None:
        spec = importlib.util.spec_from_file_location(key, path)
        if spec is None or spec.loader is None:
            raise ImportError(f"cannot load a backend from {path}")
        mod = importlib.util.module_from_spec(spec)
        sys.modules[key] = mod
        try:
            spec.loader.exec_module(mod)
        except BaseException:
            sys.modules.pop(key, None)
            raise
    return mod


class Binding:
    """The instance registry and the callback implementations of one FMU binary (one cffi ``ffi``)."""

    def __init__(self, ffi, lib, fmi_version: int, model_identifier: str, token_: str, input_name: str,
                 backend=None):
        self.ffi, self.lib = ffi, lib
        self.fmi_version = int(fmi_version)
        self.model_identifier = model_identifier
        self.token = token_
        self.input_name = input_name
        self.fname = _names(self.fmi_version)
        self.prefix = f"fmi{self.fmi_version}"
        self._backend = backend
        self._fns = {}
        self.instances = {}
        self.states = {}               # state id -> (instance id, _Snapshot)
        self._ids = itertools.count(1)
        self._state_ids = itertools.count(1)
        self._layouts = {}             # resources dir -> _Layout

    # -------------------------------------------------------------- backend
    @property
    def backend(self):
        if self._backend is None:
            name = os.environ.get(BACKEND_ENV) or DEFAULT_BACKEND
            try:
                self._backend = load_backend(name)
            except Exception as exc:
                raise FmuError(f"cannot import the backend module {name!r} (set {BACKEND_ENV}?): "
                               f"{type(exc).__name__}: {exc}", Status.FATAL) from exc
        return self._backend

    def fn(self, name: str):
        f = self._fns.get(name)
        if f is None:
            f = getattr(self.backend, name, None)
            if f is None:
                raise FmuError(f"the backend {self.backend.__name__} has no function {name}")
            self._fns[name] = f
        return f

    # -------------------------------------------------------------- logging
    def log(self, cdata, status: Status, message: str, category: str | None = None) -> None:
        if category is None:
            category = {Status.WARNING: "logStatusWarning", Status.ERROR: "logStatusError",
                        Status.FATAL: "logStatusFatal"}.get(Status(status), "logEvents")
        try:
            self.lib.pmf_log(cdata, int(status), category.encode(), message.encode("utf-8", "replace"))
        except Exception:
            try:
                sys.stderr.write(f"pymoorfem FMU: {message}\n")
            except Exception:
                pass

    def instance(self, c) -> _Instance:
        inst = self.instances.get(int(c.id))
        if inst is None:
            raise FmuError(f"unknown or freed instance (id {int(c.id)})")
        return inst

    # -------------------------------------------------------------- callback wrapper
    def wrap(self, cname: str, fmi_name: str, impl, void: bool = False):
        """A callback that never raises: exceptions are logged on the instance and become a status
        (``void`` callbacks return None)."""

        @functools.wraps(impl)
        def callback(c, *args):
            try:
                r = impl(c, *args)
                if void:
                    return None
                return 0 if r is None else int(r)
            except FmuError as exc:
                status, msg = exc.status, f"{fmi_name}: {exc}"
            except PymoorfemError as exc:
                status = Status.ERROR
                msg = f"{fmi_name}: {type(exc).__name__} (code {int(exc.code)}): {exc}"
            except BaseException as exc:    # nothing may cross the ABI
                status = Status.ERROR
                msg = (f"{fmi_name}: unexpected {type(exc).__name__}: {exc}\n"
                       + "".join(traceback.format_exception(type(exc), exc, exc.__traceback__)))
            try:
                self.log(c, status, msg)
            except BaseException:
                pass
            return None if void else int(status)

        callback.__name__ = cname
        callback.__qualname__ = cname
        return callback

    # ================================================================ life cycle
    def _pmf_instantiate(self, c, tok, resources):
        ffi = self.ffi
        if tok == ffi.NULL:
            raise FmuError("NULL instantiation token")
        tok = ffi.string(tok).decode()
        if tok != self.token:
            raise FmuError(f"wrong {'GUID' if self.fmi_version == 2 else 'instantiation token'} {tok!r}: "
                           f"this binary of {self.model_identifier} expects {self.token!r}")
        if resources == ffi.NULL or not ffi.string(resources):
            raise FmuError("no resource location given (the FMU needs resources/"
                           f"{self.input_name})")
        location = os.fsdecode(ffi.string(resources))
        rdir = _resource_dir(location, self.fmi_version)
        input_path = rdir / self.input_name
        if not input_path.is_file():
            raise FmuError(f"resource location {location!r}: {input_path} does not exist")
        key = str(input_path.resolve())
        layout = self._layouts.get(key)
        if layout is None:
            from pymoorfem.io.moordyn_input import read
            layout = _Layout(read(input_path), self.model_identifier, self.fmi_version)
            if layout.token != self.token:
                raise FmuError(f"the input file in {rdir} does not match this FMU "
                               f"(its variables hash to {layout.token}, expected {self.token})")
            self._layouts[key] = layout
        self.backend  # import now: a broken backend fails instantiation, not the first step
        iid = next(self._ids)
        name = ffi.string(c.name).decode(errors="replace") if c.name != ffi.NULL else ""
        inst = _Instance(self, iid, c, name, layout, input_path)
        self.instances[iid] = inst
        c.id = iid
        inst.log(Status.OK, f"instantiated {self.model_identifier} from {input_path} "
                            f"(backend {self.backend.__name__})", "logEvents")

    def _pmf_free_instance(self, c):
        inst = self.instances.pop(int(c.id), None)
        if inst is None:
            return
        for sid in list(inst.states):
            self.states.pop(sid, None)
        inst._close_system()

    def _pmf_set_debug_logging(self, c, on, n, categories):
        ffi = self.ffi
        for i in range(n):
            name = ffi.string(categories[i]).decode(errors="replace") if categories[i] != ffi.NULL else ""
            if name not in LOG_CATEGORIES:
                raise FmuError(f"unknown log category {name!r} (known: {', '.join(LOG_CATEGORIES)})")
        c.logging_on = 1 if on else 0

    def _pmf_setup_experiment(self, c, tol_defined, tol, start, stop_defined, stop):
        inst = self.instance(c)
        if inst.mode is not Mode.INSTANTIATED:
            raise FmuError(f"{self.fname['setup']} is not allowed in {_MODE_TEXT[inst.mode]}")
        inst.start_time = float(start)
        inst.stop_time = float(stop) if stop_defined else None
        inst.values[0] = float(start)
        c.last_successful_time = float(start)

    def _pmf_enter_initialization_mode(self, c):
        inst = self.instance(c)
        if inst.mode is not Mode.INSTANTIATED:
            raise FmuError(f"cannot enter initialization mode from {_MODE_TEXT[inst.mode]}")
        inst.mode = Mode.INITIALIZATION

    def _pmf_exit_initialization_mode(self, c):
        inst = self.instance(c)
        if inst.mode is not Mode.INITIALIZATION:
            raise FmuError(f"cannot exit initialization mode from {_MODE_TEXT[inst.mode]}")
        inst.ensure_initialized()
        inst.mode = Mode.STEP
        c.last_successful_time = inst.values[0]

    def _pmf_terminate(self, c):
        inst = self.instance(c)
        if inst.mode not in (Mode.STEP, Mode.FAILED, Mode.TERMINATED):
            raise FmuError(f"cannot terminate from {_MODE_TEXT[inst.mode]}")
        inst.mode = Mode.TERMINATED

    def _pmf_reset(self, c):
        inst = self.instance(c)
        inst._close_system()
        inst.values = list(inst.L.starts)
        inst.mode = Mode.INSTANTIATED
        inst.start_time, inst.stop_time = 0.0, None
        inst.dirty = True
        c.last_successful_time = 0.0

    # ================================================================ stepping
    def _pmf_do_step(self, c, t, h):
        inst = self.instances.get(int(c.id))
        if inst is None:
            raise FmuError("unknown or freed instance")
        if inst.mode is not Mode.STEP:
            if inst.mode is Mode.FAILED:
                raise FmuError("a previous step failed: restore a state (SetFMUstate) or Reset first")
            raise FmuError(f"DoStep is not allowed in {_MODE_TEXT[inst.mode]}")
        if not h >= 0.0:
            raise FmuError(f"communicationStepSize must be >= 0, got {h!r}")
        L, v = inst.L, inst.values
        try:
            forces = self.fn("Step")(inst.system, v[L.x0:L.xd0], v[L.xd0:L.f0], t, h)
            inst.refresh(forces)
        except BaseException:
            inst.mode = Mode.FAILED
            c.last_successful_time = v[0]
            raise
        v[0] = t + h
        c.last_successful_time = v[0]

    # ================================================================ get / set
    def _check_vrs(self, inst, vrs, want_type: str, fname: str):
        L = inst.L
        for r in vrs:
            if r >= L.nvr:
                raise FmuError(f"{fname}: no variable with value reference {r}")
            if L.type[r] != want_type:
                raise FmuError(f"{fname}: value reference {r} ({L.variables[r].name}) is a {L.type[r]}, "
                               f"not a {want_type}")

    def _get(self, c, vr, n, out, want_type, fname):
        inst = self.instances.get(int(c.id))
        if inst is None:
            raise FmuError("unknown or freed instance")
        if n == 0:
            return None
        vrs = self.ffi.unpack(vr, n)
        L = inst.L
        if not L.by_type[want_type].issuperset(vrs):
            self._check_vrs(inst, vrs, want_type, fname)
        if inst.mode is Mode.INITIALIZATION and inst.dirty and not L.outputs.isdisjoint(vrs):
            inst.ensure_initialized()
        v = inst.values
        return inst, [v[r] for r in vrs]

    def _pmf_get_real(self, c, vr, n, values):
        r = self._get(c, vr, n, values, "Real", self.fname["get_real"])
        if r is not None:
            values[0:n] = r[1]

    def _pmf_get_integer(self, c, vr, n, values):
        r = self._get(c, vr, n, values, "Integer", self.fname["get_integer"])
        if r is not None:
            values[0:n] = r[1]

    def _pmf_get_string(self, c, vr, n, values):
        r = self._get(c, vr, n, values, "String", self.fname["get_string"])
        if r is not None:
            inst, vals = r
            inst.strings = [self.ffi.new("char[]", str(s).encode()) for s in vals]
            for i, p in enumerate(inst.strings):
                values[i] = p

    def _set(self, c, vrs, vals, want_type, fname):
        inst = self.instances.get(int(c.id))
        if inst is None:
            raise FmuError("unknown or freed instance")
        L, v = inst.L, inst.values
        mode = inst.mode
        if mode is Mode.STEP and L.inputs.issuperset(vrs) and want_type == "Real":
            for r, x in zip(vrs, vals):        # the per-step fast path
                v[r] = x
            return
        kind = L.kind
        for r, x in zip(vrs, vals):
            if r >= L.nvr or L.type[r] != want_type:
                self._check_vrs(inst, [r], want_type, fname)
            k = kind[r]
            if k == _K_INPUT:
                if mode is Mode.TERMINATED:
                    raise FmuError(f"{fname}: cannot set {L.variables[r].name} after Terminate")
                v[r] = x
                if mode is not Mode.STEP and mode is not Mode.FAILED:
                    inst.dirty = True
            elif k == _K_PARAM:
                var = L.variables[r]
                if mode is not Mode.INSTANTIATED and mode is not Mode.INITIALIZATION:
                    raise FmuError(f"{fname}: parameter {var.name} is fixed; it can only be set before "
                                   f"initialization ends ({_MODE_TEXT[mode]})")
                v[r] = self._check_option(var, x)
                inst.dirty = True
            else:
                raise FmuError(f"{fname}: {L.variables[r].name} is {L.variables[r].causality.value} "
                               f"and cannot be set")

    def _check_option(self, var: Variable, x):
        spec = next(s for s in parameter_specs() if s.name == var.option)
        if spec.kind is OptionType.MATERIAL:
            try:
                return Material(str(x).lower()).value
            except ValueError:
                raise FmuError(f"invalid {var.name} = {x!r}: expected "
                               f"{' or '.join(m.value for m in Material)}") from None
        if spec.kind is OptionType.FLOAT and not math.isfinite(x):
            raise FmuError(f"invalid {var.name} = {x!r}: expected a finite number")
        if spec.check is not None:
            problem = spec.check(x)
            if problem is not None:
                raise FmuError(f"invalid {var.name} = {x!r}: expected {problem}")
        return x

    def _pmf_set_real(self, c, vr, n, values):
        if n:
            unpack = self.ffi.unpack
            self._set(c, unpack(vr, n), unpack(values, n), "Real", self.fname["set_real"])
        elif int(c.id) not in self.instances:
            raise FmuError("unknown or freed instance")

    def _pmf_set_integer(self, c, vr, n, values):
        if n:
            unpack = self.ffi.unpack
            self._set(c, unpack(vr, n), unpack(values, n), "Integer", self.fname["set_integer"])

    def _pmf_set_string(self, c, vr, n, values):
        ffi = self.ffi
        if n:
            vals = []
            for i in range(n):
                if values[i] == ffi.NULL:
                    raise FmuError(f"{self.fname['set_string']}: NULL string")
                vals.append(ffi.string(values[i]).decode(errors="replace"))
            self._set(c, ffi.unpack(vr, n), vals, "String", self.fname["set_string"])

    def _pmf_no_variables(self, c, fname, type_name, vr, n):
        self.instance(c)
        if n:
            fname = self.ffi.string(fname).decode()
            type_name = self.ffi.string(type_name).decode()
            r = self.ffi.unpack(vr, n)
            raise FmuError(f"{fname}: this FMU has no {type_name} variables (value references {r})")

    # ================================================================ FMU state
    def _pmf_get_state(self, c, state):
        inst = self.instance(c)
        snap = inst.snapshot()
        sid = int(state[0])
        if sid and sid in inst.states:
            self.states[sid] = (inst.id, snap)
        else:
            sid = next(self._state_ids)
            self.states[sid] = (inst.id, snap)
            inst.states.add(sid)
            state[0] = sid

    def _state(self, inst, sid) -> _Snapshot:
        entry = self.states.get(int(sid))
        if entry is None or entry[0] != inst.id:
            raise FmuError(f"unknown FMU state {int(sid):#x} (freed, or taken from another instance)")
        return entry[1]

    def _pmf_set_state(self, c, sid):
        inst = self.instance(c)
        inst.restore(self._state(inst, sid))

    def _pmf_free_state(self, c, sid):
        inst = self.instance(c)
        if sid == 0:
            return
        self._state(inst, sid)
        self.states.pop(int(sid), None)
        inst.states.discard(int(sid))

    def _pmf_state_size(self, c, sid, size):
        inst = self.instance(c)
        size[0] = len(inst.encode(self._state(inst, sid)))

    def _pmf_serialize_state(self, c, sid, data, size):
        inst = self.instance(c)
        raw = inst.encode(self._state(inst, sid))
        if size < len(raw):
            raise FmuError(f"buffer of {size} bytes is too small for the state ({len(raw)} bytes)")
        self.ffi.memmove(data, raw, len(raw))

    def _pmf_deserialize_state(self, c, data, size, state):
        inst = self.instance(c)
        snap = inst.decode(bytes(self.ffi.buffer(data, size)))
        sid = next(self._state_ids)
        self.states[sid] = (inst.id, snap)
        inst.states.add(sid)
        state[0] = sid


#: (callback name, Binding method, FMI 2 name, FMI 3 name) of every extern "Python" callback.
_CALLBACKS = (
    ("_pmf_instantiate", "fmi2Instantiate", "fmi3InstantiateCoSimulation"),
    ("_pmf_free_instance", "fmi2FreeInstance", "fmi3FreeInstance"),
    ("_pmf_set_debug_logging", "fmi2SetDebugLogging", "fmi3SetDebugLogging"),
    ("_pmf_setup_experiment", "fmi2SetupExperiment", "fmi3EnterInitializationMode"),
    ("_pmf_enter_initialization_mode", "fmi2EnterInitializationMode", "fmi3EnterInitializationMode"),
    ("_pmf_exit_initialization_mode", "fmi2ExitInitializationMode", "fmi3ExitInitializationMode"),
    ("_pmf_terminate", "fmi2Terminate", "fmi3Terminate"),
    ("_pmf_reset", "fmi2Reset", "fmi3Reset"),
    ("_pmf_do_step", "fmi2DoStep", "fmi3DoStep"),
    ("_pmf_get_real", "fmi2GetReal", "fmi3GetFloat64"),
    ("_pmf_set_real", "fmi2SetReal", "fmi3SetFloat64"),
    ("_pmf_get_integer", "fmi2GetInteger", "fmi3GetInt32"),
    ("_pmf_set_integer", "fmi2SetInteger", "fmi3SetInt32"),
    ("_pmf_get_string", "fmi2GetString", "fmi3GetString"),
    ("_pmf_set_string", "fmi2SetString", "fmi3SetString"),
    ("_pmf_no_variables", "fmi2Get/Set", "fmi3Get/Set"),
    ("_pmf_get_state", "fmi2GetFMUstate", "fmi3GetFMUState"),
    ("_pmf_set_state", "fmi2SetFMUstate", "fmi3SetFMUState"),
    ("_pmf_free_state", "fmi2FreeFMUstate", "fmi3FreeFMUState"),
    ("_pmf_state_size", "fmi2SerializedFMUstateSize", "fmi3SerializedFMUStateSize"),
    ("_pmf_serialize_state", "fmi2SerializeFMUstate", "fmi3SerializeFMUState"),
    ("_pmf_deserialize_state", "fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState"),
)

_BINDINGS: list[Binding] = []


def bind(ffi, lib, *, fmi_version: int, model_identifier: str, token: str, input_name: str,
         callbacks: list[str], backend=None) -> Binding:
    """Attach an implementation to every ``extern "Python"`` callback of an FMU binary.

    Called by the binary's start-up code.  ``callbacks`` are the names declared in
    ``capi/fmu/callbacks.h``; a name without an implementation fails the start-up (so every FMI
    call reports the embedded Python as broken instead of cffi returning 0 = OK).
    """
    b = Binding(ffi, lib, fmi_version, model_identifier, token, input_name, backend)
    known = {name: (f2, f3) for name, f2, f3 in _CALLBACKS}
    missing = [name for name in callbacks if name not in known or not hasattr(b, name)]
    if missing:
        raise RuntimeError(f"pymoorfem.abi.fmu has no implementation for: {', '.join(missing)}")
    for name in callbacks:
        fmi_name = known[name][0 if b.fmi_version == 2 else 1]
        void = name == "_pmf_free_instance"
        cb = b.wrap(name, fmi_name, getattr(b, name), void)
        if void:
            ffi.def_extern(name=name)(cb)
        else:
            ffi.def_extern(name=name, error=int(Status.FATAL))(cb)
    _BINDINGS.append(b)
    return b
