"""Lines with bending stiffness cantilevered on rods (MoorDyn's ``Line::setEndOrientation``): the line leaves a
rod end along the rod's axis, outwards, and its end carries a moment.

* MoorDyn's BeamCantilevered.txt (a 10 m beam of EI = 1e7 N·m² leaving a fixed rod, a massless free point at
  its tip): Euler–Bernoulli w(x) = −q x² (6L² − 4Lx + x²)/(24 EI), q = m g, beside the real MoorDyn;
* a line cantilevered on a coupled rod: the rod's moment balances the weights about it (the clamp carries
  q L²/2), and turned by the host the line leaves along the rod's new axis;
* a line with EI > 0 on a free rod is clamped through the rod's rotation unknowns.
"""
import numpy as np
import pytest

import pymoorfem.moordyn as pm
from pymoorfem.io import read
from pymoorfem.system import System

md = pytest.importorskip("moordyn")

W, G, EI, L, Z0, X0 = 100.0, 9.80665, 1e7, 10.0, 10.0, 0.0


def cantilevered(x):
    """Deflection [m] of a cantilever under its weight q = W g at distance x from the clamp."""
    q = W * G
    return -q * x * x * (6 * L * L - 4 * x * L + x * x) / (24 * EI)


def line_shape(module, path, x=(), v=()):
    s = module.Create(str(path))
    module.Init(s, list(x), list(v))
    line = module.GetLine(s, 1)
    n = module.GetLineNumberNodes(line)
    pos = np.array([module.GetLineNodePos(line, i) for i in range(n)])
    curvature = np.array([module.GetLineNodeCurv(line, i) for i in range(n)])
    return s, pos, curvature


def test_beam_cantilevered_on_a_fixed_rod_matches_euler_bernoulli_and_moordyn(case):
    path = case("mdc_beam/BeamCantilevered.txt")
    s, ours, k_ours = line_shape(pm, path)
    pm.Close(s)
    s, theirs, _ = line_shape(md, path)
    md.Close(s)
    exact = cantilevered(ours[:, 0] - X0)
    tip = exact[-1]   # −0.1225 m (q L⁴/(8 EI)); pymoorfem −0.1225, MoorDyn −0.148
    assert ours[0] == pytest.approx([X0, 0.0, Z0], abs=1e-9)
    assert ours[-1, 2] - Z0 == pytest.approx(tip, rel=1e-2)
    assert np.abs(ours[:, 2] - Z0 - exact).max() < 1e-2 * abs(tip)
    assert theirs[-1, 2] - Z0 == pytest.approx(tip, rel=0.25)   # MoorDyn's own test: within 50 %
    # curvature at the clamp q L²/(2 EI) = 4.903e-3 1/m: the reaction's, 4.936e-3 per stretched length (the first
    # element shortens by 0.75 %: MoorDyn's law carries no compression), zero at the free tip
    assert k_ours[0] == pytest.approx(W * G * L * L / (2 * EI), rel=1e-2)
    assert k_ours[-1] == pytest.approx(0.0, abs=2e-2 * k_ours[0])


ROD_FILE = """coupled rod cantilever
---------------------- LINE TYPES -----------------------------------
TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx
(-) (m) (kg/m) (N) (N-s) (N-m^2) (-) (-) (-) (-)
beam 0.05 100.0 1.5e9 -1.0 1e7 0 0 0 0
---------------------- ROD TYPES ------------------------------------
TypeName Diam Mass/m Cd Ca CdEnd CaEnd
(name) (m) (kg/m) (-) (-) (-) (-)
cantilever 0.25 100.0 0 0 0 0
---------------------- RODS -----------------------------------------
ID RodType Attachment Xa Ya Za Xb Yb Zb NumSegs RodOutputs
(#) (name) (#/key) (m) (m) (m) (m) (m) (m) (-) (-)
1 cantilever {kind} -10.0 0 10.0 0.0 0 10.0 1 -
---------------------- POINTS ---------------------------------------
ID Attachment X Y Z Mass Volume CdA Ca
(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)
1 Free 10 0.0 9.9 0 0 0 0
---------------------- LINES ----------------------------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name) (#) (#) (m) (-) (-)
1 beam R1B 1 10 19 -
---------------------- OPTIONS --------------------------------------
10 WtrDpth
--------------------- need this line --------------------------------
"""


