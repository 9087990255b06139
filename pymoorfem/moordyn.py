"""The `moordyn` Python module's functions over pymoorfem's finite-strain system.

A script written for the ``moordyn`` PyPI package runs on pymoorfem by changing one import::

    import pymoorfem.moordyn as moordyn

Names, arguments, return values and errors follow ``moordyn`` 2.7: handles are opaque objects; getters
return tuples; ``Step`` returns the NCoupledDOF forces (the caller keeps its own clock); failures raise
``RuntimeError`` (here :class:`MoorDynError`, a RuntimeError that also carries MoorDyn's error code in
``.code``); ``Init`` returns 0 or an error code; a wrong number of coupled values raises ValueError.

Extensions (used by the C ABI and the FMU, harmless for scripts): ``GetTime`` (the system's own clock),
``CoupledDOFNames``, ``GetSystem`` (the underlying :class:`pymoorfem.system.system.System`), and the
coupled stiffness, damping and mass ``GetCoupledStiffness``, ``GetCoupledDamping``, ``GetCoupledMass``
(:mod:`pymoorfem.facade.linear`).

The per-node getters of MoorDyn's lumped masses (``GetLineNodeWeight``, ``…SeabedForce``, ``…Drag``,
``…M``, ``…Force``) apply MoorDyn's lump definitions to the finite-element vertices that are its nodes
(:mod:`pymoorfem.physics.lumped`), with the water's motion of the last step at the nodes; ``…BendStiff`` is
zero (no bending stiffness).  Inside a moving line ``GetLineNodeForce`` is the lump's mass times the smooth finite-element
acceleration, which does not carry the node-to-node oscillation of MoorDyn's lumped masses.

The water and seabed functions (``GetWaves``, ``GetWavesKin``, ``GetSeafloor``, ``GetDepthAt``, the host's
``ExternalWaveKin…``) are :mod:`pymoorfem.facade.water`'s.

What the finite-strain model does not support (rods, line breaking, bending stiffness …) raises :class:`MoorDynError` with ``ERRCODE_NON_IMPLEMENTED``.
"""
from __future__ import annotations

import os

import numpy as np

from .errors import PymoorfemError
from .io import generator as Generator  # moordyn.Generator: MoorDyn's input-file generator
from .system.build import with_option
from .system.recording import OutputFiles
from .system.system import System

from .facade.core import (  # the moordyn module's constants and error type
    LEVEL_NONE, LEVEL_ERR, LEVEL_WRN, LEVEL_MSG, LEVEL_DBG, ERRCODE_SUCCESS, ERRCODE_INVALID_INPUT_FILE,
    ERRCODE_INVALID_OUTPUT_FILE, ERRCODE_INVALID_INPUT, ERRCODE_NAN_ERROR, ERRCODE_MEM_ERROR,
    ERRCODE_INVALID_VALUE, ERRCODE_NON_IMPLEMENTED, ERRCODE_UNHANDLED_ERROR, BODY_TYPE_COUPLED,
    POINT_TYPE_COUPLED, BODY_TYPE_FREE, POINT_TYPE_FREE, BODY_TYPE_FIXED, POINT_TYPE_FIXED, ROD_TYPE_COUPLED,
    ROD_TYPE_CPLDPIN, ROD_TYPE_FREE, ROD_TYPE_PINNED, ROD_TYPE_FIXED, ENDPOINT_A, ENDPOINT_BOTTOM,
    ENDPOINT_B, ENDPOINT_TOP, BODY_TYPE_COUPLED_PINNED, MoorDynError, _fail, _Instance, _instance, _vec,
    _guard, _code, _non_implemented)
