"""The implicit problem of a mooring system: its residual, its tangent, the condensation of the border of
object unknowns, and THE generalised-α Newton step, compiled whole (in C: ``pymoorfem/kernels/step.c``,
one call per step).

Unknowns (:class:`pymoorfem.system.dofmap.DofMap`): the stacked nodal positions of the lines (one banded
block per line), then a border of object unknowns (3 per free point). Line ends are *held*: either
prescribed (they follow a fixed, coupled or body point; their values at the end of a step are given as
data) or slaved to an object (they move with a free point). The Newton matrix of the lines with their
ends held is factorised once (banded LU); each object's unknowns are then coupled to it through the
Schur complement of the slaved ends, a small dense matrix (:mod:`pymoorfem.system.border`).

A step (``newton_alpha_step`` of step.c) is the generalised-α method of Chung & Hulbert (1993):

* predictor: the Newmark update from a guessed end-of-step acceleration, extrapolated from a_n and up to
  three accelerations before it, of steps of the same Δt (cubic after three: step.h), a_n when there is none;
* the balance is enforced at q_{n+1−αf}, v_{n+1−αf}, a_{n+1−αm} by Newton on q_{n+1}, with the combined
  Jacobian (1 − αf)K + (1 − αf)γ/(βΔt) C + (1 − αm)/(βΔt²) M;
* simplified Newton: the factors of the first iterate (or of an earlier step of the same Δt) are kept
  while the residual contracts by 10 per correction, refreshed otherwise; a correction that does not
  reduce the residual is halved (up to ``max_backtracks`` times), which carries Newton over the kinks
  of tension-only laws and seabed contact;
* stopping rule: the residual of the free unknowns is within rtol·(force scale) + atol; or, right
  after a correction from fresh factors that is below ``step_tolerance`` and ten times smaller than
  the one before, Newton is quadratic and what is left is of the order of its square; or, with kept
  factors contracting linearly by θ ≤ 0.1, the corrections still to come sum to θ/(1 − θ)·|R|
  (Hairer & Wanner IV.8), within the tolerance.

The same kernels give the static Newton its residual, tangent and solve (:class:`Problem`). The C structs
the kernels read point into the arrays of the :class:`CableStack`, of the :class:`Border` and of the
problem's :class:`~pymoorfem.system.border.Workspace`; they are built once per problem, and a step passes
only the pointers of its states, held values and loads.
"""
from __future__ import annotations

import copy
import operator

import numpy as np

from ..errors import ConvergenceError, NaNError
from ..kernels import ffi, fill, lib
from ..physics.cable_stack import CableStack
from ..solvers.generalised_alpha import GeneralisedAlpha, State
from ..physics.rigid import rotation_matrix
from .kernel_values import HeldValues, IndexedValues, Lines, NodalLoads, doubles
from .border import OWN_ROTATION, OWN_TRANSLATION, Border, Workspace, border_struct, workspace_struct

__all__ = ["Problem", "StaticView", "Border", "HeldValues", "NodalLoads", "Lines"]

#: status codes of a step (step.h)
OK, NOT_CONVERGED, NON_FINITE, SINGULAR = lib.STEP_OK, lib.STEP_NOT_CONVERGED, lib.STEP_NON_FINITE, lib.STEP_SINGULAR


def _rotation_starts(border: Border):
    """(object, first rotation unknown) of every object that owns a rotation."""
    rigid = border.rigid
    return [(p, int(u) + (3 if f & OWN_TRANSLATION else 0)) for p, (f, u) in enumerate(zip(rigid.flags, rigid.dof))
            if f & OWN_ROTATION]


def _rotation_unknowns(border: Border) -> np.ndarray:
    return np.array([u + c for _, u in _rotation_starts(border) for c in range(3)], dtype=np.int64)


def _orthonormal(R: np.ndarray) -> np.ndarray:
    """The rotation nearest to R (removes the round-off that products of rotations accumulate)."""
    u, _, vt = np.linalg.svd(R)
    return u @ vt


