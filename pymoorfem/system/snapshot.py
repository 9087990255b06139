"""A system's whole dynamic state as bytes, and back (MoorDyn's ``Serialize``/``Deserialize``,
``SaveState``/``LoadState``, the FMU's state).

Layout (little-endian): ``PMFSTATE``, the numbers of unknowns n and of coupled DOFs m (two uint64), then
float64 arrays: (t, t₀ of the coupling step), q, v, a (n each), the coupled x₀, ẋ, ẍ and the previous ẋ
(m each), (L, L̇, EA) of every line (its run-time length, reeling rate and axial stiffness,
:mod:`pymoorfem.system.line_properties`), the orientations of the rotating objects (9 each, row-major), and,
when a line is a viscoelastic rope, the internal variables of the state (the static-branch strain of every
quadrature point). A state restores bit for bit: kept Newton factors are
forgotten on both sides, so that a continuation does not depend on them.
"""
from __future__ import annotations

import io
import struct

import numpy as np

from ..errors import NaNError, ParameterError
from ..solvers.generalised_alpha import State

__all__ = ["serialize", "deserialize"]

MAGIC = b"PMFSTATE"


def serialize(system) -> bytes:
    """The state of ``system`` as bytes."""
    s = system.state
    system.problem.forget()
    arrays = [np.array([system.time, system._t_start]), s.q, s.v, s.a, system._x_start, system._xd, system._acc,
              system._xd_prev, system.line_properties.values()] + ([] if s.frames is None else [s.frames.ravel()])
    if _n_internal(system):
        arrays.append(s.internal)
    buf = io.BytesIO()
    buf.write(MAGIC)
    buf.write(struct.pack("<QQ", system.n_unknowns, system.n_coupled_dof))
    for arr in arrays:
        buf.write(np.ascontiguousarray(arr, dtype="<f8").tobytes())
    return buf.getvalue()


def deserialize(system, data: bytes) -> None:
    """Give ``system`` the state :func:`serialize` wrote (of a system of the same file)."""
    data = bytes(data)
    if len(data) < 24 or data[:8] != MAGIC:
        raise ParameterError("state", data[:8], "bytes written by pymoorfem's Serialize")
    n, m = struct.unpack("<QQ", data[8:24])
    if n != system.n_unknowns or m != system.n_coupled_dof:
        raise ParameterError("state", (n, m), f"a state of this system ({system.n_unknowns}, {system.n_coupled_dof})")
    n_frames = 0 if system.state.frames is None else system.state.frames.size
    n_internal = _n_internal(system)
    sizes = ([2, n, n, n, m, m, m, m, 3 * len(system.lines)] + ([n_frames] if n_frames else [])
             + ([n_internal] if n_internal else []))
    flat = np.frombuffer(data[24:], dtype="<f8")
    if flat.size != sum(sizes):
        raise ParameterError("state", flat.size, f"{sum(sizes)} values")
    if not np.isfinite(flat).all():
        raise NaNError("the state holds NaN or infinite values")
    parts = np.split(flat.copy(), np.cumsum(sizes)[:-1])
    system.time, system._t_start = float(parts[0][0]), float(parts[0][1])
    frames = parts[9].reshape(-1, 9) if n_frames else None
    internal = parts[-1] if n_internal else None
    system.state = State(system.time, parts[1], parts[2], parts[3], frames, internal)
    system.problem.use_internal(system.state)
    system._x_start, system._xd, system._acc, system._xd_prev = parts[4], parts[5], parts[6], parts[7]
    system.line_properties.restore(parts[8])
    system.initialized = True
    system._slow_lengths = None   # the restored state's internal variables are of the restored lengths
    system._lines_changed(refresh=False)
    system.update_objects(system.time)
    system._refresh_forces()


def _n_internal(system) -> int:
    """The number of internal variables of the system's state (0 without a viscoelastic rope)."""
    stack = system.problem.stack
    return stack.viscoelastic.slow_strain.size if stack.has_state else 0
