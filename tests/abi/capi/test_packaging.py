"""A non-editable install carries capi/ (package data through the pymoorfem/_capi symlink), and
build_capi works from it with no source tree around."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

from capi_helpers import REPO, clean_env, run

#: Every file of capi/: our C sources and headers, and the vendored FMI headers with their licence.
CAPI_FILES = sorted(str(p.relative_to(REPO / "capi")) for p in (REPO / "capi").rglob("*") if p.is_file())


def test_the_package_link_points_at_capi():
    link = REPO / "pymoorfem" / "_capi"
    assert link.is_symlink() and link.resolve() == (REPO / "capi").resolve()
    from pymoorfem.abi.capi_build import CAPI_SOURCE_DIR
    assert CAPI_SOURCE_DIR == (REPO / "capi").resolve()


def test_build_capi_from_a_non_editable_install(tmp_path):
    pytest.importorskip("setuptools")
    if os.environ.get("CC", "cc") and subprocess.run(["which", os.environ.get("CC", "cc")],
                                                     capture_output=True).returncode:
        pytest.skip("no C compiler")
    lib = tmp_path / "site"
    # what a wheel holds: setuptools' build_py with the pyproject's package data
    run([sys.executable, "-c", "import setuptools; setuptools.setup()", "-q", "build_py",
         "--build-lib", lib], clean_env(), cwd=REPO, timeout=300)
    installed = lib / "pymoorfem" / "_capi"
    assert installed.is_dir() and not installed.is_symlink()
    got = sorted(str(p.relative_to(installed)) for p in installed.rglob("*") if p.is_file())
    assert got == CAPI_FILES
    code = ("import sys; from pymoorfem.abi.capi_build import CAPI_SOURCE_DIR, build_capi\n"
            "print('SRC', CAPI_SOURCE_DIR)\n"
            "print('LIB', build_capi(sys.argv[1]))\n")
    proc = run([sys.executable, "-c", code, tmp_path / "out"], clean_env(PYTHONPATH=lib),
               cwd=tmp_path, timeout=300)
    assert f"SRC {installed.resolve()}" in proc.stdout
    assert (tmp_path / "out" / "lib" / "libmoordyn.so.2").is_file()
    assert sorted(p.name for p in (tmp_path / "out" / "include").iterdir()) == \
        sorted(Path(f).name for f in CAPI_FILES if f.startswith("include/"))
