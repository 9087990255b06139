"""Time-step error control (pymoorfem.system.step_control): the estimate follows the error of the coupled
forces, the control keeps that error near its tolerance, and fixed steps stay available.

The case: the paper's catenary chain as a MoorDyn file with 10 quadratic elements, BA fixed, the fairlead
surging 0.5 m at 1/7.5 Hz (ramped over one cycle), coupled every 0.075 s with secant velocities, as the
issue's measurements; the reference is the same model at 64 steps per coupling step.
"""
import math
from pathlib import Path

import numpy as np
import pytest

from pymoorfem.errors import InputError, ParameterError
from pymoorfem.physics.ends import HarmonicMotion, Ramp
from pymoorfem.studies.cases import CATENARY, paper_catenary_moordyn_input
from pymoorfem.system import step_control
from pymoorfem.system.step_control import StepControl, force_difference
from pymoorfem.system.system import System

DT = 0.075
STEPS = 40


def _system(tmp_path, options: str) -> System:
    text = paper_catenary_moordyn_input(10, ba=305183.0, dtm=1e-3, extra_options="1 disableOutput\n" + options)
    path = tmp_path / "catenary.dat"
    path.write_text(text)
    s = System.from_file(path)
    s.init(np.array(CATENARY["fairlead"]), np.zeros(3))
    return s


def _drive(s: System, steps: int = STEPS) -> np.ndarray:
    surge = HarmonicMotion(0.0, 0.5, 1.0 / 7.5, 1.0, Ramp.COSINE)
    x0 = np.array(CATENARY["fairlead"])
    out = []
    for k in range(steps):
        x = x0 + [surge.at(k * DT)[0], 0.0, 0.0]
        x1 = x0 + [surge.at((k + 1) * DT)[0], 0.0, 0.0]
        out.append(s.step(x, (x1 - x) / DT, DT))
    return np.array(out)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    return _drive(_system(tmp_path_factory.mktemp("ref"), f"0 pmf_time_tol\n{DT / 64!r} pmf_dt\n"))


def test_fixed_steps_report_an_estimate_of_their_error(tmp_path, reference):
    """One step per coupling step (pmf_time_tol 0): the shadow run of the first window (at two steps)
    estimates the error of the coupled force over it within a factor of 3 of the error against the
    reference."""
    s = _system(tmp_path, "0 pmf_time_tol\n")
    f = _drive(s, step_control.WINDOW)
    actual = max(force_difference(a, b) for a, b in zip(f, reference))
    report = s.step_control.report()
    assert report["tolerance_N"] is None and report["windows"] == 1
    assert actual / 3 <= report["max_error_N"] <= 3 * actual


def test_control_takes_the_steps_the_error_asks_for(tmp_path, reference):
    """Under error control the first window (one step per coupling step) finds the error and the steps go
    up; after it the coupled force is several times closer to the reference than with one step per
    coupling step, and a tighter tolerance takes more steps and comes closer still."""
    runs = {name: _system(tmp_path, f"{tol} pmf_time_tol\n")
            for name, tol in (("loose", 3e-3), ("tight", 3e-4), ("fixed", 0))}
    after = slice(step_control.WINDOW, None)
    errors = {}
    for name, s in runs.items():
        f = _drive(s)
        errors[name] = max(force_difference(a, b) for a, b in zip(f[after], reference[after]))
    assert errors["tight"] < errors["loose"] < errors["fixed"]
    assert errors["tight"] < errors["fixed"] / 3
    tight = runs["tight"].step_control
    assert tight.substeps > runs["loose"].step_control.substeps > 1
    # the tolerance is a fraction of the range of the line-end forces so far
    ranges = np.ptp(np.linalg.norm(_drive(_system(tmp_path, "0 pmf_time_tol\n")), axis=1))
    assert 0.5 * ranges < tight.force_range < 2 * ranges
    assert math.isclose(tight.tolerance, 3e-4 * tight.force_range)


