"""Line failure at run time: MoorDyn_BreakLine and the FAILURE section.

Breaking lines L… at point P detaches the ends of L… that P holds and gives them one new Free point, with
no mass, volume or drag, where P is: from then on P no longer feels them, and a single broken line's end
carries no force (several lines stay joined to each other, as MoorDyn-F does). As in MoorDyn, the new
point is appended to the points (its id is the number of points), so the handles of the other objects
keep their meaning.

A FAILURE row (point, lines, FailTime [s], FailTen [N]) breaks its lines at the end of the first coupling
step at which t ≥ FailTime (when FailTime > 0) or the force of one of its lines on the point reaches
FailTen (when FailTen > 0), whichever comes first (:func:`due_failures`); MoorDyn-F checks at every
internal step dtM, pymoorfem once per coupling step.

The system is rebuilt from its model with the new attachment (:func:`break_line` returns the new
:class:`~pymoorfem.system.system.System`), and the dynamic state carries over: the time, the coupled
kinematics, the lines' run-time properties and every unknown (lines, free points, internal variables), the
new point at its line end's position, velocity and acceleration.
"""
from __future__ import annotations

import dataclasses
import logging

import numpy as np

from ..errors import ParameterError, UnsupportedFeatureError
from ..io.model import Attachment, AttachmentKind, Point, PointKind
from ..solvers.generalised_alpha import State

__all__ = ["break_line", "break_lines", "due_failures", "apply_failures"]

log = logging.getLogger(__name__)


def _same_attachment(end: Attachment, at: Attachment) -> bool:
    return end.kind is at.kind and end.id == at.id and (at.kind is AttachmentKind.POINT or end.rod_end == at.rod_end)


def _held_ends(model, at: Attachment, line_index: int) -> list[str]:
    line = model.lines[line_index]
    held = [end for end in ("end_a", "end_b") if _same_attachment(getattr(line, end), at)]
    if not held:
        raise ParameterError("BreakLine", (str(at), line.id), f"a line attached to {at}; line {line.id} is "
                             f"attached to {line.end_a} and {line.end_b}")
    return held


def _broken_model(model, at: Attachment, line_indices, position, row: int):
    """The model with the ends of lines ``line_indices`` at ``at`` (a point or a rod end) on a new massless
    Free point at ``position``; also the end ("end_a" or "end_b") of each line that moved."""
    new_id = len(model.points) + 1
    new_point = Point(id=new_id, kind=PointKind.FREE, body_id=None, turbine_id=None,
                      position=tuple(float(c) for c in position), mass=0.0, volume=0.0, force=(0.0, 0.0, 0.0),
                      cda=0.0, ca=0.0, attachment_text="Free", line=row)
    lines, ends = list(model.lines), {}
    for i in line_indices:
        ends[i] = _held_ends(model, at, i)[0]
        lines[i] = dataclasses.replace(lines[i], **{ends[i]: Attachment(AttachmentKind.POINT, new_id, None,
                                                                        f"{new_id}")})
    return dataclasses.replace(model, points=tuple(model.points) + (new_point,), lines=tuple(lines)), ends


def _carry_state(old, new, ends) -> State:
    """The state of ``old`` in the unknowns of ``new``: the lines' unknowns as they were, the objects'
    (free points, bodies, rods) with the new point's three inserted where ``new`` numbers it, the new point
    on the first broken line's end."""
    s = old.state
    n_line = old.dofmap.n_line_dof
    new_point = new.dofmap.point_slice(new.n_file_points - 1)   # the file's points come first
    at = new_point.start - n_line
    for pi in old.dofmap.free_points:   # every other object keeps its place, shifted past the new point
        was, now = old.dofmap.point_slice(int(pi)).start, new.dofmap.point_slice(int(pi)).start
        if now != was + (3 if was - n_line >= at else 0):
            raise UnsupportedFeatureError("BreakLine in this system", old.model.path, None, "BreakLine",
                                          "its objects are renumbered when a point is added")
    arrays = []
    for b in (s.q, s.v, s.a):
        arrays.append(np.concatenate([b[:n_line + at], np.zeros(3), b[n_line + at:]]))
    line_index, end = next(iter(ends.items()))
    block = new.dofmap.line_slice(line_index)
    node = slice(block.start, block.start + 3) if end == "end_a" else slice(block.stop - 3, block.stop)
    for a in arrays:
        a[new_point] = a[node]
    internal = None if s.internal is None else s.internal.copy()
    frames = None
    if s.frames is not None:   # one orientation per object: the new point's (unused) is the identity
        obj = int(new.dofmap.object_of_point[new.n_file_points - 1])
        frames = np.insert(np.asarray(s.frames).reshape(-1, 9), obj, np.eye(3).ravel(), axis=0)
    return State(s.t, *arrays, frames=frames, internal=internal)


