"""The opaque handles of MoorDyn's C ABI, as integer ids (never pointers to Python objects).

A system handle is ``id << 32``; an object handle is ``id << 32 | kind << 24 | index`` (kind 1 line,
2 point, 3 body, 4 rod, 5 waves, 6 seafloor; index 1-based).  Ids are never reused, so a handle of
a closed system, a handle of the wrong kind, NULL or a foreign pointer are all recognised and give
``MOORDYN_INVALID_VALUE``; the same (system, kind, index) always yields the same handle value.
:class:`Registry` maps the values to the backend's objects (``moordyn-reference.md`` §1.2).
"""
from __future__ import annotations

import enum
import itertools
import threading

from pymoorfem.abi.embedding import Backend, EdgeError
from pymoorfem.errors import MoorDynCode

__all__ = ["Kind", "encode_handle", "decode_handle", "invalid", "SystemRecord", "ObjectRecord", "Registry"]


class Kind(enum.IntEnum):
    """What a handle refers to (bits 24..31 of the handle value)."""

    SYSTEM = 0
    LINE = 1
    POINT = 2
    BODY = 3
    ROD = 4
    WAVES = 5
    SEAFLOOR = 6


#: The C typedef of each kind's handle (``MoorDyn2.h`` and the per-object headers).
C_TYPE = {Kind.SYSTEM: "MoorDyn", Kind.LINE: "MoorDynLine", Kind.POINT: "MoorDynPoint",
          Kind.BODY: "MoorDynBody", Kind.ROD: "MoorDynRod", Kind.WAVES: "MoorDynWaves",
          Kind.SEAFLOOR: "MoorDynSeafloor"}
NOUN = {k: k.name.lower() for k in Kind}
#: Backend functions counting and fetching the numbered objects (1-based index).
COUNTER = {Kind.LINE: "GetNumberLines", Kind.POINT: "GetNumberPoints", Kind.BODY: "GetNumberBodies",
           Kind.ROD: "GetNumberRods"}
GETTER = {Kind.LINE: "GetLine", Kind.POINT: "GetPoint", Kind.BODY: "GetBody", Kind.ROD: "GetRod",
          Kind.WAVES: "GetWaves", Kind.SEAFLOOR: "GetSeafloor"}
#: Backend functions giving the number of segments N of objects with nodes 0..N.
SEGMENTS = {Kind.LINE: "GetLineN", Kind.ROD: "GetRodN"}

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


def invalid(message: str) -> EdgeError:
    """The error of a bad handle, index, pointer or argument (``MOORDYN_INVALID_VALUE``)."""
    return EdgeError(MoorDynCode.INVALID_VALUE, message)


class SystemRecord:
    """One live system: the backend's object, its coupled-DOF count and the C-side state."""

    __slots__ = ("id", "value", "cdata", "s", "ndof", "lock", "clock", "counts", "objects", "closed")

    def __init__(self, sid: int, value: int, cdata, s, ndof: int):
        self.id = sid
        self.value = value
        self.cdata = cdata
        self.s = s                     # the backend's system
        self.ndof = ndof
        self.lock = threading.Lock()   # serialises Init, Step and Close of this system
        self.clock = 0.0               # own clock [s] when the backend has no GetTime
        self.counts: dict[Kind, int] = {}
        self.objects: list[int] = []   # handle values of its registered objects
        self.closed = False


class ObjectRecord:
    """One object of a system (line, point, body, rod, waves, seafloor)."""

    __slots__ = ("system", "kind", "index", "obj", "cdata", "segments")

    def __init__(self, system: SystemRecord, kind: Kind, index: int, obj, cdata):
        self.system = system
        self.kind = kind
        self.index = index
        self.obj = obj                 # the backend's object
        self.cdata = cdata
        self.segments: int | None = None


class Registry:
    """Handle values of one library ↔ the backend's systems and objects."""

    def __init__(self, ffi, backend: Backend):
        self.ffi = ffi
        self.backend = backend
        self.systems: dict[int, SystemRecord] = {}
        self.objects: dict[int, ObjectRecord] = {}
        self._ids = itertools.count(1)

    def value(self, h) -> int:
        return int(self.ffi.cast("uintptr_t", h))

    def add_system(self, s, ndof: int) -> SystemRecord:
        sid = next(self._ids)
        value = encode_handle(sid, Kind.SYSTEM)
        e = SystemRecord(sid, value, self.ffi.cast(C_TYPE[Kind.SYSTEM], value), s, ndof)
        self.systems[value] = e
        return e

    def remove_system(self, e: SystemRecord) -> None:
        """Forget ``e`` and its objects: their handles become invalid."""
        e.closed = True
        self.systems.pop(e.value, None)
        for v in e.objects:
            self.objects.pop(v, None)
        e.objects.clear()

    def system(self, h) -> SystemRecord:
        v = int(self.ffi.cast("uintptr_t", h))
        e = self.systems.get(v)
        if e is None:
            if v == 0:
                raise invalid("Null system received")
            raise invalid(f"unknown or closed system handle {v:#x}")
        return e

    def object(self, h, kind: Kind) -> ObjectRecord:
        v = int(self.ffi.cast("uintptr_t", h))
        o = self.objects.get(v)
        if o is None or o.kind != kind:
            if v == 0:
                raise invalid(f"Null {NOUN[kind]} received")
            if o is not None:
                raise invalid(f"handle {v:#x} is a {NOUN[o.kind]}, not a {NOUN[kind]}")
            raise invalid(f"unknown {NOUN[kind]} handle {v:#x} (closed system?)")
        return o

    def owner(self, h) -> SystemRecord | None:
        """The live system a handle value belongs to, if any (for reporting errors through it)."""
        v = int(self.ffi.cast("uintptr_t", h))
        e = self.systems.get(v)
        if e is None and v in self.objects:
            e = self.objects[v].system
        return e

    def count(self, e: SystemRecord, kind: Kind) -> int:
        n = e.counts.get(kind)
        if n is None:
            n = e.counts[kind] = int(self.backend.fn(COUNTER[kind])(e.s))
        return n

    def child(self, e: SystemRecord, kind: Kind, index: int = 1) -> ObjectRecord:
        """The object ``index`` (1-based) of ``kind`` in system ``e``, registered on first use."""
        if kind in COUNTER:
            n = self.count(e, kind)
            if not 1 <= index <= n:
                raise invalid(f"There is not such {NOUN[kind]} {index} (1..{n})")
        value = encode_handle(e.id, kind, index)
        o = self.objects.get(value)
        if o is not None:
            return o
        if kind in COUNTER:
            obj = self.backend.fn(GETTER[kind])(e.s, index)
        else:
            obj = self.backend.fn(GETTER[kind])(e.s)
        if obj is None:
            raise invalid(f"the system has no {NOUN[kind]} {index}")
        o = ObjectRecord(e, kind, index, obj, self.ffi.cast(C_TYPE[kind], value))
        self.objects[value] = o
        e.objects.append(value)
        return o

    def segments(self, o: ObjectRecord) -> int:
        """The number of segments N of a line or rod (nodes 0..N), cached."""
        if o.segments is None:
            o.segments = int(self.backend.fn(SEGMENTS[o.kind])(o.obj))
        return o.segments

    def check_node(self, o: ObjectRecord, i: int) -> None:
        n = self.segments(o)
        if not 0 <= i <= n:
            raise invalid(f"Asking node {i} of {NOUN[o.kind]} {o.index}, which only has {n + 1} nodes")
