"""Equal accuracy in ``pymoorfem bench oc4`` and ``bench capi`` (issue 16, item 6): the model the accuracy runs
measure is the file the timed runs step, the host motion is the bench's, and the setting chosen is the
cheapest of ours within MoorDyn's error at the file's settings."""
import os
import tempfile
from pathlib import Path

import numpy as np
import pytest

from pymoorfem import moordyn as pm
from pymoorfem.physics.ends import Ramp
from pymoorfem.studies import bench, bench_abi, bench_equal
from pymoorfem.studies import work_precision as wp
from pymoorfem.studies.compare import stdout_to_stderr


def test_exact_velocities_are_the_derivative_of_the_md_host_surge():
    """x = x0 + r A sin(ωt) with r = t/T_r over the ramp (md_host's formula), ẋ its right-hand derivative;
    the secant velocities differ from it by O(Δt)."""
    case = bench_equal.accuracy_case(2.0, 12.5, 1.0, Ramp.LINEAR, 0.0125, t_end=20.0, window=10.0)
    x, xd = wp.host_motion(case)
    t = np.arange(x.shape[0]) * case.dt
    w, ramp = 2 * np.pi / 12.5, np.minimum(t / 12.5, 1.0)
    np.testing.assert_allclose(x[:, 0] - case.x0[0], ramp * 2.0 * np.sin(w * t), atol=1e-12)
    dr = np.where(t < 12.5, 1.0 / 12.5, 0.0)[:-1]
    exact = 2.0 * (dr * np.sin(w * t[:-1]) + ramp[:-1] * w * np.cos(w * t[:-1]))
    np.testing.assert_allclose(xd[:, 0], exact, atol=1e-12)
    assert np.all(xd[:, 1::3] == 0.0) and np.all(xd[:, 2::3] == 0.0)
    secant = np.diff(x, axis=0) / case.dt
    assert 0 < np.max(np.abs(secant[:, 0] - xd[:, 0])) < 2.0 * w * w * case.dt   # |ẍ| Δt/2 and the ramp's kink


def _forces(module, text, steps=8):
    case = bench_equal.accuracy_case(2.0, 10.0, 2.0, Ramp.COSINE, 0.0125, t_end=steps * 0.0125, window=0.05)
    with tempfile.TemporaryDirectory() as tmp, stdout_to_stderr():
        path = os.path.join(tmp, "oc4.dat")
        with open(path, "w") as f:
            f.write(text)
        x, xd = wp.host_motion(case)
        s = module.Create(path)
        module.Init(s, list(x[0]), list(xd[0]))
        out = [np.array(module.Step(s, list(x[k]), list(xd[k]), k * case.dt, case.dt)) for k in range(steps)]
        module.Close(s)
    return np.array(out)


@pytest.mark.parametrize("options", ["", "1 pmf_order\n2 pmf_elements_per_segment\n"])
def test_accuracy_model_is_the_file_the_bench_times(options):
    """The file with BA = −1 (ζ at its 20 segments) and pymoorfem's option rows, as the bench writes it, and
    work-precision's OC4 text (BA fixed) on 20 segments give the same coupled forces: the accuracy runs
    measure the model the timed runs step, also at more elements per segment."""
    with tempfile.TemporaryDirectory() as tmp:
        timed = open(bench._oc4_input(tmp, options)).read()
    ours = _forces(pm, timed)
    np.testing.assert_allclose(_forces(pm, wp._oc4_text(20, options)), ours, rtol=1e-6)
    assert 5e5 < np.max(np.abs(ours)) < 5e6   # fairlead loads of about a MN


def test_accuracy_model_is_the_file_moordyn_runs():
    moordyn = pytest.importorskip("moordyn")
    with tempfile.TemporaryDirectory() as tmp:
        timed = open(bench._oc4_input(tmp)).read()
    setting = bench_equal.MOORDYN_FILE
    np.testing.assert_allclose(_forces(moordyn, wp._oc4_text(20, setting.options)), _forces(moordyn, timed),
                               rtol=1e-6)


