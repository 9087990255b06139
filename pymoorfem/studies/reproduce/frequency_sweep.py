"""Frequency sweeps of the taut line with both models: the paper's Figs. 14–15 (§4.3.3).

Amplitude of the principal strain E1 (Eq. 55) at 2 f_p at the fairlead r = L0 against f_p/f1,
f_p/f1 ∈ (0, 7), f1 = 1/(2L0) √(EA ε0/ρ0A) (Eq. 53), for ε0 ∈ {0.01, 0.04} and a_p ∈ {0.1, 0.2, 0.4,
0.8} m, with GNL-FEM (100 quadratic elements, Δt = 1/(100 f_p)) and GNL-ANA (M = N = 5, RK4 with
Δt = min(1/(100 f_p), ≈5 ms)), both with the drag C_d = 0.01 per unit reference length and the SVK law
(see :mod:`pymoorfem.studies.reproduce.taut_fem`).  The paper finds the GNL-FEM peaks of ε0 = 0.01, a_p = 0.1 m at
f_p/f1 = 1.01, 2.02, 3.09 and 4.16.

Run length
----------
Every point runs ``cycles`` = 60 excitation cycles (10 of ramp) and analyses the last 20, where the
paper ran 200 and analysed 100: measured with GNL-FEM, at the resonance peaks (f_p/f1 = 1.01, a_p =
0.1 m; 2.02, a_p = 0.8 m) cycles 40–60 give E1(2 f_p) within 0.1 % of cycles 100–200, and beside a
resonance (0.4 and 0.8 Hz of Table 2) within 1.5 %, which does not move a peak.  It keeps the full
sweep within the 30-min budget on 2 cores.

Grid and peaks
--------------
A coarse grid f_p/f1 = 0.1, 0.3, …, 6.9 (step 0.2), then, around each of the first ``n_peaks`` = 4
prominent maxima of the coarse curve (in log amplitude), 4 rounds that add the
points x* ± δ, δ = 0.1, 0.05, 0.025, 0.0125 around the current best point x* (quick: the first three).  The peak position is the
vertex of the parabola through the best point and its two neighbours in log amplitude.  Each model
is zoomed on its own peaks.  ``quick=True``: ε0 = 0.01, a_p = 0.1 m only, coarse points 0.8, 1.0,
1.2, the first peak only, 40 cycles (last 20 analysed).

Measured (full sweep, 536 points per model)
-------------------------------------------
GNL-FEM peaks for ε0 = 0.01, a_p = 0.1 m: 1.020, 2.064, 3.111, 4.159 (paper 1.01, 2.02, 3.09, 4.16);
GNL-ANA 1.021, 2.069, 3.144, 4.195.  The first peak moves to 1.039, 1.081, 1.157 for a_p = 0.2, 0.4,
0.8 m (ε0 = 0.01) and to 1.019, 1.030, 1.053 for ε0 = 0.04; the higher peaks shift more.  No peak at
f_p/f1 = 2.62 appears for ε0 = 0.04 (the paper's unexplained one).  Wall time 18.5 min on the
2 shared cores (other jobs were running).

Execution
---------
All points go through :func:`pymoorfem.studies.batch.run_batch`: a local process pool by default, a Dask
cluster with ``scheduler="tcp://HOST:PORT"``, with an on-disk cache per point (``out/cache``, or
``~/.cache/pymoorfem/sweep`` without ``out``), so an interrupted sweep resumes where it stopped.
The point functions are pure: the same numbers come out of every executor.
"""
from __future__ import annotations

import csv
import logging
import math
import os
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..cases import linear_frequency
from ...errors import PymoorfemError
from ...rom import FairleadExcitation, TautLineParameters, TautLineROM, amplitude_at
from ..batch import run_batch
from . import taut_fem

__all__ = ["run", "fem_point", "ana_point", "find_peaks", "PAPER_PEAKS", "AMPLITUDES", "PRESTRETCHES"]

logger = logging.getLogger(__name__)

#: GNL-FEM peak positions f_p/f1 of the paper for ε0 = 0.01, a_p = 0.1 m (§4.3.3).
PAPER_PEAKS = (1.01, 2.02, 3.09, 4.16)
AMPLITUDES = (0.1, 0.2, 0.4, 0.8)
PRESTRETCHES = (0.01, 0.04)
#: Bumped whenever the point functions change their numbers (part of every cache key).
VERSION = 1


