"""Free bodies and rods in the one implicit Newton: analytic checks and the tangent.

* a free body on a vertical rod floats at its hydrostatic draft h = m / (ρ A);
* a pinned rod's small-amplitude pendulum period T = 2π √(I_A / (m g L/2)), I_A = m (L²/3 + d²/16) (MoorDyn's
  rod inertia about its end);
* a body between two taut springs (lines) oscillates with T = 2π √(m / k), k = 2 EA / L;
* a torque-free asymmetric body keeps its kinetic energy ½ ωᵀJω over 10⁴ Lie-group generalised-α steps;
* MoorDyn's EXTERNAL LOADS: at static equilibrium the anchor carries exactly the body's and the line's loads;
* the Newton matrix of a system with a tilted free body inverts the central difference of its residual.
"""
import numpy as np
import pytest
from decks import moordyn_deck

from pymoorfem.io.moordyn_input import read
from pymoorfem.physics.rigid import rotation_matrix
from pymoorfem.system.build import with_option
from pymoorfem.system.system import System

RHO, G = 1025.0, 9.80665

EXT = """---------------------- EXTERNAL LOADS --------------------------------
ID Object Fext Blin Bquad CSys
(#) (name) (N) (Ns/m) (Ns^2/m^2) (-)
1 Body1 1.0417e5|0.5e5|-1.0e4 1.0e3|0.7e3|0.6e2 3.0e3|2.1e3|1.0e4 G
"""

def system(tmp_path, rho_inf=None, **sections):
    fields = dict(line_types="rope 0.05 1.0 1e7 0 0 0 0 0 0", options="100 WtrDpth")
    fields.update(sections)
    model = read(moordyn_deck(tmp_path / "case.dat", **fields))
    if rho_inf is not None:
        model = with_option(model, "pmf_rho_inf", rho_inf)
    return System.from_model(model)


def zero_crossing_period(t, x):
    """Mean period from the upward zero crossings of x(t) − mean(x), linearly interpolated."""
    y = x - 0.5 * (x.max() + x.min())
    up = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
    times = t[up] - y[up] * (t[up + 1] - t[up]) / (y[up + 1] - y[up])
    return float(np.mean(np.diff(times)))


def test_free_body_floats_at_its_hydrostatic_draft(tmp_path):
    """A spar (a vertical rod of diameter 2 m on a free body with mass m, CG low) settles with
    h = m/(ρA) of rod under water: the side pressure of a vertical rod is zero and the end pressure at its
    submerged bottom carries the weight. A linear damper (EXTERNAL LOADS, about critical) settles it."""
    h = 6.0
    area = np.pi
    mass = RHO * area * h
    s = system(tmp_path, rod_types="spar 2.0 0.0 1.2 1.0 1.0 0.0",
               bodies=f"1 free 0 0 0 0 0 0 {mass} 0|0|-8 1e6 0 0 0",
               rods="1 spar Body1 0 0 -10 0 0 5 15 -",
               options="100 WtrDpth\n0 TmaxIC\n" + EXT.replace("1.0417e5|0.5e5|-1.0e4 1.0e3|0.7e3|0.6e2 3.0e3|2.1e3|1.0e4",
                                                             "0 5e4 0"))
    s.init()
    for _ in range(600):
        s.step([], [], 0.1)
    z_body = s.bodies[0].pose[2]
    assert z_body == pytest.approx(10.0 - h, abs=2e-3)
    assert np.allclose(s.bodies[0].pose[3:], 0.0, atol=1e-9)


def test_pinned_rod_small_amplitude_pendulum_period(tmp_path):
    """A rod pinned at its end A, in air above the water, released 2° from hanging straight down."""
    L, d, w = 10.0, 0.2, 50.0
    tilt = np.radians(2.0)
    end_b = (L * np.sin(tilt), 0.0, 30.0 - L * np.cos(tilt))
    s = system(tmp_path, rho_inf=1.0, rod_types=f"bar {d} {w} 0 0 0 0",
               rods=f"1 bar Pinned 0 0 30 {end_b[0]:.12f} 0 {end_b[2]:.12f} 4 -", options="100 WtrDpth\n0 TmaxIC")
    s.init()
    dt, t, x = 0.01, [], []
    for _ in range(1200):
        s.step([], [], dt)
        t.append(s.time)
        x.append(s.rods[0].node_positions()[-1, 0])
    expected = 2 * np.pi * np.sqrt((L ** 2 / 3 + d ** 2 / 16) / (G * L / 2))
    assert zero_crossing_period(np.array(t), np.array(x)) == pytest.approx(expected, rel=2e-3)


