"""The coupled objects' motion over a coupling step, as MoorDyn's coupling contract gives it (reference §1.5):
x + ẋ (t − t₀), ẋ and the acceleration (ẋ − ẋ_prev)/Δt of every coupled DOF from the start t₀ of the coupling
step, and what follows it: the poses of coupled bodies and rods, the positions of coupled points and of the
points on prescribed bodies and rods, and the held values of the prescribed line ends (:class:`HeldValues`;
without bodies and rods compiled, :mod:`pymoorfem.system.coupled_ends`).

:class:`CoupledMotion` is mixed into :class:`~pymoorfem.system.system.System`, whose coupled layout, points,
bodies, rods, dofmap and rigid motion it reads.
"""
from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from ..io.model import BodyKind
from ..physics.rigid import attached_point_kinematics
from ..solvers.generalised_alpha import State
from .bending import clamp_on_rods
from .coupled_ends import CoupledEnds
from .dofmap import CoupledKind
from .kernel_values import HeldValues

__all__ = ["CoupledMotion"]

_F64 = np.dtype(np.float64)


class CoupledMotion:
    """The coupled kinematics of a system (mixed into :class:`~pymoorfem.system.system.System`)."""

    def file_coupled_state(self) -> np.ndarray:
        """The coupled DOFs as the input file places them (bodies' poses, then coupled points)."""
        return self.coupled.start()

    def _set_coupled(self, t0, x, xd, acc):
        """The coupled objects' motion over a coupling step from t0 [s]: x + ẋ (t − t0), ẋ, acc (copied)."""
        self._t_start = t0
        self._x_start = np.array(x, dtype=float)
        self._xd = np.array(xd, dtype=float)
        self._acc = np.array(acc, dtype=float)

    def _set_coupled_step(self, motion: np.ndarray, dt: float) -> None:
        """The coupled objects' motion (:meth:`_set_coupled`) over a coupling step of dt [s] from now: x
        and ẋ the first two rows of ``motion`` (3, n), the acceleration (ẋ − ẋ_prev)/dt into its third;
        the compiled held values read the block through one pointer."""
        rows = self._direct_ends.use_block(motion) if self._direct_ends is not None else motion
        v, acc = rows[1], rows[2]
        np.subtract(v, self._xd_prev, out=acc)
        np.divide(acc, dt, out=acc)
        self._t_start = self.time
        self._x_start, self._xd, self._acc = rows[0], v, acc

    def coupled_values(self, t, kind: str, index: int):
        """x, ẋ and the acceleration at time t of the coupled object ``kind`` ("body", "rod", "point")
        number ``index`` (its ``used`` values; x moves linearly over the coupling step)."""
        o = self._coupled_index[(kind, index)]
        sl = slice(o.offset, o.offset + o.used)
        return self._x_start[sl] + self._xd[sl] * (t - self._t_start), self._xd[sl].copy(), self._acc[sl].copy()

    def update_objects(self, t):
        """Poses of coupled bodies and rods, positions of coupled points, of points on prescribed bodies and
        of prescribed rods at time t (x + ẋ (t − t₀))."""
        x = self._x_start + self._xd * (t - self._t_start)
        xd, acc = self._xd, self._acc
        k = self._points_offset
        for p, xp, vp, ap in zip(self._coupled_points, x[k:].reshape(-1, 3), xd[k:].reshape(-1, 3),
                                 acc[k:].reshape(-1, 3)):
            p.position, p.velocity, p.acceleration = xp, vp, ap
        if not self._has_objects:
            return
        for b, sl in zip(self._coupled_bodies, self._coupled_slices[CoupledKind.BODY]):
            if b.kind is BodyKind.COUPLED:
                b.pose, b.rates, b.accelerations = x[sl], xd[sl], acc[sl]
            else:   # CoupledPinned: the host moves its reference point, its rotation is its own
                b.pose[:3], b.rates[:3], b.accelerations[:3] = x[sl], xd[sl], acc[sl]
        self.motion.prescribed_rods(t)
        if self.cantilevers:
            clamp_on_rods(self, self.cantilevers)
        for p in self._body_points:
            if p.rod is not None:
                r = self.rods[p.rod]
                arm = r.frame @ p.offset
                w, dw = r.angular_velocity, r.acceleration[3:6]
                p.position, p.velocity = r.position + arm, r.velocity + np.cross(w, arm)
                p.acceleration = r.acceleration[:3] + np.cross(dw, arm) + np.cross(w, np.cross(w, arm))
                continue
            b = self.bodies[p.body]
            p.position, p.velocity, p.acceleration = attached_point_kinematics(b.pose, b.rates, b.accelerations,
                                                                               p.offset)

    def _frames0(self):
        """The rotating objects' orientations as the file gives them (None without any)."""
        return self.motion.frames0.copy() if self.problem.rotation_index.size else None

    def _ends_from_coupled(self) -> CoupledEnds:
        """Without bodies every prescribed line end is on a fixed or a coupled point: its values are the
        fixed position, or three entries of the coupled vector (:mod:`pymoorfem.system.coupled_ends`)."""
        rows, dofs = [], []
        fixed = np.zeros(self.dofmap.prescribed_index.size)
        offsets = {o.index: o.offset for o in self.coupled.of_kind(CoupledKind.POINT)}
        for k, pi in enumerate(self.dofmap.prescribed_point):
            if pi in offsets:
                rows += [3 * k + c for c in range(3)]
                dofs += [offsets[pi] + c for c in range(3)]
            else:
                fixed[3 * k:3 * k + 3] = self.points[pi].position
        return CoupledEnds(self.dofmap.prescribed_index, fixed, rows, dofs)

    def _held_at(self, t) -> HeldValues:
        """The prescribed line-end unknowns at time t: they follow their fixed, coupled or body points
        (new arrays)."""
        if self._direct_ends is not None:
            held = self._step_held_at(t)
            return HeldValues(held.index, held.q.copy(), held.v.copy(), held.a.copy())
        self.update_objects(t)
        pts = self.points
        pos = np.array([p.position for p in pts]).reshape(-1, 3)
        vel = np.array([p.velocity for p in pts]).reshape(-1, 3)
        acc = np.array([p.acceleration for p in pts]).reshape(-1, 3)
        return HeldValues(self.dofmap.prescribed_index, *self.dofmap.prescribed_values(pos, vel, acc))

    def _step_held_at(self, t) -> HeldValues:
        """:meth:`_held_at` for a step: without bodies and rods, the same values in the same arrays at every
        call (the problem keeps its pointers to them), computed in one compiled call."""
        if self._direct_ends is None:
            return self._held_at(t)
        return self._direct_ends.held_at(self._x_start, self._xd, self._acc, t - self._t_start)

    def _hold(self, state: State, t) -> None:
        """Put the held unknowns of ``state`` where they belong at t: prescribed ends on their points,
        slaved ends on their free points."""
        h = self._held_at(t)
        state.q[h.index], state.v[h.index], state.a[h.index] = h.q, h.v, h.a
        self.motion.hold_slaved(state)

    def coupled_motion(self, x, xd) -> np.ndarray:
        """A new (3, n) float64 block for :meth:`step_motion`: x and xd as its first two rows (n coupled
        DOFs each, else ParameterError), the third left for the acceleration."""
        n = self.n_coupled_dof
        block = np.empty((3, n))
        if type(x) is list and type(xd) is list and len(x) == n and len(xd) == n:   # (what the ABI passes)
            try:
                block[0], block[1] = x, xd
                return block
            except (TypeError, ValueError):
                pass   # the conversion below says what is wrong
        if not (type(x) is np.ndarray and x.dtype == _F64 and x.ndim == 1):
            x = np.asarray(x, dtype=float).ravel()
        if not (type(xd) is np.ndarray and xd.dtype == _F64 and xd.ndim == 1):
            xd = np.asarray(xd, dtype=float).ravel()
        if x.size != n or xd.size != n:
            raise ParameterError("x/xd", (x.size, xd.size), f"{n} coupled degrees of freedom each")
        block[0], block[1] = x, xd
        return block
