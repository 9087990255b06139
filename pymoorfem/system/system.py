"""A mooring system in MoorDyn's nouns: lines, points and bodies, solved as one implicit system.

:meth:`System.from_model` turns a parsed MoorDyn file into finite-element lines, points and bodies
(:mod:`pymoorfem.system.build`), lays out their unknowns (:class:`~pymoorfem.system.dofmap.DofMap`) and
poses them as one implicit problem (:class:`~pymoorfem.system.problem.Problem`): every line node and every
free point is an unknown of the same generalised-α Newton; the coupled objects are driven by the host
through MoorDyn's coupling contract.

Segment tensions (``GetLineNodeTen``, ``GetLineFairTen``) are the axial force of the continuous field
averaged over each MoorDyn segment, combined as MoorDyn combines its segment tensions; end forces
(``FairTen``/``AnchTen`` channels, the coupling force f) are support reactions.

Coupling semantics (MoorDyn-C v2, reference §1.5)
-------------------------------------------------
* Coupled DOFs: every Coupled body (6: x, y, z, roll, pitch, yaw), then every coupled point (3), each
  group in file order (:class:`~pymoorfem.system.dofmap.CoupledLayout`).
* ``init(x, xd)``: coupled objects are placed at x; the static equilibrium is solved
  (:mod:`pymoorfem.system.statics`: Newton from the analytic catenary of each line, compression-resisting
  warm starts for lines that start slack and straight, an implicit dynamic relaxation when Newton fails);
  ``TmaxIC 0`` or ``dtIC 0`` means no IC, as in MoorDyn (2.7.2 runs its IC loop for no time then: free
  bodies and rods stay where the file puts them, md_BdyExtLdDmpg): the lines start from their initial
  shapes (catenaries, or straight); time is reset to 0.
* ``step(x, xd, dt)``: x is the state at the start of the interval, moved linearly with xd over it; the
  acceleration is (xd − xd_prev)/dt; the system's time advances by dt; the coupling step
  is integrated in as many equal implicit steps as the estimated error of the line-end forces asks for
  (``pmf_time_tol``, :mod:`pymoorfem.system.step_control`), or in equal fixed steps no longer than the
  internal step h (:mod:`pymoorfem.system.time_step`: the file's pmf_dt or the host's SetDt/SetCFL; one
  step per call with ``pmf_time_tol`` 0 and no h); reeled lines get the length of the end
  of each internal step (:mod:`pymoorfem.system.line_properties`). dt ≤ 0 returns the current forces
  without integrating.
* f is the load the mooring applies on the host's objects in the global frame: for a coupled point the
  reactions of its line ends plus its own weight, buoyancy and constant force; for a body the force and
  the moment about its reference point of its attached points' loads.

Seabed contact damping is phased in over ``pmf_seabed_smoothing`` (1 mm) of penetration, which keeps
Newton from cycling between contact states (physics notes).
"""
from __future__ import annotations

import functools
import logging
import math

import numpy as np

from ..errors import ConvergenceError, NaNError, ParameterError
from ..io.model import Model, PointKind
from ..physics.cable_stack import CableStack
from ..solvers.generalised_alpha import GeneralisedAlpha, State, advance
from .bodies import RigidLayout, SystemRod
from .bending import cantilevered_ends, conveyed_pressures, rotating_clamps
from .build import SystemBody, SystemLine, SystemPoint, build
from .dofmap import CoupledKind, CoupledLayout, DofMap
from .problem import Border, Problem
from .step_control import StepControl, force_difference
from .rigid_motion import RigidMotion
from . import object_forces, snapshot, statics, time_step
from .line_properties import LineProperties
from .line_results import LineResults
from .run_settings import RunSettings, file_time_scheme
from .coupled_motion import CoupledMotion
from .coupled_step import CoupledStep
from .end_forces import END_FORCES_NON_FINITE, END_FORCES_OK, EndForces
from .sanity import check_results, check_step, non_finite_lines
from .water import host_sets_kinematics
from .water_sampling import HostNodes, WaterSampler

