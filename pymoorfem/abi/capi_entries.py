"""The table of MoorDyn's C entry points: C name → handle kind, backend function, argument shape.

:data:`ENTRY_POINTS` has one row per exported C function forwarded to Python (every ``DECLDIR``
prototype of ``capi/include`` except ``WaveNumber``, which is plain C; the ``PMF_`` rows are pymoorfem's
extensions of ``pymoorfem_ext.h``).  :mod:`pymoorfem.abi.capi`
generates the implementation of each row from its shape; a ``CUSTOM`` row names the
:class:`pymoorfem.abi.capi.Binding` method (dotted path from the binding) written by hand.

Shapes (the C arguments after the handle; ``[i]`` is a node index 0..N when ``node`` is set):

=========  ================================  ==================================================
shape      C arguments                        what the implementation does
=========  ================================  ==================================================
SCALAR     ``(h[, i], T* out)``               ``out[0] = convert(backend(obj[, i]))``
VECTOR     ``(h[, i], double out[size])``     ``out[:size] = backend(obj[, i])``
MATRIX     ``(h[, i], double out[k][k])``     the same, ``size = k*k``, row by row
SETTER     ``(h, T value)``                   status of ``backend(obj, convert(value))``
TEXT       ``(h, const char* s)``             status of ``backend(obj, s)``
COUNT      ``(system, unsigned int* n)``      ``n[0]`` = number of objects of ``child`` (cached)
CHILD      ``(system[, unsigned int i])``     the handle of object i (1-based) of ``child``
SEGMENTS   ``(h, unsigned int* n)``           ``n[0]`` = N, the segments (cached; bounds i)
CUSTOM     anything else                      the Binding method ``method``
=========  ================================  ==================================================
"""
from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Callable

from pymoorfem.abi.handles import COUNTER, GETTER, SEGMENTS, Kind
from pymoorfem.errors import MoorDynCode

__all__ = ["Shape", "EntryPoint", "ENTRY_POINTS", "generate", "status"]

SUCCESS = int(MoorDynCode.SUCCESS)


class Shape(enum.Enum):
    SCALAR = "scalar"
    VECTOR = "vector"
    MATRIX = "matrix"
    SETTER = "setter"
    TEXT = "text"
    COUNT = "count"
    CHILD = "child"
    SEGMENTS = "segments"
    CUSTOM = "custom"


@dataclass(frozen=True)
class EntryPoint:
    """One row of :data:`ENTRY_POINTS`."""

    kind: Kind | None           # handle kind of the first argument; None: no handle (legacy API)
    backend: str | None         # the backend function called (once) by the generated code
    shape: Shape
    convert: Callable | None = None   # SCALAR: result → C value; SETTER: C value → argument
    size: int = 1               # values written by VECTOR / MATRIX
    node: bool = False          # a node index follows the handle
    child: Kind | None = None   # COUNT / CHILD: the kind of the objects counted or fetched
    method: str | None = None   # CUSTOM: attribute path of the implementation on the Binding

    @property
    def numbered(self) -> bool:
        """CHILD rows taking an object index (lines, points, bodies, rods; not waves, seafloor)."""
        return self.child in COUNTER

    @property
    def arity(self) -> int | None:
        """The number of C parameters a generated implementation takes (None for CUSTOM)."""
        if self.shape is Shape.CUSTOM:
            return None
        if self.shape is Shape.CHILD:
            return 2 if self.numbered else 1
        return 3 if self.node else 2


def status(result) -> int:
    """A backend status as a MoorDyn code: None/True (or anything not an int) is success."""
    if isinstance(result, int) and not isinstance(result, bool):
        return int(result)
    return SUCCESS


def _flag(value) -> int:
    """A backend truth value as MoorDyn's ``int`` 1 or 0."""
    return 1 if value else 0


def _scalar(kind: Kind, backend: str, convert: Callable, node: bool = False) -> EntryPoint:
    return EntryPoint(kind, backend, Shape.SCALAR, convert, node=node)


def _vector(kind: Kind, backend: str, n: int, node: bool = False) -> EntryPoint:
    return EntryPoint(kind, backend, Shape.VECTOR, size=n, node=node)


