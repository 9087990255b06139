"""Work against precision, pymoorfem and MoorDyn side by side (``pymoorfem bench work-precision``).

Each code runs the same MoorDyn input at several resolutions, through the same ``moordyn``-shaped
module calls and the same host motion, and each result is measured against a converged run of the same
model by the same code (its reference setting). The model is made independent of the resolution: the
internal damping BA is a fixed value [N·s], not MoorDyn's ``−zeta`` (which scales with the segment
length).

Host coupling, as in the issue's measurements: a coupling step Δt, the coupled points' positions x(t_k)
of a harmonic surge ramped in over a few cycles (cosine ramp), and their *secant* velocities
(x(t_{k+1}) − x(t_k))/Δt, so that the motion MoorDyn's contract moves them along (x + ẋ(t − t_k)) ends
where the host's next step starts (a case may instead pass the exact velocities ẋ(t_k) and ramp
linearly, as a bench's host does: :mod:`.bench_equal`). Only the Step calls are timed.

Error of a run: over the steady part, the largest |‖f_i‖ − ‖f_i,ref‖| over the coupling steps and the
coupled points i, in % of the reference's range of ‖f_i‖ (the largest over the points).

Cases (:data:`CASES`):

* ``catenary``: the paper's catenary (Table 3) as a MoorDyn file, BA = 305 183 N·s, fairlead surge
  0.5 m at 1/7.5 Hz ramped over 5 cycles, 20 cycles, Δt = 0.075 s, error over the last 5 cycles;
  pymoorfem: P3 elements and steps per coupling step (fixed, and under the error control), reference
  80 P3 at Δt/128 (40 and 80 P3 at Δt/64 differ by 0.22 %, Δt/64 and Δt/128 of 80 P3 by 0.1 %);
  MoorDyn: its segments and dtM (RK2, at or below a third of the segments' axial wave transit time: at
  two thirds it diverges), reference 400 segments at 2e-4 s (200 and 400 segments differ by 0.11 %).
* ``oc4``: the OC4 semi's three lines, BA fixed at the file's 20-segment value (ζ = 1), the three
  fairleads surging 2 m at 10 s ramped over 2 cycles, 40 s, Δt = 0.0125 s, error over the last 20 s;
  references 80 P3 at Δt/16 and 160 segments at 5e-5 s; MoorDyn at about its largest stable dtM,
  which here the internal damping limits (BA fixed, its rate grows as N²: about 3/N² s, well under a
  third of the axial transit time from 40 segments on), and the file's 20 segments at its dtM too.

Each grid is dense about each target (a setting of each code just within it and one just outside),
from the settings measured on 2026-12-20; the whole command (both cases) takes about 12 minutes on a
shared 2-core machine (load 3).

The two codes' converged solutions of the catenary agree (issue 16, item 4, measured with these
functions on 2026-12-19): 80 P3 at Δt/128 against MoorDyn's 400 segments at 2e-4 s, 0.097 % of the
range of |f|; with pymoorfem extrapolated in time (Richardson, second order) and in space (the step from
80 to 160 P3 added), 0.055 % against MoorDyn's 400 segments and 0.073 % against MoorDyn extrapolated
from 200 and 400 segments; the ranges 153.29 kN (pymoorfem) and 153.28 kN (MoorDyn), the means
1103.32 kN both. The gap of 0.7–1 % the issue reported came from pymoorfem short of convergence in time
(its run at Δt/16, ρ∞ 0.5, had a 1.8 % smaller range; here 80 P3 at Δt/64 and Δt/128 still differ by
0.14 %: the ringing the host's velocity jumps excite needs small steps), not from the models. The host's coupling step itself moves the
answer: at 0.015 s instead of 0.075 s the range is 156.4 kN in both codes (they agree to 0.16 %).

Every reference is finer in space than the settings measured against it (a setting on the reference's
mesh would show only its time error); what is left of a reference's own error is the floor of the
0.1 % row.

:func:`targets` picks, for 1, 0.3 and 0.1 % of the range, each code's cheapest setting within it.

Each code's reference runs first, untimed in the targets: it is the warm-up of the timed settings, and
its wall time and what numba compiled during it (``first_run``; nothing on the coupled path, whose
kernels are C built at install) are reported.
"""
from __future__ import annotations

