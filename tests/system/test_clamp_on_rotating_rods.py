"""Lines with bending stiffness cantilevered on rods that rotate with unknowns of the Newton: free and pinned
rods, rods on free bodies and MoorDyn's zero-length free rods (joints that turn, without inertia, to balance
their lines' moments). The clamp's tangent t₀ = R(θ) q follows the rod's rotation unknowns, and the line's
moment −t₀ × ∂Π_b/∂t₀ enters the rod's moment balance.

* the Newton matrix of a system with every such clamp inverts the central difference of its residual;
* a propped beam: a rigid arm pinned at one end (a Pinned rod) carrying a beam clamped at its other end, the
  beam's far end on a fixed pin. The moments are statically determinate, and the beam's deflection and the
  arm's rotation have a closed form (Euler–Bernoulli): y(x) = (x F(S)/S − F(x))/EI, φ = F(S)/(EI S), with F
  the double integral of the bending moment from the arm's end. MoorDyn 2.7 (the ``moordyn`` package) gives a
  deflection twenty times as large on this file (0.51 m instead of 0.0245 m at mid-span, still moving after
  100 s of its own dynamics), so the closed form is the reference;
* a simply supported beam of two lines joined by a zero-length free rod deflects as the continuous beam,
  5 q L⁴/(384 EI) at mid-span (a pinned joint would be a mechanism): the joint carries the moment;
* the same lines on a zero-length rod that is not free are refused by name.
"""
import numpy as np
import pytest
from decks import moordyn_deck
from numpy.polynomial import Polynomial

import pymoorfem.moordyn as pm
from pymoorfem.errors import UnsupportedFeatureError
from pymoorfem.io import read
from pymoorfem.physics.rigid import rotation_matrix
from pymoorfem.system import System

RHO, G = 1025.0, 9.80665

def deck(tmp_path, ea="1.5e7", ei="1e7", bodies="", rods="", points="", lines="", options="10 WtrDpth"):
    return moordyn_deck(tmp_path / "clamps.dat", "clamps on rotating rods",
                        line_types=f"beam 0.05 100.0 {ea} -1.0 {ei} 1.2 1.0 0.2 0\nrope 0.05 20.0 1e7 -1.0 0 1.2 1.0 0.2 0",
                        rod_types="arm 0.25 100.0 1.0 1.0 0.5 0.5", bodies=bodies, rods=rods, points=points,
                        lines=lines, options=options)


def line_nodes(s, i):
    line = pm.GetLine(s, i)
    return np.array([pm.GetLineNodePos(line, k) for k in range(pm.GetLineNumberNodes(line))])


