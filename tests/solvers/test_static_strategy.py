"""The order of the static strategy (:func:`pymoorfem.solvers.static.solve_static`) on one-unknown problems:
a spring k q = 1 that Newton solves in one step, and R(q) = q² + c that has no root, on which every Newton
fails. Which stage answers, how many iterations it reports, and what it raises."""
import numpy as np
import pytest

from pymoorfem.errors import ConvergenceError
from pymoorfem.solvers.generalised_alpha import State
from pymoorfem.solvers.newton import NewtonOptions
from pymoorfem.solvers.static import StaticSettings, solve_static

FAST_FAIL = NewtonOptions(max_iterations=4)


class Spring:
    """R = 2 q − 1 [N]: the root q = 0.5 m, one Newton step from anywhere."""

    free = np.array([True])

    def linearize(self, q, shift):
        return np.array([2.0 * q[0] - 1.0]), np.array([[2.0 + shift]])

    def solve(self, J, rhs):
        return rhs / J[0, 0]

    def force_scale(self, R):
        return 1.0

    def merit(self, q):
        return None


class NoRoot(Spring):
    """R = q² + c > 0: Newton never converges; the residual is smallest, c, at q = 0."""

    def __init__(self, c):
        self.c = c

    def linearize(self, q, shift):
        return np.array([q[0] ** 2 + self.c]), np.array([[2.0 * q[0] + shift]])

    def solve(self, J, rhs):
        with np.errstate(divide="ignore"):   # J = 0 at q = 0: an infinite step, which Newton takes as singular
            return rhs / J[0, 0]


def rest_at_origin(state, h):
    """A relaxation step that settles at q = 0 at once."""
    return State(state.t + h, np.zeros(1), np.zeros(1), np.zeros(1))


def test_newton_alone_and_after_a_warm_start_count_every_iteration():
    alone = solve_static(Spring(), np.array([3.0]))
    assert alone.q[0] == pytest.approx(0.5) and not alone.relaxed
    warm = solve_static(Spring(), np.array([3.0]), warm_start=lambda: [Spring(), Spring()])
    assert warm.q[0] == pytest.approx(0.5)
    # the two warm-start stages from 3.0 and from 0.5, then Newton from 0.5
    assert warm.iterations == alone.iterations + 2 * solve_static(Spring(), np.array([0.5])).iterations


def test_a_warm_start_that_comes_second_answers_when_newton_fails():
    stages = []

    def warm_start():
        stages.append("made")
        return [Spring()]

    calls = []

    class FailsFromFarOff(Spring):   # Newton from the start fails; from the warm start's 0.5 it converges
        def linearize(self, q, shift):
            calls.append(float(q[0]))
            if abs(q[0] - 0.5) > 1.0:
                return np.array([q[0] ** 2 + 1.0]), np.array([[2.0 * q[0] + shift]])
            return super().linearize(q, shift)

    out = solve_static(FailsFromFarOff(), np.array([30.0]), StaticSettings(FAST_FAIL, warm_start_first=False),
                       warm_start=warm_start)
    assert out.q[0] == pytest.approx(0.5) and stages == ["made"] and calls[0] == 30.0
    first = solve_static(FailsFromFarOff(), np.array([30.0]), StaticSettings(FAST_FAIL), warm_start=warm_start)
    assert first.q[0] == pytest.approx(0.5) and stages == ["made", "made"]


def test_without_relaxation_the_first_newton_failure_is_raised():
    with pytest.raises(ConvergenceError) as failure:
        solve_static(NoRoot(1.0), np.array([2.0]), StaticSettings(FAST_FAIL, warm_start_first=False),
                     warm_start=lambda: [NoRoot(1.0)])
    assert "no static equilibrium" not in str(failure.value)   # Newton's own error, not the relaxation's


def test_relaxation_settles_or_says_that_nothing_was_found():
    settings = StaticSettings(FAST_FAIL, what="case.dat")
    settled = solve_static(NoRoot(5e-4), np.array([2.0]), settings, relax_step=rest_at_origin)
    # |R| = 5e-4 at the state relaxed to, within 1e-3 of the force scale: accepted without a converged Newton
    assert settled.q[0] == 0.0 and settled.relaxed and settled.settled_only and settled.iterations == -1
    with pytest.raises(ConvergenceError, match=r"case.dat: no static equilibrium found \(Newton and dynamic "
                                               r"relaxation failed; set TmaxIC 0"):
        solve_static(NoRoot(1.0), np.array([2.0]), settings, relax_step=rest_at_origin)


def test_a_folded_equilibrium_is_reported_not_returned():
    with pytest.raises(ConvergenceError, match="folded configuration"):
        solve_static(Spring(), np.array([3.0]), is_folded=lambda q: True)
