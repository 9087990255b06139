"""The coupled stiffness, damping and mass (pymoorfem.system.linearize) and the linearised dynamics
(pymoorfem.system.linear_dynamics), checked against the nonlinear model they linearise:

* K = −∂f/∂x against central differences of the static solve (a coupled body at non-zero angles with a
  heavy attached point, a free point inside a line, a coupled point; and OC4's three coupled points);
* the full tangent matrices K, C, M against finite differences of the residual;
* C = −∂f/∂ẋ as the first-order term of the exact dynamic stiffness Z(ω), and Z(0) = K;
* the state-space model's transfer function against Z(ω), and its response against a small-amplitude
  time-domain run of the same system.
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy.signal import lsim

from linearize_cases import BODY_AND_POINTS
from pymoorfem.system.jacobian import system_matrices
from pymoorfem.system.linear_dynamics import LinearModel
from pymoorfem.system.linearize import Condensation, coupled_matrices, rotation_derivatives
from pymoorfem.physics.rigid import rotation
from pymoorfem.system.system import System

OC4 = "md_5MW_OC4Semi/moordyn.dat"


@pytest.fixture(scope="module")
def body_system(tmp_path_factory):
    path = tmp_path_factory.mktemp("linearize") / "body.dat"
    path.write_text(BODY_AND_POINTS)
    s = System.from_file(path)
    x = s.file_coupled_state()
    x[0] += 3.0
    x[3:6] = [0.1, -0.05, 0.3]          # roll, pitch, yaw [rad]: the rotation's derivatives matter
    s.init(x)
    return s, x


def static_forces(system, x):
    system.init(x)
    return system.forces()


def central_difference_stiffness(system, x0, h):
    K = np.zeros((x0.size, x0.size))
    for j in range(x0.size):
        e = np.zeros(x0.size)
        e[j] = h
        K[:, j] = -(static_forces(system, x0 + e) - static_forces(system, x0 - e)) / (2 * h)
    system.init(x0)
    return K


def test_rotation_derivatives_match_finite_differences():
    angles = np.array([0.3, -0.7, 1.1])
    h = 1e-6
    for j in range(3):
        e = np.zeros(3)
        e[j] = h
        fd = (rotation(angles + e) - rotation(angles - e)) / (2 * h)
        assert np.allclose(rotation_derivatives(angles)[j], fd, atol=1e-9)


def test_system_matrices_are_the_derivatives_of_the_residual(body_system):
    s, _ = body_system
    p = s.problem
    rng = np.random.default_rng(1)
    q, v, a = s.state.q.copy(), rng.normal(scale=0.05, size=p.n), rng.normal(scale=0.05, size=p.n)
    mats = system_matrices(p, q, v, a)
    d = rng.standard_normal(p.n)
    for sd, obj in zip(p.border.slaved_dof, p.border.slaved_object):   # slaved ends move with their point
        u = p.border.object_dof[obj]
        d[sd:sd + 3] = d[u:u + 3]
    rows = np.ones(p.n, dtype=bool)
    for sd in p.border.slaved_dof:
        rows[sd:sd + 3] = False
    h = 1e-6
    for k, matrix in enumerate((mats.K, mats.C, mats.M)):
        plus, minus = [q.copy(), v.copy(), a.copy()], [q.copy(), v.copy(), a.copy()]
        plus[k] += h * d
        minus[k] -= h * d
        fd = (p.residual(*plus) - p.residual(*minus)) / (2 * h)
        exact = matrix @ d
        assert np.abs(fd - exact)[rows].max() <= 1e-6 * np.abs(exact).max(), k


def test_coupled_stiffness_is_the_derivative_of_the_static_forces_body_free_and_coupled_points(body_system):
    s, x0 = body_system
    cm = coupled_matrices(s)
    assert cm.dofs[:6] == ["body1_x", "body1_y", "body1_z", "body1_roll", "body1_pitch", "body1_yaw"]
    assert cm.dofs[6:] == ["point9_x", "point9_y", "point9_z"]
    assert np.allclose(cm.x, x0) and np.allclose(cm.f, s.forces())
    fd = central_difference_stiffness(s, x0, 1e-3)
    assert np.abs(cm.K - fd).max() <= 1e-6 * np.abs(cm.K).max()
    # the geometric terms are needed: without them the moment rows are off by far more
    geometric = Condensation(s).geometric()
    assert np.abs(geometric[3:6, 3:6]).max() > 1e3 * np.abs(cm.K - fd).max()


def test_coupled_stiffness_oc4_points(case):
    s = System.from_file(case(OC4))
    x0 = s.file_coupled_state()
    s.init(x0)
    cm = coupled_matrices(s)
    fd = central_difference_stiffness(s, x0, 1e-3)
    assert np.abs(cm.K - fd).max() <= 1e-6 * np.abs(cm.K).max()
    # the three fairleads are alike (to the 5 digits of the file's coordinates): the same stiffness along
    # their line's direction
    for k, p in enumerate((4, 5, 6)):
        r = np.array(s.points[p - 1].position[:2])
        e = np.append(r / np.linalg.norm(r), 0.0)
        assert e @ cm.K[3 * k:3 * k + 3, 3 * k:3 * k + 3] @ e == pytest.approx(cm.K[3, 3], rel=1e-4)


def test_platform_stiffness_is_the_rigid_projection(case):
    s = System.from_file(case(OC4))
    s.init(s.file_coupled_state())
    cm = coupled_matrices(s)
    K6 = coupled_matrices(s, platform_reference=(0.0, 0.0, 0.0)).K
    # rigid-body projection: K6 = Tᵀ K T (T: points' motion per platform DOF) plus the geometric terms
    # of the moments of the fairlead forces, −[∂arm/∂θ_j × F_p]
    T = np.zeros((9, 6))
    geometric = np.zeros((6, 6))
    for k, p in enumerate((4, 5, 6)):
        arm = np.asarray(s.points[p - 1].position)
        T[3 * k:3 * k + 3, :3] = np.eye(3)
        dR = rotation_derivatives(np.zeros(3))
        T[3 * k:3 * k + 3, 3:] = np.column_stack([d @ arm for d in dR])
        f = np.asarray(s.points[p - 1].net_force)
        for j in range(3):
            geometric[3:, 3 + j] -= np.cross(dR[j] @ arm, f)
    skew_T = T.copy()   # output map: moments of the point forces about the reference
    for k, p in enumerate((4, 5, 6)):
        a = np.asarray(s.points[p - 1].position)
        skew_T[3 * k:3 * k + 3, 3:] = -np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    expected = skew_T.T @ cm.K @ T + geometric
    assert np.allclose(K6, expected, rtol=1e-10, atol=1e-8 * np.abs(K6).max())
    assert K6[0, 0] == pytest.approx(K6[1, 1], rel=1e-3)       # the three-fold symmetry of OC4


def test_damping_is_the_first_order_term_of_the_dynamic_stiffness(body_system):
    s, _ = body_system
    c = Condensation(s)
    cm = c.matrices()
    assert np.allclose(c.dynamic_stiffness(0.0).real, cm.K, rtol=1e-10, atol=1e-10 * np.abs(cm.K).max())
    w = 1e-3
    Z = c.dynamic_stiffness(w)
    assert np.abs(Z.imag / w - cm.C).max() <= 1e-5 * np.abs(cm.C).max()
    # the coupled mass carries the attached point's 2e4 kg on the body's translations, and the lines' own
    for k in range(3):
        assert cm.M[k, k] > 2.0e4


def test_state_space_transfer_is_the_dynamic_stiffness(body_system):
    s, _ = body_system
    model = LinearModel(s)
    ss = model.state_space()
    n = len(model.dofs)
    for w in (0.0, 0.4, 3.0):
        G = ss.transfer(w)
        per_x = G[:, :n] + 1j * w * G[:, n:2 * n] - w * w * G[:, 2 * n:]
        Z = model.condensation.dynamic_stiffness(w)
        assert np.abs(per_x + Z).max() <= 1e-9 * np.abs(Z).max()


def test_modes_of_a_taut_string_without_gravity(tmp_path):
    """A horizontal line pre-stretched between fixed points with no weight: transverse frequencies
    f_n = n/(2L) √(T/m) of the taut string (T = EA ε, L the stretched length)."""
    ea, m, L0, eps = 1.0e7, 10.0, 100.0, 0.01
    text = BODY_AND_POINTS.split("----------------------- BODIES")[0].replace(
        "chain      0.09    77.7066    384.243E6  -0.8        0     1.6    1.0    0.1     0.0",
        f"string     0.01    {m}       {ea}       0           0     0      0      0       0")
    text += f"""---------------------- POINTS ------------------------------------------------