import logging
import os
import re
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import moordyn as pm
from ..physics.ends import HarmonicMotion, Ramp
from .bench_measure import CompileRecord
from .cases import CATENARY, paper_catenary_moordyn_input
from .compare import stdout_to_stderr

__all__ = ["Setting", "Case", "CASES", "Timing", "run_setting", "work_precision", "targets", "plot"]

log = logging.getLogger(__name__)

#: the accuracies of the targets [% of the range]
ACCURACIES = (1.0, 0.3, 0.1)


@dataclass(frozen=True)
class Setting:
    """One resolution of one code: a label, the options added to the file, the segments per line."""

    label: str
    segments: int
    options: str = ""


@dataclass(frozen=True)
class Case:
    """A work-precision case: the input (a function of segments and options), the motion of the
    coupled points, the coupling step, the simulated time and the steady window, the settings."""

    name: str
    describe: str
    text: object            # (segments, options) → MoorDyn input text
    points: int             # coupled points
    x0: tuple               # their initial positions, flattened [m]
    amplitude: float        # surge amplitude [m]
    period: float           # [s]
    ramp_cycles: float
    dt: float               # coupling step [s]
    t_end: float            # [s]
    steady_from: float      # [s]
    pymoorfem: tuple        # Settings
    pymoorfem_reference: Setting
    moordyn: tuple
    moordyn_reference: Setting
    ramp: Ramp = Ramp.COSINE
    exact_velocities: bool = False   # ẋ(t_k) of the motion instead of the secant velocities


def _pm(elements: int, order: int, substeps: int, dt: float, newton_tol: float | None = None) -> Setting:
    options = f"{order} pmf_order\n0 pmf_time_tol\n"
    if substeps > 1:
        options += f"{dt / substeps!r} pmf_dt\n"
    label = f"{elements} P{order}, {substeps} step{'s' if substeps > 1 else ''}/coupling step"
    if newton_tol is not None:
        options += f"{newton_tol!r} pmf_newton_tol\n"
        label += f", Newton tol {newton_tol:g}"
    return Setting(label, elements, options)


def _pm_controlled(elements: int, order: int, tolerance: float) -> Setting:
    return Setting(f"{elements} P{order}, error control pmf_time_tol {tolerance:g}", elements,
                   f"{order} pmf_order\n{tolerance!r} pmf_time_tol\n")


def _md(segments: int, dtm: float) -> Setting:
    return Setting(f"{segments} segments, dtM {dtm:g} s", segments, f"{dtm!r} dtM\n")


def _catenary_text(segments: int, options: str) -> str:
    """The issue's catenary file: BA fixed, dtM from the options (MoorDyn's) or a placeholder."""
    dtm = re.search(r"^(\S+) dtM$", options, re.M)
    rest = re.sub(r"^\S+ dtM\n", "", options, flags=re.M)
    return paper_catenary_moordyn_input(segments, ba=305183.0, dtm=float(dtm.group(1)) if dtm else 1e-3,
                                        extra_options="1 disableOutput\n" + rest)


_OC4 = "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat"
#: the file's BA = −1 (ζ = 1) at its 20 segments: ζ (L/N) √(EA m) [N·s]
OC4_BA = 1.0 * (835.35 / 20) * np.sqrt(7.536e8 * 113.35)


