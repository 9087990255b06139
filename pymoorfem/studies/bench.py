"""Speed of pymoorfem against the real MoorDyn, side by side in one run (``pymoorfem bench``).

``catenary``: the paper's catenary case (Table 3 line, f_p = 1/7.5 Hz, a_p = 0.5 m surge ramped over
5 cycles, Δt = 1/(100 f_p), 20 cycles, 100 quadratic elements, in 3-D) against MoorDyn (the
``moordyn`` package) on the same case at its largest stable internal step, 3e-3 s with its default
RK2 (5e-3 s diverges; it needs its segment damping BA = −1 to be stable at all at that step). Both
are timed from their static state to the end of the run, MoorDyn through its Python module.

``scaling``: the cost per time step of the same case over N = 25…1600 elements and p = 1…3.

``oc4``: the OC4 semi's three lines, the static solve (Create + Init) and a coupled run at a host's
step, pymoorfem and MoorDyn (its file settings, dtM = 1e-3 s) taking turns step by step with each Step
timed on its own (the ratio then holds on a busy machine; both pay for the other evicting their caches,
as a host's own work between calls would).
"""
from __future__ import annotations

import logging
import os
import tempfile
import time

import numpy as np

from .cases import CATENARY, catenary_surge, paper_catenary, paper_catenary_moordyn_input
from .machine import describe

log = logging.getLogger(__name__)

F_P = 1.0 / 7.5
A_P = 0.5
CYCLES = 20
RAMP = 5


def _motion(t):
    return catenary_surge(A_P, F_P, RAMP).kinematics(t)


def run_pymoorfem(order=2, n_elements=100, cycles=CYCLES, steps_per_cycle=100) -> dict:
    """Static solve, then the dynamic run; wall time of the dynamic part only."""
    line = paper_catenary(order, n_elements, fairlead=catenary_surge(A_P, F_P, RAMP))
    t0 = time.perf_counter()
    line.solve_static()
    static_s = time.perf_counter() - t0
    dt = 1.0 / (steps_per_cycle * F_P)
    n = int(cycles * steps_per_cycle)
    line.step(dt)  # first step outside the clock (JIT specialisations are compiled on first use)
    line.solve_static()
    t0 = time.perf_counter()
    res = line.run(n * dt, dt)
    wall = time.perf_counter() - t0
    steady = res.time >= (cycles - 5) / F_P
    return {"wall_s": wall, "ms_per_step": 1e3 * wall / n, "newton_per_step": float(res.newton_iterations.mean()),
            "steps": n, "static_s": static_s, "fairlead_range_N": [float(res.tension_b[steady].min()),
                                                                   float(res.tension_b[steady].max())],
            "n_dof": line.cable.n_dof}


def run_moordyn(dtm=3.0e-3, n_segments=100, cycles=CYCLES, steps_per_cycle=100) -> dict | None:
    """The same case through the real MoorDyn; None when the ``moordyn`` package is missing."""
    try:
        import moordyn
    except ImportError:
        return None
    dt = 1.0 / (steps_per_cycle * F_P)
    n = int(cycles * steps_per_cycle)
    from .compare import stdout_to_stderr
    with tempfile.TemporaryDirectory() as tmp, stdout_to_stderr():
        path = os.path.join(tmp, "catenary.txt")
        with open(path, "w") as f:
            f.write(paper_catenary_moordyn_input(n_segments, ba=-1.0, dtm=dtm, extra_options="1 disableOutput\n"))
        system = moordyn.Create(path)
        x0 = list(CATENARY["fairlead"])
        moordyn.Init(system, x0, [0.0, 0.0, 0.0])
        ten = np.empty(n)
        t = 0.0
        t0 = time.perf_counter()
        for k in range(n):
            p, v, _ = _motion(t)
            f = moordyn.Step(system, list(p), list(v), t, dt)
            t += dt
            ten[k] = np.linalg.norm(f)
        wall = time.perf_counter() - t0
        moordyn.Close(system)
    steady = np.arange(1, n + 1) * dt >= (cycles - 5) / F_P
    return {"wall_s": wall, "ms_per_step": 1e3 * wall / n, "dtM": dtm,
            "fairlead_range_N": [float(ten[steady].min()), float(ten[steady].max())]}


def catenary(cycles: int = CYCLES) -> dict:
    """The benchmark of the issue: pymoorfem and MoorDyn on the paper's catenary case, in one run."""
    ours = run_pymoorfem(cycles=cycles)
    md = run_moordyn(cycles=cycles)
    out = {"case": "paper catenary (Table 3), f_p = 1/7.5 Hz, a_p = 0.5 m, dt = 1/(100 f_p)",
           "ms_per_step": ours["ms_per_step"], "newton_per_step": ours["newton_per_step"],
           "wall_s": ours["wall_s"], "steps": ours["steps"], "static_s": ours["static_s"],
           "fairlead_range_N": ours["fairlead_range_N"], "machine": describe()}
    if md is not None:
        out.update({"moordyn_wall_s": md["wall_s"], "moordyn_ms_per_step": md["ms_per_step"],
                    "moordyn_dtM": md["dtM"], "moordyn_fairlead_range_N": md["fairlead_range_N"],
                    "ratio": ours["wall_s"] / md["wall_s"]})
    else:
        out.update({"moordyn_wall_s": None, "ratio": None})
    return out


