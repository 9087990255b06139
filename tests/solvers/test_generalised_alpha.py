"""The one compiled generalised-α step on problems whose discrete solution is known in closed form.

A point of mass m on one linear (P1) cable element of EA = k L, BA = c L, pre-stretched by a constant
force F₀ and moving along the element's axis is exactly the oscillator m ẅ + c ẇ + k w = 0 about its
static stretch (the element's own consistent mass μL/3 at the moving node is part of m). Through it the
scheme is checked against independent oracles: the exact solution (second order), the amplification
matrix's high-frequency spectral radius (ρ∞) and the recurrence of Chung & Hulbert's method for a 2-DOF
system written out here.
"""
import numpy as np
import pytest

from pymoorfem.errors import ConvergenceError, NaNError, ParameterError
from pymoorfem.fem.basis import LineBasis
from pymoorfem.fem.mesh import Mesh1D
from pymoorfem.physics.cable import Cable
from pymoorfem.physics.cable_stack import CableStack
from pymoorfem.physics.environment import Environment
from pymoorfem.physics.materials import MoorDynLinear, SaintVenantKirchhoff
from pymoorfem.physics.reference_curves import straight
from pymoorfem.physics.section import LineSection
from pymoorfem.solvers.generalised_alpha import GeneralisedAlpha, State
from pymoorfem.solvers.newton import NewtonOptions, damped_newton
from pymoorfem.system.problem import Border, HeldValues, Problem

VACUUM = Environment(gravity=0.0, water_density=0.0)
MU = 1e-3          # the element's mass per length [kg/m]


def spring(k, c=0.0, length=1.0, law=MoorDynLinear):
    """A P1 element from the origin along x with EA = k L and BA = c L [N, N·s]."""
    mesh = Mesh1D.uniform(length, 1, 1)
    basis = LineBasis.build(mesh, straight(np.zeros(3), np.array([length, 0.0, 0.0]), length))
    return Cable(basis, LineSection(0.01, MU, law(k * length, c * length)), VACUUM)


def chain_problem(ks, masses, loads, c=0.0, law=MoorDynLinear):
    """Springs ks[0], ks[1], … from a fixed origin through free points of ``masses``: element i runs from
    point i − 1 (the origin for i = 0) to point i; each point carries the constant x-load ``loads[i]``."""
    cables = [spring(k, c, law=law) for k in ks]
    stack = CableStack(cables)
    n_points = len(masses)
    slaved_dof, slaved_object = [3], [0]          # element 0: node A held at the origin, node B on point 0
    for i in range(1, len(ks)):
        slaved_dof += [6 * i, 6 * i + 3]
        slaved_object += [i - 1, i]
    nl = stack.n_dof
    end_mass = MU / 3.0                          # P1 consistent mass of an end node
    attached = np.bincount(slaved_object, minlength=n_points)
    border = Border(np.array(slaved_dof), np.array(slaved_object), nl + 3 * np.arange(n_points),
                    np.array(masses, dtype=float) - end_mass * attached,
                    np.array([[f, 0.0, 0.0] for f in loads]), np.zeros(n_points))
    return Problem(stack, np.array([0, 1, 2]), border, element_load=1.0, step_tolerance=0.0)


def point_x(problem, x_points):
    """A state vector with the points at x_points on the axis (line ends following them)."""
    q = np.zeros(problem.n)
    nl = problem.stack.n_dof
    for i, x in enumerate(x_points):
        q[nl + 3 * i] = x
    for s, o in zip(problem.border.slaved_dof, problem.border.slaved_object):
        q[s:s + 3] = q[nl + 3 * o:nl + 3 * o + 3]
    return q


HELD = HeldValues(np.array([0, 1, 2]), np.zeros(3), np.zeros(3), np.zeros(3))


