"""A design load-case campaign on OC4: 3 sea states × intact and damaged × 2 seeds from irregular platform motion,
through the local process pool (interrupted, then resumed) and through a Dask cluster of worker processes, with
byte-identical tables; the loads checked against the single-run driver and numpy."""
import csv
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import pymoorfem.moordyn as md
from pymoorfem.cli import main
from pymoorfem.io.motion import read_motion_file
from pymoorfem.io.moordyn_input import read
from pymoorfem.studies.campaign import plan_runs, run_campaign, run_case
from pymoorfem.studies.driver import PrescribedMotion, run_driver
from pymoorfem.studies.loads_summary import damage_equivalent_load

from sea_states import irregular_motion, write_motion_file

OC4 = (Path(__file__).resolve().parents[2] / "r-test-cases/OC4Semi_WSt_WavesWN/"
       "NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat")
SEA_STATES = {"ss1": (2.0, 8.0), "ss2": (4.0, 10.0), "ss3": (6.0, 12.0)}   # Hs [m], Tp [s]
SEEDS = (11, 12)
TMAX, DT, TRANSIENT = 40.0, 0.1, 10.0
DRIFT = -6.0   # mean surge of the platform after line 1 (anchored at +x, +y) broke [m]
HEADER = "name,input,motion,tmax,dt,remove_line,transient,pmf_newton_maxit,pmf_newton_tol"


def _rows(folder: Path) -> list[str]:
    rows = []
    for ss, (hs, tp) in SEA_STATES.items():
        for seed in SEEDS:
            for condition, drift, remove in (("intact", 0.0, ""), ("damaged", DRIFT, "1")):
                t, values = irregular_motion(hs, tp, seed, TMAX + 1.0, mean_surge=drift)
                write_motion_file(folder / f"{ss}_{seed}_{condition}.dat", t, values)
                rows.append(f"{ss}-{condition}-s{seed},oc4.dat,{ss}_{seed}_{condition}.dat,{TMAX},{DT},{remove},"
                            f"{TRANSIENT},,")
    # one Newton iteration to 1e-14 cannot converge: recorded as failed, the others go on
    rows.append(f"no-convergence,oc4.dat,ss3_11_intact.dat,{TMAX},0.5,,,1,1e-14")
    return rows