def _oc4_text(segments: int, options: str) -> str:
    from .bench import _repo_case
    text = _repo_case(_OC4).read_text()
    text = text.replace("7.536E8     -1.0", f"7.536E8     {OC4_BA:.6e}")
    text = re.sub(r"^(\d\s+main\s+\d\s+\d\s+835\.35\s+)20", lambda m: f"{m.group(1)}{segments}", text, flags=re.M)
    dtm = re.search(r"^(\S+) dtM$", options, re.M)
    if dtm:
        text = text.replace("0.001    dtM", f"{dtm.group(1)}    dtM")
        options = re.sub(r"^\S+ dtM\n", "", options, flags=re.M)
    return text.replace("------------------------ OUTPUTS", f"1 disableOutput\n{options}------------------------ OUTPUTS")


def _catenary() -> Case:
    dt = 0.075
    # the error is not monotone in the steps per coupling step: the host's velocity jumps ring the line's
    # axial modes, which the reference resolves and a step of Δt/2 damps (60 P3: 0.28 % at Δt/2, 0.52 %
    # at Δt/4, 0.73 % at Δt/16, 0.24 % at Δt/64, 0.12 % at Δt/128; measured 2026-12-20)
    pm_settings = (tuple(_pm(e, p, n, dt) for e, p, n in (
        (10, 3, 2), (20, 2, 2), (20, 3, 2), (40, 3, 1), (40, 3, 2), (40, 3, 4), (40, 3, 16), (40, 3, 64),
        (60, 3, 2), (50, 4, 2), (80, 2, 2), (100, 2, 2), (60, 3, 64), (60, 3, 128)))
                   + tuple(_pm(e, p, n, dt, 1e-5) for e, p, n in ((10, 3, 2), (15, 2, 2), (15, 3, 2), (20, 2, 2),
                                                                  (60, 3, 2), (100, 2, 2)))
                   + (_pm_controlled(20, 2, 1e-3),))   # the error control (40 P3 under it: 0.285 % in 30 s)
    # MoorDyn's RK2 at about a third of its segments' axial wave transit time L/(N c) (twice that
    # diverges on this case; at half that, 100 segments are 0.56 % off as at a third: the mesh sets the error)
    md_settings = tuple(_md(n, dtm) for n, dtm in (
        (25, 4e-3), (35, 3e-3), (40, 2.5e-3), (45, 2.2e-3), (50, 2e-3), (100, 1e-3), (110, 9.8e-4), (120, 9e-4),
        (150, 7e-4), (200, 5e-4), (220, 4.8e-4), (250, 4e-4)))
    return Case("catenary", "paper catenary (Table 3), BA 305183 N*s, surge 0.5 m at 1/7.5 Hz ramped over 5 "
                            "cycles, 20 cycles, coupling step 0.075 s, secant velocities; error of |f| over the "
                            "last 5 cycles in % of its range",
                _catenary_text, 1, tuple(CATENARY["fairlead"]), 0.5, 7.5, 5.0, dt, 150.0, 112.5,
                pm_settings, _pm(80, 3, 128, dt), md_settings, _md(400, 2e-4))


