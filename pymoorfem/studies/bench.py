"""Speed beside accuracy, pymoorfem against the real MoorDyn in one run (``pymoorfem bench CASE``).

Every case runs its work once untimed before it times it, and reports that first run (``first_run``:
its wall time and the same work warm; the hot kernels are C, built when pymoorfem is installed, so the
first run pays only for loading them, for numpy's and scipy's first calls and for whatever numba
compiles: the list of the functions it compiled and how long that took, empty on the path of a coupled
run), so the timed figures never include a compiler. Each case reports the accuracy of what it timed
beside the speed (``accuracy``), and the in-process cases list what numba compiled while they timed
(``compiled_while_timed``: empty, or the warm-up missed a function).

Cases (:data:`CASES`, also listed by ``pymoorfem bench --help``):

``catenary``: the paper's catenary case (Table 3 line, f_p = 1/7.5 Hz, a_p = 0.5 m surge ramped over
5 cycles, Δt = 1/(100 f_p), 20 cycles, 100 quadratic elements, in 3-D) against MoorDyn (the
``moordyn`` package) on the same case at its largest stable internal step, 3e-3 s with its default
RK2 (5e-3 s diverges; it needs its segment damping BA = −1 to be stable at all at that step). Both
are timed from their static state to the end of the run, MoorDyn through its Python module. Accuracy:
the fairlead-force range over the last 5 cycles against MoorDyn's, the difference in % of MoorDyn's
range, and the paper's P_d over the same cycles.

``scaling``: the cost per time step of the same case over N = 25…1600 elements and p = 1…3 (the
first 2 cycles). Accuracy: each mesh's fairlead-force range against the finest mesh's.

``oc4``: the OC4 semi's three lines, the static solve (Create + Init) and a coupled run at a host's
step, pymoorfem (one implicit step per coupling step) and MoorDyn (its file settings, dtM = 1e-3 s)
taking turns step by step with each Step
timed on its own (the ratio then holds on a busy machine; both pay for the other evicting their caches,
as a host's own work between calls would). Accuracy: the largest difference of the coupled forces and
each fairlead's force range against MoorDyn's. Equal accuracy (issue 16, item 6;
:mod:`.bench_equal`): before the timed run, MoorDyn at the file's settings and pymoorfem's candidate
settings (``pmf_`` option rows on the same file) are measured against each code's converged reference
on the same motion over the first 40 s (error of |f| over 20–40 s in % of its range); the cheapest
candidate within MoorDyn's error then takes its turns in the timed run beside the other two. JSON keys
added: ``ratio_equal_accuracy`` (the Step seconds of the cheaper, in the timed run, of that candidate
and the default, if the default is within MoorDyn's error too, over MoorDyn's; ``ratio`` stays the
default's) and ``equal_accuracy``: ``moordyn_file`` and ``pymoorfem_default`` (``setting``, ``options``,
``error_pct``, ``wall_s``, ``cpu_s`` of the 40 s accuracy run), ``candidates`` (the same for each),
``equal_accuracy`` (the chosen candidate, or None when none is as accurate), ``timed`` (its ``wall_s``
and ``ms_per_step`` in the timed run), ``cheapest_timed`` (``setting``, ``seconds``), ``ratio``,
``window_s``, ``references``, ``case``.

``capi`` and ``fmu``: the cost the C ABI and the FMU add per step (:mod:`pymoorfem.studies.bench_abi`).
"""
from __future__ import annotations

import logging
import os
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np

from .. import moordyn as pm
from ..physics.ends import Ramp
from . import bench_equal
from ..io.moordyn_input import read
from ..io.motion import parse_harmonic
from .bench_abi import capi, fmu
from .bench_measure import CompileRecord, FirstRun, describe_machine, range_difference, value_range
from .cases import CATENARY, catenary_surge, paper_catenary, paper_catenary_moordyn_input
from .compare import difference_measure, stdout_to_stderr
from .driver import PrescribedMotion
from .work_precision import work_precision

__all__ = ["CASES", "catenary", "scaling", "oc4", "capi", "fmu", "work_precision", "run_pymoorfem", "run_moordyn"]

log = logging.getLogger(__name__)

F_P = 1.0 / 7.5
A_P = 0.5
CYCLES = 20
RAMP = 5
#: Steps of the untimed first run of the catenary case (every kernel of a run is called in them).
WARMUP_STEPS = 20


