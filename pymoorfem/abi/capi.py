"""The Python side of pymoorfem's MoorDyn C ABI (``libmoordyn.so.2``, built by :mod:`pymoorfem.abi.capi_build`).

Every exported C function of MoorDyn's headers (``capi/include``) is a thin C wrapper that starts
the embedded interpreter if needed (``capi/embed_common.c``) and calls the cffi ``extern "Python"``
callback ``_pymd_<name>``.  :func:`bind` attaches the implementations below to those callbacks.
Each one: looks up the handle, views the arrays, calls **one backend function**, and maps any
exception to a MoorDyn code.  No exception ever crosses the ABI.

Backend
-------
The backend is a module with the functions of the ``moordyn`` PyPI package (same names, same
arguments, handles are opaque Python objects).  It is ``pymoorfem.moordyn`` unless the environment
variable ``PYMOORFEM_CAPI_BACKEND`` names another importable module (the tests use a fake one; the
real ``moordyn`` package also works, as long as our library is not in the process's global symbol
scope).  ``PYMOORFEM_CAPI_PATH`` (``os.pathsep``-separated) is put in front of ``sys.path`` before
anything is imported.  The backend is imported on the first call that needs it.

Backend contract (what the C layer calls, and how it reads the results)
~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~
* Errors: raise.  A :class:`pymoorfem.errors.PymoorfemError` maps to its ``.code``, so does any
  other exception with an integer ``.code`` that is a MoorDyn code (``pymoorfem.moordyn.MoorDynError``,
  a RuntimeError), ``NotImplementedError`` to ``MOORDYN_NON_IMPLEMENTED``, ``MemoryError`` to ``MOORDYN_MEM_ERROR``,
  anything else to ``MOORDYN_UNHANDLED_ERROR``.  Functions returning a status may instead return a
  MoorDyn code (``int``, 0 = success) or ``None`` (success), like the ``moordyn`` package.
* A function the backend does not define makes the C call return ``MOORDYN_NON_IMPLEMENTED``
  (handle getters return ``NULL``), with a message.
* Arrays come in as Python ``list`` of ``float`` (fresh copies: the backend may keep them); arrays
  going out may be any sequence (list, tuple, 1-D numpy array); matrices may be nested sequences
  or 2-D arrays, they are flattened row by row.
* ``Create(path) -> system``.  ``path`` is never empty: a NULL or "" file name is replaced by
  ``"Mooring/lines.txt"`` here.  A missing file should raise ``InputFileError`` (-1).
* ``NCoupledDOF(system) -> int``, called once right after ``Create`` and cached.
* ``Init(system, x, xd)``, ``Init_NoIC(system, x, xd)`` (lists of NCoupledDOF floats; empty lists
  when NCoupledDOF is 0).
* ``Step(system, x, xd, t, dt) -> forces`` (NCoupledDOF floats).  ``t`` is the host's value
  (MoorDyn ignores it).  With ``dt <= 0`` the backend must integrate nothing and return the
  current forces.
* **Time.** ``GetTime(system) -> float``: the system's internal time [s], 0 after ``Init``,
  advanced by each ``Step`` (sum of its internal sub-steps).  After a successful ``Step`` with
  ``dt > 0`` the C layer writes ``GetTime(system)`` into ``*t``.  ``GetTime`` is optional: without
  it the C layer keeps its own clock per system (reset by Init, ``+= dt`` per successful step).
* ``Close(system)``.
* ``GetNumberLines/Points/Bodies/Rods(system) -> int``; ``GetLine/GetPoint/GetBody/GetRod(system,
  i) -> object`` with ``1 <= i <= count`` (the C layer checks the range first; ``None`` means
  "no such object").  Counts are cached per system (the point count is refreshed after
  ``BreakLine``).  ``GetWaves(system)``, ``GetSeafloor(system) -> object or None``.
* Object getters take the backend object: ``GetLineID, GetLineN`` (segments; node indices are
  checked here against it), ``GetLineNumberNodes, GetLineUnstretchedLength, GetLineNodePos/Vel/
  Force/Ten/BendStiff/Weight/Drag/FroudeKrilov/SeabedForce(line, i) -> 3 floats``,
  ``GetLineNodeCurv(line, i) -> float``, ``GetLineNodeM(line, i) -> 3x3``, ``GetLineFairTen,
  GetLineMaxTen -> float``, ``SetLineUnstretchedLength(Vel)/SetLineConstantEA(line, value)``,
  ``IsLineConstantEA/IsLinePressBend -> bool``, ``SetLinePressBend(line, bool)``,
  ``SetLinePressInt(line, N+1 floats)``;
  ``GetPointID/Type -> int``, ``GetPointPos/Vel/Force -> 3``, ``GetPointM -> 3x3``,
  ``GetPointNAttached -> int``, ``GetPointAttached(point, i) -> (line object, end 0|1)``
  (the line is found again through ``GetLineID``, which must equal its 1-based index);
  ``GetBodyID/Type -> int``, ``GetBodyState -> (6, 6)``, ``GetBodyPos/Angle/Vel/AngVel -> 3``,
  ``GetBodyForce -> 6``, ``GetBodyM -> 6x6``; ``GetRodID/Type/N/NumberNodes -> int``,
  ``GetRodForce -> 6``, ``GetRodM -> 6x6``, ``GetRodNodePos/Vel(rod, i) -> 3``;
  ``GetWavesKin(waves, x, y, z, seafloor or None) -> (U3, Ud3, zeta, PDyn)``;
  ``GetDepthAt(seafloor, x, y)``, ``GetAverageDepth(seafloor)``, ``GetMinDepth(seafloor) -> float``;
  ``Save*VTK(object, path)``.
* ``GetFASTtens(system, n) -> (FairHTen, FairVTen, AnchHTen, AnchVTen)``, each n floats.
* ``GetDt/GetCFL(system) -> float``, ``SetDt/SetCFL(system, float)``,
  ``GetTimeScheme(system) -> str``, ``SetTimeScheme(system, str)``.
* ``Serialize(system) -> bytes``, ``Deserialize(system, bytes)``; ``Save/Load/SaveState/LoadState/
  SaveVTK(system, path)``.
* ``SetVerbosity/SetLogLevel(system, int)``, ``SetLogFile(system, path)``, ``Log(system, level,
  msg)``.  ``Log`` is also how this layer reports errors of a live system (level 3), so the
  backend's verbosity and log file apply to them; errors with no usable system (NULL or stale
  handle, failed Create) go straight to stderr.
* ``ExternalWaveKinInit/ExternalWaveKinGetN(system) -> int``,
  ``ExternalWaveKinGetCoordinates(system) -> 3n floats``,
  ``ExternalWaveKinSet(system, U 3n, Ud 3n, t)``.  ``BreakLine(system, point, line)``.

MoorDyn semantics honoured here (the C edge; the physics lives in the backend)
-----------------------------------------------------------------------------
1.  ``MoorDyn_Create`` returns NULL on any error (missing file, parse error, backend import
    failure, embedded Python not starting), printing "Error (code) during the Mooring System
    creation: ...".  NULL or "" means "Mooring/lines.txt".  Any number of instances may coexist.
2.  Handles are integer ids, never pointers to Python objects: a system is ``id << 32``, an
    object ``id << 32 | kind << 24 | index`` (kind 1 line, 2 point, 3 body, 4 rod, 5 waves,
    6 seafloor; index 1-based).  Ids are never reused, so a handle of a closed system, a handle of
    the wrong kind, a NULL or a foreign pointer all give ``MOORDYN_INVALID_VALUE`` (-6) and a
    message, or NULL from the handle getters.  The same (system, kind, index) always yields the
    same handle value.
3.  NULL output pointers give -6 (MoorDyn would crash).  Init's x/xd may be NULL only when
    NCoupledDOF is 0.
4.  ``MoorDyn_Get{Line,Point,Body,Rod}``: 1-based; 0 or > count gives NULL and "There is not such
    line i".  Node indices of line and rod getters are 0..N; i > N gives -6.
5.  ``MoorDyn_Step``: x, xd at the start of the interval; f receives NCoupledDOF forces; on
    success with ``*dt > 0``, ``*t`` is overwritten with the internal time (see "Time");
    ``*dt`` is never modified; with ``*dt <= 0`` only f is refilled and ``*t`` is left alone; on
    error ``*t`` is left alone.  If a returned force is NaN or infinite the call returns
    ``MOORDYN_NAN_ERROR`` (-4) (f is still written).  Calls on one system are serialised by a
    per-system lock (Init, Step, Close); different systems only share the GIL.
6.  ``MoorDyn_GetFASTtens``: ``*numLines`` > number of lines (or < 0) gives -6; 0 does nothing.
7.  ``MoorDyn_GetTimeScheme``: writes the whole name plus NUL when ``name`` is not NULL (the
    buffer must be large enough, as in MoorDyn) and the length including the NUL into
    ``*name_len`` when that is not NULL.
8.  ``MoorDyn_Serialize``: ``*size`` in bytes; call once with ``data`` NULL for the size, then
    with a buffer.  The blob is ``u64 payload length`` + the backend's bytes, zero-padded to a
    multiple of 8, so that ``MoorDyn_Deserialize`` (which gets no size) knows how much to read.
    ``Deserialize(NULL)`` gives -6.
9.  ``MoorDyn_ExternalWaveKinSet`` reads 3n values of U and Ud, n from ``ExternalWaveKinGetN``.
10. Legacy v1 API (one process-wide system, the "singleton"):
    ``MoorDynInit(x, xd, file)`` = Create + Init; -255 if Create fails; if Init fails its code is
    returned and the new system is closed (MoorDyn leaks it); on success any previous singleton is
    closed and replaced.  ``MoorDynStep`` = ``MoorDyn_Step`` on the singleton, -6 without one.
    ``MoorDynClose`` -6 without one.  ``externalWaveKinInit()`` returns the number of points, 0
    without a system or on error.  ``GetFairTen(line)`` returns -1.0 without a system or for a bad
    line (MoorDyn returns an indeterminate value for a bad line).  ``GetFASTtens``,
    ``GetPointPos``, ``GetPointForce``, ``GetNodePos`` return -5 (MOORDYN_MEM_ERROR) without a
    system, -6 for bad indices.  ``getWaveKinCoordinates``/``setWaveKin`` log and do nothing
    without a system.  ``AllOutput`` is a no-op (message once), ``SetDisableConsole`` is a no-op.
11. Not supported by the model, hence ``MOORDYN_NON_IMPLEMENTED`` (-7) or NULL, unless the backend
    provides the function: rods, waves, seafloor, external wave kinematics, VTK output,
    BreakLine, CFL, pressure bending/internal pressure, ... (decided by the backend: a missing
    function or ``NotImplementedError``/``UnsupportedFeatureError``).  With the default backend
    ``pymoorfem.moordyn`` (checked by ``tests/capi/test_ctypes_real.py``), -7 with an
    "Error (-7) in MoorDyn_X" message: ``ExternalWaveKinInit/GetN/GetCoordinates/Set``,
    ``BreakLine``, ``SaveVTK``, ``GetCFL``, ``SetCFL``, ``SetTimeScheme`` (generalised-alpha only),
    ``SetLineUnstretchedLength(Vel)``, ``SetLineConstantEA``, ``SetLinePressBend``,
    ``SetLinePressInt``, ``Save{Line,Point,Body}VTK``, ``GetBodyM``; NULL: ``GetWaves``,
    ``GetSeafloor``, ``GetRod`` (no rods: count 0), hence -6 from every ``Waves.h``,
    ``Seafloor.h`` and ``Rod.h`` getter (NULL handle).  ``externalWaveKinInit()`` returns 0.
    Constant answers: ``IsLinePressBend`` false, ``GetLineNodeCurv`` 0, ``GetNumberRods`` 0.  A
    file using an unsupported feature (rods, line failure, ...) makes Create return NULL with
    "Error (-7) during the Mooring System creation: ... unsupported feature: rods ...".
12. Errors are reported on stderr (or through the backend's ``Log``) as
    "Error (code) in MoorDyn_X: message"; unexpected exceptions add their traceback.
"""
from __future__ import annotations

