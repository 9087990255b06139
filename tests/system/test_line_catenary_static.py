"""The paper's Table 3 chain at rest against the analytic elastic catenary with seabed contact."""
import numpy as np
import pytest

from pymoorfem.studies.cases import CATENARY, paper_catenary
from pymoorfem.physics.catenary import solve_catenary


def analytic(line):
    sec, env = line.cable.section, line.cable.environment
    w = sec.submerged_weight(env.gravity, env.water_density)
    A, B = np.array(CATENARY["anchor"]), np.array(CATENARY["fairlead"])
    return solve_catenary(np.hypot(*(B - A)[:2]), B[2] - A[2], CATENARY["length"], w, CATENARY["ea"]), w


@pytest.mark.parametrize("law", ["moordyn", "svk"])
@pytest.mark.parametrize("start", ["catenary", "straight"])
def test_end_tensions_match_elastic_catenary(law, start):
    line = paper_catenary(law=law)
    line.solve_static(start)
    ta, tb = line.end_tensions()
    cat, _ = analytic(line)
    assert abs(tb / cat.fairlead_tension - 1) < 1e-3
    assert abs(ta / cat.anchor_tension - 1) < 1e-3
    if law == "moordyn":  # the same constitutive law as the analytic solution: much closer than 0.1 %
        assert abs(tb / cat.fairlead_tension - 1) < 1e-4
        assert abs(ta / cat.anchor_tension - 1) < 1e-4


def test_catenary_start_converges_in_few_iterations_and_is_a_true_equilibrium():
    line = paper_catenary()
    line.solve_static("catenary")
    assert line.static_iterations <= 20
    R = line.residual()
    free = line.problem.free
    assert np.max(np.abs(R[free])) < 1e-9 * np.max(np.abs(R[~free]))


def test_grounded_length_and_seabed_penetration():
    """592 m suspended (physics notes); the grounded chain sinks w/(k_b d) into the spring bed."""
    line = paper_catenary()
    line.solve_static()
    cat, w = analytic(line)
    pos = line.positions()
    on_bed = pos[:, 2] < CATENARY["anchor"][2] - 1e-4
    s = np.linspace(0, CATENARY["length"], len(pos))
    lifted = s[~on_bed][s[~on_bed] > 10].min()
    assert abs((CATENARY["length"] - lifted) - (CATENARY["length"] - cat.grounded_length)) < 10.0
    assert abs((CATENARY["length"] - cat.grounded_length) - 592.0) < 1.0
    penetration = -200.0 - pos[5:50, 2].mean()
    np.testing.assert_allclose(penetration, w / (CATENARY["kb"] * CATENARY["diameter"]), rtol=2e-3)


def test_agrees_with_moorpy_catenary():
    Catenary = pytest.importorskip("moorpy.Catenary")
    line = paper_catenary()
    line.solve_static()
    _, w = analytic(line)
    fAH, fAV, fBH, fBV, info = Catenary.catenary(796.7, 186.0, CATENARY["length"], CATENARY["ea"], w, CB=0)
    ta, tb = line.end_tensions()
    assert abs(tb / np.hypot(fBH, fBV) - 1) < 1e-4
    assert abs(ta / np.hypot(fAH, fAV) - 1) < 1e-4


def test_line_swapped_end_to_end_gives_the_same_tensions():
    """Defining the line fairlead → anchor swaps the end forces (MoorPy's test_tensions_swap idea)."""
    from pymoorfem.physics.ends import FixedEnd
    from pymoorfem.fem.basis import LineBasis
    from pymoorfem.fem.mesh import Mesh1D
    from pymoorfem.system.line import LineSolver
    from pymoorfem.physics.cable import Cable
    from pymoorfem.physics.reference_curves import straight
    ref = paper_catenary()
    ref.solve_static()
    A, B = np.array(CATENARY["fairlead"]), np.array(CATENARY["anchor"])
    cab = ref.cable
    basis = LineBasis.build(Mesh1D.uniform(CATENARY["length"], 100, 2), straight(A, B, CATENARY["length"]))
    flipped = LineSolver(Cable(basis, cab.section, cab.environment), FixedEnd(A), FixedEnd(B))
    flipped.solve_static()
    fa, fb = ref.end_forces()
    ga, gb = flipped.end_forces()
    np.testing.assert_allclose(ga, fb, rtol=1e-7)
    np.testing.assert_allclose(gb, fa, rtol=1e-7)
