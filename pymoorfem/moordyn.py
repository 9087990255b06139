"""The `moordyn` Python module's functions over pymoorfem's finite-strain system.

A script written for the ``moordyn`` PyPI package runs on pymoorfem by changing one import::

    import pymoorfem.moordyn as moordyn

Names, arguments, return values and errors follow ``moordyn`` 2.7: handles are opaque objects; getters
return tuples; ``Step`` returns the NCoupledDOF forces (the caller keeps its own clock); failures raise
``RuntimeError`` (here :class:`MoorDynError`, a RuntimeError that also carries MoorDyn's error code in
``.code``); ``Init`` returns 0 or an error code; a wrong number of coupled values raises ValueError.

Extensions (used by the C ABI and the FMU, harmless for scripts): ``GetTime`` (the system's own clock),
``CoupledDOFNames``, ``GetSystem`` (the underlying :class:`pymoorfem.system.system.System`).

The per-node getters of MoorDyn's lumped masses (``GetLineNodeWeight``, ``…SeabedForce``, ``…Drag``,
``…M``, ``…Force``) apply MoorDyn's lump definitions to the finite-element vertices that are its nodes
(:mod:`pymoorfem.physics.lumped`); ``…BendStiff`` and ``…FroudeKrilov`` are zero (no bending stiffness, no
waves).  Inside a moving line ``GetLineNodeForce`` is the lump's mass times the smooth finite-element
acceleration, which does not carry the node-to-node oscillation of MoorDyn's lumped masses.

What the finite-strain model does not support (rods, waves, seafloor files, VTK output, line breaking,
bending stiffness …) raises :class:`MoorDynError` with ``ERRCODE_NON_IMPLEMENTED``.
"""
from __future__ import annotations

import logging
import os
import sys

import numpy as np

from .errors import MoorDynCode, PymoorfemError, to_code
from .io import generator as Generator  # noqa: F401  (moordyn.Generator: MoorDyn's input-file generator)
from .io.model import BodyKind, PointKind
from .physics.materials import MaterialLaw
from .system.build import with_option
from .system.recording import OutputFiles
from .system.system import System

log = logging.getLogger(__name__)

LEVEL_NONE = 4096
LEVEL_ERR = 3
LEVEL_WRN = 2
LEVEL_MSG = 1
LEVEL_DBG = 0

# MoorDyn's error codes, as the moordyn module names them (values from errors.MoorDynCode)
ERRCODE_SUCCESS = int(MoorDynCode.SUCCESS)
ERRCODE_INVALID_INPUT_FILE = int(MoorDynCode.INVALID_INPUT_FILE)
ERRCODE_INVALID_OUTPUT_FILE = int(MoorDynCode.INVALID_OUTPUT_FILE)
ERRCODE_INVALID_INPUT = int(MoorDynCode.INVALID_INPUT)
ERRCODE_NAN_ERROR = int(MoorDynCode.NAN_ERROR)
ERRCODE_MEM_ERROR = int(MoorDynCode.MEM_ERROR)
ERRCODE_INVALID_VALUE = int(MoorDynCode.INVALID_VALUE)
ERRCODE_NON_IMPLEMENTED = int(MoorDynCode.NON_IMPLEMENTED)
ERRCODE_UNHANDLED_ERROR = int(MoorDynCode.UNHANDLED_ERROR)

BODY_TYPE_COUPLED = POINT_TYPE_COUPLED = -1
BODY_TYPE_FREE = POINT_TYPE_FREE = 0
BODY_TYPE_FIXED = POINT_TYPE_FIXED = 1
ROD_TYPE_COUPLED = -2
ROD_TYPE_CPLDPIN = -1
ROD_TYPE_FREE = 0
ROD_TYPE_PINNED = 1
ROD_TYPE_FIXED = 2

ENDPOINT_A = ENDPOINT_BOTTOM = 0
ENDPOINT_B = ENDPOINT_TOP = 1

_POINT_TYPES = {PointKind.COUPLED: POINT_TYPE_COUPLED, PointKind.FREE: POINT_TYPE_FREE,
                PointKind.FIXED: POINT_TYPE_FIXED, PointKind.BODY: POINT_TYPE_FIXED}