from .facade.objects import (  # Body.h, Point.h, Line.h
    GetBodyID, GetBodyType, GetBodyState, GetBodyPos, GetBodyAngle, GetBodyVel, GetBodyAngVel, GetBodyForce,
    GetBodyM, UseBodyVTK, GetRodID, GetRodType, GetRodForce, GetRodM, GetRodN,
    GetRodNumberNodes, GetRodNodePos, GetRodNodeVel, SaveRodVTK, GetPointID, GetPointType, GetPointPos,
    GetPointVel, GetPointForce, GetPointM, GetPointNAttached, GetPointAttached, GetLineID,
    GetLineN, GetLineNumberNodes, GetLineUnstretchedLength, SetLineUnstretchedLength,
    SetLineUnstretchedLengthVel, IsLineConstantEA, GetLineConstantEA, SetLineConstantEA, IsLinePressBend,
    SetLinePressBend, SetLinePressInt, GetLineNodePos, GetLineNodeVel, GetLineNodeTen, GetLineNodeForce,
    GetLineNodeWeight, GetLineNodeDrag, GetLineNodeSeabedForce, GetLineNodeBendStiff,
    GetLineNodeFroudeKrilov, GetLineNodeM, GetLineNodeCurv, GetLineFairTen, GetLineMaxTen)
from .facade.vtk import SaveBodyVTK, SaveLineVTK, SavePointVTK, SaveVTK  # MoorDyn's VTK output
from .facade.water import (  # Waves.h, Seafloor.h and the host's wave kinematics
    ExternalWaveKinGetCoordinates, ExternalWaveKinGetN, ExternalWaveKinInit, ExternalWaveKinSet, GetAverageDepth,
    GetDepthAt, GetMinDepth, GetSeafloor, GetWaveKinCoordinates, GetWaves, GetWavesKin, SetWaveKin)
from .facade.linear import GetCoupledDamping, GetCoupledMass, GetCoupledStiffness  # pymoorfem extensions

__all__ = [  # the moordyn package's names (and pymoorfem's extensions: see the module docstring)
    "BODY_TYPE_COUPLED", "BODY_TYPE_COUPLED_PINNED", "BODY_TYPE_FIXED", "BODY_TYPE_FREE", "BreakLine",
    "Close", "CoupledDOFNames", "Create", "Deserialize", "ENDPOINT_A", "ENDPOINT_B", "ENDPOINT_BOTTOM",
    "ENDPOINT_TOP", "ERRCODE_INVALID_INPUT", "ERRCODE_INVALID_INPUT_FILE", "ERRCODE_INVALID_OUTPUT_FILE",
    "ERRCODE_INVALID_VALUE", "ERRCODE_MEM_ERROR", "ERRCODE_NAN_ERROR", "ERRCODE_NON_IMPLEMENTED",
    "ERRCODE_SUCCESS", "ERRCODE_UNHANDLED_ERROR", "ExternalWaveKinGetCoordinates", "ExternalWaveKinGetN",
    "ExternalWaveKinInit", "ExternalWaveKinSet", "Generator", "GetAverageDepth", "GetBody", "GetBodyAngVel",
    "GetBodyAngle", "GetBodyForce", "GetBodyID", "GetBodyM", "GetBodyPos", "GetBodyState", "GetBodyType",
    "GetBodyVel", "GetCFL", "GetCoupledDamping", "GetCoupledMass", "GetCoupledStiffness", "GetDepthAt", "GetDt", "GetFASTtens", "GetLine", "GetLineConstantEA",
    "GetLineFairTen", "GetLineID", "GetLineMaxTen", "GetLineN", "GetLineNodeBendStiff", "GetLineNodeCurv",
    "GetLineNodeDrag", "GetLineNodeForce", "GetLineNodeFroudeKrilov", "GetLineNodeM", "GetLineNodePos",
    "GetLineNodeSeabedForce", "GetLineNodeTen", "GetLineNodeVel", "GetLineNodeWeight", "GetLineNumberNodes",
    "GetLineUnstretchedLength", "GetMinDepth", "GetNumberBodies", "GetNumberLines", "GetNumberPoints",
    "GetNumberRods", "GetOutputs", "GetPoint", "GetPointAttached", "GetPointForce", "GetPointID",
    "GetPointM", "GetPointNAttached", "GetPointPos", "GetPointType", "GetPointVel", "GetRod", "GetRodForce",
    "GetRodID", "GetRodM", "GetRodN", "GetRodNodePos", "GetRodNodeVel", "GetRodNumberNodes", "GetRodType",
    "GetSeafloor", "GetSystem", "GetTime", "GetTimeScheme", "GetWaveKinCoordinates", "GetWaves",
    "GetWavesKin", "Init", "Init_NoIC", "IsLineConstantEA", "IsLinePressBend", "LEVEL_DBG", "LEVEL_ERR",
    "LEVEL_MSG", "LEVEL_NONE", "LEVEL_WRN", "Load", "LoadState", "Log", "MoorDynError", "NCoupledDOF",
    "POINT_TYPE_COUPLED", "POINT_TYPE_FIXED", "POINT_TYPE_FREE", "ROD_TYPE_COUPLED", "ROD_TYPE_CPLDPIN",
    "ROD_TYPE_FIXED", "ROD_TYPE_FREE", "ROD_TYPE_PINNED", "Save", "SaveBodyVTK", "SaveLineVTK",
    "SavePointVTK", "SaveRodVTK", "SaveState", "SaveVTK", "Serialize", "SetCFL", "SetDt",
    "SetLineConstantEA", "SetLinePressBend", "SetLinePressInt", "SetLineUnstretchedLength",
    "SetLineUnstretchedLengthVel", "SetLogFile", "SetLogLevel", "SetOption", "SetTimeScheme", "SetVerbosity",
    "SetWaveKin", "Step", "UseBodyVTK"
]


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


