"""The paper's Table 2: amplitude of the principal strain E1 at 2 f_p at the fairlead, both models.

ε0 = 0.01, a_p = 0.1 m, f_p ∈ {0.2, 0.4, 0.6, 0.8} Hz, 200 cycles with a 10-cycle ramp, rectangular
spectrum of the last 100 cycles, C_d = 0.01 (the same drag in both models: ½ ρ_w C_d d |v| v per
unit reference length on the transverse/normal velocity, d = √(4A/π); see
:mod:`pymoorfem.studies.reproduce.taut_fem`).  The material law is the paper's Saint Venant–Kirchhoff law
(pretension EA(ε0 + ε0²/2)(1 + ε0) = 101.5 kN, physics notes): the compared quantity is E1
(Eq. 55), the Green strain along the line, not an engineering strain or a tension.

* GNL-FEM: :func:`pymoorfem.studies.reproduce.taut_fem.strain_point` (100 quadratic elements,
  Δt = 1/(100 f_p), generalised-α ρ∞ = 0);
* GNL-ANA: :func:`pymoorfem.studies.reproduce.taut_ana.strain_point` (M = N = 5, RK4, Δt ≈ 1e-3 s).

``ratio`` is GNL-ANA / GNL-FEM (the paper prints |ANA/FEM − 1|).

Measured here (200 cycles, the paper's Δt = 1/(100 f_p)): GNL-FEM 2.946e-7, 3.901e-5, 2.747e-6,
4.163e-5 (paper 2.94e-7, 3.66e-5, 2.75e-6, 4.09e-5: +0.2, +6.6, −0.1, +1.8 %); GNL-ANA 2.993e-7,
3.708e-5, 2.953e-6, 4.337e-5 (paper 3.04e-7, 3.90e-5, 2.51e-6, 3.57e-5: −1.5, −4.9, +17.6, +21.5 %).

Which model is off, and by how much (see :func:`time_step_study` and :func:`mode_study`):

* GNL-FEM at Δt = 1/(100 f_p) is not converged in time near resonance: halving Δt twice gives
  (Richardson) 2.941e-7, 3.672e-5, 2.752e-6, 3.894e-5, i.e. −0.2, −5.9, +0.2, −6.5 % from the paper's
  step (generalised-α with ρ∞ = 0 has the largest period error of the family: ρ∞ = 1 gives 3.71e-5 at
  0.4 Hz).  The paper's GNL-FEM column is within 0.3 % of these converged values at 0.2, 0.4 and
  0.6 Hz (−4.8 % at 0.8 Hz).
* GNL-ANA (M = N = 5) against the converged GNL-FEM: +1.8, +1.0, +7.3, +11.4 %: the error of the
  truncated modal basis grows with the frequency, as the paper says, but it is an over-estimate
  here and an under-estimate in the paper (−8.7, −12.7 % at 0.6, 0.8 Hz).  With more modes GNL-ANA
  converges to GNL-FEM (M = N = 12: 2.954e-7, 3.681e-5, 2.812e-6, 3.979e-5).
* The damping is not the cause of the difference from the paper's GNL-ANA: at 0.6 Hz, C_d = 0 or
  0.02, or the drag on the velocity relative to the moving chord (without the lift), change
  E1(2 f_p) by < 0.1 %; at 0.8 Hz C_d ∈ {0, 0.02} gives 4.03e-5, 4.27e-5.  The fairlead strain is,
  on the other hand, sensitive to the number of *axial* modes (M = 5, N = 3: 2.51e-6 at 0.6 Hz but
  8.0e-5 at 0.8 Hz; N = 10: 2.75e-6, 3.91e-5): the paper's GNL-ANA column probably reflects details
  of its modal basis that are not published.
* Other readings of the published formulation, all M = N = 5, E1(2 f_p) at 0.6 / 0.8 Hz against the
  paper's 2.51e-6 / 3.57e-5: E1 from the stretch of the last 0.5–5 m instead of the series' derivative
  at L0 (2.95–2.91e-6, 4.34–4.26e-5); engineering instead of Green strain (2.97e-6, 4.27e-5); Hann
  window, mean removed, 50 or 190 cycles (≤ 1 % change); Δt = 1e-3 s exactly; the lift without its
  ramp terms or without a ramp (2.95e-6, 4.34e-5); W0 left out of the axial nonlinear terms
  (2.99e-6, 4.31e-5); quadratic damping per mode (c |φ̇| φ̇) instead of on the physical velocity, or
  no damping (2.95e-6, 4.03–4.34e-5).  None moves 0.6 Hz below +16 %.  Two variants do meet 15 %,
  and neither is the paper's: E1 at r = 0.9 L0 (the Fig. 12 probe; Table 2 says r = L0) and E1
  recovered from the fairlead reaction of the weak form (2.747e-6, 3.923e-5: this reproduces GNL-FEM
  to 1 %, not the paper's GNL-ANA).
"""
from __future__ import annotations

