"""The motion of a system's rigid objects between the state vector and MoorDyn's nouns.

The state holds, per object (:mod:`pymoorfem.system.bodies`), its reference point and its rotation
increment θ from the orientation in ``state.frames`` (0 at the start of every step: the orientation is
folded into the frames after each step), with the spatial angular velocity ω and acceleration ω̇ as
rates. This module turns that into poses, the kinematics of slaved line ends, the pins of pinned objects
(their translation at t and t + Δt, taken at the generalised-α levels), and the bodies' and rods'
positions, orientations and rates that the getters and outputs read.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..io.model import BodyKind, RodKind
from ..physics.rigid import attached_point_kinematics, euler_angles, rotation, rotation_matrix
from .border import OWN_ROTATION, OWN_TRANSLATION

__all__ = ["Pose", "RigidMotion"]


class Pose(NamedTuple):
    """A frame's position [m], orientation, velocity [m/s], angular velocity [rad/s] and accelerations."""

    r: np.ndarray
    R: np.ndarray
    v: np.ndarray
    w: np.ndarray
    a: np.ndarray
    dw: np.ndarray

    def point(self, offset):
        """Position, velocity and acceleration of the point at ``offset`` in the frame."""
        arm = self.R @ np.asarray(offset, float)
        return (self.r + arm, self.v + np.cross(self.w, arm),
                self.a + np.cross(self.dw, arm) + np.cross(self.w, np.cross(self.w, arm)))


