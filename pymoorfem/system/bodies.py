"""MoorDyn's rigid objects of a system: which bodies, rods and points are unknowns, and their data.

Objects with unknowns (the border of the Newton matrix, :mod:`pymoorfem.system.border`):

=====================================  ==========================================================
Free body                              6: its reference point and rotation
CoupledPinned body                     3: rotation (translation from the host)
Free rod                               6: end A and rotation (3, end A only, for a zero-length rod)
Pinned rod, CoupledPinned rod          3: rotation about end A (fixed, or from the host)
Body<n>Pinned rod                      3: rotation about end A (A on a free body: the body's point;
                                       on a Coupled or Fixed body: prescribed from its motion)
Free point                             3: position
=====================================  ==========================================================

Everything fixed to an object is part of it: points on a free body become lumps of its rigid map (mass
plus added mass, constant load, drag), Body<n> rods become rods of the body, and line ends on them are
slaved through the rigid map. Fixed and Coupled rods, rods on Coupled or Fixed bodies and points on such
bodies are prescribed. A rod's frame is the world's at the file's positions (R₀ = I), so its end
offsets are B − A; a body's frame is the file's orientation R₀ = Rx(roll) Ry(pitch) Rz(yaw).

Line ends on rod ends (R<n>A, R<n>B) become *rod-end points* appended after the file's points (not
counted by MoorDyn's point getters): points carried by the rod's object, or prescribed with the rod.

MoorDyn's body data (Body.cpp v2.7): the inertia is about the CG, in the body frame; added mass
ρ V Ca and drag ½ρ CdA act per direction about the reference point in the body frame, the drag on the
relative speed: F_i = ½ρ CdA_i |u| u_i with u = U − v, and for the rotations −½ρ CdA_i |ω| ω_i (in body
axes); weight and buoyancy act at the CG. CdA with 1, 2, 3 or 6 values (:func:`drag_areas`): (c, c, c, c, c,
c), (c_t, c_t, c_t, c_r, c_r, c_r), (c_x, c_y, c_z, c_x, c_y, c_z), or all six; Ca with 1 or 3 values for the
translations only (no rotational added mass). EXTERNAL LOADS rows (MoorDyn 2.7: ``ID Object Fext Blin
Bquad CSys``) add, at the reference point of a free body, rod or point, F − B_lin v − B_quad |v| v per
component, in the world's axes (CSys G) or the object's (L).

A Coupled or Fixed body has no inertia, weight, buoyancy, drag or added mass of its own (MoorDyn ignores its
Mass, Volume, CdA and Ca): the force it reports is that of its lines, rods and points, each point with its
weight and buoyancy, its drag on the relative velocity ½ρ CdA |U − v| (U − v) (:func:`carried_point_drag`,
also in the point's GetPointForce) and its inertia −(m + ρ V Ca) a (:func:`carried_point_inertia`, in the
body's force only): what MoorDyn 2.7.2 reports, checked in ``tests/system/test_coupled_body_loads.py``.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError, UnsupportedFeatureError
from ..io.model import BodyKind, Model, PointKind, RodKind
from ..physics.cable_kernel import WaterSamples
from ..physics.environment import Environment
from ..physics.rigid import rotation
from .border import CORE_FIELDS, OWN_ROTATION, OWN_TRANSLATION, PIN_FIELDS, ROD_FIELDS, RigidData

__all__ = ["SystemRod", "ObjectSpec", "RigidLayout", "rod_row", "external_loads", "carried_point_drag",
           "carried_point_inertia", "drag_areas", "added_mass_coefficients"]

log = logging.getLogger(__name__)

_BODY_OBJECTS = (BodyKind.FREE, BodyKind.COUPLED_PINNED)


@dataclass
class SystemRod:
    """A rod: its file data, and its current frame and motion (end A, orientation, rates)."""

    id: int
    kind: RodKind
    rod_type: object            # io.line_types.RodType
    body: int | None            # index of the body it is on (BODY, BODY_PINNED)
    end_a: np.ndarray           # file coordinates [m] (body frame for body rods)
    end_b: np.ndarray
    n_segments: int
    output_flags: str
    line: int
    position: np.ndarray = field(default_factory=lambda: np.zeros(3))   # end A, world [m]
    frame: np.ndarray = field(default_factory=lambda: np.eye(3))        # R: rod frame → world
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))   # end A [m/s]
    angular_velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))
    acceleration: np.ndarray = field(default_factory=lambda: np.zeros(6))
    force: np.ndarray = field(default_factory=lambda: np.zeros(6))      # GetRodForce [N, N·m]
    end_forces: np.ndarray = field(default_factory=lambda: np.zeros((2, 3)))   # lines on ends A, B [N]

    @property
    def offset(self) -> np.ndarray:
        """B − A in the rod's frame [m] (the body's frame for body rods)."""
        return np.asarray(self.end_b, float) - np.asarray(self.end_a, float)

    @property
    def length(self) -> float:
        return float(np.linalg.norm(self.offset))

    @property
    def axis(self) -> np.ndarray:
        L = self.length
        return self.offset / L if L > 0 else np.array([0.0, 0.0, 1.0])

    def node_positions(self) -> np.ndarray:
        """MoorDyn's nodes 0…N [m], (N+1, 3)."""
        n = max(self.n_segments, 1)
        f = np.linspace(0.0, 1.0, n + 1)[:, None] if self.n_segments > 0 else np.zeros((1, 1))
        return self.position[None, :] + f * (self.frame @ self.offset)[None, :]

    def node_velocities(self) -> np.ndarray:
        arms = self.node_positions() - self.position[None, :]
        return self.velocity[None, :] + np.cross(self.angular_velocity[None, :], arms)