def test_newton_matrix_inverts_the_difference_of_the_residual(tmp_path):
    """Statics of a free rod clamping lines at both ends, a zero-length free rod joining two lines, a rod on a
    free body, a rod pinned to it and a pinned rod, each clamping a line with EI, from tilted frames:
    J⁻¹ (R(q + εδ) − R(q − εδ))/2ε = δ on the free unknowns (the slaved ends on their exact rigid maps, the
    clamps' tangents on the rotated axes), δ without each rod's roll about its own axis (no line end, clamp or
    load resists it). EA/EI = 100 m⁻² keeps the matrix well enough conditioned for central differences of the residual (with EA = 5e8 N they
    are off by their own truncation, ε² R‴ δ³, amplified along the joint's soft rotation)."""
    path = deck(tmp_path, ea="5e6", ei="5e4", options="100 WtrDpth\n0 TmaxIC",
                bodies="1 Free 0 30 -40 0 0 0 5e3 0 2e3 3 0 0",
                rods="\n".join(["1 arm Free 0 0 -50 4 0 -50 4 -", "2 arm Free 20 0 -45 20 0 -45 0 -",
                                "3 arm Body1 0 0 0 3 0 0 3 -", "4 arm Pinned 0 -30 -40 3 -30 -40 3 -",
                                "5 arm Body1Pinned 0 0 -1 0 3 -1 3 -"]),
                points="\n".join(["1 Fixed -20 0 -100 0 0 0 0", "2 Fixed 40 0 -100 0 0 0 0",
                                  "3 Fixed 30 30 -100 0 0 0 0", "4 Fixed 30 -30 -100 0 0 0 0",
                                  "5 Fixed -20 30 -100 0 0 0 0", "6 Body1 -1 0 0 0 0 0 0",
                                  "7 Fixed 0 60 -100 0 0 0 0"]),
                lines="\n".join(["1 beam 1 R1A 55 8 -", "2 beam R1B R2A 17 6 -", "3 beam R2B 2 60 8 -",
                                 "4 beam R3B 3 67 8 -", "5 rope 5 6 64 6 -", "6 beam R4B 4 67 8 -",
                                 "7 beam R5B 7 64 8 -"]))
    s = System(read(path))
    s.init()
    p = s.problem
    assert p.border.clamps.n == 7   # rod 1 twice, rod 2 twice, rods 3, 4 and 5 once
    s.motion.set_static_pins(0.0)
    rng = np.random.default_rng(5)
    frames = s.motion.frames0.reshape(-1, 3, 3).copy()
    for o in range(len(frames)):
        frames[o] = rotation_matrix(0.1 * rng.normal(size=3)) @ frames[o]
    p.border.rigid.frames[:] = frames.reshape(-1, 9)
    q = p.project(s.state.q.copy())
    delta = np.zeros(p.n)
    delta[p.free] = rng.normal(size=int(p.free.sum()))
    delta[p.rotation_index] *= 0.1
    rolls = []
    for o, spec in enumerate(s.layout.objects):
        if spec.kind == "rod":
            u = s.dofmap.object_slice(o)
            axis = frames[o] @ s.rods[spec.index].axis
            rolls.append((slice(u.stop - 3, u.stop), axis))

    def without_rolls(v):
        for rows, axis in rolls:
            v[rows] -= (v[rows] @ axis) * axis
        return v

    delta = without_rolls(delta)
    eps = 1e-6
    dR = (p.static_residual(p.project(q + eps * delta)) - p.static_residual(p.project(q - eps * delta))) / (2 * eps)
    dR[~p.free] = 0.0
    p.static_residual(p.project(q.copy()))
    dq = without_rolls(p.solve(dR))
    assert np.abs(dq[p.free] - delta[p.free]).max() <= 1e-6 * np.abs(delta).max()


def propped_beam(x, a=2.0, length=10.0, ei=1e7):
    """Downward deflection [m] at x of the beam of the propped case, and the arm's rotation φ [rad]: the arm
    (0 ≤ x ≤ a, net weight w_r per length) pinned at x = 0 and rigidly holding the beam (a ≤ x ≤ a + L, net
    weight q) whose far end is pinned; both submerged."""
    w_r = (100.0 - RHO * np.pi * 0.25 ** 2 / 4) * G
    q = (100.0 - RHO * np.pi * 0.05 ** 2 / 4) * G
    span = a + length
    reaction = (w_r * a * (span - a / 2) + q * length * length / 2) / span
    s = Polynomial([0.0, 1.0])
    moment = reaction * s - w_r * a * (s - a / 2) - q * (s - a) ** 2 / 2
    F = moment.integ(lbnd=a).integ(lbnd=a)
    phi = F(span) / (ei * span)
    return (np.asarray(x) * F(span) / span - F(np.asarray(x))) / ei, phi


def test_beam_on_a_pinned_arm_matches_its_closed_form(tmp_path):
    """The arm rotates by φ = 5.79e-3 rad so that its clamp's moment balances its weight and the beam's shear
    about its pin; the beam's deflection (24.5 mm at most) within 0.5 % of its largest value, the arm's end
    within 0.5 % of a φ."""
    path = deck(tmp_path, rods="1 arm Pinned 0 0 -5 2 0 -5 4 -", points="1 Fixed 12 0 -5 0 0 0 0",
                lines="1 beam R1B 1 10 20 -")
    s = pm.Create(str(path))
    pm.Init(s, [], [])
    x = line_nodes(s, 1)
    tip = np.array(pm.GetRodNodePos(pm.GetRod(s, 1), 4))
    pm.Close(s)
    deflection, phi = propped_beam(x[:, 0])
    assert np.abs(-5.0 - x[:, 2] - deflection).max() <= 5e-3 * deflection.max()
    assert -5.0 - tip[2] == pytest.approx(2.0 * phi, rel=5e-3)
    assert x[0] == pytest.approx(tip, abs=1e-9)          # the line leaves from the arm's end B


