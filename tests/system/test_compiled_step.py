"""The compiled generalised-α step of a system's lines against the integrator's Python loop.

Both solve the same equations with the same Newton; their states must agree to the Newton tolerance
along a coupled run, and they must fail the same way.
"""
import numpy as np
import pytest

from pymoorfem.errors import ConvergenceError, NaNError
from pymoorfem.io.model import PointKind
from pymoorfem.system import System

OC4 = "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat"


def _surge(s, t):
    """The three fairleads surging together, 2 m at 10 s, ramped over 10 s."""
    x = s.file_coupled_state().copy()
    xd = np.zeros_like(x)
    ramp = min(t / 10.0, 1.0)
    x[0::3] += 2.0 * ramp * np.sin(0.2 * np.pi * t)
    xd[0::3] = 2.0 * ramp * 0.2 * np.pi * np.cos(0.2 * np.pi * t)
    return x, xd


def _run(path, compiled: bool, n_steps: int, dt: float, keep_factors: bool = True, extrapolate: bool = True):
    s = System.from_file(path)
    assert s.compiled_step is not None  # the OC4 lines end on fixed and coupled points only
    s._compiled.keep_factors = keep_factors
    s._compiled.extrapolate = extrapolate
    if not compiled:
        s.compiled_step = None
    s.init(*_surge(s, 0.0))
    forces, iterations = [], []
    for k in range(n_steps):
        forces.append(s.step(*_surge(s, k * dt), dt))
        iterations.append(s.newton_iterations)
    return s, np.array(forces), iterations


def test_compiled_and_python_steps_agree_along_a_coupled_run(case):
    path = case(OC4)
    same, f_same, it_same = _run(path, True, 120, 0.0125, keep_factors=False, extrapolate=False)
    slow, f_slow, it_slow = _run(path, False, 120, 0.0125)
    scale = np.max(np.abs(f_slow))
    assert scale > 1e5   # fairlead loads of the order of MN
    np.testing.assert_allclose(f_same, f_slow, rtol=0, atol=1e-7 * scale)
    np.testing.assert_allclose(same.state.q, slow.state.q, rtol=0, atol=1e-8)
    # the same Newton: the same iteration counts, step by step
    assert it_same == it_slow
    # and the motion did load the lines: the fairlead force changed by more than the tolerance
    assert np.ptp(f_same[:, 0]) > 1e3


def test_kept_factors_give_the_same_states(case):
    """Factors kept across steps and the extrapolated predictor change the iterates, not the
    converged states."""
    path = case(OC4)
    kept, f_kept, it_kept = _run(path, True, 120, 0.0125, keep_factors=True)
    slow, f_slow, _ = _run(path, False, 120, 0.0125)
    scale = np.max(np.abs(f_slow))
    np.testing.assert_allclose(f_kept, f_slow, rtol=0, atol=1e-7 * scale)
    np.testing.assert_allclose(kept.state.q, slow.state.q, rtol=0, atol=1e-6)
    # a kept factorisation still converges within a few corrections
    assert max(it_kept) <= 10 and np.mean(it_kept) < 4


def test_compiled_step_raises_as_the_python_loop(case):
    path = case(OC4)
    for compiled in (True, False):
        s = System.from_file(path)
        if not compiled:
            s.compiled_step = None
        s.init(*_surge(s, 0.0))
        s.integrator.max_iterations = 1
        s.integrator.max_halvings = 0
        x, xd = _surge(s, 0.0)
        x[0] += 5.0  # a 5 m jump of one fairlead in one step: one Newton iteration is not enough
        with pytest.raises(ConvergenceError) as info:
            s.step(x, xd, 0.0125)
        assert len(info.value.residual_history) == 2
        s = System.from_file(path)
        if not compiled:
            s.compiled_step = None
        s.init(*_surge(s, 0.0))
        s.state.v[10] = np.nan
        with pytest.raises(NaNError):
            s.step(*_surge(s, 0.0), 0.0125)


RM3 = "wecsim_RM3_v2/lines.txt"