@dataclass(frozen=True)
class ObjectSpec:
    """One rigid object with unknowns: what it is, which unknowns it owns, what carries its translation."""

    kind: str                   # "body", "rod" or "point"
    index: int                  # into the system's bodies, rods or points
    flags: int                  # OWN_TRANSLATION | OWN_ROTATION
    parent: int                 # object carrying its translation, or −1
    anchor: tuple               # that point in the parent's frame [m]
    frame0: tuple               # R₀, row-major

    @property
    def size(self) -> int:
        return 3 * bool(self.flags & OWN_TRANSLATION) + 3 * bool(self.flags & OWN_ROTATION)

    @property
    def pinned(self) -> bool:
        """Its translation is prescribed (a pin on a fixed point, the host, or a prescribed body)."""
        return not (self.flags & OWN_TRANSLATION) and self.parent < 0


def rod_row(rod: SystemRod, s_a, axis, length: float) -> np.ndarray:
    """The kernels' row of a rod (rigid.c): end A and axis in its object's frame, MoorDyn's properties."""
    rt = rod.rod_type
    row = np.zeros(ROD_FIELDS)
    row[0:3], row[3:6] = s_a, axis
    row[6:15] = (length, rod.n_segments if length > 0 else 0, rt.diameter, rt.mass_per_length, rt.ca, 0.0,
                 rt.cd, rt.cd_end, rt.ca_end)
    return row


def _count(values, allowed, what, model, line) -> list[float]:
    v = [float(x) for x in values]
    if len(v) not in allowed:
        raise InputError(f"{what}: {len(v)} values, expected {' or '.join(map(str, allowed))}", model.path, line,
                         what)
    return v


def added_mass_coefficients(values, model, line) -> list[float]:
    """MoorDyn's body Ca (1 or 3 values) as 6 coefficients: (c, c, c) or (c₁, c₂, c₃) for the translations,
    none for the rotations."""
    v = _count(values, (1, 3), "Ca", model, line)
    return (v * 3 if len(v) == 1 else v) + [0.0] * 3


def drag_areas(values, model, line) -> list[float]:
    """MoorDyn's body CdA (1, 2, 3 or 6 values) as 6 drag areas [m², m⁵ for the rotations]: c for all six;
    (c_t, c_r) for the translations and the rotations; (c_x, c_y, c_z) for the translations and the rotations
    alike; or all six. MoorDyn-C 2.7 drops the first (x) value of 3 or 6 (it stays 0 there), a slip this
    reader does not copy: a warning names the line when that value is not 0."""
    v = _count(values, (1, 2, 3, 6), "CdA", model, line)
    if len(v) in (3, 6) and v[0] != 0.0:
        log.warning("%s:%d: CdA = %s: MoorDyn-C 2.7 reads the first (x) value of a 3- or 6-value CdA as 0; "
                    "pymoorfem uses it, so the body's drag along x differs from MoorDyn's", model.path, line,
                    "|".join(map(repr, v)))
    if len(v) == 1:
        return v * 6
    if len(v) == 2:
        return [v[0]] * 3 + [v[1]] * 3
    if len(v) == 3:
        return v * 2
    return v