__all__ = ["System", "SystemLine", "SystemPoint", "SystemBody"]

log = logging.getLogger(__name__)

#: Σ of a vector (ndarray.sum without its Python-level wrapper)
_sum = np.add.reduce


class System(LineResults, CoupledMotion, RunSettings):
    """A MoorDyn mooring system solved with finite-strain finite elements.

    Build it with :meth:`from_model` (or :meth:`from_file`), then :meth:`init` and :meth:`step`.
    """

    @classmethod
    def from_file(cls, path) -> "System":
        from ..io.moordyn_input import read
        return cls.from_model(read(path))

    @classmethod
    def from_model(cls, model: Model) -> "System":
        return cls(model)

    def __init__(self, model: Model):
        self.model = model
        opts = model.options
        self.order = opts.pmf_order
        self.elements_per_segment = opts.pmf_elements_per_segment
        self.rho_inf = opts.pmf_rho_inf
        objects = build(model)
        self.environment = objects.environment
        self.bodies: list[SystemBody] = objects.bodies
        #: the file's points, then the rod-end points lines are attached to (not MoorDyn's points)
        self.points: list[SystemPoint] = objects.points
        self.n_file_points = objects.n_file_points
        self.rods: list[SystemRod] = objects.rods
        self.lines: list[SystemLine] = objects.lines
        #: line ends with bending stiffness on rod ends: cantilevered along the rods' axes (system/bending.py)
        self.cantilevers = cantilevered_ends(self)
        self.layout = RigidLayout(model, self.bodies, self.rods, self.points, self.environment,
                                  clamped_rods=frozenset(c.rod for c in self.cantilevers))
        #: MoorDyn's coupled DOFs (order, names, file values)
        self.coupled = CoupledLayout.from_model(model)
        self.n_coupled_dof = self.coupled.n_dof
        self._coupled_bodies = [self.bodies[o.index] for o in self.coupled.of_kind(CoupledKind.BODY)]
        self._coupled_rods = [self.rods[o.index] for o in self.coupled.of_kind(CoupledKind.ROD)]
        self._coupled_points = [self.points[o.index] for o in self.coupled.of_kind(CoupledKind.POINT)]
        self._coupled_slices = {kind: [slice(o.offset, o.offset + o.used) for o in self.coupled.of_kind(kind)]
                                for kind in CoupledKind}
        self._coupled_index = {(o.kind.value, o.index): o for o in self.coupled.objects}
        #: the coupled points' values: x[_points_offset:] as rows of 3, in the order of _coupled_points
        #: (they come after the bodies and rods, :class:`~pymoorfem.system.dofmap.CoupledLayout`)
        self._points_offset = self.n_coupled_dof - 3 * len(self._coupled_points)
        if [sl.start for sl in self._coupled_slices[CoupledKind.POINT]] != list(range(self._points_offset,
                                                                                    self.n_coupled_dof, 3)):
            raise AssertionError("the coupled points' values are not the last of the coupled vector")
        #: points on a prescribed body or rod (their kinematics follow it)
        self._body_point_indices = [(i, p) for i, p in enumerate(self.points)
                                    if p.kind is PointKind.BODY and self.layout.carrier[i] is None]
        self._body_points = [p for _, p in self._body_point_indices]
        self.dofmap = DofMap([sl.n_dof for sl in self.lines], [(sl.point_a, sl.point_b) for sl in self.lines],
                             [p.kind is PointKind.FREE for p in self.points], carriers=self.layout.carrier,
                             object_sizes=self.layout.sizes)
        self.problem = self._problem()
        self.water = self._water_sampler()
        self.motion = RigidMotion(self)
        #: run-time lengths, reeling rates and EA of the lines (MoorDyn's winch)
        self.line_properties = LineProperties(self.lines, self.problem.stack)
        #: the internal step [s] (0: one implicit step per coupling step; :mod:`pymoorfem.system.time_step`)
        self.internal_dt = time_step.file_dt(opts, self.lines)
        #: the time scheme the file or the host asked for (pymoorfem integrates with generalised-α)
        self.time_scheme = file_time_scheme(opts)
        self.n_unknowns = self.dofmap.n
        self.free = self.problem.free
        self.integrator = GeneralisedAlpha(self.rho_inf, rtol=opts.pmf_newton_tol, max_iterations=opts.pmf_newton_maxit)
        #: the choice of the sub-steps of a coupling step (pmf_time_tol; :mod:`pymoorfem.system.step_control`)
        self.step_control = StepControl(opts.pmf_time_tol)
        self._point_loads = np.array([p.constant_load(self.environment) for p in self.points]).reshape(-1, 3)
        self._direct_ends = None if (self.bodies or self.rods) else self._ends_from_coupled()
        # where each coupled point's and body's load goes in f
        self._f_points = np.array([self.points.index(p) for p in self._coupled_points], dtype=np.int64)
        self._f_rows = np.array([o.offset + c for o in self.coupled.of_kind(CoupledKind.POINT) for c in range(3)],
                                dtype=np.int64)
        #: f as entries of the points' net forces (flattened), when only points are coupled and they
        #: take every coupled DOF (else None): then the end forces' compiled summary makes f
        f_from_net = None
        if not (self._coupled_bodies or self._coupled_rods):
            take = np.full(self.n_coupled_dof, -1, dtype=np.int64)
            take[self._f_rows] = (3 * self._f_points[:, None] + np.arange(3)).ravel()
            f_from_net = take if np.all(take >= 0) else None
        self._coupled_forces = None
        self._incidence = np.zeros((len(self.points), len(self.dofmap.end_slots)))
        for k, (_, pi) in enumerate(self.dofmap.end_slots):
            self._incidence[pi, k] = 1.0
        self._end_forces = EndForces(self.dofmap.end_rows, [pi for _, pi in self.dofmap.end_slots], self._point_loads,
                                     self._axial_stiffness(), f_from_net)
        #: whether the system has objects whose loads follow the lines' (decided once: a system of lines
        #: between fixed and coupled points skips them at every step)
        self._has_objects = bool(self.bodies or self.rods or len(self.dofmap.free_points) or self._body_points
                                 or self.motion.any)
        self._has_pins = any(spec.pinned for spec in self.layout.objects)
        #: the coupling step in one compiled call, for a system that suits it (else None)
        self._coupled_step = CoupledStep(self) if CoupledStep.suits(self) else None
        self.time = 0.0
        self.initialized = False
        self.newton_iterations = 0
        self.static_iterations = 0
        n = self.n_coupled_dof
        self._xd_prev = np.zeros(n)
        # before Init the coupled objects sit where the file puts them and the lines on their initial
        # shapes, so that every getter answers
        self._set_coupled(0.0, self.coupled.start(), np.zeros(n), np.zeros(n))
        self.update_objects(0.0)
        q = self.initial_guess()
        self.state = State(0.0, q, np.zeros(self.n_unknowns), np.zeros(self.n_unknowns), self._frames0())
        self._hold(self.state, 0.0)
        self._refresh_forces()

    def _problem(self) -> Problem:
        d = self.dofmap
        rigid = self.layout.rigid_data(d.object_dof)
        self.layout.check_external_loads_used()
        stack = (CableStack([sl.cable for sl in self.lines]) if self.lines
                 else CableStack.empty(self.order, self.environment.current))
        frames = np.array([o.frame0 for o in self.layout.objects], float).reshape(-1, 9)
        clamps = rotating_clamps(self, self.cantilevers, stack, frames)
        border = Border(d.slaved_dof, d.slaved_object, rigid=rigid, slaved_offset=d.slaved_offset, clamps=clamps)
        conveyed_pressures(self, stack)
        element_load, step_tolerance = self._problem_scales()
        return Problem(stack, d.prescribed_index, border, element_load=element_load, step_tolerance=step_tolerance)

    def _problem_scales(self) -> tuple[float, float]:
        """The force floor (the load on one element) [N] and the Newton step tolerance (1e-6 of an
        element) [m] of the lines as they are."""
        step_tolerance = min([1e-6 * sl.unstretched_length / sl.cable.basis.mesh.n_elements
                              for sl in self.lines] + [1e-6])
        element_load = max([float(np.linalg.norm(sl.cable.body_force_per_length)) * sl.unstretched_length
                            / sl.cable.basis.mesh.n_elements for sl in self.lines] + [1.0])
        return element_load, step_tolerance

    def _water_sampler(self) -> WaterSampler | None:
        """The sampler of the water's motion (None when only a steady profile moves the water)."""
        env = self.environment
        if env.water is None:
            return None
        host = None
        objects = self.problem.border.rigid.water
        if host_sets_kinematics(self.model.water):
            host = HostNodes([sl.n_nodes for sl in self.lines], [sl.nodes_per_segment for sl in self.lines],
                             len(self.points), len(self.bodies), self.layout.water_host_entries,
                             0 if objects is None else objects.elevation.size)
        # the rigid objects' samples: their lumps, body cores and rod nodes (pymoorfem.kernels.rigid)
        return WaterSampler(env.water, self.problem.stack.water.nodes, objects, host)

    def _sample_water(self, state: State, t: float, dt: float = 0.0) -> None:
        """The water's motion at t [s], at the lines' nodes and the rigid objects' samples of ``state`` moved
        on by dt·v (the prescribed rods at their nodes)."""
        if self.water is None:
            return
        nl = self.problem.stack.n_dof
        q = state.q + dt * state.v
        objects = self.problem.rigid_sample_points(q)
        if objects is None:
            objects = np.zeros((0, 3))
        else:
            self.layout.water_sample_positions(self.problem.border.rigid, objects)
        self.water.sample(t, q[:nl].reshape(-1, 3), objects)

    # ------------------------------------------------------------------ the host's water kinematics
    def external_wave_kin_init(self) -> int:
        """MoorDyn's ExternalWaveKinInit: the number of nodes of the host's kinematics (0 unless the model
        takes them: WaveKin 1, WaterKin SEASTATE)."""
        host = self.water.host if self.water is not None else None
        return 0 if host is None else host.n

    def external_wave_kin_coordinates(self) -> np.ndarray:
        """The current positions of MoorDyn's node list for the host's kinematics, (n, 3) [m]: every line's
        nodes 0…N, every point, the ground body (the origin), every body."""
        if self.external_wave_kin_init() == 0:
            return np.zeros((0, 3))
        parts = [self.line_positions(i) for i in range(len(self.lines))]
        parts.append(np.array([p.position for p in self.points]).reshape(-1, 3))
        parts.append(np.zeros((1, 3)))
        parts.append(np.array([b.pose[:3] for b in self.bodies]).reshape(-1, 3))
        return np.concatenate(parts)

    def external_wave_kin_set(self, velocity, acceleration, t: float) -> None:
        """MoorDyn's ExternalWaveKinSet: the host's U and dU/dt at the node list (n × 3 each), held until set
        again."""
        if self.external_wave_kin_init() == 0:
            raise ParameterError("external wave kinematics", 0,
                                 "a model that takes the host's kinematics (WaveKin 1 or WaterKin SEASTATE)")
        self.water.host.values.set(velocity, acceleration, t)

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
        self.update_objects(0.0)
        zero = np.zeros(self.n_unknowns)
        q0, compressed = statics.starting_positions(self)
        state = State(0.0, q0, zero.copy(), zero.copy(), self._frames0())
        self._hold(state, 0.0)
        opts = self.model.options
        if solve_static and (self.lines or self.motion.any) and min(float(opts["TmaxIC"]), float(opts["dtIC"])) > 0:
            result = statics.equilibrium(self, state.q, compressed)
            self.static_iterations = result.iterations
            state.q = result.q
            if state.frames is not None:
                self.problem.border.rigid.frames[:] = state.frames
                state.frames = self.problem.fold_rotations(state.q)
            self._hold(state, 0.0)
        state.internal = self.problem.static_internal(state.q)   # viscoelastic ropes at rest
        self._slow_lengths = np.array([sl.unstretched_length for sl in self.lines], dtype=float)
        if self.motion.any:
            state.a = self._initial_accelerations(state)
        self.state = state
        self.time = 0.0
        self.initialized = True
        self.problem.forget()
        self._sample_water(state, 0.0)
        self._refresh_forces()
        self.step_control.start(self._reactions)
        check_results(self)

    def _initial_accelerations(self, state) -> np.ndarray:
        """The accelerations that balance the state at rest of its rates (M a = −R(q, v, 0)) on the free
        unknowns, the held ones as they are: a consistent start for the generalised-α scheme."""
        self.motion.set_static_pins(state.t, moving=True)
        self.problem._set_frames(state)
        a = state.a.copy()
        free = self.free
        a[free] = 0.0
        R = self.problem.residual(state.q, state.v, a, (0.0, 0.0, 1.0))
        R[~free] = 0.0
        try:
            da = self.problem.solve(-R)
        except np.linalg.LinAlgError:
            return state.a
        a[free] += da[free]
        self.problem.forget()
        return a

    def initial_guess(self) -> np.ndarray:
        """Lines on the analytic elastic catenary between their end points, straight where there is none;
        free points and objects where the file puts them (:func:`pymoorfem.system.statics.starting_positions`)."""
        return statics.starting_positions(self)[0]

    def step(self, x, xd, dt: float) -> np.ndarray:
        """MoorDyn_Step: advance by dt with the coupled state moving from x with velocity xd; returns f."""
        if not self.initialized:
            raise ParameterError("system", "not initialised", "Init to be called before Step")
        return self.step_motion(self.coupled_motion(x, xd), dt)

    def step_motion(self, motion: np.ndarray, dt: float) -> np.ndarray:
        """:meth:`step` with the coupled motion a block of :meth:`coupled_motion` (x and xd in its first two
        rows; the block becomes the system's: its third row receives the acceleration (ẋ − ẋ_prev)/dt)."""
        if not self.initialized:
            raise ParameterError("system", "not initialised", "Init to be called before Step")
        compiled = self._coupled_step
        if compiled is not None and 0.0 < dt < math.inf and compiled.due(self, dt):
            f = compiled.step(self, motion, dt)   # the whole step in one compiled call (the checks below too)
            if f is not None:
                return f
        else:
            # a NaN or an infinity (or values beyond 1e308)
            if not math.isfinite(_sum(motion[0]) + _sum(motion[1])):
                raise NaNError("non-finite coupled state passed to Step", time=self.time)
            check_step(dt, self.internal_dt)
            if not (dt > 0):
                return self.forces()
            self._set_coupled_step(motion, dt)
            self._integrate(dt)
        t = self.time = self._t_start + dt
        self.state.t = t
        self._xd_prev = motion[1]   # (the block's row: nothing writes into it)
        self.update_objects(t)
        f = self._refresh_forces(observe=True)
        if f is None:
            f = self.forces()
            suspect = not (self._ends_plausible and math.isfinite(_sum(f)))
        else:   # the compiled summary checked f too
            f = f.copy()
            suspect = not self._ends_plausible
        if suspect:
            check_results(self)   # names what is wrong (a sum that overflows passes it)
        return f

    def _integrate(self, dt: float) -> None:
        """Integrate a coupling step of dt [s] in the steps the error control chooses, or in fixed steps,
        beside the control's shadow run when one is under way (:mod:`pymoorfem.system.step_control`).

        The shadow steps with the problem's :meth:`~pymoorfem.system.problem.Problem.twin` (a workspace,
        kept factors and predictor of its own): the run's own steps are those it takes without any
        estimate, bit for bit, and each keeps its factors from one coupling step to the next."""
        control = self.step_control
        fixed = not control.enabled or self.internal_dt > 0
        if fixed:
            n = max(1, math.ceil(dt / self.internal_dt - 1e-9)) if self.internal_dt > 0 else 1
        else:
            n = control.substeps
        if self.line_properties.reeling:   # the lengths follow the steps taken: no shadow run beside them
            control.shadow = None
        elif control.shadow_due(fixed):
            control.start_shadow(self.state, n)
            self.problem.twin().forget()   # a window starts afresh (as a restored one does)
        control.count()
        start = self.state
        if control.shadow is not None:
            shadow = self._shadow_step(dt, fixed)
        main = self._substeps(start, dt, n)
        if control.shadow is None:
            return
        twin = self.problem.twin()
        rows = self.dofmap.end_rows
        difference = force_difference(self.problem.end_residual(main)[rows], twin.end_residual(shadow)[rows])
        self.newton_iterations += self._shadow_iterations
        if control.compare(shadow, difference) and control.end_window(n, fixed):
            self.state = shadow
            self.problem.forget()

    def _shadow_step(self, dt: float, fixed: bool):
        """The shadow run's coupling step of dt [s] (its state), with the problem's twin; None, and the
        window abandoned, when its Newton fails (the estimate is a by-product: it never stops the run)."""
        control = self.step_control
        try:
            shadow = self._substeps(control.shadow, dt, control.shadow_substeps, self.problem.twin())
        except (ConvergenceError, NaNError) as exc:
            log.info("t = %.6g s: the error estimate's shadow run stopped (%s); the run goes on without it",
                     self.time, exc)
            control.abandon(fixed)
            self.problem.twin().forget()
            return None
        self._shadow_iterations = self.newton_iterations
        return shadow

    def _substeps(self, start: State, dt: float, n: int, problem: Problem | None = None) -> State:
        """Integrate a coupling step of dt [s] from ``start`` in n equal steps (halved where Newton fails,
        :func:`advance`; the held values of the last are those at start.t + dt up to rounding) with
        ``problem`` (the system's own by default); sets and returns the state, sets the Newton
        iterations."""
        integrator = self.integrator
        one = self._implicit_step if problem is None else functools.partial(self._implicit_step, problem=problem)
        state, iterations, h = start, 0, dt / n
        for _ in range(n):   # equal steps, so that the factors of the Newton matrix are kept between them
            if self.line_properties.reeling:
                self.line_properties.reel(h)   # the lengths at the end of this internal step
                self._lines_changed(refresh=False)
            state = advance(one, state, h, integrator)
            iterations += integrator.last_iterations
        state.t = start.t + dt
        self.state = state
        self.newton_iterations = iterations
        return state

    def _implicit_step(self, state: State, step: float, problem: Problem | None = None) -> State:
        """One implicit step of ``step`` [s] from ``state`` with ``problem`` (the system's own by default):
        the pins of pinned objects and the water's motion (where the system has them), the held values at
        its end, the problem's step."""
        integrator = self.integrator
        if problem is None:
            problem = self.problem
        if self._has_pins:
            self.motion.set_pins(state.t, step, integrator)
        if self.water is not None:
            balance = (1.0 - integrator.alpha_f) * step   # the water at the step's balance time
            self._sample_water(state, state.t + balance, balance)
        t, ends = state.t + step, self._direct_ends
        held = (self._held_at(t) if ends is None   # (:meth:`_step_held_at`, without the call)
                else ends.held_at(self._x_start, self._xd, self._acc, t - self._t_start))
        return problem.step(integrator, state, step, held)

    # ------------------------------------------------------------------ results
    def _refresh_forces(self, observe: bool = False):
        """End reactions of every line at the current state (and their magnitudes: with ``observe``, after
        a coupling step, they widen the step control's range), then point, body and rod loads. Returns f
        when the compiled summary made it (a system whose coupled objects are points), else None."""
        R_end = self.problem.end_residual(self.state)
        e = self._end_forces
        block = np.empty(e.size)
        status = e.compute(R_end, block, *(self.step_control.bounds_to_widen() if observe else (None, None)))
        return self._take_end_forces(block, status)

    def _take_end_forces(self, block: np.ndarray, status: int):
        """The end forces, the points' net forces and f from a block of :class:`EndForces` and its status
        (:meth:`_refresh_forces`); f or None as there."""
        e = self._end_forces
        n_end, n_net, n_ends = 3 * e.n_ends, e.n_net, e.n_ends
        ends = block[:n_end]
        if status == END_FORCES_NON_FINITE and not np.isfinite(ends).all():
            raise non_finite_lines(self, ends)
        #: whether the end forces (and f) are finite and within their limits (else :func:`check_results`
        #: names the line)
        self._ends_plausible = status == END_FORCES_OK
        self._reactions = ends.reshape(-1, 2, 3)
        self._net_forces = net = block[n_end:n_end + n_net].reshape(-1, 3)
        #: |f| of every line end (line 0 end A, line 0 end B, …) [N]
        self._end_magnitudes = block[n_end + n_net:n_end + n_net + n_ends]
        for sp, f in zip(self.points, net):
            sp.net_force = f
        if self._has_objects:
            object_forces.refresh_object_forces(self)
        self._coupled_forces = block[n_end + n_net + n_ends:] if e.n_coupled else None
        return self._coupled_forces

    def object_mass_matrix(self, kind: str, index: int) -> np.ndarray:
        """The mass matrix with added mass of body or rod ``index`` about its reference point in world axes
        (6×6) [kg, kg·m, kg·m²] (:func:`pymoorfem.system.object_forces.object_mass_matrix`)."""
        return object_forces.object_mass_matrix(self, kind, index)

    def static_residual(self, q=None) -> np.ndarray:
        """The residual of the static problem at positions ``q`` (default: the current state) [N]: zero on the
        free unknowns at equilibrium, the support reactions on the held ones (see :meth:`force_scale`)."""
        return self.problem.static_residual(self.state.q if q is None else q)

    def force_scale(self, R) -> float:
        """The size of the forces in play in a residual R: its largest support reaction, or the weight of one
        element [N]."""
        return self.problem.force_scale(R)

    @property
    def end_force_magnitudes(self) -> np.ndarray:
        """|f| of every line's force on its end points at the current state (line 0 end A, line 0 end B,
        …) [N]: the norms of :attr:`end_reactions`, made with them (do not write into it)."""
        return self._end_magnitudes

    def forces(self) -> np.ndarray:
        """f: the loads on the coupled objects, in MoorDyn's coupled-DOF order [N, N·m]."""
        if self._coupled_forces is not None:   # (made with the end forces when only points are coupled)
            return self._coupled_forces.copy()
        if not (self._coupled_bodies or self._coupled_rods):
            f = np.zeros(self.n_coupled_dof)
            f[self._f_rows] = self._net_forces[self._f_points].ravel()
            return f
        return self.coupled.pack([b.force for b in self._coupled_bodies] + [r.force for r in self._coupled_rods]
                                 + [p.net_force for p in self._coupled_points])

    # ------------------------------------------------------------------ state
    def serialize(self) -> bytes:
        """The whole dynamic state as bytes (:func:`pymoorfem.system.snapshot.serialize`)."""
        return snapshot.serialize(self)

    def deserialize(self, data: bytes):
        """Restore a state :meth:`serialize` wrote, bit for bit (:func:`pymoorfem.system.snapshot.deserialize`)."""
        snapshot.deserialize(self, data)
