"""The headers are plain C, C++-safe, and their constants are MoorDyn's."""
import os
import re
import subprocess

import pytest

from pymoorfem.abi.capi_build import CAPI_SOURCE_DIR, HEADERS
from pymoorfem.errors import MoorDynCode

INCLUDE = CAPI_SOURCE_DIR / "include"


def compile_snippet(tmp_path, code, lang_flags):
    src = tmp_path / "snippet.c"
    src.write_text(code)
    cc = os.environ.get("CC", "cc").split()
    return subprocess.run([*cc, "-Wall", "-Wextra", "-Werror", "-pedantic", *lang_flags,
                           f"-I{INCLUDE}", "-fsyntax-only", str(src)], capture_output=True, text=True)


@pytest.mark.parametrize("flags", [["-std=c89"], ["-std=c99"], ["-std=c11"], ["-x", "c++", "-std=c++11"]],
                         ids=["c89", "c99", "c11", "c++11"])
@pytest.mark.parametrize("header", HEADERS)
def test_header_compiles_alone(tmp_path, header, flags):
    proc = compile_snippet(tmp_path, f'#include "{header}"\nint main(void) {{ return 0; }}\n', flags)
    assert proc.returncode == 0, proc.stderr


def test_all_headers_together_in_cxx(tmp_path):
    code = "".join(f'#include "{h}"\n' for h in reversed(HEADERS)) + "int main() { return 0; }\n"
    proc = compile_snippet(tmp_path, code, ["-x", "c++"])
    assert proc.returncode == 0, proc.stderr


def test_error_codes_and_levels_match_moordyn():
    text = (INCLUDE / "MoorDynAPI.h").read_text()
    defs = dict(re.findall(r"#define (MOORDYN_\w+) (-?\d+)", text))
    for code in MoorDynCode:
        assert int(defs[f"MOORDYN_{code.name}"]) == int(code)
    assert {k: int(v) for k, v in defs.items() if k.endswith(("_LEVEL", "NO_OUTPUT"))} == {
        "MOORDYN_ERR_LEVEL": 3, "MOORDYN_WRN_LEVEL": 2, "MOORDYN_MSG_LEVEL": 1,
        "MOORDYN_DBG_LEVEL": 0, "MOORDYN_NO_OUTPUT": 4096}


def test_handle_typedefs_are_opaque_struct_pointers():
    text = "".join((INCLUDE / h).read_text() for h in HEADERS)
    for t in ("MoorDyn", "MoorDynLine", "MoorDynPoint", "MoorDynBody", "MoorDynRod", "MoorDynWaves",
              "MoorDynSeafloor"):
        assert re.search(rf"typedef struct __{t}\* {t};", text), t


def test_deprecated_inline_helpers_work_and_warn(tmp_path):
    code = ('#include "MoorDyn2.h"\n'
            "int f(MoorDyn s, double* r) { return MoorDyn_GetWaveKinCoordinates(s, r); }\n")
    proc = compile_snippet(tmp_path, code, ["-std=c99", "-Wno-error"])
    assert proc.returncode == 0
    assert "deprecated" in proc.stderr