def run_pymoorfem(order=2, n_elements=100, cycles=CYCLES, steps_per_cycle=100) -> dict:
    """The catenary case in pymoorfem: a first run (static solve and :data:`WARMUP_STEPS` steps), the
    same again warm, then the static solve and the timed dynamic run from it.

    Returns wall time, ms per step, Newton iterations per step, the warm static solve [s], the fairlead
    force range over the last 5 cycles and its series, and the :class:`FirstRun`.
    """
    line = paper_catenary(order, n_elements, fairlead=catenary_surge(A_P, F_P, RAMP))
    dt = 1.0 / (steps_per_cycle * F_P)
    n = int(cycles * steps_per_cycle)
    first = FirstRun()
    with CompileRecord() as compiled:
        t0 = time.perf_counter()
        line.solve_static()
        line.run(WARMUP_STEPS * dt, dt)
        first.cold_s = time.perf_counter() - t0
    first.compiled = compiled.summary()
    t0 = time.perf_counter()
    line.solve_static()
    static_s = time.perf_counter() - t0
    line.run(WARMUP_STEPS * dt, dt)
    first.warm_s = time.perf_counter() - t0
    line.solve_static()
    with CompileRecord() as late:
        t0 = time.perf_counter()
        res = line.run(n * dt, dt)
        wall = time.perf_counter() - t0
    steady = res.time >= (cycles - 5) / F_P
    return {"wall_s": wall, "ms_per_step": 1e3 * wall / n, "newton_per_step": float(res.newton_iterations.mean()),
            "steps": n, "static_s": static_s, "fairlead_range_N": value_range(res.tension_b[steady]),
            "n_dof": line.cable.n_dof, "fairlead_N": res.tension_b[1:], "first_run": first,
            "compiled_while_timed": sorted(set(late.compiled))}


def run_moordyn(dtm=3.0e-3, n_segments=100, cycles=CYCLES, steps_per_cycle=100) -> dict | None:
    """The same case through the real MoorDyn; None when the ``moordyn`` package is missing."""
    try:
        import moordyn
    except ImportError:
        return None
    dt = 1.0 / (steps_per_cycle * F_P)
    n = int(cycles * steps_per_cycle)
    with tempfile.TemporaryDirectory() as tmp, stdout_to_stderr():
        path = os.path.join(tmp, "catenary.txt")
        with open(path, "w") as f:
            f.write(paper_catenary_moordyn_input(n_segments, ba=-1.0, dtm=dtm, extra_options="1 disableOutput\n"))
        system = moordyn.Create(path)
        moordyn.Init(system, list(CATENARY["fairlead"]), [0.0, 0.0, 0.0])
        surge = catenary_surge(A_P, F_P, RAMP)
        ten = np.empty(n)
        t = 0.0
        t0 = time.perf_counter()
        for k in range(n):
            p, v, _ = surge.kinematics(t)
            f = moordyn.Step(system, list(p), list(v), t, dt)
            t += dt
            ten[k] = np.linalg.norm(f)
        wall = time.perf_counter() - t0
        moordyn.Close(system)
    steady = np.arange(1, n + 1) * dt >= (cycles - 5) / F_P
    return {"wall_s": wall, "ms_per_step": 1e3 * wall / n, "dtM": dtm,
            "fairlead_range_N": value_range(ten[steady]), "fairlead_N": ten, "steady": steady}


def catenary(cycles: int = CYCLES) -> dict:
    """The benchmark of the issue: pymoorfem and MoorDyn on the paper's catenary case, in one run."""
    ours = run_pymoorfem(cycles=cycles)
    md = run_moordyn(cycles=cycles)
    out = {"case": "paper catenary (Table 3), f_p = 1/7.5 Hz, a_p = 0.5 m, dt = 1/(100 f_p)",
           "ms_per_step": ours["ms_per_step"], "newton_per_step": ours["newton_per_step"],
           "wall_s": ours["wall_s"], "steps": ours["steps"], "static_s": ours["static_s"],
           "fairlead_range_N": ours["fairlead_range_N"], "machine": describe_machine(),
           "first_run": ours["first_run"].report(steps=WARMUP_STEPS),
           "compiled_while_timed": ours["compiled_while_timed"]}
    if md is None:
        out.update({"moordyn_wall_s": None, "ratio": None, "accuracy": None})
        return out
    out.update({"moordyn_wall_s": md["wall_s"], "moordyn_ms_per_step": md["ms_per_step"],
                "moordyn_dtM": md["dtM"], "moordyn_fairlead_range_N": md["fairlead_range_N"],
                "ratio": ours["wall_s"] / md["wall_s"]})
    steady = md["steady"]
    out["accuracy"] = {
        "reference": "MoorDyn, the fairlead force over the last 5 cycles",
        "fairlead_range_difference_pct_of_range": range_difference(ours["fairlead_range_N"], md["fairlead_range_N"]),
        "fairlead_Pd": difference_measure(ours["fairlead_N"][steady], md["fairlead_N"][steady])}
    return out