ID    Attachment  X       Y       Z       Mass    Volume  CdA    Ca
(#)   (-)         (m)     (m)     (m)     (kg)    (m^3)   (m^2)  (-)
1     Fixed       0       0       -50     0       0       0      0
2     Coupled     {L0 * (1 + eps)}  0    -50     0       0       0      0
---------------------- LINES -------------------------------------------------
ID   LineType   AttachA  AttachB  UnstrLen  NumSegs  LineOutputs
(#)   (name)     (#)      (#)       (m)       (-)     (-)
1     string     1        2         {L0}      40      -
---------------------- OPTIONS -----------------------------------------------
0             g
1000          WtrDpth
0             TmaxIC
---------------------- OUTPUTS -----------------------------------------------
FairTen1
------------------------- need this line --------------------------------------
"""
    path = tmp_path / "string.dat"
    path.write_text(text)
    s = System.from_file(path)
    s.init(s.file_coupled_state())
    f = LinearModel(s).modes(6).frequencies_hz
    T = ea * eps        # MoorDyn's linear law: N = EA ε
    # the string's mass per stretched length is m/(1 + ε) and its length L0 (1 + ε)
    f1 = 1.0 / (2 * L0 * (1 + eps)) * np.sqrt(T / (m / (1 + eps)))
    assert f[:6] == pytest.approx([f1, f1, 2 * f1, 2 * f1, 3 * f1, 3 * f1], rel=1e-4)


def test_state_space_against_a_small_amplitude_time_domain_run(case):
    """OC4, fairlead 4 moved by A(1 − cos ωt) in surge: the linear model's forces and the nonlinear
    time-domain run agree to 1 % of the force amplitude (the rest is the time step and the quadratic
    drag, both shrinking with dt and A)."""
    s = System.from_file(case(OC4))
    x0 = s.file_coupled_state()
    s.init(x0)
    f0 = s.forces()
    ss = LinearModel(s).state_space()
    n = x0.size
    amplitude, period, dt = 0.002, 10.0, 0.005
    w = 2 * np.pi / period
    t = np.arange(0.0, 2 * period + dt / 2, dt)
    X, Xd, Xdd = (np.zeros((t.size, n)) for _ in range(3))
    X[:, 0] = amplitude * (1 - np.cos(w * t))
    Xd[:, 0] = amplitude * w * np.sin(w * t)
    Xdd[:, 0] = amplitude * w * w * np.cos(w * t)
    forces = [f0] + [s.step(x0 + X[k], Xd[k], dt) for k in range(t.size - 1)]
    nonlinear = np.array(forces) - f0
    _, linear, _ = lsim((ss.A, ss.B, ss.C, ss.D), np.hstack([X, Xd, Xdd]), t)
    late = t > period / 2
    for c in range(3):
        scale = np.abs(nonlinear[late, c]).max()
        assert scale > 10.0
        assert np.abs(nonlinear[late, c] - linear[late, c]).max() <= 0.01 * scale, c
    # other fairleads: still, to Newton's tolerance (pmf_newton_tol 1e-8 of the force scale; the error
    # control's shadow runs refresh the Newton factors, so the converged iterates differ within it)
    assert np.abs(nonlinear[:, 3:]).max() < 1e-8 * np.abs(f0).max()
