"""A mooring system in MoorDyn's nouns: lines, points and bodies, solved as one implicit system.

``System.from_model`` turns a parsed MoorDyn file (:class:`pymoorfem.io.model.Model`) into finite-element
lines, points and bodies, and validates what the model supports. The whole system (every line node and
every free point) is one set of unknowns advanced by generalised-α with Newton; the coupled objects
are driven by the host through MoorDyn's coupling contract.

Mapping of MoorDyn's line discretisation
-----------------------------------------
A line of NumSegs = N segments becomes N·k finite elements of order p (k = ``pmf_elements_per_segment``,
default 1; p = ``pmf_order``, default 2), on a straight stress-free reference of the unstretched length.
MoorDyn's node i (0…N) is the finite-element vertex i·k, so node queries return the same points
along the line as MoorDyn's. Segment tensions (``GetLineNodeTen``, ``GetLineFairTen``) are the axial
force of the continuous field at the middle of each MoorDyn segment, combined exactly as MoorDyn
combines its segment tensions; end forces (``FairTen``/``AnchTen`` channels, the coupling force f)
are support reactions.

Coupling semantics (MoorDyn-C v2, reference §1.5)
-------------------------------------------------
* Coupled DOFs: every Coupled body (6: x, y, z, roll, pitch, yaw), then every coupled point (3),
  each group in file order (rods are not supported).
* ``init(x, xd)``: coupled objects are placed at x; the static equilibrium is solved by Newton
  (from the analytic catenary of each line; an implicit dynamic relaxation takes over when Newton
  fails, e.g. for slack lines); ``TmaxIC 0`` means no IC, as in MoorDyn: the lines start from their
  initial shapes (catenaries, or straight); time is reset to 0.
* ``step(x, xd, dt)``: x is the state at the start of the interval, moved linearly with xd over it;
  the acceleration is (xd − xd_prev)/dt; the system's time advances by dt; internal steps are
  min(pmf_dt, remaining) (one step per call by default: the scheme is implicit). dt ≤ 0 returns the
  current forces without integrating.
* f is the load the mooring applies on the host's objects in the global frame: for a coupled point
  the reactions of its line ends plus its own weight, buoyancy and constant force; for a body the
  force and the moment about its reference point of its attached points' loads.

Seabed contact damping is phased in over ``pmf_seabed_smoothing`` (1 mm) of penetration, which keeps
Newton from cycling between contact states (physics notes).
"""
from __future__ import annotations

import io
import logging
import struct
from dataclasses import dataclass, field

import numpy as np

from ..errors import ConvergenceError, InputError, NaNError, ParameterError, UnsupportedFeatureError
from ..fem.banded import (band_constrain, band_factor_nopivot, band_factor_pivot, band_get,
                         band_substitute)
from ..fem.basis import LineBasis
from ..fem.mesh import Mesh1D
from ..physics import lumped
from ..io import features
from ..io.model import (AttachmentKind, BodyKind, DampingKind, Model, PointKind, StiffnessKind)
from ..io.options import Material
from ..physics.cable import Cable, CableStack
from ..physics.catenary import catenary_positions
from ..physics.environment import CurrentProfile, Environment
from ..physics.materials import (MaterialLaw, MoorDynLinear, SaintVenantKirchhoff, Tabulated,
                                axial_force)
from ..physics.reference_curves import straight
from ..physics.rigid import attached_point_kinematics, rotation
from ..physics.section import LineSection
from ..solvers.generalised_alpha import GeneralisedAlpha, State
from ..solvers.newton import NewtonOptions, damped_newton
from .dofmap import CoupledLayout
from .problem import CompiledStackStep, FreePoints

__all__ = ["System", "SystemLine", "SystemPoint", "SystemBody"]

log = logging.getLogger(__name__)


@dataclass
class SystemBody:
    """A body: Coupled (pose from the host) or Fixed (pose from the file)."""

    id: int
    kind: BodyKind
    pose: np.ndarray            # (6,) [m, rad]
    rates: np.ndarray           # (6,) [m/s, rad/s]
    accelerations: np.ndarray   # (6,)
    dof: int | None = None      # offset in the coupled vector
    force: np.ndarray = field(default_factory=lambda: np.zeros(6))


@dataclass
class SystemPoint:
    """A point: fixed, coupled, free (unknown), or fixed to a body."""

    id: int
    kind: PointKind
    position: np.ndarray        # global [m] (for BODY points: the body-frame offset is ``offset``)
    mass: float
    volume: float
    force_const: np.ndarray
    cda: float
    ca: float
    body: int | None = None
    offset: np.ndarray | None = None
    dof: int | None = None      # coupled-vector offset (COUPLED)
    unknown: int | None = None  # offset in the system unknowns (FREE)
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))
    acceleration: np.ndarray = field(default_factory=lambda: np.zeros(3))
    attached: list = field(default_factory=list)   # (line index, end 0|1)
    net_force: np.ndarray = field(default_factory=lambda: np.zeros(3))


@dataclass
class SystemLine:
    """A line: its cable, its two end points and its place in the system unknowns."""

    id: int
    cable: Cable
    n_segments: int
    point_a: int                # index into System.points
    point_b: int
    offset: int                 # first unknown
    nodes_per_segment: int      # vertex stride k·p
    unstretched_length: float

    @property
    def n_nodes(self) -> int:
        return self.cable.n_nodes

    @property
    def n_dof(self) -> int:
        return self.cable.n_dof


