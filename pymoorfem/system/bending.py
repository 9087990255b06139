"""The bending terms of a system's lines as MoorDyn exposes them: curvature and moments at its nodes, the
fluid a line conveys (``SetLinePressInt``, ``SetLinePressBend``) and cantilevered ends.

The physics is the compiled weak form (``pymoorfem/kernels/bending.h``) and
:mod:`pymoorfem.physics.bending`; these functions map MoorDyn's nodes 0…N (every k-th element vertex) onto
the lines of a :class:`~pymoorfem.system.system.System` and keep what a host set on its
:class:`~pymoorfem.system.build.SystemLine` so that a rebuilt problem gets it back.

Cantilevered ends: MoorDyn clamps a line end only where it is attached to a rod (its tangent follows the
rod's axis, ``Line::setEndOrientation``); points, including those fixed to bodies, pin it. The line leaves
the rod outwards along its axis: at end B of the rod along +q (q: the rod's unit axis A → B), at end A along
−q; the line's own tangent (A → B of the line) is that direction at its end A and the opposite at its end B.
:func:`cantilevered_ends` finds them once; :func:`clamp_on_rods` sets their tangents from the rods' frames
whenever the prescribed rods move (Fixed and Coupled rods, rods on prescribed bodies). A line with EI on a
free or pinned rod is refused (:mod:`pymoorfem.system.support`): its tangent would follow an unknown rotation.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..errors import ParameterError
from ..physics.bending import VertexBending, clamp_moment, vertex_bending

__all__ = ["line_vertex_bending", "set_line_pressure", "conveyed_pressures", "set_line_end_tangent",
           "line_end_moments", "CantileveredEnd", "cantilevered_ends", "clamp_on_rods", "rod_end_moments"]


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
    system.lines[i].cable.stack.set_end_tangent(0, end, tangent)


def line_end_moments(system, i: int) -> tuple[np.ndarray, np.ndarray]:
    """The moments [N·m] line index i applies on the objects at its ends A and B: the one conjugate to the
    clamp at a cantilevered end (:func:`pymoorfem.physics.bending.clamp_moment`), zero at a pinned one."""
    x = system.dofmap.line_nodes(system.state.q, i)
    return tuple(clamp_moment(system.problem.stack, i, x, end) for end in (0, 1))


class CantileveredEnd(NamedTuple):
    """End ``end`` (0: A, 1: B) of line index ``line`` clamped on end ``rod_end`` (0: A, 1: B) of rod index
    ``rod``; ``sign`` turns the rod's axis into the line's tangent there (±1)."""

    line: int
    end: int
    rod: int
    rod_end: int
    sign: float


def cantilevered_ends(system) -> list[CantileveredEnd]:
    """The ends of lines with bending stiffness that sit on rod ends (MoorDyn cantilevers them)."""
    out = []
    for i, sl in enumerate(system.lines):
        if sl.cable.section.ei <= 0.0:
            continue
        for end, p in enumerate((sl.point_a, sl.point_b)):
            point = system.points[p]
            if point.rod is None:
                continue
            rod_end = 0 if not np.any(point.offset) else 1
            outward = 1.0 if rod_end == 1 else -1.0
            out.append(CantileveredEnd(i, end, point.rod, rod_end, outward if end == 0 else -outward))
    return out


def clamp_on_rods(system, ends) -> None:
    """Set the tangents of the cantilevered ``ends`` from their rods' current frames, in the system's stack
    and in the line's own (whose energy is the static Newton's merit)."""
    for c in ends:
        rod = system.rods[c.rod]
        tangent = c.sign * (rod.frame @ rod.axis)
        system.problem.stack.set_end_tangent(c.line, c.end, tangent)
        system.lines[c.line].cable.stack.set_end_tangent(0, c.end, tangent)


def rod_end_moments(system, ends) -> np.ndarray:
    """The moments [N·m] the cantilevered lines apply on each rod, summed per rod, (n_rods, 3): the ones
    conjugate to their clamps (:func:`pymoorfem.physics.bending.clamp_moment`)."""
    out = np.zeros((len(system.rods), 3))
    for c in ends:
        out[c.rod] += line_end_moments(system, c.line)[c.end]
    return out