def _oc4() -> Case:
    dt = 0.0125
    # dense about each target: the settings just within and just outside 1, 0.3 and 0.1 % (measured
    # 2026-12-20), P2 and P3, one to four steps per coupling step
    pm_settings = (tuple(_pm(e, p, n, dt) for e, p, n in (
        (20, 1, 1), (12, 2, 1), (15, 2, 1), (20, 2, 1), (10, 3, 1), (20, 3, 1),         # 1 %
        (25, 2, 2), (30, 2, 2), (40, 2, 2), (20, 3, 2), (25, 3, 2),                     # 0.3 %
        (40, 2, 3), (50, 2, 3), (25, 3, 3), (30, 3, 3), (30, 3, 4), (40, 3, 3)))        # 0.1 %
                   + tuple(_pm(e, p, n, dt, 1e-5) for e, p, n in ((15, 2, 1), (20, 2, 1), (20, 3, 2), (30, 3, 3)))
                   + (_pm_controlled(20, 2, 1e-3), _pm_controlled(30, 3, 3e-4)))
    # MoorDyn's RK2 at about its largest stable dtM for each segment count: here the internal damping
    # (BA fixed, so its rate grows as N²) limits it, to about 3/N² s (N = 40 at 2.5e-3 s, 50 at 1.6e-3,
    # 60 at 1e-3, 80 at 5.5e-4, 100 at 3.5e-4 diverge); the file's 20 segments also at its dtM 1e-3
    md_settings = tuple(_md(n, dtm) for n, dtm in (
        (20, 1e-3), (20, 5e-3), (25, 4e-3), (26, 4.5e-3), (27, 4e-3), (28, 4e-3), (30, 3.5e-3),   # 1 %
        (40, 2e-3), (45, 1.5e-3), (47, 1.3e-3), (50, 1.2e-3), (60, 8e-4),                         # 0.3 %
        (80, 4e-4), (82, 4e-4), (83, 4.2e-4), (85, 3.6e-4), (90, 3.3e-4), (100, 2.7e-4)))         # 0.1 %
    x0 = (20.434, 35.393, -14.0, -40.868, 0.0, -14.0, 20.434, -35.393, -14.0)
    return Case("oc4", "OC4 semi, 3 lines, BA fixed at the file's (zeta 1 at 20 segments), fairleads surging 2 m "
                       "at 10 s ramped over 2 cycles, 40 s, coupling step 0.0125 s, secant velocities; error of "
                       "|f| over the last 20 s in % of its range",
                _oc4_text, 3, x0, 2.0, 10.0, 2.0, dt, 40.0, 20.0, pm_settings, _pm(80, 3, 16, dt), md_settings,
                _md(160, 5e-5))


#: name → a function making the :class:`Case`
CASES = {"catenary": _catenary, "oc4": _oc4}


def host_motion(case: Case) -> tuple[np.ndarray, np.ndarray]:
    """x(t_k), k = 0…K, of the coupled points (K coupling steps) [m], (K + 1, 3·points), and the
    velocities passed with x(t_k), k < K [m/s], (K, 3·points): the secant ones (x(t_{k+1}) − x(t_k))/Δt,
    or with ``case.exact_velocities`` ẋ(t_k) (the right-hand limit where the ramp's ṙ jumps, as
    ``capi/examples/md_host.c`` computes it)."""
    n = int(round(case.t_end / case.dt))
    t = np.arange(n + 1) * case.dt
    surge = HarmonicMotion(0.0, case.amplitude, 1.0 / case.period, case.ramp_cycles, case.ramp)
    d, v = np.array([[float(c) for c in surge.at(tk)[:2]] for tk in t]).T
    x = np.tile(np.asarray(case.x0, dtype=float), (n + 1, 1))
    x[:, 0::3] += d[:, None]
    if not case.exact_velocities:
        return x, np.diff(x, axis=0) / case.dt
    xd = np.zeros((n, x.shape[1]))
    xd[:, 0::3] = v[:n, None]
    return x, xd


@dataclass(frozen=True)
class Timing:
    """The seconds of a run's Step calls: wall clock and the process's CPU time."""

    wall_s: float
    cpu_s: float


def run_setting(module, case: Case, setting: Setting) -> tuple[np.ndarray, Timing]:
    """‖f_i‖ of each coupled point after every coupling step [N], (K, points), and the seconds of the
    Step calls (:class:`Timing`)."""
    x, xd = host_motion(case)
    quiet = logging.getLogger("pymoorfem.io")   # the options MoorDyn has and pymoorfem does not honour
    level = quiet.level
    quiet.setLevel(logging.ERROR)
    try:
        return _run(module, case, setting, x, xd)
    finally:
        quiet.setLevel(level)


