"""Plain C hosts (no Python in them) driving libmoordyn.so.2, each as its own process.

With the fake backend the physics is exactly known (tests/abi/capi/fake_backend.py): a fairlead at r,
anchored at a, pulls the host with f = -k (r - a); Step moves it to x + xd*dt.  The same hosts are
compiled against MoorDyn's own library, which proves they and our headers are ABI-exact.
"""
import math
import shutil
from pathlib import Path

import pytest

from capi_helpers import clean_env, fake_env, run, tagged

K = 1000.0
ANCHORS = [(10.0, 0.0, -100.0), (-10.0, 0.0, -100.0)]
FAIRLEADS = [(0.0, 0.0, -10.0), (0.0, 5.0, -10.0)]


def expected_md_host(tmax, dt, amp, period):
    """Fairlead tensions of md_host's surge motion with the fake backend, per step."""
    rows, t = [], 0.0
    w = 2 * math.pi / period
    nsteps = round(tmax / dt)
    for _ in range(nsteps):
        x = amp * math.sin(w * t)
        xd = amp * w * math.cos(w * t)
        t += dt
        ten, forces = [], []
        for a, r0 in zip(ANCHORS, FAIRLEADS):
            r = (r0[0] + x + xd * dt, r0[1], r0[2])
            d = [K * (r[j] - a[j]) for j in range(3)]
            ten.append(math.hypot(*d))
            forces += [-c for c in d]
        rows.append((t, ten, forces))
    return rows


def test_c_host_with_fake_backend_gets_exact_forces_and_time(hosts, fake_input):
    proc = run([hosts["md_host"], fake_input, 1.0, 0.1, 2.0, 4.0], fake_env())
    rows = tagged(proc.stdout, "ROW")
    want = expected_md_host(1.0, 0.1, 2.0, 4.0)
    assert len(rows) == len(want) == 10
    for got, (t, ten, _) in zip(rows, want):
        assert float(got[0]) == pytest.approx(t, abs=1e-6)
        assert [float(v) for v in got[1:]] == pytest.approx(ten, rel=1e-9)
    forces = [float(v) for v in tagged(proc.stdout, "FORCES")[0]]
    assert forces == pytest.approx(want[-1][2], rel=1e-9, abs=1e-6)
    steps, _, t = tagged(proc.stdout, "STEPS")[0]
    assert int(steps) == 10 and float(t) == pytest.approx(1.0, abs=1e-12)
    # GetFASTtens: horizontal and vertical components of k (r - a)
    fast = {int(r[0]): [float(v) for v in r[1:]] for r in tagged(proc.stdout, "FASTTENS")}
    assert fast[1][1] == pytest.approx(K * 90.0, rel=1e-6)


def test_same_c_host_runs_against_the_reference_library(real_hosts, oc4_input):
    """Our headers + MoorDyn's libmoordyn: the host runs OC4 and prints sane fairlead tensions."""
    proc = run([real_hosts["md_host"], oc4_input, 1.0, 0.1, 1.0, 10.0], clean_env(),
               cwd=oc4_input.parent)
    rows = tagged(proc.stdout, "ROW")
    assert len(rows) == 10
    assert tagged(proc.stdout, "NDOF")[0][0] == "9"
    for r in rows:
        ten = [float(v) for v in r[1:]]
        assert len(ten) == 3 and all(5e5 < v < 3e6 for v in ten)
    assert float(tagged(proc.stdout, "STEPS")[0][2]) == pytest.approx(1.0, abs=1e-9)


def test_oc4_host_against_our_library_reports_create_failure_cleanly(hosts, oc4_input):
    """The fake backend cannot read a MoorDyn file: Create returns NULL, the host survives."""
    proc = run([hosts["md_host"], oc4_input], fake_env(), check=False)
    assert proc.returncode == 3
    assert "during the Mooring System creation" in proc.stderr


def test_missing_file_gives_null_from_create(hosts, tmp_path):
    proc = run([hosts["md_host"], tmp_path / "nope.txt"], fake_env(), check=False)
    assert proc.returncode == 3
    assert "Error (-1) during the Mooring System creation" in proc.stderr


def v1_lines(text):
    return {r[0]: r[1:] for r in tagged(text, "QUIRK")}


