"""Cost the FMU adds per coupling step, over calling the same backend directly in Python.

Both sides use the fake backend of the FMU tests (tests/abi/fmu/fake_backend.py over the test input
of tests/abi/fmu/fmu_helpers.py: a coupled body and a coupled point, 9 coupled DOFs, 3 lines), so the
difference is the FMU edge alone: the C exports, cffi callbacks, GIL, instance lookup, value
reference checks, input/output copies, the NaN check of the loads.

* C side: tests/abi/fmu/fmu_host.c (dlopen, no Python in the host process) times n steps of
  ``SetReal`` (all 18 inputs) + ``DoStep`` + ``GetReal`` (all 15 outputs).
* Python side: the backend's ``Step`` with fresh lists, plus (second figure) the six line-tension
  getters the FMU calls per step to refresh its tension outputs.

    python benchmarks/fmu_overhead.py             # prints a dict
    from benchmarks.fmu_overhead import main; main(n=20_000)

Target: overhead <= 20 us per step.
"""
from __future__ import annotations

import math
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
TESTS = REPO / "tests" / "abi" / "fmu"


def _helpers():
    sys.path.insert(0, str(TESTS))
    try:
        import fmu_helpers
    finally:
        sys.path.remove(str(TESTS))
    return fmu_helpers


def _python_us(input_path: Path, n: int, repeats: int = 3) -> tuple[float, float]:
    from pymoorfem.abi.embedding import load_backend

    fb = load_backend(str(TESTS / "fake_backend.py"))
    s = fb.Create(str(input_path))
    ndof = fb.NCoupledDOF(s)
    x, xd = list(s.r0), [0.0] * ndof
    fb.Init(s, x, xd)
    lines = [fb.GetLine(s, i) for i in range(1, fb.GetNumberLines(s) + 1)]
    step, fair, node_ten, hypot = fb.Step, fb.GetLineFairTen, fb.GetLineNodeTen, math.hypot
    for _ in range(1000):
        step(s, list(x), list(xd), 0.0, 0.01)
    best_step = best_all = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(n):
            step(s, list(x), list(xd), 0.0, 0.01)
        t1 = time.perf_counter()
        for _ in range(n):
            step(s, list(x), list(xd), 0.0, 0.01)
            [fair(ln) for ln in lines]
            [hypot(*node_ten(ln, 0)) for ln in lines]
        t2 = time.perf_counter()
        best_step = min(best_step, t1 - t0)
        best_all = min(best_all, t2 - t1)
    fb.CALLS.clear()
    return 1e6 * best_step / n, 1e6 * best_all / n


def _c_us(fmu: Path, version: int, host: Path, n: int, workdir: Path, env: dict, repeats: int = 3) -> float:
    import fmpy

    d = Path(fmpy.extract(str(fmu), unzipdir=str(workdir / f"x{version}")))
    md = fmpy.read_model_description(str(d / "modelDescription.xml"))
    plat = "linux64" if version == 2 else "x86_64-linux"
    lib = d / "binaries" / plat / f"{md.coSimulation.modelIdentifier}.so"
    resources = (d / "resources").as_uri() if version == 2 else str(d / "resources") + "/"
    args = [str(host), str(version), str(lib), resources, md.guid, "-n", str(n), "-h", "0.01", "-b"]
    for v in md.modelVariables:
        if v.causality == "input" and v.name.split("_")[-1] in ("x", "y", "z", "roll", "pitch", "yaw"):
            args += ["-x", f"{v.valueReference}={float(v.start)!r}"]
        elif v.causality == "input":
            args += ["-v", str(v.valueReference)]
        elif v.causality == "output":
            args += ["-o", str(v.valueReference)]
    best = float("inf")
    for _ in range(repeats):
        out = subprocess.run(args, env=env, capture_output=True, text=True, check=True, timeout=600).stdout
        m = re.search(r"US_PER_STEP ([0-9.eE+-]+)", out)
        if m is None:
            raise RuntimeError(f"the host printed no timing:\n{out}")
        best = min(best, float(m.group(1)))
    return best


def main(n: int = 20_000) -> dict:
    """Measure; returns a dict of microseconds per step (best of 3 runs each)."""
    from pymoorfem.abi.fmu_build import build_fmu

    H = _helpers()
    with tempfile.TemporaryDirectory(prefix="pymoorfem-fmu-bench-") as tmp:
        tmp = Path(tmp)
        input_path = H.write_fake_input(tmp / "input")
        host = H.compile_c(TESTS / "fmu_host.c", tmp / "fmu_host", REPO / "capi" / "fmu" / "third_party")
        env = H.fake_env()
        result = {"steps": n}
        py_step, py_all = _python_us(input_path, n)
        result["python_step_us"] = py_step
        result["python_step_and_tensions_us"] = py_all
        for version in (2, 3):
            fmu = build_fmu(input_path, tmp / f"bench{version}.fmu", version)
            c = _c_us(fmu, version, host, n, tmp, env)
            result[f"fmi{version}_c_host_us"] = c
            result[f"fmi{version}_overhead_us"] = c - py_all
            result[f"fmi{version}_overhead_vs_step_only_us"] = c - py_step
    result["target_us"] = 20.0
    result["meets_target"] = all(result[f"fmi{v}_overhead_us"] <= 20.0 for v in (2, 3))
    return result


if __name__ == "__main__":
    import pprint

    pprint.pprint(main(int(sys.argv[1]) if len(sys.argv) > 1 else 20_000))