class System:
    """A MoorDyn mooring system solved with finite-strain finite elements.

    Build it with :meth:`from_model` (or :meth:`from_file`), then :meth:`init` and :meth:`step`.
    """

    # ------------------------------------------------------------------ building
    @classmethod
    def from_file(cls, path) -> "System":
        from ..io.moordyn_input import read
        return cls.from_model(read(path))

    @classmethod
    def from_model(cls, model: Model) -> "System":
        unsupported = features.unsupported_features(model)
        if unsupported:
            first = unsupported[0]
            if len(unsupported) > 1:
                names = "; ".join(f"{u.feature} (line {u.line})" for u in unsupported)
                raise UnsupportedFeatureError(first.feature, path=first.path, line=first.line, field=first.field,
                                              detail=f"{len(unsupported)} unsupported features: {names}")
            raise first
        return cls(model)

    def __init__(self, model: Model):
        self.model = model
        opts = model.options
        self.order = opts.pmf_order
        self.elements_per_segment = opts.pmf_elements_per_segment
        self.material_choice = opts.pmf_material
        self.rho_inf = opts.pmf_rho_inf
        self.newton_rtol = opts.pmf_newton_tol
        self.newton_maxit = opts.pmf_newton_maxit
        self.internal_dt = opts.pmf_dt
        depth = float(opts["WtrDpth"])
        deepest = max([-p.position[2] for p in model.points if p.kind in (PointKind.FIXED, PointKind.COUPLED,
                                                                           PointKind.FREE)] + [0.0])
        if depth < deepest:
            if depth > 0:
                log.warning("%s: WtrDpth = %g m raised to the deepest point, %g m (as MoorDyn does)",
                            model.path, depth, deepest)
            depth = deepest
        current = CurrentProfile.still()
        if model.current_profile is not None and int(opts["Currents"]) in (1, 3):
            cp = model.current_profile
            current = CurrentProfile(np.asarray(cp.z), np.column_stack([cp.ux, cp.uy, cp.uz]))
        self.environment = Environment(gravity=float(opts["g"]), water_density=float(opts["rho"]),
                                       depth=depth if depth > 0 else np.inf,
                                       seabed_stiffness=float(opts["kBot"]), seabed_damping=float(opts["cBot"]),
                                       seabed_smoothing=opts.pmf_seabed_smoothing, current=current,
                                       seabed_friction=float(opts["FrictionCoefficient"]),
                                       seabed_friction_damping=float(opts["FricDamp"]))
        self._build_bodies()
        self._build_points()
        self._coupled_bodies = [b for b in self.bodies if b.dof is not None]
        self._coupled_points = [p for p in self.points if p.kind is PointKind.COUPLED]
        self._body_points = [p for p in self.points if p.kind is PointKind.BODY]
        self._build_lines()
        #: MoorDyn's coupled DOFs (order, names, file values)
        self.coupled = CoupledLayout.from_model(model)
        self.n_coupled_dof = self.coupled.n_dof
        self.integrator = GeneralisedAlpha(self.rho_inf, rtol=self.newton_rtol, max_iterations=self.newton_maxit)
        self.time = 0.0
        self.initialized = False
        self._xd_prev = np.zeros(self.n_coupled_dof)
        self._x_start = np.zeros(self.n_coupled_dof)
        self._xd = np.zeros(self.n_coupled_dof)
        self._acc = np.zeros(self.n_coupled_dof)
        self._t_start = 0.0
        self.newton_iterations = 0
        # before Init the coupled objects sit where the file puts them and the lines on their initial
        # shapes, so that every getter answers
        self._set_coupled(0.0, self.file_coupled_state(), np.zeros(self.n_coupled_dof), np.zeros(self.n_coupled_dof))
        q = self.initial_guess()
        zero = np.zeros(self.n_unknowns)
        self.prescribe(0.0, q, zero.copy(), zero.copy())
        self.state = State(0.0, q, np.zeros(self.n_unknowns), np.zeros(self.n_unknowns))
        self._refresh_forces()

    def _build_bodies(self):
        self.bodies: list[SystemBody] = []
        dof = 0
        for b in self.model.bodies:
            pose = np.array(list(b.position) + list(b.angles_rad), dtype=float)
            body = SystemBody(b.id, b.kind, pose, np.zeros(6), np.zeros(6))
            if b.kind is BodyKind.COUPLED:
                body.dof = dof
                dof += 6
            elif b.kind is not BodyKind.FIXED:
                raise UnsupportedFeatureError(f"{b.kind.value} body", self.model.path, b.line)
            self.bodies.append(body)
        self._n_body_dof = dof

    def _build_points(self):
        self.points: list[SystemPoint] = []
        dof = self._n_body_dof
        unknown = 0
        for p in self.model.points:
            sp = SystemPoint(p.id, p.kind, np.array(p.position, dtype=float), p.mass, p.volume,
                             np.array(p.force, dtype=float), p.cda, p.ca)
            if p.kind is PointKind.COUPLED:
                sp.dof = dof
                dof += 3
            elif p.kind is PointKind.BODY:
                if p.body_id is None or not (1 <= p.body_id <= len(self.bodies)):
                    raise InputError(f"point {p.id} is attached to body {p.body_id}, which does not exist",
                                     self.model.path, p.line, "Attachment")
                sp.body = p.body_id - 1
                sp.offset = np.array(p.position, dtype=float)
                body = self.bodies[sp.body]
                sp.position, _, _ = attached_point_kinematics(body.pose, body.rates, body.accelerations, sp.offset)
            elif p.kind is PointKind.FREE:
                sp.unknown = -1  # assigned after the lines
            elif p.kind is not PointKind.FIXED:
                raise UnsupportedFeatureError(f"{p.kind.value} point", self.model.path, p.line)
            self.points.append(sp)

    def _section(self, lt, n_segments, length) -> LineSection:
        ea = lt.ea
        if lt.ba.kind is DampingKind.CRITICAL_FRACTION:
            # MoorDyn: BA = ζ·(L/N)·√(EA·m), per segment of the MoorDyn discretisation
            ba = lt.ba.zeta * (length / n_segments) * np.sqrt(ea.value * lt.mass_per_length)
        elif lt.ba.kind is DampingKind.CONSTANT:
            ba = lt.ba.value
        else:
            raise UnsupportedFeatureError(f"{lt.ba.kind.value} BA", self.model.path, lt.line, "BA/-zeta")
        if ea.kind is StiffnessKind.CURVE:
            material = Tabulated(ea.curve.x, ea.curve.y, ba)
        elif ea.kind is StiffnessKind.CONSTANT:
            material = (SaintVenantKirchhoff(ea.value, ba) if self.material_choice is Material.SVK
                        else MoorDynLinear(ea.value, ba))
        else:
            raise UnsupportedFeatureError(f"{ea.kind.value} EA", self.model.path, lt.line, "EA")
        return LineSection(lt.diameter, lt.mass_per_length, material, cd=lt.cd, cdax=lt.cdax, ca=lt.ca,
                           caax=lt.caax)

    def _build_lines(self):
        self.lines: list[SystemLine] = []
        offset = 0
        p = self.order
        k = self.elements_per_segment
        for ln in self.model.lines:
            ends = []
            for end, name in ((ln.end_a, "AttachA"), (ln.end_b, "AttachB")):
                if end.kind is not AttachmentKind.POINT:
                    raise UnsupportedFeatureError("line attached to a rod end", self.model.path, ln.line, name)
                if not (1 <= end.id <= len(self.points)):
                    raise InputError(f"line {ln.id} refers to point {end.id}, which does not exist",
                                     self.model.path, ln.line, name)
                ends.append(end.id - 1)
            A = self.points[ends[0]].position
            B = self.points[ends[1]].position
            L = ln.unstretched_length
            if not (L > 0):
                raise InputError(f"unstretched length {L} must be positive", self.model.path, ln.line, "UnstrLen")
            if ln.n_segments < 1:
                raise InputError(f"NumSegs {ln.n_segments} must be >= 1", self.model.path, ln.line, "NumSegs")
            direction = B - A if np.linalg.norm(B - A) > 0 else np.array([1.0, 0.0, 0.0])
            mesh = Mesh1D.uniform(L, ln.n_segments * k, p)
            basis = LineBasis.build(mesh, straight(A, A + direction, L))
            # MoorDyn's friction damping acts per node, i.e. per segment length L/N
            cable = Cable(basis, self._section(ln.line_type, ln.n_segments, L), self.environment,
                          friction_length=L / ln.n_segments)
            sl = SystemLine(ln.id, cable, ln.n_segments, ends[0], ends[1], offset, k * p, L)
            self.points[ends[0]].attached.append((len(self.lines), 0))
            self.points[ends[1]].attached.append((len(self.lines), 1))
            self.lines.append(sl)
            offset += cable.n_dof
        self._n_line_dof = offset
        for sp in self.points:
            if sp.kind is PointKind.FREE:
                sp.unknown = offset
                offset += 3
        self.n_unknowns = offset
        # which unknowns are free (line interiors, free points) and which are slaved or prescribed
        self.free = np.zeros(offset, dtype=bool)
        for sl in self.lines:
            self.free[sl.offset + 3:sl.offset + sl.n_dof - 3] = True
        for sp in self.points:
            if sp.kind is PointKind.FREE:
                self.free[sp.unknown:sp.unknown + 3] = True
        self._free_points = [i for i, sp in enumerate(self.points) if sp.kind is PointKind.FREE]
        self._constrained_index = np.flatnonzero(~self.free)
        self.free_index = np.flatnonzero(self.free)
        self.stack = CableStack([sl.cable for sl in self.lines])
        g, rho = self.environment.gravity, self.environment.water_density
        # each point's own constant load: its constant force plus buoyancy minus weight [N]
        self._point_loads = [sp.force_const + np.array([0.0, 0.0, (rho * sp.volume - sp.mass) * g])
                             for sp in self.points]
        self._end_R = np.zeros(self.stack.n_dof)
        self._solver = _SystemLinearAlgebra(self)
        self.step_tolerance = min([1e-6 * sl.unstretched_length / sl.cable.basis.mesh.n_elements
                                   for sl in self.lines] + [1e-6])
        self._element_load = max([float(np.linalg.norm(sl.cable.body_force_per_length)) * sl.unstretched_length
                                  / sl.cable.basis.mesh.n_elements for sl in self.lines] + [1.0])
        # every line end in unknown order, with the point it follows
        self._end_slots = [(sl.offset + (0 if end == 0 else sl.n_dof - 3), pi)
                           for sl in self.lines for end, pi in ((0, sl.point_a), (1, sl.point_b))]
        self._end_rows = np.array([r + c for r, _ in self._end_slots for c in range(3)], dtype=np.int64)
        # the line ends that follow a fixed, coupled or body point (prescribed) and those that move with
        # a free point (slaved to its unknowns)
        self._prescribed_slots = [(dof, pi) for dof, pi in self._end_slots
                                  if self.points[pi].kind is not PointKind.FREE]
        # which line ends load which point: net point force = constant load + incidence @ end forces
        self._incidence = np.zeros((len(self.points), len(self._end_slots)))
        for k, (_, pi) in enumerate(self._end_slots):
            self._incidence[pi, k] = 1.0
        self._point_loads = np.array(self._point_loads).reshape(len(self.points), 3)
        # without bodies a line end is either fixed or follows a coupled DOF directly
        self._slot_coupled = None
        if not self.bodies:
            fixed = np.zeros(3 * len(self._prescribed_slots))
            rows, dofs = [], []
            for k, (_, pi) in enumerate(self._prescribed_slots):
                sp = self.points[pi]
                if sp.kind is PointKind.COUPLED:
                    rows += [3 * k + c for c in range(3)]
                    dofs += [sp.dof + c for c in range(3)]
                else:
                    fixed[3 * k:3 * k + 3] = sp.position
            self._slot_fixed = fixed
            self._slot_zero = np.zeros_like(fixed)
            self._slot_coupled = (np.array(rows, dtype=np.int64), np.array(dofs, dtype=np.int64))
        #: with no free point the unknowns are the lines' alone and a step is one compiled call
        #: (``GeneralisedAlpha`` hands it over); otherwise the Python loop with the condensed solve
        prescribed_index = np.array([dof + c for dof, _ in self._prescribed_slots for c in range(3)],
                                    dtype=np.int64)
        fp_index = {pi: k for k, pi in enumerate(self._free_points)}
        slaves = [(dof, fp_index[pi]) for dof, pi in self._end_slots if pi in fp_index]
        properties = np.zeros((len(self._free_points), 5))
        for k, pi in enumerate(self._free_points):
            sp = self.points[pi]
            properties[k] = [sp.mass + rho * sp.volume * sp.ca, *self._point_loads[pi], 0.5 * rho * sp.cda]
        points = FreePoints(np.array([d for d, _ in slaves], dtype=np.int64),
                            np.array([k for _, k in slaves], dtype=np.int64), properties)
        #: a step is one compiled call (``GeneralisedAlpha`` hands it over); set it to None for the
        #: integrator's Python loop over :meth:`linearize`/:meth:`factorize`/:meth:`substitute`
        self._compiled = CompiledStackStep(self.stack, [dof + c for dof, _ in self._end_slots for c in range(3)],
                                           prescribed_index, self.free_index, self._prescribed_ends,
                                           self._element_load, self.step_tolerance, points)
        self.compiled_step = self._compiled.step

    # ------------------------------------------------------------------ coupled kinematics
    def file_coupled_state(self) -> np.ndarray:
        """The coupled DOFs as the input file places them (bodies' poses, then coupled points)."""
        return self.coupled.start()

    def _set_coupled(self, t0, x, xd, acc):
        self._t_start = t0
        self._x_start = np.array(x, dtype=float)
        self._xd = np.array(xd, dtype=float)
        self._acc = np.array(acc, dtype=float)

    def _coupled_at(self, t):
        tau = t - self._t_start
        return self._x_start + self._xd * tau, self._xd, self._acc

    def _update_objects(self, t):
        """Poses of coupled bodies, positions of coupled and body points at time t.

        The objects' arrays are views into the coupled vectors of this call (never written in place)."""
        x, xd, acc = self._coupled_at(t)
        for b in self._coupled_bodies:
            b.pose = x[b.dof:b.dof + 6]
            b.rates = xd[b.dof:b.dof + 6]
            b.accelerations = acc[b.dof:b.dof + 6]
        for p in self._coupled_points:
            p.position = x[p.dof:p.dof + 3]
            p.velocity = xd[p.dof:p.dof + 3]
            p.acceleration = acc[p.dof:p.dof + 3]
        for p in self._body_points:
            b = self.bodies[p.body]
            p.position, p.velocity, p.acceleration = attached_point_kinematics(
                b.pose, b.rates, b.accelerations, p.offset)

    # ------------------------------------------------------------------ problem protocol
    def _prescribed_ends(self, t):
        """Positions, velocities and accelerations of every line end at t, in unknown order."""
        if self._slot_coupled is not None:  # no bodies: fixed ends, and ends on coupled points
            x, xd, acc = self._coupled_at(t)
            i, k = self._slot_coupled
            q, v, a = self._slot_fixed.copy(), self._slot_zero.copy(), self._slot_zero.copy()
            q[i], v[i], a[i] = x[k], xd[k], acc[k]
            return q, v, a
        self._update_objects(t)
        pts = [self.points[pi] for _, pi in self._prescribed_slots]
        if not pts:
            return np.zeros(0), np.zeros(0), np.zeros(0)
        return (np.concatenate([p.position for p in pts]), np.concatenate([p.velocity for p in pts]),
                np.concatenate([p.acceleration for p in pts]))

    def prescribe(self, t, q, v, a):
        """Line ends at fixed, coupled and body points follow them; ends at free points copy the point."""
        self._update_objects(t)
        for sl in self.lines:
            for end, pi in ((0, sl.point_a), (1, sl.point_b)):
                sp = self.points[pi]
                s = sl.offset + (0 if end == 0 else sl.n_dof - 3)
                if sp.kind is PointKind.FREE:
                    u = sp.unknown
                    q[s:s + 3] = q[u:u + 3]
                    v[s:s + 3] = v[u:u + 3]
                    a[s:s + 3] = a[u:u + 3]
                else:
                    q[s:s + 3] = sp.position
                    v[s:s + 3] = sp.velocity
                    a[s:s + 3] = sp.acceleration

    def linearize(self, t, q, v, a, cK, cC, cM, want_matrix=True):
        return self._solver.linearize(t, q, v, a, cK, cC, cM, want_matrix)

    def solve(self, J, rhs):
        return self._solver.solve(J, rhs)

    def factorize(self, J):
        return self._solver.factorize(J)

    def substitute(self, F, rhs):
        return self._solver.substitute(F, rhs)

    def force_scale(self, R) -> float:
        """Largest support reaction, or the load on one element [N]."""
        c = self._constrained_index
        if c.size:
            return max(self._element_load, float(np.max(np.abs(R[c]))))
        return self._element_load

    # ------------------------------------------------------------------ MoorDyn life cycle
    def init(self, x=None, xd=None, solve_static: bool = True):
        """Place the coupled objects at x (velocities xd) and find the static equilibrium; t = 0."""
        n = self.n_coupled_dof
        x = np.zeros(0) if x is None else np.asarray(x, dtype=float).ravel()
        xd = np.zeros(n) if xd is None else np.asarray(xd, dtype=float).ravel()
        if x.size != n or xd.size != n:
            raise ParameterError("x/xd", (x.size, xd.size), f"{n} coupled degrees of freedom each")
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(xd))):
            raise NaNError("non-finite coupled state passed to Init")
        self._set_coupled(0.0, x, xd, np.zeros(n))
        self._xd_prev = xd.copy()
        self._update_objects(0.0)
        q0 = self.initial_guess()
        zero = np.zeros(self.n_unknowns)
        if solve_static and float(self.model.options["TmaxIC"]) > 0.0:
            q = self._solve_static(q0)
        else:
            q = q0
            self.prescribe(0.0, q, zero.copy(), zero.copy())
        v = np.zeros(self.n_unknowns)
        a = np.zeros(self.n_unknowns)
        self.prescribe(0.0, q, v, a)
        self.state = State(0.0, q, v, a)
        self.time = 0.0
        self.initialized = True
        self._forget_factors()
        self._refresh_forces()

    def _forget_factors(self):
        """The compiled step's kept Jacobian factors belong to the run they came from."""
        if self._compiled is not None:
            self._compiled.reset()

    def _solve_static(self, q0):
        """Static equilibrium: damped Newton from the catenary guess; when that fails (slack or buoyant
        lines, whose tangent has no transverse stiffness), an implicit dynamic relaxation with the coupled
        objects held, up to TmaxIC, and Newton again from where it settled."""
        opts = NewtonOptions(rtol=1e-10, max_iterations=200)
        view = _StaticView(self)
        try:
            result = damped_newton(view, q0, opts)
            self.static_iterations = result.iterations
            return result.q
        except ConvergenceError as exc:
            log.info("%s: static Newton failed from the catenary guess (%s); relaxing dynamically",
                     self.model.path, exc)
        q = self._relax(q0)
        try:
            result = damped_newton(view, q, opts)
            self.static_iterations = result.iterations
            return result.q
        except ConvergenceError as exc:
            R, _ = self.linearize(0.0, q, np.zeros_like(q), np.zeros_like(q), 1.0, 0.0, 0.0)
            if np.max(np.abs(R[self.free])) <= 1e-3 * self.force_scale(R):
                log.warning("%s: static equilibrium found by dynamic relaxation only (residual %.2e N); "
                            "the line is slack where it rests on the seabed", self.model.path,
                            float(np.max(np.abs(R[self.free]))))
                self.static_iterations = -1
                return q
            raise ConvergenceError(f"{self.model.path}: no static equilibrium found (Newton and dynamic "
                                   f"relaxation failed; set TmaxIC 0 to start from the initial shape)",
                                   residual_history=exc.residual_history) from exc

    def _relax(self, q0):
        """Implicit dynamics from rest with the coupled objects held, steps of dtIC/4 up to TmaxIC [s]."""
        t_max = float(self.model.options["TmaxIC"]) or 120.0
        h = max(float(self.model.options["dtIC"]) / 4.0, 0.05)
        state = State(0.0, q0.copy(), np.zeros_like(q0), np.zeros_like(q0))
        self.prescribe(0.0, state.q, state.v, state.a)
        relax = GeneralisedAlpha(0.0, rtol=1e-6, max_iterations=self.newton_maxit)
        previous = np.inf
        t = 0.0
        while t < t_max:
            state = relax.advance(self, state, h)
            state.t = 0.0  # the coupled objects stay where they are
            t += h
            speed = float(np.max(np.abs(state.v[self.free]))) if np.any(self.free) else 0.0
            if speed < 1e-6 and previous < 1e-6:
                break
            previous = speed
        return state.q

    def initial_guess(self) -> np.ndarray:
        """Lines on the analytic elastic catenary between their end points (straight when that fails)."""
        q = np.zeros(self.n_unknowns)
        for sp in self.points:
            if sp.kind is PointKind.FREE:
                q[sp.unknown:sp.unknown + 3] = sp.position
        for sl in self.lines:
            pa, pb = self.points[sl.point_a].position, self.points[sl.point_b].position
            n = sl.n_nodes
            s = np.linspace(0.0, sl.unstretched_length, n)
            w = -sl.cable.body_force_per_length[2]
            pos = None
            if w > 0 and np.hypot(*(pb - pa)[:2]) > 1e-6 * sl.unstretched_length:
                try:
                    pos, _ = catenary_positions(pa, pb, sl.unstretched_length, w, sl.cable.section.material.ea, s,
                                                self.environment.seabed_z)
                except Exception as exc:
                    log.info("line %d: catenary guess failed (%s), starting straight", sl.id, exc)
            if pos is None:
                frac = s / s[-1]
                pos = pa[None, :] + frac[:, None] * (pb - pa)[None, :]
            q[sl.offset:sl.offset + sl.n_dof] = pos.ravel()
        return q

    def step(self, x, xd, dt: float) -> np.ndarray:
        """MoorDyn_Step: advance by dt with the coupled state moving from x with velocity xd; returns f."""
        if not self.initialized:
            raise ParameterError("system", "not initialised", "Init to be called before Step")
        n = self.n_coupled_dof
        x = np.asarray(x, dtype=float).ravel()
        xd = np.asarray(xd, dtype=float).ravel()
        if x.size != n or xd.size != n:
            raise ParameterError("x/xd", (x.size, xd.size), f"{n} coupled degrees of freedom each")
        if not np.isfinite(x).all() or not np.isfinite(xd).all():
            raise NaNError("non-finite coupled state passed to Step", time=self.time)
        if not (dt > 0):
            return self.forces()
        acc = (xd - self._xd_prev) / dt
        self._set_coupled(self.time, x, xd, acc)
        remaining = dt
        h_max = self.internal_dt if self.internal_dt > 0 else dt
        iterations = 0
        while remaining > 1e-12 * dt:
            h = min(h_max, remaining)
            if remaining - h < 1e-9 * dt:
                h = remaining
            self.state = self.integrator.advance(self, self.state, h)
            iterations += self.integrator.last_iterations
            remaining -= h
        self.newton_iterations = iterations
        self.time = self._t_start + dt
        self.state.t = self.time
        self._xd_prev = xd.copy()
        self._update_objects(self.time)
        self._refresh_forces()
        return self.forces()

    # ------------------------------------------------------------------ results
    def _refresh_forces(self):
        """End reactions of every line at the current state, then point and body loads."""
        s = self.state
        nl = self._n_line_dof
        if self._compiled is not None and self._compiled.end_state is s:  # the step computed them
            R = self._compiled.end_R
        else:
            R = self.stack.end_residual(s.q[:nl].reshape(-1, 3), s.v[:nl].reshape(-1, 3),
                                        s.a[:nl].reshape(-1, 3), self._end_R)
        # force of each line on its end points, (line, end, 3)
        ends = -R[self._end_rows]
        if not np.isfinite(ends).all():
            raise NaNError("non-finite line force", time=self.time)
        ends = ends.reshape(len(self.lines), 2, 3)
        self._reactions = ends
        net = self._point_loads + self._incidence @ ends.reshape(-1, 3)
        for sp, f in zip(self.points, net):
            sp.net_force = f
        rho = self.environment.water_density
        for sp in self._body_points:
            sp.net_force = sp.net_force - sp.mass * sp.acceleration
        for pi in self._free_points:
            sp = self.points[pi]
            u = sp.unknown
            sp.position = self.state.q[u:u + 3].copy()
            sp.velocity = self.state.v[u:u + 3].copy()
            sp.acceleration = self.state.a[u:u + 3].copy()
            if sp.cda > 0:
                w = self.environment.current.at([sp.position[2]])[0] - sp.velocity
                sp.net_force = sp.net_force + 0.5 * rho * sp.cda * np.linalg.norm(w) * w
        for k, b in enumerate(self.bodies):
            F = np.zeros(6)
            for sp in self._body_points:
                if sp.body == k:
                    F[:3] += sp.net_force
                    F[3:] += np.cross(sp.position - b.pose[:3], sp.net_force)
            b.force = F

    def forces(self) -> np.ndarray:
        """f: the loads on the coupled objects, in MoorDyn's coupled-DOF order [N, N·m]."""
        return self.coupled.pack([b.force for b in self._coupled_bodies] + [p.net_force for p in self._coupled_points])

    def line_positions(self, i: int) -> np.ndarray:
        """Positions of MoorDyn's nodes 0…N of line index i [m], shape (N+1, 3)."""
        sl = self.lines[i]
        x = self.state.q[sl.offset:sl.offset + sl.n_dof].reshape(-1, 3)
        return x[::sl.nodes_per_segment].copy()

    def line_velocities(self, i: int) -> np.ndarray:
        sl = self.lines[i]
        v = self.state.v[sl.offset:sl.offset + sl.n_dof].reshape(-1, 3)
        return v[::sl.nodes_per_segment].copy()

    def line_accelerations(self, i: int) -> np.ndarray:
        sl = self.lines[i]
        a = self.state.a[sl.offset:sl.offset + sl.n_dof].reshape(-1, 3)
        return a[::sl.nodes_per_segment].copy()

    def line_segment_tensions(self, i: int) -> np.ndarray:
        """Axial force vectors [N] of MoorDyn's segments 1…N of line index i, (N, 3): the mean of N t over
        the segment (its Gauss points), pointing from node j towards node j+1 (MoorDyn's T[j] + Td[j]).

        The mean along the segment, not a single point: the stretch at the middle of a quadratic element
        is the chord's, short of the curve's by (hκ)²/24, which is a few per cent of a chain's strain.
        """
        sl = self.lines[i]
        x = self.state.q[sl.offset:sl.offset + sl.n_dof].reshape(-1, 3)
        v = self.state.v[sl.offset:sl.offset + sl.n_dof].reshape(-1, 3)
        return sl.cable.segment_axial_forces(x, v, self.elements_per_segment)

    def line_node_tensions(self, i: int) -> np.ndarray:
        """MoorDyn's GetLineNodeTen for nodes 0…N: end segments at the ends, mean of the two inside."""
        T = self.line_segment_tensions(i)
        out = np.empty((T.shape[0] + 1, 3))
        out[0] = T[0]
        out[-1] = T[-1]
        out[1:-1] = 0.5 * (T[:-1] + T[1:])
        return out

    # MoorDyn's lumped per-node quantities (pymoorfem.physics.lumped), at the vertices that are its nodes
    def line_node_weights(self, i: int) -> np.ndarray:
        """GetLineNodeWeight: weight plus buoyancy of MoorDyn's node lumps [N], (N+1, 3)."""
        sl = self.lines[i]
        return lumped.node_weights(sl.cable.section, self.environment, sl.unstretched_length, sl.n_segments)

    def line_node_seabed_forces(self, i: int) -> np.ndarray:
        """GetLineNodeSeabedForce [N], (N+1, 3)."""
        sl = self.lines[i]
        return lumped.node_seabed_forces(sl.cable.section, self.environment, sl.unstretched_length,
                                         self.line_positions(i), self.line_velocities(i))

    def line_node_drag(self, i: int) -> np.ndarray:
        """GetLineNodeDrag [N], (N+1, 3)."""
        sl = self.lines[i]
        return lumped.node_drag(sl.cable.section, self.environment, self.line_positions(i),
                                self.line_velocities(i))

    def line_node_masses(self, i: int) -> np.ndarray:
        """GetLineNodeM: mass plus added mass of MoorDyn's node lumps [kg], (N+1, 3, 3)."""
        sl = self.lines[i]
        return lumped.node_masses(sl.cable.section, self.environment, sl.unstretched_length,
                                  self.line_positions(i))

    def line_node_forces(self, i: int) -> np.ndarray:
        """GetLineNodeForce [N], (N+1, 3): at the ends the line's force on its end points, inside
        the node lump's mass (with added mass) times its acceleration."""
        f = np.einsum("nij,nj->ni", self.line_node_masses(i), self.line_accelerations(i))
        f[0], f[-1] = self.line_end_forces(i)
        return f

    def line_end_forces(self, i: int) -> tuple[np.ndarray, np.ndarray]:
        """Force [N] of line index i on its end points A and B (support reactions)."""
        return self._reactions[i][0].copy(), self._reactions[i][1].copy()

    def fast_tensions(self, n_lines: int):
        """GetFASTtens: fairlead horizontal/vertical and anchor horizontal/vertical tension per line."""
        fh, fv, ah, av = [], [], [], []
        for i in range(n_lines):
            fa, fb = self._reactions[i]
            fh.append(float(np.hypot(fb[0], fb[1])))
            fv.append(float(fb[2]))
            ah.append(float(np.hypot(fa[0], fa[1])))
            av.append(float(fa[2]))
        return fh, fv, ah, av

    # ------------------------------------------------------------------ state
    def serialize(self) -> bytes:
        """The whole dynamic state as bytes (restores bit-identically with :meth:`deserialize`)."""
        s = self.state
        # a continuation from here must not depend on factors kept from earlier steps, so that it
        # repeats bit for bit after deserialize
        self._forget_factors()
        arrays = [np.array([self.time, self._t_start]), s.q, s.v, s.a, self._x_start, self._xd, self._acc,
                  self._xd_prev]
        buf = io.BytesIO()
        buf.write(b"PMFSTATE")
        buf.write(struct.pack("<QQ", self.n_unknowns, self.n_coupled_dof))
        for arr in arrays:
            buf.write(np.ascontiguousarray(arr, dtype="<f8").tobytes())
        return buf.getvalue()

    def deserialize(self, data: bytes):
        data = bytes(data)
        if data[:8] != b"PMFSTATE":
            raise ParameterError("state", data[:8], "bytes written by pymoorfem's Serialize")
        n, m = struct.unpack("<QQ", data[8:24])
        if n != self.n_unknowns or m != self.n_coupled_dof:
            raise ParameterError("state", (n, m), f"a state of this system ({self.n_unknowns}, {self.n_coupled_dof})")
        sizes = [2, n, n, n, m, m, m, m]
        flat = np.frombuffer(data[24:], dtype="<f8")
        if flat.size != sum(sizes):
            raise ParameterError("state", flat.size, f"{sum(sizes)} values")
        parts = np.split(flat.copy(), np.cumsum(sizes)[:-1])
        self.time, self._t_start = float(parts[0][0]), float(parts[0][1])
        self.state = State(self.time, parts[1], parts[2], parts[3])
        self._x_start, self._xd, self._acc, self._xd_prev = parts[4], parts[5], parts[6], parts[7]
        self.initialized = True
        self._forget_factors()
        self._update_objects(self.time)
        self._refresh_forces()