#: the integrator's settings a step's scheme is made of (:meth:`Problem._scheme`), as one tuple
_scheme_settings = operator.attrgetter("alpha_m", "alpha_f", "gamma", "beta", "rtol", "atol", "max_iterations",
                                       "max_backtracks", "reuse_jacobian")


# ---------------------------------------------------------------------------------- the Python face
class Problem:
    """The cables of a :class:`CableStack` and the objects of a :class:`Border`, as one implicit problem.

    Parameters
    ----------
    stack : CableStack
    prescribed : array of int
        The line unknowns given as data at each step (3 per line end on a fixed, coupled or body point).
    border : Border or None
        The free objects and the line ends slaved to them.
    loaded : array of int
        The free line unknowns that carry an applied force (a line's force end).
    element_load : float
        The force floor of the residual test [N] (the weight of one element).
    step_tolerance : float
        Correction size that ends a quadratically converging Newton [m].
    """

    def __init__(self, stack: CableStack, prescribed, border: Border | None = None, loaded=(),
                 element_load: float = 1.0, step_tolerance: float = 0.0):
        self.stack = stack
        self.lines = Lines(stack.mesh, stack.sections, stack.water, stack.bandwidth)
        self.border = border if border is not None else Border.empty()
        nl = stack.n_dof
        self.n = nl + self.border.n_border
        self.prescribed = np.ascontiguousarray(prescribed, dtype=np.int64)
        self.loaded = np.asarray(loaded, dtype=np.int64)
        self.work = Workspace.allocate(stack.new_matrix(), stack.new_matrix(), self.n, nl, self.border)
        held = self.work.held
        held[self.prescribed] = True
        for s in self.border.slaved_dof:
            held[s:s + 3] = True
        self.free = np.ones(self.n, dtype=bool)
        self.free[:nl] = ~held
        self.free_index = np.flatnonzero(self.free).astype(np.int64)
        self.constrained_index = np.flatnonzero(~self.free)
        self.element_load = float(element_load)
        self.step_tolerance = float(step_tolerance)
        #: border unknowns that are rotation increments (folded into the frames after each step)
        self.rotation_index = _rotation_unknowns(self.border)
        self._rotating = bool(self.rotation_index.size)
        self._no_loads = NodalLoads(self.loaded, np.zeros(self.loaded.size))
        self._kept = None     # (dt, αm, αf, pivoted) of the factors held in work.factors
        # ((dt, αm, αf), a_{n+1}, ((a_n, its pointer), (a_{n−1}, …), (a_{n−2}, …)) as far as known) of the last step
        self._last = None
        #: the state whose end reactions ``work.R_end`` holds
        self.end_state = None
        self._twin = None     # :meth:`twin`, made when first asked for
        self._bind()

    def _bind(self):
        """The C structs of the problem, built once: they point into the stack's, the border's and the
        workspace's arrays, which ``self._keep`` holds."""
        self._keep = [self.stack.kernel]
        self._c_problem = ffi.new("ImplicitProblem *")
        self._c_problem.lines = self.stack.kernel.lines
        self._c_border = border_struct(self.border, self.stack.n_dof, self.n, self._keep)
        self._c_problem.border = self._c_border
        fill(self._c_problem, self._keep, n_free=self.free_index.size, free_index=self.free_index)
        self._bind_workspace()
        self._bind_step()

    def _bind_step(self):
        """The C structs a step fills (its states, result, scheme, held values and loads)."""
        self._c_states = ffi.new("StepStates *")
        #: what :meth:`step_coupled` reports (its ``step`` is every step's result)
        self.coupled_result = ffi.new("CoupledResult *")
        self._c_result = ffi.addressof(self.coupled_result, "step")
        self._c_scheme = ffi.new("Scheme *")
        self._scheme_key = None
        self._held_values = IndexedValues("HeldValues", self.n)
        self._loads = IndexedValues("NodalLoads", self.n)
        self._no_loads_values = IndexedValues("NodalLoads", self.n)
        self._no_loads_values.loads(self._no_loads)
        self._recent = {}     # id → (array, pointer): state vectors met before
        self._older = {}
        #: (q, v, a, their pointers) of the state the last step ended in (the next step starts there)
        self._end_pointers = (None, None, None, None, None, None)
        self._pending = None   # (key, predictor history) of the step under way

    def twin(self) -> "Problem":
        """The same lines and objects with a workspace of their own: their own kept factors, predictor
        and end reactions, so that the steps taken with the twin (the error control's shadow run) never
        change a step of this problem, nor its factors. Made once and kept, with this problem's Newton
        scales; :meth:`forget` forgets both.

        The twin shares the data of the lines and objects (the C structs point into the same arrays):
        what a step sets there before it reads it (the objects' frames and pins, the water's motion, the
        materials' internal variables) is set again by each problem's own step."""
        twin = self._twin
        if twin is None:
            twin = copy.copy(self)
            twin._twin = None
            twin.work = Workspace(*(np.array(a, copy=True, order="K") for a in self.work))
            twin._c_problem = ffi.new("ImplicitProblem *", self._c_problem[0])   # lines, border, free unknowns
            twin._bind_workspace()
            twin._bind_step()
            twin.forget()
            self._twin = twin
        twin.element_load, twin.step_tolerance = self.element_load, self.step_tolerance
        return twin

    def _bind_workspace(self):
        self._work_keep = []
        self._c_work = workspace_struct(self.work, self._work_keep)
        self._c_problem.work = self._c_work

    def _pointer(self, values, name: str = "state"):
        """A pointer to the n float64 of a state vector; those of the last step's end and of the vectors
        met before are known already."""
        ends = self._end_pointers
        if values is ends[0]:
            return ends[3]
        if values is ends[1]:
            return ends[4]
        if values is ends[2]:
            return ends[5]
        key = id(values)
        hit = self._recent.get(key) or self._older.get(key)
        if hit is not None and hit[0] is values:
            return hit[1]
        pointer = doubles(values, self.n, name)
        self._remember(((values, pointer),))
        return pointer

    def _remember(self, pointers):
        """Remember the (array, pointer) pairs of state vectors (those of the last steps: two generations
        of at most 12)."""
        if len(self._recent) >= 12:
            self._older, self._recent = self._recent, {}
        recent = self._recent
        for array, pointer in pointers:
            recent[id(array)] = (array, pointer)

    def _scheme(self, integrator: GeneralisedAlpha):
        """The C struct of the integrator's scheme, filled again when a setting changed."""
        key = (_scheme_settings(integrator), self.step_tolerance, self.element_load)
        if key != self._scheme_key:
            scheme = integrator.scheme(self.step_tolerance, self.element_load)
            for name, value in zip(scheme._fields, scheme):
                setattr(self._c_scheme, name, value)
            self._scheme_key = key
        return self._c_scheme

    def _loads_struct(self, loads: NodalLoads | None):
        return self._no_loads_values.struct if loads is None else self._loads.loads(loads)

    @property
    def counts(self) -> np.ndarray:
        """Factorisations and residual evaluations since construction, the :meth:`twin`'s included (for
        benchmarks)."""
        return self.work.counts if self._twin is None else self.work.counts + self._twin.work.counts

    def forget(self):
        """Forget the factors and accelerations kept from earlier steps, the :meth:`twin`'s too (after a
        jump of the state, and when a state is saved or restored, so that a continuation repeats bit for
        bit)."""
        self._kept = None
        self._last = None
        self.end_state = None
        if self._twin is not None:
            self._twin.forget()

    # ------------------------------------------------------------------ dynamics
    def step(self, integrator: GeneralisedAlpha, state: State, dt: float, held: HeldValues,
             loads: NodalLoads | None = None) -> State:
        """One generalised-α step of ``dt`` [s] from ``state``; ``held`` gives the prescribed unknowns
        at t + dt, ``loads`` the applied forces at t + (1 − αf) dt. Sets ``integrator.last_iterations``.
        Raises ConvergenceError, NaNError or numpy.linalg.LinAlgError (singular Jacobian)."""
        dt = float(dt)
        if self._rotating:
            self._set_frames(state)
        kept, kept_pivoted, q1, v1, a1 = self._begin_step(integrator, state, dt)
        has_state = self.stack.has_state
        if has_state:
            self.use_internal(state)
            self.stack.kernel.relaxation_step = (1.0 - integrator.alpha_f) * dt
        loads_struct = self._no_loads_values.struct if loads is None else self._loads.loads(loads)
        status = lib.newton_alpha_step(self._c_problem, self._scheme(integrator), dt, self._held_values.held(held),
                                       loads_struct, self._c_states, kept, kept_pivoted, self._c_result)
        internal = self._commit_internal(integrator, dt, state, q1, v1, a1, status == OK) if has_state else None
        return self._end_step(status, integrator, state, dt, internal)

    def step_coupled(self, integrator: GeneralisedAlpha, state: State, dt: float, system, motion, xd_prev,
                     s: float, forces) -> State:
        """:meth:`step` of a problem without rotating objects or internal variables whose held values are
        those of line ends on fixed and coupled points, in one compiled call with the coupled motion
        (``coupled_step`` of ``pymoorfem/kernels/coupled_step.c``): ``system`` the C struct
        ``CoupledSystem`` of this problem, ``motion`` a pointer to the host's (3, n) block (x₀, ẋ; the
        acceleration is written into its third row), ``xd_prev`` to ẋ of the coupling step before,
        ``s`` [s] the time of the held values after the start of the coupling step, ``forces`` to the
        block of the end forces (:class:`pymoorfem.system.end_forces.EndForces`), which ``coupled_result``
        reports on. Raises as :meth:`step`; returns None, having done nothing, when the motion is not
        finite."""
        self._scheme(integrator)   # (``system`` points to it)
        kept, kept_pivoted = self._begin_step(integrator, state, dt)[:2]
        result = self.coupled_result
        status = lib.coupled_step(system, motion, xd_prev, dt, s, self._c_states, kept, kept_pivoted, result, forces)
        if not result.motion_finite:
            return None
        return self._end_step(status, integrator, state, dt, None)

    def _begin_step(self, integrator: GeneralisedAlpha, state: State, dt: float):
        """The C struct of a step's states (``self._c_states``) from ``state`` and the predictor's history,
        with new arrays for the end state; returns (kept factors usable, pivoted, q1, v1, a1)."""
        if self.work.history.size < integrator.max_iterations + 1:
            self.work = self.work._replace(history=np.zeros(integrator.max_iterations + 1))
            self._bind_workspace()
        key = (dt, integrator.alpha_m, integrator.alpha_f)
        held_factors = self._kept
        kept = integrator.reuse_jacobian and held_factors is not None and held_factors[0] == key
        states, n = self._c_states, self.n
        q, v, a = state.q, state.v, state.a
        ends = self._end_pointers   # the step from where the last one ended: its pointers are known
        if q is ends[0] and v is ends[1] and a is ends[2]:
            a_pointer = ends[5]
            states.q, states.v, states.a = ends[3], ends[4], a_pointer
        else:
            pointer = self._pointer
            a_pointer = pointer(a)
            states.q, states.v, states.a = pointer(q), pointer(v), a_pointer
        last = self._last
        # a_{n+1} extrapolated from a_n and up to three accelerations before it, of steps of the same Δt that
        # ended here (step.h)
        before = last[2] if last is not None and last[0] == key and a is last[1] else ()   # ((a, pointer), …)
        states.n_before = len(before)
        for k, (_, a_k) in enumerate(before):
            states.a_before[k] = a_k
        block = np.empty((3, n))
        q1, v1, a1 = block[0], block[1], block[2]   # (indexing: cheaper than unpacking the rows)
        q1_pointer = ffi.from_buffer("double[]", block)
        v1_pointer, a1_pointer = q1_pointer + n, q1_pointer + 2 * n
        states.q_end, states.v_end, states.a_end = q1_pointer, v1_pointer, a1_pointer
        self._end_pointers = (q1, v1, a1, q1_pointer, v1_pointer, a1_pointer)
        self._pending = (key, ((a, a_pointer),) + before[:2])
        return kept, kept and held_factors[1], q1, v1, a1

    def _end_step(self, status: int, integrator: GeneralisedAlpha, state: State, dt: float, internal) -> State:
        """The end state of a step :meth:`_begin_step` began, with the factors and the accelerations kept
        for the next; raises as :meth:`step` when it failed."""
        result = self._c_result
        key, history = self._pending
        self._kept = (key, bool(result.pivoted)) if result.factors_held else None
        integrator.last_iterations = int(result.iterations)
        t1 = state.t + dt
        if status == OK:
            q1, v1, a1 = self._end_pointers[:3]
            self._last = (key, a1, history)
            frames = self.fold_rotations(q1) if self._rotating else None
            self.end_state = State(t1, q1, v1, a1, frames, internal)
            return self.end_state
        self._last = None
        if status == NON_FINITE:
            raise NaNError("non-finite residual in a generalised-α step", time=t1)
        if status == SINGULAR:
            raise np.linalg.LinAlgError("singular line Jacobian")
        raise ConvergenceError("generalised-α Newton did not converge",
                               residual_history=list(self.work.history[:result.history_length]), time=t1)

    # ------------------------------------------------------------------ internal variables
    def use_internal(self, state: State) -> None:
        """Give the kernels the internal variables of ``state`` (the viscoelastic and Syrope ropes' state),
        when it carries them."""
        if self.stack.has_state and state.internal is not None:
            self.stack.set_internal(state.internal)

    def _commit_internal(self, integrator, dt, state, q1, v1, a1, converged):
        """The internal variables at the end of a step (None without any): the rate laws' state (ε₁ or s)
        relaxed over (1 − αf)Δt at the α-level and moved on to t + Δt, a Syrope rope's T_max raised to the
        mean tension reached, then the end reactions again with it (they were evaluated within the step)."""
        if not self.stack.has_state:
            return None
        kernel = self.stack.kernel
        h = kernel.relaxation_step
        kernel.relaxation_step = 0.0
        if not converged:
            return None
        af, am = integrator.alpha_f, integrator.alpha_m
        xa = ((1.0 - af) * q1 + af * state.q)[:self.stack.n_dof]
        va = ((1.0 - af) * v1 + af * state.v)[:self.stack.n_dof]
        aa = ((1.0 - am) * a1 + am * state.a)[:self.stack.n_dof]
        internal = self.stack.commit_internal(xa, va, aa, h, 1.0 / (1.0 - af))
        lib.problem_end_residual(self._c_problem, self._pointer(q1), self._pointer(v1), self._pointer(a1))
        return internal

    def static_internal(self, q) -> np.ndarray | None:
        """The internal variables at rest under the positions q (after a static solve), given to the
        kernels; None without any."""
        if not self.stack.has_state:
            return None
        x = np.ascontiguousarray(q[:self.stack.n_dof])
        internal = self.stack.commit_internal(x, np.zeros_like(x), np.zeros_like(x), float("inf"), 1.0)
        self.stack.kernel.relaxation_step = 0.0
        return internal

    def _set_frames(self, state: State) -> None:
        """The objects' orientations at the start of a step (or of a residual) into the kernels' frames."""
        if self.rotation_index.size:
            if state.frames is None:
                raise ValueError("a state of a problem with rotating objects carries their frames")
            self.border.rigid.frames[:] = state.frames

    def fold_rotations(self, q) -> np.ndarray | None:
        """The objects' orientations exp([θ]×) R_n of positions ``q`` (rotation increments θ from the frames
        in use), and θ set to 0 in ``q``: the state at the start of the next step. None without rotations."""
        rigid = self.border.rigid
        if not self.rotation_index.size:
            return None
        frames = rigid.frames.copy()
        for p, u in _rotation_starts(self.border):
            R = rotation_matrix(q[u:u + 3]) @ frames[p].reshape(3, 3)
            frames[p] = _orthonormal(R).ravel()
        q[self.rotation_index] = 0.0
        return frames

    def rod_loads(self, row: int, pose) -> np.ndarray:
        """The loads on the kernels' rod ``row`` moving with ``pose`` = (end A [m], R (9), v [m/s], ω [rad/s],
        a [m/s²], ω̇ [rad/s²]): force and moment about end A [N, N·m] (rigid.c)."""
        pose = np.ascontiguousarray(pose, dtype=float)
        out = np.zeros(6)
        water = ffi.addressof(self._c_problem.lines[0], "water")
        lib.rod_loads(self._c_border.rigid, water, int(row), ffi.from_buffer("double[]", pose),
                      ffi.from_buffer("double[]", out))
        return out

    def rigid_sample_points(self, q) -> np.ndarray:
        """The positions of the rigid objects' water samples at unknowns ``q`` [m], (n, 3) (rigid.h; the
        prescribed rods' rows zero), or None when the objects take the steady current only."""
        water = self.border.rigid.water
        if water is None:
            return None
        out = np.zeros((water.elevation.size, 3))
        q = np.ascontiguousarray(q, dtype=float)
        lib.rigid_sample_points(self._c_border.rigid, ffi.from_buffer("double[]", q),
                                ffi.from_buffer("double[]", out))
        return out

    def rotation_starts(self) -> list:
        """(object, first rotation unknown) of every object that owns a rotation."""
        return _rotation_starts(self.border)

    def project(self, q) -> np.ndarray:
        """``q`` with its slaved line ends put on their objects' rigid maps (in place; returned)."""
        if self.border.slaved_dof.size and not self.border.translation_only:
            lib.slave_ends(self._c_border, ffi.from_buffer("double[]", q), ffi.NULL, ffi.NULL, 0.0, 0.0)
        return q

    def end_residual(self, state: State) -> np.ndarray:
        """The residual at the lines' end nodes of ``state`` [N] (other entries are partial sums)."""
        if self.end_state is not state:
            self.use_internal(state)
            if self.border.clamps.n:
                self._set_frames(state)   # the clamps' tangents follow the objects' orientations
            lib.problem_end_residual(self._c_problem, self._pointer(state.q), self._pointer(state.v),
                                     self._pointer(state.a))
            self.end_state = state
        return self.work.R_end

    # ------------------------------------------------------------------ residual, tangent, solve
    def residual(self, q, v, a, coefficients=(1.0, 0.0, 0.0), loads: NodalLoads | None = None) -> np.ndarray:
        """R(q, v, a) (a copy) and, with non-zero ``coefficients`` = (c_K, c_C, c_M), the tangent
        c_K K + c_C C + c_M M for :meth:`solve`."""
        w = self.work
        w.qa[:] = q
        w.qe[:] = q
        w.va[:] = v
        w.aa[:] = a
        cK, cC, cM = (float(c) for c in coefficients)
        lib.problem_residual(self._c_problem, self._loads_struct(loads), cK, cC, cM)
        return w.R.copy()

    def tangent(self, q, v, a, coefficients=(1.0, 0.0, 0.0), loads: NodalLoads | None = None):
        """The residual and the combined tangent c_K K + c_C C + c_M M at (q, v, a), as copies:
        (R (n,), the lines' band matrix (2·kl + kl + 1, n_line_dof) in LAPACK band storage with
        kl = ku = ``stack.bandwidth`` (held rows and columns included, nothing condensed), and the free
        objects' own 3×3 blocks (n_objects, 3, 3)). The residual of line ends slaved to an object is
        already moved onto the object's rows, as the step sees it."""
        R = self.residual(q, v, a, coefficients, loads)
        return R, self.work.matrix.copy(order="F"), self.work.object_jac.copy()

    def static_residual(self, q, shift: float = 0.0, loads: NodalLoads | None = None) -> np.ndarray:
        """R(q) of the static problem (no velocity, no acceleration) and the tangent K + shift·M; materials
        with a state take their static law."""
        if self.stack.has_state:
            self.stack.kernel.relaxation_step = float("inf")
        zero = np.zeros(self.n)
        return self.residual(q, zero, zero, (1.0, 0.0, float(shift)), loads)

    def solve(self, rhs) -> np.ndarray:
        """J⁻¹ rhs with the tangent of the last :meth:`residual` (held unknowns get 0, slaved line ends
        move with their objects)."""
        rhs_pointer = doubles(rhs, self.n, "rhs")
        dq = np.zeros(self.n)
        status = lib.problem_solve(self._c_problem, rhs_pointer, ffi.from_buffer("double[]", dq))
        self._kept = None  # these factors are not a step's
        if status != 0:
            raise np.linalg.LinAlgError("singular tangent")
        return dq

    def force_scale(self, R, loads=None) -> float:
        """The largest support reaction or applied load, or the load on one element [N]."""
        residual = doubles(R, self.n, "R")
        prescribed = ffi.from_buffer("int64_t[]", self.prescribed)
        return float(lib.force_scale(residual, prescribed, self.prescribed.size, self._loads_struct(loads),
                                     self.element_load))

    def potential_energy(self, q, loads=None) -> float:
        """Σ cable potential (strain, body force, seabed) − Σ f₀·x of the objects − Σ applied loads·q [J]:
        the merit of the static Newton when the water is still."""
        e = 0.0
        for cable, o in zip(self.stack.cables, self.stack.node_offsets):
            e += cable.potential_energy(q[3 * o:3 * o + cable.n_dof].reshape(-1, 3))
        for u, f in zip(self.border.object_dof, self.border.rigid.lump_load):
            e -= float(f @ q[u:u + 3])
        if loads is not None and loads.index.size:
            e -= float(loads.force @ q[loads.index])
        return e


