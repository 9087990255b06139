"""What the C-facing edges cost per step: ``pymoorfem bench capi`` and ``pymoorfem bench fmu``.

Both build the edge (``libmoordyn.so.2``, the FMUs) and plain C hosts into a temporary folder, and need a
checkout of pymoorfem (the hosts' sources in ``capi/examples`` and ``tests/abi/fmu``, the fake backends of the
ABI tests in ``tests/abi/capi`` and ``tests/abi/fmu``).

``capi``
    (a) ``capi_overhead``: the cost a ``MoorDyn_Step`` call adds over the same call made directly in
        Python, on the fake backend of the C ABI tests (two linear springs, 6 coupled DOFs): the edge
        alone (C wrapper, cffi callback, GIL, handle lookup, array copies, time read-back, NaN check).
        ``md_bench`` (C, clock_gettime around N calls after 1000 untimed ones) against a Python loop
        over the same calls (after 1000 untimed ones). Target: ≤ 20 µs.
    (b) ``capi_rtf.overhead``: the same on the *real* backend, with a tiny system (the paper's catenary
        line with 2 segments, held still: one Newton iteration per step, so the edge is visible). The
        Python side runs in a fresh process like the C host; its first run (Create, Init and the 1000
        untimed steps: what numba compiled, how long, nothing on this path since the kernels are C) is
        reported.
    (c) ``capi_rtf.rtf``: the real-time factor of the OC4 three-line system (3 coupled fairleads, 20
        segments each) driven through the C ABI by ``md_host`` with a harmonic surge of the fairleads
        (2 m, 12.5 s, ramped over one period) at dt = 0.0125 s, ours beside MoorDyn's own library (its
        file has dtM = 0.001 s). Each host runs first for a few steps untimed (``first_run``: the
        interpreter starts and loads the C kernels built at install), and ``warm_ms_per_step`` is the
        difference of a long and a short run per extra step, the host's start-up excluded. Accuracy: each fairlead's tension range over the
        run against MoorDyn's library's, the difference in % of its range. Equal accuracy
        (:mod:`.bench_equal`, in-process through the Python module before the hosts run, on md_host's
        motion: linear ramp, exact velocities, the first 40 s): MoorDyn at the file's settings and our
        candidate settings against each code's converged reference; the cheapest candidate within
        MoorDyn's error is then run by md_host on our library, its ``pmf_`` option rows added to the
        input file. Keys added to ``capi_rtf.rtf``: ``ratio_wall_equal_accuracy`` (beside the default's
        ``ratio_wall``) and ``equal_accuracy``: the keys of :func:`.bench_equal.equal_accuracy`,
        ``timed`` (md_host's figures of the chosen setting, as ``pymoorfem``'s), ``cheapest_timed`` (of
        it and the default, if within MoorDyn's error too, the cheaper on the host's wall time),
        ``ratio_wall`` and ``ratio_warm`` (the cheaper's over MoorDyn's library; None when no setting
        is as accurate as MoorDyn).

``fmu``
    The cost the FMU adds per coupling step, FMI 2 and FMI 3, over calling the same fake backend
    directly in Python (a coupled body and a coupled point, 9 coupled DOFs, 3 lines; the tests' fake
    backend and input): ``tests/abi/fmu/fmu_host.c`` (dlopen, no Python in the host) times n steps of
    ``SetReal`` (all inputs) + ``DoStep`` + ``GetReal`` (all outputs) after 1000 untimed ones; the
    Python side is the backend's ``Step`` with fresh lists, plus the six line-tension getters the FMU
    calls per step. The fake backend has no physics to compare: ``accuracy`` says so.
    Target: ≤ 20 µs.
"""
from __future__ import annotations

import glob
import importlib.util
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from .bench_measure import CompileRecord, describe_machine, range_difference, value_range

__all__ = ["capi", "edge_overhead", "real_backend", "fmu", "real_library", "tiny_input"]

REPO = Path(__file__).resolve().parents[2]
TARGET_US = 20.0
#: md_host surge: AMP [m], PERIOD [s], RAMP [periods]
SURGE = (2.0, 12.5, 1.0)
#: The C ABI tests' fake system: two linear springs, 6 coupled DOFs.
FAKE_INPUT = """k 1000.0
segments 4
line 10 0 -100   0 0 -10
line -10 0 -100  0 5 -10
"""


