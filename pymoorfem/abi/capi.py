"""The Python side of pymoorfem's MoorDyn C ABI (``libmoordyn.so.2``, built by :mod:`pymoorfem.abi.capi_build`).

Every exported C function of MoorDyn's headers (``capi/include``) is a thin C wrapper that starts
the embedded interpreter if needed (``capi/embed_common.c``) and calls the cffi ``extern "Python"``
callback ``_pymd_<name>``.  :func:`bind` attaches an implementation to each callback, taken from
one table, :data:`ENTRY_POINTS`: C name → handle kind, backend function, shape of the arguments
(scalar, n-vector, k×k matrix, setter, string, count, child handle, node-indexed or not) and
converter.  Most implementations are generated from their row; the few whose arguments fit no
shape (``Shape.CUSTOM``) are the :class:`Binding` method the row names; the legacy v1 API is in
:mod:`pymoorfem.abi.capi_legacy`.  Each one: looks up the handle, copies the (small) arrays, calls
**one backend function**, and maps any exception to a MoorDyn code.  No exception ever crosses
the ABI.

Backend
-------
A module with the functions of the ``moordyn`` PyPI package (same names, same arguments, handles
are opaque Python objects): ``pymoorfem.moordyn`` unless ``PYMOORFEM_CAPI_BACKEND`` names another
importable module or ``.py`` file (:class:`pymoorfem.abi.embedding.Backend`; the tests use a fake
one; the real ``moordyn`` package also works, as long as our library is not in the process's global
symbol scope).  ``PYMOORFEM_CAPI_PATH`` (``os.pathsep``-separated) is put in front of ``sys.path``
before anything is imported.  The backend is imported on the first call that needs it.

Backend contract (what the C layer calls, and how it reads the results)
~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~
* Errors: raise.  The code is :func:`pymoorfem.errors.to_code`'s: a
  :class:`~pymoorfem.errors.PymoorfemError` or anything with an integer MoorDyn ``.code``
  (``pymoorfem.moordyn.MoorDynError``) maps to it, ``NotImplementedError`` to
  ``MOORDYN_NON_IMPLEMENTED``, ``MemoryError`` to ``MOORDYN_MEM_ERROR``, ``FloatingPointError`` and
  ``OverflowError`` to ``MOORDYN_NAN_ERROR``, anything else to ``MOORDYN_UNHANDLED_ERROR``.  Functions returning a
  status may instead return a MoorDyn code (``int``, 0 = success) or ``None`` (success).
* A function the backend does not define makes the C call return ``MOORDYN_NON_IMPLEMENTED``
  (handle getters return ``NULL``), with a message.
* Arguments and results are those of the ``moordyn`` package, one backend call per C call; the
  table gives the function and what is read back: ``int``/``float``/``bool`` scalars, sequences
  of 3 or 6 floats, 3×3 or 6×6 matrices (nested sequences or 2-D arrays, flattened row by row).
  Arrays come in as fresh Python ``list`` of ``float`` (the backend may keep them).
* ``Create(path)``: ``path`` is never empty (NULL or "" → ``"Mooring/lines.txt"``); a missing file
  should raise ``InputFileError`` (-1).  ``NCoupledDOF`` is called once right after ``Create``.
* ``Init/Init_NoIC(system, x, xd)`` (empty lists when NCoupledDOF is 0); ``Step(system, x, xd, t,
  dt) -> forces``: ``t`` is the host's value (MoorDyn ignores it); with ``dt <= 0`` integrate
  nothing and return the current forces.
* **Time.** ``GetTime(system) -> float``: the internal time [s], 0 after ``Init``, advanced by each
  ``Step``.  After a successful ``Step`` with ``dt > 0`` the C layer writes it into ``*t``.
  Optional: without it the C layer keeps its own clock per system (reset by Init, ``+= dt``).
* ``GetLine/GetPoint/GetBody/GetRod(system, i)`` with ``1 <= i <= count`` (checked here first;
  ``None`` means "no such object"); counts are cached per system (the point count is refreshed
  after ``BreakLine``); ``GetLineN``/``GetRodN`` (segments) are cached per object and bound the
  node indices checked here.  ``GetPointAttached(point, i) -> (line, end 0|1)``: the line is found
  again through ``GetLineID``, which must equal its 1-based index.  ``GetBodyState -> (6, 6)``;
  ``GetWavesKin(waves, x, y, z, seafloor or None) -> (U3, Ud3, zeta, PDyn)``; ``GetFASTtens(system,
  n)`` → 4 sequences of n floats; ``Serialize -> bytes``, ``Deserialize(system, bytes)``;
  ``ExternalWaveKinGetCoordinates -> 3n floats``, ``ExternalWaveKinSet(system, U 3n, Ud 3n, t)``.
* ``Log(system, level, msg)`` is also how this layer reports errors of a live system (level 3), so
  the backend's verbosity and log file apply to them; errors with no usable system (NULL or stale
  handle, failed Create) go straight to stderr.

MoorDyn semantics honoured here (the C edge; the physics lives in the backend)
-----------------------------------------------------------------------------
1.  ``MoorDyn_Create`` returns NULL on any error (missing file, parse error, backend import
    failure, embedded Python not starting), printing "Error (code) during the Mooring System
    creation: ...".  NULL or "" means "Mooring/lines.txt".  Any number of instances may coexist.
2.  Handles are integer ids, never pointers to Python objects (:mod:`pymoorfem.abi.handles`): a
    system is ``id << 32``, an object ``id << 32 | kind << 24 | index`` (kind 1 line, 2 point,
    3 body, 4 rod, 5 waves, 6 seafloor; index 1-based).  Ids are never reused, so a handle of a
    closed system, a handle of the wrong kind, a NULL or a foreign pointer all give
    ``MOORDYN_INVALID_VALUE`` (-6) and a message, or NULL from the handle getters.  The same
    (system, kind, index) always yields the same handle value.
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
    ``*name_len`` when that is not NULL.  ``MoorDyn_SetTimeScheme`` accepts every name MoorDyn 2.7
    accepts and gives -6 for the others, as MoorDyn; the integration stays generalised-alpha.
    ``GetDt``/``SetDt`` are the internal step, ``GetCFL``/``SetCFL`` MoorDyn's CFL number of it
    (:mod:`pymoorfem.system.time_step`); ``SetLineUnstretchedLength(Vel)``/``SetLineConstantEA``
    change the line during the simulation (:mod:`pymoorfem.system.line_properties`).
8.  ``MoorDyn_Serialize``: ``*size`` in bytes; call once with ``data`` NULL for the size, then
    with a buffer.  The blob is ``u64 payload length`` + the backend's bytes, zero-padded to a
    multiple of 8, so that ``MoorDyn_Deserialize`` (which gets no size) knows how much to read.
    ``Deserialize(NULL)`` gives -6.
9.  ``MoorDyn_ExternalWaveKinSet`` reads 3n values of U and Ud, n from ``ExternalWaveKinGetN``.
10. Legacy v1 API (one process-wide system, the "singleton"; :mod:`pymoorfem.abi.capi_legacy`):
    ``MoorDynInit(x, xd, file)`` = Create + Init; -255 if Create fails; if Init fails its code is
    returned and the new system is closed (MoorDyn leaks it); on success any previous singleton is
    closed and replaced.  ``MoorDynStep`` = ``MoorDyn_Step`` on the singleton, -6 without one.
    ``MoorDynClose`` -6 without one.  ``externalWaveKinInit()`` returns the number of points, 0
    without a system or on error.  ``GetFairTen(line)`` returns -1.0 without a system or for a bad
    line (MoorDyn returns an indeterminate value for a bad line).  ``GetFASTtens``,
    ``GetPointPos``, ``GetPointForce``, ``GetNodePos`` return -5 (MOORDYN_MEM_ERROR) without a
    system, -6 for bad indices.  ``getWaveKinCoordinates``/``setWaveKin`` log and do nothing
    without a system.  ``AllOutput`` is a no-op (message once), ``SetDisableConsole`` is a no-op.
11. A backend without a function: ``MOORDYN_NON_IMPLEMENTED`` (-7) or NULL (a missing function or
    ``NotImplementedError``/``UnsupportedFeatureError``).  The default backend ``pymoorfem.moordyn``
    (checked by ``tests/abi/capi/test_ctypes_real.py``) provides them all: ``ExternalWaveKinInit/GetN/
    GetCoordinates/Set`` drive a ``WaveKin 1`` system; ``GetWaves`` is a handle for every system and
    ``GetSeafloor`` is NULL unless the model has a 3-D seabed, as MoorDyn's (hence -6 from the
    ``Seafloor.h`` getters then); ``BreakLine`` is modelled (:mod:`pymoorfem.system.failure`; MoorDyn's
    ``line_break`` test passes).  A file using an unsupported feature (WaveKin 6, FAST.Farm Turbine
    points, ...) makes Create return NULL with "Error (-7) during the Mooring System creation: ...
    unsupported feature: ...".
12. Extensions (``pymoorfem_ext.h``, prefix ``PMF_``, never a ``MoorDyn_`` name):
    ``PMF_GetCoupledStiffness/Damping/Mass(system, double* out)`` write NCoupledDOF² values row by
    row (the backend's ``GetCoupledStiffness`` …, nested sequences); NULL system or out gives -6; a
    backend without them gives -7.
13. Errors are reported on stderr (or through the backend's ``Log``) as
    "Error (code) in MoorDyn_X: message"; unexpected exceptions add their traceback.  The default
    backend raises none: every function of :mod:`pymoorfem.moordyn` turns whatever goes wrong inside it
    into a ``MoorDynError`` with MoorDyn's code and a message (``pymoorfem.facade.core._edge``).
14. Reliability (the default backend; issue 17, the bounds in :mod:`pymoorfem.limits`): a non-finite
    ``*dt`` gives -6 and leaves ``*t``; more internal steps than the limit (``MoorDyn_SetDt``/``pmf_dt``)
    gives -6; a result that is not finite or not physical (a line's force on its end points above 10 EA)
    gives ``MOORDYN_NAN_ERROR`` (-4), where MoorDyn reports NaN; ``MoorDyn_Save`` to an unwritable path
    gives -2, as MoorDyn; a failed ``MoorDyn_Load`` leaves the state as it was; two live systems never
    write the same file (a second system of the same input writes ``<base>.2.out`` … and says so), and
    output files are never opened through a symbolic link; an input reads only regular files of at most
    64 MiB inside its own folder tree (NULL, -1 otherwise); a system without lines works, as MoorDyn's.
    Memory does not grow with the steps: output rows stream to their files.
"""
from __future__ import annotations