def test_body_between_two_taut_lines_oscillates_at_the_spring_frequency(tmp_path):
    """No gravity: a 2000 kg body between two pre-stretched lines (EA = 1e7 N, 9.9 m over 10 m) of small
    mass (0.1 kg/m) along x; k = 2 EA / L_0. The lines' own mass adds 2 × (μL/3) to the moving mass."""
    m, ea, L0, mu = 2000.0, 1e7, 9.9, 0.1
    s = system(tmp_path, rho_inf=1.0, line_types=f"rope 0.01 {mu} {ea} 0 0 0 0 0 0",
               bodies=f"1 free 0.05 0 -20 0 0 0 {m} 0 1e4 0 0 0",
               points="1 Fixed -10 0 -20 0 0 0 0\n2 Fixed 10 0 -20 0 0 0 0\n3 Body1 0 0 0 0 0 0 0",
               lines="1 rope 1 3 9.9 5 -\n2 rope 2 3 9.9 5 -", options="100 WtrDpth\n0 g\n0 TmaxIC")
    s.init()
    dt, t, x = 0.002, [], []
    for _ in range(1000):
        s.step([], [], dt)
        t.append(s.time)
        x.append(s.bodies[0].pose[0])
    k = 2 * ea / L0
    expected = 2 * np.pi * np.sqrt((m + 2 * mu * L0 / 3) / k)
    assert zero_crossing_period(np.array(t), np.array(x)) == pytest.approx(expected, rel=5e-3)


def test_torque_free_body_conserves_its_kinetic_energy_over_ten_thousand_steps(tmp_path):
    """No gravity, no water: an asymmetric body (I = 1, 2, 3 × 10⁴ kg·m²) spinning about a tilted axis;
    ρ∞ = 1 (no numerical dissipation). The energy ½ωᵀJω stays within 10⁻⁴ and the angular momentum
    J ω (world frame) within 10⁻³ of its start over 10⁴ steps of ω Δt = 0.02 rad."""
    inertia = np.array([1e4, 2e4, 3e4])
    s = system(tmp_path, rho_inf=1.0, rod_types="stub 0.01 0 0 0 0 0",
               bodies="1 free 0 0 50 0 0 0 1000 0 1e4|2e4|3e4 0 0 0",
               rods="1 stub Body1 0 0 0 0 0 0.1 1 -", options="100 WtrDpth\n0 g\n0 rho\n0 TmaxIC")
    s.init()
    u = s.dofmap.object_slice(0).start + 3
    omega = np.array([0.3, 0.1, 1.0])
    s.state.v[u:u + 3] = omega

    def energy_momentum():
        R = s.state.frames[0].reshape(3, 3)
        w = s.state.v[u:u + 3]
        J = R @ np.diag(inertia) @ R.T
        return 0.5 * w @ J @ w, J @ w

    e0, h0 = energy_momentum()
    dt = 0.02 / np.linalg.norm(omega)
    for _ in range(10_000):
        s.step([], [], dt)
    e1, h1 = energy_momentum()
    assert abs(e1 / e0 - 1.0) < 1e-4
    assert np.linalg.norm(h1 - h0) < 1e-3 * np.linalg.norm(h0)
    assert abs(np.linalg.det(s.state.frames[0].reshape(3, 3)) - 1.0) < 1e-12