def test_tolerance_refers_to_the_range_of_the_end_forces():
    """pmf_time_tol × the largest range of a line-end force's magnitude, or of RANGE_FLOOR × the largest
    static end force while the motion has not built a range."""
    c = StepControl(1e-3)
    c.start(np.array([[0.0, 0.0, 1e6], [0.0, 3e5, 0.0]]))
    assert math.isclose(c.tolerance, 1e-3 * step_control.RANGE_FLOOR * 1e6)
    c.observe(np.array([[0.0, 0.0, 1.1e6], [0.0, 2e5, 0.0]]))
    c.observe(np.array([[0.0, 0.0, 0.95e6], [0.0, 2.5e5, 0.0]]))
    assert math.isclose(c.force_range, 1.5e5) and math.isclose(c.tolerance, 150.0)
    assert math.isinf(StepControl(0.0).tolerance)


def test_fixed_step_splits_a_coupling_step_into_equal_steps(tmp_path):
    """pmf_dt = Δt/3.5 gives four equal steps per coupling step: the same run as pmf_dt = Δt/4."""
    a = _drive(_system(tmp_path, f"{DT / 3.5!r} pmf_dt\n"), 12)
    b = _drive(_system(tmp_path, f"{DT / 4!r} pmf_dt\n"), 12)
    np.testing.assert_array_equal(a, b)


def test_next_steps_follow_the_error_to_the_power_one_half():
    """e(n) = (4/3)|f_n − f_2n|: e(4) = 4 × SAFETY·tol asks for 8 next, the run goes on from the shadow
    (it exceeds the tolerance) and the next window starts at once; a window far within the tolerance
    halves the steps at most."""
    c = StepControl(1e-3)
    c.start(np.array([[0.0, 0.0, 1e6]]))
    tol = c.tolerance
    c.start_shadow(None, 4)
    assert c.shadow_substeps == 8
    c.compare(None, 0.75 * 4 * step_control.SAFETY * tol)
    assert c.end_window(4, fixed=False) is True
    assert c.substeps == 8 and c.shadow_due(fixed=False)
    c.start_shadow(None, 8)
    c.compare(None, 1e-6 * tol)
    assert c.end_window(8, fixed=False) is False
    assert c.substeps == 4 and c.last_error < tol


def test_bad_tolerance_is_refused(tmp_path):
    with pytest.raises(ParameterError):
        StepControl(-1.0)
    with pytest.raises(ParameterError):
        StepControl(float("nan"))
    path = tmp_path / "bad.dat"
    path.write_text(paper_catenary_moordyn_input(10, ba=305183.0, extra_options="-1 pmf_time_tol\n"))
    with pytest.raises(InputError) as err:
        System.from_file(path)
    assert "pmf_time_tol" in str(err.value) and "bad.dat" in str(err.value)


def test_a_shadow_run_that_fails_never_stops_the_run(tmp_path):
    """The estimate is a by-product: when the shadow's Newton fails (forced here), the run goes on with
    exactly the forces of a run without a shadow, the window is dropped without an estimate, and the
    next window starts later."""
    from pymoorfem.errors import ConvergenceError
    plain = _system(tmp_path, "0 pmf_time_tol\n")
    plain.step_control.report_fixed = False
    expected = _drive(plain, 3)
    s = _system(tmp_path, "0 pmf_time_tol\n")
    substeps = s._substeps

    def failing_shadow(start, dt, n, problem=None):
        if start is s.step_control.shadow:
            raise ConvergenceError("forced failure of the shadow run")
        return substeps(start, dt, n, problem)

    s._substeps = failing_shadow
    got = _drive(s, 3)
    np.testing.assert_array_equal(got, expected)
    assert s.step_control.shadow is None and s.step_control.report()["windows"] == 0
    assert not s.step_control.shadow_due(fixed=True)


OC4 = Path(__file__).resolve().parents[2] / "r-test-cases/OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat"


def _oc4_run(steps: int, report_fixed: bool) -> tuple[np.ndarray, System]:
    """OC4's three fairleads surging 2 m at 10 s together, coupled every 0.0125 s (secant velocities),
    one implicit step per coupling step."""
    s = System.from_file(OC4)
    x0 = s.file_coupled_state()
    s.init(x0, np.zeros(x0.size))
    s.step_control.report_fixed = report_fixed
    dt, surge = 0.0125, np.tile([1.0, 0.0, 0.0], 3)

    def x(t):
        return x0 + 2.0 * math.sin(2 * math.pi * t / 10.0) * surge

    return np.array([s.step(x(k * dt), (x((k + 1) * dt) - x(k * dt)) / dt, dt) for k in range(steps)]), s


