"""``pymoorfem bench work-precision``: the cheapest setting of each code within each accuracy, and the
errors of a run measured against its own code's reference."""
import dataclasses

import numpy as np

from pymoorfem import moordyn as pm
from pymoorfem.studies import work_precision as wp


def test_targets_pick_the_cheapest_setting_within_each_accuracy():
    """The least CPU time within each accuracy; wall and CPU ratios of MoorDyn's to pymoorfem's."""
    ours = [{"setting": "a", "wall_s": 1.0, "cpu_s": 1.0, "error_pct": 0.05},
            {"setting": "b", "wall_s": 0.2, "cpu_s": 0.1, "error_pct": 0.5},
            {"setting": "c", "wall_s": 0.1, "cpu_s": 0.1, "error_pct": 2.0},
            {"setting": "d", "wall_s": 0.1, "cpu_s": 0.2, "error_pct": 0.6}]   # d: less wall, more CPU than b
    theirs = [{"setting": "x", "wall_s": 3.0, "cpu_s": 2.0, "error_pct": 0.9},
              {"setting": "y", "wall_s": 9.0, "cpu_s": 8.0, "error_pct": 0.2}]
    rows = {r["accuracy_pct"]: r for r in wp.targets(ours, theirs)}
    assert rows[1.0]["pymoorfem_setting"] == "b" and rows[1.0]["moordyn_setting"] == "x"
    assert rows[1.0]["ratio"] == 3.0 / 0.2 and rows[1.0]["ratio_cpu"] == 2.0 / 0.1
    assert rows[0.3]["pymoorfem_setting"] == "a" and rows[0.3]["ratio"] == 9.0
    assert rows[0.1]["moordyn_s"] is None and rows[0.1]["ratio"] is None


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