def test_external_loads_are_carried_by_the_anchor_at_equilibrium(tmp_path):
    """r-test md_BdyExtLdDmpg's body hanging on one line from a fixed point, with a constant force: the
    fixed point's reaction balances the body's weight, the force and the line's wet weight, less the buoyancy
    of the upper part of its sections at the fixed point on the surface (kernels/surface.h: over the
    half-height h = R sin φ above the surface, ρ g A h (2/3π) / (|t_z| Λ) with the top's tangent and stretch)."""
    mass, length, mu, d = 2.1244e4, 48.0, 35.0, 0.124
    s = system(tmp_path, line_types=f"nylon {d} {mu} 5e6 -1 0 1 0 1 0",
               bodies=f"1 free 0 0 -50 0 0 0 {mass} 0 0 0 0 0",
               points="1 Body1 0 0 0 0 0 0 0\n2 Fixed 0 0 0 0 0 0 0",
               lines="1 nylon 2 1 48 10 -", options="100 WtrDpth\n" + EXT)
    s.init()
    fa, _ = s.line_end_forces(0)
    line_wet = (mu - RHO * np.pi * d ** 2 / 4) * length * G
    top = s.state.q[:6].reshape(2, 3)                            # the line's first two nodes, from z = 0
    chord = top[1] - top[0]
    t = chord / np.linalg.norm(chord)
    stretch = np.linalg.norm(chord) / (length / (s.lines[0].cable.basis.mesh.n_elements
                                                 * s.lines[0].cable.basis.mesh.order))
    dry = RHO * G * np.pi * d ** 2 / 4 * (0.5 * d * np.hypot(t[0], t[1])) * 2 / (3 * np.pi) / (abs(t[2]) * stretch)
    loads = np.array([1.0417e5, 0.5e5, -1.0e4 - mass * G - line_wet - dry])
    assert np.allclose(-fa, -loads, rtol=1e-6) or np.allclose(fa, -loads, rtol=1e-6)
    # the body hangs along the line's chord, away from the force
    offset = s.bodies[0].pose[:3]
    assert offset[0] > 0 and offset[1] > 0 and offset[2] < -40


def test_newton_matrix_inverts_the_difference_of_the_residual(tmp_path):
    """Statics of a tilted free body with rods on four lines: J⁻¹ (R(q + εδ) − R(q − εδ)) / 2ε = δ on the free
    unknowns, the slaved line ends following the exact rigid map (the condensation with T, the objects'
    own block, the rod hydrostatics), δ without the pinned rod's roll (which has neither stiffness nor
    residual)."""
    s = system(tmp_path, line_types="chain 0.1 50 5e8 0 0 1 0 1 0", rod_types="can 3 500 0.8 1 0.6 0.5",
               bodies="1 free 0 0 -5 0 0 0 2e4 0|0|-2 1e5 10 4 0.5",
               rods="1 can Body1 0 0 -6 0 0 4 5 -\n2 can Body1Pinned 3 0 -1 6 0 -3 3 -",
               points="\n".join(["1 Body1 2 0 -6 0 0 0 0", "2 Body1 -2 0 -6 0 0 0 0", "3 Body1 0 2 -6 0 0 0 0",
                                 "4 Body1 0 -2 -6 0 0 0 0", "5 Fixed 60 0 -100 0 0 0 0", "6 Fixed -60 0 -100 0 0 0 0",
                                 "7 Fixed 0 60 -100 0 0 0 0", "8 Fixed 0 -60 -100 0 0 0 0"]),
               lines="\n".join(f"{i} chain {i + 4} {i} 110 10 -" for i in range(1, 5)),
               options="100 WtrDpth\n0 TmaxIC")
    s.init()
    p = s.problem
    s.motion.set_static_pins(0.0)
    p.border.rigid.frames[:] = (rotation_matrix([0.2, -0.1, 0.3]) @ s.motion.frames0.reshape(-1, 3, 3)).reshape(-1, 9)
    rng = np.random.default_rng(3)
    q = s.state.q.copy()
    b = s.dofmap.object_slice(0)
    q[b.start + 3:b.start + 6] = [0.05, 0.1, -0.02]
    p.project(q)
    delta = np.zeros(p.n)
    delta[p.free] = rng.normal(size=int(p.free.sum()))
    delta[p.rotation_index] *= 0.1
    # the pinned rod carries no line: in statics it has no stiffness about its own axis (roll); δ keeps to
    # the directions it resists
    r = s.dofmap.object_slice(1)
    _, _, own = p.tangent(p.project(q.copy()), np.zeros(p.n), np.zeros(p.n))
    rows = np.arange(r.start, r.stop) - s.dofmap.n_line_dof
    u, sv, vt = np.linalg.svd(own[np.ix_(rows, rows)])
    kept = vt[sv > 1e-6 * sv[0]]
    assert kept.shape[0] == 2
    delta[r] = kept.T @ (kept @ delta[r])
    eps = 1e-6
    plus = p.static_residual(p.project(q + eps * delta))
    minus = p.static_residual(p.project(q - eps * delta))
    dR = (plus - minus) / (2 * eps)
    dR[~p.free] = 0.0
    p.static_residual(p.project(q.copy()))
    dq = p.solve(dR)
    dq[r] = kept.T @ (kept @ dq[r])      # the roll is undetermined (a round-off-sized pivot)
    assert np.allclose(dq[p.free], delta[p.free], rtol=0, atol=1e-5 * np.abs(delta).max())


