"""Lines with bending stiffness side by side with MoorDyn (the ``moordyn`` package, run in the same test) on the
r-test inputs with EI: MoorDyn's simply supported beam (static, against Euler–Bernoulli), the same beam
conveying a pressurised fluid (against the beam-column closed form), and the MHK RM1 floating moorings
(EI = 0.8 N·m²: static and dynamic, and the speed of both in the same run), Lowe and Langley's flexible
jumper (EI = 120.8 kN·m², without the host's waves: static and a heave of its top) and the catenary riser of
the VIV case (EI = 10.5 N·m², without VIV: static without and with the current)."""
import logging
import time

import numpy as np
import pytest

md = pytest.importorskip("moordyn")

import pymoorfem.moordyn as pm  # noqa: E402
from pymoorfem.io.motion import parse_harmonic  # noqa: E402
from pymoorfem.studies.compare import compare  # noqa: E402

log = logging.getLogger(__name__)

W, G, EI, L, Z0 = 100.0, 9.80665, 1e7, 10.0, 10.0   # BeamSimplySupported.txt (mass per length, EI, span, height)


def simply_supported(x):
    """Euler–Bernoulli deflection of a simply supported beam under its weight w = m g (out of the water)."""
    return -W * G * x * (L ** 3 - 2 * x * x * L + x ** 3) / (24 * EI)


def initial_shape(module, path, pressure=None):
    s = module.Create(str(path))
    line = module.GetLine(s, 1)
    n = module.GetLineNumberNodes(line)
    if pressure is not None:
        module.SetLinePressBend(line, True)
        module.SetLinePressInt(line, [pressure] * n)
    start = time.perf_counter()
    module.Init(s, [], [])
    elapsed = time.perf_counter() - start
    pos = np.array([module.GetLineNodePos(line, i) for i in range(n)])
    curvature = np.array([module.GetLineNodeCurv(line, i) for i in range(n)])
    module.Close(s)
    return pos, curvature, elapsed


def test_simply_supported_beam_matches_euler_bernoulli_and_moordyn(case):
    path = case("mdc_beam/BeamSimplySupported.txt")
    ours, k_ours, t_ours = initial_shape(pm, path)
    theirs, k_theirs, t_theirs = initial_shape(md, path)
    exact = simply_supported(ours[:, 0])
    middle = len(exact) // 2
    # mid-span sag 12.73 mm: pymoorfem (p = 2, 19 elements) within 1 %, MoorDyn's lumped rod within 3 %
    assert ours[middle, 2] - Z0 == pytest.approx(exact[middle], rel=1e-2)
    assert theirs[middle, 2] - Z0 == pytest.approx(exact[middle], rel=3e-2)
    assert np.abs(ours[:, 2] - Z0 - exact).max() < 0.01 * abs(exact[middle])
    # curvature w q L²/(8 EI) = 1.226e-3 1/m at mid-span, zero at the pins (MoorDyn's K output)
    assert k_ours[middle] == pytest.approx(W * G * L * L / (8 * EI), rel=2e-2)
    assert k_theirs[middle] == pytest.approx(k_ours[middle], rel=5e-2)
    assert k_ours[0] == k_ours[-1] == 0.0 == k_theirs[0]
    log.info("beam: sag %.5f (pymoorfem, %.3f s) %.5f (MoorDyn, %.3f s) exact %.5f m", ours[middle, 2] - Z0,
             t_ours, theirs[middle, 2] - Z0, t_theirs, exact[middle])


def test_pipe_conveying_fluid_bends_as_a_beam_column_like_moordyn(case):
    """MoorDyn's conveying_fluid case: P = 1e-2 w/(A K) with A = π (0.05)²/4, K = 0.00122 1/m. The pressure's
    load −P A_d dt/ds (A_d = π d²/4 of the line) acts as a compression C = P A_d: the mid sag grows by
    12(2 sec u − 2 − u²)/(5u⁴), u = (L/2)√(C/EI)."""
    path = case("mdc_beam/BeamSimplySupported.txt")
    pressure = 1e-2 * W * G / (0.25 * np.pi * 0.05 ** 2 * 0.00122)
    ours, _, _ = initial_shape(pm, path, pressure)
    theirs, _, _ = initial_shape(md, path, pressure)
    u = 0.5 * L * np.sqrt(pressure * 0.25 * np.pi * 0.25 ** 2 / EI)
    amplified = simply_supported(0.5 * L) * 12 * (2 / np.cos(u) - 2 - u * u) / (5 * u ** 4)
    middle = ours.shape[0] // 2
    assert ours[middle, 2] - Z0 == pytest.approx(amplified, rel=2.5e-2)
    assert theirs[middle, 2] - Z0 == pytest.approx(amplified, rel=5e-2)
    # MoorDyn's own acceptance: every inside node below the beam without pressure
    assert np.all(ours[1:-1, 2] - Z0 < simply_supported(ours[1:-1, 0]))