def _matrix(kind: Kind, backend: str, k: int, node: bool = False) -> EntryPoint:
    return EntryPoint(kind, backend, Shape.MATRIX, size=k * k, node=node)


def _setter(kind: Kind, backend: str, convert: Callable) -> EntryPoint:
    return EntryPoint(kind, backend, Shape.SETTER, convert)


def _text(kind: Kind, backend: str) -> EntryPoint:
    return EntryPoint(kind, backend, Shape.TEXT)


def _count(child: Kind) -> EntryPoint:
    return EntryPoint(Kind.SYSTEM, COUNTER[child], Shape.COUNT, child=child)


def _child(kind: Kind) -> EntryPoint:
    return EntryPoint(Kind.SYSTEM, GETTER[kind], Shape.CHILD, child=kind)


def _segments(kind: Kind) -> EntryPoint:
    return EntryPoint(kind, SEGMENTS[kind], Shape.SEGMENTS)


def _custom(kind: Kind | None, backend: str | None, method: str) -> EntryPoint:
    return EntryPoint(kind, backend, Shape.CUSTOM, method=method)


SYSTEM, LINE, POINT, BODY, ROD, WAVES, SEAFLOOR = (Kind.SYSTEM, Kind.LINE, Kind.POINT, Kind.BODY, Kind.ROD,
                                                   Kind.WAVES, Kind.SEAFLOOR)