import functools
import math
import os
import struct
import sys

from pymoorfem.abi.capi_entries import ENTRY_POINTS, Shape, generate, status
from pymoorfem.abi.capi_extensions import Extensions
from pymoorfem.abi.capi_legacy import Legacy
from pymoorfem.abi.embedding import Backend, EdgeError, attach, describe, guarded
from pymoorfem.abi.handles import Kind, Registry, SystemRecord, invalid
from pymoorfem.errors import MoorDynCode

__all__ = ["bind", "Binding", "ENTRY_POINTS", "BACKEND_ENV", "PATH_ENV", "DEFAULT_INPUT"]

BACKEND_ENV = "PYMOORFEM_CAPI_BACKEND"
PATH_ENV = "PYMOORFEM_CAPI_PATH"
DEFAULT_INPUT = "Mooring/lines.txt"

SUCCESS = int(MoorDynCode.SUCCESS)
NAN_ERROR = int(MoorDynCode.NAN_ERROR)
UNHANDLED = int(MoorDynCode.UNHANDLED_ERROR)
LEVEL_ERR = 3


def _flat(values) -> list:
    """A list of floats from a sequence, or from nested sequences / a 2-D array (row by row)."""
    out = []
    for v in values:
        if hasattr(v, "__len__"):
            out.extend(v)
        else:
            out.append(v)
    return out


