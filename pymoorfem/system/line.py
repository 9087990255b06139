"""One cable with its two end conditions, posed for the solvers: static equilibrium and dynamics.

:class:`LineProblem` poses a :class:`~pymoorfem.physics.cable.Cable` and its ends as the same implicit
problem a mooring system is (:class:`~pymoorfem.system.problem.Problem`, with no border): a prescribed
end holds its node (its motion is data at each step), a force end leaves its node free and loads it.
:class:`LineSolver` is the user-facing driver: static equilibrium, then generalised-α steps, with
results (node positions, end tensions as support reactions, strain, stress, energies).

End A is node 0 (MoorDyn's anchor end), end B is the last node (the fairlead end).
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, replace

import numpy as np

from ..errors import ParameterError
from ..physics.cable import Cable
from ..physics.ends import ForceEnd, PrescribedEnd
from ..physics.materials import MaterialLaw, SaintVenantKirchhoff
from ..solvers.generalised_alpha import GeneralisedAlpha, State, advance
from ..solvers.newton import NewtonOptions
from ..solvers.static import StaticSettings, solve_static
from .problem import HeldValues, NodalLoads, Problem, StaticView
from .start import line_start

__all__ = ["LineProblem", "LineSolver", "LineResults"]

log = logging.getLogger(__name__)


class LineProblem:
    """One line as an implicit problem: the unknowns are its 3·n nodal positions (node-major)."""

    def __init__(self, cable: Cable, end_a, end_b):
        for name, end in (("end_a", end_a), ("end_b", end_b)):
            if not isinstance(end, (PrescribedEnd, ForceEnd)):
                raise ParameterError(name, end, "a PrescribedEnd (FixedEnd, HarmonicMotion…) or a ForceEnd")
        self.cable = cable
        self.ends = (end_a, end_b)
        n = cable.n_nodes
        self.end_nodes = (0, n - 1)
        dofs = [np.arange(3 * node, 3 * node + 3) for node in self.end_nodes]
        self._prescribed = [(end, d) for end, d in zip(self.ends, dofs) if isinstance(end, PrescribedEnd)]
        self._forced = [(end, d) for end, d in zip(self.ends, dofs) if isinstance(end, ForceEnd)]
        prescribed = np.concatenate([d for _, d in self._prescribed] + [np.zeros(0, np.int64)]).astype(np.int64)
        loaded = np.concatenate([d for _, d in self._forced] + [np.zeros(0, np.int64)]).astype(np.int64)
        fb = cable.body_force_per_length
        length, n_el = cable.basis.reference_length, cable.basis.mesh.n_elements
        # a contracting Newton correction below 1e-6 of an element's length ends a time step [m]
        self.problem = Problem(cable.stack, prescribed, loaded=loaded,
                               element_load=float(np.linalg.norm(fb)) * length / n_el,
                               step_tolerance=1e-6 * length / n_el)
        self.free = self.problem.free
        self.constrained = ~self.free

    @property
    def step_tolerance(self) -> float:
        """Correction size that ends a quadratically converging Newton [m] (0: the residual test only)."""
        return self.problem.step_tolerance

    @step_tolerance.setter
    def step_tolerance(self, value: float):
        self.problem.step_tolerance = float(value)

    def held_at(self, t: float) -> HeldValues:
        """Positions, velocities and accelerations of the prescribed end nodes at t."""
        k = [end.kinematics(t) for end, _ in self._prescribed]
        return HeldValues(self.problem.prescribed, *(np.concatenate([kk[i] for kk in k] + [np.zeros(0)])
                                                    for i in range(3)))

    def loads_at(self, t: float) -> NodalLoads:
        """The forces of the force ends at t [N]."""
        return NodalLoads(self.problem.loaded, np.concatenate([end.at(t) for end, _ in self._forced]
                                                              + [np.zeros(0)]))

    def prescribe(self, t, q, v, a):
        """Overwrite the prescribed end nodes of (q, v, a) with their motion at time t."""
        h = self.held_at(t)
        q[h.index], v[h.index], a[h.index] = h.q, h.v, h.a

    def step(self, integrator: GeneralisedAlpha, state: State, dt: float) -> State:
        """One generalised-α step (the ends' motion at t + dt, their forces at t + (1 − αf) dt)."""
        loads = self.loads_at(state.t + (1.0 - integrator.alpha_f) * dt) if self._forced else None
        return self.problem.step(integrator, state, dt, self.held_at(state.t + dt), loads)

    def static_view(self, t: float = 0.0) -> StaticView:
        """The static problem R(q) = 0 at time t for :func:`pymoorfem.solvers.newton.damped_newton`."""
        return StaticView(self.problem, self.loads_at(t) if self._forced else None)

    def end_residual(self, state: State) -> np.ndarray:
        """Residual at the end nodes of ``state`` (inertia + internal − external − applied end forces) [N]."""
        R = self.problem.end_residual(state).copy()
        for end, d in self._forced:
            R[d] -= end.at(state.t)
        return R


@dataclass
class LineResults:
    """Time series recorded by :meth:`LineSolver.run`.

    Attributes
    ----------
    time : (n_steps+1,) [s]
    tension_a, tension_b : (n_steps+1,) [N]   |support reaction| at end A (anchor) and B (fairlead)
    force_a, force_b : (n_steps+1, 3) [N]     force of the line on the support at A and B
    newton_iterations : (n_steps,)
    positions : (n_saved, n_nodes, 3) [m] or None
    """

    time: np.ndarray
    tension_a: np.ndarray
    tension_b: np.ndarray
    force_a: np.ndarray
    force_b: np.ndarray
    newton_iterations: np.ndarray
    positions: np.ndarray | None = None


class LineSolver:
    """Static equilibrium and generalised-α dynamics of one line.

    Parameters
    ----------
    cable : Cable
    end_a, end_b : PrescribedEnd | ForceEnd
        Conditions at node 0 (anchor end) and at the last node (fairlead end).
    rho_inf : float
        Spectral radius of generalised-α (default 0, the paper's choice).
    rtol : float
        Relative Newton tolerance of the time steps.
    max_iterations : int
        Newton iterations allowed per time step.
    """

    def __init__(self, cable: Cable, end_a, end_b, rho_inf: float = 0.0, rtol: float = 1e-8,
                 max_iterations: int = 25):
        self.problem = LineProblem(cable, end_a, end_b)
        self.cable = cable
        self.integrator = GeneralisedAlpha(rho_inf, rtol=rtol, max_iterations=max_iterations)
        n = cable.n_dof
        self.state = State(0.0, cable.basis.X_nodes.ravel().copy(), np.zeros(n), np.zeros(n))

    # --------------------------------------------------------------- set-up
    def initial_guess(self, kind: str = "catenary", t: float = 0.0) -> np.ndarray:
        """Nodal positions to start the static Newton from.

        ``kind`` is ``"catenary"`` (the analytic elastic catenary with seabed between the two end
        positions; needs two prescribed ends and a sinking line, else straight), ``"straight"`` (nodes on
        the chord between the ends, by unstretched arc length) or ``"reference"`` (the reference curve);
        see :func:`pymoorfem.system.start.line_start`.
        """
        return self._guess(kind, t)[0]

    def _guess(self, kind: str, t: float) -> tuple[np.ndarray, bool]:
        """The initial guess of ``kind`` and whether it is the analytic catenary."""
        if kind not in ("catenary", "straight", "reference"):
            raise ParameterError("initial_guess", kind, "'catenary', 'straight' or 'reference'")
        basis = self.cable.basis
        X = basis.X_nodes
        q = X.ravel().copy()
        zero = np.zeros_like(q)
        self.problem.prescribe(t, q, zero.copy(), zero.copy())
        if kind == "reference" or not all(isinstance(e, PrescribedEnd) for e in self.problem.ends):
            return q, False
        ds = np.linalg.norm(np.diff(X, axis=0), axis=1)
        s = np.concatenate(([0.0], np.cumsum(ds)))
        s *= basis.reference_length / s[-1]
        x = q.reshape(-1, 3)
        weight = -self.cable.body_force_per_length[2] if kind == "catenary" else 0.0
        start = line_start(x[0], x[-1], basis.reference_length, s, weight, self.cable.section.material.ea,
                           self.cable.environment.seabed_z)
        return start.positions.ravel(), start.catenary

    def solve_static(self, initial="catenary", t: float = 0.0, options: NewtonOptions | None = None) -> State:
        """Static equilibrium at time ``t`` (:func:`pymoorfem.solvers.static.solve_static`); sets and
        returns :attr:`state`.

        ``initial`` is a kind for :meth:`initial_guess` or an array of nodal positions (n_nodes, 3). From a
        start other than the catenary (also when the catenary does not exist: a neutrally buoyant or
        vertical line), a tension-only line is first solved with the Saint Venant–Kirchhoff law (which
        resists compression), so that the descent cannot settle in a folded local minimum.
        """
        opts = NewtonOptions() if options is None else options
        catenary = False
        if isinstance(initial, str):
            q0, catenary = self._guess(initial, t)
        else:
            q0 = np.asarray(initial, dtype=float).ravel().copy()
            if q0.size != self.cable.n_dof:
                raise ParameterError("initial", q0.shape, f"{self.cable.n_nodes} nodal positions")
        self.problem.prescribe(t, q0, np.zeros_like(q0), np.zeros_like(q0))
        material = self.cable.section.material
        warm = None
        if material.law != MaterialLaw.SVK and not catenary:
            svk = replace(self.cable, section=replace(self.cable.section,
                                                      material=SaintVenantKirchhoff(material.ea, material.ba)))
            warm = LineProblem(svk, *self.problem.ends).static_view(t)
        relax_integrator = GeneralisedAlpha(0.0, rtol=1e-4, max_iterations=2 * self.integrator.max_iterations)
        held = self.problem.held_at(t)
        loads = self.problem.loads_at(t)

        def relax_step(state, h):
            return advance(lambda st, hh: self.problem.problem.step(relax_integrator, st, hh, held, loads),
                           state, h, relax_integrator)

        result = solve_static(self.problem.static_view(t), q0, StaticSettings(opts, what="line"),
                              warm_start=None if warm is None else lambda: (warm,), relax_step=relax_step,
                              is_folded=self._is_folded)
        self.static_iterations = result.iterations
        n = self.cable.n_dof
        q, v, a = result.q, np.zeros(n), np.zeros(n)
        # the ends may move at t: take their prescribed velocity and acceleration
        self.problem.prescribe(t, q, v, a)
        self.state = State(t, q, v, a)
        return self.state

    def set_state(self, positions, velocities=None, t: float = 0.0) -> State:
        """Start from given nodal positions [m] and velocities [m/s] with the consistent acceleration
        M a = −R(x, v) (prescribed ends take their own motion at ``t``)."""
        n = self.cable.n_dof
        q = np.asarray(positions, dtype=float).ravel().copy()
        v = np.zeros(n) if velocities is None else np.asarray(velocities, dtype=float).ravel().copy()
        if q.size != n or v.size != n:
            raise ParameterError("positions/velocities", (q.size, v.size), f"{self.cable.n_nodes} nodal vectors")
        a = np.zeros(n)
        self.problem.prescribe(t, q, v, a)
        lp = self.problem
        R = lp.problem.residual(q, v, a, (0.0, 0.0, 1.0), lp.loads_at(t) if lp._forced else None)
        a += lp.problem.solve(-R)
        self.state = State(t, q, v, a)
        return self.state

    def natural_frequencies(self, n_modes: int = 5) -> tuple[np.ndarray, np.ndarray]:
        """Linear natural frequencies [Hz] and mode shapes about the current (static) state.

        Solves K φ = ω² M φ on the free unknowns with the tangent stiffness K (geometric stiffness
        included) and the consistent mass M. Mode shapes are returned as (n_modes, n_nodes, 3).
        """
        from scipy.linalg import eigh
        from ..fem.banded import band_to_dense
        s = self.state
        kl = self.cable.bandwidth
        zero = np.zeros_like(s.q)
        _, K = self.cable.assemble(s.q.reshape(-1, 3), zero.reshape(-1, 3), zero.reshape(-1, 3), 1.0, 0.0, 0.0)
        _, M = self.cable.assemble(s.q.reshape(-1, 3), zero.reshape(-1, 3), zero.reshape(-1, 3), 0.0, 0.0, 1.0)
        f = self.problem.free
        Kd = band_to_dense(K, kl, kl)[np.ix_(f, f)]
        Md = band_to_dense(M, kl, kl)[np.ix_(f, f)]
        k = min(int(n_modes), int(f.sum()))
        w2, vec = eigh(0.5 * (Kd + Kd.T), 0.5 * (Md + Md.T), subset_by_index=[0, k - 1])
        shapes = np.zeros((k, self.cable.n_dof))
        shapes[:, f] = vec.T
        return np.sqrt(np.maximum(w2, 0.0)) / (2 * np.pi), shapes.reshape(k, -1, 3)

    def _is_folded(self, q) -> bool:
        """True when two neighbouring quadrature points have tangents more than 90° apart."""
        b = self.cable.basis
        x = q.reshape(-1, 3)
        j = np.einsum("eqa,eak->eqk", b.dphi_dr, x[b.connectivity]).reshape(-1, 3)
        t = j / np.linalg.norm(j, axis=1)[:, None]
        return bool(np.any(np.sum(t[1:] * t[:-1], axis=1) < 0.0))

    # --------------------------------------------------------------- dynamics
    def step(self, dt: float) -> State:
        """One generalised-α step of ``dt`` [s] (retried in halves when Newton fails)."""
        self.state = advance(lambda st, h: self.problem.step(self.integrator, st, h), self.state, dt,
                             self.integrator)
        return self.state

    def run(self, t_end: float, dt: float, save_positions_every: int = 0, progress=None) -> LineResults:
        """Steps of ``dt`` [s] until ``t_end`` [s], recording end tensions (and positions if asked)."""
        if not (dt > 0):
            raise ParameterError("dt", dt, "a positive time step [s]")
        n_steps = int(round((t_end - self.state.t) / dt))
        if n_steps < 1:
            raise ParameterError("t_end", t_end, f"a time after the current t = {self.state.t} s")
        time = np.empty(n_steps + 1)
        fa = np.empty((n_steps + 1, 3))
        fb = np.empty((n_steps + 1, 3))
        its = np.empty(n_steps, dtype=np.int64)
        saved = []
        time[0] = self.state.t
        fa[0], fb[0] = self.end_forces()
        for k in range(n_steps):
            self.step(dt)
            its[k] = self.integrator.last_iterations
            time[k + 1] = self.state.t
            fa[k + 1], fb[k + 1] = self.end_forces()
            if save_positions_every and k % save_positions_every == 0:
                saved.append(self.positions())
            if progress is not None:
                progress(k + 1, n_steps)
        return LineResults(time, np.linalg.norm(fa, axis=1), np.linalg.norm(fb, axis=1), fa, fb, its,
                           np.array(saved) if saved else None)

    # --------------------------------------------------------------- results
    def positions(self) -> np.ndarray:
        """Nodal positions (n_nodes, 3) [m]."""
        return self.state.q.reshape(-1, 3).copy()

    def velocities(self) -> np.ndarray:
        return self.state.v.reshape(-1, 3).copy()

    def residual(self) -> np.ndarray:
        """Residual at the current state (inertia + internal − external − applied end forces) [N]."""
        s = self.state
        lp = self.problem
        return lp.problem.residual(s.q, s.v, s.a, (0.0, 0.0, 0.0), lp.loads_at(s.t) if lp._forced else None)

    def end_forces(self) -> tuple[np.ndarray, np.ndarray]:
        """Force [N] the line exerts on the support at end A and at end B (minus the support reaction).

        The reaction is the residual at the end node, "inertia + internal − external" (physics notes:
        more accurate than the stress at the end of the last element). At a force end it is the
        applied force.
        """
        st = self.state
        R = self.problem.end_residual(st)
        out = []
        for end, node in zip(self.problem.ends, self.problem.end_nodes):
            out.append(end.at(st.t) if isinstance(end, ForceEnd) else -R[3 * node:3 * node + 3].copy())
        return out[0], out[1]

    def end_tensions(self) -> tuple[float, float]:
        """|support reaction| at end A and end B [N]."""
        fa, fb = self.end_forces()
        return float(np.linalg.norm(fa)), float(np.linalg.norm(fb))

    def fields(self) -> dict:
        """Stretch, Green and engineering strain, axial force, stress and energy densities along the line
        at the quadrature points (see :meth:`Cable.fields`)."""
        return self.cable.fields(self.positions(), self.velocities())

    def strain_energy(self) -> float:
        return self.cable.strain_energy(self.positions())

    def kinetic_energy(self) -> float:
        return self.cable.kinetic_energy(self.positions(), self.velocities())

    def deformed_length(self) -> float:
        return self.cable.deformed_length(self.positions())
