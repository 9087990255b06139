"""The r-test files with bodies side by side with the real MoorDyn (issue 12, item 6).

Statics: the end tensions of every line after Init within 1 % of MoorDyn's once its dynamics has settled
with the host at rest (MoorDyn's IC stops on its fairlead-tension criterion before some of these systems
are at rest, :mod:`pymoorfem.studies.reproduce.rigid_rtests`). Dynamics: P_d of the fairlead and anchor
tensions ≤ 0.01 over the steady part of a harmonic host motion.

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
from pymoorfem.studies.reproduce.rigid_rtests import CASES, static_agreement  # noqa: E402

#: RM3's dynamics is test_multiline_vs_moordyn's
DYNAMIC = sorted(n for n in CASES if n != "wecsim_RM3_v2/lines.txt")

@pytest.mark.parametrize("name", sorted(CASES))
def test_static_end_tensions_agree_with_settled_moordyn_within_one_percent(name, case):
    assert static_agreement(case(name), CASES[name][1]) < 0.01


@pytest.mark.parametrize("name", DYNAMIC)
def test_tensions_under_host_motion_agree_with_moordyn(name, case):
    harmonics, dt = CASES[name]
    motion = [parse_harmonic(h, ramp_cycles=1) for h in harmonics]
    res = compare(case(name), motion, t_end=40.0, dt=dt, steady_from=20.0)
    for line in res["lines"]:
        assert line["Pd_fairlead"] <= 0.01, (name, line)
        assert line["Pd_anchor"] <= 0.01, (name, line)
    k = res["series"]["time"] >= 20.0
    ours, ref = res["series"]["pymoorfem_fairlead"][k], res["series"]["moordyn_fairlead"][k]
    swinging = np.ptp(ref, axis=0) > 0.01 * ref.mean(axis=0)
    assert swinging.any()           # the host motion swings tensions, and both models follow it in phase
    for i in np.flatnonzero(swinging):
        assert np.corrcoef(ours[:, i], ref[:, i])[0, 1] > 0.95
