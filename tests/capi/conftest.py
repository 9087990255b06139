"""Fixtures of the C ABI tests: the library is built once per session, the C hosts once each.

Every host runs as its own process with a clean environment (no PYTHONPATH / PYTHONHOME): the
library must find its interpreter by itself.  The fake backend (``fake_backend.py`` here) is
selected with ``PYMOORFEM_CAPI_BACKEND=fake_backend`` and found through ``PYMOORFEM_CAPI_PATH``.
"""
from __future__ import annotations

import glob
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
EXAMPLES = REPO / "capi" / "examples"
OC4 = REPO / "r-test-cases" / "OC4Semi_WSt_WavesWN" / "NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat"

FAKE_INPUT = """\
# fake backend input: two springs, anchor -> fairlead
k 1000.0
segments 4
dt 0.01
line 10 0 -100   0 0 -10
line -10 0 -100  0 5 -10
"""


def clean_env(**extra) -> dict:
    """The environment of a host process: no Python variables, plus ``extra``."""
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("PYTHON", "PYMOORFEM_")) and k not in ("VIRTUAL_ENV",)}
    env.update({k: str(v) for k, v in extra.items()})
    return env


def fake_env(**extra) -> dict:
    return clean_env(PYMOORFEM_CAPI_BACKEND="fake_backend", PYMOORFEM_CAPI_PATH=HERE, **extra)


def run(cmd, env, cwd=None, timeout=120, check=True) -> subprocess.CompletedProcess:
    proc = subprocess.run([str(c) for c in cmd], env=env, cwd=cwd, capture_output=True,
                          timeout=timeout)
    proc.stdout = proc.stdout.decode(errors="replace")
    proc.stderr = proc.stderr.decode(errors="replace")
    if check and proc.returncode != 0:
        raise AssertionError(f"{cmd} exited with {proc.returncode}\nstdout:\n{proc.stdout}\n"
                             f"stderr:\n{proc.stderr}")
    return proc


def tagged(text: str, tag: str) -> list[list[str]]:
    """The fields after every ``TAG`` in a host's output (MoorDyn's progress output has no newlines)."""
    return [m.split() for m in re.findall(rf"\b{tag} ([^\n]*)", text)]


def _real_library():
    try:
        import moordyn  # noqa: F401
    except ImportError:
        return None
    import importlib.util
    spec = importlib.util.find_spec("moordyn")
    libs = Path(spec.origin).resolve().parent.parent / "moordyn.libs"
    found = sorted(glob.glob(str(libs / "libmoordyn*.so*")))
    return Path(found[0]) if found else None


@pytest.fixture(scope="session")
def capi(tmp_path_factory):
    """The built library: ``{"root", "lib", "include", "libdir"}``."""
    if shutil.which(os.environ.get("CC", "cc")) is None:
        pytest.skip("no C compiler")
    from pymoorfem.capi_build import build_capi

    root = tmp_path_factory.mktemp("capi")
    lib = build_capi(root)
    return {"root": root, "lib": lib, "include": root / "include", "libdir": root / "lib"}


@pytest.fixture(scope="session")
def real_lib():
    lib = _real_library()
    if lib is None:
        pytest.skip("the moordyn wheel (reference libmoordyn) is not installed")
    return lib


def _compile(src: Path, out: Path, include: Path, link: list[str]) -> Path:
    cc = os.environ.get("CC", "cc").split()
    cmd = [*cc, "-std=c99", "-Wall", "-Wextra", "-Werror", f"-I{include}", str(src), "-o", str(out),
           *link, "-lm", "-lpthread", "-ldl"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise AssertionError(f"compiling {src.name} failed:\n{' '.join(cmd)}\n{proc.stderr}")
    return out


@pytest.fixture(scope="session")
def hosts(capi, tmp_path_factory):
    """C hosts linked against our library: name -> executable."""
    d = tmp_path_factory.mktemp("hosts")
    link = [f"-L{capi['libdir']}", "-lmoordyn", f"-Wl,-rpath,{capi['libdir']}"]
    out = {}
    for name in ("md_host", "md_v1_host", "md_threads", "md_bench"):
        out[name] = _compile(EXAMPLES / f"{name}.c", d / name, capi["include"], link)
    out["md_dlopen"] = _compile(EXAMPLES / "md_dlopen.c", d / "md_dlopen", capi["include"], [])
    return out


@pytest.fixture(scope="session")
def real_hosts(capi, real_lib, tmp_path_factory):
    """The same C hosts, compiled with our headers and linked against MoorDyn's own library."""
    d = tmp_path_factory.mktemp("real_hosts")
    link = [str(real_lib), f"-Wl,-rpath,{real_lib.parent}"]
    return {name: _compile(EXAMPLES / f"{name}.c", d / name, capi["include"], link)
            for name in ("md_host", "md_v1_host")}


@pytest.fixture
def fake_input(tmp_path) -> Path:
    p = tmp_path / "fake.txt"
    p.write_text(FAKE_INPUT)
    return p


@pytest.fixture
def oc4_input(tmp_path) -> Path:
    if not OC4.exists():
        pytest.skip(f"{OC4} is missing")
    p = tmp_path / OC4.name
    shutil.copy(OC4, p)
    return p


PYTHON = sys.executable