def test_the_estimate_never_changes_the_run():
    """The shadow run steps with its own workspace (the problem's twin): over 300 coupling steps of OC4
    with a window of the estimate in them, the coupled forces are bit for bit those of a run without any
    estimate, and so are the run's own factorisations and residual evaluations."""
    plain_forces, plain = _oc4_run(300, report_fixed=False)
    forces, s = _oc4_run(300, report_fixed=True)
    assert plain.step_control.windows == 0 and s.step_control.windows == 1
    assert s.step_control.report()["max_error_N"] > 0
    np.testing.assert_array_equal(forces, plain_forces)
    np.testing.assert_array_equal(s.problem.work.counts, plain.problem.work.counts)
    assert np.all(s.problem.counts > plain.problem.counts)   # the twin's work is counted beside it


def test_a_state_saved_within_a_window_continues_bit_for_bit():
    """Serialize during the estimate's first window (the shadow and its twin's factors under way), then
    the same coupled motion on: a system restored from the bytes gives the forces and the estimate of
    the run that went on, bit for bit (saving forgets both problems' factors in either run)."""
    def x(x0, t):
        return x0 + 2.0 * math.sin(2 * math.pi * t / 10.0) * np.tile([1.0, 0.0, 0.0], 3)

    dt = 0.0125
    s = System.from_file(OC4)
    x0 = s.file_coupled_state()
    s.init(x0, np.zeros(x0.size))
    for k in range(4):
        s.step(x(x0, k * dt), (x(x0, (k + 1) * dt) - x(x0, k * dt)) / dt, dt)
    assert s.step_control.shadow is not None
    saved = s.serialize()
    restored = System.from_file(OC4)
    restored.init(x0, np.zeros(x0.size))
    restored.deserialize(saved)
    for k in range(4, 4 + step_control.WINDOW):
        xs, xd = x(x0, k * dt), (x(x0, (k + 1) * dt) - x(x0, k * dt)) / dt
        np.testing.assert_array_equal(restored.step(xs, xd, dt), s.step(xs, xd, dt))
        if s.step_control.shadow is not None:   # the shadow run itself, step by step
            np.testing.assert_array_equal(restored.step_control.shadow.q, s.step_control.shadow.q)
    assert s.step_control.windows == restored.step_control.windows == 1
    assert s.step_control.max_error == restored.step_control.max_error > 0


@pytest.mark.parametrize("fixed, tolerance, mean", [(True, 0.0, 1000), (False, 1e-3, 200)])
def test_windows_spread_over_the_phases_of_a_periodic_motion(fixed, tolerance, mean):
    """Windows start (½ + frac(kφ)) × the mean apart (1000 coupling steps with fixed steps: 2 % of the
    work; 200 under control, where the error does not ask for other steps): never in step with a periodic
    motion: whatever its period (mean/2, mean or 2·mean coupling steps, which equal spacings would see at
    one or two phases), the starts of 20 windows leave no gap of 0.4 period in its phase."""
    c = StepControl(tolerance)
    c.start(np.array([[0.0, 0.0, 1e6]]))
    starts, step, shadow = [], 0, object()   # (a stand-in for the shadow's state)
    while len(starts) < 20:
        if c.shadow_due(fixed=fixed):
            c.start_shadow(shadow, 1)
            starts.append(step)
        c.count()
        if c.shadow is not None and c.compare(shadow, 1.0):
            c.end_window(1, fixed=fixed)
            assert c.substeps == 1
        step += 1
    spacings = np.diff(starts)
    assert len(set(spacings.tolist())) > 10 and spacings.min() >= mean / 2 and spacings.max() <= 1.5 * mean
    assert abs(spacings.mean() - mean) < mean / 10
    for period in (mean // 2, mean, 2 * mean):   # periods that equal spacings would see at one or two phases
        phases = np.sort(np.array(starts) % period)
        assert np.max(np.diff(np.concatenate([phases, [phases[0] + period]]))) < 0.4 * period