def _run(module, case: Case, setting: Setting, x, xd):
    with tempfile.TemporaryDirectory() as tmp, stdout_to_stderr():
        path = os.path.join(tmp, "case.dat")
        Path(path).write_text(case.text(setting.segments, setting.options))
        system = module.Create(path)
        module.Init(system, list(x[0]), [0.0] * x.shape[1])
        out = np.empty((xd.shape[0], case.points))
        wall, cpu, clock, cpu_clock, t = 0.0, 0.0, time.perf_counter, time.process_time, 0.0
        for k in range(xd.shape[0]):
            xl, xdl = list(x[k]), list(xd[k])
            c0, t0 = cpu_clock(), clock()
            f = module.Step(system, xl, xdl, t, case.dt)
            wall += clock() - t0
            cpu += cpu_clock() - c0
            t = (k + 1) * case.dt
            out[k] = np.linalg.norm(np.asarray(f, dtype=float).reshape(-1, 3), axis=1)
        module.Close(system)
    return out, Timing(wall, cpu)


def error_pct(forces: np.ndarray, reference: np.ndarray, steady: np.ndarray) -> float:
    """max |‖f‖ − ‖f_ref‖| over the steady coupling steps and points, in % of the reference's range."""
    ref = reference[steady]
    width = float(np.max(ref.max(axis=0) - ref.min(axis=0)))
    return 100.0 * float(np.max(np.abs(forces[steady] - ref))) / width


def _side(module, case: Case, settings, reference: Setting, progress) -> dict:
    # the reference runs first: it is also the untimed warm-up of the settings' runs
    with CompileRecord() as compiled:
        t0 = time.perf_counter()
        ref, ref_s = run_setting(module, case, reference)
        first_s = time.perf_counter() - t0
    steady = (np.arange(1, ref.shape[0] + 1) * case.dt) >= case.steady_from
    rows = []
    for s in settings:
        try:
            f, timing = run_setting(module, case, s)
        except Exception as exc:   # MoorDyn beyond its explicit scheme's stability limit ("NaN in node positions")
            rows.append({"setting": s.label, "wall_s": None, "cpu_s": None, "error_pct": None, "failed": str(exc)})
            log.warning("%s: %s failed: %s", module.__name__, s.label, exc)
            continue
        rows.append({"setting": s.label, "wall_s": timing.wall_s, "cpu_s": timing.cpu_s,
                     "error_pct": error_pct(f, ref, steady)})
        if progress:
            progress(f"{module.__name__}: {s.label}: {timing.wall_s:.2f} s ({timing.cpu_s:.2f} s CPU), "
                     f"{rows[-1]['error_pct']:.3f} %")
    return {"reference": reference.label, "reference_wall_s": ref_s.wall_s, "runs": rows,
            "first_run": {"setting": reference.label, "wall_s": first_s, **compiled.summary()},
            "reference_range_N": [float(v) for v in (ref[steady].min(), ref[steady].max())], "series": ref}


def work_precision(name: str = "catenary", progress=None) -> dict:
    """Both codes at all their settings against their references; the targets of :func:`targets`, the
    wall time of the whole case [s] (``total_wall_s``) and the load average at its end (1, 5, 15 min)."""
    import moordyn as md
    case = CASES[name]()
    t0 = time.perf_counter()
    ours = _side(pm, case, case.pymoorfem, case.pymoorfem_reference, progress)
    theirs = _side(md, case, case.moordyn, case.moordyn_reference, progress)
    steady = (np.arange(1, ours["series"].shape[0] + 1) * case.dt) >= case.steady_from
    gap = error_pct(ours.pop("series"), theirs.pop("series"), steady)
    return {"case": case.describe, "pymoorfem": ours, "moordyn": theirs, "reference_gap_pct": gap,
            "targets": targets(ours["runs"], theirs["runs"]), "total_wall_s": time.perf_counter() - t0,
            "load_average": list(os.getloadavg())}


def _cheapest(runs, accuracy: float):
    within = [r for r in runs if r["error_pct"] is not None and r["error_pct"] <= accuracy]
    return min(within, key=lambda r: r.get("cpu_s", r["wall_s"])) if within else None


