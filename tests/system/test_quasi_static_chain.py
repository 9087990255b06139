"""MoorDyn-C's quasi-static chain validation cases (tests/quasi_static_chain.cpp) against their reference data.

The files as they are: seabed friction (FrictionCoefficient 0.5, MoorDyn-C's saturated damping) and a
``fileIC`` MoorDyn binary IC file (pymoorfem computes its own equilibrium and says so). MoorDyn's own
criteria are used: static fairlead/anchor tensions within 10 % of the quasi-static codes (we require
3 %), and the dynamic fairlead-tension error within 15 % of twice the reference amplitude.
"""
import numpy as np
import pytest

import pymoorfem.moordyn as md

STATIC_FAIR = {"0050": 991.6e3, "0200": 2065.4e3, "0600": 5232.6e3}
STATIC_ANCHOR = {"0050": 826.2e3, "0200": 1402.2e3, "0600": 3244.2e3}


def _dynamic_error(path, depth, motion):
    """Largest error of the dynamic fairlead tension against the reference, over twice its amplitude."""
    folder = path.parent / "QuasiStatic"
    s = md.Create(str(path))
    md.Init(s, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    fh, fv, _, _ = md.GetFASTtens(s, 1)
    f0 = np.hypot(fh[0], fv[0])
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
    md.Close(s)
    return err / (2 * amp)


@pytest.mark.parametrize("depth", ["0050", "0200", "0600"])
def test_against_quasi_static_reference(depth, case):
    path = case(f"mdc_quasi_static_chain/WD{depth}_Chain.txt")
    s = md.Create(str(path))
    md.Init(s, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    fh, fv, ah, av = md.GetFASTtens(s, 1)
    f0 = np.hypot(fh[0], fv[0])
    a0 = np.hypot(ah[0], av[0])
    md.Close(s)
    assert abs(f0 / STATIC_FAIR[depth] - 1) < 0.03
    assert abs(a0 / STATIC_ANCHOR[depth] - 1) < 0.03
    for motion in ("ZZP1_A1", "ZZP1_A2"):
        e = _dynamic_error(path, depth, motion)
        assert e < 0.15, (motion, e)
