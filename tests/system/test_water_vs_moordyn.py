"""Lines in MoorDyn's waves and currents side by side with the real MoorDyn (``moordyn`` package), on the
r-test decks of mdc_wavekin_2 and mdc_wavekin_7: P_d of the end tensions (the paper's measure) over the
run, the tensions of the first step after a static solve, and the speed ratio of the same run.

Measured (30 s at Δt = 0.05 s, P_d from 10 s; wall time of the steps, pymoorfem/MoorDyn):
wavekin_2 (FFT grid + steady current) P_d 1.7e-6 / 4.1e-6, ratio 0.13; wavekin_3 (elevation grid +
steady current) 9.1e-7 / 2.1e-6, 0.16; wavekin_3_curr2 (+ dynamic current) 7.1e-8 / 9.7e-8, 0.23, first
step fairlead 1.0044e6 N against 1.0033e6 N; wavekin_7 (components at the nodes) 1.0e-7 / 1.8e-7, 0.23.
"""
import logging

import pytest

from pymoorfem.studies.compare import compare

pytest.importorskip("moordyn")
log = logging.getLogger(__name__)


@pytest.mark.parametrize("deck, static", [("mdc_wavekin_7/wavekin_7.txt", False),
                                          ("mdc_wavekin_2/wavekin_3_curr2.txt", True)])
def test_lines_in_waves_and_currents_follow_moordyn(case, deck, static):
    res = compare(case(deck), (), t_end=12.0, dt=0.05, steady_from=4.0)
    series = res["series"]
    log.info("%s: P_d %s, speed ratio %.3f", deck, [(ln["Pd_fairlead"], ln["Pd_anchor"]) for ln in res["lines"]],
             res["ratio"])
    for ln in res["lines"]:
        assert ln["Pd_fairlead"] < 2e-5 and ln["Pd_anchor"] < 2e-5, ln
    if static:   # both started from a static equilibrium (TmaxIC > 0): the first step's tensions agree
        ours, ref = series["pymoorfem_fairlead"][1], series["moordyn_fairlead"][1]
        assert ours == pytest.approx(ref, rel=5e-3)
    assert res["ratio"] is not None and res["ratio"] > 0.0


def test_static_beyond_newton_in_a_strong_current_is_moordyns_still_water_one(case, caplog):
    """wavekin_3_curr5: a 5 m/s 4-D current on the chain at t = 0; its static equilibrium in that water is
    not found, so the still water's is taken, as MoorDyn-C takes it (its IC generation ignores waves and
    currents): the tensions right after Init agree."""
    with caplog.at_level(logging.WARNING, logger="pymoorfem.system.statics"):
        res = compare(case("mdc_wavekin_2/wavekin_3_curr5.txt"), (), t_end=0.5, dt=0.05)
    assert any("still water" in r.getMessage() for r in caplog.records)
    s = res["series"]
    assert s["pymoorfem_fairlead"][0] == pytest.approx(s["moordyn_fairlead"][0], rel=5e-3)
    assert s["pymoorfem_anchor"][0] == pytest.approx(s["moordyn_anchor"][0], rel=1e-2)
