"""One cable with its two end conditions, posed for the solvers: static equilibrium and dynamics.

:class:`LineProblem` adapts a :class:`~pymoorfem.physics.cable.Cable` and its ends to the protocols of
:mod:`pymoorfem.solvers` (it is the only place where physics meets algebra). :class:`LineSolver` is
the user-facing driver: static equilibrium, then generalised-α steps, with results (node positions,
end tensions as support reactions, strain, stress, energies).

End A is node 0 (MoorDyn's anchor end), end B is the last node (the fairlead end).
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, replace

import numpy as np

from ..physics.ends import ForceEnd, PrescribedEnd
from ..errors import ConvergenceError, ParameterError
from ..fem.banded import (band_constrain, band_factor_nopivot, band_factor_pivot, band_lu_solve, band_solve,
                         band_substitute)
from ..physics.cable import Cable, CableStack
from ..physics.catenary import catenary_positions
from ..physics.materials import MaterialLaw, SaintVenantKirchhoff
from ..solvers.generalised_alpha import GeneralisedAlpha, State
from ..solvers.newton import NewtonOptions, damped_newton
from .problem import CompiledStackStep

__all__ = ["LineProblem", "LineSolver", "LineResults"]

log = logging.getLogger(__name__)


class LineProblem:
    """The algebraic problem of one line: unknowns are the 3·n nodal positions (node-major)."""

    def __init__(self, cable: Cable, end_a, end_b):
        for name, end in (("end_a", end_a), ("end_b", end_b)):
            if not isinstance(end, (PrescribedEnd, ForceEnd)):
                raise ParameterError(name, end, "a PrescribedEnd (FixedEnd, HarmonicMotion…) or a ForceEnd")
        self.cable = cable
        self.ends = (end_a, end_b)
        n = cable.n_nodes
        self.end_nodes = (0, n - 1)
        self.free = np.ones(3 * n, dtype=bool)
        for end, node in zip(self.ends, self.end_nodes):
            if isinstance(end, PrescribedEnd):
                self.free[3 * node:3 * node + 3] = False
        self.constrained = ~self.free
        self.free_index = np.flatnonzero(self.free)
        self._R = np.empty(3 * n)
        self._ab = cable.new_matrix()
        self._work = cable.new_matrix()
        self.end_stack = CableStack([cable])
        self._ipiv = np.zeros(3 * n, dtype=np.int64)
        self._zeros = np.zeros((n, 3))
        self._last = None
        fb = cable.body_force_per_length
        # a contracting Newton correction below 1e-6 of an element's length ends a time step [m]
        self.step_tolerance = 1e-6 * cable.basis.reference_length / cable.basis.mesh.n_elements
        self._element_load = float(np.linalg.norm(fb)) * cable.basis.reference_length / cable.basis.mesh.n_elements
        self.t = 0.0
        # both ends prescribed: a generalised-α step is one compiled call, with the Python loop's own
        # iterates (no factors kept across steps, the same predictor), so that every study of the
        # paper gives the numbers it gave through the loop
        self.compiled_step = None
        if all(isinstance(end, PrescribedEnd) for end in self.ends):
            ends = np.array([3 * node + c for node in self.end_nodes for c in range(3)], dtype=np.int64)
            self._compiled = CompiledStackStep(self.end_stack, ends, ends, self.free_index, self._prescribed_ends,
                                               self._element_load, self.step_tolerance)
            self._compiled.keep_factors = False
            self._compiled.extrapolate = False
            self.compiled_step = self._compiled.step

    def _prescribed_ends(self, t):
        """Positions, velocities and accelerations of both (prescribed) ends at t, node 0 first."""
        k = [end.kinematics(t) for end in self.ends]
        return (np.concatenate([k[0][0], k[1][0]]), np.concatenate([k[0][1], k[1][1]]),
                np.concatenate([k[0][2], k[1][2]]))

    # --------------------------------------------------------------- shared
    def _apply_end_forces(self, R, t):
        for end, node in zip(self.ends, self.end_nodes):
            if isinstance(end, ForceEnd):
                R[3 * node:3 * node + 3] -= end.at(t)

    def prescribe(self, t, q, v, a):
        """Overwrite the prescribed end nodes of (q, v, a) with their motion at time t."""
        for end, node in zip(self.ends, self.end_nodes):
            if isinstance(end, PrescribedEnd):
                p, vel, acc = end.kinematics(t)
                q[3 * node:3 * node + 3] = p
                v[3 * node:3 * node + 3] = vel
                a[3 * node:3 * node + 3] = acc

    def linearize(self, t, q, v, a, cK, cC, cM, want_matrix=True):
        n = self.cable.n_nodes
        R, ab = self.cable.assemble(q.reshape(n, 3), v.reshape(n, 3), a.reshape(n, 3), cK, cC, cM,
                                    R=self._R, ab=self._ab, want_matrix=want_matrix)
        self._apply_end_forces(R, t)
        if want_matrix:
            self._last = (t, q.copy(), v.copy(), a.copy(), cK, cC, cM)
        return R, ab

    def factorize(self, J):
        """LU factors of the constrained Jacobian (J is kept; its factors go to a work array)."""
        kl = self.cable.bandwidth
        W = self._work
        W[:, :] = J
        band_constrain(W, np.zeros(W.shape[1]), self.constrained, kl, kl)
        if band_factor_nopivot(W, kl, kl) == 0:
            return W, False
        W[:, :] = J
        band_constrain(W, np.zeros(W.shape[1]), self.constrained, kl, kl)
        if band_factor_pivot(W, kl, kl, self._ipiv) != 0:
            raise np.linalg.LinAlgError("singular line Jacobian")
        return W, True

    def substitute(self, F, rhs):
        W, pivoted = F
        x = np.array(rhs, dtype=float)
        x[self.constrained] = 0.0
        band_substitute(W, self.cable.bandwidth, self.cable.bandwidth, self._ipiv, pivoted, x)
        return x

    def solve(self, J, rhs):
        kl = self.cable.bandwidth
        x = np.array(rhs, dtype=float)
        band_constrain(J, x, self.constrained, kl, kl)
        if band_solve(J, x, kl, kl) != 0:
            t, q, v, a, cK, cC, cM = self._last
            self.linearize(t, q, v, a, cK, cC, cM)
            x = np.array(rhs, dtype=float)
            band_constrain(self._ab, x, self.constrained, kl, kl)
            if band_lu_solve(self._ab, x, kl, kl, self._ipiv) != 0:
                raise np.linalg.LinAlgError("singular line Jacobian")
        return x

    def force_scale(self, R) -> float:
        """Largest support reaction or applied end force, or else the load on one element [N]."""
        scale = self._element_load
        if np.any(self.constrained):
            scale = max(scale, float(np.max(np.abs(R[self.constrained]))))
        for end in self.ends:
            if isinstance(end, ForceEnd):
                scale = max(scale, float(np.max(np.abs(end.at(self.t)))))
        return scale if scale > 0 else 1.0

    # --------------------------------------------------------------- static protocol
    def static_view(self, t=0.0):
        return _StaticView(self, t)


class _StaticView:
    """The static problem R(q) = 0 at time t (no inertia, no velocity) for :func:`damped_newton`."""

    def __init__(self, problem: LineProblem, t: float):
        self.p = problem
        self.t = t
        self.free = problem.free
        self.conservative = problem.cable.environment.current.is_still
        self._zero = np.zeros(problem.cable.n_dof)

    def linearize(self, q, shift):
        return self.p.linearize(self.t, q, self._zero, self._zero, 1.0, 0.0, shift, want_matrix=True)

    def solve(self, J, rhs):
        return self.p.solve(J, rhs)

    def force_scale(self, R):
        return self.p.force_scale(R)

    def merit(self, q):
        if not self.conservative:
            return None
        n = self.p.cable.n_nodes
        x = q.reshape(n, 3)
        e = self.p.cable.potential_energy(x)
        for end, node in zip(self.p.ends, self.p.end_nodes):
            if isinstance(end, ForceEnd):
                e -= float(end.at(self.t) @ x[node])
        return e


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
        positions; needs two prescribed ends and a sinking line), ``"straight"`` (nodes on the chord
        between the ends, by unstretched arc length) or ``"reference"`` (the reference curve).
        """
        basis = self.cable.basis
        X = basis.X_nodes
        ends = self.problem.ends
        q = X.ravel().copy()
        zero = np.zeros_like(q)
        self.problem.prescribe(t, q, zero.copy(), zero.copy())
        x = q.reshape(-1, 3)
        if kind == "reference":
            return q
        ds = np.linalg.norm(np.diff(X, axis=0), axis=1)
        s = np.concatenate(([0.0], np.cumsum(ds)))
        s *= basis.reference_length / s[-1]
        pa, pb = x[0].copy(), x[-1].copy()
        both = all(isinstance(e, PrescribedEnd) for e in ends)
        if kind == "catenary":
            w = -self.cable.body_force_per_length[2]
            horiz = np.hypot(*(pb - pa)[:2])
            if both and w > 0 and horiz > 1e-9 * basis.reference_length:
                try:
                    pos, _ = catenary_positions(pa, pb, basis.reference_length, w, self.cable.section.material.ea,
                                                s, self.cable.environment.seabed_z)
                    return pos.ravel()
                except Exception as exc:  # fall back to a straight start
                    log.info("catenary initial guess failed (%s); starting straight", exc)
            kind = "straight"
        if kind == "straight":
            if not both:
                return q
            frac = s / s[-1]
            return (pa[None, :] + frac[:, None] * (pb - pa)[None, :]).ravel()
        raise ParameterError("initial_guess", kind, "'catenary', 'straight' or 'reference'")

    def solve_static(self, initial="catenary", t: float = 0.0, options: NewtonOptions | None = None) -> State:
        """Static equilibrium at time ``t`` by damped Newton; sets and returns :attr:`state`.

        ``initial`` is a kind for :meth:`initial_guess` or an array of nodal positions (n_nodes, 3).
        """
        opts = NewtonOptions() if options is None else options
        if isinstance(initial, str):
            q0 = self.initial_guess(initial, t)
        else:
            q0 = np.asarray(initial, dtype=float).ravel().copy()
            if q0.size != self.cable.n_dof:
                raise ParameterError("initial", q0.shape, f"{self.cable.n_nodes} nodal positions")
        self.problem.prescribe(t, q0, np.zeros_like(q0), np.zeros_like(q0))
        iterations = 0
        material = self.cable.section.material
        if material.law != MaterialLaw.SVK and not (isinstance(initial, str) and initial == "catenary"):
            # A tension-only law stores no energy in compression, so from a crude start the energy
            # descent can settle in a folded local minimum. The Saint Venant–Kirchhoff law resists
            # compression; its equilibrium of a hanging line is within ~0.1 % of the tension-only
            # one and a safe start for it.
            svk = replace(self.cable, section=replace(self.cable.section,
                                                      material=SaintVenantKirchhoff(material.ea, material.ba)))
            first = damped_newton(LineProblem(svk, *self.problem.ends).static_view(t), q0, opts)
            q0, iterations = first.q, first.iterations
        result = damped_newton(self.problem.static_view(t), q0, opts)
        self.static_iterations = iterations + result.iterations
        if self._is_folded(result.q):
            raise ConvergenceError("static Newton converged to a folded configuration (the line turns back "
                                   "on itself); start from initial='catenary' or 'straight'",
                                   residual_history=[])
        n = self.cable.n_dof
        v = np.zeros(n)
        a = np.zeros(n)
        q = result.q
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
        R, M = self.problem.linearize(t, q, v, a, 0.0, 0.0, 1.0)
        a += self.problem.solve(M, -R)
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
        """One generalised-α step of ``dt`` [s]."""
        self.problem.t = self.state.t
        self.state = self.integrator.advance(self.problem, self.state, dt)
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
        n = self.cable.n_nodes
        R, _ = self.cable.assemble(s.q.reshape(n, 3), s.v.reshape(n, 3), s.a.reshape(n, 3), want_matrix=False)
        self.problem._apply_end_forces(R, s.t)
        return R

    def end_forces(self) -> tuple[np.ndarray, np.ndarray]:
        """Force [N] the line exerts on the support at end A and at end B (minus the support reaction).

        The reaction is the residual at the end node, "inertia + internal − external" (physics notes:
        more accurate than the stress at the end of the last element). At a force end it is the
        applied force.
        """
        st = self.state
        n = self.cable.n_nodes
        # only the end elements contribute to the end nodes' residual
        R = self.problem.end_stack.end_residual(st.q.reshape(n, 3), st.v.reshape(n, 3), st.a.reshape(n, 3))
        self.problem._apply_end_forces(R, st.t)
        out = []
        for end, node in zip(self.problem.ends, (0, n - 1)):
            if isinstance(end, ForceEnd):
                out.append(end.at(self.state.t))
            else:
                out.append(-R[3 * node:3 * node + 3].copy())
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
