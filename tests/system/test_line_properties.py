"""Line properties changed during a simulation (MoorDyn's SetLineUnstretchedLength, …Vel,
SetLineConstantEA): through the system, the ``moordyn`` module, and side by side with the real MoorDyn."""
import logging

import numpy as np
import pytest

import pymoorfem.moordyn as pm
from pymoorfem.errors import ParameterError
from pymoorfem.io import generator as G
from pymoorfem.system import System

G0 = 9.80665


def write_system(folder, line_mass, ea, points, length, n=20, ba=0.0, options=()):
    moor = G.Mooring(folder=folder)
    mat = G.LineMaterial("l", 0.1, line_mass, ea, ba, 0, 0.0, 0.0, 0.0, 0.0)
    moor.AddLineMaterial(mat)
    made = []
    for kind, xyz, mass in points:
        made.append(G.Point(kind, xyz, mass, 0, 0, 0))
        moor.AddPoint(made[-1])
    moor.AddLine(G.Line(mat, G.LinePoint(made[0]), G.LinePoint(made[1]), length, n))
    for name, value in (("WtrDpth", 500.0), ("WtrDnsty", 1000.0)) + tuple(options):
        moor.AddOption(G.Option(name, value))
    return moor.write(folder / "system.txt")


NEUTRAL = 1000.0 * np.pi / 4 * 0.1 ** 2


@pytest.fixture(autouse=True)
def quiet_options(caplog):
    caplog.set_level(logging.ERROR, logger="pymoorfem.io")


@pytest.fixture
def hanging(tmp_path):
    """A 1 t mass on a neutrally buoyant 100 m line (MoorDyn's lifting system, without its dtM)."""
    path = write_system(tmp_path, NEUTRAL, 1e9, [("Fixed", [0, 0, 0], 0), ("Free", [0, 0, -100], 1e3)], 100.0)
    s = System.from_file(path)
    s.init()
    return s


def test_new_length_before_init_sets_the_equilibrium(hanging):
    s = hanging
    s.set_line_unstretched_length(0, 80.0)
    s.init()
    np.testing.assert_allclose(s.points[1].position, [0, 0, -80.0 * (1 + 1e3 * G0 / 1e9)], atol=1e-6)
    assert pm.GetLineUnstretchedLength(pm.GetLine(_instance(s), 1)) == 80.0


def test_new_ea_changes_the_stretch_at_once_and_the_equilibrium(hanging):
    s = hanging
    strain = 1e3 * G0 / 1e9
    s.set_line_axial_stiffness(0, 2e8)
    # the nodes stay: the same strain now carries five times less tension
    np.testing.assert_allclose(-s.line_node_tensions(0)[:, 2], 2e8 * strain, rtol=1e-6)
    s.init()
    np.testing.assert_allclose(s.points[1].position[2], -100.0 * (1 + 1e3 * G0 / 2e8), atol=1e-6)


def test_reeling_changes_length_continuously_and_the_weight_follows(tmp_path):
    """A chain reeled in at 0.2 m/s over internal steps of 0.05 s: L(t) = L0 − 0.2 t, the lumped node
    weights sum to w L(t), and the slowly lifted mass hangs at the static depth of the current length."""
    m, ea, mass = 40.0, 1e9, 1e3
    path = write_system(tmp_path, m, ea, [("Fixed", [0, 0, 0], 0), ("Free", [0, 0, -100], mass)], 100.0,
                        ba=-1.0, options=(("pmf_dt", 0.05),))
    s = System.from_file(path)
    s.init()
    s.set_line_unstretched_length_rate(0, -0.2)
    w = (m - NEUTRAL) * G0
    for k in range(1, 41):
        s.step([], [], 0.5)
        L = 100.0 - 0.2 * 0.5 * k
        assert s.lines[0].unstretched_length == pytest.approx(L, rel=1e-12)
        np.testing.assert_allclose(np.sum(s.line_node_weights(0)[:, 2]), -w * L, rtol=1e-12)
    static = L + (mass * G0 * L + 0.5 * w * L * L) / ea
    assert abs(s.points[1].position[2] + static) < 2e-3       # quasi-static: 0.2 m/s, a 20 s pendulum
    assert abs(s.points[1].velocity[2] - 0.2) < 2e-2