def coupled_rod_case(tmp_path, kind="Coupled"):
    path = tmp_path / "rod.dat"
    path.write_text(ROD_FILE.format(kind=kind))
    return path


def rod_state(path, pose):
    """Line 1's nodes [m], curvatures [1/m] and the rod's GetRodForce after Init at the coupled ``pose``."""
    s = pm.Create(str(path))
    assert pm.NCoupledDOF(s) == 6
    pm.Init(s, list(pose), [0.0] * 6)
    line = pm.GetLine(s, 1)
    n = pm.GetLineNumberNodes(line)
    pos = np.array([pm.GetLineNodePos(line, i) for i in range(n)])
    curvature = np.array([pm.GetLineNodeCurv(line, i) for i in range(n)])
    force = np.array(pm.GetRodForce(pm.GetRod(s, 1)))
    pm.Close(s)
    return pos, curvature, force


def test_line_cantilevered_on_a_coupled_rod_carries_the_clamp_moment(tmp_path):
    """The host holds the rod where the file has it: the same cantilever, and the rod's moment about its end A
    is the weights' (rod 5 F, line about 15 F, F = 9807 N): the clamp carries q L²/2, where a pin's end force
    alone would give 5 F + 10 F."""
    pos, _, force = rod_state(coupled_rod_case(tmp_path), [-10.0, 0.0, 10.0, 0.0, 0.0, 0.0])
    assert pos[-1, 2] - Z0 == pytest.approx(cantilevered(L), rel=1e-2)
    weight = W * G * L
    assert force[2] == pytest.approx(-2 * weight, rel=1e-3)
    # about end A (x = −10 m): the rod's weight at 5 m, the line's at its deflected centroid (nodes evenly
    # spaced in arc length: its trapezoidal mean), the clamp's moment q L²/2 inside the line's
    centroid = np.trapezoid(pos[:, 0], dx=1.0 / (len(pos) - 1)) + 10.0
    assert force[4] == pytest.approx(weight * (5.0 + centroid), rel=1e-4)
    assert force[4] - 15.0 * weight == pytest.approx(W * G * L * L / 2, rel=2e-3)   # the pin's 15 F plus q L²/2


def test_line_on_a_turned_coupled_rod_leaves_along_its_axis(tmp_path):
    """Pitched 90° by the host, the rod points down (axis −z) from (−10, 0, 30): the line hangs straight down
    its axis, unbent, its tip 10 m below the rod end (stretched by W g L²/(2 EA) = 3.3e-5 m)."""
    pos, curvature, _ = rod_state(coupled_rod_case(tmp_path), [-10.0, 0.0, 30.0, 0.0, np.pi / 2, 0.0])
    assert pos[0] == pytest.approx([-10.0, 0.0, 20.0], abs=1e-9)
    assert np.abs(pos[:, 0] + 10.0).max() < 1e-9 and np.abs(pos[:, 1]).max() < 1e-9
    assert pos[-1, 2] == pytest.approx(10.0 - W * G * L * L / (2 * 1.5e9), abs=1e-6)
    assert np.abs(curvature).max() < 1e-9


def test_line_with_bending_on_a_free_rod_is_clamped_through_the_rods_rotation(tmp_path):
    """On a free rod the clamp is the border's (tests/system/test_clamp_on_rotating_rods.py): t₀ = R q along the
    rod's axis, outwards from its end B."""
    s = System(read(coupled_rod_case(tmp_path, kind="Free")))
    clamps = s.problem.border.clamps
    assert clamps.n == 1 and clamps.end[0] == 0
    assert clamps.axis[0] == pytest.approx([1.0, 0.0, 0.0])
