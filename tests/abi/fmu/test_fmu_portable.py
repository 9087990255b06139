"""Portable FMUs: an FMU built here, with the building machine's interpreter gone, runs in a fresh virtual
environment where pymoorfem was pip-installed from this checkout (a C host, no Python in the process: the
FMU finds the interpreter and the package where it runs); where pymoorfem is missing it fails to
instantiate with a message naming the interpreter it found and what to do."""
from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from fmu_helpers import FAKE_BACKEND, HERE, REPO, compile_c, write_fake_input

pytestmark = pytest.mark.slow

BASE_PATH = "/usr/bin:/bin"


def _venv(path: Path, install: bool) -> Path:
    subprocess.run([sys.executable, "-m", "venv", str(path)], check=True, capture_output=True, timeout=120)
    if install:
        proc = subprocess.run([str(path / "bin" / "pip"), "install", "--quiet", str(REPO)], capture_output=True,
                              text=True, timeout=600)
        if proc.returncode != 0:
            pytest.skip(f"cannot pip install the checkout into a fresh venv: {proc.stderr[-500:]}")
    return path


def _env(**extra) -> dict:
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("PYTHON", "PYMOORFEM_")) and k not in ("VIRTUAL_ENV", "PATH")}
    env.update({"PATH": BASE_PATH, "PYMOORFEM_FMU_BACKEND": str(FAKE_BACKEND)})
    env.update(extra)
    return env


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """An FMU whose baked interpreter (the 'building machine's') does not exist here."""
    from pymoorfem.abi.fmu_build import build_fmu
    d = tmp_path_factory.mktemp("portable")
    fmu = build_fmu(write_fake_input(d / "input"), d / "portable.fmu", 2, python="/building/machine/venv/bin/python")
    host = compile_c(HERE / "fmu_host.c", d / "fmu_host", REPO / "capi" / "fmu" / "third_party")
    return fmu, host


def _unpack(fmu: Path, into: Path) -> list[str]:
    with zipfile.ZipFile(fmu) as z:
        z.extractall(into)
    import fmpy
    md = fmpy.read_model_description(str(into / "modelDescription.xml"))
    lib = into / "binaries" / "linux64" / f"{md.coSimulation.modelIdentifier}.so"
    out = [v.valueReference for v in md.modelVariables if v.name == "line1_fairlead_tension"]
    return ["2", str(lib), (into / "resources").as_uri(), md.guid, "-o", str(out[0]), "-n", "3", "-h", "0.05"]


def test_fmu_runs_in_a_fresh_venv_it_was_moved_into(built, tmp_path):
    fmu, host = built
    target = _venv(tmp_path / "target", install=True)
    args = _unpack(fmu, target / "models" / "mooring")       # the FMU moved into the environment
    proc = subprocess.run([str(host), *args], env=_env(), capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    rows = [line.split() for line in proc.stdout.splitlines() if line.startswith("OUT ")]
    assert len(rows) == 4 and float(rows[-1][2]) > 0.0                          # a fairlead tension [N]
    # and from outside the environment, with that environment active
    args = _unpack(fmu, tmp_path / "elsewhere")
    proc = subprocess.run([str(host), *args], env=_env(VIRTUAL_ENV=str(target)), capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_fmu_without_pymoorfem_says_so(built, tmp_path):
    """A venv without pymoorfem on PATH: the FMU does not instantiate and says which Python it tried."""
    fmu, host = built
    bare = _venv(tmp_path / "bare", install=False)
    args = _unpack(fmu, tmp_path / "unpacked")
    proc = subprocess.run([str(host), *args], env=_env(PATH=f"{bare}/bin:{BASE_PATH}"), capture_output=True,
                          text=True, timeout=300)
    assert proc.returncode != 0
    # a bare venv has not even cffi: the start-up names the interpreter it found and what to install
    assert f"in the Python at {bare / 'bin' / 'python3'}" in proc.stderr
    assert "pip install pymoorfem" in proc.stderr and "PYMOORFEM_PYTHON" in proc.stderr
    assert "/building/machine" not in proc.stderr
    # with cffi but no pymoorfem: the FMU's own start-up code says it
    subprocess.run([str(bare / "bin" / "pip"), "install", "--quiet", "cffi"], check=True, capture_output=True,
                   timeout=300)
    proc = subprocess.run([str(host), *args], env=_env(PATH=f"{bare}/bin:{BASE_PATH}"), capture_output=True,
                          text=True, timeout=300)
    assert proc.returncode != 0
    assert f"cannot import pymoorfem in the Python environment of {bare / 'bin' / 'python3'}" in proc.stderr