def test_zero_length_free_rod_joins_two_lines_into_one_beam(tmp_path):
    """Two 5-m lines of EI = 1e8 N·m² joined by a zero-length free rod, their outer ends pinned 10 m apart: the
    continuous simply supported beam, 5 q L⁴/(384 EI) = 1.251 mm at the joint (within 0.5 %), with one tangent
    across it (its slope zero by symmetry), and the curvature of the continuous beam there (GetLineNodeCurv on
    a system of several lines)."""
    path = deck(tmp_path, ei="1e8", rods="1 arm Free 5 0 -5 5 0 -5 0 -",
                points="1 Fixed 0 0 -5 0 0 0 0\n2 Fixed 10 0 -5 0 0 0 0",
                lines="1 beam 1 R1A 5 10 -\n2 beam R1B 2 5 10 -")
    s = pm.Create(str(path))
    pm.Init(s, [], [])
    left, right = line_nodes(s, 1), line_nodes(s, 2)
    # the curvature at the joint, from either line: M/EI = q L²/(8 EI) (the vertex values: within 5 %)
    at_joint = [pm.GetLineNodeCurv(pm.GetLine(s, 1), 10), pm.GetLineNodeCurv(pm.GetLine(s, 2), 0)]
    pm.Close(s)
    q = (100.0 - RHO * np.pi * 0.05 ** 2 / 4) * G
    assert at_joint == pytest.approx([q * 10.0 ** 2 / (8 * 1e8)] * 2, rel=5e-2)
    exact = 5 * q * 10.0 ** 4 / (384 * 1e8)
    assert -5.0 - left[-1, 2] == pytest.approx(exact, rel=5e-3)
    assert left[-1] == pytest.approx(right[0], abs=1e-12)
    assert left[-2, 2] == pytest.approx(right[1, 2], abs=1e-3 * exact)   # symmetric about the joint
    x = left[:, 0]
    simply_supported = q * x * (10.0 ** 3 - 2 * 10.0 * x ** 2 + x ** 3) / (24 * 1e8)
    assert np.abs(-5.0 - left[:, 2] - simply_supported).max() <= 5e-3 * exact


def test_line_with_ei_on_a_zero_length_fixed_rod_is_refused(tmp_path):
    path = deck(tmp_path, rods="1 arm Fixed 5 0 -5 5 0 -5 0 -",
                points="1 Fixed 0 0 -5 0 0 0 0\n2 Fixed 10 0 -5 0 0 0 0",
                lines="1 beam 1 R1A 5 10 -\n2 beam R1B 2 5 10 -")
    with pytest.raises(UnsupportedFeatureError, match="zero-length rod that is not free") as error:
        System(read(path))
    assert error.value.field == "AttachB"


JOINT_RODS = "1 conn Free -60 0 -80 -60 0 -80 0 -\n2 conn Free 0 0 -60 0 0 -60 0 -"


def joints_deck(path, rods=None, points="", ends=("R1A", "R1B", "R2A", "R2B"), top="Fixed"):
    """Two zero-length joints between a chain of lines with bending stiffness: ``rods`` (the joints, or None:
    no RODS section), points 1 (the anchor) and 2 (the top end, ``top``) and ``points``, lines 1–3 from the
    anchor through ``ends`` (line 1's end B, line 2's ends, line 3's end A) to the top."""
    a, b, c, d = ends
    return moordyn_deck(path, "two zero-length joints between a chain of lines with bending stiffness",
                        line_types="cable 0.1 25 1e7 -1.0 1e6 1.2 1.0 0.2 0\nfloat 0.4 60 1e7 -1.0 1e6 1.2 1.0 0.2 0",
                        rod_types="conn 0.1 25 1.1 1.0 1.1 1.0", bodies=None, rods=rods,
                        points=f"1 Fixed -100 0 -100 0 0 0 0\n2 {top} 60 0 -30 0 0 0 0{points}",
                        lines=f"1 cable 1 {a} 50 25 -\n2 float {b} {c} 70 35 -\n3 cable {d} 2 70 35 -",
                        options="100 WtrDpth\n0.001 dtM\n3e6 kBot\n3e5 cBot\n20 TmaxIC")