def oscillator_step(rho_inf, k, w0, v0, a0, dt, m=1.0, rtol=1e-14):
    """One step of the single oscillator from (w0, v0, a0) about its static stretch u₀ = F₀/k."""
    u0 = 0.5
    problem = chain_problem([k], [m], [k * u0])
    ga = GeneralisedAlpha(rho_inf, rtol=rtol, atol=1e-300)
    s = State(0.0, point_x(problem, [1.0 + u0 + w0]), point_x(problem, [v0]) * 1.0, point_x(problem, [a0]))
    s.v[:3] = 0.0
    s.a[:3] = 0.0
    nl = problem.stack.n_dof
    out = problem.step(ga, s, dt, HELD)
    return out.q[nl] - 1.0 - u0, out.v[nl], out.a[nl]


def run_oscillator(rho_inf, dt, t_end, k=1.0):
    u0 = 0.5
    problem = chain_problem([k], [1.0], [k * u0])
    ga = GeneralisedAlpha(rho_inf, rtol=1e-14, atol=1e-300)
    nl = problem.stack.n_dof
    s = State(0.0, point_x(problem, [1.0 + u0 + 0.1]), np.zeros(problem.n), point_x(problem, [-0.1 * k]))
    s.a[:3] = 0.0
    for _ in range(int(round(t_end / dt))):
        s = problem.step(ga, s, dt, HELD)
    return (s.q[nl] - 1.0 - u0) / 0.1, s.v[nl] / 0.1


@pytest.mark.parametrize("rho_inf", [0.0, 0.5, 1.0])
def test_second_order_accuracy_against_the_exact_oscillation(rho_inf):
    T = 2 * np.pi
    errors = []
    dts = [T / 40, T / 80, T / 160, T / 320]
    for dt in dts:
        w, v = run_oscillator(rho_inf, dt, 1.7 * T)
        errors.append(np.hypot(w - np.cos(1.7 * T), v + np.sin(1.7 * T)))
    rates = np.diff(np.log(errors)) / np.diff(np.log(dts))
    assert np.all(np.abs(rates - 2.0) < 0.1), rates


def amplification_matrix(rho_inf, omega_dt):
    """The one-step map of (w, ẇ Δt, ẅ Δt²) for m = 1, Δt = 1, k = (ωΔt)²."""
    k = omega_dt ** 2
    cols = []
    for w0, v0, a0 in np.eye(3):
        cols.append(oscillator_step(rho_inf, k, w0 * 1e-2, v0 * 1e-2, a0 * 1e-2, 1.0))
    return np.array(cols).T / 1e-2


@pytest.mark.parametrize("rho_inf", [0.0, 0.3, 0.5, 0.8, 1.0])
def test_high_frequency_spectral_radius_equals_rho_inf(rho_inf):
    A = amplification_matrix(rho_inf, 1e6)
    radius = np.max(np.abs(np.linalg.eigvals(A)))
    assert abs(radius - rho_inf) < 2e-3


@pytest.mark.parametrize("rho_inf", [0.0, 0.5, 1.0])
def test_low_frequency_is_nearly_undamped(rho_inf):
    A = amplification_matrix(rho_inf, 0.01)
    assert abs(np.max(np.abs(np.linalg.eigvals(A))) - 1.0) < 1e-6


def chung_hulbert(M, C, K, rho_inf, dt, q, v, a, n):
    """Generalised-α for M q̈ + C q̇ + K q = 0 written out (Chung & Hulbert 1993, Eqs. 8–13)."""
    am = (2 * rho_inf - 1) / (rho_inf + 1)
    af = rho_inf / (rho_inf + 1)
    g = 0.5 - am + af
    b = 0.25 * (1 - am + af) ** 2
    lhs = (1 - am) * M + (1 - af) * g * dt * C + (1 - af) * b * dt * dt * K
    for _ in range(n):
        qp = q + dt * v + dt * dt * (0.5 - b) * a
        vp = v + dt * (1 - g) * a
        rhs = -(am * M @ a + C @ ((1 - af) * vp + af * v) + K @ ((1 - af) * qp + af * q))
        a1 = np.linalg.solve(lhs, rhs)
        q, v, a = qp + b * dt * dt * a1, vp + g * dt * a1, a1
    return q, v, a


