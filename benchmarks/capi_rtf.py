"""The C ABI on pymoorfem's real physics: call overhead and real-time factor (``pymoorfem bench``).

``main() -> dict`` measures, with plain C hosts (``capi/examples``) built against our
``libmoordyn.so.2`` and, when the ``moordyn`` wheel is installed, against MoorDyn's own library:

(a) ``overhead``: the cost a ``MoorDyn_Step`` call adds over the equivalent Python call
    ``pymoorfem.moordyn.Step`` on the *real* backend, with a tiny system (the paper's catenary line
    with 2 segments, held still, so one Newton iteration per step and the edge is visible):
    ``md_bench`` (C, clock_gettime around N calls) against a Python loop over the same calls.  The
    fake-backend measurement of ``benchmarks/capi_overhead.py`` (the edge alone) is reported beside
    it when ``with_fake=True``.  Target: <= 20 us.
(b) ``rtf``: the real-time factor (simulated time / wall time of the stepping loop) of the OC4
    three-line system (``r-test-cases/OC4Semi_WSt_WavesWN``, 3 coupled fairleads, 20 segments each)
    driven through the C ABI by ``md_host`` with a harmonic platform surge of the three fairleads
    (2 m, 12.5 s, ramped over one period) at dt = 0.0125 s for ``t_sim`` s, ours beside libmoordyn's
    (its file has dtM = 0.001 s: 12.5 RK2 sub-steps per coupling step).

    python benchmarks/capi_rtf.py            # prints the dict
"""
from __future__ import annotations

import glob
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
EXAMPLES = REPO / "capi" / "examples"
CATENARY = REPO / "r-test-cases" / "paper_catenary" / "catenary.dat"
OC4 = REPO / "r-test-cases" / "OC4Semi_WSt_WavesWN" / "NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat"
TARGET_US = 20.0
#: md_host surge: AMP [m], PERIOD [s], RAMP [periods]
SURGE = (2.0, 12.5, 1.0)


def real_library() -> Path | None:
    """MoorDyn's libmoordyn shipped in the ``moordyn`` wheel, or None."""
    spec = importlib.util.find_spec("moordyn")
    if spec is None or spec.origin is None:
        return None
    found = sorted(glob.glob(str(Path(spec.origin).resolve().parent.parent / "moordyn.libs" / "libmoordyn*.so*")))
    return Path(found[0]) if found else None


def _env() -> dict:
    """A host's environment: no Python variables (the library finds its interpreter itself)."""
    return {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "PYMOORFEM_"))}


def _compile(name: str, out: Path, include: Path, lib: Path) -> Path:
    link = ([f"-L{lib.parent}", "-lmoordyn"] if lib.name.startswith("libmoordyn.so") else [str(lib)])
    cmd = [*os.environ.get("CC", "cc").split(), "-std=c99", "-O2", f"-I{include}", str(EXAMPLES / f"{name}.c"),
           "-o", str(out), *link, f"-Wl,-rpath,{lib.parent}", "-lm", "-lpthread"]
    subprocess.run(cmd, check=True, capture_output=True)
    return out


def tiny_input(path: Path, n_segments: int = 2) -> Path:
    """The paper's catenary file with ``n_segments`` segments (output off)."""
    text = CATENARY.read_text()
    text, k = re.subn(r"^(1 chain 1 2 835\.35) 100 -", rf"\1 {n_segments} -", text, flags=re.M)
    assert k == 1
    path.write_text(text)
    return path


def _python_step_us_here(inp: Path, n: int, dt: float) -> float:
    """pymoorfem.moordyn.Step (fresh lists, as the C layer passes) on the system md_bench drives."""
    import pymoorfem.moordyn as md
    s = md.Create(str(inp))
    x = []
    for i in range(1, md.GetNumberPoints(s) + 1):
        p = md.GetPoint(s, i)
        if md.GetPointType(p) == -1:
            x += list(md.GetPointPos(p))
    xd = [0.0] * len(x)
    md.Init(s, x, xd)
    step = md.Step
    for _ in range(1000):
        step(s, list(x), list(xd), 0.0, dt)
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(n):
            step(s, list(x), list(xd), 0.0, dt)
        best = min(best, time.perf_counter() - t0)
    md.Close(s)
    return 1e6 * best / n


def _python_step_us(inp: Path, n: int, dt: float) -> float:
    """:func:`_python_step_us_here` in a fresh process, like the C host (same start-up, same caches)."""
    out = subprocess.run([sys.executable, str(Path(__file__).resolve()), "--python-step", str(inp), str(n),
                          str(dt)], cwd=inp.parent, capture_output=True, text=True, check=True).stdout
    return float(re.search(r"PYSTEP (\S+)", out).group(1))


