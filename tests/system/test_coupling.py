"""MoorDyn's coupling semantics (reference §1.5) on pymoorfem's system."""
import numpy as np
import pytest

import pymoorfem.moordyn as pm
from pymoorfem.system import System


def test_step_moves_x_with_xd_and_advances_time(case):
    s = System.from_file(case("paper_catenary/catenary.dat"))
    x0 = np.array([796.7, 0.0, -14.0])
    s.init(x0, np.zeros(3))
    xd = np.array([0.4, 0.0, 0.1])
    s.step(x0, xd, 0.1)
    assert s.time == pytest.approx(0.1)
    np.testing.assert_allclose(s.points[1].position, x0 + 0.1 * xd, atol=1e-12)
    np.testing.assert_allclose(s.line_positions(0)[-1], x0 + 0.1 * xd, atol=1e-12)
    # the acceleration of the interval is (xd - xd_prev)/dt
    np.testing.assert_allclose(s.points[1].acceleration, xd / 0.1, atol=1e-9)


def test_dt_zero_returns_forces_only(case):
    s = System.from_file(case("paper_catenary/catenary.dat"))
    x0 = np.array([796.7, 0.0, -14.0])
    s.init(x0, np.zeros(3))
    f1 = s.step(x0, np.zeros(3), 0.05)
    t, q = s.time, s.state.q.copy()
    f2 = s.step(x0 + 5.0, np.ones(3), 0.0)
    assert s.time == t
    np.testing.assert_array_equal(s.state.q, q)
    np.testing.assert_array_equal(f1, f2)


def test_force_is_the_load_on_the_host_and_points_towards_the_anchor(case):
    s = System.from_file(case("paper_catenary/catenary.dat"))
    s.init([796.7, 0.0, -14.0], np.zeros(3))
    f = s.forces()
    assert f[0] < 0 and f[2] < 0 and abs(f[1]) < 1e-6 * abs(f[0])   # anchor at the origin, below
    fa, fb = s.line_end_forces(0)
    w = s.lines[0].cable.section.submerged_weight(9.80665, 1025.0)
    # vertical balance of the line: both end forces plus the weight it does not leave on the seabed
    assert -(fa[2] + fb[2]) < w * 835.35


def test_body_dof_order_and_moment_about_reference_point(case):
    s = System.from_file(case("wecsim_RM3_v2/lines.txt"))
    assert s.n_coupled_dof == 6
    x = np.array([0.0, 0.0, -21.5, 0.0, 0.0, 0.0])
    s.init(x, np.zeros(6))
    F = s.forces()
    # sum over the three body points of force and (r_point - r_body) x force
    ref = s.bodies[0].pose[:3]
    total = np.zeros(6)
    for p in s.points:
        if p.body is not None:
            total[:3] += p.net_force
            total[3:] += np.cross(p.position - ref, p.net_force)
    np.testing.assert_allclose(F, total, rtol=1e-12, atol=1e-6)
    # a symmetric mooring (to the 4-5 digits of the file's coordinates): no net horizontal force,
    # no yaw moment, pulled down
    assert abs(F[0]) < 1e-3 * abs(F[2]) and abs(F[1]) < 1e-3 * abs(F[2]) and F[2] < 0
    assert abs(F[5]) < 1e-3 * abs(F[2])
    # pitching the body moves the fairleads rigidly
    x2 = x.copy()
    x2[4] = np.radians(5.0)
    s.step(x, np.array([0, 0, 0, 0, np.radians(5.0) / 0.1, 0]), 0.1)
    p1 = s.points[0]
    from pymoorfem.physics.rigid import rotation
    np.testing.assert_allclose(p1.position, x2[:3] + rotation(x2[3:]) @ p1.offset, atol=1e-12)


def test_serialize_restores_bit_identically(case):
    s = pm.Create(str(case("paper_catenary/catenary.dat")))
    x0 = [796.7, 0.0, -14.0]
    pm.Init(s, x0, [0, 0, 0])
    for k in range(5):
        pm.Step(s, [796.7 + 0.1 * k, 0, -14.0], [0.1, 0, 0], 0.0, 0.1)
    saved = pm.Serialize(s)
    a = [pm.Step(s, [797.2 + 0.1 * k, 0, -14.0], [0.1, 0, 0], 0.0, 0.1) for k in range(5)]
    pm.Deserialize(s, saved)
    b = [pm.Step(s, [797.2 + 0.1 * k, 0, -14.0], [0.1, 0, 0], 0.0, 0.1) for k in range(5)]
    assert a == b


def test_static_equilibrium_of_the_oc4_system_to_machine_precision(case):
    s = System.from_file(case("OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat"))
    s.init(s.file_coupled_state(), np.zeros(9))
    R = s.static_residual()
    tension = np.max(np.abs(s.forces()))
    assert np.max(np.abs(R[s.free])) < 1e-12 * tension * 100
    # the three lines are rotated copies (to the 6 digits of the file's coordinates)
    f = s.forces().reshape(3, 3)
    np.testing.assert_allclose(np.linalg.norm(f, axis=1), np.linalg.norm(f[0]), rtol=1e-5)


def test_free_point_system_static_against_analytic_balance(case):
    """Free buoys: each buoy's net buoyancy is carried by its two lines (vertical balance of the point)."""
    s = System.from_file(case("wecsim_RM3_v2/lines.txt"))
    s.init([0.0, 0.0, -21.5, 0.0, 0.0, 0.0], np.zeros(6))
    for p in s.points:
        if p.kind.value == "free":
            assert np.linalg.norm(p.net_force) < 1e-6 * 1025 * 9.80665 * p.volume


def test_numsegs_and_element_options(case, tmp_path):
    src = case("paper_catenary/catenary.dat")
    text = src.read_text().replace("1 disableOutTime", "1 disableOutTime\n3 pmf_order\n2 pmf_elements_per_segment")
    p = tmp_path / "cat3.dat"
    p.write_text(text)
    s = System.from_file(p)
    sl = s.lines[0]
    assert sl.cable.basis.mesh.order == 3 and sl.cable.basis.mesh.n_elements == 200
    assert sl.nodes_per_segment == 6
    s.init([796.7, 0.0, -14.0], np.zeros(3))
    assert s.line_positions(0).shape == (101, 3)
    s2 = System.from_file(src)
    s2.init([796.7, 0.0, -14.0], np.zeros(3))
    # refining the mesh changes the fairlead force by less than 1e-4
    assert abs(np.linalg.norm(s.forces()) / np.linalg.norm(s2.forces()) - 1) < 1e-4