def scaling(n_elements=(25, 50, 100, 200, 400, 800, 1600), orders=(1, 2, 3), cycles: int = 2) -> list[dict]:
    """ms per step of the catenary case over meshes and element orders (the first cycles of the ramp),
    each mesh's fairlead-force range against the finest mesh's (highest order, most elements)."""
    rows = []
    for p in orders:
        for n in n_elements:
            r = run_pymoorfem(p, n, cycles=cycles)
            rows.append({"order": p, "n_elements": n, "n_dof": r["n_dof"], "ms_per_step": r["ms_per_step"],
                         "newton_per_step": r["newton_per_step"],
                         "us_per_step_per_element": 1e3 * r["ms_per_step"] / n,
                         "fairlead_range_N": r["fairlead_range_N"],
                         "first_run": r["first_run"].report(steps=WARMUP_STEPS)})
            log.info("p=%d N=%d: %.3f ms/step", p, n, r["ms_per_step"])
    finest = max(rows, key=lambda row: (row["order"], row["n_elements"]))
    for row in rows:
        row["range_difference_pct_vs_finest"] = range_difference(row["fairlead_range_N"], finest["fairlead_range_N"])
    return rows


def _repo_case(relative: str) -> Path:
    path = Path(__file__).resolve().parents[2] / "r-test-cases" / relative
    if not path.exists():
        raise FileNotFoundError(f"{path}: the benchmark needs the repository's r-test-cases folder "
                                "(install pymoorfem from a checkout, e.g. pip install -e .)")
    return path


OC4 = "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat"
#: Coupling steps of the OC4 case's untimed first run.
OC4_WARMUP_STEPS = 40


def _static_times(modules, path, motion, repeats: int = 3) -> tuple[list[float], list[float]]:
    """(first, best of the ``repeats`` after it) Create + Init (the static solve) [s] per module, the
    modules taking turns."""
    first = [0.0] * len(modules)
    best = [np.inf] * len(modules)
    x, xd = motion(0.0)
    for r in range(repeats + 1):
        for k, module in enumerate(modules):
            t0 = time.perf_counter()
            s = module.Create(str(path))
            module.Init(s, list(x), list(xd))
            elapsed = time.perf_counter() - t0
            if r == 0:
                first[k] = elapsed
            else:
                best[k] = min(best[k], elapsed)
            module.Close(s)
    return first, best


def _interleaved_run(runs, motion, t_end: float, dt: float, progress=None):
    """Create/Init every (module, input path) of ``runs``, then step them side by side, each Step timed
    on its own, so that a busy machine slows all alike. Returns per run (Step seconds, coupled forces,
    handle)."""
    n_steps = int(round(t_end / dt))
    handles = []
    x, xd = motion(0.0)
    for module, path in runs:
        h = module.Create(str(path))
        module.Init(h, list(x), list(xd))
        handles.append(h)
    wall = [0.0] * len(runs)
    forces = [np.zeros((n_steps, len(x))) for _ in runs]
    clock = time.perf_counter
    t = 0.0
    for k in range(n_steps):
        x, xd = motion(t)
        xl, xdl = list(x), list(xd)
        for m, ((module, _), h) in enumerate(zip(runs, handles)):
            t0 = clock()
            f = module.Step(h, xl, xdl, t, dt)
            wall[m] += clock() - t0
            forces[m][k] = f
        t += dt
        if progress is not None:
            progress(k + 1)
    return wall, forces, handles


def _oc4_input(tmp: str, options: str = "") -> str:
    """The OC4 input copied into ``tmp`` with MoorDyn's output files switched off, and pymoorfem taking one
    implicit step per coupling step (``0 pmf_dt``; MoorDyn keeps the file's dtM and ignores the option),
    and the option rows ``options`` (pymoorfem's settings, ``pmf_``) added."""
    os.makedirs(tmp, exist_ok=True)
    path = shutil.copy(_repo_case(OC4), tmp)
    text = Path(path).read_text().replace("------------------------ OUTPUTS",
                                          f"1 disableOutput\n0 pmf_dt\n{options}------------------------ OUTPUTS")
    Path(path).write_text(text)
    return path


def _fairlead_ranges(forces: np.ndarray) -> list[list[float]]:
    """[min, max] of |f| of each 3-DOF coupled point over the run."""
    return [value_range(np.linalg.norm(forces[:, i:i + 3], axis=1)) for i in range(0, forces.shape[1], 3)]