def _read(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    """The campaign run three ways: half of it on the pool, all of it on the pool (resuming), all of it on Dask."""
    distributed = pytest.importorskip("dask.distributed")
    folder = tmp_path_factory.mktemp("campaign")
    shutil.copy(OC4, folder / "oc4.dat")
    rows = _rows(folder)
    (folder / "first.csv").write_text("\n".join([HEADER, *rows[:6]]) + "\n")
    (folder / "cases.csv").write_text("\n".join([HEADER, *rows]) + "\n")
    pool = folder / "pool"
    first = run_campaign(folder / "first.csv", pool, workers=2, progress=False)
    cache = {p.name: (p.stat().st_mtime_ns, p.read_bytes()) for p in (pool / "cache").iterdir()}
    full = run_campaign(folder / "cases.csv", pool, workers=2, progress=False)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        dask = run_campaign(folder / "cases.csv", folder / "dask", scheduler=cluster.scheduler_address,
                            progress=False)
    return {"folder": folder, "first": first, "full": full, "dask": dask, "first_cache": cache}


def test_pool_and_dask_tables_are_byte_identical(campaign):
    full, dask = campaign["full"], campaign["dask"]
    assert (full.n_runs, full.n_failed) == (13, 1) and (dask.n_runs, dask.n_failed) == (13, 1)
    assert full.summary.read_bytes() == dask.summary.read_bytes()
    assert full.governing.read_bytes() == dask.governing.read_bytes()


def test_an_interrupted_campaign_resumes_from_its_cache(campaign):
    cache_dir = campaign["full"].summary.parent / "cache"
    before = campaign["first_cache"]
    assert len(before) == 6
    after = {p.name: (p.stat().st_mtime_ns, p.read_bytes()) for p in cache_dir.iterdir()}
    assert len(after) == 12                                  # the failed run is not cached
    assert all(after[name] == before[name] for name in before)  # the first six were not run again
    first_rows = _read(campaign["first"].summary)
    assert first_rows == _read(campaign["full"].summary)[:len(first_rows)]


def test_every_run_and_line_is_tabulated_and_the_failure_recorded(campaign):
    rows = _read(campaign["full"].summary)
    assert len(rows) == 6 * 3 + 6 * 2 + 1
    damaged = [r for r in rows if "damaged" in r["name"]]
    assert {r["line"] for r in damaged} == {"2", "3"} and {r["removed_lines"] for r in damaged} == {"1"}
    failed = [r for r in rows if r["status"] == "failed"]
    assert [r["name"] for r in failed] == ["no-convergence"] and "ConvergenceError" in failed[0]["error"]
    ok = [r for r in rows if r["status"] == "ok"]
    for r in ok:
        for end in ("fairlead", "anchor"):
            assert float(r[f"{end}_min_N"]) <= float(r[f"{end}_mean_N"]) <= float(r[f"{end}_max_N"])
            assert TRANSIENT <= float(r[f"{end}_t_max_s"]) <= TMAX
        assert float(r["n_eq"]) == pytest.approx(TMAX - TRANSIENT)   # the 1-Hz DEL
    by = {(r["name"], r["line"]): r for r in ok}
    for ss in SEA_STATES:
        for seed in SEEDS:
            intact, damaged = f"{ss}-intact-s{seed}", f"{ss}-damaged-s{seed}"
            # surge and heave only: lines 1 and 3 mirror each other about the x-z plane
            for column in ("fairlead_max_N", "fairlead_mean_N", "fairlead_del_N", "anchor_std_N"):
                assert float(by[(intact, "1")][column]) == pytest.approx(float(by[(intact, "3")][column]), rel=1e-9)
            # drifted 6 m towards anchor 2 (at -x): line 2 slackens, line 3 (anchor at +x, -y) tightens
            mean = {k: float(by[k]["fairlead_mean_N"]) for k in by if k[0] in (intact, damaged)}
            assert mean[(damaged, "2")] < 0.9 * mean[(intact, "2")]
            assert mean[(damaged, "3")] > 1.1 * mean[(intact, "3")]


def test_the_loads_are_those_of_the_single_run_driver(tmp_path):
    """One run of a campaign against the moordyn-module driver on the same motion, summarised with numpy. (The
    motion file's samples avoid the coupling times, where its velocity jumps and the driver's accumulated
    clock may land on either side.)"""
    shutil.copy(OC4, tmp_path / "oc4.dat")
    t, values = irregular_motion(4.0, 10.0, 11, TMAX + 1.0, dt=0.0471)
    write_motion_file(tmp_path / "motion.dat", t, values)
    (tmp_path / "cases.csv").write_text(f"{HEADER}\nrun,oc4.dat,motion.dat,{TMAX},{DT},,{TRANSIENT},,\n")
    (planned,) = plan_runs(tmp_path / "cases.csv")
    result = run_case(**planned.params)
    motion = PrescribedMotion(read(tmp_path / "oc4.dat"), series=read_motion_file(tmp_path / "motion.dat"))
    res = run_driver(md, tmp_path / "oc4.dat", motion, TMAX, DT)
    window = res.time >= TRANSIENT
    assert [ln["line"] for ln in result["lines"]] == [1, 2, 3] and result["steps"] == round(TMAX / DT)
    for i, line in enumerate(result["lines"]):
        for end, series in (("fairlead", res.fairlead[:, i]), ("anchor", res.anchor[:, i])):
            x, got = series[window], line[end]
            assert got["max"] == pytest.approx(x.max(), rel=1e-9)
            assert got["t_max"] == pytest.approx(res.time[window][np.argmax(x)], abs=1e-9)
            assert got["min"] == pytest.approx(x.min(), rel=1e-9)
            assert got["t_min"] == pytest.approx(res.time[window][np.argmin(x)], abs=1e-9)
            assert got["mean"] == pytest.approx(x.mean(), rel=1e-9)
            assert got["std"] == pytest.approx(x.std(), rel=1e-6)
            assert got["del"] == pytest.approx(damage_equivalent_load(x, 3.0, TMAX - TRANSIENT), rel=1e-6)


def test_the_governing_cases_per_line(campaign):
    rows = [r for r in _read(campaign["full"].summary) if r["status"] == "ok"]
    governing = _read(campaign["full"].governing)
    assert len(governing) == 3 * 5
    for g in governing:
        candidates = [float(r[g["criterion"]]) for r in rows if r["line"] == g["line"]]
        best = min(candidates) if g["criterion"].endswith("_min_N") else max(candidates)
        assert float(g["value"]) == best
        winner = next(r for r in rows if r["name"] == g["name"] and r["line"] == g["line"])
        assert float(winner[g["criterion"]]) == best
    plot = campaign["full"].plot
    if plot is not None:
        assert plot.stat().st_size > 10_000


def test_campaign_command(tmp_path, capsys):
    shutil.copy(OC4, tmp_path / "oc4.dat")
    table = tmp_path / "cases.csv"
    table.write_text("name,input,harmonic,tmax,dt,kBot\nsurge,oc4.dat,point4_x:2:10 point5_x:2:10 point6_x:2:10,"
                     "10,0.1,\nsoft,oc4.dat,point4_x:2:10,10,0.1,1e5\n")
    assert main(["campaign", str(table), "--out", str(tmp_path / "out"), "--workers", "1", "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "2 runs, 0 failed" in out and str(tmp_path / "out" / "summary.csv") in out
    assert len(_read(tmp_path / "out" / "summary.csv")) == 6
    table.write_text("name,input,harmonic,tmax,dt,kBot\nbad,oc4.dat,point4_x:2:10,10,0.1,soft\n")
    assert main(["campaign", str(table), "--no-progress"]) == 2
    assert f"{table}:2, field 'kBot'" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["campaign", "--help"])
    assert "runs per hour" in capsys.readouterr().out


def _interruptible():
    """Ctrl-C's default action in the child, as in a terminal's foreground job (a shell's background job, such
    as a CI runner started with ``&``, ignores SIGINT and its children inherit that)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_a_campaign_interrupted_with_ctrl_c_resumes(tmp_path):
    """SIGINT to the command's process group (what Ctrl-C does) once the first run is cached: the command stops
    without starting the queued runs, and the same campaign run again computes only what is missing."""
    shutil.copy(OC4, tmp_path / "oc4.dat")
    table = tmp_path / "cases.csv"
    table.write_text("name,input,harmonic,tmax,dt\n" + "".join(
        f"a{k},oc4.dat,point4_x:{1 + 0.5 * k}:10 point5_x:1:10,100,0.1\n" for k in range(6)))
    cache = tmp_path / "out" / "cache"
    proc = subprocess.Popen([sys.executable, "-m", "pymoorfem.cli", "campaign", str(table), "--out",
                             str(tmp_path / "out"), "--workers", "2", "--no-progress"], start_new_session=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, preexec_fn=_interruptible)
    deadline = time.monotonic() + 300
    while not (cache.is_dir() and any(p.suffix == ".json" for p in cache.iterdir())):
        assert proc.poll() is None and time.monotonic() < deadline
        time.sleep(0.02)
    os.killpg(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130 and b"interrupted" in err
    done = {p.name: p.stat().st_mtime_ns for p in cache.iterdir() if p.suffix == ".json"}
    assert 1 <= len(done) < 6
    result = run_campaign(table, tmp_path / "out", workers=2, progress=False)
    assert result.n_failed == 0 and len(_read(result.summary)) == 6 * 3
    assert all((cache / name).stat().st_mtime_ns == mtime for name, mtime in done.items())
    assert len(list(cache.glob("*.json"))) == 6