class StaticView:
    """The static problem R(q) = 0 of a :class:`Problem` (with optional applied loads), in the protocol
    of :func:`pymoorfem.solvers.newton.damped_newton`: the merit is the potential energy when the water
    is still (the problem is then conservative), else ½|R|²."""

    def __init__(self, problem: Problem, loads: NodalLoads | None = None):
        self.problem = problem
        self.loads = loads
        self.free = problem.free
        water = problem.lines.water
        # points only: the potential is the cables' plus the points' constant loads (on a flat seabed); with
        # bodies and rods (submergence) or a 3-D seabed (contact along its normal) the merit is ½|R|²
        self.conservative = (not np.any(water.current_velocity) and water.nodes is None and water.seabed is None
                             and problem.border.translation_only)
        #: the rigid objects' own loads (a floating body's weight) also set the size of the forces in play
        self.rigid_load = problem.border.rigid.load_scale()

    def linearize(self, q, shift):
        return self.problem.static_residual(self.problem.project(q), shift, self.loads), None

    def solve(self, J, rhs):
        return self.problem.solve(rhs)

    def force_scale(self, R):
        return max(self.problem.force_scale(R, self.loads), self.rigid_load)

    def merit(self, q):
        return self.problem.potential_energy(self.problem.project(q), self.loads) if self.conservative else None