def test_v1_host_quirks_match_the_reference_library(hosts, real_hosts, fake_input, tmp_path):
    ours = run([hosts["md_v1_host"], fake_input, 5, 0.1], fake_env())
    tiny = Path(__file__).with_name("tiny_moordyn.txt")
    shutil.copy(tiny, tmp_path / tiny.name)
    real = run([real_hosts["md_v1_host"], tmp_path / tiny.name, 5, 0.1], clean_env(), cwd=tmp_path)
    assert v1_lines(ours.stdout) == v1_lines(real.stdout)
    assert v1_lines(ours.stdout)["MoorDynInitMissing"] == ["-255"]
    # after MoorDynInit: return codes agree too (values differ: different physics)
    codes = ("MoorDynInit", "GetFASTtens", "GetFASTtensTooMany", "GetPointPosBad", "GetNodePosBadLine",
             "GetNodePosBadNode", "MoorDynClose", "MoorDynCloseAgain", "GetFairTenClosed")
    o = {r[0]: r[1:] for r in tagged(ours.stdout, "V1")}
    r = {r[0]: r[1:] for r in tagged(real.stdout, "V1")}
    assert {c: o[c] for c in codes} == {c: r[c] for c in codes}
    assert o["GetPointPos"][0] == r["GetPointPos"][0] == "0"
    assert float(o["T"][0]) == pytest.approx(0.5) and float(r["T"][0]) == pytest.approx(0.5)


def test_v1_host_values_with_fake_backend(hosts, fake_input):
    o = {}
    for row in tagged(run([hosts["md_v1_host"], fake_input, 3, 0.2], fake_env()).stdout, "V1"):
        o.setdefault(row[0], []).append(row[1:])
    # points held still: tensions are k |r0 - a|
    ten = {int(r[0]): float(r[1]) for r in o["GetFairTen"]}
    assert ten[1] == pytest.approx(K * math.hypot(10, 90), rel=1e-9)
    assert ten[2] == pytest.approx(K * math.sqrt(100 + 25 + 8100), rel=1e-9)
    assert float(o["T"][0][0]) == pytest.approx(0.6)
    assert [float(v) for v in o["GetNodePos"][0][1:]] == [10.0, 0.0, -100.0]   # node 0 = anchor
    assert o["GetFairTenBad"] == [["-1"]]


def test_two_pthreads_with_their_own_systems(hosts, fake_input):
    nsteps, dt, v = 200, 0.01, 0.1
    proc = run([hosts["md_threads"], fake_input, 4, nsteps, dt, v], fake_env())
    rows = tagged(proc.stdout, "THREAD")
    assert len(rows) == 4
    for row in rows:
        j, rc, t = int(row[0]), int(row[2]), float(row[4])
        forces = [float(c) for c in row[6:]]
        assert rc == 0
        assert t == pytest.approx(nsteps * dt)
        # each step ends at x + xd dt, and the host's x follows: r = r0 + (j+1) v * T
        shift = (j + 1) * v * nsteps * dt
        want = []
        for a, r0 in zip(ANCHORS, FAIRLEADS):
            want += [-K * (r0[i] + shift - a[i]) for i in range(3)]
        assert forces == pytest.approx(want, rel=1e-9, abs=1e-6)


def test_dlclose_and_dlopen_again(capi, hosts, fake_input):
    proc = run([hosts["md_dlopen"], capi["lib"], fake_input, 3, 10, 0.1], fake_env())
    rounds = tagged(proc.stdout, "ROUND")
    assert len(rounds) == 3
    assert all(r[2] == "0" for r in rounds)
    assert rounds[0][5:] == rounds[1][5:] == rounds[2][5:]
    assert float(rounds[0][4]) == pytest.approx(1.0)


def test_bad_interpreter_path_fails_cleanly(hosts, fake_input):
    env = fake_env(PYMOORFEM_PYTHON="/nonexistent/python")
    proc = run([hosts["md_host"], fake_input], env, check=False)
    assert proc.returncode == 3                                  # Create returned NULL
    assert "embedded Python failed to start" in proc.stderr
    assert "/nonexistent/python" in proc.stderr
    v1 = run([hosts["md_v1_host"], fake_input], env, check=False)
    q = v1_lines(v1.stdout)
    assert q["MoorDynStep"] == ["-255"] and q["MoorDynClose"] == ["-255"]
    assert q["GetFairTen0"] == ["-1"] and q["externalWaveKinInit"] == ["0"]
    assert v1.stderr.count("embedded Python failed to start") == 1   # said once, not per call


def test_library_finds_its_interpreter_without_any_environment(hosts, fake_input, tmp_path):
    """No PYTHONHOME/PYTHONPATH/PYMOORFEM_PYTHON: the baked interpreter is used."""
    env = fake_env()
    for k in ("PYTHONHOME", "PYTHONPATH", "PYMOORFEM_PYTHON"):
        assert k not in env
    run([hosts["md_host"], fake_input, 0.2, 0.1], env, cwd=tmp_path)