def _c_step_us(exe: Path, inp: Path, n: int, dt: float) -> float:
    out = subprocess.run([str(exe), str(inp), str(n), str(dt)], env=_env(), cwd=inp.parent,
                         capture_output=True, text=True, check=True).stdout
    return float(re.search(r"BENCH \d+ \d+ \S+ (\S+)", out).group(1))


def step_overhead(exe: Path, inp: Path, n: int, dt: float, rounds: int = 3) -> tuple[float, float]:
    """(best C us per MoorDyn_Step, best Python us per Step), the two interleaved ``rounds`` times
    (each md_bench run does its own 1000 warm-up calls, best of 3 loops on the Python side)."""
    c = py = float("inf")
    for _ in range(rounds):
        c = min(c, _c_step_us(exe, inp, n, dt))
        py = min(py, _python_step_us(inp, n, dt))
    return c, py


def _host_rtf(exe: Path, inp: Path, t_sim: float, dt: float, workdir: Path) -> dict:
    workdir.mkdir(parents=True, exist_ok=True)
    local = workdir / inp.name
    shutil.copy(inp, local)
    nsteps = round(t_sim / dt)
    amp, period, ramp = SURGE
    out = subprocess.run([str(exe), str(local), str(t_sim), str(dt), str(amp), str(period), str(nsteps),
                          str(ramp)], env=_env(), cwd=workdir, capture_output=True, text=True,
                         check=True, timeout=3600).stdout
    wall = float(re.search(r"\bWALL (\S+)", out).group(1))
    row = [float(v) for v in re.findall(r"\bROW ([^\n]*)", out)[-1].split()]
    return {"wall_s": round(wall, 4), "rtf": round(t_sim / wall, 3), "steps": nsteps,
            "ms_per_step": round(1e3 * wall / nsteps, 4), "final_fairten_N": row[1:]}


def main(n: int = 5000, t_sim: float = 60.0, dt: float = 0.0125, lib: str | os.PathLike | None = None,
         with_fake: bool = True, rounds: int = 3) -> dict:
    """Measure (a) the Step-call overhead on the real backend and (b) the OC4 real-time factors.

    ``lib``: an already built ``libmoordyn.so.2`` (with its headers in ``../include``); by default
    the library is built into a temporary directory.
    """
    from pymoorfem.studies.machine import describe
    with tempfile.TemporaryDirectory(prefix="capi-rtf-") as tmp:
        tmp = Path(tmp)
        if lib is None:
            from pymoorfem.abi.capi_build import build_capi
            lib = build_capi(tmp / "capi")
        lib = Path(lib)
        include = lib.parent.parent / "include"
        bench = _compile("md_bench", tmp / "md_bench", include, lib)
        host = _compile("md_host", tmp / "md_host", include, lib)
        tiny = tiny_input(tmp / "tiny.dat")
        c_us, py_us = step_overhead(bench, tiny, n, 0.075, rounds)
        ours = _host_rtf(host, OC4, t_sim, dt, tmp / "ours")
        real = real_library()
        md = None
        if real is not None:
            md = _host_rtf(_compile("md_host", tmp / "md_host_real", include, real), OC4, t_sim, dt, tmp / "real")
        fake = None
        if with_fake:
            sys.path.insert(0, str(Path(__file__).resolve().parent))
            try:
                from capi_overhead import main as fake_main
            finally:
                sys.path.pop(0)
            fake = fake_main(n=50_000, lib=lib)
    out = {
        "overhead": {"backend": "pymoorfem.moordyn", "system": "paper catenary line, 2 segments, held still",
                     "c_step_us": round(c_us, 3), "python_step_us": round(py_us, 3),
                     "overhead_us": round(c_us - py_us, 3), "target_us": TARGET_US, "n": n},
        "rtf": {"case": f"OC4 three lines, harmonic surge {SURGE[0]} m / {SURGE[1]} s of the three fairleads, "
                        f"dt = {dt} s, {t_sim} s simulated, C host md_host",
                "pymoorfem": ours, "moordyn": md,
                "ratio_wall": round(ours["wall_s"] / md["wall_s"], 3) if md else None},
        "machine": describe(),
    }
    if with_fake:
        out["overhead_fake_backend"] = fake
    return out


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--python-step":
        print(f"PYSTEP {_python_step_us_here(Path(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])):.4f}")
    else:
        import json
        print(json.dumps(main(), indent=2))