def fem_point(ratio: float, amplitude: float, prestretch: float, cycles: int = 60,
              window_cycles: int = 20, ramp_cycles: int = 10, version: int = VERSION) -> dict:
    """GNL-FEM amplitude of E1 at 2 f_p at the fairlead for f_p = ratio · f1(ε0) (Eq. 53).

    Returns ``{"e1_2fp" [-], "wall_time" [s], "newton_per_step"}``.
    """
    fp = ratio * linear_frequency(1, prestretch)
    try:
        r = taut_fem.strain_point(fp, amplitude, prestretch, cycles=cycles, window_cycles=window_cycles,
                                  ramp_cycles=ramp_cycles, probes=(1.0,), series_cycles=0)
    except PymoorfemError as exc:  # a failed point is reported, not fatal to the sweep
        logger.warning("GNL-FEM point f_p/f1 = %g, a_p = %g, eps0 = %g failed: %s", ratio, amplitude,
                       prestretch, exc)
        return {"e1_2fp": float("nan"), "wall_time": 0.0, "newton_per_step": float("nan"), "error": str(exc)}
    return {"e1_2fp": r["e1_2fp"][0], "wall_time": r["wall_time"], "newton_per_step": r["newton_per_step"]}


def ana_point(ratio: float, amplitude: float, prestretch: float, cycles: int = 60,
              window_cycles: int = 20, ramp_cycles: int = 10, n_modes: int = 5, dt_max: float = 5e-3,
              version: int = VERSION) -> dict:
    """GNL-ANA (M = N = ``n_modes``) amplitude of E1 at 2 f_p at the fairlead, f_p = ratio · f1(ε0).

    RK4 with 100·k steps per cycle, k = ⌈1/(100 f_p dt_max)⌉ (Δt ≤ ``dt_max`` [s]: the 5th axial mode,
    ≈ 21 Hz, needs Δt < 0.02 s for stability), one sample in k kept.
    Returns ``{"e1_2fp" [-], "wall_time" [s], "dt" [s]}``.
    """
    params = TautLineParameters(prestretch=prestretch)
    fp = ratio * params.string_frequency(1)
    k = max(1, math.ceil(1.0 / (100 * fp * dt_max)))
    dt = 1.0 / (100 * k * fp)
    rom = TautLineROM(params, n_modes, n_modes)
    t0 = time.perf_counter()
    try:
        res = rom.simulate(FairleadExcitation(amplitude, fp, ramp_cycles), cycles / fp, dt=dt, save_every=k)
    except PymoorfemError as exc:
        logger.warning("GNL-ANA point f_p/f1 = %g failed: %s", ratio, exc)
        return {"e1_2fp": float("nan"), "wall_time": 0.0, "dt": dt, "error": str(exc)}
    e1 = res.principal_strain([params.length])[-100 * window_cycles:, 0]
    wall = time.perf_counter() - t0
    return {"e1_2fp": amplitude_at(e1, dt * k, 2 * fp), "wall_time": wall, "dt": dt}


_POINT = {"fem": fem_point, "ana": ana_point}


def find_peaks(ratio, amp, n_peaks: int = 4, prominence: float = 0.5) -> list[int]:
    """Indices of the first ``n_peaks`` maxima of log(amp) with the given prominence (natural log)."""
    from scipy.signal import find_peaks as _fp

    a = np.asarray(amp, dtype=float)
    ok = np.flatnonzero(np.isfinite(a) & (a > 0))
    x = np.log(a[ok])
    # pad so that a maximum at the end of the grid counts
    idx, _ = _fp(np.concatenate(([-np.inf], x, [-np.inf])), prominence=prominence)
    return [int(ok[i - 1]) for i in idx[:n_peaks]]


def _vertex(xs, ys, best):
    """Peak position: vertex of the parabola through the best point and its neighbours (log amp)."""
    xs, ys = np.asarray(xs, dtype=float), np.asarray(ys, dtype=float)
    keep = np.isfinite(ys) & (ys > 0)
    order = np.argsort(xs[keep])
    xs, ys = xs[keep][order], np.log(ys[keep][order])
    i = int(np.searchsorted(xs, best))
    if i == 0 or i == len(xs) - 1:
        return float(xs[i]), float(np.exp(ys[i]))
    x0, x1, x2 = xs[i - 1:i + 2]
    y0, y1, y2 = ys[i - 1:i + 2]
    den = (x0 - x1) * (x0 - x2) * (x1 - x2)
    a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / den
    b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / den
    if a >= 0:
        return float(x1), float(np.exp(y1))
    xv = -b / (2 * a)
    xv = min(max(xv, x0), x2)
    c = y1 - a * x1 * x1 - b * x1
    return float(xv), float(np.exp(a * xv * xv + b * xv + c))


def _default_cache(out) -> Path:
    if out is not None:
        return Path(out) / "cache"
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "pymoorfem" / "sweep"


