"""The r-test files with bodies side by side with the real MoorDyn (issue 12, item 6).

Statics: the end tensions of every line after Init within 1 % of MoorDyn's. MoorDyn stops its IC when the
fairlead tensions vary by less than ``threshIC`` over its last ten convergence windows (1 % in these files),
so its own IC is uncertain by about as much as the tolerance asked here; both models are therefore run on a
copy of the file whose ``threshIC`` is 1e-5 (MoorDyn then reaches its equilibrium; pymoorfem's Newton does
not read threshIC). Dynamics: P_d of the fairlead and anchor tensions ≤ 0.01 over the steady part of a
harmonic host motion, on the unchanged file.

Not here: ``mdc_BodiesAndRods`` (free body) and ``md_BdyExtLdDmpg`` (free body with EXTERNAL LOADS).
MoorDyn 2.7.2 runs the latter into NaN at t = 0.025 s (its body has no rotational inertia), and its IC of the
former stops after 0.12 s on the fairlead-tension criterion with the body where the file puts it, a state far
from equilibrium (the body then falls 14 m and bobs for minutes).
"""
import numpy as np
import pytest

pytest.importorskip("moordyn")

from pymoorfem.io.motion import parse_harmonic  # noqa: E402
from pymoorfem.studies.compare import compare  # noqa: E402
from pymoorfem.studies.reproduce.rigid_rtests import CASES, converged_copy  # noqa: E402

#: the files of this test (pymoorfem.studies.reproduce.rigid_rtests records the same for case8 and RM3)
NAMES = ("mdc_example_driver/body.txt", "moorpy_cases/case9.dat")


@pytest.mark.parametrize("name", NAMES)
def test_static_end_tensions_agree_with_moordyn_within_one_percent(name, case, tmp_path):
    path = converged_copy(case(name), tmp_path / "converged")
    res = compare(path, (), t_end=0.1, dt=0.05)
    for line in res["lines"]:
        for where in ("static_fairlead_N", "static_anchor_N"):
            ours, ref = line[where]["pymoorfem"], line[where]["moordyn"]
            assert abs(ours / ref - 1.0) < 0.01, (name, line["line"], where, ours, ref)


@pytest.mark.parametrize("name", NAMES)
def test_tensions_under_host_motion_agree_with_moordyn(name, case):
    harmonics, dt = CASES[name]
    motion = [parse_harmonic(h, ramp_cycles=1) for h in harmonics]
    res = compare(case(name), motion, t_end=40.0, dt=dt, steady_from=20.0)
    for line in res["lines"]:
        assert line["Pd_fairlead"] <= 0.01, (name, line)
        assert line["Pd_anchor"] <= 0.01, (name, line)
    k = res["series"]["time"] >= 20.0
    ours, ref = res["series"]["pymoorfem_fairlead"][k], res["series"]["moordyn_fairlead"][k]
    for i in range(ref.shape[1]):   # the host motion swings the tensions, and both follow it in phase
        assert np.ptp(ref[:, i]) > 0.02 * ref[:, i].mean()
        assert np.corrcoef(ours[:, i], ref[:, i])[0, 1] > 0.95