def joint_positions(module, path, settle=0):
    """The two joints (line 2's ends) [m] and the lines' top tensions [N] after Init and ``settle`` s of
    dynamics in steps of 1 s."""
    s = module.Create(str(path))
    module.Init(s, [], [])
    for k in range(settle):
        module.Step(s, [], [], float(k), 1.0)
    line = module.GetLine(s, 2)
    last = module.GetLineNumberNodes(line) - 1
    joints = np.array([module.GetLineNodePos(line, 0), module.GetLineNodePos(line, last)])
    tensions = np.array([module.GetLineFairTen(module.GetLine(s, i)) for i in (1, 2, 3)])
    module.Close(s)
    return joints, tensions


def test_zero_length_joints_settle_where_moordyn_settles(tmp_path):
    """A buoyant section between two cables (EI = 1e6 N·m², 30–50 kN of tension) joined by zero-length free rods:
    our static equilibrium beside the real MoorDyn's, whose stationary solver stops far from it (its IC
    tensions are 6.4, 3.6 and 9.3 kN) and whose dynamics then settle within 150 s. The joints agree within
    5 cm (measured 1.3 and 1.4 cm), the tensions within 0.2 % (measured 0.03 %); joints that only pinned
    the lines (free points) would put the second one 0.26 m higher."""
    md = pytest.importorskip("moordyn")
    path = joints_deck(tmp_path / "joints.dat", JOINT_RODS)
    ours, our_tensions = joint_positions(pm, path)
    theirs, their_tensions = joint_positions(md, path, settle=150)
    assert np.abs(ours - theirs).max() < 0.05
    assert our_tensions == pytest.approx(their_tensions, rel=2e-3)
    pins = joints_deck(tmp_path / "pins.dat", points="\n3 Free -60 0 -80 0 0 0 0\n4 Free 0 0 -60 0 0 0 0",
                       ends=("3", "3", "4", "4"))
    pinned, _ = joint_positions(pm, pins)
    assert np.abs(pinned - theirs).max() > 0.2


def surge_history(module, path, settle):
    """Line 3's top tension [N] and the second joint [m] while the host surges its end ±2 m over 20 s (400
    coupling steps of 0.1 s), after Init and ``settle`` s at rest."""
    s = module.Create(str(path))
    x0 = np.array([60.0, 0.0, -30.0])
    module.Init(s, list(x0), [0.0, 0.0, 0.0])
    for k in range(settle):
        module.Step(s, list(x0), [0.0, 0.0, 0.0], float(k), 1.0)
    t, w, out = float(settle), 2 * np.pi / 20.0, []
    for k in range(400):
        tau = 0.1 * k
        x = x0 + [2.0 * np.sin(w * tau), 0.0, 0.0]
        module.Step(s, list(x), [2.0 * w * np.cos(w * tau), 0.0, 0.0], t + tau, 0.1)
        joint = module.GetLineNodePos(module.GetLine(s, 2), 35)
        out.append([module.GetLineFairTen(module.GetLine(s, 3)), joint[0], joint[2]])
    module.Close(s)
    return np.array(out)


def test_zero_length_joints_follow_moordyn_under_host_motion(tmp_path):
    """The joints' deck with its top end driven by the host (surge ±2 m, 20 s): the joint within 3 cm of MoorDyn's
    throughout (measured 1.5 cm after the first 2 s), line 3's top tension within 2.5 % of its mean in RMS after
    the first 2 s (measured 1.2 %; the largest difference, 2.3 kN on a mean of 30 kN, where MoorDyn's tension
    carries its axial ripple)."""
    md = pytest.importorskip("moordyn")
    path = joints_deck(tmp_path / "surge.dat", JOINT_RODS, top="Coupled")
    ours, theirs = surge_history(pm, path, 0), surge_history(md, path, 150)
    later = slice(20, None)
    assert np.hypot(*(ours[later, 1:] - theirs[later, 1:]).T).max() < 0.03
    difference = ours[later, 0] - theirs[later, 0]
    assert np.sqrt(np.mean(difference ** 2)) < 0.025 * theirs[later, 0].mean()