def _core(body, environment: Environment, model: Model) -> np.ndarray:
    """A body core row (rigid.c) from MoorDyn's body data."""
    rho, g = environment.water_density, environment.gravity
    row = np.zeros(CORE_FIELDS)
    row[0] = body.mass
    row[1:4] = body.cg
    row[4:7] = body.inertia
    row[7:13] = rho * body.volume * np.array(added_mass_coefficients(body.ca, model, body.line))
    row[13:16] = (0.0, 0.0, (rho * body.volume - body.mass) * g)
    row[16:22] = 0.5 * rho * np.array(drag_areas(body.cda, model, body.line))
    return row


def external_loads(model: Model) -> dict:
    """MoorDyn 2.7's EXTERNAL LOADS rows: {("body"|"rod"|"point", id): (F [N], B_lin, B_quad, local)}."""
    out = {}
    for section in model.extra_sections:
        if section.name != "EXTERNAL LOADS":
            continue
        for line, tokens in section.rows:
            if len(tokens) < 5:
                raise InputError(f"EXTERNAL LOADS row has {len(tokens)} fields, expected ID Object Fext Blin Bquad "
                                 f"[CSys]", model.path, line, "EXTERNAL LOADS")
            target = tokens[1].lower()
            for prefix, kind in (("body", "body"), ("rod", "rod"), ("point", "point"), ("b", "body"),
                                 ("r", "rod"), ("p", "point")):
                if target.startswith(prefix) and target[len(prefix):].isdigit():
                    key = (kind, int(target[len(prefix):]))
                    break
            else:
                raise InputError(f"EXTERNAL LOADS object {tokens[1]!r} is not Body<n>, Rod<n> or Point<n>",
                                 model.path, line, "Object")
            vectors = []
            for name, text in zip(("Fext", "Blin", "Bquad"), tokens[2:5]):
                try:
                    v = [float(x) for x in text.split("|")]
                except ValueError:
                    raise InputError(f"{name} {text!r} is not a number or a|b|c", model.path, line, name) from None
                if len(v) not in (1, 3):
                    raise InputError(f"{name} {text!r}: 1 or 3 values expected", model.path, line, name)
                vectors.append(np.array(v * 3 if len(v) == 1 else v))
            csys = tokens[5].upper() if len(tokens) > 5 else "G"
            if csys not in ("G", "L"):
                raise InputError(f"CSys {tokens[5]!r}: G (global) or L (local) expected", model.path, line, "CSys")
            out[key] = (*vectors, csys == "L")
    return out