@pytest.mark.slow
def test_mhk_rm1_floating_with_bending_follows_moordyn(case):
    """Six chains with EI = 0.8 N·m² under a 1 m, 10 s surge of the coupled fairleads: the dynamic fairlead and
    anchor tensions follow MoorDyn's (P_d of the paper), and pymoorfem runs at least 10 times faster.

    The static fairlead tension differs from MoorDyn's by 13 % with EI = 0.8 as with EI = 0 (EA = 8.5e9 N:
    the tension of a nearly inextensible chain is set by strains of 3e-5, where MoorDyn's dynamic relaxation,
    stopped at threshIC = 0.1, is not converged), so it is compared with pymoorfem's own EI = 0 run."""
    path = case("mdc_MHK_RM1_Floating/MHK_RM1_Floating_MoorDyn.dat")
    motion = [parse_harmonic(f"point{p}_x:1.0:10", ramp_cycles=1) for p in range(7, 13)]
    res = compare(path, motion, t_end=30.0, dt=0.05, steady_from=15.0)
    wall = res["wall_s"]
    log.info("MHK RM1: wall %.2f s (pymoorfem) vs %.2f s (MoorDyn) for 30 s; per line (P_d fairlead, P_d anchor, "
             "static fairlead difference): %s", wall["pymoorfem"], wall["moordyn"],
             [(f"{ln['Pd_fairlead']:.2e}", f"{ln['Pd_anchor']:.2e}", f"{ln['static_fairlead_rel_diff']:.3f}")
              for ln in res["lines"]])
    assert wall["moordyn"] > 10 * wall["pymoorfem"]
    for line in res["lines"]:
        assert line["Pd_fairlead"] < 0.01, line
        assert line["Pd_anchor"] < 0.25, line
        assert 0.0 < line["static_fairlead_rel_diff"] < 0.15, line
    text = path.read_text().replace("-0.8       0.8  2.4", "-0.8       0.0  2.4")
    cable_path = path.with_name("cable.dat")
    cable_path.write_text(text)
    assert initial_tension(path) == pytest.approx(initial_tension(cable_path), rel=1e-2)


def initial_tension(path) -> float:
    """pymoorfem's static fairlead tension of line 1 [N]."""
    s = pm.Create(str(path))
    x = np.concatenate([pm.GetPointPos(pm.GetPoint(s, p)) for p in range(7, 13)])
    pm.Init(s, x, np.zeros_like(x))
    tension = pm.GetLineFairTen(pm.GetLine(s, 1))
    pm.Close(s)
    return tension


def without(path, old: str, new: str):
    """Edit the copied input ``path`` in place (one exact text replacement; it must occur)."""
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new))
    return path


def static_state(module, path):
    """Line 1 after Init: node positions [m], tension magnitudes [N] and curvatures [1/m], Init's wall time [s]."""
    s = module.Create(str(path))
    coupled = [module.GetPoint(s, i) for i in range(1, module.GetNumberPoints(s) + 1)]
    x = [c for p in coupled if module.GetPointType(p) == -1 for c in module.GetPointPos(p)]
    start = time.perf_counter()
    module.Init(s, x, [0.0] * len(x))
    elapsed = time.perf_counter() - start
    line = module.GetLine(s, 1)
    n = module.GetLineNumberNodes(line)
    pos = np.array([module.GetLineNodePos(line, i) for i in range(n)])
    tension = np.array([np.linalg.norm(module.GetLineNodeTen(line, i)) for i in range(n)])
    curvature = np.array([module.GetLineNodeCurv(line, i) for i in range(n)])
    module.Close(s)
    return pos, tension, curvature, elapsed