def test_equal_accuracy_picks_the_cheapest_candidate_within_moordyns_error():
    """A 1 s check: each code against its own reference; the chosen candidate is within MoorDyn's error at
    the file's settings and the cheapest of those that are; a finer candidate is closer to the reference."""
    pytest.importorskip("moordyn")
    case = bench_equal.accuracy_case(2.0, 10.0, 2.0, Ramp.COSINE, 0.0125, *bench_equal.window(1.0))
    assert (case.t_end, case.steady_from) == (1.0, 0.5)
    candidates = (bench_equal.DEFAULT, bench_equal.Candidate("20 P2, 4 steps", "0.003125 pmf_dt\n"))
    res = bench_equal.equal_accuracy(case, candidates)
    assert res["window_s"] == [0.5, 1.0]
    assert [r["setting"] for r in res["candidates"]] == [c.label for c in candidates]
    assert res["pymoorfem_default"] is res["candidates"][0] and res["pymoorfem_default"]["options"] == ""
    default, fine = res["candidates"]
    assert 0 < fine["error_pct"] < default["error_pct"]
    limit = res["moordyn_file"]["error_pct"]
    assert limit > 0
    within = [r for r in res["candidates"] if r["error_pct"] <= limit]
    if within:
        assert res["equal_accuracy"] == min(within, key=lambda r: r["cpu_s"])
    else:
        assert res["equal_accuracy"] is None


def _accuracy(chosen, default_error=0.7, limit=1.5):
    return {"equal_accuracy": chosen, "moordyn_file": {"error_pct": limit},
            "pymoorfem_default": {"setting": "default", "options": "", "error_pct": default_error}}


def test_cheapest_timed_takes_the_default_when_the_long_run_finds_it_cheaper():
    """Both within MoorDyn's error: the cheaper in the timed run; the default only when within."""
    chosen = {"setting": "s", "options": "1 pmf_order\n", "error_pct": 1.2}
    assert bench_equal.cheapest_timed(_accuracy(chosen), 1.1, 1.0) == {"setting": "default", "seconds": 1.0}
    assert bench_equal.cheapest_timed(_accuracy(chosen), 0.9, 1.0) == {"setting": "s", "seconds": 0.9}
    assert bench_equal.cheapest_timed(_accuracy(chosen, default_error=2.0), 1.1, 1.0)["setting"] == "s"
    assert bench_equal.cheapest_timed(_accuracy(None, default_error=2.0), None, 1.0) is None


def test_host_equal_accuracy_times_the_chosen_options_through_the_host(monkeypatch):
    """The chosen setting reaches md_host as option rows of its input file; the default's own run is reused
    when the default is chosen; no ratio when no setting is as accurate as MoorDyn."""
    calls = []

    def fake_host_rtf(exe, inp, t_sim, dt, workdir, options=""):
        calls.append(options)
        return {"wall_s": 2.0, "warm_ms_per_step": 0.5}

    monkeypatch.setattr(bench_abi, "host_rtf", fake_host_rtf)
    ours, md = {"wall_s": 3.0, "warm_ms_per_step": 0.75}, {"wall_s": 4.0, "warm_ms_per_step": 1.0}
    chosen = {"setting": "s", "options": "1 pmf_order\n", "error_pct": 0.5}
    args = (None, None, 1.0, 0.0125, Path("unused"), ours, md)
    res = bench_abi._host_equal_accuracy(_accuracy(chosen), *args)
    assert calls == ["1 pmf_order\n"] and res["ratio_wall"] == 0.5 and res["ratio_warm"] == 0.5
    assert res["cheapest_timed"] == {"setting": "s", "seconds": 2.0}
    res = bench_abi._host_equal_accuracy(_accuracy({**chosen, "options": ""}), *args)
    assert calls == ["1 pmf_order\n"] and res["timed"] is ours and res["ratio_wall"] == 0.75
    res = bench_abi._host_equal_accuracy(_accuracy(None, default_error=2.0), *args)
    assert res["ratio_wall"] is None and res["timed"] is None


def test_bench_oc4_reports_the_default_and_the_equal_accuracy_ratio_side_by_side():
    """A 1 s bench: the default's ratio kept, the equal-accuracy ratio beside it from the same run."""
    pytest.importorskip("moordyn")
    res = bench.oc4(t_end=1.0)
    eq = res["equal_accuracy"]
    assert res["ratio"] == res["wall_s"] / res["moordyn_wall_s"]
    assert eq["window_s"] == [0.5, 1.0] and eq["moordyn_file"]["error_pct"] > 0
    if eq["equal_accuracy"] is None:
        assert res["ratio_equal_accuracy"] is None
    else:
        assert eq["equal_accuracy"]["error_pct"] <= eq["moordyn_file"]["error_pct"]
        best = eq["cheapest_timed"]
        assert best["seconds"] <= eq["timed"]["wall_s"]
        assert res["ratio_equal_accuracy"] == best["seconds"] / res["moordyn_wall_s"] > 0
        if eq["equal_accuracy"]["options"] == "":
            assert eq["timed"]["wall_s"] == res["wall_s"]
