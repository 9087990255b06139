"""Cost the C ABI adds to a MoorDyn_Step call, over the same call made directly in Python.

Both sides use the fake backend of the C ABI tests (tests/abi/capi/fake_backend.py: two linear
springs, 6 coupled DOFs), so the difference is the edge alone: C wrapper, cffi callback, GIL,
handle lookup, array unpacking, force copy-out, time read-back and NaN check.

    python benchmarks/capi_overhead.py            # prints a dict
    from benchmarks.capi_overhead import main; main(n=100_000)

Target: overhead <= 20 us per call.
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
FAKE_DIR = REPO / "tests" / "abi" / "capi"
FAKE_INPUT = """k 1000.0
segments 4
line 10 0 -100   0 0 -10
line -10 0 -100  0 5 -10
"""


def _python_step_us(input_path: Path, n: int) -> float:
    sys.path.insert(0, str(FAKE_DIR))
    try:
        import fake_backend as fb
    finally:
        sys.path.remove(str(FAKE_DIR))
    s = fb.Create(str(input_path))
    ndof = fb.NCoupledDOF(s)
    x = [v for ln in s.lines for v in ln.r]
    xd = [0.0] * ndof
    fb.Init(s, x, xd)
    step, dt = fb.Step, 0.01
    for _ in range(1000):
        step(s, x, xd, 0.0, dt)
    fb.CALLS.clear()
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(n):
            step(s, list(x), list(xd), 0.0, dt)     # the C layer hands the backend fresh lists
        best = min(best, time.perf_counter() - t0)
        fb.CALLS.clear()
    return 1e6 * best / n


def _c_step_us(lib: Path, include: Path, input_path: Path, n: int, workdir: Path) -> float:
    exe = workdir / "md_bench"
    subprocess.run([os.environ.get("CC", "cc"), "-std=c99", "-O2", f"-I{include}",
                    str(REPO / "capi" / "examples" / "md_bench.c"), "-o", str(exe),
                    f"-L{lib.parent}", "-lmoordyn", f"-Wl,-rpath,{lib.parent}"], check=True)
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "PYMOORFEM_"))}
    env.update(PYMOORFEM_CAPI_BACKEND="fake_backend", PYMOORFEM_CAPI_PATH=str(FAKE_DIR))
    best = float("inf")
    for _ in range(3):
        out = subprocess.run([str(exe), str(input_path), str(n)], env=env, capture_output=True,
                             text=True, check=True).stdout
        best = min(best, float(re.search(r"BENCH \d+ \d+ \S+ (\S+)", out).group(1)))
    return best


def main(n: int = 100_000, lib: str | os.PathLike | None = None) -> dict:
    """Measure and return ``{"c_step_us", "python_step_us", "overhead_us", "target_us", "n"}``.

    ``lib``: an already built ``libmoordyn.so.2`` (its ``../include`` must hold the headers);
    by default the library is built into a temporary directory.
    """
    with tempfile.TemporaryDirectory(prefix="capi-bench-") as tmp:
        tmp = Path(tmp)
        if lib is None:
            from pymoorfem.abi.capi_build import build_capi
            lib = build_capi(tmp / "capi")
        lib = Path(lib)
        inp = tmp / "fake.txt"
        inp.write_text(FAKE_INPUT)
        c_us = _c_step_us(lib, lib.parent.parent / "include", inp, n, tmp)
        py_us = _python_step_us(inp, n)
    return {"c_step_us": round(c_us, 3), "python_step_us": round(py_us, 3),
            "overhead_us": round(c_us - py_us, 3), "target_us": 20.0, "n": n, "ndof": 6}


if __name__ == "__main__":
    print(main())