def _oc4_accuracy(forces) -> dict:
    ours, ref = _fairlead_ranges(forces[0]), _fairlead_ranges(forces[1])
    return {"reference": "MoorDyn, the coupled fairlead forces over the whole run",
            "max_force_difference_of_largest": float(np.max(np.abs(forces[0] - forces[1])))
            / float(np.max(np.abs(forces[1]))),
            "fairlead_range_N": ours, "moordyn_fairlead_range_N": ref,
            "fairlead_range_difference_pct_of_range": [range_difference(a, b) for a, b in zip(ours, ref)]}


def oc4(t_end: float = 600.0, dt: float = 0.0125, amplitude: float = 2.0, period: float = 10.0,
        progress=None, equal_accuracy: bool = True) -> dict:
    """The OC4 three-line system: static solve, then ``t_end`` s of harmonic platform surge coupled at
    ``dt`` (a typical OpenFAST step), pymoorfem in one implicit step per coupling step against MoorDyn with
    the file's settings (dtM = 1e-3 s), and (``equal_accuracy``) pymoorfem at the cheapest of its
    settings as accurate as MoorDyn at the file's settings.

    The first Create + Init and :data:`OC4_WARMUP_STEPS` coupling steps are an untimed first run; the
    static solve reported is the best of three after it. The runs take turns step by step and only their
    Step calls are timed, so that the ratios hold on a shared machine. Reported: seconds of Step, ms per
    coupling step, real-time factors, the ratio, Newton corrections and Jacobian factorisations per
    step, and the accuracy (the largest difference of the coupled forces between the two over the run,
    relative to the largest force, and each fairlead's force range against MoorDyn's).

    With ``equal_accuracy`` (and MoorDyn installed), before the timed run: each code's error against its
    converged reference on the same motion over the first min(40 s, ``t_end``)
    (:func:`.bench_equal.equal_accuracy`; MoorDyn at the file's settings, pymoorfem's candidate
    settings), the cheapest candidate within MoorDyn's error then stepped in the same turns as the
    other two. Keys added: ``ratio_equal_accuracy`` (its Step seconds over MoorDyn's, beside the
    default's ``ratio``) and ``equal_accuracy`` (:func:`_equal_accuracy_report`).
    """
    model = read(_repo_case(OC4))
    # the three fairleads move together, as on a platform surging
    harmonics = [parse_harmonic(f"point{p}_x:{amplitude}:{period}", ramp_cycles=2) for p in (4, 5, 6)]
    motion = PrescribedMotion(model, harmonics)
    n_steps = int(round(t_end / dt))
    out = {"case": f"OC4 semi, 3 lines, {t_end} s of {amplitude} m surge at {period} s, dt = {dt} s",
           "machine": describe_machine(), "steps": n_steps}
    try:
        import moordyn as md
    except ImportError:
        md = None
    accuracy = None
    if md is not None and equal_accuracy:
        # the surge of PrescribedMotion: cosine ramp over 2 periods, exact velocities
        accuracy = bench_equal.equal_accuracy(bench_equal.accuracy_case(amplitude, period, 2, Ramp.COSINE, dt,
                                                                        *bench_equal.window(t_end)))
    chosen = accuracy and accuracy["equal_accuracy"]
    with tempfile.TemporaryDirectory() as tmp, stdout_to_stderr():
        path = _oc4_input(tmp)
        runs = [(pm, path)] if md is None else [(pm, path), (md, path)]
        if chosen and chosen["options"]:
            runs.append((pm, _oc4_input(os.path.join(tmp, "equal"), chosen["options"])))
        with CompileRecord() as compiled:
            t0 = time.perf_counter()
            first_static, _ = _static_times([pm], path, motion, repeats=0)
            first_steps, _, warm_handles = _interleaved_run(runs[:1], motion, OC4_WARMUP_STEPS * dt, dt)
            cold = time.perf_counter() - t0
            pm.Close(warm_handles[0])
            for run in runs[2:]:   # the equal-accuracy setting's own first run
                pm.Close(_interleaved_run([run], motion, OC4_WARMUP_STEPS * dt, dt)[2][0])
        with CompileRecord() as late:
            _, static = _static_times([m for m, _ in runs[:2]], path, motion)
            wall, forces, handles = _interleaved_run(runs, motion, t_end, dt, progress)
    out["first_run"] = FirstRun(cold, static[0] + wall[0] * OC4_WARMUP_STEPS / n_steps, compiled.summary()).report(
        static_s=first_static[0], steps=OC4_WARMUP_STEPS, steps_s=first_steps[0])
    out["compiled_while_timed"] = sorted(set(late.compiled))
    counts = pm.GetSystem(handles[0]).problem.counts
    out.update({"static_s": static[0], "wall_s": wall[0], "ms_per_step": 1e3 * wall[0] / n_steps,
                "real_time_factor": t_end / wall[0]})
    if counts is not None:
        out.update({"residuals_per_step": float(counts[1]) / n_steps,
                    "factorisations_per_step": float(counts[0]) / n_steps})
    for (module, _), h in zip(runs, handles):
        module.Close(h)
    if md is None:
        return out
    diff = _oc4_accuracy(forces)
    out.update({"moordyn_static_s": static[1], "moordyn_wall_s": wall[1],
                "moordyn_ms_per_step": 1e3 * wall[1] / n_steps, "moordyn_real_time_factor": t_end / wall[1],
                "static_ratio": static[0] / static[1], "ratio": wall[0] / wall[1],
                "max_force_difference": diff["max_force_difference_of_largest"], "accuracy": diff})
    if accuracy is not None:
        out["equal_accuracy"] = _equal_accuracy_report(accuracy, wall[2] if len(runs) > 2 else None, wall, n_steps)
        out["ratio_equal_accuracy"] = out["equal_accuracy"]["ratio"]
    return out