def targets(pymoorfem_runs, moordyn_runs) -> list[dict]:
    """Per accuracy of :data:`ACCURACIES`: each code's cheapest setting within it (the least CPU time,
    which a shared machine disturbs less than the wall clock), its wall and CPU times, and the ratios of
    MoorDyn's times to pymoorfem's (None where a code has no setting within it)."""
    out = []
    for accuracy in ACCURACIES:
        a, b = _cheapest(pymoorfem_runs, accuracy), _cheapest(moordyn_runs, accuracy)
        row = {"accuracy_pct": accuracy,
               "pymoorfem_s": a and a["wall_s"], "pymoorfem_setting": a and a["setting"],
               "moordyn_s": b and b["wall_s"], "moordyn_setting": b and b["setting"],
               "ratio": b["wall_s"] / a["wall_s"] if a and b else None}
        if a and b and "cpu_s" in a and "cpu_s" in b:
            row.update({"pymoorfem_cpu_s": a["cpu_s"], "moordyn_cpu_s": b["cpu_s"],
                        "ratio_cpu": b["cpu_s"] / a["cpu_s"]})
        out.append(row)
    return out


def plot(result: dict, path) -> bool:
    """Wall time against error of every setting of both codes, with the targets; False without
    matplotlib."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for side, style in (("pymoorfem", "ro-"), ("moordyn", "ks--")):
        runs = sorted((r for r in result[side]["runs"] if r["error_pct"] is not None), key=lambda r: r["wall_s"])
        ax.loglog([r["error_pct"] for r in runs], [r["wall_s"] for r in runs], style, label=side, ms=5, lw=0.8)
    for accuracy in ACCURACIES:
        ax.axvline(accuracy, color="0.7", lw=0.6)
    ax.set_xlabel("error of |f| [% of its range]")
    ax.set_ylabel("wall time of the Step calls [s]")
    ax.set_title(result["case"][:90], fontsize=8)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def table(result: dict) -> str:
    """The runs of both codes and the targets, as text."""
    lines = [result["case"], ""]
    for side in ("pymoorfem", "moordyn"):
        r = result[side]
        lines.append(f"{side} (reference {r['reference']}: {r['reference_wall_s']:.2f} s)")
        lines.append(f"  {'setting':<44} {'wall [s]':>9} {'CPU [s]':>9} {'error [%]':>10}")
        for run in r["runs"]:
            if run["error_pct"] is None:
                lines.append(f"  {run['setting']:<44} failed: {run['failed'][:60]}")
                continue
            lines.append(f"  {run['setting']:<44} {run['wall_s']:>9.3f} {run['cpu_s']:>9.3f} "
                         f"{run['error_pct']:>10.3f}")
    lines.append(f"references: pymoorfem's against MoorDyn's: {result['reference_gap_pct']:.3f} % of the range")
    if "total_wall_s" in result:
        lines.append(f"the whole case: {result['total_wall_s']:.0f} s; load average at its end "
                     + " ".join(f"{v:.2f}" for v in result["load_average"]))
    lines.append("")
    lines.append(f"{'accuracy':>9} {'pymoorfem [s]':>14} {'MoorDyn [s]':>12} {'ratio':>7} {'CPU ratio':>10}  "
                 "settings")
    for t in result["targets"]:
        fmt = (lambda v, f=".3f": format(v, f) if v is not None else "-")
        lines.append(f"{t['accuracy_pct']:>8g}% {fmt(t['pymoorfem_s']):>14} {fmt(t['moordyn_s']):>12} "
                     f"{fmt(t['ratio'], '.1f'):>7} {fmt(t.get('ratio_cpu'), '.1f'):>10}  "
                     f"{t['pymoorfem_setting'] or '-'} | {t['moordyn_setting'] or '-'}")
    return "\n".join(lines)