def test_bodies_and_rods_r_test_starts_at_rest(case):
    """r-test mdc_BodiesAndRods: a 1000-t body whose two 10-m rods stand above the water in the file, on three
    slack nylon lines and a cable with a buoyant section. The static solve (the relaxation of its swinging
    body, then Newton) finds where it floats: the rods submerged to carry its weight, and the body does not
    move afterwards (from the file's positions it falls 14 m within 3 s, MoorDyn's run)."""
    import pymoorfem.moordyn as pm
    s = pm.Create(str(case("mdc_BodiesAndRods/BodiesAndRods.dat")))
    pm.Init(s, [], [])
    body = pm.GetBody(s, 1)
    start = np.array(pm.GetBodyState(body)[0])
    assert -9.0 < start[2] < -8.0                     # the rods' bottoms (at z₀ + 2 m) well under water
    for _ in range(40):
        pm.Step(s, [], [], 0.0, 0.5)
    end = np.array(pm.GetBodyState(body)[0])
    assert abs(end[2] - start[2]) < 0.01 and abs(end[4] - start[4]) < 1e-3   # heave [m] and pitch [rad]
    pm.Close(s)


def test_pinned_rod_on_a_falling_body_does_not_tip(tmp_path):
    """Equivalence principle: a leaning rod pinned to a body in free fall (in air, no line) feels no gravity
    torque in the body's frame and keeps its angle, while the body falls ½ g t². (MoorDyn 2.7.2 tips such a
    rod as if its pin were held: on mdc_BodiesAndRods' body and rods hung on one slack line, falling from the
    file's position, the tip of its pinned rod moves 0.37 m within 0.5 s, pymoorfem's not at all, while the
    two bodies fall alike, −1.226 m; MoorDyn's rotation of a pinned rod leaves out its pin's acceleration.)"""
    s = system(tmp_path, rod_types="pole 0.5 50 1.0 1.0 0.5 0.5", bodies="1 free 0 0 200 0 0 0 5000 0 2000 0 0 0",
               rods="1 pole Body1Pinned 0 0 0 3 0 12 4 -", options="300 WtrDpth\n0 TmaxIC")
    s.init()
    tip0 = s.rods[0].node_positions()[-1] - s.rods[0].position
    for _ in range(20):
        s.step(np.zeros(0), np.zeros(0), 0.05)
    assert abs(s.bodies[0].pose[2] - (200.0 - 0.5 * G * 1.0 ** 2)) < 1e-6 * 200
    tip = s.rods[0].node_positions()[-1] - s.rods[0].position
    np.testing.assert_allclose(tip, tip0, atol=1e-8)


def test_external_damping_settles_the_body_where_newton_puts_it(case):
    """r-test md_BdyExtLdDmpg (dtIC 0: no IC, as MoorDyn): from the file's position the body, pulled by its
    constant force and held back by its EXTERNAL LOADS damping, settles within 1 % of the equilibrium the
    static Newton finds for the same file with an IC (dtIC 1)."""
    import pymoorfem.moordyn as pm
    path = case("md_BdyExtLdDmpg/moordyn.dat")
    with_ic = path.with_name("with_ic.dat")
    with_ic.write_text(path.read_text().replace("0.0      dtIC", "1.0      dtIC"))
    poses = []
    for p, steps in ((path, 1200), (with_ic, 0)):
        s = pm.Create(str(p))
        pm.Init(s, [], [])
        body, late = pm.GetBody(s, 1), []
        for k in range(steps):
            pm.Step(s, [], [], 0.0, 0.05)
            if k >= steps - 200:
                late.append(pm.GetBodyState(body)[0][:3])
        poses.append(np.mean(late, axis=0) if late else np.array(pm.GetBodyState(body)[0][:3]))
        pm.Close(s)
    settled, equilibrium = poses
    assert equilibrium[0] > 15 and equilibrium[2] < -40           # it hangs away from the force
    np.testing.assert_allclose(settled, equilibrium, atol=0.01 * np.linalg.norm(equilibrium))