class RigidLayout:
    """The rigid objects of a system, the carriers of its points, and the kernels' data.

    Parameters
    ----------
    model : Model
    bodies, rods, points : the system's objects (points include the rod-end points)
    environment : Environment
    """

    def __init__(self, model: Model, bodies, rods, points, environment: Environment, clamped_rods=frozenset()):
        self.model = model
        #: rods with lines with bending stiffness cantilevered on their ends (a zero-length free one rotates)
        self.clamped_rods = frozenset(clamped_rods)
        self.environment = environment
        self.objects: list[ObjectSpec] = []
        self.object_of_body = [-1] * len(bodies)
        self.object_of_rod = [-1] * len(rods)
        self.object_of_point = [-1] * len(points)
        self._ext = external_loads(model)
        for b, body in enumerate(bodies):
            if body.kind in _BODY_OBJECTS:
                flags = OWN_ROTATION | (OWN_TRANSLATION if body.kind is BodyKind.FREE else 0)
                self.object_of_body[b] = self._add("body", b, flags, -1, (0, 0, 0), rotation(body.pose[3:6]))
        children = []
        for r, rod in enumerate(rods):
            spec = self._rod_object(r, rod, bodies)
            if spec is not None and spec.parent >= 0:
                children.append(spec)
            elif spec is not None:
                self.object_of_rod[r] = self._add_spec(spec)
        for spec in children:
            self.object_of_rod[spec.index] = self._add_spec(spec)
        for i, p in enumerate(points):
            if p.kind is PointKind.FREE:
                self.object_of_point[i] = self._add("point", i, OWN_TRANSLATION, -1, (0, 0, 0), np.eye(3))
        #: (object, offset in its frame) carrying each point, or None when the point is prescribed
        self.carrier = [self._carrier(p, i, bodies, rods) for i, p in enumerate(points)]
        self.bodies, self.rods, self.points = bodies, rods, points

    # ------------------------------------------------------------------ which objects
    def _add(self, kind, index, flags, parent, anchor, frame0) -> int:
        return self._add_spec(ObjectSpec(kind, index, int(flags), parent, tuple(float(a) for a in anchor),
                                         tuple(np.asarray(frame0, float).ravel())))

    def _add_spec(self, spec: ObjectSpec) -> int:
        self.objects.append(spec)
        return len(self.objects) - 1

    def _rod_object(self, r, rod: SystemRod, bodies) -> ObjectSpec | None:
        zero = rod.length == 0.0 or rod.n_segments == 0
        if rod.kind is RodKind.FREE:
            flags = OWN_TRANSLATION | (0 if zero and r not in self.clamped_rods else OWN_ROTATION)
            return ObjectSpec("rod", r, flags, -1, (0.0, 0.0, 0.0), tuple(np.eye(3).ravel()))
        if rod.kind in (RodKind.PINNED, RodKind.COUPLED_PINNED) and not zero:
            return ObjectSpec("rod", r, OWN_ROTATION, -1, (0.0, 0.0, 0.0), tuple(np.eye(3).ravel()))
        if rod.kind is RodKind.BODY_PINNED and not zero:
            body = bodies[rod.body]
            parent = self.object_of_body[rod.body]
            if parent >= 0 and not (self.objects[parent].flags & OWN_TRANSLATION):
                raise UnsupportedFeatureError("rod pinned to a CoupledPinned body", self.model.path, rod.line,
                                              "Attachment", f"rod {rod.id} on body {body.id}")
            return ObjectSpec("rod", r, OWN_ROTATION, parent, tuple(float(x) for x in rod.end_a),
                              tuple(rotation(body.pose[3:6]).ravel()))
        return None

    def _carrier(self, p, i, bodies, rods):
        if self.object_of_point[i] >= 0:
            return self.object_of_point[i], np.zeros(3)
        if p.kind is not PointKind.BODY:
            return None
        if p.rod is not None:       # a rod-end point
            rod = rods[p.rod]
            o = self.object_of_rod[p.rod]
            if o >= 0:
                return o, p.offset.copy()
            if rod.kind is RodKind.BODY and self.object_of_body[rod.body] >= 0:
                return self.object_of_body[rod.body], np.asarray(rod.end_a, float) + p.offset
            return None
        o = self.object_of_body[p.body] if p.body < len(bodies) else -1
        return (o, p.offset.copy()) if o >= 0 else None

    # ------------------------------------------------------------------ the kernels' data
    @property
    def sizes(self) -> list[int]:
        return [o.size for o in self.objects]

    def rigid_data(self, object_dof) -> RigidData:
        """The kernels' arrays, the objects' unknowns starting at ``object_dof``."""
        env = self.environment
        n = len(self.objects)
        core = np.zeros((n, CORE_FIELDS))
        lumps = [[] for _ in range(n)]
        rods = [[] for _ in range(n)]
        for o, spec in enumerate(self.objects):
            if spec.kind == "body":
                core[o] = _core(self.model.bodies[spec.index], env, self.model)
            elif spec.kind == "rod":
                rod = self.rods[spec.index]
                rods[o].append(rod_row(rod, np.zeros(3), rod.axis, rod.length))
            self._external(spec, core[o])
        for i, p in enumerate(self.points):
            carrier = self.carrier[i]
            if carrier is None or p.rod is not None:
                continue
            lumps[carrier[0]].append((carrier[1], p.inertia(env), p.constant_load(env),
                                      0.5 * env.water_density * p.cda, i))
        for rod in self.rods:
            if rod.kind is RodKind.BODY and self.object_of_body[rod.body] >= 0:
                rods[self.object_of_body[rod.body]].append(rod_row(rod, rod.end_a, rod.axis, rod.length))
        prescribed = [rod_row(rod, np.zeros(3), rod.axis, rod.length) for rod in self.rods]
        flat_lumps = [x for group in lumps for x in group]
        m = len(flat_lumps)
        lump_first = np.concatenate([[0], np.cumsum([len(g) for g in lumps])]).astype(np.int64)
        rod_first = np.concatenate([[0], np.cumsum([len(g) for g in rods])]).astype(np.int64)
        rod_rows = [x for group in rods for x in group] + prescribed
        #: index in the kernels' rod rows of each rod's prescribed row (rod_loads)
        self.prescribed_rod_row = {r: int(rod_first[-1]) + r for r in range(len(self.rods))}
        #: the point of each lump, in the kernels' order (the water's samples, water_sampling.HostNodes)
        self.lump_points = [x[4] for x in flat_lumps]
        counts = np.array([int(row[7]) + 1 for row in rod_rows], np.int64).reshape(len(rod_rows))
        rod_sample = (m + n + np.cumsum(counts) - counts).astype(np.int64)
        water = (WaterSamples.zeros(m + n + int(counts.sum())) if env.water is not None else None)
        return RigidData(
            np.array([o.flags for o in self.objects], np.int64).reshape(n),
            np.asarray(object_dof, np.int64).reshape(n),
            np.array([o.parent for o in self.objects], np.int64).reshape(n),
            np.array([o.anchor for o in self.objects], float).reshape(n, 3),
            np.array([o.frame0 for o in self.objects], float).reshape(n, 9),
            np.zeros((n, PIN_FIELDS)), core, lump_first,
            np.array([x[0] for x in flat_lumps], float).reshape(m, 3),
            np.array([x[1] for x in flat_lumps], float).reshape(m),
            np.array([x[2] for x in flat_lumps], float).reshape(m, 3),
            np.array([x[3] for x in flat_lumps], float).reshape(m), rod_first,
            np.array(rod_rows, float).reshape(len(rod_rows), ROD_FIELDS),
            (env.water_density, env.gravity, env.seabed_z if np.isfinite(env.seabed_z) else -1e30,
             env.seabed_stiffness, env.seabed_damping), np.zeros((n, 6)), water, rod_sample)

    def water_sample_positions(self, rigid: RigidData, positions: np.ndarray) -> None:
        """The prescribed rods' nodes (rows past ``rod_first[-1]``) into the samples' ``positions`` [m]."""
        for r, rod in enumerate(self.rods):
            start = int(rigid.rod_sample[self.prescribed_rod_row[r]])
            nodes = rod.node_positions()
            positions[start:start + nodes.shape[0]] = nodes

    def water_host_entries(self, n_line_vertices: int) -> np.ndarray:
        """The entry of MoorDyn's node list of the host's kinematics (``ExternalWaveKinSet``) at each water
        sample of the objects: a lump its point's, a body core its body's (after the ground body), −1 for the
        rods' nodes (MoorDyn-C 2.7 lists no rod nodes)."""
        n_points = len(self.points)
        lumps = [n_line_vertices + i for i in self.lump_points]
        cores = [n_line_vertices + n_points + 1 + o.index if o.kind == "body" else -1 for o in self.objects]
        return np.array(lumps + cores, np.int64)

    def _external(self, spec: ObjectSpec, core_row) -> None:
        target = {"body": self.bodies, "rod": self.rods, "point": self.points}[spec.kind][spec.index]
        loads = self._ext.pop((spec.kind, target.id), None)
        if loads is not None:
            core_row[22:25], core_row[25:28], core_row[28:31] = loads[0], loads[1], loads[2]
            core_row[31] = 1.0 if loads[3] else 0.0

    def check_external_loads_used(self) -> None:
        """Refuse EXTERNAL LOADS on objects without unknowns (after :meth:`rigid_data`)."""
        for kind, ident in self._ext:
            raise UnsupportedFeatureError(f"EXTERNAL LOADS on a {kind} that is not free", self.model.path, None,
                                          "EXTERNAL LOADS", f"{kind} {ident}")


def carried_point_drag(point, water_density: float, water_velocity) -> np.ndarray:
    """The drag on a point carried by a prescribed (Coupled or Fixed) body, on the relative velocity,
    ½ρ CdA |U − v| (U − v) [N] (part of its GetPointForce, as in MoorDyn).

    Parameters
    ----------
    point : SystemPoint
        With its current velocity v [m/s].
    water_density : float
        ρ [kg/m³].
    water_velocity : array (3,)
        U at the point [m/s].
    """
    if point.cda <= 0.0:
        return np.zeros(3)
    w = np.asarray(water_velocity, dtype=float) - point.velocity
    return 0.5 * water_density * point.cda * float(np.linalg.norm(w)) * w


def carried_point_inertia(point, water_density: float) -> np.ndarray:
    """The inertia of a point carried by a prescribed body, −(m + ρ V Ca) a [N] with its current acceleration a
    [m/s²] (MoorDyn adds it to the body's force, not to the point's GetPointForce; no fluid inertia)."""
    return -(point.mass + water_density * point.volume * point.ca) * point.acceleration
