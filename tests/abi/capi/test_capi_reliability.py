"""The C library on the real backend under misuse and over a long run (issue 17): MoorDyn's codes and no
traceback for every misuse, and memory that stays flat over the steps (outputs stream to their files).

The soak is CI-sized: OC4 (three 20-segment lines) for 20 000 steps of 0.05 s through a plain C host
(``soak_host.c``), its resident memory sampled every 1 000 steps.  Before the outputs streamed, every row
stayed in memory: this host grew by 220 B per step (4.4 MB over this run; the issue's 100 000-step soak
grew by 68 MB); the slope fitted over the second half of the run must stay below 20 B/step (measured: 0).
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess

import numpy as np
import pytest

from capi_helpers import CATENARY, HERE, OC4, PYTHON, REAL_TIMEOUT, clean_env, run

STEPS, EVERY = 20_000, 1000
SLOPE_LIMIT = 20.0   # [B/step]


@pytest.fixture(scope="module")
def misuse(capi, tmp_path_factory):
    d = tmp_path_factory.mktemp("reliability")
    shutil.copy(CATENARY, d / CATENARY.name)
    (d / "nolines").mkdir()
    kept = [ln for ln in CATENARY.read_text().splitlines() if not ln.startswith("1 chain") and "Ten1" not in ln]
    text = "\n".join(kept).replace("2 Coupled 796.7 0.0 -14.0 0 0", "2 Coupled 796.7 0.0 -14.0 10 0")
    (d / "nolines" / "nolines.dat").write_text(text)   # a 10 kg coupled point, no lines
    proc = run([PYTHON, HERE / "reliability_host.py", capi["lib"], d / CATENARY.name, d / "nolines" / "nolines.dat"],
               clean_env(), cwd=d, timeout=REAL_TIMEOUT)
    return json.loads(proc.stdout.splitlines()[-1]), proc.stderr


def test_no_misuse_prints_a_traceback(misuse):
    _, stderr = misuse
    assert "Traceback" not in stderr and " at 0x" not in stderr
    assert "Error (-6) in MoorDyn_Step" in stderr   # errors are reported, as MoorDyn reports them


def test_indices_past_the_end_are_null_or_invalid(misuse):
    r, _ = misuse
    assert r["getline_uintmax"] is False and r["getline_0"] is False
    assert r["node_uintmax"] == -6


def test_a_non_finite_time_step_is_invalid_and_leaves_the_clock(misuse):
    r, _ = misuse
    assert r["step"][0] == 0 and r["step"][2] == pytest.approx(0.1)
    for key in ("dt_inf", "dt_nan"):
        rc, _, t = r[key]
        assert rc == -6 and t == pytest.approx(0.1)   # *t untouched on error
    assert r["step_after"][0] == 0 and r["step_after"][2] == pytest.approx(0.2)
    assert r["setdt_tiny"] == [0, -6] and r["setdt_back"] == 0


def test_state_files(misuse):
    r, _ = misuse
    assert r["save_unwritable"] == -2 and r["save"] == 0   # MOORDYN_INVALID_OUTPUT_FILE, as MoorDyn
    assert r["load_nan"] == -4 and r["load_nan_atomic"] is True


def test_an_impossible_motion_is_a_nan_error(misuse):
    r, _ = misuse
    assert r["fairlead_1km"] == -4   # MoorDyn reports NaN for this jump


def test_files_and_instances(misuse):
    r, _ = misuse
    assert r["second_create"] == [True, 0] and r["close"] == 0 and r["create_after_close"] is True
    assert r["create_dev_zero"] is False and r["create_dev_zero_s"] < 1.0


def test_a_system_without_lines(misuse):
    r, _ = misuse
    init, (rc, f, t) = r["nolines"]
    assert init == 0 and rc == 0 and t == pytest.approx(0.1)
    assert f == pytest.approx([0.0, 0.0, -10.0 * 9.80665])


@pytest.fixture(scope="module")
def soak_host(capi, tmp_path_factory):
    d = tmp_path_factory.mktemp("soak")
    exe = d / "soak_host"
    cc = os.environ.get("CC", "cc").split()
    cmd = [*cc, "-std=c99", "-Wall", "-Wextra", "-Werror", f"-I{capi['include']}", str(HERE / "soak_host.c"),
           "-o", str(exe), f"-L{capi['libdir']}", "-lmoordyn", f"-Wl,-rpath,{capi['libdir']}"]
    build = subprocess.run(cmd, capture_output=True, text=True)
    assert build.returncode == 0, build.stderr
    return exe


def test_memory_is_flat_over_a_long_run(soak_host, tmp_path):
    shutil.copy(OC4, tmp_path / OC4.name)
    proc = run([soak_host, tmp_path / OC4.name, STEPS, EVERY], clean_env(), cwd=tmp_path, timeout=REAL_TIMEOUT)
    samples = np.array([[int(v) for v in ln.split()[1:]] for ln in proc.stdout.splitlines() if ln.startswith("RSS ")])
    assert samples.shape == (STEPS // EVERY, 2)
    late = samples[samples[:, 0] > STEPS // 2]
    slope = np.polyfit(late[:, 0], 1024.0 * late[:, 1], 1)[0]   # [B/step]
    assert slope < SLOPE_LIMIT, f"{slope:.1f} B/step: {samples.tolist()}"
    # every row went to the file
    rows = (tmp_path / "NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.out").read_text().splitlines()
    assert len(rows) == 2 + 1 + STEPS