def break_line(system, point_index: int, line_index: int):
    """MoorDyn_BreakLine: the system after line ``line_index`` (0-based) breaks at point ``point_index``
    (0-based), carrying the state of ``system``. ParameterError when the line is not attached there."""
    point = system.model.points[point_index]
    return break_lines(system, Attachment(AttachmentKind.POINT, point.id), (line_index,), point.line)


def break_lines(system, at: Attachment, line_indices, row: int = 0):
    """The system after lines ``line_indices`` (0-based) break at ``at`` (a point or a rod end), their ends
    joined on one new free point, the state of ``system`` carried over; ``row`` is the file line of the
    cause (for messages)."""
    from .system import System   # the system module imports this one's callers
    if not system.initialized:
        raise ParameterError("BreakLine", "not initialised", "Init to be called before a line breaks")
    line_indices = tuple(dict.fromkeys(int(i) for i in line_indices))
    first = line_indices[0]
    sl = system.dofmap.line_slice(first)
    end = _held_ends(system.model, at, first)[0]
    position = system.state.q[sl.start:sl.start + 3] if end == "end_a" else system.state.q[sl.stop - 3:sl.stop]
    model, ends = _broken_model(system.model, at, line_indices, position, row)
    new = System.from_model(model)
    new.integrator = system.integrator
    new.internal_dt = system.internal_dt
    new.time_scheme = system.time_scheme
    new.time, new._t_start = system.time, system._t_start
    new._x_start, new._xd, new._acc, new._xd_prev = (np.array(a, copy=True) for a in (
        system._x_start, system._xd, system._acc, system._xd_prev))
    new.line_properties.restore(system.line_properties.values())
    new._lines_changed(refresh=False)
    new.state = _carry_state(system, new, ends)
    new.initialized = True
    new.failed = set(getattr(system, "failed", ()))
    new.update_objects(new.time)
    new._hold(new.state, new.time)
    new.problem.use_internal(new.state)
    new.problem.forget()
    new._refresh_forces()
    log.info("at t = %g s, line(s) %s broke at %s; their end is the new free point %d", new.time,
             ", ".join(str(model.lines[i].id) for i in line_indices), at, new.n_file_points)
    return new


def due_failures(system) -> list:
    """The FAILURE rows of ``system``'s model that have not happened and are due now (see the module)."""
    done = getattr(system, "failed", set())
    due = []
    for f in system.model.failures:
        if f.id in done:
            continue
        timed = f.fail_time > 0 and system.time >= f.fail_time - 1e-9
        loaded = False
        if f.fail_tension > 0:
            for lid in f.line_ids:
                line = system.model.lines[lid - 1]
                for side, end in enumerate((line.end_a, line.end_b)):
                    if _same_attachment(end, f.attachment):
                        force = system.line_end_forces(lid - 1)[side]
                        loaded |= float(np.linalg.norm(force)) >= f.fail_tension
        if timed or loaded:
            due.append(f)
    return due


def apply_failures(system):
    """``system`` with every due FAILURE row carried out (the same object when none is due)."""
    for failure in due_failures(system):
        system = break_lines(system, failure.attachment, [lid - 1 for lid in failure.line_ids], failure.line)
        system.failed = set(getattr(system, "failed", ())) | {failure.id}
    return system