#: Every forwarded C function: its handle kind, backend function and argument shape.
ENTRY_POINTS: dict[str, EntryPoint] = {
    # ---------------------------------------------------------------- MoorDyn2.h: the system
    "MoorDyn_Create": _custom(None, "Create", "create"),
    "MoorDyn_NCoupledDOF": _custom(SYSTEM, "NCoupledDOF", "ncoupled_dof"),
    "MoorDyn_SetVerbosity": _setter(SYSTEM, "SetVerbosity", int),
    "MoorDyn_SetLogFile": _text(SYSTEM, "SetLogFile"),
    "MoorDyn_SetLogLevel": _setter(SYSTEM, "SetLogLevel", int),
    "MoorDyn_Log": _custom(SYSTEM, "Log", "log_message"),
    "MoorDyn_Init": _custom(SYSTEM, "Init", "init"),
    "MoorDyn_Init_NoIC": _custom(SYSTEM, "Init_NoIC", "init_no_ic"),
    "MoorDyn_Step": _custom(SYSTEM, "Step", "step"),
    "MoorDyn_Close": _custom(SYSTEM, "Close", "close"),
    "MoorDyn_GetWaves": _child(WAVES),
    "MoorDyn_GetSeafloor": _child(SEAFLOOR),
    "MoorDyn_ExternalWaveKinInit": _scalar(SYSTEM, "ExternalWaveKinInit", int),
    "MoorDyn_ExternalWaveKinGetN": _scalar(SYSTEM, "ExternalWaveKinGetN", int),
    "MoorDyn_ExternalWaveKinGetCoordinates": _custom(SYSTEM, "ExternalWaveKinGetCoordinates",
                                                    "external_wavekin_coordinates"),
    "MoorDyn_ExternalWaveKinSet": _custom(SYSTEM, "ExternalWaveKinSet", "external_wavekin_set"),
    "MoorDyn_GetNumberBodies": _count(BODY),
    "MoorDyn_GetBody": _child(BODY),
    "MoorDyn_GetNumberRods": _count(ROD),
    "MoorDyn_GetRod": _child(ROD),
    "MoorDyn_GetNumberPoints": _count(POINT),
    "MoorDyn_GetPoint": _child(POINT),
    "MoorDyn_GetNumberLines": _count(LINE),
    "MoorDyn_GetLine": _child(LINE),
    "MoorDyn_GetFASTtens": _custom(SYSTEM, "GetFASTtens", "get_fast_tens"),
    "MoorDyn_BreakLine": _custom(SYSTEM, "BreakLine", "break_line"),
    "MoorDyn_GetDt": _scalar(SYSTEM, "GetDt", float),
    "MoorDyn_SetDt": _setter(SYSTEM, "SetDt", float),
    "MoorDyn_GetCFL": _scalar(SYSTEM, "GetCFL", float),
    "MoorDyn_SetCFL": _setter(SYSTEM, "SetCFL", float),
    "MoorDyn_GetTimeScheme": _custom(SYSTEM, "GetTimeScheme", "get_time_scheme"),
    "MoorDyn_SetTimeScheme": _text(SYSTEM, "SetTimeScheme"),
    "MoorDyn_SaveState": _text(SYSTEM, "SaveState"),
    "MoorDyn_LoadState": _text(SYSTEM, "LoadState"),
    "MoorDyn_Serialize": _custom(SYSTEM, "Serialize", "serialize"),
    "MoorDyn_Deserialize": _custom(SYSTEM, "Deserialize", "deserialize"),
    "MoorDyn_Save": _text(SYSTEM, "Save"),
    "MoorDyn_Load": _text(SYSTEM, "Load"),
    "MoorDyn_SaveVTK": _text(SYSTEM, "SaveVTK"),
    # ---------------------------------------------------------------- Line.h
    "MoorDyn_GetLineID": _scalar(LINE, "GetLineID", int),
    "MoorDyn_GetLineN": _segments(LINE),
    "MoorDyn_GetLineNumberNodes": _scalar(LINE, "GetLineNumberNodes", int),
    "MoorDyn_GetLineUnstretchedLength": _scalar(LINE, "GetLineUnstretchedLength", float),
    "MoorDyn_SetLineUnstretchedLength": _setter(LINE, "SetLineUnstretchedLength", float),
    "MoorDyn_SetLineUnstretchedLengthVel": _setter(LINE, "SetLineUnstretchedLengthVel", float),
    "MoorDyn_IsLineConstantEA": _scalar(LINE, "IsLineConstantEA", _flag),
    "MoorDyn_GetLineConstantEA": _scalar(LINE, "GetLineConstantEA", float),
    "MoorDyn_SetLineConstantEA": _setter(LINE, "SetLineConstantEA", float),
    "MoorDyn_IsLinePressBend": _scalar(LINE, "IsLinePressBend", _flag),
    "MoorDyn_SetLinePressBend": _setter(LINE, "SetLinePressBend", bool),
    "MoorDyn_SetLinePressInt": _custom(LINE, "SetLinePressInt", "set_line_press_int"),
    "MoorDyn_GetLineNodePos": _vector(LINE, "GetLineNodePos", 3, node=True),
    "MoorDyn_GetLineNodeVel": _vector(LINE, "GetLineNodeVel", 3, node=True),
    "MoorDyn_GetLineNodeForce": _vector(LINE, "GetLineNodeForce", 3, node=True),
    "MoorDyn_GetLineNodeTen": _vector(LINE, "GetLineNodeTen", 3, node=True),
    "MoorDyn_GetLineNodeBendStiff": _vector(LINE, "GetLineNodeBendStiff", 3, node=True),
    "MoorDyn_GetLineNodeWeight": _vector(LINE, "GetLineNodeWeight", 3, node=True),
    "MoorDyn_GetLineNodeDrag": _vector(LINE, "GetLineNodeDrag", 3, node=True),
    "MoorDyn_GetLineNodeFroudeKrilov": _vector(LINE, "GetLineNodeFroudeKrilov", 3, node=True),
    "MoorDyn_GetLineNodeSeabedForce": _vector(LINE, "GetLineNodeSeabedForce", 3, node=True),
    "MoorDyn_GetLineNodeCurv": _scalar(LINE, "GetLineNodeCurv", float, node=True),
    "MoorDyn_GetLineNodeM": _matrix(LINE, "GetLineNodeM", 3, node=True),
    "MoorDyn_GetLineFairTen": _scalar(LINE, "GetLineFairTen", float),
    "MoorDyn_GetLineMaxTen": _scalar(LINE, "GetLineMaxTen", float),
    "MoorDyn_SaveLineVTK": _text(LINE, "SaveLineVTK"),
    # ---------------------------------------------------------------- Point.h
    "MoorDyn_GetPointID": _scalar(POINT, "GetPointID", int),
    "MoorDyn_GetPointType": _scalar(POINT, "GetPointType", int),
    "MoorDyn_GetPointPos": _vector(POINT, "GetPointPos", 3),
    "MoorDyn_GetPointVel": _vector(POINT, "GetPointVel", 3),
    "MoorDyn_GetPointForce": _vector(POINT, "GetPointForce", 3),
    "MoorDyn_GetPointM": _matrix(POINT, "GetPointM", 3),
    "MoorDyn_GetPointNAttached": _scalar(POINT, "GetPointNAttached", int),
    "MoorDyn_GetPointAttached": _custom(POINT, "GetPointAttached", "point_attached"),
    "MoorDyn_SavePointVTK": _text(POINT, "SavePointVTK"),
    # ---------------------------------------------------------------- Body.h
    "MoorDyn_GetBodyID": _scalar(BODY, "GetBodyID", int),
    "MoorDyn_GetBodyType": _scalar(BODY, "GetBodyType", int),
    "MoorDyn_GetBodyState": _custom(BODY, "GetBodyState", "body_state"),
    "MoorDyn_GetBodyPos": _vector(BODY, "GetBodyPos", 3),
    "MoorDyn_GetBodyAngle": _vector(BODY, "GetBodyAngle", 3),
    "MoorDyn_GetBodyVel": _vector(BODY, "GetBodyVel", 3),
    "MoorDyn_GetBodyAngVel": _vector(BODY, "GetBodyAngVel", 3),
    "MoorDyn_GetBodyForce": _vector(BODY, "GetBodyForce", 6),
    "MoorDyn_GetBodyM": _matrix(BODY, "GetBodyM", 6),
    "MoorDyn_SaveBodyVTK": _text(BODY, "SaveBodyVTK"),
    # ---------------------------------------------------------------- Rod.h
    "MoorDyn_GetRodID": _scalar(ROD, "GetRodID", int),
    "MoorDyn_GetRodType": _scalar(ROD, "GetRodType", int),
    "MoorDyn_GetRodForce": _vector(ROD, "GetRodForce", 6),
    "MoorDyn_GetRodM": _matrix(ROD, "GetRodM", 6),
    "MoorDyn_GetRodN": _segments(ROD),
    "MoorDyn_GetRodNumberNodes": _scalar(ROD, "GetRodNumberNodes", int),
    "MoorDyn_GetRodNodePos": _vector(ROD, "GetRodNodePos", 3, node=True),
    "MoorDyn_GetRodNodeVel": _vector(ROD, "GetRodNodeVel", 3, node=True),
    "MoorDyn_SaveRodVTK": _text(ROD, "SaveRodVTK"),
    # ---------------------------------------------------------------- Waves.h, Seafloor.h
    "MoorDyn_GetWavesKin": _custom(WAVES, "GetWavesKin", "waves_kin"),
    "MoorDyn_GetDepthAt": _custom(SEAFLOOR, "GetDepthAt", "depth_at"),
    "MoorDyn_GetAverageDepth": _scalar(SEAFLOOR, "GetAverageDepth", float),
    "MoorDyn_GetMinDepth": _scalar(SEAFLOOR, "GetMinDepth", float),
    # ---------------------------------------------------------------- pymoorfem_ext.h: our extensions
    "PMF_GetCoupledStiffness": _custom(SYSTEM, "GetCoupledStiffness", "extensions.coupled_stiffness"),
    "PMF_GetCoupledDamping": _custom(SYSTEM, "GetCoupledDamping", "extensions.coupled_damping"),
    "PMF_GetCoupledMass": _custom(SYSTEM, "GetCoupledMass", "extensions.coupled_mass"),
    # ---------------------------------------------------------------- MoorDyn.h: legacy v1 (capi_legacy)
    "MoorDynInit": _custom(None, "Init", "legacy.init"),
    "MoorDynStep": _custom(None, "Step", "legacy.step"),
    "MoorDynClose": _custom(None, "Close", "legacy.close"),
    "externalWaveKinInit": _custom(None, "ExternalWaveKinInit", "legacy.external_wavekin_init"),
    "getWaveKinCoordinates": _custom(None, "ExternalWaveKinGetCoordinates", "legacy.wavekin_coordinates"),
    "setWaveKin": _custom(None, "ExternalWaveKinSet", "legacy.set_wavekin"),
    "GetFairTen": _custom(None, "GetLineFairTen", "legacy.fair_tension"),
    "GetFASTtens": _custom(None, "GetFASTtens", "legacy.fast_tensions"),
    "GetPointPos": _custom(None, "GetPointPos", "legacy.point_pos"),
    "GetPointForce": _custom(None, "GetPointForce", "legacy.point_force"),
    "GetNodePos": _custom(None, "GetLineNodePos", "legacy.node_pos"),
    "AllOutput": _custom(None, None, "legacy.all_output"),
    "SetDisableConsole": _custom(None, None, "legacy.set_disable_console"),
}