@pytest.mark.parametrize("rho_inf", [0.0, 0.6])
def test_two_masses_on_three_springs_follow_chung_and_hulbert(rho_inf):
    """A fixed–spring–mass–spring–mass chain with damping: every step equals the method's recurrence."""
    k1, k2, c, m1, m2 = 4.0, 9.0, 0.3, 1.0, 2.0
    u1 = 0.4                                           # static stretches under the end load F₀
    F0 = k1 * u1
    u2 = F0 / k2
    problem = chain_problem([k1, k2], [m1, m2], [0.0, F0], c=c)
    nl = problem.stack.n_dof
    x1, x2 = 1.0 + u1, 2.0 + u1 + u2
    w0 = np.array([0.05, -0.03])
    q0 = point_x(problem, [x1 + w0[0], x2 + w0[1]])
    s = State(0.0, q0, np.zeros(problem.n), np.zeros(problem.n))
    # the points' masses, and the consistent mass μL/6 that element 2 puts between them
    M = np.diag([m1, m2]) + MU / 6.0 * np.array([[0.0, 1.0], [1.0, 0.0]])
    K = np.array([[k1 + k2, -k2], [-k2, k2]])
    C = np.array([[2 * c, -c], [-c, c]])
    a0 = np.linalg.solve(M, -K @ w0)
    s.a[:] = point_x(problem, a0)
    ga = GeneralisedAlpha(rho_inf, rtol=1e-14, atol=1e-300)
    dt = 0.05
    for n in range(1, 41):
        s = problem.step(ga, s, dt, HELD)
        if n % 10 == 0:
            q, v, a = chung_hulbert(M, C, K, rho_inf, dt, w0, np.zeros(2), a0, n)
            np.testing.assert_allclose([s.q[nl] - x1, s.q[nl + 3] - x2], q, atol=1e-11)
            np.testing.assert_allclose([s.v[nl], s.v[nl + 3]], v, atol=1e-10)


@pytest.mark.parametrize("bad", [-0.1, 1.5, float("nan")])
def test_rho_inf_outside_unit_interval_is_rejected(bad):
    with pytest.raises(ParameterError, match="rho_inf"):
        GeneralisedAlpha(bad)


def test_newton_that_cannot_converge_raises_with_history():
    """A Saint Venant–Kirchhoff spring released far from equilibrium: one Newton correction of the cubic
    law cannot meet a tolerance of 1e-15."""
    problem = chain_problem([1.0], [1.0], [0.0], law=SaintVenantKirchhoff)
    ga = GeneralisedAlpha(0.0, rtol=1e-15, max_iterations=1)
    s = State(0.0, point_x(problem, [2.5]), np.zeros(problem.n), np.zeros(problem.n))
    with pytest.raises(ConvergenceError) as info:
        problem.step(ga, s, 0.5, HELD)
    assert len(info.value.residual_history) == 2
    assert info.value.residual_history[1] < info.value.residual_history[0]


def test_nan_in_the_held_motion_raises_nan_error():
    problem = chain_problem([1.0], [1.0], [0.5])
    s = State(0.0, point_x(problem, [1.5]), np.zeros(problem.n), np.zeros(problem.n))
    held = HeldValues(HELD.index, np.array([np.nan, 0.0, 0.0]), np.zeros(3), np.zeros(3))
    with pytest.raises(NaNError):
        problem.step(GeneralisedAlpha(0.0), s, 0.1, held)


def test_damped_newton_on_a_nonlinear_spring():
    """R(q) = q³ + q − 2 has the root q = 1; the Newton protocol on a plain algebraic problem."""
    class Spring:
        free = np.array([True])

        def linearize(self, q, shift):
            return q ** 3 + q - 2.0, np.array([[3 * q[0] ** 2 + 1 + shift]])

        def solve(self, J, rhs):
            return np.linalg.solve(J, rhs)

        def force_scale(self, R):
            return 1.0

        def merit(self, q):
            return float(q[0] ** 4 / 4 + q[0] ** 2 / 2 - 2 * q[0])

    res = damped_newton(Spring(), np.array([5.0]), NewtonOptions(rtol=1e-14))
    assert abs(res.q[0] - 1.0) < 1e-14
    assert res.residual_history[0] > res.residual_history[-1]