import enum
import importlib
import itertools
import math
import os
import struct
import sys
import threading
import traceback

from pymoorfem.errors import MoorDynCode, PymoorfemError

__all__ = ["bind", "Binding", "Kind", "encode_handle", "decode_handle", "BACKEND_ENV", "PATH_ENV",
           "DEFAULT_BACKEND", "DEFAULT_INPUT"]

BACKEND_ENV = "PYMOORFEM_CAPI_BACKEND"
PATH_ENV = "PYMOORFEM_CAPI_PATH"
DEFAULT_BACKEND = "pymoorfem.moordyn"
DEFAULT_INPUT = "Mooring/lines.txt"

SUCCESS = int(MoorDynCode.SUCCESS)
INVALID_VALUE = int(MoorDynCode.INVALID_VALUE)
MEM_ERROR = int(MoorDynCode.MEM_ERROR)
NAN_ERROR = int(MoorDynCode.NAN_ERROR)
NON_IMPLEMENTED = int(MoorDynCode.NON_IMPLEMENTED)
UNHANDLED = int(MoorDynCode.UNHANDLED_ERROR)
_CODES = frozenset(int(c) for c in MoorDynCode if int(c) != 0)
LEVEL_ERR = 3


class Kind(enum.IntEnum):
    """What a handle refers to (bits 24..31 of the handle value)."""

    SYSTEM = 0
    LINE = 1
    POINT = 2
    BODY = 3
    ROD = 4
    WAVES = 5
    SEAFLOOR = 6


