"""The static equilibrium of r-test mdc_BodiesAndRods, a 1000-t free body with two rods (one pinned) on
three slack nylon lines and a cable with a buoyant section that runs to the seabed (issue 12, item 4).

Started straight, the cable (line 4, 200 m from an anchor at x = −200 m to a free point at (−60, −30) m) is
longer than the most it can reach along the seabed and up (140 + 40 m), so it starts piled up in
compression: its compressed elements have no stiffness, and the static Newton cannot start from it. The
relaxation (steps growing to 8 s, a Newton tried every 20 steps) runs until the pile has straightened and
the free point has moved out to where the cable lies taut along the seabed; Newton then converges.

The checks are balances Newton does not see as such. Analytic: the forces on the two massless free points
sum to zero, and the cable's horizontal tension is the same at both its ends (a frictionless seabed, still
water), and positive: the cable lies taut along the seabed, its pile gone. The body with its rods: the lines'
forces on the body's points, the body's weight and the rods' own loads evaluated for their poses on their
own (the kernels' rod loads of a prescribed rod, rigid.c: not the residual's assembly) balance in force and
in moment about the body's reference point, and the pinned rod's own loads have no moment about its pin.
(The rods' hydrostatics is MoorDyn's lumped one: on the tilted rod through the surface its net has a
horizontal part, 673 N, which the lines balance.)
"""
import numpy as np
import pytest

from pymoorfem.system.object_forces import prescribed_rod_loads
from pymoorfem.system.system import System

#: lines (index), their end on the body (0: A, 1: B) and that end's point (index): the nylon lines' B ends on
#: points 1, 3, 5, line 6's B end on point 10
BODY_ENDS = [(0, 1, 0), (1, 1, 2), (2, 1, 4), (5, 1, 9)]


@pytest.fixture(scope="module")
def settled(tmp_path_factory):
    import shutil
    from pathlib import Path
    src = Path(__file__).resolve().parents[2] / "r-test-cases" / "mdc_BodiesAndRods"
    dest = tmp_path_factory.mktemp("bodies_and_rods")
    shutil.copytree(src, dest, dirs_exist_ok=True)
    s = System.from_file(dest / "BodiesAndRods.dat")
    s.init()
    return s


def test_static_newton_converges_on_the_slack_cable(settled):
    s = settled
    assert s.static_iterations > 0                       # Newton converged (not a relaxed state accepted)
    R = s.static_residual()
    tol = 1e-10 * max(s.force_scale(R), s.problem.border.rigid.load_scale())
    assert tol < 2e-3                                    # 1e-10 of the body's weight, 9.8e6 N
    assert np.max(np.abs(R[s.problem.free])) <= tol


def test_equilibrium_balances_the_body_with_its_rods(settled):
    s = settled
    ends, body = s.end_reactions, s.bodies[0]
    assert min(np.linalg.norm(ends[i, e]) for i, e, _ in BODY_ENDS) > 700.0   # [N] each line pulls
    F = np.array([0.0, 0.0, -1e6 * s.environment.gravity])                    # the body's weight (CG at 0)
    M = np.zeros(3)
    for i, e, pt in BODY_ENDS:
        F += ends[i, e]
        M += np.cross(s.points[pt].position - body.pose[:3], ends[i, e])
    own = [prescribed_rod_loads(s, r) for r in range(2)]                      # about each rod's end A
    for rod, f in zip(s.rods, own):
        F += f[:3]
        M += f[3:] + np.cross(rod.position - body.pose[:3], f[:3])
    assert np.abs(F).max() < 1e-3 and np.abs(M).max() < 1e-2                  # [N], [N·m]; weight 9.8e6 N
    assert abs(own[0][0]) > 100.0                                             # the fixed rod's horizontal net
    assert np.abs(own[1][3:]).max() < 1e-2                                    # the pinned rod: no moment


def test_equilibrium_balances_the_free_points_and_the_cable(settled):
    s = settled
    ends = s.end_reactions
    np.testing.assert_allclose(ends[3, 1] + ends[4, 0], 0.0, atol=1e-3)   # free point 8 (no mass, no volume)
    np.testing.assert_allclose(ends[4, 1] + ends[5, 0], 0.0, atol=1e-3)   # free point 9
    # the cable: its horizontal tension H is the same at the anchor and at point 8, and H > 0: taut
    np.testing.assert_allclose(ends[3, 0][:2] + ends[3, 1][:2], 0.0, atol=1e-3)
    assert ends[3, 0][0] > 10.0
    x = s.line_positions(3)
    on_seabed = x[:, 2] < s.environment.seabed_z + 0.01
    assert on_seabed.sum() > 5
    spacing = np.linalg.norm(np.diff(x[on_seabed], axis=0), axis=1)
    assert np.all(spacing >= s.lines[3].unstretched_length / (len(x) - 1) * (1 - 1e-6))   # no pile left


def test_the_body_floats_pitched_where_the_cable_pulls_it(settled):
    """The body settles 15 m towards the cable's anchor, its rods submerged to carry its weight, pitched by
    0.19 rad (where the lines balance, with the rods' hydrostatics, the fixed rod's horizontal net)."""
    pose = settled.bodies[0].pose
    assert -16.0 < pose[0] < -14.0 and abs(pose[1]) < 1e-9
    assert -9.0 < pose[2] < -8.0 and -0.2 < pose[4] < -0.18