@dataclass(frozen=True)
class SweepPlan:
    """What a sweep runs: the (ε0, a_p) pairs, the coarse grid of f_p/f1, the peaks to zoom on and
    the zoom half-widths, and the run length (see the module docstring)."""

    combos: tuple
    coarse: tuple
    n_peaks: int
    deltas: tuple
    cycles: int
    window_cycles: int

    @classmethod
    def paper(cls, quick: bool = False) -> "SweepPlan":
        if quick:
            return cls(((0.01, 0.1),), (0.8, 1.0, 1.2), 1, (0.1, 0.05, 0.025), 40, 20)
        return cls(tuple((e, a) for e in PRESTRETCHES for a in AMPLITUDES),
                   tuple(round(0.1 + 0.2 * i, 6) for i in range(35)), 4, (0.1, 0.05, 0.025, 0.0125), 60, 20)


class _Samples:
    """E1(2 f_p) sampled per (model, ε0, a_p) and f_p/f1, filled through :func:`run_batch`."""

    def __init__(self, plan: SweepPlan, models, run_options: dict):
        self.plan = plan
        self.models = tuple(models)
        self.options = run_options
        self.values: dict[tuple, dict[float, float]] = {(m, e, a): {} for m in models for e, a in plan.combos}
        self.cpu_time: dict[str, float] = {m: 0.0 for m in models}

    def evaluate(self, todo) -> None:
        """Run the points (model, ε0, a_p, ratio) not yet sampled, one batch per model."""
        for m in self.models:
            pts = sorted({(e, a, x) for (mm, e, a, x) in todo if mm == m and x not in self.values[(m, e, a)]})
            if not pts:
                continue
            params = [{"ratio": x, "amplitude": a, "prestretch": e, "cycles": self.plan.cycles,
                       "window_cycles": self.plan.window_cycles} for e, a, x in pts]
            for (e, a, x), r in zip(pts, run_batch(_POINT[m], params, **self.options)):
                self.values[(m, e, a)][x] = r["e1_2fp"]
                self.cpu_time[m] += r["wall_time"]

    def curve(self, key) -> tuple[list, list]:
        xs = sorted(self.values[key])
        return xs, [self.values[key][x] for x in xs]

    def zoom(self) -> dict[tuple, list[float]]:
        """Sample the coarse grid, then home in on each curve's first peaks; the best sample of each."""
        plan = self.plan
        self.evaluate([key + (x,) for key in self.values for x in plan.coarse])
        centres = {}
        for key in self.values:
            xs, ys = self.curve(key)
            centres[key] = [xs[i] for i in find_peaks(xs, ys, plan.n_peaks)]
        for d in plan.deltas:
            self.evaluate([key + (round(x, 6),) for key, cs in centres.items() for c in cs
                           for x in (c - d, c + d) if 0.0 < x < 7.0])
            for key, cs in centres.items():
                s = self.values[key]
                centres[key] = [max((x for x in s if abs(x - c) <= d + 1e-9),
                                    key=lambda x: s[x] if np.isfinite(s[x]) else -np.inf) for c in cs]
        return centres


def run(out=None, quick: bool = False, scheduler=None, *, executor: str = "process", cache_dir=None,
        models=("fem", "ana"), progress: bool = True) -> dict:
    """Figs. 14–15: both models, all (ε0, a_p), peaks and their shift with amplitude.

    Parameters
    ----------
    out : path-like, optional
        Directory for ``sweep_points.csv``, ``sweep_peaks.csv``, ``fig14.png``, ``fig15.png``
        and the point cache ``out/cache``.
    quick : bool
        ε0 = 0.01, a_p = 0.1 m, the first peak only, 40 cycles (well under 2 min).
    scheduler : str or cluster, optional
        Dask scheduler address ("tcp://HOST:PORT"); default: a local process pool.
    executor : str
        "process" (default), "serial" or "dask".
    cache_dir : path-like, optional
        Per-point cache (default ``out/cache`` or ``~/.cache/pymoorfem/sweep``).
    models : sequence of {"fem", "ana"}
    progress : bool
        Progress bar on stderr.

    Returns
    -------
    dict
        ``curves[model][eps0][a_p] = {"ratio": [...], "e1_2fp": [...]}`` (sorted by ratio),
        ``peaks[model][eps0][a_p] = [{"ratio", "e1_2fp"}, ...]``, ``paper_peaks``, ``settings``.
    """
    t_start = time.perf_counter()
    plan = SweepPlan.paper(quick)
    cache = Path(cache_dir) if cache_dir is not None else _default_cache(out)
    if scheduler is not None:
        executor = "dask"
    samples = _Samples(plan, models, {"executor": executor, "scheduler": scheduler, "cache_dir": cache,
                                      "progress": progress})
    centres = samples.zoom()
    curves, peaks = {}, {}
    for (m, e, a) in samples.values:
        xs, ys = samples.curve((m, e, a))
        curves.setdefault(m, {}).setdefault(f"{e:g}", {})[f"{a:g}"] = {"ratio": xs, "e1_2fp": ys}
        peaks.setdefault(m, {}).setdefault(f"{e:g}", {})[f"{a:g}"] = [
            dict(zip(("ratio", "e1_2fp"), _vertex(xs, ys, c)), best_sample=c) for c in centres[(m, e, a)]]
    result = {"curves": curves, "peaks": peaks, "paper_peaks": list(PAPER_PEAKS),
              "settings": {"quick": quick, "cycles": plan.cycles, "window_cycles": plan.window_cycles,
                           "ramp_cycles": 10, "coarse": list(plan.coarse), "zoom_deltas": list(plan.deltas),
                           "n_peaks": plan.n_peaks, "executor": executor, "cache_dir": str(cache),
                           "n_points": {m: sum(len(samples.values[(m, e, a)]) for e, a in plan.combos)
                                        for m in models},
                           "cpu_time_s": samples.cpu_time, "wall_time_s": time.perf_counter() - t_start}}
    if out is not None:
        _write(Path(out), result)
    return result