class Binding:
    """The implementations of every C entry point, over one handle registry, for one cffi ``ffi``.

    Implementations raise on error; :meth:`callback` wraps them so that the exception becomes a
    MoorDyn code.
    """

    def __init__(self, ffi, backend=None):
        self.ffi = ffi
        self.NULL = ffi.NULL
        self.backend = Backend(BACKEND_ENV, backend)
        self.fn = self.backend.fn
        self.registry = Registry(ffi, self.backend)
        self.legacy = Legacy(self)
        self.extensions = Extensions(self)
        self.gettime = None           # the backend's GetTime (looked up when a system is created)

    # ------------------------------------------------------------------ callbacks
    def implementation(self, cname: str):
        """The Python function implementing C function ``cname`` (KeyError if it has none)."""
        entry = ENTRY_POINTS[cname]
        if entry.shape is Shape.CUSTOM:
            return functools.reduce(getattr, entry.method.split("."), self)
        return generate(self, entry)

    def callback(self, cname: str, ret: str):
        """The ``_pymd_<cname>`` callback for C function ``cname`` returning ``ret``: never raises.

        On error: ints return the MoorDyn code (``externalWaveKinInit``, a count, returns 0),
        doubles -1.0, handles NULL, void nothing.  Returns (callback, error value for cffi).
        """
        if ret == "void":
            error, is_code = None, False
        elif ret == "double":
            error, is_code = -1.0, False
        elif ret == "int":
            error, is_code = (0, False) if cname == "externalWaveKinInit" else (UNHANDLED, True)
        else:
            error, is_code = self.NULL, False
        owner, report, CData = self.registry.owner, self.report, self.ffi.CData

        def on_error(exc, args):
            try:
                system = owner(args[0]) if args and isinstance(args[0], CData) else None
            except Exception:
                system = None
            code = report(cname, exc, system)
            return code if is_code else error

        return guarded("_pymd_" + cname, self.implementation(cname), on_error, error), error

    # ------------------------------------------------------------------ reporting
    def report(self, cname: str, exc: BaseException, system: SystemRecord | None = None) -> int:
        """Log ``exc`` raised inside ``cname`` and return its MoorDyn code."""
        failure = describe(exc)
        self.log(f"Error ({int(failure.code)}) in {cname}: {failure.text}", system)
        return int(failure.code)

    def log(self, msg: str, system: SystemRecord | None = None) -> None:
        """Through the backend's ``Log`` for a live system (level 3), else on stderr."""
        if system is not None and not system.closed:
            log = getattr(self.backend.loaded, "Log", None)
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

    # ------------------------------------------------------------------ argument helpers
    def target(self, h, kind: Kind):
        """The backend object behind handle ``h`` of ``kind``."""
        if kind is Kind.SYSTEM:
            return self.registry.system(h).s
        return self.registry.object(h, kind).obj

    def need(self, *ptrs) -> None:
        for p in ptrs:
            if p == self.NULL:
                raise invalid("NULL pointer argument")

    def put(self, out, n: int, values, what: str = "values") -> list:
        """Write ``n`` values (a sequence, or nested sequences row by row) to C array ``out``."""
        vals = values if type(values) is list else list(values)
        if vals and hasattr(vals[0], "__len__"):
            vals = _flat(vals)
        if len(vals) != n:
            raise EdgeError(UNHANDLED, f"the backend returned {len(vals)} {what}, expected {n}")
        out[0:n] = vals
        return vals

    def string(self, p, default: str | None = None) -> str:
        if p == self.NULL:
            if default is not None:
                return default
            raise invalid("NULL string argument")
        return os.fsdecode(self.ffi.string(p))

    def vectors(self, e: SystemRecord, x, xd) -> tuple[list, list]:
        """Copies of the coupled state x, xd (NCoupledDOF doubles each)."""
        n = e.ndof
        if n == 0:
            return [], []
        if x == self.NULL or xd == self.NULL:
            raise invalid(f"NULL x or xd with {n} coupled DOFs")
        return self.ffi.unpack(x, n), self.ffi.unpack(xd, n)

    # ================================================================== the system (custom rows)
    def create(self, infilename):
        path = self.string(infilename, DEFAULT_INPUT) or DEFAULT_INPUT
        try:
            s = self.fn("Create")(path)
            if s is None:
                raise EdgeError(UNHANDLED, f"the backend returned no system for {path!r}")
        except BaseException as exc:
            failure = describe(exc)
            self.log(f"Error ({int(failure.code)}) during the Mooring System creation: {failure.text}")
            return self.NULL
        try:
            ndof = int(self.fn("NCoupledDOF")(s))
        except BaseException as exc:
            self.log(f"Error ({int(describe(exc).code)}) during the Mooring System creation: "
                     f"NCoupledDOF failed: {exc}")
            try:
                self.fn("Close")(s)
            except Exception:
                pass
            return self.NULL
        self.gettime = self.backend.optional("GetTime")
        return self.registry.add_system(s, ndof).cdata

    def ncoupled_dof(self, system, n):
        e = self.registry.system(system)
        self.need(n)
        n[0] = e.ndof
        return SUCCESS

    def log_message(self, system, level, msg):
        e = self.registry.system(system)
        return status(self.fn("Log")(e.s, level, self.string(msg)))

    def initialize(self, e: SystemRecord, x, xd, which: str = "Init") -> int:
        xs, xds = self.vectors(e, x, xd)
        with e.lock:
            if e.closed:
                raise invalid("the system was closed")
            rc = status(self.fn(which)(e.s, xs, xds))
            e.clock = 0.0
        return rc

    def init(self, system, x, xd):
        return self.initialize(self.registry.system(system), x, xd, "Init")

    def init_no_ic(self, system, x, xd):
        return self.initialize(self.registry.system(system), x, xd, "Init_NoIC")

    def advance(self, e: SystemRecord, x, xd, f, t, dt) -> int:
        """``MoorDyn_Step`` on system ``e`` (semantics 5)."""
        n = e.ndof
        if not (t and dt and (f or not n)):   # (a cffi pointer is false when NULL)
            raise invalid("NULL f, t or dt")
        xs, xds = self.vectors(e, x, xd)
        h = dt[0]
        step = self.fn("Step")
        with e.lock:
            if e.closed:
                raise invalid("the system was closed")
            forces = step(e.s, xs, xds, t[0], h)
            if h > 0.0:
                e.clock += h
                gettime = self.gettime
                now = float(gettime(e.s)) if gettime is not None else e.clock
        if type(forces) is tuple and len(forces) == n and n and type(forces[0]) is float:   # (pymoorfem.moordyn's)
            f[0:n] = vals = forces
        else:
            vals = self.put(f, n, forces, "forces") if n else []
        if h > 0.0:
            t[0] = now
        if not math.isfinite(sum(vals)):
            self.log(f"Error ({NAN_ERROR}) in MoorDyn_Step: NaN or infinite coupling force", e)
            return NAN_ERROR
        return SUCCESS

    def step(self, system, x, xd, f, t, dt):
        return self.advance(self.registry.system(system), x, xd, f, t, dt)

    def shut(self, e: SystemRecord) -> int:
        """``MoorDyn_Close`` on system ``e``: its handles become invalid."""
        with e.lock:
            if e.closed:
                raise invalid("the system was already closed")
            self.registry.remove_system(e)
            self.legacy.forget(e)
            return status(self.fn("Close")(e.s))

    def close(self, system):
        return self.shut(self.registry.system(system))

    def wavekin_coordinates(self, e: SystemRecord, r) -> int:
        self.need(r)
        vals = _flat(self.fn("ExternalWaveKinGetCoordinates")(e.s))
        if vals:
            r[0:len(vals)] = vals
        return SUCCESS

    def wavekin_set(self, e: SystemRecord, U, Ud, t) -> int:
        n = int(self.fn("ExternalWaveKinGetN")(e.s))
        if n == 0:
            raise invalid("no external wave kinematics points (call ExternalWaveKinInit first)")
        self.need(U, Ud)
        unpack = self.ffi.unpack
        return status(self.fn("ExternalWaveKinSet")(e.s, unpack(U, 3 * n), unpack(Ud, 3 * n), t))

    def external_wavekin_coordinates(self, system, r):
        return self.wavekin_coordinates(self.registry.system(system), r)

    def external_wavekin_set(self, system, U, Ud, t):
        return self.wavekin_set(self.registry.system(system), U, Ud, t)

    def fast_tensions(self, e: SystemRecord, numLines, fh, fv, ah, av) -> int:
        """``GetFASTtens`` of the first ``*numLines`` lines (semantics 6)."""
        self.need(numLines)
        n = int(numLines[0])
        nlines = self.registry.count(e, Kind.LINE)
        if not 0 <= n <= nlines:
            raise invalid(f"There is not {n} lines (the system has {nlines})")
        if n == 0:
            return SUCCESS
        self.need(fh, fv, ah, av)
        tens = self.fn("GetFASTtens")(e.s, n)
        if len(tens) != 4:
            raise EdgeError(UNHANDLED, "GetFASTtens must return 4 sequences")
        for out, vals in zip((fh, fv, ah, av), tens):
            self.put(out, n, vals, "tensions")
        return SUCCESS

    def get_fast_tens(self, system, numLines, FairHTen, FairVTen, AnchHTen, AnchVTen):
        return self.fast_tensions(self.registry.system(system), numLines, FairHTen, FairVTen, AnchHTen,
                                  AnchVTen)

    def break_line(self, system, point, line):
        reg = self.registry
        e, p, ln = reg.system(system), reg.object(point, Kind.POINT), reg.object(line, Kind.LINE)
        if p.system is not e or ln.system is not e:
            raise invalid("the point and the line must belong to the system")
        rc = status(self.fn("BreakLine")(e.s, p.obj, ln.obj))
        e.counts.pop(Kind.POINT, None)
        return rc

    def get_time_scheme(self, system, name, name_len):
        e = self.registry.system(system)
        raw = str(self.fn("GetTimeScheme")(e.s)).encode() + b"\0"
        if name != self.NULL:
            self.ffi.memmove(name, raw, len(raw))
        if name_len != self.NULL:
            name_len[0] = len(raw)
        return SUCCESS

    def serialize(self, system, size, data):
        e = self.registry.system(system)
        payload = bytes(self.fn("Serialize")(e.s))
        blob = struct.pack("<Q", len(payload)) + payload + b"\0" * (-len(payload) % 8)
        if size != self.NULL:
            size[0] = len(blob)
        if data != self.NULL:
            self.ffi.memmove(data, blob, len(blob))
        return SUCCESS

    def deserialize(self, system, data):
        e = self.registry.system(system)
        if data == self.NULL:
            raise invalid("No data has been provided to MoorDyn_Deserialize()")
        n = int(data[0])
        if n > 1 << 40:
            raise invalid(f"not a pymoorfem serialisation blob (payload length {n})")
        payload = self.ffi.buffer(self.ffi.cast("char *", data) + 8, n)[:]
        return status(self.fn("Deserialize")(e.s, payload))

    # ================================================================== objects (custom rows)
    def set_line_press_int(self, l, p):
        o = self.registry.object(l, Kind.LINE)
        self.need(p)
        return status(self.fn("SetLinePressInt")(o.obj, self.ffi.unpack(p, self.registry.segments(o) + 1)))

    def point_attached(self, point, i, l, e):
        reg = self.registry
        o = reg.object(point, Kind.POINT)
        self.need(l, e)
        n = int(self.fn("GetPointNAttached")(o.obj))
        if not 0 <= i < n:
            raise invalid(f"point {o.index} has {n} attachments, asked for attachment {i}")
        line, end = self.fn("GetPointAttached")(o.obj, i)
        l[0] = reg.child(o.system, Kind.LINE, int(self.fn("GetLineID")(line))).cdata
        e[0] = int(end)
        return SUCCESS

    def body_state(self, b, r, rd):
        o = self.registry.object(b, Kind.BODY)
        self.need(r, rd)
        pos, vel = self.fn("GetBodyState")(o.obj)
        self.put(r, 6, pos)
        self.put(rd, 6, vel)
        return SUCCESS

    def waves_kin(self, waves, x, y, z, U, Ud, zeta, PDyn, seafloor):
        w = self.registry.object(waves, Kind.WAVES)
        sf = None if seafloor == self.NULL else self.registry.object(seafloor, Kind.SEAFLOOR).obj
        self.need(U, Ud, zeta, PDyn)
        u, ud, eta, pdyn = self.fn("GetWavesKin")(w.obj, x, y, z, sf)
        self.put(U, 3, u)
        self.put(Ud, 3, ud)
        zeta[0] = float(eta)
        PDyn[0] = float(pdyn)
        return SUCCESS

    def depth_at(self, seafloor, x, y, depth):
        o = self.registry.object(seafloor, Kind.SEAFLOOR)
        self.need(depth)
        depth[0] = float(self.fn("GetDepthAt")(o.obj, x, y))
        return SUCCESS


def bind(ffi, signatures, backend=None) -> Binding:
    """Attach an implementation to every ``extern "Python"`` callback of the embedded module.

    Called by the library's start-up code with the ``(C name, return type)`` of every forwarded
    export (read from the headers at build time).  Raises if a name has no row in
    :data:`ENTRY_POINTS`, so that an incomplete binding fails the start-up (every call then returns
    an error) instead of letting cffi return 0 (= success) from an unbound callback.
    """
    b = Binding(ffi, backend)
    missing = [name for name, _ in signatures if name not in ENTRY_POINTS]
    if missing:
        raise RuntimeError(f"pymoorfem.abi.capi has no implementation for: {', '.join(missing)}")
    for name, ret in signatures:
        callback, error = b.callback(name, ret)
        attach(ffi, callback, error if ret in ("int", "double") else None)
    _BINDINGS.append(b)
    return b


_BINDINGS: list[Binding] = []