_C_TYPE = {Kind.SYSTEM: "MoorDyn", Kind.LINE: "MoorDynLine", Kind.POINT: "MoorDynPoint",
           Kind.BODY: "MoorDynBody", Kind.ROD: "MoorDynRod", Kind.WAVES: "MoorDynWaves",
           Kind.SEAFLOOR: "MoorDynSeafloor"}
_NOUN = {Kind.SYSTEM: "system", Kind.LINE: "line", Kind.POINT: "point", Kind.BODY: "body",
         Kind.ROD: "rod", Kind.WAVES: "waves", Kind.SEAFLOOR: "seafloor"}
_COUNTER = {Kind.LINE: "GetNumberLines", Kind.POINT: "GetNumberPoints",
            Kind.BODY: "GetNumberBodies", Kind.ROD: "GetNumberRods"}
_GETTER = {Kind.LINE: "GetLine", Kind.POINT: "GetPoint", Kind.BODY: "GetBody", Kind.ROD: "GetRod"}
_SEGMENTS = {Kind.LINE: "GetLineN", Kind.ROD: "GetRodN"}

_SYS_SHIFT = 32
_KIND_SHIFT = 24
_INDEX_MASK = (1 << _KIND_SHIFT) - 1


def encode_handle(system_id: int, kind: Kind, index: int = 0) -> int:
    """The integer value of a handle (a system has kind SYSTEM and index 0)."""
    if not 0 <= index <= _INDEX_MASK:
        raise ValueError(f"object index {index} out of range")
    return (system_id << _SYS_SHIFT) | (int(kind) << _KIND_SHIFT) | index


def decode_handle(value: int) -> tuple[int, int, int]:
    """(system id, kind, index) of a handle value."""
    return value >> _SYS_SHIFT, (value >> _KIND_SHIFT) & 0xFF, value & _INDEX_MASK


class CapiError(Exception):
    """An error detected by the C edge itself (bad handle, bad argument, missing backend function)."""

    def __init__(self, code: int, message: str):
        self.code = int(code)
        super().__init__(message)


def _invalid(message: str) -> CapiError:
    return CapiError(INVALID_VALUE, message)


def error_code(exc: BaseException) -> int:
    """The MoorDyn code an exception maps to."""
    if isinstance(exc, (CapiError, PymoorfemError)):
        return int(exc.code)
    code = getattr(exc, "code", None)     # the backend's MoorDynError (a RuntimeError with .code)
    if isinstance(code, int) and not isinstance(code, bool) and code in _CODES:
        return int(code)
    if isinstance(exc, NotImplementedError):
        return NON_IMPLEMENTED
    if isinstance(exc, MemoryError):
        return MEM_ERROR
    return UNHANDLED


def _status(result) -> int:
    """Read a backend status: None/True means success, an int is a MoorDyn code."""
    if result is None or result is True:
        return SUCCESS
    if isinstance(result, int) and not isinstance(result, bool):
        return int(result)
    return SUCCESS


def _flat(values) -> list:
    """A list of floats from a sequence, or from nested sequences / a 2-D array (row by row)."""
    out = []
    for v in values:
        if hasattr(v, "__len__"):
            out.extend(v)
        else:
            out.append(v)
    return out


_UNSET = object()


class _System:
    __slots__ = ("id", "value", "cdata", "s", "ndof", "lock", "clock", "counts", "objects",
                 "closed")

    def __init__(self, sid, value, cdata, s, ndof):
        self.id = sid
        self.value = value
        self.cdata = cdata
        self.s = s
        self.ndof = ndof
        self.lock = threading.Lock()
        self.clock = 0.0
        self.counts = {}
        self.objects = []
        self.closed = False


class _Object:
    __slots__ = ("system", "kind", "index", "obj", "cdata", "segments")

    def __init__(self, system, kind, index, obj, cdata):
        self.system = system
        self.kind = kind
        self.index = index
        self.obj = obj
        self.cdata = cdata
        self.segments = None