# ====================================================================== generated implementations
def _make_getter(b, entry: EntryPoint):
    """SCALAR, VECTOR and MATRIX rows: ``(handle[, node], out)``, one backend call, out written."""
    reg, name, kind, size, convert = b.registry, entry.backend, entry.kind, entry.size, entry.convert
    fn, need, put, cast = b.fn, b.need, b.put, b.ffi.cast
    if entry.shape is Shape.SCALAR:
        def write(out, value):
            out[0] = convert(value)
    elif entry.shape is Shape.VECTOR:
        def write(out, value):
            put(out, size, value)
    else:
        def write(out, value):
            put(cast("double *", out), size, value)

    if entry.node:
        def impl(h, i, out):
            o = reg.object(h, kind)
            reg.check_node(o, i)
            need(out)
            write(out, fn(name)(o.obj, i))
            return SUCCESS
    else:
        target = b.target

        def impl(h, out):
            obj = target(h, kind)
            need(out)
            write(out, fn(name)(obj))
            return SUCCESS
    return impl


def _make_setter(b, entry: EntryPoint):
    """SETTER rows: ``(handle, value)`` → ``backend(object, convert(value))``, a status."""
    name, kind, convert, target, fn = entry.backend, entry.kind, entry.convert, b.target, b.fn

    def impl(h, value):
        return status(fn(name)(target(h, kind), convert(value)))
    return impl