#: MoorDyn-C reports a CoupledPinned body with type 2 (it has no named constant for it)
BODY_TYPE_COUPLED_PINNED = 2
_BODY_TYPES = {BodyKind.COUPLED: BODY_TYPE_COUPLED, BodyKind.FREE: BODY_TYPE_FREE, BodyKind.FIXED: BODY_TYPE_FIXED,
               BodyKind.COUPLED_PINNED: BODY_TYPE_COUPLED_PINNED}


class MoorDynError(RuntimeError):
    """What ``moordyn`` raises (a RuntimeError), with MoorDyn's error code in :attr:`code`."""

    def __init__(self, message: str, code: int = ERRCODE_UNHANDLED_ERROR):
        super().__init__(message)
        self.code = int(code)


def _fail(message: str, code: int):
    raise MoorDynError(message, code)


class _Instance:
    def __init__(self, system, path, outputs=None):
        self.system = system
        self.path = path
        self.outputs = outputs
        self.closed = False
        self.verbosity = LEVEL_MSG
        self.log_level = LEVEL_NONE
        self.log_file = None
        self.lines = [_Line(self, i) for i in range(len(system.lines))]
        self.points = [_Point(self, i) for i in range(len(system.points))]
        self.bodies = [_Body(self, i) for i in range(len(system.bodies))]

    def check(self):
        if self.closed:
            _fail("the MoorDyn system was closed", ERRCODE_INVALID_VALUE)
        return self.system

    def log(self, level, msg):
        """MoorDyn's console and log-file semantics: a message at ``level`` goes to stderr when it is at or
        above the verbosity, and to the log file when at or above the log level."""
        if level >= self.verbosity and self.verbosity != LEVEL_NONE:
            sys.stderr.write(msg.rstrip("\n") + "\n")
        if self.log_file is not None and level >= self.log_level and self.log_level != LEVEL_NONE:
            with open(self.log_file, "a") as f:
                f.write(msg + "\n")


class _Line:
    def __init__(self, inst, index):
        self.inst, self.index = inst, index

    @property
    def sys(self):
        return self.inst.check()

    @property
    def line(self):
        return self.sys.lines[self.index]


class _Point:
    def __init__(self, inst, index):
        self.inst, self.index = inst, index

    @property
    def point(self):
        return self.inst.check().points[self.index]


class _Body:
    def __init__(self, inst, index):
        self.inst, self.index = inst, index

    @property
    def body(self):
        return self.inst.check().bodies[self.index]


def _instance(instance) -> _Instance:
    if not isinstance(instance, _Instance):
        _fail("not a pymoorfem MoorDyn instance", ERRCODE_INVALID_VALUE)
    return instance


