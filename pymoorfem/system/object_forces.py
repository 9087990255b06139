"""The loads on a system's objects at its current state: points on prescribed bodies, free points, bodies
and rods (MoorDyn's ``GetPointForce``, ``GetBodyForce``, ``GetRodForce``, the coupling force f of a
coupled body or rod), and the mass matrix of an object with unknowns (MoorDyn's ``GetBodyM``).

Each function takes the :class:`~pymoorfem.system.system.System` whose end reactions
(``system._reactions``) and point net forces (``sp.net_force``: line ends plus the point's own constant
load) are already those of ``system.state`` (:meth:`System._refresh_forces` calls
:func:`refresh_object_forces` after them).

* A point on a prescribed body or rod: its net force with its drag on the relative velocity (its
  GetPointForce, as in MoorDyn); its inertia −(m + ρ V Ca) a goes to its body's force.
* A free point: its state's position, velocity and acceleration, and its drag ½ρ CdA |u| u on the
  current and the water's motion.
* A prescribed body: the force and the moment about its reference point of its points' loads, of its
  prescribed rods' own loads and line ends, and of the lines cantilevered on its rods.
* A prescribed rod: its own loads (weight, buoyancy, drag, inertia; rigid.c) and its line ends' forces,
  about its end A.
* A free body or rod (MoorDyn's F6net): −R(q, v, 0) on its rows, the force and moment about its reference
  point without its own inertia; a pinned one: its pin force with its inertia (MoorDyn's Fnet − M a).
"""
from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from ..io.model import RodKind
from .bending import rod_end_moments
from .bodies import carried_point_drag, carried_point_inertia

__all__ = ["refresh_object_forces", "object_mass_matrix", "rod_end_forces", "prescribed_rod_loads"]


def refresh_object_forces(system) -> None:
    """The loads of the points on prescribed bodies, of the free points, bodies and rods of ``system`` at its
    state (none of which a system of lines between fixed and coupled points has)."""
    s = system.state
    rho = system.environment.water_density
    for i, sp in system._body_point_indices:
        sp.net_force = sp.net_force + carried_point_drag(sp, rho, _water_velocity_at_point(system, i))
    _free_point_loads(system, s)
    system.motion.update_nouns(s)
    moments = rod_end_moments(system, system.cantilevers)
    layout = system.layout
    for k, b in enumerate(system.bodies):
        if layout.object_of_body[k] < 0:
            b.force = _prescribed_body_force(system, k, moments)
    for r, rod in enumerate(system.rods):
        rod.end_forces = rod_end_forces(system, r)
        if layout.object_of_rod[r] < 0 and not (rod.kind is RodKind.BODY and layout.object_of_body[rod.body] >= 0):
            f = prescribed_rod_loads(system, r)
            f[:3] += rod.end_forces.sum(axis=0)
            f[3:] += np.cross(rod.frame @ rod.offset, rod.end_forces[1]) + moments[r]
            rod.force = f
    if system.motion.any:
        _objects_with_unknowns(system)


def _water_velocity_at_point(system, i: int) -> np.ndarray:
    """The water's velocity at point i now [m/s]: the steady profile, the file's modes and the host's entry."""
    sp = system.points[i]
    u = system.environment.current.at([sp.position[2]])[0]
    if system.water is not None and sp.cda > 0.0:
        u = u + system.water.velocity_at_point(sp.position, system.time, i)
    return u


def _free_point_loads(system, s) -> None:
    """The free points' state and net force with their drag ½ρ CdA |u| u [N] (u: the current and the
    water's motion at the point less its velocity)."""
    rho = system.environment.water_density
    samples = system.problem.border.rigid.water
    lump = {pi: k for k, pi in enumerate(system.layout.lump_points)}
    for pi in system.dofmap.free_points:
        sp = system.points[pi]
        u = system.dofmap.point_slice(pi)
        sp.position, sp.velocity, sp.acceleration = s.q[u].copy(), s.v[u].copy(), s.a[u].copy()
        if sp.cda > 0:
            w = system.environment.current.at([sp.position[2]])[0] - sp.velocity
            if samples is not None:
                w = w + samples.velocity[lump[pi]]
            sp.net_force = sp.net_force + 0.5 * rho * sp.cda * np.linalg.norm(w) * w