def _make_text(b, entry: EntryPoint):
    """TEXT rows: ``(handle, const char*)`` → ``backend(object, str)``, a status."""
    name, kind, target, fn, string = entry.backend, entry.kind, b.target, b.fn, b.string

    def impl(h, text):
        obj = target(h, kind)
        return status(fn(name)(obj, string(text)))
    return impl


def _make_count(b, entry: EntryPoint):
    """COUNT rows: ``(system, unsigned int* n)``: the number of objects of ``entry.child``."""
    reg, child, need = b.registry, entry.child, b.need

    def impl(h, n):
        e = reg.system(h)
        need(n)
        n[0] = reg.count(e, child)
        return SUCCESS
    return impl


def _make_child(b, entry: EntryPoint):
    """CHILD rows: ``(system[, unsigned int i])`` → the handle of object i (1-based) of ``entry.child``."""
    reg, child = b.registry, entry.child
    if entry.numbered:
        def impl(h, i):
            return reg.child(reg.system(h), child, i).cdata
    else:
        def impl(h):
            return reg.child(reg.system(h), child).cdata
    return impl


def _make_segments(b, entry: EntryPoint):
    """SEGMENTS rows: ``(handle, unsigned int* n)``: N, the node range being 0..N (cached)."""
    reg, kind, need = b.registry, entry.kind, b.need

    def impl(h, n):
        o = reg.object(h, kind)
        need(n)
        n[0] = reg.segments(o)
        return SUCCESS
    return impl


_GENERATORS = {Shape.SCALAR: _make_getter, Shape.VECTOR: _make_getter, Shape.MATRIX: _make_getter,
               Shape.SETTER: _make_setter, Shape.TEXT: _make_text, Shape.COUNT: _make_count,
               Shape.CHILD: _make_child, Shape.SEGMENTS: _make_segments}


def generate(b, entry: EntryPoint) -> Callable:
    """The implementation of a non-CUSTOM row over binding ``b`` (a :class:`pymoorfem.abi.capi.Binding`:
    its ``registry``, ``fn``, ``target``, ``need``, ``put``, ``string``)."""
    return _GENERATORS[entry.shape](b, entry)
