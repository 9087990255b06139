"""Generalised-α on a linear oscillator: second-order accuracy and the high-frequency spectral radius."""
import numpy as np
import pytest

from pymoorfem.errors import ConvergenceError, NaNError, ParameterError
from pymoorfem.solvers.generalised_alpha import GeneralisedAlpha, State
from pymoorfem.solvers.newton import NewtonOptions, damped_newton


class Oscillator:
    """m ü + c u̇ + k u = 0 (one unknown), with the protocol the integrator expects."""

    def __init__(self, m=1.0, c=0.0, k=1.0):
        self.m, self.c, self.k = m, c, k
        self.free = np.array([True])

    def prescribe(self, t, q, v, a):
        pass

    def linearize(self, t, q, v, a, cK, cC, cM):
        R = self.m * a + self.c * v + self.k * q
        return R, np.array([[cK * self.k + cC * self.c + cM * self.m]])

    def solve(self, J, rhs):
        return np.linalg.solve(J, rhs)

    def force_scale(self, R):
        return 1.0


def run(rho_inf, dt, t_end, k=1.0):
    ga = GeneralisedAlpha(rho_inf, rtol=1e-14, atol=1e-300)
    osc = Oscillator(k=k)
    s = State(0.0, np.array([1.0]), np.array([0.0]), np.array([-k]))
    for _ in range(int(round(t_end / dt))):
        s = ga.step(osc, s, dt)
    return s


@pytest.mark.parametrize("rho_inf", [0.0, 0.5, 1.0])
def test_second_order_accuracy(rho_inf):
    T = 2 * np.pi
    errors = []
    dts = [T / 40, T / 80, T / 160, T / 320]
    for dt in dts:
        s = run(rho_inf, dt, 1.7 * T)
        errors.append(np.hypot(s.q[0] - np.cos(1.7 * T), s.v[0] + np.sin(1.7 * T)))
    rates = np.diff(np.log(errors)) / np.diff(np.log(dts))
    assert np.all(np.abs(rates - 2.0) < 0.1), rates


def amplification_matrix(rho_inf, omega_dt):
    """The one-step map of (q, v Δt, a Δt²) for m = 1, Δt = 1, k = (ωΔt)²."""
    k = omega_dt ** 2
    ga = GeneralisedAlpha(rho_inf, rtol=0.0, atol=1e-13 * max(k, 1.0))
    osc = Oscillator(k=k)
    cols = []
    for q0, v0, a0 in np.eye(3):
        s1 = ga.step(osc, State(0.0, np.array([q0]), np.array([v0]), np.array([a0])), 1.0)
        cols.append([s1.q[0], s1.v[0], s1.a[0]])
    return np.array(cols).T


@pytest.mark.parametrize("rho_inf", [0.0, 0.3, 0.5, 0.8, 1.0])
def test_high_frequency_spectral_radius_equals_rho_inf(rho_inf):
    A = amplification_matrix(rho_inf, 1e6)
    radius = np.max(np.abs(np.linalg.eigvals(A)))
    assert abs(radius - rho_inf) < 2e-3


@pytest.mark.parametrize("rho_inf", [0.0, 0.5, 1.0])
def test_low_frequency_is_nearly_undamped(rho_inf):
    A = amplification_matrix(rho_inf, 0.01)
    assert abs(np.max(np.abs(np.linalg.eigvals(A))) - 1.0) < 1e-6


@pytest.mark.parametrize("bad", [-0.1, 1.5, float("nan")])
def test_rho_inf_outside_unit_interval_is_rejected(bad):
    with pytest.raises(ParameterError, match="rho_inf"):
        GeneralisedAlpha(bad)


def test_newton_that_cannot_converge_raises_with_history():
    class Stubborn(Oscillator):
        def linearize(self, t, q, v, a, cK, cC, cM):
            R, J = super().linearize(t, q, v, a, cK, cC, cM)
            return R + 1.0 + np.sin(50 * q), J  # a residual whose Jacobian is badly wrong
    ga = GeneralisedAlpha(0.0, rtol=1e-12, max_iterations=5)
    s = State(0.0, np.array([1.0]), np.array([0.0]), np.array([-1.0]))
    with pytest.raises(ConvergenceError) as info:
        ga.step(Stubborn(), s, 0.1)
    assert len(info.value.residual_history) == 6


def test_nan_residual_raises_nan_error():
    class Broken(Oscillator):
        def linearize(self, t, q, v, a, cK, cC, cM):
            R, J = super().linearize(t, q, v, a, cK, cC, cM)
            return R * np.nan, J
    s = State(0.0, np.array([1.0]), np.array([0.0]), np.array([-1.0]))
    with pytest.raises(NaNError):
        GeneralisedAlpha(0.0).step(Broken(), s, 0.1)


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