@pytest.mark.slow
def test_flexible_jumper_of_lowe_and_langley_follows_moordyn(case):
    """170 m jumper, 68 segments, EA = 5e8 N, EI = 120.8 kN·m² (MoorDyn's lowe_and_langley_2006 input; its
    waves come from the host, so WaveKin = 0 here). Static: shape within 0.1 m over the 100 m span (0.09 m
    measured), tensions within 0.1 % (0.2 % at the ends), curvature within 3 %. Dynamic: a 1 m, 5 s heave of the top, coupling
    step 5 ms: P_d 8e-4 at the top, 2e-7 at the anchor (MoorDyn's own answer moves towards pymoorfem's as its
    coupling step shrinks: its fairlead minimum is 24.0, 19.6, 17.4 kN at 20, 10, 5 ms, pymoorfem's 15.3 kN
    at all three)."""
    path = without(case("mdc_lowe_and_langley_2006/line.txt"), "1             WaveKin",
                   "0             WaveKin")
    ours, t_ours, k_ours, init_ours = static_state(pm, path)
    theirs, t_theirs, k_theirs, init_theirs = static_state(md, path)
    assert np.abs(ours - theirs).max() < 0.1
    # the ends within 0.2 %: pymoorfem's end tension is the support's reaction (with the bending shear),
    # MoorDyn's after Init its end segment's tension (reference §1.6 of compare)
    middle = len(t_ours) // 2
    assert t_ours[middle] == pytest.approx(t_theirs[middle], rel=1e-3)
    assert t_ours[[0, -1]] == pytest.approx(t_theirs[[0, -1]], rel=2.5e-3)
    assert k_ours.max() == pytest.approx(k_theirs.max(), rel=3e-2)
    res = compare(path, [parse_harmonic("point2_z:1.0:5", ramp_cycles=1)], t_end=20.0, dt=0.005)
    line = res["lines"][0]
    assert line["Pd_fairlead"] < 2e-3 and line["Pd_anchor"] < 1e-5, line
    log.info("jumper: Init %.3f s (pymoorfem) vs %.3f s (MoorDyn); 20 s of heave %.2f s vs %.2f s; P_d %.2e, %.2e",
             init_ours, init_theirs, res["wall_s"]["pymoorfem"], res["wall_s"]["moordyn"], line["Pd_fairlead"],
             line["Pd_anchor"])


def test_catenary_riser_of_the_viv_case_matches_moordyn_at_rest(case):
    """23.7 m riser, 100 segments, EI = 10.5 N·m², resting on a frictionless seabed (MoorDyn's viv input
    with Cl = 0, no current: MoorDyn builds its initial state without the current anyway). Shape within
    2 mm over 21 m (0.6 mm measured), tensions within 0.5 % (0.2 %), peak curvature within 1 % (0.2 %)."""
    path = case("mdc_viv/viv.txt")
    without(path, "0.08   0.08   0.7 #", "0.08   0.08   0.0 #")
    without(path, "0.5      FrictionCoefficient", "0.0      FrictionCoefficient")
    without(path, "1        Currents", "0        Currents")
    ours, t_ours, k_ours, init_ours = static_state(pm, path)
    theirs, t_theirs, k_theirs, init_theirs = static_state(md, path)
    assert np.abs(ours - theirs).max() < 2e-3
    assert t_ours == pytest.approx(t_theirs, rel=5e-3)
    assert k_ours.max() == pytest.approx(k_theirs.max(), rel=1e-2)
    log.info("riser: Init %.3f s (pymoorfem) vs %.3f s (MoorDyn)", init_ours, init_theirs)