def test_reeled_in_completely_is_an_error(hanging):
    s = hanging
    s.set_line_unstretched_length_rate(0, -1.0)
    s.set_internal_dt(0.25)
    s.set_line_unstretched_length(0, 0.2)   # less than one internal step of reeling
    with pytest.raises(ParameterError, match="reeled in completely"):
        s.step([], [], 1.0)


def test_state_round_trip_carries_lengths_rates_and_ea(hanging, tmp_path):
    s = hanging
    s.set_line_axial_stiffness(0, 5e8)
    s.set_line_unstretched_length_rate(0, -0.5)
    s.step([], [], 1.0)
    blob = s.serialize()
    s.step([], [], 1.0)
    other = System.from_model(s.model)
    other.deserialize(blob)
    assert other.lines[0].unstretched_length == pytest.approx(99.5, rel=1e-12)
    assert other.lines[0].cable.section.material.ea == 5e8
    other.step([], [], 1.0)
    np.testing.assert_array_equal(other.state.q, s.state.q)


def test_moordyn_module_setters_and_their_errors(tmp_path):
    path = write_system(tmp_path, NEUTRAL, 1e9, [("Fixed", [0, 0, 0], 0), ("Free", [0, 0, -100], 1e3)], 100.0)
    sys_ = pm.Create(str(path))
    line = pm.GetLine(sys_, 1)
    assert pm.SetLineConstantEA(line, 3e8) == 0 and pm.GetLineConstantEA(line) == 3e8
    assert pm.SetLineUnstretchedLength(line, 90.0) == 0 and pm.GetLineUnstretchedLength(line) == 90.0
    assert pm.SetLineUnstretchedLengthVel(line, 0.1) == 0
    for call, value in ((pm.SetLineConstantEA, -1.0), (pm.SetLineUnstretchedLength, 0.0),
                        (pm.SetLineUnstretchedLengthVel, float("nan"))):
        with pytest.raises(pm.MoorDynError) as err:
            call(line, value)
        assert err.value.code == pm.ERRCODE_INVALID_VALUE
    pm.Close(sys_)


def test_shorter_taut_line_tension_as_the_real_moordyn(tmp_path):
    """A taut 100 m line between fixed points 101 m apart, shortened to 99 m: both pymoorfem and MoorDyn
    settle to the tension EA(101/99 − 1) of a straight line."""
    md = pytest.importorskip("moordyn")
    ea = 1e7
    path = write_system(tmp_path, NEUTRAL, ea, [("Fixed", [0, 0, -100], 0), ("Fixed", [101, 0, -100], 0)], 100.0,
                        n=10, ba=-1.0, options=(("dtM", 1e-4),))
    expected = ea * (101.0 / 99.0 - 1.0)
    results = {}
    for name, mod in (("moordyn", md), ("pymoorfem", pm)):
        s = mod.Create(str(path))
        mod.Init(s, [], [])
        line = mod.GetLine(s, 1)
        mod.SetLineUnstretchedLength(line, 99.0)
        for k in range(20):
            mod.Step(s, [], [], 0.1 * k, 0.1)
        results[name] = (mod.GetLineUnstretchedLength(line), mod.GetLineFairTen(line))
        mod.Close(s)
    for name, (length, tension) in results.items():
        assert length == 99.0, name
        assert tension == pytest.approx(expected, rel=2e-3), name


def _instance(system):
    """A moordyn-module handle around an existing system (for the getters)."""
    from pymoorfem.facade.core import _Instance
    return _Instance(system, str(system.model.path))
