"""The bending terms of a system's lines as MoorDyn exposes them: curvature and moments at its nodes, the
fluid a line conveys (``SetLinePressInt``, ``SetLinePressBend``) and cantilevered ends.

The physics is the compiled weak form (``pymoorfem/kernels/bending.h``) and
:mod:`pymoorfem.physics.bending`; these functions map MoorDyn's nodes 0…N (every k-th element vertex) onto
the lines of a :class:`~pymoorfem.system.system.System` and keep what a host set on its
:class:`~pymoorfem.system.build.SystemLine` so that a rebuilt problem gets it back.

Cantilevered ends: MoorDyn clamps a line end only where it is attached to a rod (its tangent follows the
rod's axis, ``Line::setEndOrientation``); points, including those fixed to bodies, pin it. Without rods
every end here is pinned; :func:`set_line_end_tangent` is the entry the rods' border sets each step.
"""
from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from ..physics.bending import VertexBending, vertex_bending

__all__ = ["line_vertex_bending", "set_line_pressure", "conveyed_pressures", "set_line_end_tangent",
           "line_end_moments"]


def line_vertex_bending(system, i: int) -> VertexBending:
    """Curvature [1/m] and bending moment [N·m] of line index i at MoorDyn's nodes 0…N."""
    bending = vertex_bending(system.problem.stack, i, system.dofmap.line_nodes(system.state.q, i))
    return VertexBending(*(f[::system.elements_per_segment].copy() for f in bending))


def set_line_pressure(system, i: int, pressure=None, bending: bool | None = None) -> None:
    """The pressure of the fluid line index i conveys at MoorDyn's nodes 0…N [Pa] (SetLinePressInt) and
    whether its bending load acts (SetLinePressBend); between nodes it is linear along the vertices."""
    sl = system.lines[i]
    if pressure is not None:
        p = np.asarray(pressure, dtype=float).ravel()
        if p.size != sl.n_segments + 1 or not np.all(np.isfinite(p)):
            raise ParameterError("pressure", pressure, f"{sl.n_segments + 1} finite pressures [Pa]")
        sl.internal_pressure = p.copy()
    if bending is not None:
        sl.pressure_bending = bool(bending)
    _conveyed_pressure(system, system.problem.stack, i)


def conveyed_pressures(system, stack) -> None:
    """Put the pressures and switches the host set on the system's lines into a new ``stack``."""
    for i, sl in enumerate(system.lines):
        if sl.pressure_bending or sl.internal_pressure is not None:
            _conveyed_pressure(system, stack, i)


def _conveyed_pressure(system, stack, i: int) -> None:
    sl = system.lines[i]
    k = system.elements_per_segment
    p = np.zeros(sl.n_segments + 1) if sl.internal_pressure is None else sl.internal_pressure
    vertices = np.interp(np.arange(sl.n_segments * k + 1) / k, np.arange(sl.n_segments + 1), p)
    stack.set_internal_pressure(i, vertices, sl.pressure_bending)


def set_line_end_tangent(system, i: int, end: int, tangent) -> None:
    """Cantilever end ``end`` (0: A, 1: B) of line index i along the unit ``tangent`` (pointing from A to B),
    or pin it (None). Taken by the next step; a line without bending stiffness ignores it."""
    system.problem.stack.set_end_tangent(i, end, tangent)


def line_end_moments(system, i: int) -> tuple[np.ndarray, np.ndarray]:
    """The moments [N·m] line index i applies on the objects at its ends A and B: EI t × κ at a cantilevered
    end, zero at a pinned one."""
    moment = line_vertex_bending(system, i).moment
    return moment[0].copy(), -moment[-1]
