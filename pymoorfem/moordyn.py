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
(:mod:`pymoorfem.facade.linear`), and
``RecordOutputs``/``GetOutputs`` (the newest main-file rows in memory, bounded, only when asked: otherwise
the rows stream to the ``.out`` files and nothing grows with the steps).

Every function is total: whatever goes wrong inside it reaches the caller as :class:`MoorDynError` with
MoorDyn's code and a message (never a raw exception), a bad argument as the TypeError or ValueError the
``moordyn`` package raises (an index that is not an ``int``, a vector of the wrong size).  Non-finite or
impossible results are errors (:mod:`pymoorfem.system.sanity`, bounds in :mod:`pymoorfem.limits`); a
failed ``Load``/``Deserialize`` leaves the state unchanged; ``Close`` frees the system.

The per-node getters of MoorDyn's lumped masses (``GetLineNodeWeight``, ``…SeabedForce``, ``…Drag``,
``…M``, ``…Force``) apply MoorDyn's lump definitions to the finite-element vertices that are its nodes
(:mod:`pymoorfem.physics.lumped`, ``…BendStiff`` included: MoorDyn's lumped bending forces at those nodes),
with the water's motion of the last step at the nodes. ``GetLineNodeCurv`` is the finite-element curvature at
the node (:mod:`pymoorfem.physics.bending`).  Inside a moving line ``GetLineNodeForce`` is the lump's mass times
the smooth finite-element acceleration, which does not carry the node-to-node oscillation of MoorDyn's lumped
masses.

The water and seabed functions (``GetWaves``, ``GetWavesKin``, ``GetSeafloor``, ``GetDepthAt``, the host's
``ExternalWaveKin…``) are :mod:`pymoorfem.facade.water`'s.

What the finite-strain model does not support (line breaking, EI curves …) raises :class:`MoorDynError` with
``ERRCODE_NON_IMPLEMENTED``.
"""
from __future__ import annotations

import os
import types

import numpy as np

from .io import generator as Generator  # moordyn.Generator: MoorDyn's input-file generator
from .io.files import read_limited
from .system import snapshot
from .system.build import with_option
from .system.failure import apply_failures, break_line
from .system.recording import OutputFiles
from .system.system import System

from .facade.core import (  # the moordyn module's constants and error type
    LEVEL_NONE, LEVEL_ERR, LEVEL_WRN, LEVEL_MSG, LEVEL_DBG, ERRCODE_SUCCESS, ERRCODE_INVALID_INPUT_FILE,
    ERRCODE_INVALID_OUTPUT_FILE, ERRCODE_INVALID_INPUT, ERRCODE_NAN_ERROR, ERRCODE_MEM_ERROR,
    ERRCODE_INVALID_VALUE, ERRCODE_NON_IMPLEMENTED, ERRCODE_UNHANDLED_ERROR, BODY_TYPE_COUPLED,
    POINT_TYPE_COUPLED, BODY_TYPE_FREE, POINT_TYPE_FREE, BODY_TYPE_FIXED, POINT_TYPE_FIXED, ROD_TYPE_COUPLED,
    ROD_TYPE_CPLDPIN, ROD_TYPE_FREE, ROD_TYPE_PINNED, ROD_TYPE_FIXED, ENDPOINT_A, ENDPOINT_BOTTOM,
    ENDPOINT_B, ENDPOINT_TOP, BODY_TYPE_COUPLED_PINNED, MoorDynError, _fail, _Instance, _instance, _vec,
    _coupled_motion,
    _guard, _code, _non_implemented, _integer, _real, _describe, _edge, ArgumentTypeError, _Line, _Point)
from .facade.objects import (  # Body.h, Point.h, Line.h
    GetBodyID, GetBodyType, GetBodyState, GetBodyPos, GetBodyAngle, GetBodyVel, GetBodyAngVel, GetBodyForce,
    GetBodyM, UseBodyVTK, GetRodID, GetRodType, GetRodForce, GetRodM, GetRodN,
    GetRodNumberNodes, GetRodNodePos, GetRodNodeVel, GetPointID, GetPointType, GetPointPos,
    GetPointVel, GetPointForce, GetPointM, GetPointNAttached, GetPointAttached, GetLineID,
    GetLineN, GetLineNumberNodes, GetLineUnstretchedLength, SetLineUnstretchedLength,
    SetLineUnstretchedLengthVel, IsLineConstantEA, GetLineConstantEA, SetLineConstantEA, IsLinePressBend,
    SetLinePressBend, SetLinePressInt, GetLineNodePos, GetLineNodeVel, GetLineNodeTen, GetLineNodeForce,
    GetLineNodeWeight, GetLineNodeDrag, GetLineNodeSeabedForce, GetLineNodeBendStiff,
    GetLineNodeFroudeKrilov, GetLineNodeM, GetLineNodeCurv, GetLineFairTen, GetLineMaxTen)
from .facade.vtk import SaveBodyVTK, SaveLineVTK, SavePointVTK, SaveRodVTK, SaveVTK  # MoorDyn's VTK output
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
    "ROD_TYPE_FIXED", "ROD_TYPE_FREE", "ROD_TYPE_PINNED", "RecordOutputs", "Save", "SaveBodyVTK", "SaveLineVTK",
    "SavePointVTK", "SaveRodVTK", "SaveState", "SaveVTK", "Serialize", "SetCFL", "SetDt",
    "SetLineConstantEA", "SetLinePressBend", "SetLinePressInt", "SetLineUnstretchedLength",
    "SetLineUnstretchedLengthVel", "SetLogFile", "SetLogLevel", "SetOption", "SetTimeScheme", "SetVerbosity",
    "SetWaveKin", "Step", "UseBodyVTK"
]


# ---------------------------------------------------------------------- MoorDyn2.h
def Create(filepath=""):
    """Read a MoorDyn input file and build the system; raises RuntimeError (:class:`MoorDynError`, with
    MoorDyn's code) on any error: what :func:`pymoorfem.system.support.creation_error` reports."""
    path = os.fspath(filepath) if filepath else os.path.join("Mooring", "lines.txt")

    def create():
        system = System.from_file(path)
        inst = _Instance(system, path, OutputFiles(system))
        if inst.outputs.notice:   # another live system writes this input's files: say where these go
            inst.log(LEVEL_WRN, f"Warning: {inst.outputs.notice}")
        return inst
    return _guard(create, "MoorDyn_Create() failed")


def NCoupledDOF(instance):
    return _instance(instance).check().n_coupled_dof


def SetVerbosity(instance, verbosity):
    inst = _instance(instance)
    inst.verbosity = _integer(verbosity, "verbosity")
    return ERRCODE_SUCCESS


def SetLogFile(instance, filepath):
    inst = _instance(instance)
    try:
        open(filepath, "a").close()
    except (OSError, ValueError, TypeError):
        return ERRCODE_INVALID_OUTPUT_FILE
    inst.log_file = filepath
    return ERRCODE_SUCCESS


def SetLogLevel(instance, verbosity):
    inst = _instance(instance)
    inst.log_level = _integer(verbosity, "level")
    return ERRCODE_SUCCESS


def Log(instance, level, msg):
    _instance(instance).log(_integer(level, "level"), str(msg))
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
    """One coupling step from t to t + dt; returns the NCoupledDOF forces on the coupled objects.

    ``t`` is the host's clock (ignored, as MoorDyn does); ``dt`` must be finite (a non-finite one is
    ``ERRCODE_INVALID_VALUE``), ``dt <= 0`` integrates nothing and returns the current forces."""
    inst = _instance(instance)
    s = inst.check()
    motion = _coupled_motion(s, x, v)
    _real(t, "t")
    dt = _real(dt, "dt")
    f = _guard(lambda: s.step_motion(motion, dt), "MoorDyn reported an error integrating")
    if s.model.failures:   # the FAILURE rows due at the end of the step
        new = _guard(lambda: apply_failures(s), "MoorDyn reported an error breaking a line")
        if new is not s:
            _replace_system(inst, new)
            s, f = new, new.forces()
    if dt > 0 and inst.outputs.enabled:
        _guard(lambda: inst.outputs.write(s.time, dt), "MoorDyn reported an error writing outputs")
    return tuple(f.tolist())


def GetTime(instance):
    """The system's own clock [s]: 0 after Init, advanced by each Step's dt (MoorDyn_Step's *t)."""
    return float(_instance(instance).check().time)


def Close(instance):
    """Close the output files and free the system (every later call on the handle is an error)."""
    inst = _instance(instance)
    if inst.closed:
        return ERRCODE_INVALID_VALUE
    inst.close()
    return ERRCODE_SUCCESS




def _object(instance, collection: str, index, what: str):
    """Object ``index`` (1-based) of the instance's ``collection`` (bodies, points or lines): TypeError for a
    non-integer, MoorDynError when out of range."""
    inst = _instance(instance)
    inst.check()
    objects = getattr(inst, collection)
    i = _integer(index, collection[:-1] if collection != "bodies" else "body")
    if not (1 <= i <= len(objects)):
        _fail(f"MoorDyn_{what}() failed: there is no {collection[:-1] if collection != 'bodies' else 'body'} {i} "
              f"(1 … {len(objects)})", ERRCODE_INVALID_VALUE)
    return objects[i - 1]


def GetNumberBodies(instance):
    return len(_instance(instance).check().bodies)


def GetBody(instance, body):
    """The body of 1-based index ``body``."""
    return _object(instance, "bodies", body, "GetBody")


def GetNumberRods(instance):
    return len(_instance(instance).check().rods)


def GetRod(instance, rod):
    """The rod of 1-based index ``rod``."""
    return _object(instance, "rods", rod, "GetRod")


def GetNumberPoints(instance):
    inst = _instance(instance)
    inst.check()
    return len(inst.points)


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
    n = _integer(n_lines, "n_lines")
    if n > len(s.lines) or n < 0:
        _fail(f"MoorDyn reported an error: {n} lines asked for, the system has {len(s.lines)}",
              ERRCODE_INVALID_VALUE)
    return tuple(tuple(float(np.float32(v)) for v in values) for values in s.fast_tensions(n))


def GetDt(instance):
    """The internal time step [s]: a coupling step is integrated in implicit steps of at most dt (0: one
    step per coupling step): the file's pmf_dt, or what SetDt/SetCFL set (:mod:`pymoorfem.system.time_step`)."""
    return float(_instance(instance).check().internal_dt)


def SetDt(instance, dt):
    """Set the internal time step [s] (0: one implicit step per coupling step); the CFL follows."""
    s = _instance(instance).check()
    dt = _real(dt, "dt")
    _guard(lambda: s.set_internal_dt(dt), "MoorDyn_SetDt() failed")
    return ERRCODE_SUCCESS


def GetCFL(instance):
    """MoorDyn's CFL number of the internal step: max over the lines of dt/(2π (L/N)/√(EA/m))."""
    return float(_instance(instance).check().cfl)


def SetCFL(instance, cfl):
    """Set the internal time step from a CFL number (the smallest step over the lines, as MoorDyn)."""
    s = _instance(instance).check()
    cfl = _real(cfl, "cfl")
    _guard(lambda: s.set_cfl(cfl), "MoorDyn_SetCFL() failed")
    return ERRCODE_SUCCESS


def GetTimeScheme(instance):
    """What integrates the system, for the MoorDyn scheme the file or the host named, e.g.
    ``generalised-alpha rho_inf=0 for aca10`` (about as long as MoorDyn's own names, for hosts' buffers)."""
    s = _instance(instance).check()
    return f"generalised-alpha rho_inf={s.rho_inf:g} for {s.time_scheme.name}"


def SetTimeScheme(instance, name):
    """Accept any scheme name MoorDyn accepts (``ERRCODE_INVALID_VALUE`` otherwise, as MoorDyn); the
    system keeps integrating with its implicit generalised-alpha scheme, which is logged once."""
    inst = _instance(instance)
    s = inst.check()
    scheme = _guard(lambda: s.set_time_scheme(str(name)), "MoorDyn_SetTimeScheme() failed")
    if not inst.scheme_noted:
        inst.scheme_noted = True
        inst.log(LEVEL_MSG, f"time scheme {scheme.name} ({scheme.description}) accepted: pymoorfem integrates "
                            f"with its implicit generalised-alpha scheme (rho_inf = {s.rho_inf:g}), internal "
                            f"step {s.internal_dt:g} s (0: one per coupling step)")
    return ERRCODE_SUCCESS


def Serialize(instance):
    s = _instance(instance).check()
    return _guard(s.serialize, "MoorDyn_Serialize() failed")


def Deserialize(instance, data):
    """Restore a state written by Serialize; atomic: when it fails the system keeps its state."""
    s = _instance(instance).check()
    if not isinstance(data, (bytes, bytearray, memoryview)):
        raise ArgumentTypeError(f"a bytes-like state is required, not '{type(data).__name__}'")
    before, initialized = s.serialize(), s.initialized
    try:
        _guard(lambda: s.deserialize(bytes(data)), "MoorDyn_Deserialize() failed")
    except MoorDynError:
        s.deserialize(before)
        s.initialized = initialized
        raise


def SaveState(instance, filepath):
    """Write the state (Serialize) to ``filepath``; ERRCODE_INVALID_OUTPUT_FILE when it cannot be written."""
    data = Serialize(instance)
    try:
        with open(os.fspath(filepath), "wb") as f:
            f.write(data)
    except (OSError, ValueError) as exc:
        raise MoorDynError(f"MoorDyn_Save(): the file {filepath!r} cannot be written: {_describe(exc)}",
                           ERRCODE_INVALID_OUTPUT_FILE) from exc


def LoadState(instance, filepath):
    """Restore the state saved in ``filepath`` (atomic, as Deserialize)."""
    s = _instance(instance).check()
    try:
        data = read_limited(os.fspath(filepath), limit=64 + snapshot.largest_size(s))
    except (OSError, ValueError) as exc:
        raise MoorDynError(f"MoorDyn_Load(): cannot read {filepath!r}: {_describe(exc)}",
                           ERRCODE_INVALID_INPUT_FILE) from exc
    Deserialize(instance, data)


Save = SaveState
Load = LoadState


# ---------------------------------------------------------------------- pymoorfem extensions
def BreakLine(instance, point, line):
    """MoorDyn_BreakLine: the end of ``line`` attached to ``point`` comes loose on a new massless Free point
    (appended to the points) where it is (:mod:`pymoorfem.system.failure`); the outputs continue."""
    inst = _instance(instance)
    s = inst.check()
    if not (isinstance(point, _Point) and point.inst is inst and isinstance(line, _Line) and line.inst is inst):
        _fail("BreakLine: a point and a line of this system", ERRCODE_INVALID_VALUE)
    if not s.initialized:
        _fail("BreakLine: the system is not initialised (call Init first)", ERRCODE_INVALID_VALUE)
    _replace_system(inst, _guard(lambda: break_line(s, point.index, line.index), "BreakLine"))
    return ERRCODE_SUCCESS


def _replace_system(inst, new) -> None:
    """Go on with ``new``, the instance's system rebuilt after a line broke (its points appended)."""
    inst.system = new
    inst.points.extend(_Point(inst, k) for k in range(len(inst.points), new.n_file_points))
    if inst.outputs is not None:
        inst.outputs.follow(new)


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
    """Rebuild the system with the option; on failure the instance keeps its system and files."""
    system = System.from_model(with_option(inst.system.model, name, value))
    recorder = inst.outputs.recorder
    inst.outputs.close()
    try:
        outputs = OutputFiles(system)
    except BaseException:
        inst.outputs = OutputFiles(inst.system)
        raise
    if recorder is not None:
        outputs.record(recorder.max_rows)
    inst.system, inst.outputs = system, outputs


def RecordOutputs(instance, max_rows=10_000):
    """Keep the newest ``max_rows`` rows of the main output file in memory as well, for
    :func:`GetOutputs` (extension; without it nothing is kept: the rows stream to the file)."""
    inst = _instance(instance)
    inst.check()
    n = _integer(max_rows, "max_rows")
    _guard(lambda: inst.outputs.record(n), "RecordOutputs")
    return ERRCODE_SUCCESS


def CoupledDOFNames(instance):
    """Names of the coupled DOFs in order: body<id>_x … body<id>_yaw, then point<id>_x … (extension)."""
    return _instance(instance).check().coupled.names


def GetOutputs(instance):
    """The main-file rows kept since :func:`RecordOutputs` as arrays: ``{"Time": …, name: …}`` (extension)."""
    inst = _instance(instance)
    inst.check()
    if inst.outputs.recorder is None:
        _fail("GetOutputs: nothing is recorded; call RecordOutputs(system, max_rows) before Init",
              ERRCODE_INVALID_VALUE)
    return inst.outputs.recorder.as_arrays()


def GetSystem(instance):
    """The underlying :class:`pymoorfem.system.system.System` (extension)."""
    return _instance(instance).check()


# ---------------------------------------------------------------------- every function is an edge
def _total(namespace: dict) -> None:
    """Wrap every public function in :func:`pymoorfem.facade.core._edge`: whatever it raises reaches the
    caller as MoorDynError (RuntimeError with MoorDyn's code), or as the TypeError/ValueError of a bad
    argument, as the ``moordyn`` package raises them."""
    for name in __all__:
        value = namespace[name]
        if isinstance(value, types.FunctionType):
            namespace[name] = _edge(value)


_total(globals())