def _checkout(relative: str) -> Path:
    """A file of the pymoorfem checkout, or a FileNotFoundError that says what is missing."""
    path = REPO / relative
    if not path.exists():
        raise FileNotFoundError(f"{path}: the C ABI and FMU benchmarks need a checkout of pymoorfem "
                                "(capi/examples, tests/abi/capi, tests/abi/fmu); install it with pip install -e .")
    return path


def _load(name: str, relative: str):
    """Import a helper module of the checkout's tests by its path."""
    spec = importlib.util.spec_from_file_location(name, _checkout(relative))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def real_library() -> Path | None:
    """MoorDyn's libmoordyn shipped in the ``moordyn`` wheel, or None."""
    spec = importlib.util.find_spec("moordyn")
    if spec is None or spec.origin is None:
        return None
    found = sorted(glob.glob(str(Path(spec.origin).resolve().parent.parent / "moordyn.libs" / "libmoordyn*.so*")))
    return Path(found[0]) if found else None


def _host_env(**extra) -> dict:
    """A C host's environment: no Python variables (the library finds its interpreter itself)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "PYMOORFEM_"))}
    env.update(extra)
    return env


def _compile_host(name: str, out: Path, include: Path, lib: Path) -> Path:
    """Build ``capi/examples/<name>.c`` against ``lib`` (ours or MoorDyn's)."""
    link = [f"-L{lib.parent}", "-lmoordyn"] if lib.name.startswith("libmoordyn.so") else [str(lib)]
    cmd = [*os.environ.get("CC", "cc").split(), "-std=c99", "-O2", f"-I{include}",
           str(_checkout(f"capi/examples/{name}.c")), "-o", str(out), *link, f"-Wl,-rpath,{lib.parent}", "-lm",
           "-lpthread"]
    subprocess.run(cmd, check=True, capture_output=True)
    return out


def _run(cmd, env=None, cwd=None, timeout: float = 3600) -> tuple[str, float]:
    """(stdout, wall time of the process [s])."""
    t0 = time.perf_counter()
    out = subprocess.run([str(c) for c in cmd], env=env, cwd=cwd, capture_output=True, text=True, check=True,
                         timeout=timeout).stdout
    return out, time.perf_counter() - t0


def _md_bench_us(exe: Path, inp: Path, n: int, dt: float, env: dict) -> tuple[float, float]:
    """(µs per MoorDyn_Step of one md_bench process, that process's wall time [s])."""
    out, wall = _run([exe, inp, n, dt], env=env, cwd=inp.parent)
    return float(re.search(r"BENCH \d+ \d+ \S+ (\S+)", out).group(1)), wall


# ----------------------------------------------------------------------------------------------------------
# capi (a): the edge alone, on the fake backend


def _fake_python_step_us(input_path: Path, n: int) -> float:
    fb = _load("capi_fake_backend", "tests/abi/capi/fake_backend.py")
    s = fb.Create(str(input_path))
    x = [v for ln in s.lines for v in ln.r]
    xd = [0.0] * fb.NCoupledDOF(s)
    fb.Init(s, x, xd)
    step, dt = fb.Step, 0.01
    for _ in range(1000):
        step(s, x, xd, 0.0, dt)
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(n):
            step(s, list(x), list(xd), 0.0, dt)     # the C layer hands the backend fresh lists
        best = min(best, time.perf_counter() - t0)
        fb.CALLS.clear()
    return 1e6 * best / n


def _fake_overhead(bench_exe: Path, workdir: Path, n: int) -> dict:
    """``md_bench`` on the fake backend against the same Step calls in Python (best of 3 each)."""
    inp = workdir / "fake.txt"
    inp.write_text(FAKE_INPUT)
    env = _host_env(PYMOORFEM_CAPI_BACKEND="fake_backend", PYMOORFEM_CAPI_PATH=str(_checkout("tests/abi/capi")))
    runs = [_md_bench_us(bench_exe, inp, n, 0.01, env) for _ in range(3)]
    c_us = min(us for us, _ in runs)
    py_us = _fake_python_step_us(inp, n)
    return {"c_step_us": round(c_us, 3), "python_step_us": round(py_us, 3), "overhead_us": round(c_us - py_us, 3),
            "target_us": TARGET_US, "n": n, "ndof": 6,
            "first_run": {"cold_s": runs[0][1], "warm_s": min(w for _, w in runs[1:]),
                          "note": "wall time of a whole md_bench process (start-up, backend import, n + 1000 steps)"},
            "accuracy": "not applicable: the fake backend (linear springs) measures the edge, not physics"}


def edge_overhead(n: int = 100_000, lib: str | os.PathLike | None = None) -> dict:
    """(a) of the module docstring: µs a MoorDyn_Step call costs in C and in Python on the fake backend,
    their difference and the target. ``lib``: an already built ``libmoordyn.so.2`` (its headers in
    ``../include``), by default built into a temporary folder."""
    with tempfile.TemporaryDirectory(prefix="pymoorfem-capi-bench-") as tmp:
        tmp = Path(tmp)
        lib, _ = _library(lib, tmp)
        bench = _compile_host("md_bench", tmp / "md_bench", lib.parent.parent / "include", lib)
        return _fake_overhead(bench, tmp, n)


def _library(lib, tmp: Path) -> tuple[Path, dict]:
    """(the libmoordyn.so.2 to use, {"build_capi_s": seconds} when it was built here)."""
    if lib is not None:
        return Path(lib), {}
    from ..abi.capi_build import build_capi
    t0 = time.perf_counter()
    built = build_capi(tmp / "capi")
    return Path(built), {"build_capi_s": time.perf_counter() - t0}


# ----------------------------------------------------------------------------------------------------------
# capi (b): the edge on the real backend


def tiny_input(path: Path, n_segments: int = 2) -> Path:
    """The paper's catenary file with ``n_segments`` segments."""
    text = _checkout("r-test-cases/paper_catenary/catenary.dat").read_text()
    text, k = re.subn(r"^(1 chain 1 2 835\.35) 100 -", rf"\1 {n_segments} -", text, flags=re.M)
    if k != 1:
        raise ValueError("r-test-cases/paper_catenary/catenary.dat: its line row is not '1 chain 1 2 835.35 100 -'")
    path.write_text(text)
    return path


def python_step_us(inp: Path, n: int, dt: float) -> dict:
    """``pymoorfem.moordyn.Step`` (fresh lists, as the C layer passes) on the system md_bench drives:
    µs per call (best of 3 loops of n) after a first run (Create, Init, 1000 untimed steps)."""
    from .. import moordyn as md
    with CompileRecord() as compiled:
        t0 = time.perf_counter()
        s = md.Create(str(inp))
        x = []
        for i in range(1, md.GetNumberPoints(s) + 1):
            p = md.GetPoint(s, i)
            if md.GetPointType(p) == -1:
                x += list(md.GetPointPos(p))
        xd = [0.0] * len(x)
        md.Init(s, x, xd)
        for _ in range(1000):
            md.Step(s, list(x), list(xd), 0.0, dt)
        cold = time.perf_counter() - t0
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(n):
            md.Step(s, list(x), list(xd), 0.0, dt)
        best = min(best, time.perf_counter() - t0)
    md.Close(s)
    return {"python_step_us": 1e6 * best / n, "first_run": {"cold_s": cold, **compiled.summary()}}


def _python_step_in_process(inp: Path, n: int, dt: float) -> dict:
    """:func:`python_step_us` in a fresh process, like the C host (same start-up, same caches)."""
    out, _ = _run([sys.executable, "-m", "pymoorfem.studies.bench_abi", "--python-step", inp, n, dt], cwd=inp.parent)
    return json.loads(out.strip().splitlines()[-1])


def real_overhead(bench_exe: Path, inp: Path, n: int, dt: float, rounds: int) -> dict:
    """Best C µs per MoorDyn_Step and best Python µs per Step, the two interleaved ``rounds`` times."""
    c_us, py_us, first = float("inf"), float("inf"), None
    for _ in range(rounds):
        c_us = min(c_us, _md_bench_us(bench_exe, inp, n, dt, _host_env())[0])
        py = _python_step_in_process(inp, n, dt)
        first = first or py["first_run"]
        py_us = min(py_us, py["python_step_us"])
    return {"backend": "pymoorfem.moordyn", "system": "paper catenary line, 2 segments, held still",
            "c_step_us": round(c_us, 3), "python_step_us": round(py_us, 3), "overhead_us": round(c_us - py_us, 3),
            "target_us": TARGET_US, "n": n, "first_run_python": first}


# ----------------------------------------------------------------------------------------------------------
# capi (c): the real-time factor of a C host on OC4


def _md_host(exe: Path, inp: Path, nsteps: int, dt: float, workdir: Path, options: str = "") -> dict:
    """One md_host run of ``nsteps`` on a copy of ``inp`` with the option rows ``options`` added: its WALL
    and the fairlead tensions every few steps (at most 8, the last step included: 3 getter calls per row,
    a negligible part of a step)."""
    workdir.mkdir(parents=True, exist_ok=True)
    local = workdir / inp.name
    shutil.copy(inp, local)
    # pymoorfem in one implicit step per coupling step (MoorDyn keeps the file's dtM, ignoring the option)
    local.write_text(local.read_text().replace("------------------------ OUTPUTS",
                                               f"0 pmf_dt\n{options}------------------------ OUTPUTS", 1))
    every = max(k for k in range(1, 9) if nsteps % k == 0)
    t_sim = nsteps * dt
    amp, period, ramp = SURGE
    out, process_s = _run([exe, local, t_sim, dt, amp, period, every, ramp], env=_host_env(), cwd=workdir)
    rows = [[float(v) for v in r.split()] for r in re.findall(r"\bROW ([^\n]*)", out)]
    return {"wall_s": float(re.search(r"\bWALL (\S+)", out).group(1)), "process_s": process_s, "rows": rows}


def host_rtf(exe: Path, inp: Path, t_sim: float, dt: float, workdir: Path, options: str = "") -> dict:
    """md_host on ``inp`` (with the option rows ``options``): an untimed first run of a few steps, a short
    and the long timed run (see the module docstring)."""
    nsteps = round(t_sim / dt)
    n_short = max(1, min(40, nsteps // 2))
    first = _md_host(exe, inp, n_short, dt, workdir / "first", options)
    short = _md_host(exe, inp, n_short, dt, workdir / "short", options)
    run = _md_host(exe, inp, nsteps, dt, workdir / "long", options)
    warm_ms = 1e3 * (run["wall_s"] - short["wall_s"]) / (nsteps - n_short) if nsteps > n_short else float("nan")
    tensions = [r[1:] for r in run["rows"]]
    return {"wall_s": round(run["wall_s"], 4), "rtf": round(t_sim / run["wall_s"], 3), "steps": nsteps,
            "ms_per_step": round(1e3 * run["wall_s"] / nsteps, 4), "final_fairten_N": tensions[-1],
            "warm_ms_per_step": round(warm_ms, 4), "warm_rtf": round(dt / (1e-3 * warm_ms), 3),
            "first_run": {"steps": n_short, "cold_s": first["process_s"], "warm_s": short["process_s"],
                          "stepping_cold_s": first["wall_s"], "stepping_warm_s": short["wall_s"]},
            "fairlead_range_N": [value_range(col) for col in zip(*tensions)]}


def _rtf(host: Path, host_real: Path | None, t_sim: float, dt: float, tmp: Path) -> dict:
    oc4 = _checkout("r-test-cases/OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat")
    accuracy = _host_accuracy(t_sim, dt) if host_real is not None else None
    ours = host_rtf(host, oc4, t_sim, dt, tmp / "ours")
    md = host_rtf(host_real, oc4, t_sim, dt, tmp / "real") if host_real is not None else None
    out = {"case": f"OC4 three lines, harmonic surge {SURGE[0]} m / {SURGE[1]} s of the three fairleads, "
                   f"dt = {dt} s, {t_sim} s simulated, C host md_host",
           "pymoorfem": ours, "moordyn": md, "ratio_wall": round(ours["wall_s"] / md["wall_s"], 3) if md else None}
    if md is not None:
        out["ratio_warm"] = round(ours["warm_ms_per_step"] / md["warm_ms_per_step"], 3)
        pairs = zip(ours["fairlead_range_N"], md["fairlead_range_N"])
        out["accuracy"] = {"reference": "MoorDyn's library through the same host",
                           "fairlead_range_difference_pct_of_range": [range_difference(a, b) for a, b in pairs]}
    if accuracy is not None:
        out["equal_accuracy"] = _host_equal_accuracy(accuracy, host, oc4, t_sim, dt, tmp, ours, md)
        out["ratio_wall_equal_accuracy"] = out["equal_accuracy"]["ratio_wall"]
    return out


def _host_accuracy(t_sim: float, dt: float) -> dict:
    """:func:`.bench_equal.equal_accuracy` on md_host's motion (:data:`SURGE`: linear ramp, exact velocities)."""
    from ..physics.ends import Ramp
    from .bench_equal import accuracy_case, equal_accuracy, window
    amplitude, period, ramp = SURGE
    return equal_accuracy(accuracy_case(amplitude, period, ramp, Ramp.LINEAR, dt, *window(t_sim)))


def _host_equal_accuracy(accuracy: dict, host: Path, oc4: Path, t_sim: float, dt: float, tmp: Path, ours: dict,
                         md: dict) -> dict:
    """``accuracy`` with md_host on our library at its chosen setting (``"timed"``: :func:`host_rtf`'s
    figures; the default's run when the default is chosen), ``"cheapest_timed"`` (of it and the default
    when within MoorDyn's error, :func:`.bench_equal.cheapest_timed` on the wall time), ``"ratio_wall"``
    and ``"ratio_warm"`` (the cheaper's over MoorDyn's library; None when no setting is as accurate as
    MoorDyn at the file's settings)."""
    from .bench_equal import cheapest_timed
    chosen = accuracy["equal_accuracy"]
    timed = None
    if chosen is not None:
        timed = host_rtf(host, oc4, t_sim, dt, tmp / "equal", chosen["options"]) if chosen["options"] else ours
    wall = cheapest_timed(accuracy, timed and timed["wall_s"], ours["wall_s"])
    warm = cheapest_timed(accuracy, timed and timed["warm_ms_per_step"], ours["warm_ms_per_step"])
    return {**accuracy, "timed": timed, "cheapest_timed": wall,
            "ratio_wall": None if wall is None else round(wall["seconds"] / md["wall_s"], 3),
            "ratio_warm": None if warm is None else round(warm["seconds"] / md["warm_ms_per_step"], 3)}


def real_backend(n: int = 5000, t_sim: float = 60.0, dt: float = 0.0125, lib: str | os.PathLike | None = None,
                 rounds: int = 3) -> dict:
    """(b) and (c) of the module docstring: ``{"overhead": (b), "rtf": (c), "machine"}``; ``lib`` as
    :func:`edge_overhead`'s."""
    with tempfile.TemporaryDirectory(prefix="pymoorfem-capi-bench-") as tmp:
        tmp = Path(tmp)
        lib, build = _library(lib, tmp)
        include = lib.parent.parent / "include"
        bench = _compile_host("md_bench", tmp / "md_bench", include, lib)
        host = _compile_host("md_host", tmp / "md_host", include, lib)
        real = real_library()
        host_real = _compile_host("md_host", tmp / "md_host_real", include, real) if real is not None else None
        overhead = real_overhead(bench, tiny_input(tmp / "tiny.dat"), n, 0.075, rounds)
        rtf = _rtf(host, host_real, t_sim, dt, tmp)
    return {"overhead": overhead, "rtf": rtf, "machine": describe_machine(), **build}


def capi(n: int = 5000, t_sim: float = 60.0, dt: float = 0.0125, n_fake: int = 100_000, rounds: int = 3) -> dict:
    """The whole ``capi`` case on one library built here: ``{"capi_overhead": (a), "capi_rtf":
    {"overhead": (b), "rtf": (c), "overhead_fake_backend": (a), "machine", "build_capi_s"}}``."""
    with tempfile.TemporaryDirectory(prefix="pymoorfem-capi-bench-") as tmp:
        lib, build = _library(None, Path(tmp))
        fake = edge_overhead(n_fake, lib)
        rest = real_backend(n, t_sim, dt, lib, rounds)
    return {"capi_overhead": fake, "capi_rtf": {**rest, "overhead_fake_backend": fake, **build}}


# ----------------------------------------------------------------------------------------------------------
# fmu


def _fmu_python_us(helpers, input_path: Path, n: int, repeats: int = 3) -> tuple[float, float]:
    from ..abi.embedding import load_backend
    fb = load_backend(str(helpers.FAKE_BACKEND))
    s = fb.Create(str(input_path))
    x, xd = list(s.r0), [0.0] * fb.NCoupledDOF(s)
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


def _fmu_host_args(fmu_path: Path, version: int, host: Path, n: int, workdir: Path) -> list:
    import fmpy
    d = Path(fmpy.extract(str(fmu_path), unzipdir=str(workdir / f"x{version}")))
    md = fmpy.read_model_description(str(d / "modelDescription.xml"))
    plat = "linux64" if version == 2 else "x86_64-linux"
    lib = d / "binaries" / plat / f"{md.coSimulation.modelIdentifier}.so"
    resources = (d / "resources").as_uri() if version == 2 else str(d / "resources") + "/"
    args = [host, version, lib, resources, md.guid, "-n", n, "-h", "0.01", "-b"]
    for v in md.modelVariables:
        if v.causality == "input" and v.name.split("_")[-1] in ("x", "y", "z", "roll", "pitch", "yaw"):
            args += ["-x", f"{v.valueReference}={float(v.start)!r}"]
        elif v.causality == "input":
            args += ["-v", v.valueReference]
        elif v.causality == "output":
            args += ["-o", v.valueReference]
    return args


def _fmu_c_us(args: list, env: dict, repeats: int = 3) -> tuple[float, list[float]]:
    """(best µs per step of ``repeats`` host runs, each run's process wall time [s])."""
    best, walls = float("inf"), []
    for _ in range(repeats):
        out, wall = _run(args, env=env, timeout=600)
        m = re.search(r"US_PER_STEP ([0-9.eE+-]+)", out)
        if m is None:
            raise RuntimeError(f"the FMU host printed no timing:\n{out}")
        best = min(best, float(m.group(1)))
        walls.append(wall)
    return best, walls


def fmu(n: int = 20_000) -> dict:
    """Measure the FMU's cost per step (µs, best of 3 runs each); returns ``{"fmu_overhead": {...}}``."""
    from ..abi.fmu_build import build_fmu
    helpers = _load("fmu_helpers", "tests/abi/fmu/fmu_helpers.py")
    with tempfile.TemporaryDirectory(prefix="pymoorfem-fmu-bench-") as tmp:
        tmp = Path(tmp)
        input_path = helpers.write_fake_input(tmp / "input")
        host = helpers.compile_c(_checkout("tests/abi/fmu/fmu_host.c"), tmp / "fmu_host", _checkout("capi/fmu/third_party"))
        py_step, py_all = _fmu_python_us(helpers, input_path, n)
        result = {"steps": n, "python_step_us": py_step, "python_step_and_tensions_us": py_all}
        for version in (2, 3):
            t0 = time.perf_counter()
            path = build_fmu(input_path, tmp / f"bench{version}.fmu", version)
            result[f"fmi{version}_build_s"] = time.perf_counter() - t0
            c, walls = _fmu_c_us(_fmu_host_args(path, version, host, n, tmp), helpers.fake_env())
            result[f"fmi{version}_c_host_us"] = c
            result[f"fmi{version}_overhead_us"] = c - py_all
            result[f"fmi{version}_overhead_vs_step_only_us"] = c - py_step
            result[f"fmi{version}_first_run"] = {"cold_s": walls[0], "warm_s": min(walls[1:]),
                                                 "note": "wall time of a whole host process (the FMU starts Python, "
                                                         "n + 1000 steps)"}
    result["target_us"] = TARGET_US
    result["meets_target"] = all(result[f"fmi{v}_overhead_us"] <= TARGET_US for v in (2, 3))
    result["accuracy"] = "not applicable: the fake backend (linear springs) measures the edge, not physics"
    result["machine"] = describe_machine()
    return {"fmu_overhead": result}


if __name__ == "__main__":  # the Python side of capi (b), run in a fresh process
    if len(sys.argv) == 5 and sys.argv[1] == "--python-step":
        sys.stdout.write(json.dumps(python_step_us(Path(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]))) + "\n")
    else:
        sys.exit("usage: python -m pymoorfem.studies.bench_abi --python-step INPUT N DT")