import csv
import logging
import math
import time
from pathlib import Path

from ..cases import linear_frequency
from ...rom import FairleadExcitation, TautLineParameters, TautLineROM, amplitude_at
from ..batch import run_batch
from . import taut_ana, taut_fem

__all__ = ["run", "benchmark", "mode_study", "time_step_study", "PAPER"]

logger = logging.getLogger(__name__)

FREQUENCIES = (0.2, 0.4, 0.6, 0.8)
#: The paper's Table 2 [-]: GNL-FEM and GNL-ANA (M = N = 5) amplitudes of E1 at 2 f_p.
PAPER = {"fem": [taut_ana.PAPER_TABLE2[f][0] for f in FREQUENCIES],
         "ana": [taut_ana.PAPER_TABLE2[f][1] for f in FREQUENCIES]}
PAPER["ratio"] = [a / f for a, f in zip(PAPER["ana"], PAPER["fem"])]


def _dispatch(model: str, **params) -> dict:
    """One Table 2 point of either model (top level, so the sweep can pickle it)."""
    if model == "fem":
        r = taut_fem.strain_point(probes=(1.0,), series_cycles=1, **params)
    else:
        params.pop("cd", None)
        r = taut_ana.strain_point(n_modes=5, probes=(1.0,), series_cycles=1, **params)
    return {"e1_2fp": r["e1_2fp"][0], "wall_time": r["wall_time"]}


def run(out=None, quick: bool = False, *, executor: str = "process", cache_dir=None) -> dict:
    """Table 2 with both models.

    Parameters
    ----------
    out : path-like, optional
        Directory for ``table2.csv``.
    quick : bool
        40 cycles, the last 20 analysed (indicative near resonance).
    executor, cache_dir
        Passed to :func:`pymoorfem.studies.batch.run_batch`.

    Returns
    -------
    dict
        ``{"fp": [Hz], "fem": [-], "ana": [-], "ratio": [ANA/FEM], "paper": {"fem", "ana", "ratio"}}``.
    """
    cycles, window = (40, 20) if quick else (200, 100)
    base = {"cycles": cycles, "window_cycles": window, "ramp_cycles": 10, "amplitude": 0.1,
            "prestretch": 0.01}
    points = [dict(base, model=m, frequency=f) for m in ("fem", "ana") for f in FREQUENCIES]
    t0 = time.perf_counter()
    res = run_batch(_dispatch, points, executor=executor, cache_dir=cache_dir, progress=False, max_workers=2)
    n = len(FREQUENCIES)
    fem = [r["e1_2fp"] for r in res[:n]]
    ana = [r["e1_2fp"] for r in res[n:]]
    result = {"fp": list(FREQUENCIES), "fem": fem, "ana": ana,
              "ratio": [a / f for a, f in zip(ana, fem)], "paper": dict(PAPER)}
    logger.info("Table 2 in %.1f s", time.perf_counter() - t0)
    if out is not None:
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        f1 = linear_frequency(1, 0.01)
        with (out / "table2.csv").open("w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["f_p_Hz", "f_p_over_f1", "fem", "ana", "ana_over_fem", "paper_fem", "paper_ana",
                        "paper_ana_over_fem", "fem_over_paper_fem", "ana_over_paper_ana"])
            for i, f in enumerate(FREQUENCIES):
                w.writerow([f, f / f1, fem[i], ana[i], result["ratio"][i], PAPER["fem"][i], PAPER["ana"][i],
                            PAPER["ratio"][i], fem[i] / PAPER["fem"][i], ana[i] / PAPER["ana"][i]])
    return result


def mode_study(frequencies=(0.6, 0.8), modes=((5, 5), (5, 3), (5, 10), (8, 8))) -> list:
    """E1(2 f_p) at the fairlead of GNL-ANA for several (M, N), 200 cycles (Δt ≤ 5 ms, RK4).

    Returns a list of dicts ``{"M", "N", "f_p", "e1_2fp"}``.
    """
    rows = []
    for m, n in modes:
        rom = TautLineROM(TautLineParameters(), m, n)
        for fp in frequencies:
            spc = 100 * math.ceil(1.0 / (fp * 0.005) / 100)
            dt = 1.0 / (spc * fp)
            res = rom.simulate(FairleadExcitation(0.1, fp, 10), 200 / fp, dt=dt)
            e1 = res.principal_strain([rom.params.length])[-100 * spc:, 0]
            rows.append({"M": m, "N": n, "f_p": fp, "e1_2fp": amplitude_at(e1, dt, 2 * fp)})
    return rows


