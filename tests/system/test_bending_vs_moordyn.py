"""Lines with bending stiffness side by side with MoorDyn (the ``moordyn`` package, run in the same test) on the
r-test inputs with EI: MoorDyn's simply supported beam (static, against Euler–Bernoulli), the same beam
conveying a pressurised fluid (against the beam-column closed form), and the MHK RM1 floating moorings
(EI = 0.8 N·m²: static and dynamic, and the speed of both in the same run)."""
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
    log.info("MHK RM1: wall %.2f s (pymoorfem) vs %.2f s (MoorDyn) for 30 s", wall["pymoorfem"], wall["moordyn"])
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
