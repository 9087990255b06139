"""GNL-ANA on the taut vertical line: the data of the paper's Figs. 12, 13 and Table 2.

Setting (paper §4.3): Table 1 line, ε0 = 0.01, a_p = 0.1 m, RK4 with Δt ≈ 1e-3 s, 200 excitation
cycles of which the first 10 ramp the amplitude up linearly, spectra of the last 100 cycles.

* Fig. 12: u and E1 at r = 0.9 L0 for f_p = 0.6 Hz with M = N ∈ {1, 2, 3, 5};
* Fig. 13 and Table 2: E1 at the fairlead r = L0 for f_p ∈ {0.2, 0.4, 0.6, 0.8} Hz, M = N = 5;
  Table 2 is the amplitude of E1 at 2 f_p;
* Fig. 16 (energy rates along the line) is :mod:`pymoorfem.studies.reproduce.energy`.

Spectra
-------
Single-sided amplitude, rectangular window over exactly the last 100 cycles.  To make the
window an integer number of cycles *and* of samples, the step is set to
``Δt = 1/(f_p · S)`` with S = 10·round(1/(10 f_p Δt0)) steps per cycle (Δt0 = 1e-3 s; Δt differs
from 1e-3 s by at most 0.2 %: 0.998e-3 s for 0.6 Hz) and every 10th step is kept, so 2 f_p
falls exactly on a bin and no harmonic of f_p leaks.

``quick=True`` runs 40 cycles and analyses the last 20: the Table 2 numbers then carry the
undamped part of the transient and are indicative only.
"""
from __future__ import annotations

import logging
import time
from pathlib import Path

import numpy as np

from ...rom import FairleadExcitation, TautLineParameters, TautLineROM
from ..batch import run_batch
from .probes import probe_spectra, write_csv

__all__ = ["run", "strain_point", "time_step", "PAPER_TABLE2"]

logger = logging.getLogger(__name__)

#: Paper's Table 2: f_p [Hz] -> (GNL-FEM, GNL-ANA M = N = 5) amplitude of E1 at 2 f_p, r = L0.
PAPER_TABLE2 = {0.2: (2.94e-7, 3.04e-7), 0.4: (3.66e-5, 3.90e-5), 0.6: (2.75e-6, 2.51e-6),
                0.8: (4.09e-5, 3.57e-5)}

_SAVE_EVERY = 10


def time_step(frequency: float, dt0: float = 1e-3) -> tuple[float, int]:
    """Time step [s] near ``dt0`` and steps per cycle (a multiple of the save stride), so that a
    window of whole cycles holds whole output samples (see the module docstring)."""
    steps = _SAVE_EVERY * max(1, int(round(1.0 / (frequency * dt0 * _SAVE_EVERY))))
    return 1.0 / (frequency * steps), steps


def strain_point(frequency: float, n_modes: int = 5, amplitude: float = 0.1,
                 prestretch: float = 0.01, cycles: int = 200, window_cycles: int = 100,
                 ramp_cycles: int = 10, probes=(1.0, 0.9), series_cycles: int = 2) -> dict:
    """One GNL-ANA run: spectra of E1 and u at ``probes`` (fractions of L0) over the last cycles.

    Parameters
    ----------
    frequency : float
        f_p [Hz].
    n_modes : int
        M = N.
    amplitude, prestretch : float
        a_p [m] and ε0 [-].
    cycles, window_cycles, ramp_cycles : int
        Total, analysed (last) and ramp cycles.
    probes : sequence of float
        Positions r/L0 of the monitored points.
    series_cycles : int
        Cycles of the time series kept in the result (the last ones).

    Returns
    -------
    dict (JSON-ready)
        ``e1_2fp`` (amplitude of E1 at 2 f_p per probe), ``spectra`` (f ≤ 4 Hz), ``series``,
        ``dt``, ``wall_time`` [s] (:func:`.probes.probe_spectra`).
    """
    params = TautLineParameters(prestretch=prestretch)
    rom = TautLineROM(params, n_modes, n_modes)
    dt, steps = time_step(frequency)
    excitation = FairleadExcitation(amplitude=amplitude, frequency=frequency,
                                    ramp_cycles=ramp_cycles)
    t0 = time.perf_counter()
    res = rom.simulate(excitation, cycles / frequency, dt=dt, save_every=_SAVE_EVERY)
    wall = time.perf_counter() - t0
    per_cycle = steps // _SAVE_EVERY
    z = np.asarray(probes, dtype=float) * params.length
    u, _ = res.displacement(z)
    dt_out = dt * _SAVE_EVERY
    n_ser = per_cycle * series_cycles
    rec = probe_spectra(res.principal_strain(z), u, probes, dt_out, per_cycle * window_cycles, n_ser,
                        2 * window_cycles)
    return {"frequency": frequency, "n_modes": n_modes, "dt": dt, "dt_out": dt_out,
            "wall_time": wall, "probes": list(probes), "e1_2fp": rec["e1_2fp"], "spectra": rec["spectra"],
            "series": {"t": res.t[res.t.size - n_ser:].tolist(), **rec["series"]}}


