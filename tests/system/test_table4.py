"""§4.4 / Table 4: the paper's catenary as a MoorDyn file, pymoorfem against the real MoorDyn."""
import numpy as np
import pytest

pytest.importorskip("moordyn")

from pymoorfem.studies.reproduce.catenary_moordyn import CASES, run_case  # noqa: E402


def test_static_fairlead_tension_within_0p1_percent_of_moordyn(case):
    import moordyn as md
    import pymoorfem.moordyn as pm
    path = case("paper_catenary/catenary.dat")
    values = {}
    for name, mod in (("md", md), ("pm", pm)):
        s = mod.Create(str(path))
        mod.Init(s, [796.7, 0.0, -14.0], [0.0, 0.0, 0.0])
        f = np.array(mod.Step(s, [796.7, 0.0, -14.0], [0.0, 0.0, 0.0], 0.0, 0.0))
        values[name] = (np.linalg.norm(f), mod.GetLineFairTen(mod.GetLine(s, 1)))
        mod.Close(s)
    assert abs(values["pm"][0] / values["md"][0] - 1) < 1e-3      # force on the fairlead (end-node force)
    assert abs(values["pm"][1] / values["md"][1] - 1) < 1e-3      # top-segment tension


@pytest.mark.parametrize("f_p, a_p, dtm, limit", [
    (CASES[0][0], CASES[0][1], CASES[0][2], 0.002),
    (CASES[1][0], CASES[1][1], CASES[1][2], 0.002),
    (CASES[2][0], CASES[2][1], CASES[2][2], 0.01),
])
def test_table4_difference_measure(f_p, a_p, dtm, limit, tmp_path):
    r = run_case(f_p, a_p, dtm, workdir=tmp_path)
    assert r["Pd_fairlead"] <= limit
    assert r["Pd_anchor"] <= limit
    # the swell case goes slack: both models must see the anchor lose its tension
    if a_p == 10.0:
        k = r["time"] >= 10 / f_p
        assert r["pymoorfem"]["anchor"][k].min() < 0.05 * r["pymoorfem"]["anchor"][0]
        assert r["moordyn"]["anchor"][k].min() < 0.05 * r["moordyn"]["anchor"][0]
