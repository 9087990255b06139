"""Statics that cannot fail on easy systems: slack, weightless, neutrally buoyant and buoyant lines, lines
hanging vertically, pendulums started far from their equilibrium, degenerate catenary starts. Each
equilibrium is checked against its closed form (a straight line whose tension varies linearly with the
arc length: the quadratic elements represent it exactly)."""
import logging

import numpy as np
import pytest

from pymoorfem.fem.basis import LineBasis
from pymoorfem.fem.mesh import Mesh1D
from pymoorfem.io import generator as G
from pymoorfem.physics.cable import Cable
from pymoorfem.physics.ends import FixedEnd, ForceEnd
from pymoorfem.physics.environment import Environment
from pymoorfem.physics.materials import MoorDynLinear
from pymoorfem.physics.reference_curves import straight
from pymoorfem.physics.section import LineSection
from pymoorfem.system import System
from pymoorfem.system.line import LineSolver

G0 = 9.80665


def neutral(diameter, rho=1025.0):
    """The mass per length of a line as dense as the water [kg/m]."""
    return rho * np.pi / 4 * diameter ** 2


def system(tmp_path, mass_per_length, ea, points, length, options=(), diameter=0.1, n=20):
    """A one-line system: points [(type, xyz, mass, volume)], line from point 1 to point 2."""
    moor = G.Mooring(folder=tmp_path)
    mat = G.LineMaterial("l", diameter, mass_per_length, ea, 0.0, 0, 0.0, 0.0, 0.0, 0.0)
    moor.AddLineMaterial(mat)
    made = []
    for kind, xyz, mass, volume in points:
        made.append(G.Point(kind, xyz, mass, volume, 0, 0))
        moor.AddPoint(made[-1])
    moor.AddLine(G.Line(mat, G.LinePoint(made[0]), G.LinePoint(made[1]), length, n))
    for name, value in (("WtrDpth", 500.0),) + tuple(options):
        moor.AddOption(G.Option(name, value))
    s = System.from_file(moor.write(tmp_path / "system.txt"))
    s.init(s.file_coupled_state())
    R = s.static_residual()
    assert np.max(np.abs(R[s.free])) <= 1e-7 * s.force_scale(R)
    return s


def free_point(s):
    return next(p for p in s.points if p.kind.name == "FREE")


@pytest.fixture(autouse=True)
def quiet_options(caplog):
    caplog.set_level(logging.ERROR, logger="pymoorfem.io")


@pytest.mark.parametrize("start", [[0, 0, -100], [30, 0, -80], [60, 0, -30]])
def test_neutrally_buoyant_slack_line_holding_a_mass_hangs_straight_down(tmp_path, start):
    """MoorDyn's lifting system (its IC time of 1 ms included): slack at the start, the mass hangs
    L(1 + mg/EA) below the anchor, wherever it starts."""
    L, ea, mass = 100.5, 1e9, 1e3
    s = system(tmp_path, neutral(0.1, 1000.0), ea, [("Fixed", [0, 0, 0], 0, 0), ("Free", start, mass, 0)], L,
               options=(("WtrDnsty", 1000.0), ("TmaxIC", 1e-3)))
    np.testing.assert_allclose(free_point(s).position, [0, 0, -L * (1 + mass * G0 / ea)], rtol=0, atol=1e-6)
    # node tensions point from the anchor (node 0) towards the mass: straight down
    np.testing.assert_allclose(s.line_node_tensions(0)[:, 2], -mass * G0, rtol=1e-6)


@pytest.mark.parametrize("start, ea, mass, line_mass", [
    ([70.72, 0, -70.72], 1e9, 1e3, None),   # taut at 45 degrees
    ([100, 0, 0], 1e9, 1e3, None),          # horizontal
    ([86.6, 0, -50], 1e11, 1e5, None),      # a stiff line at 60 degrees (strain 1e-5)
    ([70.7, 0, -70.7], 1e7, 1e3, 1e-3),     # a nearly weightless light line
])
def test_pendulum_swings_to_its_equilibrium(tmp_path, start, ea, mass, line_mass):
    L, d = 100.0, 0.1 if line_mass is None else 0.01
    m = neutral(d) if line_mass is None else line_mass
    s = system(tmp_path, m, ea, [("Fixed", [0, 0, 0], 0, 0), ("Free", start, mass, 0)], L, diameter=d)
    w = (m - neutral(d)) * G0                 # the line's submerged weight per length [N/m]
    W = mass * G0
    depth = L + (W * L + 0.5 * w * L * L) / ea
    np.testing.assert_allclose(free_point(s).position, [0, 0, -depth], rtol=0, atol=1e-6)


def test_line_hanging_vertically_from_a_slack_start(tmp_path):
    """A chain hanging vertically (no catenary) with a mass at its foot, started 10 m short of its length:
    T(s) = W + w s from the foot up, so the foot hangs L + (W L + w L²/2)/EA below the top."""
    L, ea, m, mass = 100.0, 1e9, 100.0, 1e3
    s = system(tmp_path, m, ea, [("Fixed", [0, 0, 0], 0, 0), ("Free", [0, 0, -90], mass, 0)], L)
    w = (m - neutral(0.1)) * G0
    W = mass * G0
    np.testing.assert_allclose(free_point(s).position, [0, 0, -(L + (W * L + 0.5 * w * L * L) / ea)],
                               rtol=0, atol=1e-6)
    fa, _ = s.line_end_forces(0)
    np.testing.assert_allclose(fa, [0, 0, -(W + w * L)], rtol=1e-6)