def settle(module, path, t_end: float, dt: float = 0.05):
    """Line 1's node positions [m] and mid-node tension [N] after ``t_end`` [s] of steps, and their wall time."""
    s = module.Create(str(path))
    module.Init(s, [], [])
    line = module.GetLine(s, 1)
    n = module.GetLineNumberNodes(line)
    start = time.perf_counter()
    for k in range(int(round(t_end / dt))):
        module.Step(s, [], [], k * dt, dt)
    elapsed = time.perf_counter() - start
    pos = np.array([module.GetLineNodePos(line, i) for i in range(n)])
    tension = np.linalg.norm(module.GetLineNodeTen(line, n // 2))
    module.Close(s)
    return pos, tension, elapsed


@pytest.mark.slow
def test_catenary_riser_in_the_current_settles_like_moordyn(case):
    """The same riser in its 0.2 m/s current (frictionless seabed): MoorDyn starts from its still-water state
    and drifts; after 20 s of steps its nodes are within 1 mm of pymoorfem's (0.17 mm measured after 40 s),
    which starts in the current's static equilibrium and stays there; the mid tension (54.2 N, 6 % above the
    still-water 51.2 N) within 0.1 %."""
    path = case("mdc_viv/viv.txt")
    without(path, "0.08   0.08   0.7 #", "0.08   0.08   0.0 #")
    without(path, "0.5      FrictionCoefficient", "0.0      FrictionCoefficient")
    ours, t_ours, wall_ours = settle(pm, path, 20.0)
    theirs, t_theirs, wall_theirs = settle(md, path, 20.0)
    assert np.abs(ours - theirs).max() < 1e-3
    assert t_ours == pytest.approx(t_theirs, rel=1e-3)
    log.info("riser in current: 20 s in %.2f s (pymoorfem) vs %.2f s (MoorDyn)", wall_ours, wall_theirs)


def mid_span_history(module, path, t_end: float, dt: float):
    """Mid node's height above the pins [m] at every coupling step from t = 0, and the steps' wall time [s]."""
    s = module.Create(str(path))
    module.Init(s, [], [])
    line = module.GetLine(s, 1)
    middle = module.GetLineNumberNodes(line) // 2
    z = [module.GetLineNodePos(line, middle)[2]]
    start = time.perf_counter()
    for k in range(int(round(t_end / dt))):
        module.Step(s, [], [], k * dt, dt)
        z.append(module.GetLineNodePos(line, middle)[2])
    elapsed = time.perf_counter() - start
    module.Close(s)
    return np.array(z) - Z0, elapsed


def mean_period(z, dt: float) -> float:
    """Mean time between upward crossings of the mean [s]."""
    zz = z - z.mean()
    c = np.flatnonzero((zz[:-1] < 0) & (zz[1:] >= 0))
    crossings = (c - zz[c] / (zz[c + 1] - zz[c])) * dt
    return float(np.mean(np.diff(crossings)))


@pytest.mark.slow
def test_simply_supported_beam_released_from_its_catenary_vibrates_like_moordyn(case):
    """BeamSimplySupported with TmaxIC = 0: both start from the same catenary (5.3 cm sag) and swing about the
    static sag; over three periods the mid-span histories differ by 3 mm at most (swing 88 mm) and the periods
    by 0.4 % (0.1951 s and 0.1959 s; the linear beam's first mode without tension 0.2013 s, the swing's mean
    stretch stiffens it). MoorDyn needs dtM = 5 µs: at the file's CFL = 0.1 (axial waves only) its bending
    goes unstable within two periods."""
    path = case("mdc_beam/BeamSimplySupported.txt")
    without(path, "40.0          TmaxIC", "0             TmaxIC")
    without(path, "0.1           cfl ", "0.000005      dtM ")
    dt = 1e-3
    ours, wall_ours = mid_span_history(pm, path, 0.6, dt)
    theirs, wall_theirs = mid_span_history(md, path, 0.6, dt)
    assert ours[0] == pytest.approx(theirs[0], abs=1e-4)
    assert np.abs(ours - theirs).max() < 5e-3 and np.sqrt(np.mean((ours - theirs) ** 2)) < 2e-3
    assert mean_period(ours, dt) == pytest.approx(mean_period(theirs, dt), rel=1e-2)
    first_mode = 2 * np.pi / ((np.pi / L) ** 2 * np.sqrt(EI / W))
    assert 0.95 * first_mode < mean_period(ours, dt) < first_mode
    log.info("released beam: periods %.5f s (pymoorfem) %.5f s (MoorDyn), %.5f s (linear, no tension); "
             "0.6 s in %.3f s vs %.3f s", mean_period(ours, dt), mean_period(theirs, dt), first_mode, wall_ours,
             wall_theirs)
