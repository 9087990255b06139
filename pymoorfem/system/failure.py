"""Line failure at run time: MoorDyn_BreakLine.

Breaking line L at point P detaches the end of L that P holds and gives it a new Free point of its own,
with no mass, volume or drag, where the end is: from then on that end carries no force, and P no longer
feels L. As in MoorDyn, the new point is appended to the points (its id is the number of points), so the
handles of the other objects keep their meaning.

The system is rebuilt from its model with the new attachment (:func:`break_line` returns the new
:class:`~pymoorfem.system.system.System`), and the dynamic state carries over: the time, the coupled
kinematics, the lines' run-time properties and every unknown (lines, free points, internal variables), the
new point at its line end's position, velocity and acceleration.
"""
from __future__ import annotations

import dataclasses
import logging

import numpy as np

from ..errors import ParameterError
from ..io.model import Attachment, AttachmentKind, PointKind
from ..solvers.generalised_alpha import State

__all__ = ["break_line"]

log = logging.getLogger(__name__)


def _broken_model(model, point_index: int, line_index: int, end_position):
    """The model with line ``line_index``'s end at point ``point_index`` on a new massless Free point."""
    point, line = model.points[point_index], model.lines[line_index]
    held = [end for end in ("end_a", "end_b")
            if getattr(line, end).kind is AttachmentKind.POINT and getattr(line, end).id == point.id]
    if not held:
        raise ParameterError("BreakLine", (point.id, line.id), f"a line attached to point {point.id}; line "
                             f"{line.id} is attached to {line.end_a} and {line.end_b}")
    end = held[0]
    new_id = len(model.points) + 1
    new_point = dataclasses.replace(point, id=new_id, kind=PointKind.FREE, body_id=None, turbine_id=None,
                                    position=tuple(float(c) for c in end_position), mass=0.0, volume=0.0,
                                    force=(0.0, 0.0, 0.0), cda=0.0, ca=0.0, attachment_text="Free")
    new_line = dataclasses.replace(line, **{end: Attachment(AttachmentKind.POINT, new_id, None, f"{new_id}")})
    lines = tuple(new_line if i == line_index else ln for i, ln in enumerate(model.lines))
    return dataclasses.replace(model, points=tuple(model.points) + (new_point,), lines=lines), end


def _carry_state(old, new, line_index: int, end: str) -> State:
    """The state of ``old`` in the unknowns of ``new``."""
    s = old.state
    arrays = [np.zeros(new.n_unknowns) for _ in range(3)]
    for i in range(len(old.lines)):
        src, dst = old.dofmap.line_slice(i), new.dofmap.line_slice(i)
        for a, b in zip(arrays, (s.q, s.v, s.a)):
            a[dst] = b[src]
    for pi in old.dofmap.free_points:
        src, dst = old.dofmap.point_slice(int(pi)), new.dofmap.point_slice(int(pi))
        for a, b in zip(arrays, (s.q, s.v, s.a)):
            a[dst] = b[src]
    block = new.dofmap.line_slice(line_index)
    node = slice(block.start, block.start + 3) if end == "end_a" else slice(block.stop - 3, block.stop)
    dst = new.dofmap.point_slice(len(new.points) - 1)
    for a in arrays:
        a[dst] = a[node]
    internal = None if s.internal is None else s.internal.copy()
    return State(s.t, *arrays, internal)


def break_line(system, point_index: int, line_index: int):
    """The system after line ``line_index`` (0-based) breaks at point ``point_index`` (0-based), carrying
    the state of ``system``. Raises ParameterError when the line is not attached to that point."""
    from .system import System   # the system module imports this one's callers
    if not system.initialized:
        raise ParameterError("BreakLine", "not initialised", "Init to be called before a line breaks")
    sl = system.dofmap.line_slice(line_index)
    point_id = system.model.points[point_index].id
    end_id = system.model.lines[line_index].end_a
    at_a = end_id.kind is AttachmentKind.POINT and end_id.id == point_id
    position = system.state.q[sl.start:sl.start + 3] if at_a else system.state.q[sl.stop - 3:sl.stop]
    model, end = _broken_model(system.model, point_index, line_index, position)
    new = System.from_model(model)
    new.rho_inf = system.rho_inf
    new.integrator = system.integrator
    new.internal_dt = system.internal_dt
    new.time_scheme = system.time_scheme
    new.time, new._t_start = system.time, system._t_start
    new._x_start, new._xd, new._acc, new._xd_prev = (np.array(a, copy=True) for a in (
        system._x_start, system._xd, system._acc, system._xd_prev))
    new.line_properties.restore(system.line_properties.values())
    new._lines_changed(refresh=False)
    new.state = _carry_state(system, new, line_index, end)
    new.initialized = True
    new._update_objects(new.time)
    new._hold(new.state, new.time)
    new.problem.use_internal(new.state)
    new.problem.forget()
    new._refresh_forces()
    log.info("line %d broke at point %d; its end is the new free point %d", model.lines[line_index].id, point_id,
             len(model.points))
    return new
