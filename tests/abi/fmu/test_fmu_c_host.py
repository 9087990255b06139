"""A C FMI host (tests/abi/fmu/fmu_host.c: dlopen, no Python in the process) runs the FMUs: same
tension series as the backend driven directly, bit-identical continuation after a state restore
(in place and through serialize/deserialize into a second instance), several instances."""
from __future__ import annotations

import subprocess
from pathlib import Path

import fmpy
import numpy as np
import pytest

from fmu_helpers import HERE, REPO, communication_points, compile_c, drive_backend, fake_env
from pymoorfem.abi.embedding import load_backend
from fmu_helpers import FAKE_BACKEND

PLAT = {2: "linux64", 3: "x86_64-linux"}


@pytest.fixture(scope="session")
def host(tmp_path_factory):
    return compile_c(HERE / "fmu_host.c", tmp_path_factory.mktemp("host") / "fmu_host",
                     REPO / "capi" / "fmu" / "third_party")


def _args(extracted_dir, version):
    d = Path(extracted_dir)
    md = fmpy.read_model_description(str(d / "modelDescription.xml"))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    start = {v.name: float(v.start) for v in md.modelVariables if v.causality == "input"}
    resources = (d / "resources").as_uri() if version == 2 else str(d / "resources") + "/"
    lib = d / "binaries" / PLAT[version] / f"{md.coSimulation.modelIdentifier}.so"
    return md, vr, start, [str(version), str(lib), resources, md.guid]


def _run(host, args, *extra, env=None, check=True):
    proc = subprocess.run([str(host), *args, *map(str, extra)], env=env or fake_env(), capture_output=True,
                          text=True, timeout=120)
    if check and proc.returncode != 0:
        raise AssertionError(f"host failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}")
    return proc


def _surge_args(vr, start, surge_names):
    out = []
    for n in surge_names:
        out += ["-x", f"{vr[n]}={start[n]!r}"]
    for n in surge_names:
        out += ["-v", vr[n.replace('_x', '_vx')]]
    return out


@pytest.mark.parametrize("version", [2, 3])
def test_c_host_matches_direct_backend(host, extracted, fake_input, version):
    md, vr, start, args = _args(extracted[version], version)
    surge_names = ["body1_x", "point6_x"]
    outs = ["line1_fairlead_tension", "line2_fairlead_tension", "line3_fairlead_tension",
            "line1_anchor_tension", "body1_fx", "point6_fx"]
    n, h = 20, 0.05
    proc = _run(host, args, *_surge_args(vr, start, surge_names), *sum((["-o", vr[o]] for o in outs), []),
                "-n", n, "-h", h)
    assert "DONE" in proc.stdout, proc.stdout
    rows = np.array([[float(w) for w in line.split()[1:]] for line in proc.stdout.splitlines()
                     if line.startswith("OUT ")])
    names = list(start)[: len(start) // 2]
    times = communication_points(0.0, n * h, h)
    assert len(times) == n + 1 == len(rows)
    t, fair, anch, loads = drive_backend(load_backend(str(FAKE_BACKEND)), fake_input, names,
                                         [start[k] for k in names], surge_names, times, 3)
    np.testing.assert_allclose(rows[:, 0], t, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rows[:, 1:4], fair, rtol=1e-9, atol=0)
    np.testing.assert_allclose(rows[:, 4], anch[:, 0], rtol=1e-9, atol=0)
    np.testing.assert_allclose(rows[:, 5], loads[:, names.index("body1_x")], rtol=1e-9, atol=1e-6)
    np.testing.assert_allclose(rows[:, 6], loads[:, names.index("point6_x")], rtol=1e-9, atol=1e-6)


@pytest.mark.parametrize("version", [2, 3])
def test_c_host_state_restore_is_bit_identical(host, extracted, version):
    md, vr, start, args = _args(extracted[version], version)
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
    proc = _run(host, args, *_surge_args(vr, start, ["body1_x", "point6_x"]),
                *sum((["-o", o] for o in outs), []), "-n", 40, "-h", 0.05, "-s", 15)
    assert "STATE_OK" in proc.stdout, proc.stdout


@pytest.mark.parametrize("version", [2, 3])
def test_c_host_several_instances(host, extracted, version):
    md, vr, start, args = _args(extracted[version], version)
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
    proc = _run(host, args, *_surge_args(vr, start, ["point6_x"]), *sum((["-o", o] for o in outs), []),
                "-n", 25, "-i", 3)
    assert "INSTANCES_OK 3" in proc.stdout, proc.stdout


@pytest.mark.parametrize("version", [2, 3])
def test_c_host_bad_token_gives_null_and_a_log(host, extracted, version):
    md, vr, start, args = _args(extracted[version], version)
    args[3] = "{00000000-0000-0000-0000-000000000000}"
    proc = _run(host, args, "-n", 1, check=False)
    assert proc.returncode == 1
    assert "FAIL instantiate returned NULL" in proc.stdout
    assert "LOG 3 logStatusError" in proc.stdout and "{00000000-0000-0000-0000-000000000000}" in proc.stdout


@pytest.mark.parametrize("version", [2, 3])
def test_c_host_bad_resources_gives_null_and_a_log(host, extracted, tmp_path, version):
    md, vr, start, args = _args(extracted[version], version)
    args[2] = tmp_path.as_uri() if version == 2 else str(tmp_path)
    proc = _run(host, args, "-n", 1, check=False)
    assert "FAIL instantiate returned NULL" in proc.stdout
    assert "does not exist" in proc.stdout, proc.stdout


def test_c_host_python_unusable_is_fatal_not_a_crash(host, extracted, tmp_path):
    md, vr, start, args = _args(extracted[2], 2)
    proc = _run(host, args, "-n", 1, env=fake_env(PYMOORFEM_PYTHON=str(tmp_path / "no-python")), check=False)
    assert proc.returncode == 1 and "FAIL instantiate returned NULL" in proc.stdout
    assert "LOG 4 logStatusFatal" in proc.stdout and "embedded Python failed to start" in proc.stdout
