"""MoorDyn-C's quasi-static chain validation cases (tests/quasi_static_chain.cpp) against their reference data.

The files ask for seabed friction (FrictionCoefficient 0.5), which the finite-strain model does not
support yet: `System` refuses them as they are (checked below), and the physics check runs on a copy
without friction and without the MoorDyn binary IC file. MoorDyn's own criteria are used: static
fairlead/anchor tensions within 10 % of the quasi-static codes (we require 3 %), and the dynamic
fairlead-tension error within 15 % of twice the reference amplitude.
"""
import numpy as np
import pytest

import pymoorfem.moordyn as md
from pymoorfem.errors import UnsupportedFeatureError
from pymoorfem.system import System

STATIC_FAIR = {"0050": 991.6e3, "0200": 2065.4e3, "0600": 5232.6e3}
STATIC_ANCHOR = {"0050": 826.2e3, "0200": 1402.2e3, "0600": 3244.2e3}


def frictionless_copy(path, tmp_path):
    text = "\n".join(l for l in path.read_text(errors="replace").splitlines()
                     if "FrictionCoefficient" not in l and "fileIC" not in l) + "\n"
    out = path.parent / ("nofric_" + path.name)
    out.write_text(text)
    return out


def test_friction_is_reported_unsupported(case):
    with pytest.raises(UnsupportedFeatureError, match="friction"):
        System.from_file(case("mdc_quasi_static_chain/WD0200_Chain.txt"))


@pytest.mark.parametrize("depth", ["0050", "0200", "0600"])
def test_against_quasi_static_reference(depth, case, tmp_path):
    path = frictionless_copy(case(f"mdc_quasi_static_chain/WD{depth}_Chain.txt"), tmp_path)
    folder = path.parent / "QuasiStatic"
    s = md.Create(str(path))
    md.Init(s, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    fh, fv, ah, av = md.GetFASTtens(s, 1)
    f0 = np.hypot(fh[0], fv[0])
    a0 = np.hypot(ah[0], av[0])
    assert abs(f0 / STATIC_FAIR[depth] - 1) < 0.03
    assert abs(a0 / STATIC_ANCHOR[depth] - 1) < 0.03
    for motion in ("ZZP1_A1", "ZZP1_A2"):
        s = md.Create(str(path))
        md.Init(s, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
        m = np.loadtxt(folder / f"{motion}.txt")
        ref = np.loadtxt(folder / f"WD{depth}_Chain_{motion}.txt")
        dt = 0.1
        err, amp, k = 0.0, 0.0, 0
        for i in range(len(m) - 1):
            x = m[i, 1:4]
            xd = (m[i + 1, 1:4] - x) / dt
            md.Step(s, list(x), list(xd), m[i, 0], dt)
            if m[i, 0] < 0:
                continue
            fh, fv, _, _ = md.GetFASTtens(s, 1)
            ours = np.hypot(fh[0], fv[0]) - f0
            theirs = 1e3 * ref[k, 3] - STATIC_FAIR[depth]
            err = max(err, abs(ours - theirs))
            amp = max(amp, abs(theirs))
            k += 1
        assert err / (2 * amp) < 0.15, (motion, err / (2 * amp))