def _write_outputs(out: Path, result: dict, fig12: list, fig13: list) -> None:
    out.mkdir(parents=True, exist_ok=True)
    write_csv(out / "table2_gnl_ana.csv",
              ["f_p_Hz", "f_p_over_f1", "E1_2fp_ana", "paper_fem", "paper_ana", "ratio_to_paper_ana",
               "ratio_to_paper_fem"],
              [[r["f_p"], r["f_p_over_f1"], r["E1_2fp"], r["paper_fem"], r["paper_ana"],
                r["ratio_to_paper_ana"], r["ratio_to_paper_fem"]] for r in result["table2"]])
    for tag, runs, probe in (("fig12", fig12, "0.9"), ("fig13", fig13, "1")):
        for r in runs:
            name = f"{tag}_fp{r['frequency']:g}_M{r['n_modes']}"
            s = r["series"]
            write_csv(out / f"{name}_series.csv", ["t_s", "u_m", "E1"],
                      zip(s["t"], s[f"u@{probe}"], s[f"E1@{probe}"]))
            sp = r["spectra"][probe]
            write_csv(out / f"{name}_spectrum.csv", ["f_Hz", "u_amp_m", "E1_amp"],
                      zip(sp["f"], sp["u"], sp["E1"]))
    _plot(out, fig12, fig13)


def _plot(out: Path, fig12: list, fig13: list) -> None:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:  # matplotlib is optional
        logger.info("matplotlib not available: CSV only")
        return
    f1 = TautLineParameters().string_frequency(1)
    for tag, runs, probe, label in (("fig12", fig12, "0.9", "M = N = {}"),
                                    ("fig13", fig13, "1", "f_p = {:g} Hz")):
        fig, axes = plt.subplots(2, 2 if tag == "fig12" else 1, figsize=(10, 6), squeeze=False)
        for r in runs:
            lab = label.format(r["n_modes"] if tag == "fig12" else r["frequency"])
            s, sp = r["series"], r["spectra"][probe]
            t = np.asarray(s["t"])
            f = np.asarray(sp["f"]) / f1
            if tag == "fig12":
                axes[0, 0].plot(t, s[f"u@{probe}"], label=lab)
                axes[0, 1].plot(t, s[f"E1@{probe}"], label=lab)
                axes[1, 0].semilogy(f[1:], np.asarray(sp["u"])[1:], label=lab)
                axes[1, 1].semilogy(f[1:], np.asarray(sp["E1"])[1:], label=lab)
            else:
                axes[0, 0].plot(t * r["frequency"], s[f"E1@{probe}"], label=lab)
                axes[1, 0].semilogy(f[1:], np.asarray(sp["E1"])[1:], label=lab)
        for ax in axes.flat:
            ax.legend(fontsize=7)
        axes[-1, 0].set_xlabel("f / f1")
        fig.tight_layout()
        fig.savefig(out / f"{tag}.png", dpi=120)
        plt.close(fig)


def run(out=None, quick: bool = False, *, executor: str = "serial", cache_dir=None) -> dict:
    """Compute Table 2 (GNL-ANA column) and the data of Figs. 12 and 13.

    Parameters
    ----------
    out : path-like, optional
        Directory for CSV files (and PNGs when matplotlib imports).
    quick : bool
        40 cycles (last 20 analysed): finishes in seconds.
    executor : str
        Passed to :func:`pymoorfem.studies.batch.run_batch` ("serial", "process" or "dask").
    cache_dir : path-like, optional
        Per-run cache of the sweep (resumable).

    Returns
    -------
    dict
        ``table2`` (rows with f_p, f_p/f1, E1_2fp and the paper's values), ``fig12``, ``fig13``
        (per run: spectra up to 4 Hz and the last two cycles) and ``settings``.
    """
    cycles, window = (40, 20) if quick else (200, 100)
    base = {"cycles": cycles, "window_cycles": window, "ramp_cycles": 10, "amplitude": 0.1,
            "prestretch": 0.01}
    freqs = sorted(PAPER_TABLE2)
    points = [dict(base, frequency=f, n_modes=5) for f in freqs]
    points += [dict(base, frequency=0.6, n_modes=m) for m in (1, 2, 3)]
    t0 = time.perf_counter()
    runs = run_batch(strain_point, points, executor=executor, cache_dir=cache_dir,
                     progress=False)
    fig13 = runs[:len(freqs)]
    fig12 = [r for r in runs if r["frequency"] == 0.6 and r["n_modes"] != 5] + \
        [r for r in fig13 if r["frequency"] == 0.6]
    fig12.sort(key=lambda r: r["n_modes"])
    f1 = TautLineParameters().string_frequency(1)
    table = []
    for r in fig13:
        fem, ana = PAPER_TABLE2[r["frequency"]]
        val = r["e1_2fp"][r["probes"].index(1.0)]
        table.append({"f_p": r["frequency"], "f_p_over_f1": r["frequency"] / f1, "E1_2fp": val,
                      "paper_fem": fem, "paper_ana": ana, "ratio_to_paper_ana": val / ana,
                      "ratio_to_paper_fem": val / fem, "wall_time_s": r["wall_time"]})
        logger.info("Table 2, f_p = %.1f Hz: E1(2f_p) = %.3e (paper ANA %.2e, FEM %.2e)",
                    r["frequency"], val, ana, fem)
    result = {"table2": table, "fig12": fig12, "fig13": fig13,
              "settings": dict(base, quick=quick, dt_nominal=1e-3, window="rectangular",
                               wall_time_s=time.perf_counter() - t0)}
    if out is not None:
        _write_outputs(Path(out), result, fig12, fig13)
    return result


if __name__ == "__main__":  # pragma: no cover
    logging.basicConfig(level=logging.INFO)
    res = run(out="taut_ana_out", quick=False)
    for row in res["table2"]:
        print(f"{row['f_p']:.1f} Hz  {row['E1_2fp']:.3e}  paper ANA {row['paper_ana']:.2e}  "
              f"ratio {row['ratio_to_paper_ana']:.3f}  vs FEM {row['ratio_to_paper_fem']:.3f}")