class RigidMotion:
    """The rigid objects of a :class:`~pymoorfem.system.system.System` (its layout, bodies, rods)."""

    def __init__(self, system):
        self.system = system
        self.layout = system.layout
        self.objects = self.layout.objects
        self.dofmap = system.dofmap
        self.frames0 = np.array([o.frame0 for o in self.objects], float).reshape(-1, 9)

    @property
    def any(self) -> bool:
        return bool(self.objects)

    # ------------------------------------------------------------------ poses
    def _own(self, o, vector):
        spec = self.objects[o]
        u = int(self.dofmap.object_dof[o])
        t = vector[u:u + 3] if spec.flags & OWN_TRANSLATION else None
        ur = u + (3 if spec.flags & OWN_TRANSLATION else 0)
        w = vector[ur:ur + 3] if spec.flags & OWN_ROTATION else None
        return t, w

    def poses(self, state) -> list[Pose]:
        """Every object's pose in ``state`` (parents first)."""
        frames = self.frames0 if state.frames is None else state.frames
        out = []
        for o, spec in enumerate(self.objects):
            (tq, wq), (tv, wv), (ta, wa) = self._own(o, state.q), self._own(o, state.v), self._own(o, state.a)
            R = frames[o].reshape(3, 3)
            zero = np.zeros(3)
            if wq is not None:
                R = rotation_matrix(wq) @ R
            w, dw = (wv.copy(), wa.copy()) if wq is not None else (zero, zero)
            if tq is not None:
                r, v, a = tq.copy(), tv.copy(), ta.copy()
            elif spec.parent >= 0:
                r, v, a = out[spec.parent].point(spec.anchor)
            else:
                r, v, a = self.pin(spec, state.t)
            out.append(Pose(r, R, v, w, a, dw))
        return out

    def hold_slaved(self, state) -> None:
        """Put the slaved line ends of ``state`` on their objects' rigid kinematics."""
        d = self.dofmap
        if not d.slaved_dof.size:
            return
        poses = self.poses(state)
        for dof, o, s in zip(d.slaved_dof, d.slaved_object, d.slaved_offset):
            x, v, a = poses[o].point(s)
            state.q[dof:dof + 3], state.v[dof:dof + 3], state.a[dof:dof + 3] = x, v, a

    # ------------------------------------------------------------------ pins
    def pin(self, spec, t):
        """Position, velocity, acceleration of a pinned object's translation at time t."""
        s = self.system
        if spec.kind == "body":
            b = s.bodies[spec.index]
            return b.pose[:3].copy(), b.rates[:3].copy(), b.accelerations[:3].copy()
        rod = s.rods[spec.index]
        if rod.kind is RodKind.PINNED:
            return np.asarray(rod.end_a, float).copy(), np.zeros(3), np.zeros(3)
        if rod.kind is RodKind.COUPLED_PINNED:
            x, xd, acc = s.coupled_values(t, "rod", spec.index)
            return x[:3], xd[:3], acc[:3]
        b = s.bodies[rod.body]   # BODY_PINNED on a prescribed body
        return attached_point_kinematics(b.pose, b.rates, b.accelerations, rod.end_a)

    def set_pins(self, t0: float, h: float, integrator) -> None:
        """The kernels' pins for a step from t0 to t0 + h (levels of ``integrator``)."""
        pins = self.system.problem.border.rigid.pins
        wanted = [o for o, spec in enumerate(self.objects) if spec.pinned]
        if not wanted:
            return
        self.system.update_objects(t0)
        start = [self.pin(self.objects[o], t0) for o in wanted]
        self.system.update_objects(t0 + h)
        af, am = integrator.alpha_f, integrator.alpha_m
        for o, (x0, v0, a0) in zip(wanted, start):
            x1, v1, a1 = self.pin(self.objects[o], t0 + h)
            pins[o] = np.concatenate([x1, (1 - af) * x1 + af * x0, (1 - af) * v1 + af * v0, (1 - am) * a1 + am * a0])

    def set_static_pins(self, t: float, moving: bool = False) -> None:
        """Pins where they are at time t: at rest (statics), or ``moving`` with their rates (the residual
        of a state at t)."""
        pins = self.system.problem.border.rigid.pins
        for o, spec in enumerate(self.objects):
            if spec.pinned:
                x, v, a = self.pin(spec, t)
                pins[o] = np.concatenate([x, x, v, a]) if moving else np.concatenate([x, x, np.zeros(6)])

    # ------------------------------------------------------------------ unknowns
    def initial_unknowns(self, q) -> None:
        """The file's positions of the objects into q (rotation increments 0)."""
        s = self.system
        for o, spec in enumerate(self.objects):
            if not spec.flags & OWN_TRANSLATION:
                continue
            u = int(self.dofmap.object_dof[o])
            if spec.kind == "body":
                q[u:u + 3] = s.bodies[spec.index].pose[:3]
            elif spec.kind == "rod":
                q[u:u + 3] = s.rods[spec.index].end_a
            else:
                q[u:u + 3] = s.points[spec.index].position

    # ------------------------------------------------------------------ MoorDyn's nouns
    def update_nouns(self, state) -> None:
        """Bodies, rods and points carried by objects take their poses from ``state``."""
        s = self.system
        poses = self.poses(state) if self.objects else []
        for o, (spec, P) in enumerate(zip(self.objects, poses)):
            if spec.kind == "body":
                b = s.bodies[spec.index]
                b.pose = np.concatenate([P.r, euler_angles(P.R)])
                b.rates = np.concatenate([P.v, P.w])
                b.accelerations = np.concatenate([P.a, P.dw])
                b.frame = P.R
            elif spec.kind == "rod":
                self._set_rod(s.rods[spec.index], P)
        for rod in s.rods:
            if rod.kind is RodKind.BODY:
                b = s.bodies[rod.body]
                o = self.layout.object_of_body[rod.body]
                P = poses[o] if o >= 0 else self.body_pose(b)
                x, v, a = P.point(rod.end_a)
                self._set_rod(rod, Pose(x, P.R, v, P.w, a, P.dw))
        for i, p in enumerate(s.points):
            carrier = self.layout.carrier[i]
            if carrier is None or p.rod is not None or self.layout.object_of_point[i] >= 0:
                continue
            p.position, p.velocity, p.acceleration = poses[carrier[0]].point(carrier[1])

    @staticmethod
    def body_pose(b) -> Pose:
        """A prescribed body's frame (its pose's Euler angles; MoorDyn's rates double as ω)."""
        R = getattr(b, "frame", None)
        if b.kind in (BodyKind.COUPLED, BodyKind.FIXED) or R is None:
            R = rotation(b.pose[3:6])
        return Pose(b.pose[:3].copy(), R, b.rates[:3].copy(), b.rates[3:6].copy(), b.accelerations[:3].copy(),
                    b.accelerations[3:6].copy())

    @staticmethod
    def _set_rod(rod, P: Pose) -> None:
        rod.position, rod.frame, rod.velocity, rod.angular_velocity = P.r.copy(), P.R.copy(), P.v.copy(), P.w.copy()
        rod.acceleration = np.concatenate([P.a, P.dw])

    def prescribed_rods(self, t: float) -> None:
        """Fixed and Coupled rods, and rods on prescribed bodies, at time t (the host's values for coupled
        ones; the bodies already at t)."""
        s = self.system
        for r, rod in enumerate(s.rods):
            if rod.kind is RodKind.BODY and self.layout.object_of_body[rod.body] < 0:
                P = self.body_pose(s.bodies[rod.body])
                x, v, a = P.point(rod.end_a)
                self._set_rod(rod, Pose(x, P.R, v, P.w, a, P.dw))
            if rod.kind is RodKind.FIXED:
                self._set_rod(rod, Pose(np.asarray(rod.end_a, float), np.eye(3), *(np.zeros(3),) * 4))
            elif rod.kind is RodKind.COUPLED:
                x, xd, acc = s.coupled_values(t, "rod", r)
                self._set_rod(rod, Pose(x[:3], rotation(x[3:6]), xd[:3], xd[3:6], acc[:3], acc[3:6]))