def _init(instance, x, v, solve_static: bool) -> int:
    inst = _instance(instance)
    s = inst.check()
    n = s.n_coupled_dof
    x = _vec(x, n, "1st")
    v = _vec(v, n, "2nd")

    def init():
        s.init(x, v, solve_static=solve_static)
        inst.outputs.start()
    return _code(init, inst, "during the initialization")


def Init(instance, x, v):
    """Place the coupled objects at x with velocities v and compute the static equilibrium; 0 or a code."""
    return _init(instance, x, v, solve_static=True)


def Init_NoIC(instance, x, v):
    """As Init, without the static solve (lines start on their catenaries), e.g. before Load."""
    return _init(instance, x, v, solve_static=False)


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


BreakLine = _non_implemented("BreakLine")
GetCFL = _non_implemented("GetCFL")
SetCFL = _non_implemented("SetCFL")


def _object(instance, collection: str, index, what: str):
    """Object ``index`` (1-based) of the instance's ``collection`` (bodies, points or lines)."""
    inst = _instance(instance)
    inst.check()
    objects = getattr(inst, collection)
    if not (1 <= int(index) <= len(objects)):
        _fail(f"MoorDyn_{what}() failed", ERRCODE_INVALID_VALUE)
    return objects[int(index) - 1]


def GetNumberBodies(instance):
    return len(_instance(instance).check().bodies)


def GetBody(instance, body):
    """The body of 1-based index ``body``."""
    return _object(instance, "bodies", body, "GetBody")


def GetNumberRods(instance):
    _instance(instance).check()
    return 0


def GetRod(instance, rod):
    _fail("MoorDyn_GetRod() failed: rods are not supported", ERRCODE_INVALID_VALUE)


def GetNumberPoints(instance):
    return len(_instance(instance).check().points)


def GetPoint(instance, point):
    """The point of 1-based index ``point``."""
    return _object(instance, "points", point, "GetPoint")


def GetNumberLines(instance):
    return len(_instance(instance).check().lines)


def GetLine(instance, line):
    """The line of 1-based index ``line``."""
    return _object(instance, "lines", line, "GetLine")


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
