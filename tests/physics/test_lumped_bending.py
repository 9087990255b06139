"""GetLineNodeBendStiff (pymoorfem.physics.lumped.node_bending_forces): MoorDyn's lumped bending forces at its
nodes. At an inside node of curvature k the moment EI k acts on the two adjacent chords as a force pair of
magnitude EI k/λ (the moment over the chord's length), perpendicular to each chord in the bending plane, and
the node takes the balance; checked in closed form on a single bend and against the real MoorDyn's
getter on a sagging jumper with EI at MoorDyn's own node positions."""
import numpy as np
import pytest

from pymoorfem.physics.lumped import node_bending_forces

md = pytest.importorskip("moordyn")


def test_a_bend_carries_the_moment_over_each_chord():
    """Chords of 1 m and 2 m meeting at θ = 0.5 rad: k = 4 sin(θ/2)/(1 + 2) and forces EI k/1, EI k/2."""
    ei, theta = 3.0e4, 0.5
    pos = np.array([[-1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [2.0 * np.cos(theta), 0.0, -2.0 * np.sin(theta)]])
    k = 4.0 * np.sin(theta / 2) / 3.0
    f = node_bending_forces(pos, ei)
    assert np.linalg.norm(f[0]) == pytest.approx(ei * k / 1.0, rel=1e-12)
    assert np.linalg.norm(f[2]) == pytest.approx(ei * k / 2.0, rel=1e-12)
    chords = np.diff(pos, axis=0)
    assert f[0] @ chords[0] == pytest.approx(0.0, abs=1e-9 * ei)   # perpendicular to its chord
    assert f[2] @ chords[1] == pytest.approx(0.0, abs=1e-9 * ei)
    assert f[:, 1] == pytest.approx(0.0, abs=1e-12)                 # in the bending plane (x, z)
    assert f[0, 2] > 0.0 and f[2, 2] > 0.0 and f[1, 2] < 0.0        # towards straight: ends up, the knee down
    assert f.sum(axis=0) == pytest.approx(0.0, abs=1e-9 * ei)       # balanced on the middle node


def test_a_straight_line_has_no_bending_force():
    pos = np.outer(np.linspace(0.0, 4.0, 5), [0.6, 0.0, 0.8])
    assert np.array_equal(node_bending_forces(pos, 1e5), np.zeros_like(pos))


JUMPER = """jumper with EI (Lowe and Langley's section, 20 segments)
----------------------- LINE TYPES ------------------------------------------
TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx
(name) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)
main 0.396 165.0 500.0e6 -0.5 120.8e3 1.0 1.0 0.0 0.0
---------------------- POINTS --------------------------------
ID Type X Y Z Mass Volume CdA Ca
(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)
1 Fixed -100 0 -55 0 0 0 0
2 Fixed 0 0 -5 0 0 0 0
---------------------- LINES ----------------------------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name) (#) (#) (m) (-) (-)
1 main 1 2 170 20 -
---------------------- OPTIONS -----------------------------------------
0 writeLog
100 WtrDpth
1000.0 WtrDnsty
9.807 g
30 TmaxIC
------------------------- need this line --------------------------------------
"""


def test_bending_forces_match_the_real_moordyn(tmp_path):
    path = tmp_path / "jumper.txt"
    path.write_text(JUMPER)
    s = md.Create(str(path))
    try:
        md.Init(s, [], [])
        line = md.GetLine(s, 1)
        n = md.GetLineNumberNodes(line)
        pos = np.array([md.GetLineNodePos(line, i) for i in range(n)])
        theirs = np.array([md.GetLineNodeBendStiff(line, i) for i in range(n)])
    finally:
        md.Close(s)
    ours = node_bending_forces(pos, 120.8e3)
    scale = np.abs(theirs).max()
    assert scale > 10.0   # [N]: the sag bends the line (EI k/λ with k ~ 1e-2 1/m, λ = 8.5 m)
    assert np.abs(ours - theirs).max() < 1e-4 * scale