class Binding:
    """The handle registry and the implementations of every C entry point, for one cffi ``ffi``.

    Methods named ``c_<C name>`` implement the C function of that name; they raise on error and
    :meth:`extern` wraps them so that the exception becomes a MoorDyn code.
    """

    def __init__(self, ffi, backend=None):
        self.ffi = ffi
        self.NULL = ffi.NULL
        self._backend = backend
        self._fns = {}
        self.systems = {}          # handle value -> _System
        self.objects = {}          # handle value -> _Object
        self._ids = itertools.count(1)
        self.singleton = None      # legacy v1 API system
        self._alloutput_said = False
        self._gettime = _UNSET     # backend GetTime, or None when it has none

    # ------------------------------------------------------------------ backend access
    @property
    def backend(self):
        if self._backend is None:
            name = os.environ.get(BACKEND_ENV) or DEFAULT_BACKEND
            try:
                self._backend = importlib.import_module(name)
            except Exception as exc:
                raise CapiError(UNHANDLED, f"cannot import the backend module {name!r} "
                                           f"(set {BACKEND_ENV}?): {type(exc).__name__}: {exc}") from exc
        return self._backend

    def fn(self, name: str):
        """The backend function ``name``; NON_IMPLEMENTED if the backend lacks it."""
        f = self._fns.get(name)
        if f is None:
            f = getattr(self.backend, name, None)
            if f is None:
                raise CapiError(NON_IMPLEMENTED, f"{name} is not implemented by the backend "
                                                 f"{getattr(self.backend, '__name__', '?')}")
            self._fns[name] = f
        return f

    def has(self, name: str) -> bool:
        try:
            self.fn(name)
            return True
        except CapiError:
            return False

    # ------------------------------------------------------------------ reporting
    def report(self, cname: str, exc: BaseException, system: _System | None = None) -> int:
        """Log ``exc`` raised inside ``cname`` and return its MoorDyn code."""
        code = error_code(exc)
        msg = f"Error ({code}) in {cname}: {exc}"
        if code == UNHANDLED and not isinstance(exc, CapiError):
            msg += "\n" + "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))
        self.log(msg, system)
        return code

    def log(self, msg: str, system: _System | None = None) -> None:
        if system is not None and not system.closed:
            log = getattr(self._backend, "Log", None) if self._backend is not None else None
            if log is not None:
                try:
                    log(system.s, LEVEL_ERR, msg)
                    return
                except Exception:
                    pass
        try:
            sys.stderr.write(msg.rstrip("\n") + "\n")
            sys.stderr.flush()
        except Exception:
            pass

    def extern(self, cname: str, ret: str):
        """The callback for C function ``cname`` (returning ``ret``): never raises."""
        impl = getattr(self, "c_" + cname)
        ffi = self.ffi
        if ret == "void":
            error, is_code = None, False
        elif ret == "double":
            error, is_code = -1.0, False
        elif ret == "int":
            error, is_code = (0, False) if cname == "externalWaveKinInit" else (UNHANDLED, True)
        else:
            error, is_code = ffi.NULL, False
        report = self.report
        systems = self.systems
        objects = self.objects

        def callback(*args):
            try:
                return impl(*args)
            except BaseException as exc:  # nothing may cross the ABI
                system = None
                if args and isinstance(args[0], ffi.CData):
                    try:
                        v = int(ffi.cast("uintptr_t", args[0]))
                        system = systems.get(v)
                        if system is None and v in objects:
                            system = objects[v].system
                    except Exception:
                        system = None
                try:
                    code = report(cname, exc, system)
                except BaseException:
                    code = UNHANDLED
                return code if is_code else error

        callback.__name__ = "_pymd_" + cname
        callback.__qualname__ = callback.__name__
        return callback, error

    # ------------------------------------------------------------------ handles
    def _value(self, h) -> int:
        return int(self.ffi.cast("uintptr_t", h))

    def system(self, h) -> _System:
        v = int(self.ffi.cast("uintptr_t", h))
        e = self.systems.get(v)
        if e is None:
            if v == 0:
                raise _invalid("Null system received")
            raise _invalid(f"unknown or closed system handle {v:#x}")
        return e

    def object(self, h, kind: Kind) -> _Object:
        v = int(self.ffi.cast("uintptr_t", h))
        o = self.objects.get(v)
        if o is None or o.kind != kind:
            if v == 0:
                raise _invalid(f"Null {_NOUN[kind]} received")
            if o is not None:
                raise _invalid(f"handle {v:#x} is a {_NOUN[o.kind]}, not a {_NOUN[kind]}")
            raise _invalid(f"unknown {_NOUN[kind]} handle {v:#x} (closed system?)")
        return o

    def count(self, e: _System, kind: Kind) -> int:
        n = e.counts.get(kind)
        if n is None:
            n = e.counts[kind] = int(self.fn(_COUNTER[kind])(e.s))
        return n

    def child(self, e: _System, kind: Kind, index: int) -> _Object:
        """The object ``index`` (1-based) of ``kind`` in system ``e``, registered on first use."""
        value = encode_handle(e.id, kind, index)
        o = self.objects.get(value)
        if o is not None:
            return o
        if kind in _COUNTER:
            n = self.count(e, kind)
            if not 1 <= index <= n:
                raise _invalid(f"There is not such {_NOUN[kind]} {index} (1..{n})")
            obj = self.fn(_GETTER[kind])(e.s, index)
        else:
            obj = self.fn("GetWaves" if kind == Kind.WAVES else "GetSeafloor")(e.s)
        if obj is None:
            raise _invalid(f"the system has no {_NOUN[kind]} {index}")
        o = _Object(e, kind, index, obj, self.ffi.cast(_C_TYPE[kind], value))
        self.objects[value] = o
        e.objects.append(value)
        return o

    def segments(self, o: _Object) -> int:
        if o.segments is None:
            o.segments = int(self.fn(_SEGMENTS[o.kind])(o.obj))
        return o.segments

    def node(self, o: _Object, i: int) -> None:
        n = self.segments(o)
        if not 0 <= i <= n:
            raise _invalid(f"Asking node {i} of {_NOUN[o.kind]} {o.index}, which only has {n + 1} nodes")

    # ------------------------------------------------------------------ array helpers
    def need(self, *ptrs) -> None:
        for p in ptrs:
            if p == self.NULL:
                raise _invalid("NULL pointer argument")

    def put(self, out, n: int, values, what: str = "values") -> list:
        vals = values if type(values) is list else list(values)
        if vals and hasattr(vals[0], "__len__"):
            vals = _flat(vals)
        if len(vals) != n:
            raise CapiError(UNHANDLED, f"the backend returned {len(vals)} {what}, expected {n}")
        out[0:n] = vals
        return vals

    def string(self, p, default: str | None = None) -> str:
        if p == self.NULL:
            if default is not None:
                return default
            raise _invalid("NULL string argument")
        return os.fsdecode(self.ffi.string(p))

    # ================================================================== MoorDyn2.h
    def c_MoorDyn_Create(self, infilename):
        path = self.string(infilename, DEFAULT_INPUT) or DEFAULT_INPUT
        try:
            s = self.fn("Create")(path)
            if s is None:
                raise CapiError(UNHANDLED, f"the backend returned no system for {path!r}")
        except BaseException as exc:
            code = error_code(exc)
            self.log(f"Error ({code}) during the Mooring System creation: {exc}")
            if code == UNHANDLED and not isinstance(exc, CapiError):
                self.log("".join(traceback.format_exception(type(exc), exc, exc.__traceback__)))
            return self.NULL
        try:
            ndof = int(self.fn("NCoupledDOF")(s))
        except BaseException as exc:
            self.log(f"Error ({error_code(exc)}) during the Mooring System creation: "
                     f"NCoupledDOF failed: {exc}")
            try:
                self.fn("Close")(s)
            except Exception:
                pass
            return self.NULL
        sid = next(self._ids)
        value = encode_handle(sid, Kind.SYSTEM)
        e = _System(sid, value, self.ffi.cast("MoorDyn", value), s, ndof)
        self.systems[value] = e
        return e.cdata

    def c_MoorDyn_NCoupledDOF(self, system, n):
        e = self.system(system)
        self.need(n)
        n[0] = e.ndof
        return SUCCESS

    def c_MoorDyn_SetVerbosity(self, system, verbosity):
        return _status(self.fn("SetVerbosity")(self.system(system).s, verbosity))

    def c_MoorDyn_SetLogFile(self, system, log_path):
        e = self.system(system)
        return _status(self.fn("SetLogFile")(e.s, self.string(log_path)))

    def c_MoorDyn_SetLogLevel(self, system, verbosity):
        return _status(self.fn("SetLogLevel")(self.system(system).s, verbosity))

    def c_MoorDyn_Log(self, system, level, msg):
        e = self.system(system)
        return _status(self.fn("Log")(e.s, level, self.string(msg)))

    def _vectors(self, e: _System, x, xd):
        n = e.ndof
        if n == 0:
            return [], []
        if x == self.NULL or xd == self.NULL:
            raise _invalid(f"NULL x or xd with {n} coupled DOFs")
        unpack = self.ffi.unpack
        return unpack(x, n), unpack(xd, n)

    def _init(self, e: _System, x, xd, which: str) -> int:
        xs, xds = self._vectors(e, x, xd)
        with e.lock:
            if e.closed:
                raise _invalid("the system was closed")
            rc = _status(self.fn(which)(e.s, xs, xds))
            e.clock = 0.0
        return rc

    def c_MoorDyn_Init(self, system, x, xd):
        return self._init(self.system(system), x, xd, "Init")

    def c_MoorDyn_Init_NoIC(self, system, x, xd):
        return self._init(self.system(system), x, xd, "Init_NoIC")

    def _step(self, e: _System, x, xd, f, t, dt) -> int:
        if f == self.NULL and e.ndof or t == self.NULL or dt == self.NULL:
            raise _invalid("NULL f, t or dt")
        xs, xds = self._vectors(e, x, xd)
        h = dt[0]
        step = self.fn("Step")
        with e.lock:
            if e.closed:
                raise _invalid("the system was closed")
            forces = step(e.s, xs, xds, t[0], h)
            if h > 0.0:
                e.clock += h
                gettime = self._gettime
                if gettime is _UNSET:
                    gettime = self._gettime = getattr(self.backend, "GetTime", None)
                now = float(gettime(e.s)) if gettime is not None else e.clock
        n = e.ndof
        vals = self.put(f, n, forces, "forces") if n else []
        if h > 0.0:
            t[0] = now
        if not math.isfinite(sum(vals)):
            self.log(f"Error ({NAN_ERROR}) in MoorDyn_Step: NaN or infinite coupling force", e)
            return NAN_ERROR
        return SUCCESS

    def c_MoorDyn_Step(self, system, x, xd, f, t, dt):
        return self._step(self.system(system), x, xd, f, t, dt)

    def _close(self, e: _System) -> int:
        with e.lock:
            if e.closed:
                raise _invalid("the system was already closed")
            e.closed = True
            self.systems.pop(e.value, None)
            for v in e.objects:
                self.objects.pop(v, None)
            e.objects.clear()
            if self.singleton is e:
                self.singleton = None
            return _status(self.fn("Close")(e.s))

    def c_MoorDyn_Close(self, system):
        return self._close(self.system(system))

    def c_MoorDyn_GetWaves(self, system):
        return self.child(self.system(system), Kind.WAVES, 1).cdata

    def c_MoorDyn_GetSeafloor(self, system):
        return self.child(self.system(system), Kind.SEAFLOOR, 1).cdata

    def _uint_out(self, fname, system, n):
        e = self.system(system)
        self.need(n)
        n[0] = int(self.fn(fname)(e.s))
        return SUCCESS

    def c_MoorDyn_ExternalWaveKinInit(self, system, n):
        return self._uint_out("ExternalWaveKinInit", system, n)

    def c_MoorDyn_ExternalWaveKinGetN(self, system, n):
        return self._uint_out("ExternalWaveKinGetN", system, n)

    def _wavekin_coordinates(self, e: _System, r) -> int:
        self.need(r)
        vals = _flat(self.fn("ExternalWaveKinGetCoordinates")(e.s))
        if vals:
            r[0:len(vals)] = vals
        return SUCCESS

    def c_MoorDyn_ExternalWaveKinGetCoordinates(self, system, r):
        return self._wavekin_coordinates(self.system(system), r)

    def _wavekin_set(self, e: _System, U, Ud, t) -> int:
        n = int(self.fn("ExternalWaveKinGetN")(e.s))
        if n == 0:
            raise _invalid("no external wave kinematics points (call ExternalWaveKinInit first)")
        self.need(U, Ud)
        unpack = self.ffi.unpack
        return _status(self.fn("ExternalWaveKinSet")(e.s, unpack(U, 3 * n), unpack(Ud, 3 * n), t))

    def c_MoorDyn_ExternalWaveKinSet(self, system, U, Ud, t):
        return self._wavekin_set(self.system(system), U, Ud, t)

    def _count_out(self, system, n, kind):
        e = self.system(system)
        self.need(n)
        n[0] = self.count(e, kind)
        return SUCCESS

    def c_MoorDyn_GetNumberBodies(self, system, n):
        return self._count_out(system, n, Kind.BODY)

    def c_MoorDyn_GetNumberRods(self, system, n):
        return self._count_out(system, n, Kind.ROD)

    def c_MoorDyn_GetNumberPoints(self, system, n):
        return self._count_out(system, n, Kind.POINT)

    def c_MoorDyn_GetNumberLines(self, system, n):
        return self._count_out(system, n, Kind.LINE)

    def c_MoorDyn_GetBody(self, system, b):
        return self.child(self.system(system), Kind.BODY, b).cdata

    def c_MoorDyn_GetRod(self, system, r):
        return self.child(self.system(system), Kind.ROD, r).cdata

    def c_MoorDyn_GetPoint(self, system, p):
        return self.child(self.system(system), Kind.POINT, p).cdata

    def c_MoorDyn_GetLine(self, system, l):
        return self.child(self.system(system), Kind.LINE, l).cdata

    def _fast_tens(self, e: _System, numLines, fh, fv, ah, av) -> int:
        self.need(numLines)
        n = int(numLines[0])
        nlines = self.count(e, Kind.LINE)
        if not 0 <= n <= nlines:
            raise _invalid(f"There is not {n} lines (the system has {nlines})")
        if n == 0:
            return SUCCESS
        self.need(fh, fv, ah, av)
        tens = self.fn("GetFASTtens")(e.s, n)
        if len(tens) != 4:
            raise CapiError(UNHANDLED, "GetFASTtens must return 4 sequences")
        for out, vals in zip((fh, fv, ah, av), tens):
            self.put(out, n, vals, "tensions")
        return SUCCESS

    def c_MoorDyn_GetFASTtens(self, system, numLines, FairHTen, FairVTen, AnchHTen, AnchVTen):
        return self._fast_tens(self.system(system), numLines, FairHTen, FairVTen, AnchHTen, AnchVTen)

    def c_MoorDyn_BreakLine(self, system, point, line):
        e = self.system(system)
        p = self.object(point, Kind.POINT)
        ln = self.object(line, Kind.LINE)
        if p.system is not e or ln.system is not e:
            raise _invalid("the point and the line must belong to the system")
        rc = _status(self.fn("BreakLine")(e.s, p.obj, ln.obj))
        e.counts.pop(Kind.POINT, None)
        return rc

    def _double_out(self, fname, system, out):
        e = self.system(system)
        self.need(out)
        out[0] = float(self.fn(fname)(e.s))
        return SUCCESS

    def c_MoorDyn_GetDt(self, system, dt):
        return self._double_out("GetDt", system, dt)

    def c_MoorDyn_SetDt(self, system, dt):
        return _status(self.fn("SetDt")(self.system(system).s, dt))

    def c_MoorDyn_GetCFL(self, system, cfl):
        return self._double_out("GetCFL", system, cfl)

    def c_MoorDyn_SetCFL(self, system, cfl):
        return _status(self.fn("SetCFL")(self.system(system).s, cfl))

    def c_MoorDyn_GetTimeScheme(self, system, name, name_len):
        e = self.system(system)
        raw = str(self.fn("GetTimeScheme")(e.s)).encode() + b"\0"
        if name != self.NULL:
            self.ffi.memmove(name, raw, len(raw))
        if name_len != self.NULL:
            name_len[0] = len(raw)
        return SUCCESS

    def _path_call(self, fname, system, path):
        e = self.system(system)
        return _status(self.fn(fname)(e.s, self.string(path)))

    def c_MoorDyn_SetTimeScheme(self, system, name):
        return self._path_call("SetTimeScheme", system, name)

    def c_MoorDyn_SaveState(self, system, filepath):
        return self._path_call("SaveState", system, filepath)

    def c_MoorDyn_LoadState(self, system, filepath):
        return self._path_call("LoadState", system, filepath)

    def c_MoorDyn_Save(self, system, filepath):
        return self._path_call("Save", system, filepath)

    def c_MoorDyn_Load(self, system, filepath):
        return self._path_call("Load", system, filepath)

    def c_MoorDyn_SaveVTK(self, system, filename):
        return self._path_call("SaveVTK", system, filename)

    def c_MoorDyn_Serialize(self, system, size, data):
        e = self.system(system)
        payload = bytes(self.fn("Serialize")(e.s))
        blob = struct.pack("<Q", len(payload)) + payload + b"\0" * (-len(payload) % 8)
        if size != self.NULL:
            size[0] = len(blob)
        if data != self.NULL:
            self.ffi.memmove(data, blob, len(blob))
        return SUCCESS

    def c_MoorDyn_Deserialize(self, system, data):
        e = self.system(system)
        if data == self.NULL:
            raise _invalid("No data has been provided to MoorDyn_Deserialize()")
        n = int(data[0])
        if n > 1 << 40:
            raise _invalid(f"not a pymoorfem serialisation blob (payload length {n})")
        payload = self.ffi.buffer(self.ffi.cast("char *", data) + 8, n)[:]
        return _status(self.fn("Deserialize")(e.s, payload))

    # ================================================================== per-object getters
    def _obj_scalar(self, h, kind, fname, out, conv):
        o = self.object(h, kind)
        self.need(out)
        out[0] = conv(self.fn(fname)(o.obj))
        return SUCCESS

    def _obj_vector(self, h, kind, fname, out, n):
        o = self.object(h, kind)
        self.need(out)
        self.put(out, n, self.fn(fname)(o.obj))
        return SUCCESS

    def _node_vector(self, h, kind, fname, i, out, n):
        o = self.object(h, kind)
        self.node(o, i)
        self.need(out)
        self.put(out, n, self.fn(fname)(o.obj, i))
        return SUCCESS

    def _obj_set(self, h, kind, fname, value):
        o = self.object(h, kind)
        return _status(self.fn(fname)(o.obj, value))

    def _obj_path(self, h, kind, fname, path):
        o = self.object(h, kind)
        return _status(self.fn(fname)(o.obj, self.string(path)))

    # --- Line.h
    def c_MoorDyn_GetLineID(self, l, id):
        return self._obj_scalar(l, Kind.LINE, "GetLineID", id, int)

    def c_MoorDyn_GetLineN(self, l, n):
        o = self.object(l, Kind.LINE)
        self.need(n)
        n[0] = self.segments(o)
        return SUCCESS

    def c_MoorDyn_GetLineNumberNodes(self, l, n):
        return self._obj_scalar(l, Kind.LINE, "GetLineNumberNodes", n, int)

    def c_MoorDyn_GetLineUnstretchedLength(self, l, ul):
        return self._obj_scalar(l, Kind.LINE, "GetLineUnstretchedLength", ul, float)

    def c_MoorDyn_SetLineUnstretchedLength(self, l, ul):
        return self._obj_set(l, Kind.LINE, "SetLineUnstretchedLength", ul)

    def c_MoorDyn_SetLineUnstretchedLengthVel(self, l, v):
        return self._obj_set(l, Kind.LINE, "SetLineUnstretchedLengthVel", v)

    def c_MoorDyn_IsLineConstantEA(self, l, b):
        return self._obj_scalar(l, Kind.LINE, "IsLineConstantEA", b, lambda v: 1 if v else 0)

    def c_MoorDyn_GetLineConstantEA(self, l, EA):
        return self._obj_scalar(l, Kind.LINE, "GetLineConstantEA", EA, float)

    def c_MoorDyn_SetLineConstantEA(self, l, EA):
        return self._obj_set(l, Kind.LINE, "SetLineConstantEA", EA)

    def c_MoorDyn_IsLinePressBend(self, l, b):
        return self._obj_scalar(l, Kind.LINE, "IsLinePressBend", b, lambda v: 1 if v else 0)

    def c_MoorDyn_SetLinePressBend(self, l, b):
        return self._obj_set(l, Kind.LINE, "SetLinePressBend", bool(b))

    def c_MoorDyn_SetLinePressInt(self, l, p):
        o = self.object(l, Kind.LINE)
        self.need(p)
        return _status(self.fn("SetLinePressInt")(o.obj, self.ffi.unpack(p, self.segments(o) + 1)))

    def c_MoorDyn_GetLineNodePos(self, l, i, pos):
        return self._node_vector(l, Kind.LINE, "GetLineNodePos", i, pos, 3)

    def c_MoorDyn_GetLineNodeVel(self, l, i, vel):
        return self._node_vector(l, Kind.LINE, "GetLineNodeVel", i, vel, 3)

    def c_MoorDyn_GetLineNodeForce(self, l, i, f):
        return self._node_vector(l, Kind.LINE, "GetLineNodeForce", i, f, 3)

    def c_MoorDyn_GetLineNodeTen(self, l, i, t):
        return self._node_vector(l, Kind.LINE, "GetLineNodeTen", i, t, 3)

    def c_MoorDyn_GetLineNodeBendStiff(self, l, i, f):
        return self._node_vector(l, Kind.LINE, "GetLineNodeBendStiff", i, f, 3)

    def c_MoorDyn_GetLineNodeWeight(self, l, i, f):
        return self._node_vector(l, Kind.LINE, "GetLineNodeWeight", i, f, 3)

    def c_MoorDyn_GetLineNodeDrag(self, l, i, f):
        return self._node_vector(l, Kind.LINE, "GetLineNodeDrag", i, f, 3)

    def c_MoorDyn_GetLineNodeFroudeKrilov(self, l, i, f):
        return self._node_vector(l, Kind.LINE, "GetLineNodeFroudeKrilov", i, f, 3)

    def c_MoorDyn_GetLineNodeSeabedForce(self, l, i, f):
        return self._node_vector(l, Kind.LINE, "GetLineNodeSeabedForce", i, f, 3)

    def c_MoorDyn_GetLineNodeCurv(self, l, i, c):
        o = self.object(l, Kind.LINE)
        self.node(o, i)
        self.need(c)
        c[0] = float(self.fn("GetLineNodeCurv")(o.obj, i))
        return SUCCESS

    def c_MoorDyn_GetLineNodeM(self, l, i, m):
        o = self.object(l, Kind.LINE)
        self.node(o, i)
        self.need(m)
        self.put(self.ffi.cast("double *", m), 9, self.fn("GetLineNodeM")(o.obj, i))
        return SUCCESS

    def c_MoorDyn_GetLineFairTen(self, l, t):
        return self._obj_scalar(l, Kind.LINE, "GetLineFairTen", t, float)

    def c_MoorDyn_GetLineMaxTen(self, l, t):
        return self._obj_scalar(l, Kind.LINE, "GetLineMaxTen", t, float)

    def c_MoorDyn_SaveLineVTK(self, l, filename):
        return self._obj_path(l, Kind.LINE, "SaveLineVTK", filename)

    # --- Point.h
    def c_MoorDyn_GetPointID(self, point, id):
        return self._obj_scalar(point, Kind.POINT, "GetPointID", id, int)

    def c_MoorDyn_GetPointType(self, point, t):
        return self._obj_scalar(point, Kind.POINT, "GetPointType", t, int)

    def c_MoorDyn_GetPointPos(self, point, pos):
        return self._obj_vector(point, Kind.POINT, "GetPointPos", pos, 3)

    def c_MoorDyn_GetPointVel(self, point, v):
        return self._obj_vector(point, Kind.POINT, "GetPointVel", v, 3)

    def c_MoorDyn_GetPointForce(self, point, f):
        return self._obj_vector(point, Kind.POINT, "GetPointForce", f, 3)

    def c_MoorDyn_GetPointM(self, point, m):
        o = self.object(point, Kind.POINT)
        self.need(m)
        self.put(self.ffi.cast("double *", m), 9, self.fn("GetPointM")(o.obj))
        return SUCCESS

    def c_MoorDyn_GetPointNAttached(self, point, n):
        return self._obj_scalar(point, Kind.POINT, "GetPointNAttached", n, int)

    def c_MoorDyn_GetPointAttached(self, point, i, l, e):
        o = self.object(point, Kind.POINT)
        self.need(l, e)
        n = int(self.fn("GetPointNAttached")(o.obj))
        if not 0 <= i < n:
            raise _invalid(f"point {o.index} has {n} attachments, asked for attachment {i}")
        line, end = self.fn("GetPointAttached")(o.obj, i)
        lo = self.child(o.system, Kind.LINE, int(self.fn("GetLineID")(line)))
        l[0] = lo.cdata
        e[0] = int(end)
        return SUCCESS

    def c_MoorDyn_SavePointVTK(self, point, filename):
        return self._obj_path(point, Kind.POINT, "SavePointVTK", filename)

    # --- Body.h
    def c_MoorDyn_GetBodyID(self, b, id):
        return self._obj_scalar(b, Kind.BODY, "GetBodyID", id, int)

    def c_MoorDyn_GetBodyType(self, b, t):
        return self._obj_scalar(b, Kind.BODY, "GetBodyType", t, int)

    def c_MoorDyn_GetBodyState(self, b, r, rd):
        o = self.object(b, Kind.BODY)
        self.need(r, rd)
        pos, vel = self.fn("GetBodyState")(o.obj)
        self.put(r, 6, pos)
        self.put(rd, 6, vel)
        return SUCCESS

    def c_MoorDyn_GetBodyPos(self, b, r):
        return self._obj_vector(b, Kind.BODY, "GetBodyPos", r, 3)

    def c_MoorDyn_GetBodyAngle(self, b, r):
        return self._obj_vector(b, Kind.BODY, "GetBodyAngle", r, 3)

    def c_MoorDyn_GetBodyVel(self, b, rd):
        return self._obj_vector(b, Kind.BODY, "GetBodyVel", rd, 3)

    def c_MoorDyn_GetBodyAngVel(self, b, rd):
        return self._obj_vector(b, Kind.BODY, "GetBodyAngVel", rd, 3)

    def c_MoorDyn_GetBodyForce(self, b, f):
        return self._obj_vector(b, Kind.BODY, "GetBodyForce", f, 6)

    def c_MoorDyn_GetBodyM(self, b, m):
        o = self.object(b, Kind.BODY)
        self.need(m)
        self.put(self.ffi.cast("double *", m), 36, self.fn("GetBodyM")(o.obj))
        return SUCCESS

    def c_MoorDyn_SaveBodyVTK(self, b, filename):
        return self._obj_path(b, Kind.BODY, "SaveBodyVTK", filename)

    # --- Rod.h
    def c_MoorDyn_GetRodID(self, rod, id):
        return self._obj_scalar(rod, Kind.ROD, "GetRodID", id, int)

    def c_MoorDyn_GetRodType(self, rod, t):
        return self._obj_scalar(rod, Kind.ROD, "GetRodType", t, int)

    def c_MoorDyn_GetRodForce(self, rod, f):
        return self._obj_vector(rod, Kind.ROD, "GetRodForce", f, 6)

    def c_MoorDyn_GetRodM(self, rod, m):
        o = self.object(rod, Kind.ROD)
        self.need(m)
        self.put(self.ffi.cast("double *", m), 36, self.fn("GetRodM")(o.obj))
        return SUCCESS

    def c_MoorDyn_GetRodN(self, rod, n):
        o = self.object(rod, Kind.ROD)
        self.need(n)
        n[0] = self.segments(o)
        return SUCCESS

    def c_MoorDyn_GetRodNumberNodes(self, rod, n):
        return self._obj_scalar(rod, Kind.ROD, "GetRodNumberNodes", n, int)

    def c_MoorDyn_GetRodNodePos(self, rod, i, pos):
        return self._node_vector(rod, Kind.ROD, "GetRodNodePos", i, pos, 3)

    def c_MoorDyn_GetRodNodeVel(self, rod, i, vel):
        return self._node_vector(rod, Kind.ROD, "GetRodNodeVel", i, vel, 3)

    def c_MoorDyn_SaveRodVTK(self, rod, filename):
        return self._obj_path(rod, Kind.ROD, "SaveRodVTK", filename)

    # --- Waves.h / Seafloor.h
    def c_MoorDyn_GetWavesKin(self, waves, x, y, z, U, Ud, zeta, PDyn, seafloor):
        w = self.object(waves, Kind.WAVES)
        sf = None if seafloor == self.NULL else self.object(seafloor, Kind.SEAFLOOR).obj
        self.need(U, Ud, zeta, PDyn)
        u, ud, eta, pdyn = self.fn("GetWavesKin")(w.obj, x, y, z, sf)
        self.put(U, 3, u)
        self.put(Ud, 3, ud)
        zeta[0] = float(eta)
        PDyn[0] = float(pdyn)
        return SUCCESS

    def c_MoorDyn_GetDepthAt(self, seafloor, x, y, depth):
        o = self.object(seafloor, Kind.SEAFLOOR)
        self.need(depth)
        depth[0] = float(self.fn("GetDepthAt")(o.obj, x, y))
        return SUCCESS

    def c_MoorDyn_GetAverageDepth(self, seafloor, avgDepth):
        return self._obj_scalar(seafloor, Kind.SEAFLOOR, "GetAverageDepth", avgDepth, float)

    def c_MoorDyn_GetMinDepth(self, seafloor, minDepth):
        return self._obj_scalar(seafloor, Kind.SEAFLOOR, "GetMinDepth", minDepth, float)

    # ================================================================== MoorDyn.h (legacy v1)
    def _legacy(self, code_without: int = MEM_ERROR) -> _System:
        e = self.singleton
        if e is None or e.closed:
            raise CapiError(code_without, "no MoorDyn system: call MoorDynInit first")
        return e

    def c_MoorDynInit(self, x, xd, infilename):
        h = self.c_MoorDyn_Create(infilename)
        if h == self.NULL:
            return UNHANDLED
        e = self.systems[self._value(h)]
        try:
            rc = self._init(e, x, xd, "Init")
        except BaseException as exc:
            rc = self.report("MoorDynInit", exc, e)
        if rc != SUCCESS:
            try:
                self._close(e)
            except BaseException:
                pass
            return rc
        old, self.singleton = self.singleton, e
        if old is not None and not old.closed:
            try:
                self._close(old)
            except BaseException as exc:
                self.report("MoorDynInit (closing the previous system)", exc)
        return SUCCESS

    def c_MoorDynStep(self, x, xd, f, t, dt):
        return self._step(self._legacy(INVALID_VALUE), x, xd, f, t, dt)

    def c_MoorDynClose(self):
        return self._close(self._legacy(INVALID_VALUE))

    def c_externalWaveKinInit(self):
        e = self.singleton
        if e is None or e.closed:
            return 0
        return int(self.fn("ExternalWaveKinInit")(e.s))

    def c_getWaveKinCoordinates(self, r_out):
        self._wavekin_coordinates(self._legacy(), r_out)

    def c_setWaveKin(self, U_in, Ud_in, t_in):
        self._wavekin_set(self._legacy(), U_in, Ud_in, t_in)

    def c_GetFairTen(self, line):
        e = self.singleton
        if e is None or e.closed:
            return -1.0
        return float(self.fn("GetLineFairTen")(self.child(e, Kind.LINE, line).obj))

    def c_GetFASTtens(self, numLines, FairHTen, FairVTen, AnchHTen, AnchVTen):
        return self._fast_tens(self._legacy(), numLines, FairHTen, FairVTen, AnchHTen, AnchVTen)

    def c_GetPointPos(self, point, pos):
        o = self.child(self._legacy(), Kind.POINT, point)
        return self.c_MoorDyn_GetPointPos(o.cdata, pos)

    def c_GetPointForce(self, point, force):
        o = self.child(self._legacy(), Kind.POINT, point)
        return self.c_MoorDyn_GetPointForce(o.cdata, force)

    def c_GetNodePos(self, LineNum, NodeNum, pos):
        o = self.child(self._legacy(), Kind.LINE, LineNum)
        return self.c_MoorDyn_GetLineNodePos(o.cdata, NodeNum, pos)

    def c_AllOutput(self, t, dt):
        if not self._alloutput_said:
            self._alloutput_said = True
            self.log("AllOutput: outputs are written by MoorDynInit and MoorDynStep; nothing to do")

    def c_SetDisableConsole(self, disable):
        return None