def _prescribed_body_force(system, k: int, moments) -> np.ndarray:
    """Force and moment about its reference point [N, N·m] of prescribed body k's points (with their
    inertia), rods and the moments of the lines cantilevered on its rods (``moments``, one row per rod)."""
    b = system.bodies[k]
    rho = system.environment.water_density
    F = np.zeros(6)
    for sp in system._body_points:
        if sp.body == k:
            f = sp.net_force + carried_point_inertia(sp, rho)
            F[:3] += f
            F[3:] += np.cross(sp.position - b.pose[:3], f)
    for r, rod in enumerate(system.rods):
        if rod.kind is RodKind.BODY and rod.body == k:
            f = prescribed_rod_loads(system, r)
            F[:3] += f[:3]
            F[3:] += f[3:] + moments[r] + np.cross(rod.position - b.pose[:3], f[:3])
    return F


def object_mass_matrix(system, kind: str, index: int) -> np.ndarray:
    """The mass matrix with added mass of body or rod ``index`` about its reference point in world axes
    (6×6) [kg, kg·m, kg·m²]: the kernels' Newton block of its own terms in c_M at the current state (the
    rotational block only for a pinned one). Raises ParameterError for one without unknowns."""
    objects = system.layout.object_of_body if kind == "body" else system.layout.object_of_rod
    o = objects[index]
    if o < 0:
        raise ParameterError(kind, index + 1, "a free or pinned body or rod (others have no mass matrix here)")
    s, d = system.state, system.dofmap
    system.motion.set_static_pins(system.time, moving=True)
    system.problem._set_frames(s)
    _, _, block = system.problem.tangent(s.q, s.v, s.a, (0.0, 0.0, 1.0))
    system.problem.forget()
    u = d.object_slice(o)
    rows = np.arange(u.start, u.stop) - d.n_line_dof
    M = np.zeros((6, 6))
    first = 0 if system.layout.objects[o].flags & 1 else 3
    M[first:, first:] = block[np.ix_(rows, rows)]
    return M


def rod_end_forces(system, r: int) -> np.ndarray:
    """The lines' forces on the ends A and B of rod r [N], (2, 3)."""
    out = np.zeros((2, 3))
    reactions = system._reactions.reshape(-1, 3)
    for i, p in enumerate(system.points):
        if p.rod == r:
            out[p.rod_end] += system._incidence[i] @ reactions
    return out


def prescribed_rod_loads(system, r: int) -> np.ndarray:
    """A prescribed rod's own loads (weight, buoyancy, drag, inertia) about its end A [N, N·m]."""
    rod = system.rods[r]
    pose = np.concatenate([rod.position, rod.frame.ravel(), rod.velocity, rod.angular_velocity, rod.acceleration])
    return system.problem.rod_loads(system.layout.prescribed_rod_row[r], pose)


def _objects_with_unknowns(system) -> None:
    """Loads on the objects with unknowns: a free body's or free rod's force and moment about its
    reference point without its own inertia (MoorDyn's F6net: −R(q, v, 0) on its rows); a pinned
    object's pin force with its inertia (MoorDyn's Fnet − M a of a coupled pinned body or rod)."""
    s, d = system.state, system.dofmap
    system.motion.set_static_pins(system.time, moving=True)
    system.problem._set_frames(s)
    R = system.problem.residual(s.q, s.v, np.zeros_like(s.a), (0.0, 0.0, 0.0))
    system.problem.residual(s.q, s.v, s.a, (0.0, 0.0, 0.0))
    pinned = system.problem.border.rigid.object_force.copy()
    ends = system._reactions.reshape(-1, 3)
    for o, spec in enumerate(system.layout.objects):
        if spec.kind == "point":
            continue
        target = system.bodies[spec.index] if spec.kind == "body" else system.rods[spec.index]
        F = np.zeros(6)
        if spec.flags & 1:   # own translation: free body or rod
            F[:spec.size] = -R[d.object_slice(o)]
        else:
            F[:3] = pinned[o, :3]
            for k, (_, pt) in enumerate(d.end_slots):
                if system.layout.carrier[pt] is not None and system.layout.carrier[pt][0] == o:
                    F[:3] += ends[k]
        target.force = F
