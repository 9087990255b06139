"""A host using the macros, types and constants of MoorDyn's public headers compiles against ours and
gets MoorDyn's meaning from each (issue 10: MoorDyn's own ``minimal`` and ``rods`` programs print
``__PRETTY_FUNC_NAME__``)."""
import os
import subprocess

import pytest

from capi_helpers import HERE
from pymoorfem.abi.capi_build import CAPI_SOURCE_DIR

HOST = HERE / "macros_host.c"
INCLUDE = CAPI_SOURCE_DIR / "include"


def build_and_run(tmp_path, lang: str, *defines) -> dict:
    cc = os.environ.get("CC", "cc").split()
    flags = ["-std=c99"] if lang == "c" else ["-x", "c++", "-std=c++17"]
    exe = tmp_path / f"macros_{lang}"
    cmd = [*cc, *flags, "-Wall", "-Wextra", "-Werror", "-pedantic", *defines, f"-I{INCLUDE}", str(HOST),
           "-o", str(exe)]
    build = subprocess.run(cmd, capture_output=True, text=True)
    assert build.returncode == 0, f"{' '.join(cmd)}\n{build.stderr}"
    out = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout
    return dict(line.split(" ", 1) for line in out.splitlines())


@pytest.fixture(scope="module", params=["c", "c++"])
def host(request, tmp_path_factory):
    return request.param, build_and_run(tmp_path_factory.mktemp(request.param), request.param)


def test_function_name_macros(host):
    lang, r = host
    assert r["FUNC"] == "probe"
    if lang == "c++":          # the decorated signature, as MoorDyn's C++ tests print it
        assert r["PRETTY"] == "int probe(int, int)"
    else:                      # C compilers have no decorated name: the plain name
        assert r["PRETTY"] == "probe"


def test_string_macros_and_decldir(host):
    _, r = host
    assert r["XSTR"] == "-6"                       # expanded first
    assert r["STR"] == "MOORDYN_INVALID_VALUE"     # as written
    assert r["DECLDIR"] == "[]"                    # nothing for a host on Linux


def test_codes_levels_and_handles(host):
    _, r = host
    assert [int(v) for v in r["CODES"].split()] == [0, -1, -2, -3, -4, -5, -6, -7, -255]
    assert [int(v) for v in r["LEVELS"].split()] == [0, 1, 2, 3, 4096]
    assert r["HANDLES"] == "1" and r["SIZE"] == "8"


def test_version_and_build_options(host):
    _, r = host
    assert r["VERSION"] == '2 7 2.7' and r["VERSION_NUMBER"] == "2.7" and r["VERSION_TEST"] == "1"
    assert r["SINGLE"] == "0"      # doubles
    assert r["VTK"] == "0"         # the *VTK functions return MOORDYN_NON_IMPLEMENTED


@pytest.mark.parametrize("lang", ["c", "c++"])
def test_deprecated_makes_the_compiler_warn(tmp_path, lang):
    cc = os.environ.get("CC", "cc").split()
    flags = ["-std=c99"] if lang == "c" else ["-x", "c++", "-std=c++17"]
    proc = subprocess.run([*cc, *flags, "-DCALL_DEPRECATED", f"-I{INCLUDE}", "-fsyntax-only", str(HOST)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "old_probe" in proc.stderr and "deprecated" in proc.stderr
