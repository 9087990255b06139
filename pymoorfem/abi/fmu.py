"""The Python side of pymoorfem's co-simulation FMUs (FMI 2.0 and 3.0), built by :mod:`pymoorfem.abi.fmu_build`.

An FMU wraps one mooring system read from a MoorDyn input file (shipped in the FMU's
``resources/``).  Its binary is a cffi-embedded library (``capi/fmu/``): every FMI function is a
small C function that starts the embedded interpreter if needed (``capi/embed_common.c``), checks
the instance pointer and calls one ``extern "Python"`` callback ``_pmf_*`` declared in
``capi/fmu/callbacks.h``.  :func:`bind` attaches the implementations below to those callbacks
(through :func:`pymoorfem.abi.embedding.guarded`).  No exception ever crosses the ABI: each
callback catches everything, logs it through the host's logger and returns an FMI status (0 OK,
1 Warning, 2 Discard, 3 Error, 4 Fatal; same numbers in FMI 2 and 3).  An exception carrying a
MoorDyn code is logged with it (:func:`pymoorfem.errors.to_code`), an unexpected one with its
traceback.

The variables are :func:`pymoorfem.abi.fmu_variables.variables` (the single source of truth of
the XML and the binary), an instance's mode machine is :class:`pymoorfem.abi.fmu_instance.Instance`
and the binary state layout is :mod:`pymoorfem.abi.fmu_state`.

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
* The host's wave kinematics (a model with ``WaveKin 1`` or ``WaterKin SEASTATE``; the variables of
  :mod:`pymoorfem.abi.fmu_variables`): after ``Init``, ``ExternalWaveKinInit(s)`` (its node count must be
  the FMU's); before every ``Step`` (the initial one too), ``ExternalWaveKinSet(s, U, dU/dt, t)`` with the
  inputs as set, at the start of the interval like x and xd (held by the system until the next step);
  after it, the node positions ``ExternalWaveKinGetCoordinates(s)`` are the outputs.  FMI 3 reads and
  writes them as arrays (``nValues`` = 3 n per array); FMI 2 as 9 n scalars.
* FMU state: ``GetFMUstate`` snapshots the backend's ``Serialize(s)`` plus the FMU's own values
  (time, every variable, mode); ``SetFMUstate`` restores it with ``Deserialize`` (re-creating the
  system first if it is missing or was created with other parameters).  A serialized state is
  ``b"PMFFMUS1"``, the token, then the snapshot in a fixed binary layout (no pickle, no JSON).

Backend
-------
A module with the functions of the ``moordyn`` PyPI package (:class:`pymoorfem.abi.embedding.Backend`):
``pymoorfem.moordyn`` unless ``$PYMOORFEM_FMU_BACKEND`` names another importable module or a ``.py``
file; ``$PYMOORFEM_FMU_PATH`` (``os.pathsep``-separated) is put in front of ``sys.path`` by the
binary's start-up code.  A backend that cannot be imported makes instantiation Fatal.  Used:
``Create, NCoupledDOF, Init, Step, Close, GetNumberLines, GetLine, GetLineFairTen,
GetLineNodeTen, Serialize, Deserialize`` (and ``ExternalWaveKinInit, ExternalWaveKinSet,
ExternalWaveKinGetCoordinates`` for the host's wave kinematics), optionally ``SetOption(s, name, value)`` (``value`` as
:class:`~pymoorfem.io.options.Options` gives it: int, float or
:class:`~pymoorfem.io.options.Material`) and ``Init_NoIC`` (used before ``Deserialize`` when a
state is restored into a fresh system).
"""
from __future__ import annotations

import itertools
import os
import sys
import urllib.parse
import urllib.request
from pathlib import Path

from pymoorfem.abi.embedding import Backend, BackendUnavailable, EdgeError, attach, describe, guarded
from pymoorfem.abi.fmu_instance import FmuError, Instance, Status
from pymoorfem.abi.fmu_state import Snapshot
from pymoorfem.abi.fmu_variables import Layout
from pymoorfem.io.moordyn_input import read

__all__ = ["bind", "Binding", "BACKEND_ENV", "PATH_ENV", "LOG_CATEGORIES", "CALLBACKS"]

BACKEND_ENV = "PYMOORFEM_FMU_BACKEND"
PATH_ENV = "PYMOORFEM_FMU_PATH"

#: Log categories declared in modelDescription.xml (and accepted by SetDebugLogging).
LOG_CATEGORIES = {
    "logStatusWarning": "warnings",
    "logStatusError": "errors (always reported)",
    "logStatusFatal": "fatal errors (always reported)",
    "logEvents": "life-cycle calls: instantiation, initialisation, system creation, state restore",
}
_STATUS_CATEGORY = {Status.WARNING: "logStatusWarning", Status.ERROR: "logStatusError",
                    Status.FATAL: "logStatusFatal"}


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