class _StaticView:
    """The static problem of the whole system for :func:`damped_newton`."""

    def __init__(self, system: System):
        self.s = system
        self.free = system.free
        self.conservative = system.environment.current.is_still
        self._zero = np.zeros(system.n_unknowns)

    def linearize(self, q, shift):
        return self.s.linearize(0.0, q, self._zero, self._zero, 1.0, 0.0, shift)

    def solve(self, J, rhs):
        return self.s.solve(J, rhs)

    def force_scale(self, R):
        return self.s.force_scale(R)

    def merit(self, q):
        if not self.conservative:
            return None
        e = 0.0
        for sl in self.s.lines:
            e += sl.cable.potential_energy(q[sl.offset:sl.offset + sl.n_dof].reshape(-1, 3))
        g = self.s.environment.gravity
        rho = self.s.environment.water_density
        for sp in self.s.points:
            if sp.kind is PointKind.FREE:
                x = q[sp.unknown:sp.unknown + 3]
                f = sp.force_const + np.array([0.0, 0.0, (rho * sp.volume - sp.mass) * g])
                e -= float(f @ x)
        return e


class _SystemLinearAlgebra:
    """Residual, Jacobian and the condensed solve of the whole system.

    The lines' unknowns are stacked into one block-banded matrix (one assembly, one banded LU for all
    lines); the unknowns of free points are condensed onto a small dense matrix (empty when there are
    none).
    """

    def __init__(self, system: System):
        self.s = system
        stack = system.stack
        nl = system._n_line_dof
        self.nl = nl
        self.kl = stack.bandwidth
        self.R = np.zeros(system.n_unknowns)
        self.R_lines = np.zeros(nl)
        self.mat = stack.new_matrix()
        self.work = stack.new_matrix()
        self.ipiv = np.zeros(nl, dtype=np.int64)
        self.not_interior = np.zeros(nl, dtype=bool)
        for sl in system.lines:
            self.not_interior[sl.offset:sl.offset + 3] = True
            self.not_interior[sl.offset + sl.n_dof - 3:sl.offset + sl.n_dof] = True
        self._zero = np.zeros(nl)
        fp_index = {pi: i for i, pi in enumerate(system._free_points)}
        # per line attached to free points: its boundary unknowns, the interior unknowns near them
        # (within a bandwidth: the only ones coupled to them) and the rows of the condensed matrix
        self.boundary = []
        for k, sl in enumerate(system.lines):
            ends = [(end, pi) for end, pi in ((0, sl.point_a), (1, sl.point_b))
                    if system.points[pi].kind is PointKind.FREE]
            if not ends:
                continue
            nd, o = sl.n_dof, sl.offset
            bdofs, near, rows = [], set(), []
            for end, pi in ends:
                local = range(3) if end == 0 else range(nd - 3, nd)
                bdofs += [o + d for d in local]
                lo, hi = (3, min(3 + self.kl, nd - 3)) if end == 0 else (max(nd - 3 - self.kl, 3), nd - 3)
                near.update(o + r for r in range(lo, hi))
                rows += [3 * fp_index[pi] + c for c in range(3)]
            self.boundary.append((k, np.array(bdofs, dtype=np.int64), np.array(sorted(near), dtype=np.int64),
                                  np.array(rows, dtype=np.int64)))
        self.point_jac = {}

    def linearize(self, t, q, v, a, cK, cC, cM, want_matrix=True):
        s = self.s
        nl = self.nl
        R = self.R
        s.stack.assemble(q[:nl].reshape(-1, 3), v[:nl].reshape(-1, 3), a[:nl].reshape(-1, 3), cK, cC, cM,
                         R=self.R_lines, ab=self.mat, want_matrix=want_matrix)
        R[:nl] = self.R_lines
        g = s.environment.gravity
        rho = s.environment.water_density
        for pi in s._free_points:
            sp = s.points[pi]
            u = sp.unknown
            Rp = np.zeros(3)
            for li, end in sp.attached:
                sl = s.lines[li]
                e = sl.offset + (0 if end == 0 else sl.n_dof - 3)
                Rp += R[e:e + 3]
                R[e:e + 3] = 0.0
            m_add = rho * sp.volume * sp.ca
            Rp += (sp.mass + m_add) * a[u:u + 3]
            Rp -= sp.force_const + np.array([0.0, 0.0, (rho * sp.volume - sp.mass) * g])
            Jp = cM * (sp.mass + m_add) * np.eye(3)
            if sp.cda > 0:
                ur = s.environment.current.at([q[u + 2]])[0] - v[u:u + 3]
                un = np.linalg.norm(ur)
                c = 0.5 * rho * sp.cda
                Rp -= c * un * ur
                D = c * (un * np.eye(3) + (np.outer(ur, ur) / un if un > 0 else 0.0))
                Jp += cC * D
            R[u:u + 3] = Rp
            self.point_jac[pi] = Jp
        return R, None

    def factorize(self, J=None):
        """LU factors of the lines' interior block and of the condensed free-point matrix."""
        s = self.s
        kl = self.kl
        K = self.mat
        W = self.work
        W[:, :] = K
        band_constrain(W, self._zero, self.not_interior, kl, kl)
        pivoted = False
        if band_factor_nopivot(W, kl, kl) != 0:
            W[:, :] = K
            band_constrain(W, self._zero, self.not_interior, kl, kl)
            if band_factor_pivot(W, kl, kl, self.ipiv) != 0:
                raise np.linalg.LinAlgError("singular line Jacobian")
            pivoted = True
        n_fp = len(s._free_points)
        A = np.zeros((3 * n_fp, 3 * n_fp))
        for i, pi in enumerate(s._free_points):
            A[3 * i:3 * i + 3, 3 * i:3 * i + 3] += self.point_jac[pi]
        coupling = []
        for k, bdofs, near, rows in self.boundary:
            KIB = band_get(K, kl, kl, near, bdofs)
            KBI = band_get(K, kl, kl, bdofs, near)
            KBB = band_get(K, kl, kl, bdofs, bdofs)
            Z = np.zeros((self.nl, bdofs.size))
            for c in range(bdofs.size):
                col = Z[:, c].copy()
                col[near] = -KIB[:, c]
                band_substitute(W, kl, kl, self.ipiv, pivoted, col)
                Z[:, c] = col
            A[np.ix_(rows, rows)] += KBB + KBI @ Z[near]
            coupling.append((Z, KBI))
        if n_fp:
            import scipy.linalg
            A = scipy.linalg.lu_factor(A)
        return pivoted, A, coupling

    def substitute(self, F, rhs):
        """J⁻¹ rhs from :meth:`factorize`'s factors (prescribed ends stay put)."""
        s = self.s
        pivoted, A, coupling = F
        dx = np.zeros(s.n_unknowns)
        y = rhs[:self.nl].copy()
        y[self.not_interior] = 0.0
        band_substitute(self.work, self.kl, self.kl, self.ipiv, pivoted, y)
        dx[:self.nl] = y
        if s._free_points:
            import scipy.linalg
            n_fp = len(s._free_points)
            b = np.zeros(3 * n_fp)
            for i, pi in enumerate(s._free_points):
                u = s.points[pi].unknown
                b[3 * i:3 * i + 3] = rhs[u:u + 3]
            for (k, bdofs, near, rows), (Z, KBI) in zip(self.boundary, coupling):
                b[rows] -= KBI @ y[near]
            dxp = scipy.linalg.lu_solve(A, b)
            for i, pi in enumerate(s._free_points):
                u = s.points[pi].unknown
                dx[u:u + 3] = dxp[3 * i:3 * i + 3]
            for (k, bdofs, near, rows), (Z, KBI) in zip(self.boundary, coupling):
                dB = dxp[rows]
                dx[:self.nl] += Z @ dB
                dx[bdofs] = dB
        return dx

    def solve(self, J, rhs):
        return self.substitute(self.factorize(J), rhs)