def scaling(n_elements=(25, 50, 100, 200, 400, 800, 1600), orders=(1, 2, 3), cycles: int = 2) -> list[dict]:
    """ms per step of the catenary case over meshes and element orders (the first cycles of the ramp)."""
    rows = []
    for p in orders:
        for n in n_elements:
            r = run_pymoorfem(p, n, cycles=cycles)
            rows.append({"order": p, "n_elements": n, "n_dof": r["n_dof"], "ms_per_step": r["ms_per_step"],
                         "newton_per_step": r["newton_per_step"],
                         "us_per_step_per_element": 1e3 * r["ms_per_step"] / n})
            log.info("p=%d N=%d: %.3f ms/step", p, n, r["ms_per_step"])
    return rows


def _repo_case(relative: str):
    from pathlib import Path
    path = Path(__file__).resolve().parents[2] / "r-test-cases" / relative
    if not path.exists():
        raise FileNotFoundError(f"{path}: the benchmark needs the repository's r-test-cases folder "
                                "(install pymoorfem from a checkout, e.g. pip install -e .)")
    return path


OC4 = "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat"


def _static_times(modules, path, motion, repeats: int = 3) -> list[float]:
    """Best of a few Create + Init (the static solve) [s] per module, the modules taking turns."""
    best = [np.inf] * len(modules)
    x, xd = motion(0.0)
    for _ in range(repeats + 1):
        for k, module in enumerate(modules):
            t0 = time.perf_counter()
            s = module.Create(str(path))
            module.Init(s, list(x), list(xd))
            best[k] = min(best[k], time.perf_counter() - t0)
            module.Close(s)
    return best


def _interleaved_run(modules, path, motion, t_end: float, dt: float, progress=None):
    """Create/Init every module, then step them side by side, each Step timed on its own, so that
    a busy machine slows both alike. Returns per module (Step seconds, fairlead force norms, handle)."""
    n_steps = int(round(t_end / dt))
    handles = []
    x, xd = motion(0.0)
    for module in modules:
        h = module.Create(str(path))
        module.Init(h, list(x), list(xd))
        handles.append(h)
    wall = [0.0] * len(modules)
    forces = [np.zeros((n_steps, len(x))) for _ in modules]
    clock = time.perf_counter
    t = 0.0
    for k in range(n_steps):
        x, xd = motion(t)
        xl, xdl = list(x), list(xd)
        for m, (module, h) in enumerate(zip(modules, handles)):
            t0 = clock()
            f = module.Step(h, xl, xdl, t, dt)
            wall[m] += clock() - t0
            forces[m][k] = f
        t += dt
        if progress is not None:
            progress(k + 1)
    return wall, forces, handles


def oc4(t_end: float = 600.0, dt: float = 0.0125, amplitude: float = 2.0, period: float = 10.0,
        progress=None) -> dict:
    """The OC4 three-line system: static solve, then ``t_end`` s of harmonic platform surge coupled at
    ``dt`` (a typical OpenFAST step), pymoorfem against MoorDyn with the file's settings (dtM = 1e-3 s).

    The two take turns step by step and only their Step calls are timed, so that the ratio holds on a
    shared machine. Reported: seconds of Step, ms per coupling step, real-time factors, the ratio,
    Newton corrections and Jacobian factorisations per step, and the largest difference of the coupled
    forces between the two over the run (relative to the largest force).
    """
    import shutil
    from .compare import stdout_to_stderr
    from .driver import PrescribedMotion
    from ..io.motion import parse_harmonic
    from ..io.moordyn_input import read
    from .. import moordyn as pm
    src = _repo_case(OC4)
    model = read(src)
    # the three fairleads move together, as on a platform surging
    harmonics = [parse_harmonic(f"point{p}_x:{amplitude}:{period}", ramp_cycles=2) for p in (4, 5, 6)]
    motion = PrescribedMotion(model, harmonics)
    n_steps = int(round(t_end / dt))
    out = {"case": f"OC4 semi, 3 lines, {t_end} s of {amplitude} m surge at {period} s, dt = {dt} s",
           "machine": describe(), "steps": n_steps}
    try:
        import moordyn as md
    except ImportError:
        md = None
    modules = [pm] if md is None else [pm, md]
    with tempfile.TemporaryDirectory() as tmp:
        path = shutil.copy(src, tmp)
        text = open(path).read().replace("------------------------ OUTPUTS", "1 disableOutput\n"
                                                                              "------------------------ OUTPUTS")
        open(path, "w").write(text)
        with stdout_to_stderr():
            static = _static_times(modules, path, motion)
            wall, forces, handles = _interleaved_run(modules, path, motion, t_end, dt, progress)
    system = pm.GetSystem(handles[0])
    counts = system.problem.counts
    out.update({"static_s": static[0], "wall_s": wall[0], "ms_per_step": 1e3 * wall[0] / n_steps,
                "real_time_factor": t_end / wall[0]})
    if counts is not None:
        out.update({"residuals_per_step": float(counts[1]) / n_steps,
                    "factorisations_per_step": float(counts[0]) / n_steps})
    for module, h in zip(modules, handles):
        module.Close(h)
    if md is None:
        return out
    scale = float(np.max(np.abs(forces[1])))
    out.update({"moordyn_static_s": static[1], "moordyn_wall_s": wall[1],
                "moordyn_ms_per_step": 1e3 * wall[1] / n_steps, "moordyn_real_time_factor": t_end / wall[1],
                "static_ratio": static[0] / static[1], "ratio": wall[0] / wall[1],
                "max_force_difference": float(np.max(np.abs(forces[0] - forces[1]))) / scale})
    return out
