"""The table of MoorDyn's C entry points: C name → handle kind, backend function, argument shape.

:data:`ENTRY_POINTS` has one row per exported C function forwarded to Python (every ``DECLDIR``
prototype of ``capi/include`` except ``WaveNumber``, which is plain C).  :mod:`pymoorfem.abi.capi`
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


def scalar(kind: Kind, backend: str, convert: Callable, node: bool = False) -> EntryPoint:
    return EntryPoint(kind, backend, Shape.SCALAR, convert, node=node)


def vector(kind: Kind, backend: str, n: int, node: bool = False) -> EntryPoint:
    return EntryPoint(kind, backend, Shape.VECTOR, size=n, node=node)


def matrix(kind: Kind, backend: str, k: int, node: bool = False) -> EntryPoint:
    return EntryPoint(kind, backend, Shape.MATRIX, size=k * k, node=node)


def setter(kind: Kind, backend: str, convert: Callable) -> EntryPoint:
    return EntryPoint(kind, backend, Shape.SETTER, convert)


def text(kind: Kind, backend: str) -> EntryPoint:
    return EntryPoint(kind, backend, Shape.TEXT)


def count(child: Kind) -> EntryPoint:
    return EntryPoint(Kind.SYSTEM, COUNTER[child], Shape.COUNT, child=child)


def child(kind: Kind) -> EntryPoint:
    return EntryPoint(Kind.SYSTEM, GETTER[kind], Shape.CHILD, child=kind)


def segments(kind: Kind) -> EntryPoint:
    return EntryPoint(kind, SEGMENTS[kind], Shape.SEGMENTS)


def custom(kind: Kind | None, backend: str | None, method: str) -> EntryPoint:
    return EntryPoint(kind, backend, Shape.CUSTOM, method=method)


SYSTEM, LINE, POINT, BODY, ROD, WAVES, SEAFLOOR = (Kind.SYSTEM, Kind.LINE, Kind.POINT, Kind.BODY, Kind.ROD,
                                                   Kind.WAVES, Kind.SEAFLOOR)

#: Every forwarded C function: its handle kind, backend function and argument shape.
ENTRY_POINTS: dict[str, EntryPoint] = {
    # ---------------------------------------------------------------- MoorDyn2.h: the system
    "MoorDyn_Create": custom(None, "Create", "create"),
    "MoorDyn_NCoupledDOF": custom(SYSTEM, "NCoupledDOF", "ncoupled_dof"),
    "MoorDyn_SetVerbosity": setter(SYSTEM, "SetVerbosity", int),
    "MoorDyn_SetLogFile": text(SYSTEM, "SetLogFile"),
    "MoorDyn_SetLogLevel": setter(SYSTEM, "SetLogLevel", int),
    "MoorDyn_Log": custom(SYSTEM, "Log", "log_message"),
    "MoorDyn_Init": custom(SYSTEM, "Init", "init"),
    "MoorDyn_Init_NoIC": custom(SYSTEM, "Init_NoIC", "init_no_ic"),
    "MoorDyn_Step": custom(SYSTEM, "Step", "step"),
    "MoorDyn_Close": custom(SYSTEM, "Close", "close"),
    "MoorDyn_GetWaves": child(WAVES),
    "MoorDyn_GetSeafloor": child(SEAFLOOR),
    "MoorDyn_ExternalWaveKinInit": scalar(SYSTEM, "ExternalWaveKinInit", int),
    "MoorDyn_ExternalWaveKinGetN": scalar(SYSTEM, "ExternalWaveKinGetN", int),
    "MoorDyn_ExternalWaveKinGetCoordinates": custom(SYSTEM, "ExternalWaveKinGetCoordinates",
                                                    "external_wavekin_coordinates"),
    "MoorDyn_ExternalWaveKinSet": custom(SYSTEM, "ExternalWaveKinSet", "external_wavekin_set"),
    "MoorDyn_GetNumberBodies": count(BODY),
    "MoorDyn_GetBody": child(BODY),
    "MoorDyn_GetNumberRods": count(ROD),
    "MoorDyn_GetRod": child(ROD),
    "MoorDyn_GetNumberPoints": count(POINT),
    "MoorDyn_GetPoint": child(POINT),
    "MoorDyn_GetNumberLines": count(LINE),
    "MoorDyn_GetLine": child(LINE),
    "MoorDyn_GetFASTtens": custom(SYSTEM, "GetFASTtens", "get_fast_tens"),
    "MoorDyn_BreakLine": custom(SYSTEM, "BreakLine", "break_line"),
    "MoorDyn_GetDt": scalar(SYSTEM, "GetDt", float),
    "MoorDyn_SetDt": setter(SYSTEM, "SetDt", float),
    "MoorDyn_GetCFL": scalar(SYSTEM, "GetCFL", float),
    "MoorDyn_SetCFL": setter(SYSTEM, "SetCFL", float),
    "MoorDyn_GetTimeScheme": custom(SYSTEM, "GetTimeScheme", "get_time_scheme"),
    "MoorDyn_SetTimeScheme": text(SYSTEM, "SetTimeScheme"),
    "MoorDyn_SaveState": text(SYSTEM, "SaveState"),
    "MoorDyn_LoadState": text(SYSTEM, "LoadState"),
    "MoorDyn_Serialize": custom(SYSTEM, "Serialize", "serialize"),
    "MoorDyn_Deserialize": custom(SYSTEM, "Deserialize", "deserialize"),
    "MoorDyn_Save": text(SYSTEM, "Save"),
    "MoorDyn_Load": text(SYSTEM, "Load"),
    "MoorDyn_SaveVTK": text(SYSTEM, "SaveVTK"),
    # ---------------------------------------------------------------- Line.h
    "MoorDyn_GetLineID": scalar(LINE, "GetLineID", int),
    "MoorDyn_GetLineN": segments(LINE),
    "MoorDyn_GetLineNumberNodes": scalar(LINE, "GetLineNumberNodes", int),
    "MoorDyn_GetLineUnstretchedLength": scalar(LINE, "GetLineUnstretchedLength", float),
    "MoorDyn_SetLineUnstretchedLength": setter(LINE, "SetLineUnstretchedLength", float),
    "MoorDyn_SetLineUnstretchedLengthVel": setter(LINE, "SetLineUnstretchedLengthVel", float),
    "MoorDyn_IsLineConstantEA": scalar(LINE, "IsLineConstantEA", _flag),
    "MoorDyn_GetLineConstantEA": scalar(LINE, "GetLineConstantEA", float),
    "MoorDyn_SetLineConstantEA": setter(LINE, "SetLineConstantEA", float),
    "MoorDyn_IsLinePressBend": scalar(LINE, "IsLinePressBend", _flag),
    "MoorDyn_SetLinePressBend": setter(LINE, "SetLinePressBend", bool),
    "MoorDyn_SetLinePressInt": custom(LINE, "SetLinePressInt", "set_line_press_int"),
    "MoorDyn_GetLineNodePos": vector(LINE, "GetLineNodePos", 3, node=True),
    "MoorDyn_GetLineNodeVel": vector(LINE, "GetLineNodeVel", 3, node=True),
    "MoorDyn_GetLineNodeForce": vector(LINE, "GetLineNodeForce", 3, node=True),
    "MoorDyn_GetLineNodeTen": vector(LINE, "GetLineNodeTen", 3, node=True),
    "MoorDyn_GetLineNodeBendStiff": vector(LINE, "GetLineNodeBendStiff", 3, node=True),
    "MoorDyn_GetLineNodeWeight": vector(LINE, "GetLineNodeWeight", 3, node=True),
    "MoorDyn_GetLineNodeDrag": vector(LINE, "GetLineNodeDrag", 3, node=True),
    "MoorDyn_GetLineNodeFroudeKrilov": vector(LINE, "GetLineNodeFroudeKrilov", 3, node=True),
    "MoorDyn_GetLineNodeSeabedForce": vector(LINE, "GetLineNodeSeabedForce", 3, node=True),
    "MoorDyn_GetLineNodeCurv": scalar(LINE, "GetLineNodeCurv", float, node=True),
    "MoorDyn_GetLineNodeM": matrix(LINE, "GetLineNodeM", 3, node=True),
    "MoorDyn_GetLineFairTen": scalar(LINE, "GetLineFairTen", float),
    "MoorDyn_GetLineMaxTen": scalar(LINE, "GetLineMaxTen", float),
    "MoorDyn_SaveLineVTK": text(LINE, "SaveLineVTK"),
    # ---------------------------------------------------------------- Point.h
    "MoorDyn_GetPointID": scalar(POINT, "GetPointID", int),
    "MoorDyn_GetPointType": scalar(POINT, "GetPointType", int),
    "MoorDyn_GetPointPos": vector(POINT, "GetPointPos", 3),
    "MoorDyn_GetPointVel": vector(POINT, "GetPointVel", 3),
    "MoorDyn_GetPointForce": vector(POINT, "GetPointForce", 3),
    "MoorDyn_GetPointM": matrix(POINT, "GetPointM", 3),
    "MoorDyn_GetPointNAttached": scalar(POINT, "GetPointNAttached", int),
    "MoorDyn_GetPointAttached": custom(POINT, "GetPointAttached", "point_attached"),
    "MoorDyn_SavePointVTK": text(POINT, "SavePointVTK"),
    # ---------------------------------------------------------------- Body.h
    "MoorDyn_GetBodyID": scalar(BODY, "GetBodyID", int),
    "MoorDyn_GetBodyType": scalar(BODY, "GetBodyType", int),
    "MoorDyn_GetBodyState": custom(BODY, "GetBodyState", "body_state"),
    "MoorDyn_GetBodyPos": vector(BODY, "GetBodyPos", 3),
    "MoorDyn_GetBodyAngle": vector(BODY, "GetBodyAngle", 3),
    "MoorDyn_GetBodyVel": vector(BODY, "GetBodyVel", 3),
    "MoorDyn_GetBodyAngVel": vector(BODY, "GetBodyAngVel", 3),
    "MoorDyn_GetBodyForce": vector(BODY, "GetBodyForce", 6),
    "MoorDyn_GetBodyM": matrix(BODY, "GetBodyM", 6),
    "MoorDyn_SaveBodyVTK": text(BODY, "SaveBodyVTK"),
    # ---------------------------------------------------------------- Rod.h
    "MoorDyn_GetRodID": scalar(ROD, "GetRodID", int),
    "MoorDyn_GetRodType": scalar(ROD, "GetRodType", int),
    "MoorDyn_GetRodForce": vector(ROD, "GetRodForce", 6),
    "MoorDyn_GetRodM": matrix(ROD, "GetRodM", 6),
    "MoorDyn_GetRodN": segments(ROD),
    "MoorDyn_GetRodNumberNodes": scalar(ROD, "GetRodNumberNodes", int),
    "MoorDyn_GetRodNodePos": vector(ROD, "GetRodNodePos", 3, node=True),
    "MoorDyn_GetRodNodeVel": vector(ROD, "GetRodNodeVel", 3, node=True),
    "MoorDyn_SaveRodVTK": text(ROD, "SaveRodVTK"),
    # ---------------------------------------------------------------- Waves.h, Seafloor.h
    "MoorDyn_GetWavesKin": custom(WAVES, "GetWavesKin", "waves_kin"),
    "MoorDyn_GetDepthAt": custom(SEAFLOOR, "GetDepthAt", "depth_at"),
    "MoorDyn_GetAverageDepth": scalar(SEAFLOOR, "GetAverageDepth", float),
    "MoorDyn_GetMinDepth": scalar(SEAFLOOR, "GetMinDepth", float),
    # ---------------------------------------------------------------- MoorDyn.h: legacy v1 (capi_legacy)
    "MoorDynInit": custom(None, "Init", "legacy.init"),
    "MoorDynStep": custom(None, "Step", "legacy.step"),
    "MoorDynClose": custom(None, "Close", "legacy.close"),
    "externalWaveKinInit": custom(None, "ExternalWaveKinInit", "legacy.external_wavekin_init"),
    "getWaveKinCoordinates": custom(None, "ExternalWaveKinGetCoordinates", "legacy.wavekin_coordinates"),
    "setWaveKin": custom(None, "ExternalWaveKinSet", "legacy.set_wavekin"),
    "GetFairTen": custom(None, "GetLineFairTen", "legacy.fair_tension"),
    "GetFASTtens": custom(None, "GetFASTtens", "legacy.fast_tensions"),
    "GetPointPos": custom(None, "GetPointPos", "legacy.point_pos"),
    "GetPointForce": custom(None, "GetPointForce", "legacy.point_force"),
    "GetNodePos": custom(None, "GetLineNodePos", "legacy.node_pos"),
    "AllOutput": custom(None, None, "legacy.all_output"),
    "SetDisableConsole": custom(None, None, "legacy.set_disable_console"),
}


# ====================================================================== generated implementations
def _getter(b, entry: EntryPoint):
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


def _setter(b, entry: EntryPoint):
    """SETTER rows: ``(handle, value)`` → ``backend(object, convert(value))``, a status."""
    name, kind, convert, target, fn = entry.backend, entry.kind, entry.convert, b.target, b.fn

    def impl(h, value):
        return status(fn(name)(target(h, kind), convert(value)))
    return impl


def _text(b, entry: EntryPoint):
    """TEXT rows: ``(handle, const char*)`` → ``backend(object, str)``, a status."""
    name, kind, target, fn, string = entry.backend, entry.kind, b.target, b.fn, b.string

    def impl(h, text):
        obj = target(h, kind)
        return status(fn(name)(obj, string(text)))
    return impl


def _count(b, entry: EntryPoint):
    """COUNT rows: ``(system, unsigned int* n)``: the number of objects of ``entry.child``."""
    reg, child, need = b.registry, entry.child, b.need

    def impl(h, n):
        e = reg.system(h)
        need(n)
        n[0] = reg.count(e, child)
        return SUCCESS
    return impl


def _child(b, entry: EntryPoint):
    """CHILD rows: ``(system[, unsigned int i])`` → the handle of object i (1-based) of ``entry.child``."""
    reg, child = b.registry, entry.child
    if entry.numbered:
        def impl(h, i):
            return reg.child(reg.system(h), child, i).cdata
    else:
        def impl(h):
            return reg.child(reg.system(h), child).cdata
    return impl


def _segments(b, entry: EntryPoint):
    """SEGMENTS rows: ``(handle, unsigned int* n)``: N, the node range being 0..N (cached)."""
    reg, kind, need = b.registry, entry.kind, b.need

    def impl(h, n):
        o = reg.object(h, kind)
        need(n)
        n[0] = reg.segments(o)
        return SUCCESS
    return impl


_GENERATORS = {Shape.SCALAR: _getter, Shape.VECTOR: _getter, Shape.MATRIX: _getter, Shape.SETTER: _setter,
               Shape.TEXT: _text, Shape.COUNT: _count, Shape.CHILD: _child, Shape.SEGMENTS: _segments}




def generate(b, entry: EntryPoint) -> Callable:
    """The implementation of a non-CUSTOM row over binding ``b`` (a :class:`pymoorfem.abi.capi.Binding`:
    its ``registry``, ``fn``, ``target``, ``need``, ``put``, ``string``)."""
    return _GENERATORS[entry.shape](b, entry)