def _rm3_run(path, compiled: bool, n_steps: int, keep_factors: bool, extrapolate: bool):
    """RM3: a coupled body (surge and pitch) holding six lines, three of them through free buoys."""
    from pymoorfem.studies.driver import PrescribedMotion
    from pymoorfem.io.motion import parse_harmonic
    from pymoorfem.io.moordyn_input import read
    model = read(path)
    motion = PrescribedMotion(model, [parse_harmonic("body1_x:2:8", ramp_cycles=1),
                                      parse_harmonic("body1_pitch:3:8", ramp_cycles=1)])
    s = System.from_model(model)
    assert s._free_points, "the case has free points"
    s._compiled.keep_factors = keep_factors
    s._compiled.extrapolate = extrapolate
    if not compiled:
        s.compiled_step = None
    s.init(*motion(0.0))
    forces, iterations = [], []
    for k in range(n_steps):
        forces.append(s.step(*motion(k * 0.05), 0.05))
        iterations.append(s.newton_iterations)
    buoys = np.array([s.points[pi].position for pi in s._free_points])
    return s, np.array(forces), iterations, buoys


def test_free_points_compiled_and_python_steps_agree(case):
    path = case(RM3)
    same, f_same, it_same, b_same = _rm3_run(path, True, 80, keep_factors=False, extrapolate=False)
    slow, f_slow, it_slow, b_slow = _rm3_run(path, False, 80, keep_factors=False, extrapolate=False)
    scale = np.max(np.abs(f_slow))
    np.testing.assert_allclose(f_same, f_slow, rtol=0, atol=1e-7 * scale)
    np.testing.assert_allclose(b_same, b_slow, rtol=0, atol=1e-7)
    assert it_same == it_slow
    # the buoys did move with the body
    s0 = System.from_file(path)
    assert np.max(np.abs(b_same - np.array([s0.points[pi].position for pi in s0._free_points]))) > 0.05
    kept, f_kept, it_kept, b_kept = _rm3_run(path, True, 80, keep_factors=True, extrapolate=True)
    np.testing.assert_allclose(f_kept, f_slow, rtol=0, atol=1e-6 * scale)
    np.testing.assert_allclose(b_kept, b_slow, rtol=0, atol=1e-5)


def test_line_between_two_free_points_compiled_as_python(case):
    """md_cable: a line whose both ends are free points (the Schur complement couples them through the
    line) under a moving coupled point: the same iterates as the Python loop."""
    path = case("md_cable/moordyn.dat")
    runs = []
    for compiled in (True, False):
        s = System.from_file(path)
        assert any(s.points[sl.point_a].kind is s.points[sl.point_b].kind is PointKind.FREE for sl in s.lines)
        s._compiled.keep_factors = False
        s._compiled.extrapolate = False
        if not compiled:
            s.compiled_step = None
        x0 = s.file_coupled_state()
        s.init(x0, np.zeros_like(x0))
        forces, iterations = [], []
        for k in range(60):
            t = 0.05 * k
            x, xd = x0.copy(), np.zeros_like(x0)
            x[0] += np.sin(0.5 * t) * min(t / 2, 1.0)
            xd[0] = 0.5 * np.cos(0.5 * t) * min(t / 2, 1.0)
            forces.append(s.step(x, xd, 0.05))
            iterations.append(s.newton_iterations)
        runs.append((np.array(forces), iterations, s.state.q.copy()))
    (f_fast, it_fast, q_fast), (f_slow, it_slow, q_slow) = runs
    assert it_fast == it_slow and max(it_fast) > 1
    np.testing.assert_allclose(f_fast, f_slow, rtol=0, atol=1e-7 * np.max(np.abs(f_slow)))
    np.testing.assert_allclose(q_fast, q_slow, rtol=0, atol=1e-8)


def test_line_solver_compiled_step_repeats_the_python_loop():
    """A LineSolver with both ends prescribed steps through the compiled call with the loop's own
    iterates: the same end tensions as the Python loop, to round-off."""
    from pymoorfem.studies.cases import catenary_surge, paper_catenary
    runs = []
    for compiled in (True, False):
        line = paper_catenary(n_elements=40, fairlead=catenary_surge(3.0, 1 / 12.1, ramp_cycles=1.0))
        assert line.problem.compiled_step is not None
        if not compiled:
            line.problem.compiled_step = None
        line.solve_static()
        res = line.run(30.0, 0.0826)
        runs.append(res)
    fast, slow = runs
    np.testing.assert_array_equal(fast.newton_iterations, slow.newton_iterations)
    np.testing.assert_allclose(fast.force_b, slow.force_b, rtol=0,
                               atol=1e-9 * np.abs(slow.force_b).max())
    assert np.ptp(slow.tension_b) > 1e5   # the 3 m surge loads the line
