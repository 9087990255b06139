"""The coupling step in one compiled call (pymoorfem/system/coupled_step.py) is the general path's step bit
for bit: the same forces, states, Newton iterations and factorisations over a long OC4 run, whichever path
each step takes, across a saved and restored state, after a rejected motion, and through halved steps."""
import numpy as np
import pytest

from pymoorfem.errors import NaNError
from pymoorfem.io.moordyn_input import read
from pymoorfem.io.motion import parse_harmonic
from pymoorfem.studies.driver import PrescribedMotion
from pymoorfem.system import System
from pymoorfem.system.build import with_option

OC4 = "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat"
DT = 0.0125


def _system(path, compiled: bool):
    model = with_option(read(path), "pmf_dt", 0.0)   # one implicit step per coupling step
    s = System.from_model(model)
    assert s._coupled_step is not None   # OC4's lines between fixed and coupled points suit it
    if not compiled:
        s._coupled_step = None
    return s


def _motion(path):
    return PrescribedMotion(read(path), [parse_harmonic(f"point{p}_x:2:10", ramp_cycles=1) for p in (4, 5, 6)])


def _run(s, motion, steps, every=None):
    """Forces and Newton iterations of ``steps`` coupling steps from s.time; with ``every``, the compiled
    path on the steps k % every == 0 only (the general path on the others)."""
    compiled = s._coupled_step
    forces, iterations = [], []
    k0 = int(round(s.time / DT))
    for k in range(k0, k0 + steps):
        if every is not None:
            s._coupled_step = compiled if k % every == 0 else None
        forces.append(s.step(*motion(k * DT), DT))
        iterations.append(s.newton_iterations)
    s._coupled_step = compiled
    return np.array(forces), iterations


def test_compiled_coupling_steps_are_the_general_paths_bit_for_bit(case):
    path = case(OC4)
    motion = _motion(path)
    general, compiled, mixed = _system(path, False), _system(path, True), _system(path, True)
    for s in (general, compiled, mixed):
        s.init(*motion(0.0))
    f_general, it_general = _run(general, motion, 1100)
    f_compiled, it_compiled = _run(compiled, motion, 1100)
    f_mixed, it_mixed = _run(mixed, motion, 1100, every=3)
    assert np.ptp(f_general[:, 0]) > 5e4   # the fairleads' surge loads change by tens of kN
    assert general.step_control.windows >= 1   # a window of the error estimate ran (the general path's)
    np.testing.assert_array_equal(f_compiled, f_general)
    np.testing.assert_array_equal(f_mixed, f_general)
    assert it_compiled == it_general and it_mixed == it_general
    for s in (compiled, mixed):
        np.testing.assert_array_equal(s.state.q, general.state.q)
        np.testing.assert_array_equal(s.state.a, general.state.a)
        np.testing.assert_array_equal(s.problem.counts, general.problem.counts)
        np.testing.assert_array_equal(s.end_force_magnitudes, general.end_force_magnitudes)
        assert s.time == general.time and s.step_control.force_range == general.step_control.force_range
        for p, q in zip(s.points, general.points):
            np.testing.assert_array_equal(p.position, q.position)
            np.testing.assert_array_equal(p.net_force, q.net_force)


def test_a_restored_state_continues_bit_for_bit(case):
    path = case(OC4)
    motion = _motion(path)
    s = _system(path, True)
    s.init(*motion(0.0))
    _run(s, motion, 200)
    saved = s.serialize()
    f_first, _ = _run(s, motion, 150)
    s.deserialize(saved)
    f_again, _ = _run(s, motion, 150)
    np.testing.assert_array_equal(f_again, f_first)


def test_a_motion_that_is_not_finite_is_refused_and_changes_nothing(case):
    path = case(OC4)
    motion = _motion(path)
    general, compiled = _system(path, False), _system(path, True)
    for s in (general, compiled):
        s.init(*motion(0.0))
        _run(s, motion, 50)
    messages = []
    for s in (general, compiled):
        x, xd = motion(50 * DT)
        x = x.copy()
        x[4] = np.nan
        before = s.time
        with pytest.raises(NaNError) as err:
            s.step(x, xd, DT)
        messages.append(str(err.value))
        assert s.time == before and s.step_control._steps == 50
    assert messages[0] == messages[1] and "non-finite coupled state" in messages[0]
    f_general, _ = _run(general, motion, 100)
    f_compiled, _ = _run(compiled, motion, 100)
    np.testing.assert_array_equal(f_compiled, f_general)


def test_halved_steps_are_the_general_paths(case):
    """With one Newton correction at most, some coupling steps fail whole and are taken as halves."""
    path = case(OC4)
    motion = _motion(path)
    runs = []
    for compiled in (False, True):
        s = _system(path, compiled)
        s.integrator.max_iterations = 1
        s.init(*motion(0.0))
        halvings = []
        forces = []
        for k in range(300):
            forces.append(s.step(*motion(k * DT), DT))
            halvings.append(s.integrator.last_halvings)
        runs.append((np.array(forces), halvings, s.state.q.copy()))
    assert max(runs[0][1]) >= 1   # steps were halved
    np.testing.assert_array_equal(runs[1][0], runs[0][0])
    assert runs[1][1] == runs[0][1]
    np.testing.assert_array_equal(runs[1][2], runs[0][2])
