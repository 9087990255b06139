"""§4.1: h-convergence p + 1 for p = 1, 2, 3 on both taut-line setups, Δt-convergence of order 2, and the
first linear natural frequency of the pre-stretched line (Eq. 53)."""
import pytest

from pymoorfem.studies.reproduce import convergence as c


def test_release_setup_rates():
    res = c.h_refinement("release", n_elements={1: [4, 8, 16], 2: [4, 8, 16], 3: [4, 8]}, reference=(96, 3))
    for p, v in res["orders"].items():
        assert abs(v["rate"] - (p + 1)) <= 0.3, (p, v)


def test_moving_fairlead_rates():
    # Δt = T/2000 keeps the time error below the cubic elements' spatial error on these meshes
    res = c.h_refinement("fairlead", n_elements={1: [10, 20, 40], 2: [8, 16, 32], 3: [6, 12, 24]},
                         reference=(120, 3), steps_per_period=2000)
    for p, v in res["orders"].items():
        assert abs(v["rate"] - (p + 1)) <= 0.3, (p, v)


def test_time_step_rate_is_two():
    res = c.dt_refinement(n_elements=200, steps_per_period=(40, 80, 160), reference=640)
    assert abs(res["rate"] - 2.0) <= 0.3, res


def test_first_natural_frequency_eq53():
    f = c.first_frequency()
    assert abs(f["svk"] / f["eq53"] - 1) < 0.01
    assert abs(f["moordyn"] / f["eq53"] - 1) < 0.01
    # the Saint Venant–Kirchhoff pre-stretch carries EA(ε₀ + ε₀²/2)(1 + ε₀): 0.25 % stiffer than Eq. 53
    assert f["svk"] / f["eq53"] == pytest.approx((1 + 0.005) ** 0.5, rel=2e-4)
