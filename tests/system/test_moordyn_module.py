"""One script run against the real `moordyn` module and against pymoorfem.moordyn (one import changed)."""
from pathlib import Path

import numpy as np
import pytest

import pymoorfem.moordyn as pm

md = pytest.importorskip("moordyn")


def script(mod, path):
    """What a user's script does with the moordyn API; returns what it saw."""
    s = mod.Create(str(path))
    n = mod.NCoupledDOF(s)
    x = []
    for i in range(1, mod.GetNumberPoints(s) + 1):
        p = mod.GetPoint(s, i)
        if mod.GetPointType(p) == mod.POINT_TYPE_COUPLED:
            x += list(mod.GetPointPos(p))
    v = [0.0] * n
    assert mod.Init(s, x, v) == 0
    line = mod.GetLine(s, 1)
    static = mod.GetLineFairTen(line)
    t, dt = 0.0, 0.075
    for _ in range(20):
        f = mod.Step(s, x, v, t, dt)
        t += dt
    out = {
        "n": n, "lines": mod.GetNumberLines(s), "points": mod.GetNumberPoints(s), "bodies": mod.GetNumberBodies(s),
        "nodes": mod.GetLineNumberNodes(line), "N": mod.GetLineN(line), "length": mod.GetLineUnstretchedLength(line),
        "static_fairten": static, "fairten": mod.GetLineFairTen(line), "f": np.array(f),
        "node0": np.array(mod.GetLineNodePos(line, 0)), "nodeN": np.array(mod.GetLineNodePos(line, mod.GetLineN(line))),
        "mid": np.array(mod.GetLineNodePos(line, 50)), "ten_mid": np.linalg.norm(mod.GetLineNodeTen(line, 50)),
        "fast": [np.array(a) for a in mod.GetFASTtens(s, 1)], "maxten": mod.GetLineMaxTen(line),
        "point_force": np.array(mod.GetPointForce(mod.GetPoint(s, 2))),
    }
    for bad in (lambda: mod.GetLine(s, 0), lambda: mod.GetLine(s, 2), lambda: mod.GetLineNodePos(line, 101),
                lambda: mod.GetFASTtens(s, 2)):
        with pytest.raises(RuntimeError):
            bad()
    with pytest.raises(ValueError):
        mod.Step(s, [1.0, 2.0], v, t, dt)
    assert mod.Close(s) == 0
    with pytest.raises(RuntimeError):
        mod.Create(str(path.parent / "no_such_file.txt"))
    return out


def test_same_script_same_answers(case):
    path = case("paper_catenary/catenary.dat")
    ref = script(md, path)
    ours = script(pm, path)
    for key in ("n", "lines", "points", "bodies", "nodes", "N", "length"):
        assert ours[key] == ref[key], key
    np.testing.assert_allclose(ours["node0"], ref["node0"], atol=1e-9)
    np.testing.assert_allclose(ours["nodeN"], ref["nodeN"], atol=1e-9)
    # the catenary shape: node 50 within a few cm (MoorDyn's 100 lumped segments vs quadratic elements)
    np.testing.assert_allclose(ours["mid"], ref["mid"], atol=0.15)
    assert abs(ours["static_fairten"] / ref["static_fairten"] - 1) < 1e-3
    # after 20 steps at rest: MoorDyn's own IC residual (0.003 m/s² here) still drifts it by ~0.1 %
    for key in ("fairten", "maxten"):
        assert abs(ours[key] / ref[key] - 1) < 3e-3, (key, ours[key], ref[key])
    assert abs(ours["ten_mid"] / ref["ten_mid"] - 1) < 5e-3  # node 50: past the touch-down point
    np.testing.assert_allclose(ours["f"], ref["f"], rtol=3e-3, atol=3e-3 * np.abs(ref["f"]).max())
    np.testing.assert_allclose(ours["point_force"], ref["point_force"], rtol=3e-3, atol=3e3)
    fh, fv, ah, av = ours["fast"]
    rfh, rfv, rah, rav = ref["fast"]
    np.testing.assert_allclose(fh, rfh, rtol=3e-3)
    np.testing.assert_allclose(ah, rah, rtol=3e-3)
    np.testing.assert_allclose(fv, rfv, rtol=3e-3)
    # the anchor's vertical value of a grounded anchor is node-weight bookkeeping (MoorDyn: Fnet − M g of its
    # lumped end node); it agrees to within the weight of half a segment (4.4 kN) against 1.1 MN of tension
    np.testing.assert_allclose(av, rav, atol=4.5e3)


def test_errors_carry_moordyn_codes(case, tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_text("--- LINE TYPES ---\nName Diam\n(-) (-)\nchain 0.1 x\n")
    with pytest.raises(pm.MoorDynError) as info:
        pm.Create(str(bad))
    assert info.value.code == pm.ERRCODE_INVALID_INPUT
    with pytest.raises(pm.MoorDynError) as info:
        pm.Create(str(tmp_path / "missing.txt"))
    assert info.value.code == pm.ERRCODE_INVALID_INPUT_FILE
    failing = Path(__file__).parents[1] / "abi" / "capi" / "unsupported_turbine.txt"
    with pytest.raises(pm.MoorDynError) as info:
        pm.Create(str(failing))
    assert info.value.code == pm.ERRCODE_NON_IMPLEMENTED
    assert "turbine" in str(info.value).lower()
    s = pm.Create(str(case("paper_catenary/catenary.dat")))
    with pytest.raises(pm.MoorDynError) as info:
        pm.BreakLine(s, 1, 1)   # numbers, not a point and a line of this system
    assert info.value.code == pm.ERRCODE_INVALID_VALUE
    assert pm.Close(s) == 0
    with pytest.raises(pm.MoorDynError):
        pm.NCoupledDOF(s)
