"""A multi-line system with free points (subsea buoys) and a coupled body (WEC-Sim RM3) against MoorDyn."""
import numpy as np
import pytest

pytest.importorskip("moordyn")

from pymoorfem.studies.compare import compare  # noqa: E402
from pymoorfem.io.motion import parse_harmonic  # noqa: E402


def test_rm3_with_buoys_and_body_follows_moordyn(case):
    path = case("wecsim_RM3_v2/lines.txt")
    motion = [parse_harmonic("body1_x:2:8", ramp_cycles=1), parse_harmonic("body1_pitch:3:8", ramp_cycles=1)]
    res = compare(path, motion, t_end=40.0, dt=0.05, steady_from=20.0)
    for line in res["lines"]:
        assert line["Pd_fairlead"] < 0.01, line
        assert line["Pd_anchor"] < 0.01, line
    f_ours = res["series"]["pymoorfem_fairlead"]
    f_md = res["series"]["moordyn_fairlead"]
    # the tension swings are resolved by both (a fifth of the mean at least), in phase
    k = res["series"]["time"] >= 20.0
    for i in range(6):
        swing = f_md[k, i].max() - f_md[k, i].min()
        assert swing > 0.2 * f_md[k, i].mean()
        assert np.corrcoef(f_ours[k, i], f_md[k, i])[0, 1] > 0.98
