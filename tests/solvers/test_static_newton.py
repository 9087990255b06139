"""The damped Newton of the static solver on algebra alone: a mass on a stiff spring swinging down from far
off its equilibrium (the rotation a line makes about its anchor), and the kinetic-damped relaxation."""
import numpy as np
import pytest

from pymoorfem.solvers import newton
from pymoorfem.solvers.generalised_alpha import State
from pymoorfem.solvers.newton import NewtonOptions, damped_newton
from pymoorfem.solvers.static import relax


class SpringPendulum:
    """E(q) = k/2 (|q| − L)² + W z for q = (x, z): a weight W [N] on a spring of stiffness k [N/m] and
    length L [m] from the origin; the equilibrium is (0, −(L + W/k)). The protocol of damped_newton, with
    the identity as the shift's mass matrix."""

    free = np.array([True, True])

    def __init__(self, k, length=100.0, weight=1e4):
        self.k, self.L, self.W = k, length, weight

    def linearize(self, q, shift):
        r = np.linalg.norm(q)
        e = q / r
        R = self.k * (r - self.L) * e + np.array([0.0, self.W])
        J = (self.k * np.outer(e, e) + self.k * (r - self.L) / r * (np.eye(2) - np.outer(e, e))
             + shift * np.eye(2))
        return R, J

    def solve(self, J, rhs):
        return np.linalg.solve(J, rhs)

    def force_scale(self, R):
        return self.W

    def merit(self, q):
        return 0.5 * self.k * (np.linalg.norm(q) - self.L) ** 2 + self.W * q[1]


@pytest.mark.parametrize("k", [1e5, 1e7, 1e9])
@pytest.mark.parametrize("angle", [30, 90, 150])
def test_a_stiff_pendulum_swings_down_in_few_iterations(k, angle):
    a = np.radians(angle)
    p = SpringPendulum(k)
    result = damped_newton(p, 100.0 * np.array([np.sin(a), -np.cos(a)]), NewtonOptions(rtol=1e-10))
    np.testing.assert_allclose(result.q, [0.0, -(100.0 + 1e4 / k)], rtol=0, atol=1e-9)
    assert result.iterations <= 15


def test_the_watchdog_is_what_makes_the_swing_fast(monkeypatch):
    """Without the watchdog step, every tangent step stretches the stiff spring and is cut down: the swing
    from 90° takes hundreds of iterations for k = 1e9 N/m."""
    p, q0 = SpringPendulum(1e9), np.array([100.0, 0.0])
    fast = damped_newton(p, q0, NewtonOptions(rtol=1e-10, max_iterations=1000)).iterations
    monkeypatch.setattr(newton, "_watchdog", lambda *args: None)
    slow = damped_newton(p, q0, NewtonOptions(rtol=1e-10, max_iterations=1000)).iterations
    assert slow > 20 * fast


def test_kinetic_damping_stops_the_swing_at_the_bottom():
    """A pendulum of small amplitude (ω = 1 rad/s, x(0) = 0.1 m) relaxed with trapezoidal-rule steps:
    without damping it would swing for ever; kinetic damping stops it where its speed peaks, at x = 0."""
    def step(state, dt):       # undamped harmonic oscillator ẍ = −x, trapezoidal rule
        q0, v0 = state.q, state.v
        v1 = (v0 * (1 - dt * dt / 4) - dt * q0) / (1 + dt * dt / 4)
        q1 = q0 + 0.5 * dt * (v0 + v1)
        return State(state.t + dt, q1, v1, -q1)

    q = relax(step, np.array([0.1]), np.array([True]), t_max=100.0, dt=0.05)
    assert abs(q[0]) < 2e-3       # within a step's travel of the bottom, from a 0.1 m start


def test_relaxation_steps_grow_and_a_failed_step_is_halved():
    """An overdamped creep ẋ = −x/τ (τ = 100 s, implicit Euler, exact rest at 0) relaxed from x = 1 m with
    steps from 0.05 s allowed to grow to 8 s: the steps taken double after every GROW_AFTER successes, and
    a step the problem refuses (any longer than 5 s: 6.4 s) is tried again at half its size, never
    stopping the relaxation. It comes to rest (|ẋ| < 1e-6 m/s: x < 1e-4 m) in some 900 s of creep, in a
    hundred-odd steps instead of the 18 000 of its first size."""
    from pymoorfem.errors import ConvergenceError
    from pymoorfem.solvers.static import GROW_AFTER
    taken = []

    def step(state, dt):
        if dt > 5.0:
            raise ConvergenceError("too long a step", residual_history=[])
        taken.append(dt)
        q1 = state.q / (1.0 + dt / 100.0)
        return State(state.t + dt, q1, (q1 - state.q) / dt, np.zeros(1))

    q = relax(step, np.array([1.0]), np.array([True]), t_max=2000.0, dt=0.05, dt_max=8.0)
    assert taken[:GROW_AFTER + 1] == [0.05] * GROW_AFTER + [0.1]
    assert max(taken) == 3.2                   # 6.4 s refused, halved to 3.2 s
    assert 0 < q[0] < 1e-4 + 1e-6 * 3.2 and 850.0 < sum(taken) < 1000.0
    assert len(taken) < 400


def test_relaxation_stops_when_settled_says_so():
    """``settled`` is asked every ``check_every`` steps and ends the relaxation at the first True."""
    asked = []

    def step(state, dt):
        q1 = state.q / (1.0 + dt)
        return State(state.t + dt, q1, (q1 - state.q) / dt, np.zeros(1))

    def settled(q):
        asked.append(float(q[0]))
        return q[0] < 0.5

    q = relax(step, np.array([1.0]), np.array([True]), t_max=1e6, dt=0.1, settled=settled, check_every=3)
    assert len(asked) >= 2 and asked[-1] < 0.5 <= asked[-2]
    assert q[0] == asked[-1]