def failure(fmi_name: str, exc: BaseException) -> tuple[Status, str]:
    """The FMI status an exception raised in ``fmi_name`` returns, and the message logged."""
    if isinstance(exc, FmuError):
        return exc.status, f"{fmi_name}: {exc}"
    if isinstance(exc, EdgeError):
        return (Status.FATAL if isinstance(exc, BackendUnavailable) else Status.ERROR), f"{fmi_name}: {exc}"
    f = describe(exc)
    if f.expected:
        return Status.ERROR, f"{fmi_name}: {type(exc).__name__} (code {int(f.code)}): {exc}"
    return Status.ERROR, f"{fmi_name}: unexpected {type(exc).__name__}: {f.text}"


class Binding:
    """The instance registry and the callback implementations of one FMU binary (one cffi ``ffi``)."""

    def __init__(self, ffi, lib, fmi_version: int, model_identifier: str, token_: str, input_name: str,
                 backend=None):
        self.ffi, self.lib = ffi, lib
        self.fmi_version = int(fmi_version)
        self.model_identifier = model_identifier
        self.token = token_
        self.input_name = input_name
        column = 0 if self.fmi_version == 2 else 1
        self.fname = {name: names[column] for name, *names in CALLBACKS}   # callback -> FMI name
        self.backend = Backend(BACKEND_ENV, backend)
        self.instances: dict[int, Instance] = {}
        self.states: dict[int, tuple[int, Snapshot]] = {}     # state id -> (instance id, snapshot)
        self._ids = itertools.count(1)
        self._state_ids = itertools.count(1)
        self._layouts: dict[str, Layout] = {}                 # input file -> its Layout

    # -------------------------------------------------------------- logging, lookup, callbacks
    def log(self, cdata, status: Status, message: str, category: str | None = None) -> None:
        if category is None:
            category = _STATUS_CATEGORY.get(Status(status), "logEvents")
        try:
            self.lib.pmf_log(cdata, int(status), category.encode(), message.encode("utf-8", "replace"))
        except Exception:
            try:
                sys.stderr.write(f"pymoorfem FMU: {message}\n")
            except Exception:
                pass

    def instance(self, c) -> Instance:
        inst = self.instances.get(int(c.id))
        if inst is None:
            raise FmuError(f"unknown or freed instance (id {int(c.id)})")
        return inst

    def callback(self, name: str):
        """The ``extern "Python"`` callback ``name``: never raises; an exception is logged on the
        instance and becomes a status (``_pmf_free_instance`` returns nothing)."""
        impl, fmi_name = getattr(self, name), self.fname[name]
        void = name == "_pmf_free_instance"
        if void:
            run = impl
        else:
            def run(c, *args):
                r = impl(c, *args)
                return 0 if r is None else int(r)

        def on_error(exc, args):
            status, message = failure(fmi_name, exc)
            try:
                self.log(args[0], status, message)
            except BaseException:
                pass
            return None if void else int(status)

        return guarded(name, run, on_error, None if void else int(Status.FATAL))

    # ================================================================ life cycle
    def _layout(self, input_path: Path, rdir: Path) -> Layout:
        key = str(input_path.resolve())
        layout = self._layouts.get(key)
        if layout is None:
            layout = Layout(read(input_path), self.model_identifier, self.fmi_version)
            if layout.token != self.token:
                raise FmuError(f"the input file in {rdir} does not match this FMU "
                               f"(its variables hash to {layout.token}, expected {self.token})")
            self._layouts[key] = layout
        return layout

    def _pmf_instantiate(self, c, tok, resources):
        ffi = self.ffi
        if tok == ffi.NULL:
            raise FmuError("NULL instantiation token")
        tok = ffi.string(tok).decode()
        if tok != self.token:
            raise FmuError(f"wrong {'GUID' if self.fmi_version == 2 else 'instantiation token'} {tok!r}: "
                           f"this binary of {self.model_identifier} expects {self.token!r}")
        if resources == ffi.NULL or not ffi.string(resources):
            raise FmuError(f"no resource location given (the FMU needs resources/{self.input_name})")
        location = os.fsdecode(ffi.string(resources))
        rdir = _resource_dir(location, self.fmi_version)
        input_path = rdir / self.input_name
        if not input_path.is_file():
            raise FmuError(f"resource location {location!r}: {input_path} does not exist")
        layout = self._layout(input_path, rdir)
        name = self.backend.name      # import now: a broken backend fails instantiation, not a step
        iid = next(self._ids)
        inst = Instance(self.backend, self.log, iid, c, layout, input_path)
        self.instances[iid] = inst
        c.id = iid
        inst.log(Status.OK, f"instantiated {self.model_identifier} from {input_path} (backend {name})",
                 "logEvents")

    def _pmf_free_instance(self, c):
        inst = self.instances.pop(int(c.id), None)
        if inst is None:
            return
        for sid in list(inst.states):
            self.states.pop(sid, None)
        inst.close_system()

    def _pmf_set_debug_logging(self, c, on, n, categories):
        ffi = self.ffi
        for i in range(n):
            name = ffi.string(categories[i]).decode(errors="replace") if categories[i] != ffi.NULL else ""
            if name not in LOG_CATEGORIES:
                raise FmuError(f"unknown log category {name!r} (known: {', '.join(LOG_CATEGORIES)})")
        c.logging_on = 1 if on else 0

    def _pmf_setup_experiment(self, c, tol_defined, tol, start, stop_defined, stop):
        self.instance(c).setup_experiment(start, float(stop) if stop_defined else None,
                                          self.fname["_pmf_setup_experiment"])

    def _pmf_enter_initialization_mode(self, c):
        self.instance(c).enter_initialization_mode()

    def _pmf_exit_initialization_mode(self, c):
        self.instance(c).exit_initialization_mode()

    def _pmf_terminate(self, c):
        self.instance(c).terminate()

    def _pmf_reset(self, c):
        self.instance(c).reset()

    def _pmf_do_step(self, c, t, h):
        inst = self.instances.get(int(c.id))
        if inst is None:
            raise FmuError("unknown or freed instance")
        inst.do_step(t, h)

    # ================================================================ get / set
    def _read(self, c, vr, n, want_type: str, name: str, nvalues: int | None = None):
        inst = self.instances.get(int(c.id))
        if inst is None:
            raise FmuError("unknown or freed instance")
        if n == 0 and not nvalues:
            return inst, []
        return inst, inst.read(self.ffi.unpack(vr, n), want_type, self.fname[name], nvalues)

    def _pmf_get_real(self, c, vr, n, values, nvalues):
        inst, vals = self._read(c, vr, n, "Real", "_pmf_get_real", nvalues)
        if vals:
            values[0:len(vals)] = vals

    def _pmf_get_integer(self, c, vr, n, values):
        inst, vals = self._read(c, vr, n, "Integer", "_pmf_get_integer")
        if n:
            values[0:n] = vals

    def _pmf_get_string(self, c, vr, n, values):
        inst, vals = self._read(c, vr, n, "String", "_pmf_get_string")
        if n:
            inst.strings = [self.ffi.new("char[]", str(s).encode()) for s in vals]
            for i, p in enumerate(inst.strings):
                values[i] = p

    def _pmf_set_real(self, c, vr, n, values, nvalues):
        inst = self.instance(c)
        if n or nvalues:
            unpack = self.ffi.unpack
            inst.write(unpack(vr, n), unpack(values, nvalues), "Real", self.fname["_pmf_set_real"])

    def _pmf_set_integer(self, c, vr, n, values):
        if n:
            unpack = self.ffi.unpack
            self.instance(c).write(unpack(vr, n), unpack(values, n), "Integer", self.fname["_pmf_set_integer"])

    def _pmf_set_string(self, c, vr, n, values):
        ffi, fname = self.ffi, self.fname["_pmf_set_string"]
        if n:
            vals = []
            for i in range(n):
                if values[i] == ffi.NULL:
                    raise FmuError(f"{fname}: NULL string")
                vals.append(ffi.string(values[i]).decode(errors="replace"))
            self.instance(c).write(ffi.unpack(vr, n), vals, "String", fname)

    def _pmf_no_variables(self, c, fname, type_name, vr, n):
        self.instance(c)
        if n:
            fname = self.ffi.string(fname).decode()
            type_name = self.ffi.string(type_name).decode()
            raise FmuError(f"{fname}: this FMU has no {type_name} variables (value references "
                           f"{self.ffi.unpack(vr, n)})")

    # ================================================================ FMU state
    def _keep(self, inst: Instance, snap: Snapshot) -> int:
        sid = next(self._state_ids)
        self.states[sid] = (inst.id, snap)
        inst.states.add(sid)
        return sid

    def _state(self, inst: Instance, sid) -> Snapshot:
        entry = self.states.get(int(sid))
        if entry is None or entry[0] != inst.id:
            raise FmuError(f"unknown FMU state {int(sid):#x} (freed, or taken from another instance)")
        return entry[1]

    def _pmf_get_state(self, c, state):
        inst = self.instance(c)
        snap = inst.snapshot()
        sid = int(state[0])
        if sid and sid in inst.states:
            self.states[sid] = (inst.id, snap)
        else:
            state[0] = self._keep(inst, snap)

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
        state[0] = self._keep(inst, inst.decode(bytes(self.ffi.buffer(data, size))))


#: (callback, FMI 2 name, FMI 3 name) of every extern "Python" callback of ``capi/fmu/callbacks.h``.
CALLBACKS = (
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
    missing = [name for name in callbacks if name not in b.fname or not hasattr(b, name)]
    if missing:
        raise RuntimeError(f"pymoorfem.abi.fmu has no implementation for: {', '.join(missing)}")
    for name in callbacks:
        attach(ffi, b.callback(name), None if name == "_pmf_free_instance" else int(Status.FATAL))
    _BINDINGS.append(b)
    return b
