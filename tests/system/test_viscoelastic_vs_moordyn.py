"""The viscoelastic ropes of the r-test corpus side by side with MoorDyn (the ``moordyn`` package).

MoorDyn's initial-condition stage integrates the ropes' static-branch state for as long as its dynamic
relaxation runs (dtIC = 5 s for visco.txt), so it starts them away from rest: its tension after Init is
half the static one on visco.txt, where pymoorfem starts at rest (N = EA_s ε). The comparison is
therefore of the periodic response once that start has decayed (τ ≈ 9 s for visco.txt's ElasticMod 3).
"""
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("moordyn")

from pymoorfem.io.motion import parse_harmonic  # noqa: E402
from pymoorfem.studies.compare import compare  # noqa: E402


def test_visco_single_segment_follows_moordyn(case):
    """visco.txt (EA = 1.424e8|1.586e8|0.4, BA = 4E9|11E6): a 0.05 m, 10 s surge of the fairlead."""
    res = compare(case("mdc_polyester/visco.txt"), [parse_harmonic("point2_x:0.05:10", ramp_cycles=1)],
                  t_end=150.0, dt=0.01, steady_from=110.0)
    line = res["lines"][0]
    assert line["static_fairlead_N"]["pymoorfem"] == pytest.approx(1.424e8, rel=1e-9)   # EA_s ε at rest
    assert line["Pd_fairlead"] < 1e-6    # measured 2.6e-8
    series, k = res["series"], res["series"]["time"] >= 110.0
    ours, ref = series["pymoorfem_fairlead"][k, 0], series["moordyn_fairlead"][k, 0]
    assert np.abs(ours - ref).max() < 5e-3 * np.ptp(ref)    # measured 1.5e-3 of the 21 MN swing


@pytest.mark.slow
def test_semi_taut_polyester_follows_moordyn(case):
    """MoorPy's MoordynSemiTautUpd.dat: three chain–polyester legs (EA = 1.424e8|1.586e8, BA = 4E9|11e6)
    with a 2 m, 12 s surge of the three fairleads."""
    motion = [parse_harmonic(f"point{p}_x:2:12", ramp_cycles=1) for p in (3, 6, 9)]
    res = compare(case("moorpy_cases/MoordynSemiTautUpd.dat"), motion, t_end=30.0, dt=0.01, steady_from=15.0)
    for line in res["lines"]:
        assert abs(line["static_fairlead_rel_diff"]) < 0.01, line   # measured 0.6–0.7 %, as with a plain EA
        assert line["Pd_fairlead"] < 2e-4, line                     # measured 2–5e-5 (60 s run)


def test_length_change_keeps_the_static_branch_stretch(tmp_path):
    """SetLineUnstretchedLength on a viscoelastic segment (1 m → 0.98 m at rest under ε = 1): MoorDyn keeps
    the static branch's stretch dl_1 and reads it at the new length; the tension jumps and then relaxes to
    EA_s ε of the new length. Both codes after 30 s at rest (MoorDyn's start decayed, τ = 2.6 s)."""
    from pymoorfem.studies.compare import stdout_to_stderr
    import moordyn
    from pymoorfem import moordyn as pmd
    text = (Path(__file__).resolve().parents[2] / "r-test-cases/mdc_polyester/visco.txt").read_bytes()
    path = tmp_path / "bar.txt"
    path.write_bytes(text.replace(b"1.424e+08|1.586e+08|0.4", b"1.424e+08|1.586e+08"))

    def run(module):
        s = module.Create(str(path))
        module.Init(s, [2.0, 0.0, 0.0], [0.0, 0.0, 0.0])
        t, out = 0.0, []
        for k in range(3500):
            if k == 3000:
                module.SetLineUnstretchedLength(module.GetLine(s, 1), 0.98)
            f = module.Step(s, [2.0, 0.0, 0.0], [0.0, 0.0, 0.0], t, 0.01)
            t += 0.01
            out.append(-f[0])
        module.Close(s)
        return np.array(out)

    with stdout_to_stderr():   # MoorDyn's banner
        ref = run(moordyn)
    ours = run(pmd)
    jump = ref[3000] - ref[2999]
    assert jump > 1e6                                                   # the tension jumps up, then relaxes
    assert np.abs(ours[2990:3000] - ref[2990:3000]).max() < 1e-5 * ref[2999]   # the same rest before
    assert np.abs(ours[3000:] - ref[3000:]).max() < 0.01 * jump         # and the same jump and relaxation