_BINDINGS: list[Binding] = []


def bind(ffi, signatures, backend=None) -> Binding:
    """Attach an implementation to every ``extern "Python"`` callback of the embedded module.

    Called by the library's start-up code with the ``(C name, return type)`` of every forwarded
    export (read from the headers at build time).  Raises if any name has no ``c_<name>`` method,
    so that an incomplete binding fails the start-up (every call then returns an error) instead of
    letting cffi return 0 (= success) from an unbound callback.
    """
    b = Binding(ffi, backend)
    missing = [name for name, _ in signatures if not hasattr(b, "c_" + name)]
    if missing:
        raise RuntimeError(f"pymoorfem.abi.capi has no implementation for: {', '.join(missing)}")

    def onerror(exc_type, exc_value, tb):  # last resort; callbacks catch everything themselves
        try:
            sys.stderr.write(f"pymoorfem capi: uncaught {exc_type.__name__}: {exc_value}\n")
        except Exception:
            pass
        return None

    for name, ret in signatures:
        callback, error = b.extern(name, ret)
        kwargs = {"name": "_pymd_" + name, "onerror": onerror}
        if ret in ("int", "double"):
            kwargs["error"] = error
        ffi.def_extern(**kwargs)(callback)
    _BINDINGS.append(b)
    return b
