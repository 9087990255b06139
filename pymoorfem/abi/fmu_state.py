"""FMU states: a snapshot of one instance and its fixed binary layout (no pickle, no JSON).

``GetFMUstate`` takes a :class:`Snapshot`: the backend's ``Serialize(s)`` plus the FMU's own values
(mode, time, start and stop time, every variable).  A serialized state (:func:`encode`) is, all
little-endian::

    b"PMFFMUS1"                      magic
    u32 n, n bytes                   the FMU's token (a state of another FMU is refused)
    u8 mode, f64 time, f64 start, f64 stop, bool has_stop, u32 number of values
    one value per slot               (Layout: one per scalar variable, one per element of an FMI 3
                                     array): Real f64, Integer i64, String u32 n + n bytes
    i64 n, n bytes                   the backend's blob (n = -1: no system existed)
"""
from __future__ import annotations

import struct
from dataclasses import dataclass

from pymoorfem.abi.fmu_variables import Layout

__all__ = ["STATE_MAGIC", "Snapshot", "encode", "decode"]

STATE_MAGIC = b"PMFFMUS1"
_HEAD = "<Bddd?I"


@dataclass
class Snapshot:
    """The state of one FMU instance."""

    mode: int                       # the instance's mode (pymoorfem.abi.fmu.Mode)
    time: float                     # [s]
    start_time: float               # [s]
    stop_time: float | None         # [s]
    values: list                    # every variable's value, by slot (Layout)
    blob: bytes | None              # backend Serialize(), None when no system existed
    encoded: bytes | None = None    # cache of the serialized form


def encode(layout: Layout, snap: Snapshot) -> bytes:
    """The serialized form of ``snap`` (computed once, then cached on it)."""
    if snap.encoded is None:
        tok = layout.token.encode()
        parts = [STATE_MAGIC, struct.pack("<I", len(tok)), tok,
                 struct.pack(_HEAD, int(snap.mode), snap.time, snap.start_time,
                             0.0 if snap.stop_time is None else snap.stop_time,
                             snap.stop_time is not None, len(snap.values))]
        for t, value in zip(layout.slot_type, snap.values):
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


def _values(layout: Layout, data: bytes, pos: int) -> tuple[list, int]:
    values = []
    for ty in layout.slot_type:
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
    return values, pos


def decode(layout: Layout, data: bytes) -> Snapshot:
    """The snapshot serialized in ``data``; ValueError if it is not one of this FMU's states."""
    try:
        if data[:8] != STATE_MAGIC:
            raise ValueError("not a serialized pymoorfem FMU state (bad magic)")
        (ntok,) = struct.unpack_from("<I", data, 8)
        pos = 12
        tok = data[pos:pos + ntok].decode()
        pos += ntok
        if tok != layout.token:
            raise ValueError(f"the serialized state belongs to another FMU (token {tok}, this FMU is "
                             f"{layout.token})")
        mode, t, t0, t1, has_stop, nval = struct.unpack_from(_HEAD, data, pos)
        pos += struct.calcsize(_HEAD)
        if nval != layout.nslots:
            raise ValueError(f"the serialized state holds {nval} values, expected {layout.nslots}")
        values, pos = _values(layout, data, pos)
        (nblob,) = struct.unpack_from("<q", data, pos)
        pos += 8
        blob = None
        if nblob >= 0:
            blob = bytes(data[pos:pos + nblob])
            if len(blob) != nblob:
                raise ValueError("truncated serialized state")
            pos += nblob
        if pos != len(data):
            raise ValueError(f"serialized state has {len(data) - pos} trailing bytes")
    except struct.error as exc:
        raise ValueError(f"truncated or corrupt serialized state: {exc}") from None
    return Snapshot(mode, t, t0, t1 if has_stop else None, values, blob, encoded=bytes(data))