def _vec(values, n, which):
    if type(values) is np.ndarray and values.dtype == np.float64 and values.ndim == 1 and values.size == n:
        return values.copy()
    if type(values) in (list, tuple):
        try:
            arr = np.array(values, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(f"{which} argument must be a sequence of {n} numbers") from None
        if arr.ndim == 1 and arr.size == n:
            return arr
    try:
        arr = np.asarray(list(values), dtype=float).ravel()
    except (TypeError, ValueError):
        raise ValueError(f"{which} argument must be a sequence of {n} numbers") from None
    if arr.size != n:
        raise ValueError(f"{which} argument must have {n} components")
    return arr


def _guard(func, what: str):
    """Run ``func``; errors become :class:`MoorDynError` with MoorDyn's code (ValueError and TypeError for
    bad arguments pass through, as the ``moordyn`` package raises them)."""
    try:
        return func()
    except MoorDynError:
        raise
    except (ValueError, TypeError) as exc:
        if not isinstance(exc, PymoorfemError):
            raise
        raise MoorDynError(f"{what}: {exc}", int(to_code(exc))) from exc
    except Exception as exc:  # never a silent success
        detail = str(exc) if isinstance(exc, PymoorfemError) else f"{type(exc).__name__}: {exc}"
        raise MoorDynError(f"{what}: {detail}", int(to_code(exc))) from exc


def _code(func, inst: _Instance, what: str) -> int:
    """Run ``func``; 0 on success, else MoorDyn's error code with the message logged."""
    try:
        func()
        return ERRCODE_SUCCESS
    except Exception as exc:  # an unexpected failure is still an error, never a success
        code = int(to_code(exc))
        detail = str(exc) if isinstance(exc, (PymoorfemError, MoorDynError)) else f"{type(exc).__name__}: {exc}"
    inst.log(LEVEL_ERR, f"Error ({code}) {what}: {detail}")
    return code


# ---------------------------------------------------------------------- MoorDyn2.h
def Create(filepath=""):
    """Read a MoorDyn input file and build the system; raises RuntimeError on any error."""
    path = filepath or os.path.join("Mooring", "lines.txt")
    try:
        system = System.from_file(path)
        outputs = OutputFiles(system)
    except PymoorfemError as exc:
        raise MoorDynError("MoorDyn_Create() failed: " + str(exc), int(exc.code)) from exc
    except OSError as exc:
        raise MoorDynError(f"MoorDyn_Create() failed: {exc}", ERRCODE_INVALID_INPUT_FILE) from exc
    return _Instance(system, path, outputs)


def NCoupledDOF(instance):
    return _instance(instance).check().n_coupled_dof


def SetVerbosity(instance, verbosity):
    _instance(instance).verbosity = int(verbosity)
    return ERRCODE_SUCCESS


def SetLogFile(instance, filepath):
    inst = _instance(instance)
    try:
        open(filepath, "a").close()
    except OSError:
        return ERRCODE_INVALID_OUTPUT_FILE
    inst.log_file = filepath
    return ERRCODE_SUCCESS


def SetLogLevel(instance, verbosity):
    _instance(instance).log_level = int(verbosity)
    return ERRCODE_SUCCESS


def Log(instance, level, msg):
    _instance(instance).log(int(level), str(msg))
    return ERRCODE_SUCCESS


def Init(instance, x, v):
    """Place the coupled objects at x with velocities v and compute the static equilibrium; 0 or a code."""
    inst = _instance(instance)
    s = inst.check()
    n = s.n_coupled_dof
    x = _vec(x, n, "1st")
    v = _vec(v, n, "2nd")
    def init():
        s.init(x, v)
        inst.outputs.start()
    return _code(init, inst, "during the initialization")


def Init_NoIC(instance, x, v):
    """As Init, without the static solve (lines start on their catenaries), e.g. before Load."""
    inst = _instance(instance)
    s = inst.check()
    n = s.n_coupled_dof
    x = _vec(x, n, "1st")
    v = _vec(v, n, "2nd")
    def init():
        s.init(x, v, solve_static=False)
        inst.outputs.start()
    return _code(init, inst, "during the initialization")


def Step(instance, x, v, t, dt):
    """One coupling step from t to t + dt; returns the NCoupledDOF forces on the coupled objects."""
    inst = _instance(instance)
    s = inst.check()
    n = s.n_coupled_dof
    x = _vec(x, n, "1st")
    v = _vec(v, n, "2nd")
    f = _guard(lambda: s.step(x, v, float(dt)), "MoorDyn reported an error integrating")
    if dt > 0:
        _guard(lambda: inst.outputs.write(s.time, float(dt)), "MoorDyn reported an error writing outputs")
    return tuple(f.tolist())


def GetTime(instance):
    """The system's own clock [s]: 0 after Init, advanced by each Step's dt (MoorDyn_Step's *t)."""
    return float(_instance(instance).check().time)


def Close(instance):
    inst = _instance(instance)
    if inst.closed:
        return ERRCODE_INVALID_VALUE
    inst.closed = True
    inst.outputs.close()
    return ERRCODE_SUCCESS


def _non_implemented(what):
    def f(*args, **kwargs):
        _fail(f"{what} is not supported by the finite-strain model", ERRCODE_NON_IMPLEMENTED)
    f.__name__ = what
    f.__doc__ = f"Not supported by pymoorfem: raises MoorDynError (ERRCODE_NON_IMPLEMENTED)."
    return f


GetWaves = _non_implemented("GetWaves")
GetSeafloor = _non_implemented("GetSeafloor")
ExternalWaveKinInit = _non_implemented("ExternalWaveKinInit")
ExternalWaveKinGetN = _non_implemented("ExternalWaveKinGetN")
ExternalWaveKinGetCoordinates = _non_implemented("ExternalWaveKinGetCoordinates")
GetWaveKinCoordinates = _non_implemented("GetWaveKinCoordinates")
ExternalWaveKinSet = _non_implemented("ExternalWaveKinSet")
SetWaveKin = _non_implemented("SetWaveKin")
BreakLine = _non_implemented("BreakLine")
SaveVTK = _non_implemented("SaveVTK")
GetWavesKin = _non_implemented("GetWavesKin")
GetDepthAt = _non_implemented("GetDepthAt")
GetAverageDepth = _non_implemented("GetAverageDepth")
GetMinDepth = _non_implemented("GetMinDepth")
GetCFL = _non_implemented("GetCFL")
SetCFL = _non_implemented("SetCFL")


def GetNumberBodies(instance):
    return len(_instance(instance).check().bodies)


def GetBody(instance, body):
    inst = _instance(instance)
    inst.check()
    if not (1 <= int(body) <= len(inst.bodies)):
        _fail("MoorDyn_GetBody() failed", ERRCODE_INVALID_VALUE)
    return inst.bodies[int(body) - 1]


def GetNumberRods(instance):
    _instance(instance).check()
    return 0


def GetRod(instance, rod):
    _fail("MoorDyn_GetRod() failed: rods are not supported", ERRCODE_INVALID_VALUE)


def GetNumberPoints(instance):
    return len(_instance(instance).check().points)


def GetPoint(instance, point):
    inst = _instance(instance)
    inst.check()
    if not (1 <= int(point) <= len(inst.points)):
        _fail("MoorDyn_GetPoint() failed", ERRCODE_INVALID_VALUE)
    return inst.points[int(point) - 1]


def GetNumberLines(instance):
    return len(_instance(instance).check().lines)


def GetLine(instance, line):
    inst = _instance(instance)
    inst.check()
    if not (1 <= int(line) <= len(inst.lines)):
        _fail("MoorDyn_GetLine() failed", ERRCODE_INVALID_VALUE)
    return inst.lines[int(line) - 1]


def GetFASTtens(instance, n_lines):
    """Fairlead and anchor horizontal/vertical tensions per line, as float32 values (MoorDyn's definitions:
    :meth:`pymoorfem.system.System.fast_tensions`)."""
    s = _instance(instance).check()
    n = int(n_lines)
    if n > len(s.lines) or n < 0:
        _fail("MoorDyn reported an error", ERRCODE_INVALID_VALUE)
    return tuple(tuple(float(np.float32(v)) for v in values) for values in s.fast_tensions(n))


def GetDt(instance):
    """The internal time step (pmf_dt; 0 means one implicit step per coupling step)."""
    return float(_instance(instance).check().internal_dt)


def SetDt(instance, dt):
    s = _instance(instance).check()
    if not (float(dt) >= 0):
        _fail("invalid time step", ERRCODE_INVALID_VALUE)
    s.internal_dt = float(dt)
    return ERRCODE_SUCCESS


def GetTimeScheme(instance):
    s = _instance(instance).check()
    return f"generalised-alpha (rho_inf = {s.rho_inf:g}) with Newton"


def SetTimeScheme(instance, name):
    _instance(instance).check()
    _fail(f"time scheme '{name}': pymoorfem integrates with implicit generalised-alpha only",
          ERRCODE_NON_IMPLEMENTED)


def Serialize(instance):
    return _instance(instance).check().serialize()


def Deserialize(instance, data):
    s = _instance(instance).check()
    _guard(lambda: s.deserialize(data), "MoorDyn_Deserialize() failed")


def SaveState(instance, filepath):
    data = Serialize(instance)
    with open(filepath, "wb") as f:
        f.write(data)


def LoadState(instance, filepath):
    try:
        with open(filepath, "rb") as f:
            data = f.read()
    except OSError as exc:
        raise MoorDynError(f"cannot read {filepath}: {exc}", ERRCODE_INVALID_INPUT_FILE) from exc
    Deserialize(instance, data)


Save = SaveState
Load = LoadState


# ---------------------------------------------------------------------- Body.h
def _b(instance) -> _Body:
    if not isinstance(instance, _Body):
        _fail("not a body", ERRCODE_INVALID_VALUE)
    return instance


def GetBodyID(instance):
    return _b(instance).body.id


def GetBodyType(instance):
    return _BODY_TYPES[_b(instance).body.kind]


def GetBodyState(instance):
    b = _b(instance).body
    return tuple(map(float, b.pose)), tuple(map(float, b.rates))


def GetBodyPos(instance):
    return tuple(map(float, _b(instance).body.pose[:3]))


def GetBodyAngle(instance):
    return tuple(map(float, _b(instance).body.pose[3:]))


def GetBodyVel(instance):
    return tuple(map(float, _b(instance).body.rates[:3]))


def GetBodyAngVel(instance):
    return tuple(map(float, _b(instance).body.rates[3:]))


def GetBodyForce(instance):
    return tuple(map(float, _b(instance).body.force))


GetBodyM = _non_implemented("GetBodyM")
SaveBodyVTK = _non_implemented("SaveBodyVTK")
UseBodyVTK = _non_implemented("UseBodyVTK")
GetRodID = GetRodType = GetRodForce = GetRodM = GetRodN = GetRodNumberNodes = _non_implemented("rods")
GetRodNodePos = GetRodNodeVel = SaveRodVTK = _non_implemented("rods")


# ---------------------------------------------------------------------- Point.h
def _p(instance) -> _Point:
    if not isinstance(instance, _Point):
        _fail("not a point", ERRCODE_INVALID_VALUE)
    return instance


def GetPointID(instance):
    return _p(instance).point.id


def GetPointType(instance):
    return _POINT_TYPES[_p(instance).point.kind]


def GetPointPos(instance):
    return tuple(map(float, _p(instance).point.position))


def GetPointVel(instance):
    return tuple(map(float, _p(instance).point.velocity))


def GetPointForce(instance):
    """Net force on the point from its lines and its own weight, buoyancy and loads [N]."""
    return tuple(map(float, _p(instance).point.net_force))


def GetPointM(instance):
    """Mass plus added mass of the point [kg], 3×3."""
    p = _p(instance)
    m = p.point.inertia(p.inst.system.environment)
    return tuple(tuple(float(v) for v in row) for row in m * np.eye(3))


def GetPointNAttached(instance):
    return len(_p(instance).point.attached)


def GetPointAttached(instance, i):
    p = _p(instance)
    att = p.point.attached
    if not (0 <= int(i) < len(att)):
        _fail("MoorDyn reported an error", ERRCODE_INVALID_VALUE)
    li, end = att[int(i)]
    return p.inst.lines[li], end


SavePointVTK = _non_implemented("SavePointVTK")


# ---------------------------------------------------------------------- Line.h
def _l(instance) -> _Line:
    if not isinstance(instance, _Line):
        _fail("not a line", ERRCODE_INVALID_VALUE)
    return instance


def _node(line: _Line, i) -> int:
    i = int(i)
    if not (0 <= i <= line.line.n_segments):
        _fail("MoorDyn reported an error", ERRCODE_INVALID_VALUE)
    return i


def GetLineID(instance):
    return _l(instance).line.id


def GetLineN(instance):
    return _l(instance).line.n_segments


def GetLineNumberNodes(instance):
    return _l(instance).line.n_segments + 1


def GetLineUnstretchedLength(instance):
    return float(_l(instance).line.unstretched_length)


SetLineUnstretchedLength = _non_implemented("SetLineUnstretchedLength")
SetLineUnstretchedLengthVel = _non_implemented("SetLineUnstretchedLengthVel")


def IsLineConstantEA(instance):
    return _l(instance).line.cable.section.material.law is not MaterialLaw.TABULATED


def GetLineConstantEA(instance):
    return float(_l(instance).line.cable.section.material.ea)


SetLineConstantEA = _non_implemented("SetLineConstantEA")


def IsLinePressBend(instance):
    _l(instance)
    return False


SetLinePressBend = _non_implemented("SetLinePressBend")
SetLinePressInt = _non_implemented("SetLinePressInt")


def GetLineNodePos(instance, i):
    l = _l(instance)
    return tuple(map(float, l.sys.line_positions(l.index)[_node(l, i)]))


def GetLineNodeVel(instance, i):
    l = _l(instance)
    return tuple(map(float, l.sys.line_velocities(l.index)[_node(l, i)]))


def GetLineNodeTen(instance, i):
    """MoorDyn's node tension: the end segment's at the ends, the mean of the two segments inside [N]."""
    l = _l(instance)
    return tuple(map(float, l.sys.line_node_tensions(l.index)[_node(l, i)]))


def _node_vector(getter_name):
    def get(instance, i):
        l = _l(instance)
        k = _node(l, i)
        return tuple(map(float, getattr(l.sys, getter_name)(l.index)[k]))
    return get


GetLineNodeForce = _node_vector("line_node_forces")
GetLineNodeForce.__doc__ = ("Net node force [N]: at the ends the line's force on its end point, inside the "
                            "node lump's mass times its acceleration (pymoorfem.physics.lumped).")
GetLineNodeWeight = _node_vector("line_node_weights")
GetLineNodeWeight.__doc__ = "Weight plus buoyancy of MoorDyn's node lump [N] (pymoorfem.physics.lumped)."
GetLineNodeDrag = _node_vector("line_node_drag")
GetLineNodeDrag.__doc__ = "Morison drag of MoorDyn's node lump at the node's state [N] (pymoorfem.physics.lumped)."
GetLineNodeSeabedForce = _node_vector("line_node_seabed_forces")
GetLineNodeSeabedForce.__doc__ = "Seabed force of MoorDyn's node lump at the node's state [N] (pymoorfem.physics.lumped)."


def GetLineNodeBendStiff(instance, i):
    """Bending-stiffness force [N]: zero (lines carry no bending stiffness in this model)."""
    _node(_l(instance), i)
    return (0.0, 0.0, 0.0)


def GetLineNodeFroudeKrilov(instance, i):
    """Froude–Krylov force [N]: zero (no waves; a steady current has no acceleration)."""
    _node(_l(instance), i)
    return (0.0, 0.0, 0.0)


def GetLineNodeM(instance, i):
    """Mass plus added mass of MoorDyn's node lump [kg], 3×3 as nested tuples (pymoorfem.physics.lumped)."""
    l = _l(instance)
    k = _node(l, i)
    return tuple(tuple(map(float, row)) for row in l.sys.line_node_masses(l.index)[k])


def GetLineNodeCurv(instance, i):
    l = _l(instance)
    _node(l, i)
    return 0.0


def GetLineFairTen(instance):
    """|GetLineNodeTen(N)|: the tension of the top segment [N] (as MoorDyn)."""
    l = _l(instance)
    return float(np.linalg.norm(l.sys.line_node_tensions(l.index)[-1]))


def GetLineMaxTen(instance):
    """max |GetLineNodeTen(i)| over i = 0 … N−1 (MoorDyn skips node N) [N]."""
    l = _l(instance)
    return float(np.max(np.linalg.norm(l.sys.line_node_tensions(l.index)[:-1], axis=1)))


SaveLineVTK = _non_implemented("SaveLineVTK")


# ---------------------------------------------------------------------- pymoorfem extensions
def SetOption(instance, name, value):
    """Change a pymoorfem solver option before Init (extension, used by the FMU's parameters).

    Accepted: pmf_order, pmf_elements_per_segment, pmf_material (the lines are rebuilt), pmf_rho_inf,
    pmf_newton_tol, pmf_newton_maxit, pmf_dt, pmf_seabed_smoothing.
    """
    inst = _instance(instance)
    s = inst.check()
    if s.initialized:
        _fail("options can only be changed before Init", ERRCODE_INVALID_VALUE)
    _guard(lambda: _rebuild_with_option(inst, str(name), value), f"SetOption({name})")
    return ERRCODE_SUCCESS


def _rebuild_with_option(inst, name, value):
    inst.system = System.from_model(with_option(inst.system.model, name, value))
    inst.outputs.close()
    inst.outputs = OutputFiles(inst.system)


def CoupledDOFNames(instance):
    """Names of the coupled DOFs in order: body<id>_x … body<id>_yaw, then point<id>_x … (extension)."""
    return _instance(instance).check().coupled.names


def GetOutputs(instance):
    """The main-file channels recorded so far as arrays: ``{"Time": …, name: …}`` (extension)."""
    return _instance(instance).outputs.recorder.as_arrays()


def GetSystem(instance):
    """The underlying :class:`pymoorfem.system.system.System` (extension)."""
    return _instance(instance).check()