def _write(out: Path, result: dict) -> None:
    out.mkdir(parents=True, exist_ok=True)
    with (out / "sweep_points.csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["model", "eps0", "a_p_m", "f_p_over_f1", "f_p_Hz", "E1_2fp"])
        for m, by_e in result["curves"].items():
            for e, by_a in by_e.items():
                f1 = linear_frequency(1, float(e))
                for a, c in by_a.items():
                    for x, y in zip(c["ratio"], c["e1_2fp"]):
                        w.writerow([m, e, a, x, x * f1, y])
    with (out / "sweep_peaks.csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["model", "eps0", "a_p_m", "peak", "f_p_over_f1", "E1_2fp", "shift_vs_a_p_0.1", "paper_fem"])
        for m, by_e in result["peaks"].items():
            for e, by_a in by_e.items():
                ref = by_a.get("0.1", [])
                for a, pk in by_a.items():
                    for i, p in enumerate(pk):
                        shift = p["ratio"] - ref[i]["ratio"] if i < len(ref) else float("nan")
                        paper = PAPER_PEAKS[i] if (e == "0.01" and a == "0.1" and i < 4) else ""
                        w.writerow([m, e, a, i + 1, p["ratio"], p["e1_2fp"], shift, paper])
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:  # matplotlib is optional
        return
    curves = result["curves"]
    eps = sorted({e for m in curves for e in curves[m]}, key=float)
    models = [m for m in ("fem", "ana") if m in curves]
    fig, axes = plt.subplots(len(models), len(eps), figsize=(6 * len(eps), 4 * len(models)), squeeze=False)
    for i, m in enumerate(models):
        for j, e in enumerate(eps):
            ax = axes[i, j]
            for a, c in sorted(curves[m].get(e, {}).items(), key=lambda kv: float(kv[0])):
                ax.semilogy(c["ratio"], c["e1_2fp"], ".-", ms=3, lw=0.8, label=f"a_p = {a} m")
            for p in PAPER_PEAKS if e == "0.01" else ():
                ax.axvline(p, color="0.8", lw=0.6, zorder=0)
            ax.set_title(f"{'GNL-FEM' if m == 'fem' else 'GNL-ANA (M = N = 5)'}, ε0 = {e}", fontsize=9)
            ax.set_xlabel("f_p / f1"); ax.set_ylabel("|E1| at 2 f_p, r = L0"); ax.legend(fontsize=7)
    fig.tight_layout(); fig.savefig(out / "fig14.png", dpi=120); plt.close(fig)
    fig, axes = plt.subplots(1, len(eps), figsize=(6 * len(eps), 4), squeeze=False)
    for j, e in enumerate(eps):
        ax = axes[0, j]
        a_max = max((a for m in models for a in curves[m].get(e, {})), key=float)
        for m in models:
            c = curves[m][e][a_max]
            ax.semilogy(c["ratio"], c["e1_2fp"], ".-", ms=3, lw=0.8,
                        label=("GNL-FEM" if m == "fem" else "GNL-ANA") + f", a_p = {a_max} m")
        ax.set_title(f"ε0 = {e}", fontsize=9); ax.set_xlabel("f_p / f1"); ax.legend(fontsize=7)
    fig.tight_layout(); fig.savefig(out / "fig15.png", dpi=120); plt.close(fig)


if __name__ == "__main__":  # pragma: no cover
    logging.basicConfig(level=logging.INFO)
    res = run(out="sweep_out")
    for m, by_e in res["peaks"].items():
        for e, by_a in by_e.items():
            for a, pk in by_a.items():
                print(m, e, a, " ".join(f"{p['ratio']:.3f}" for p in pk))
