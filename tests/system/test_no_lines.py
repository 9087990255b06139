"""A system without lines (MoorDyn reads one): a coupled body carrying points, side by side with the real
MoorDyn: the points follow the body's rotations, the body carries their weight and its moment."""
import numpy as np
import pytest

import pymoorfem.moordyn as pm

DECK = """--- MoorDyn input file ---
A coupled body carrying three masses, and nothing else
---------------------------- BODIES -----------------------------------------------------
ID      Attachment  X0     Y0     Z0     r0       p0       y0       Mass    CG*    I*          Volume   CdA*     Ca
(#)     (-)         (m)    (m)    (m)    (deg)    (deg)    (deg)    (kg)    (m)    (kg-m^2)    (m^3)    (m^2)    (-)
1       coupled     0      0      -5     0        0        0        0       0      0           0        0        0
----------------------- POINTS ----------------------------------------------
Node      Type       X      Y      Z      M       V        CdA      CA
(-)       (-)        (m)    (m)    (m)    (kg)    (m^3)    (m^2)    (-)
1         Body1      2      0      0      100     0        0        0
2         Body1      0      3      0      200     0.1      0        0
3         Body1      0      0      1      50      0        0        0
-------------------------- OPTIONS ---------------------------------------------------
0.1      dtM
100      WtrDpth
0.0      TmaxIC
--------------------------- need this line -------------------------------------------------
"""


def run(module, path):
    s = module.Create(str(path))
    assert module.GetNumberLines(s) == 0 and module.NCoupledDOF(s) == 6
    r = [0.0, 0.0, -5.0, 0.0, 0.0, 0.0]
    module.Init(s, r, [0.0] * 6)
    out = [(list(module.Step(s, r, [0.0] * 6, 0.0, 0.0)), [module.GetPointPos(module.GetPoint(s, i))
                                                         for i in (1, 2, 3)])]
    for rates in ([0.1, 0, 0, 0.05, 0, 0], [0, 0, 0.2, 0, 0.08, 0], [0, 0, 0, 0, 0, 0.1]):
        f = module.Step(s, r, rates, 0.0, 1.0)
        r = [a + b for a, b in zip(r, rates)]
        out.append((list(f), [module.GetPointPos(module.GetPoint(s, i)) for i in (1, 2, 3)]))
    module.Close(s)
    return out


def test_body_without_lines_as_the_real_moordyn(tmp_path):
    md = pytest.importorskip("moordyn")
    path = tmp_path / "body.txt"
    path.write_text(DECK)
    ours, theirs = run(pm, path), run(md, path)
    # (MoorDyn reports no load before its first step: the first entries are compared to closed forms only)
    for (f, points), (f_ref, points_ref) in zip(ours[1:], theirs[1:]):
        np.testing.assert_allclose(points, points_ref, rtol=0, atol=1e-9)
        np.testing.assert_allclose(f[:3], f_ref[:3], rtol=1e-9, atol=1e-6)
        # the moments of the accelerating points agree to 0.1 % (how each code takes the points' rotational
        # accelerations into a coupled body's moment is the business of the bodies' tests, not this one's)
        np.testing.assert_allclose(f[3:], f_ref[3:], rtol=0, atol=1e-3 * np.max(np.abs(f_ref[3:])))
    f, _ = ours[0]    # at rest: the weights less the buoyancy, and their moment about the body's origin
    g = 9.80665
    weights = np.array([-100 * g, -(200 - 1025 * 0.1) * g, -50 * g])
    arms = np.array([[2, 0, 0], [0, 3, 0], [0, 0, 1]], dtype=float)
    np.testing.assert_allclose(f[:3], [0, 0, weights.sum()], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(f[3:], sum(np.cross(a, [0, 0, w]) for a, w in zip(arms, weights)), atol=1e-9)