def _fem_dt_point(frequency: float, steps_per_cycle: int, cycles: int, window_cycles: int) -> dict:
    r = taut_fem.strain_point(frequency, cycles=cycles, window_cycles=window_cycles,
                              steps_per_cycle=steps_per_cycle, probes=(1.0,), series_cycles=0)
    return {"e1_2fp": r["e1_2fp"][0], "wall_time": r["wall_time"]}


def time_step_study(frequencies=FREQUENCIES, steps_per_cycle=(100, 200, 400), cycles: int = 100,
                    window_cycles: int = 50, executor: str = "process", cache_dir=None) -> list:
    """GNL-FEM E1(2 f_p) at the fairlead against the time step Δt = 1/(S f_p), S ∈ ``steps_per_cycle``.

    100 cycles, the last 50 analysed (within 0.5 % of 200/100 at the paper's step).  The last entry of
    each row is the Richardson extrapolation of the two finest steps for a second-order scheme,
    e(S_max) + (e(S_max) − e(S_max/2))/3.

    Returns a list of dicts ``{"f_p", "steps_per_cycle": [...], "e1_2fp": [...], "extrapolated"}``.
    """
    pts = [{"frequency": f, "steps_per_cycle": s, "cycles": cycles, "window_cycles": window_cycles}
           for f in frequencies for s in steps_per_cycle]
    res = run_batch(_fem_dt_point, pts, executor=executor, cache_dir=cache_dir, progress=False, max_workers=2)
    rows = []
    k = len(steps_per_cycle)
    for i, f in enumerate(frequencies):
        e = [r["e1_2fp"] for r in res[i * k:(i + 1) * k]]
        rows.append({"f_p": f, "steps_per_cycle": list(steps_per_cycle), "e1_2fp": e,
                     "extrapolated": e[-1] + (e[-1] - e[-2]) / 3.0 if k > 1 else e[-1]})
    return rows


def benchmark(frequency: float = 0.6, cycles: int = 200, repeats: int = 3) -> dict:
    """Wall time of the same 200-cycle Table 2 case in GNL-FEM and GNL-ANA (M = N = 5), one process.

    GNL-FEM: 100 quadratic elements, Δt = 1/(100 f_p), generalised-α, E1 at the fairlead every step.
    GNL-ANA: RK4 (compiled loop) at the paper's Δt ≈ 1e-3 s, and at Δt = 1/(100 f_p), the FEM's step
    (E1(2 f_p) changes by < 2e-4 relative; the RK4 stability limit of the 5th axial mode, ≈ 21 Hz, is
    Δt ≈ 0.02 s), E1 at the fairlead every step.  Both are compiled before timing; each time is the
    best of ``repeats`` runs (the machine is shared: the best run is the least disturbed).

    Returns
    -------
    dict
        ``fem_s``, ``ana_paper_dt_s``, ``ana_fem_dt_s`` [s] (best of ``repeats``), all runs
        (``*_runs_s``), the speed ratios ``speedup_paper_dt`` and ``speedup_fem_dt`` and the E1(2 f_p)
        of each.
    """
    taut_fem.strain_point(frequency, cycles=2, window_cycles=1, ramp_cycles=1, probes=(1.0,))
    runs = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fem = taut_fem.strain_point(frequency, cycles=cycles, window_cycles=cycles // 2, probes=(1.0,))
        runs.append(time.perf_counter() - t0)
    fem_s = min(runs)
    rom = TautLineROM(TautLineParameters(), 5, 5)
    ex = FairleadExcitation(0.1, frequency, 10)
    out = {"frequency": frequency, "cycles": cycles, "fem_s": fem_s, "fem_runs_s": runs,
           "fem_e1_2fp": fem["e1_2fp"][0], "fem_newton_per_step": fem["newton_per_step"]}
    for tag, spc in (("paper_dt", taut_ana._step(frequency)[1]), ("fem_dt", 100)):
        dt = 1.0 / (spc * frequency)
        rom.simulate(ex, 2 / frequency, dt=dt)
        runs = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            res = rom.simulate(ex, cycles / frequency, dt=dt)
            e1 = res.principal_strain([rom.params.length])[:, 0]
            runs.append(time.perf_counter() - t0)
        out[f"ana_{tag}_s"] = min(runs)
        out[f"ana_{tag}_runs_s"] = runs
        out[f"ana_{tag}_dt"] = dt
        out[f"ana_{tag}_e1_2fp"] = amplitude_at(e1[-spc * (cycles // 2):], dt, 2 * frequency)
        out[f"speedup_{tag}"] = fem_s / min(runs)
    return out


if __name__ == "__main__":  # pragma: no cover
    import json

    logging.basicConfig(level=logging.INFO)
    print(json.dumps(run(out="table2_out"), indent=1))
    print(json.dumps(benchmark(), indent=1))
