"""Fixtures of the C ABI tests: the library is built once per session, the C hosts once each."""
from __future__ import annotations

import glob
import os
import shutil
import subprocess
from pathlib import Path

import pytest

from capi_helpers import EXAMPLES, FAKE_INPUT, OC4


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
    from pymoorfem.abi.capi_build import build_capi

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
            for name in ("md_host", "md_v1_host", "md_threads")}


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

