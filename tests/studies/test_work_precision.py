"""``pymoorfem bench work-precision``: the cheapest setting of each code within each accuracy, and the
errors of a run measured against its own code's reference."""
import dataclasses

import numpy as np
import pytest

from pymoorfem import moordyn as pm
from pymoorfem.studies import work_precision as wp


def test_targets_pick_the_cheapest_setting_within_each_accuracy():
    """The least CPU time within each accuracy; wall and CPU ratios of MoorDyn's to pymoorfem's."""
    ours = [{"setting": "a", "wall_s": 1.0, "cpu_s": 1.0, "error_pct": 0.05},
            {"setting": "b", "wall_s": 0.2, "cpu_s": 0.1, "error_pct": 0.5},
            {"setting": "c", "wall_s": 0.1, "cpu_s": 0.1, "error_pct": 2.0},
            {"setting": "d", "wall_s": 0.1, "cpu_s": 0.2, "error_pct": 0.6}]   # d: less wall, more CPU than b
    theirs = [{"setting": "x", "wall_s": 3.0, "cpu_s": 2.0, "error_pct": 0.9},
              {"setting": "y", "wall_s": 9.0, "cpu_s": 8.0, "error_pct": 0.2},
              {"setting": "z", "wall_s": None, "cpu_s": None, "error_pct": None, "failed": "NaN"}]   # diverged
    rows = {r["accuracy_pct"]: r for r in wp.targets(ours, theirs)}
    assert rows[1.0]["pymoorfem_setting"] == "b" and rows[1.0]["moordyn_setting"] == "x"
    assert rows[1.0]["ratio"] == 3.0 / 0.2 and rows[1.0]["ratio_cpu"] == 2.0 / 0.1
    assert rows[0.3]["pymoorfem_setting"] == "a" and rows[0.3]["ratio"] == 9.0
    assert rows[0.1]["moordyn_s"] is None and rows[0.1]["ratio"] is None
    text = wp.table({"case": "c", "reference_gap_pct": 0.01, "targets": wp.targets(ours, theirs),
                     "pymoorfem": {"reference": "r", "reference_wall_s": 1.0, "runs": ours},
                     "moordyn": {"reference": "R", "reference_wall_s": 2.0, "runs": theirs}})
    assert "z" in text and "failed: NaN" in text


def test_error_is_the_largest_difference_in_percent_of_the_reference_range():
    ref = np.array([[10.0], [20.0], [30.0]])
    f = np.array([[0.0], [21.0], [29.0]])
    steady = np.array([False, True, True])   # the range over the steady steps: 10
    assert wp.error_pct(f, ref, steady) == 10.0


def test_a_side_warms_up_on_its_reference_and_measures_against_it():
    """Two settings of the catenary over its first 1.5 s: the reference (run first, untimed in the
    targets) reports what numba compiled (nothing on the coupled path); the reference against itself
    is exact; a coarser time step is off it."""
    case = dataclasses.replace(wp.CASES["catenary"](), t_end=1.5, steady_from=0.75)
    reference = wp._pm(10, 2, 8, case.dt)
    side = wp._side(pm, case, (reference, wp._pm(10, 2, 1, case.dt)), reference, None)
    first = side["first_run"]
    assert first["setting"] == reference.label and first["wall_s"] >= side["reference_wall_s"] > 0
    assert first["functions"] == []
    assert side["runs"][0]["error_pct"] == 0.0 and side["runs"][1]["error_pct"] > 0.0


def test_secant_velocities_end_each_coupling_step_where_the_next_starts():
    """MoorDyn's contract moves a coupled point along x(t_k) + ẋ_k (t − t_k): with the secant velocities
    it reaches x(t_{k+1}) at the end of the step; only the surge DOFs move."""
    case = dataclasses.replace(wp.CASES["oc4"](), t_end=5.0)
    x, xd = wp.host_motion(case)
    assert x.shape == (401, 9) and xd.shape == (400, 9)
    np.testing.assert_allclose(x[:-1] + xd * case.dt, x[1:], rtol=0, atol=1e-12)
    assert np.all(x[:, 1::3] == x[0, 1::3]) and np.all(x[:, 2::3] == x[0, 2::3])
    assert 0.1 < np.max(np.abs(x[:, 0::3] - x[0, 0::3])) < 2.0     # ramping in to the 2 m surge


def test_moordyn_error_decreases_with_its_segments():
    """MoorDyn on the OC4 case over its first 1.5 s (the ramp), 20, 30 and 40 segments at dtM 1e-3 s
    against 80 segments: the error (spatial: dtM 1e-3 and 5e-4 agree on this case) falls with each
    refinement."""
    md = pytest.importorskip("moordyn")
    case = dataclasses.replace(wp.CASES["oc4"](), t_end=1.5, steady_from=0.75)
    side = wp._side(md, case, tuple(wp._md(n, 1e-3) for n in (20, 30, 40)), wp._md(80, 2.5e-4), None)
    errors = [r["error_pct"] for r in side["runs"]]
    assert errors[0] > errors[1] > errors[2] > 0