def test_buoyant_riser_stands_up_from_a_slack_start(tmp_path):
    """A buoyant line anchored at the seabed lifting a buoy, started slack and to the side: it stands
    vertical, T = B + |w|(L − s) from the anchor, its top at L + (B L + |w| L²/2)/EA above it."""
    L, ea, m, d, volume, buoy_mass = 100.0, 1e8, 50.0, 0.5, 2.0, 10.0
    s = system(tmp_path, m, ea, [("Fixed", [0, 0, -500], 0, 0), ("Free", [20, 0, -450], buoy_mass, volume)], L,
               diameter=d)
    lift = -(m - neutral(d)) * G0             # upward force per length [N/m]
    B = (1025.0 * volume - buoy_mass) * G0
    top = -500 + L + (B * L + 0.5 * lift * L * L) / ea
    np.testing.assert_allclose(free_point(s).position, [0, 0, top], rtol=0, atol=1e-6)


def test_slack_neutrally_buoyant_line_between_fixed_points_carries_nothing(tmp_path):
    s = system(tmp_path, neutral(0.1), 1e9, [("Fixed", [0, 0, -200], 0, 0), ("Fixed", [50, 0, -150], 0, 0)],
               100.0)
    fa, fb = s.line_end_forces(0)
    np.testing.assert_allclose(np.concatenate([fa, fb]), 0.0, atol=1e-6)


def test_degenerate_catenary_start_of_a_slack_vertical_chain(tmp_path):
    """Fairlead 1 mm off the vertical of the anchor, 80 m above it, 100 m of chain: the catenary equations
    have no useful solution; the excess chain piles on the seabed and the fairlead carries the weight of
    the hanging 80 m."""
    L, m = 100.0, 100.0
    s = system(tmp_path, m, 1e9, [("Fixed", [0, 0, -500], 0, 0), ("Fixed", [1e-3, 0, -420], 0, 0)], L)
    w = (m - neutral(0.1)) * G0
    _, fb = s.line_end_forces(0)
    assert abs(fb[2] / (-w * 80.0) - 1) < 1e-3


@pytest.mark.parametrize("end_b", [[100, 0, 0], [60, 0, -30], [0, 0, -99]])
def test_line_solver_neutral_line_with_a_hanging_load(end_b):
    """One line alone (LineSolver), a force end: from a horizontal, an inclined and a vertical reference it
    hangs straight down, L(1 + W/EA) long."""
    L, ea, W = 100.0, 1e9, 9806.65
    sec = LineSection(0.1, neutral(0.1), MoorDynLinear(ea))
    basis = LineBasis.build(Mesh1D.uniform(L, 20, 2), straight(np.zeros(3), np.array(end_b, float), L))
    line = LineSolver(Cable(basis, sec, Environment()), FixedEnd(np.zeros(3)), ForceEnd(np.array([0, 0, -W])))
    line.solve_static()
    np.testing.assert_allclose(line.positions()[-1], [0, 0, -L * (1 + W / ea)], rtol=0, atol=1e-6)


def test_pendulum_init_reaches_the_equilibrium_moordyn_stops_short_of(tmp_path):
    """The difference the README states: a 1e5 kg mass on a 100.5 m neutrally buoyant line, 10 m to the
    side. pymoorfem's Init hangs it straight down with no net force; the real MoorDyn's stationary solver
    leaves it near where it started, pulled sideways by ~10 % of its weight; with TmaxIC 0 pymoorfem starts
    from the file's shape too."""
    md = pytest.importorskip("moordyn")
    import pymoorfem.moordyn as pm
    opts = (("WtrDnsty", 1000.0), ("CFL", 0.1), ("TmaxIC", 10000.0), ("threshIC", 1e-4), ("dtIC", 1.0))
    W = 1e5 * G0
    results = {}
    for tmax in (10000.0, 0.0):
        folder = tmp_path / f"tmax{tmax:g}"
        folder.mkdir()
        moor = G.Mooring(folder=folder)
        mat = G.LineMaterial("main", 0.1, neutral(0.1, 1000.0), 1e9, -0.01, 0, 0.0, 0.0, 0.0, 0.0)
        moor.AddLineMaterial(mat)
        anchor, mass = G.Point("Fixed", [0, 0, 0], 0, 0, 0, 0), G.Point("Free", [10, 0, -100], 1e5, 0, 0, 0)
        moor.AddPoint(anchor)
        moor.AddPoint(mass)
        moor.AddLine(G.Line(mat, G.LinePoint(anchor), G.LinePoint(mass), 100.5, 20))
        for name, value in opts[:2] + (("TmaxIC", tmax),) + opts[3:] + (("WtrDpth", 500.0),):
            moor.AddOption(G.Option(name, value))
        path = moor.write(folder / "pendulum.txt")
        for label, mod in (("pymoorfem", pm), ("moordyn", md)):
            s = mod.Create(str(path))
            mod.Init(s, [], [])
            p = mod.GetPoint(s, 2)
            results[label, tmax] = (np.array(mod.GetPointPos(p)), np.array(mod.GetPointForce(p)))
            mod.Close(s)
    x, f = results["pymoorfem", 10000.0]
    np.testing.assert_allclose(x, [0, 0, -100.5 * (1 + W / 1e9)], atol=1e-6)
    assert np.linalg.norm(f) < 1e-6 * W
    x_md, f_md = results["moordyn", 10000.0]
    assert x_md[0] > 9.0 and abs(f_md[0]) > 0.05 * W        # MoorDyn's Init: far from the vertical, not at rest
    np.testing.assert_allclose(results["pymoorfem", 0.0][0], [10, 0, -100], atol=1e-9)   # no IC: the file's shape
