"""A body's drag, as MoorDyn 2.7.2 defines it: per body direction i, F_i = ½ρ CdA_i |u| u_i with |u| the
relative speed (not ½ρ CdA_i |u_i| u_i per component, which older MoorDyn sources suggest).

A neutrally buoyant free body without lines (m = ρV, Ca = 0) starts at rest in a uniform current U; its relative
velocity u = U − v obeys m du/dt = −½ρ |u| diag(CdA) u. With CdA the same in x and y and U = (1, 1, 0) m/s the
speed law gives u_x = u_y = w with dw/dt = −√2 c w² (c = ½ρ CdA / m), so x(t) = U t − ln(1 + √2 c U t)/(√2 c);
the per-component law would give x(t) = U t − ln(1 + c U t)/c instead (0.6137 m against 0.7535 m after 2 s).
The real MoorDyn is run on the same decks; with different CdA in y and z it follows the speed law too.
(MoorDyn 2.7.2 reads a 3- or 6-value CdA with its first, x, value dropped, so the anisotropic deck sets it to 0,
where both readings agree.)
"""
import math

import numpy as np
import pytest

import pymoorfem.moordyn as ours

moordyn = pytest.importorskip("moordyn")

DECK = """--------------------- MoorDyn Input File ---------------------------
a neutrally buoyant free body carried by a uniform current
----------------------- BODIES --------------------------------------
ID Attachment X0 Y0 Z0  r0 p0 y0 Mass CG* I*   Volume CdA* Ca*
(#) (-)       (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)
1  Free       0  0  -20  0  0  0  1025 0  500  1.0    {cda}  0
---------------------- OPTIONS --------------------------------------
100.0  WtrDpth
1025   WtrDnsty
9.81   g
1      Currents
0.001  dtM
0      TmaxIC
0      writeLog
1      disableOutput
---------------------- need this line -------------------------------
"""
PROFILE = """--- a uniform current
z ux uy uz
(m) (m/s) (m/s) (m/s)
-101 {0} {1} {2}
1    {0} {1} {2}
"""


def displacement(module, path, duration=2.0, dt=0.01):
    """The body's displacement from its start after ``duration`` [s] of coupling steps dt [s]."""
    s = module.Create(str(path))
    module.Init(s, [], [])
    t = 0.0
    for _ in range(int(round(duration / dt))):
        module.Step(s, [], [], t, dt)
        t += dt
    r, _ = module.GetBodyState(module.GetBody(s, 1))
    module.Close(s)
    return np.array(r[:3]) - [0.0, 0.0, -20.0]


def deck(tmp_path, cda, current):
    (tmp_path / "current_profile.txt").write_text(PROFILE.format(*current))
    path = tmp_path / "body.dat"
    path.write_text(DECK.format(cda=cda))
    return path


def test_isotropic_drag_in_a_diagonal_current_follows_the_speed_law(tmp_path):
    path = deck(tmp_path, "1.0", (1.0, 1.0, 0.0))
    c, U, T = 0.5 * 1025 * 1.0 / 1025, 1.0, 2.0
    speed_law = U * T - math.log(1 + math.sqrt(2) * c * U * T) / (math.sqrt(2) * c)
    per_component = U * T - math.log(1 + c * U * T) / c
    got, theirs = displacement(ours, path), displacement(moordyn, path)
    assert got[0] == pytest.approx(speed_law, rel=1e-4) and got[1] == pytest.approx(speed_law, rel=1e-4)
    np.testing.assert_allclose(got, theirs, atol=2e-4)
    assert abs(theirs[0] - per_component) > 0.1        # MoorDyn's own rule is the speed law


def test_different_drag_areas_across_a_current_couple_through_the_speed(tmp_path):
    """CdA (0, 0.5, 0.3) in a current (0, 1, 1): y and z slow each other through |u| (0.5013 m, 0.3233 m after
    2 s in MoorDyn; per component they would move 0.3781 m and 0.2509 m)."""
    path = deck(tmp_path, "0|0.5|0.3", (0.0, 1.0, 1.0))
    got, theirs = displacement(ours, path), displacement(moordyn, path)
    np.testing.assert_allclose(got, theirs, atol=2e-4)
    c_y, c_z = 0.5 * 0.5, 0.5 * 0.3
    assert theirs[1] - (2.0 - math.log(1 + 2 * c_y) / c_y) > 0.1
    assert theirs[2] - (2.0 - math.log(1 + 2 * c_z) / c_z) > 0.05


TILTED = """--------------------- MoorDyn Input File ---------------------------
a neutrally buoyant free body tilted 30 deg in roll, righted by a weight 2 m below its reference point
----------------------- BODIES --------------------------------------
ID Attachment X0 Y0 Z0  r0 p0 y0 Mass CG* I*   Volume CdA* Ca*
(#) (-)       (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)
1  Free       0  0  -20  30  0  0  1025 0  800  1.2    {cda}  0
---------------------- POINTS ---------------------------------------
ID Attachment X Y Z Mass Volume CdA Ca
(#) (-)       (m) (m) (m) (kg) (m^3) (m^2) (-)
1  Body1      0 0 -2 205 0 0 0
---------------------- OPTIONS --------------------------------------
100.0  WtrDpth
1025   WtrDnsty
9.81   g
0.001  dtM
0      TmaxIC
0      writeLog
1      disableOutput
---------------------- need this line -------------------------------
"""


def roll_series(module, path, duration=4.0, dt=0.02):
    s = module.Create(str(path))
    module.Init(s, [], [])
    body, t, out = module.GetBody(s, 1), 0.0, []
    for _ in range(int(round(duration / dt))):
        module.Step(s, [], [], t, dt)
        t += dt
        out.append(module.GetBodyState(body)[0][3])
    module.Close(s)
    return np.array(out)


@pytest.mark.parametrize("cda, rotational", [("0", False), ("5", True), ("5|0", False), ("0|5", True),
                                             ("0|0|0|5|5|5", True)])
def test_the_forms_of_cda_give_moordyns_rotational_drag(tmp_path, cda, rotational):
    """MoorDyn's CdA forms: one value for all six directions, two for translations | rotations, six each; the
    rolling body's swing decays by the rotational drag −½ρ CdA |ω| ω as in MoorDyn (to 2e-3 rad, the time
    discretisation of the undamped case), and only where a rotational value is given."""
    path = tmp_path / "tilted.dat"
    path.write_text(TILTED.format(cda=cda))
    got, theirs = roll_series(ours, path), roll_series(moordyn, path)
    np.testing.assert_allclose(got, theirs, atol=2e-3)
    assert bool(np.abs(theirs[-50:]).max() < 0.3) == rotational     # undamped it still swings ±0.5 rad


def test_a_three_value_cda_with_an_x_value_warns_that_moordyn_drops_it(tmp_path, caplog):
    """MoorDyn-C 2.7 leaves CdA_x at 0 for 3 or 6 values (the body does not feel a current along x); pymoorfem
    uses the value and says so, naming the line."""
    path = deck(tmp_path, "2.0|0.5|0.3", (1.0, 0.0, 0.0))
    with caplog.at_level("WARNING", logger="pymoorfem.system.bodies"):
        got = displacement(ours, path)
    assert any("first (x) value" in r.getMessage() and "body.dat:6" in r.getMessage() for r in caplog.records)
    assert got[0] == pytest.approx(2.0 - math.log(1 + 2 * 1.0) / 1.0, rel=1e-4)   # CdA_x = 2 m²: c = 1 /m
    assert displacement(moordyn, path)[0] == 0.0