def _equal_accuracy_report(accuracy: dict, chosen_wall: float | None, wall: list, n_steps: int) -> dict:
    """``accuracy`` (:func:`.bench_equal.equal_accuracy`) with the timed runs: ``"timed"`` (the chosen
    candidate's ``wall_s`` and ``ms_per_step`` of its Step calls; the default's when it is the default),
    ``"cheapest_timed"`` (:func:`.bench_equal.cheapest_timed`) and ``"ratio"`` (its Step seconds over
    MoorDyn's in the same run; None when no setting is as accurate as MoorDyn). ``wall``: the default's
    and MoorDyn's Step seconds."""
    chosen = accuracy["equal_accuracy"]
    if chosen is not None and chosen_wall is None:   # the default was chosen: its own run
        chosen_wall = wall[0]
    timed = None if chosen_wall is None else {"wall_s": chosen_wall, "ms_per_step": 1e3 * chosen_wall / n_steps}
    best = bench_equal.cheapest_timed(accuracy, chosen_wall, wall[0])
    return {**accuracy, "timed": timed, "cheapest_timed": best,
            "ratio": None if best is None else best["seconds"] / wall[1]}


#: ``pymoorfem bench`` cases: name → (function, what it measures).
CASES = {
    "catenary": (catenary, "the paper's catenary case (Table 3, 0.5 m surge at 1/7.5 Hz, 2000 steps) in pymoorfem "
                           "and MoorDyn: wall time, ms/step, Newton iterations/step, the ratio; accuracy: the "
                           "fairlead-force range against MoorDyn's (difference in % of its range) and P_d"),
    "scaling": (scaling, "ms/step of the catenary case over meshes (--elements) and orders (--orders); "
                         "accuracy: each mesh's fairlead-force range against the finest mesh's"),
    "oc4": (oc4, "the OC4 semi's three lines: static solve and a coupled surge run (--tmax) against MoorDyn, "
                 "step by step in turns; accuracy: coupled-force difference and fairlead ranges; equal accuracy: "
                 "each code's error against its converged reference over the first 40 s (MoorDyn at the file's "
                 "settings, our candidate pmf_ settings), the cheapest of ours within MoorDyn's error timed in "
                 "the same turns: ratio (default) beside ratio_equal_accuracy (about 2 minutes more)"),
    "capi": (capi, "the C ABI: the cost a MoorDyn_Step call adds over the Python call (fake and real "
                   "backends) and the OC4 real-time factor of a C host on ours and on MoorDyn's library; "
                   "accuracy: the C host's fairlead-tension ranges against MoorDyn's library's; equal accuracy "
                   "on the host's motion as in oc4, the chosen setting reaching the host as pmf_ rows of its "
                   "input file: ratio_wall (default) beside ratio_wall_equal_accuracy"),
    "work-precision": (work_precision, "pymoorfem and MoorDyn at several resolutions each against a converged "
                                       "reference of the same model, on the catenary and on OC4 (--case): wall "
                                       "time against error of |f|, the cheapest setting of each for 1, 0.3 and "
                                       "0.1 % of the range and the ratio (a table, --out DIR for the plot; "
                                       "about 6 minutes a case at load 3)"),
    "fmu": (fmu, "the FMU: the cost an FMI 2 and FMI 3 co-simulation step adds over the backend's Python "
                 "calls (the tests' fake backend, so no accuracy to report: it has no physics)"),
}
