"""GNL-ANA on the taut vertical line: the data of the paper's Figs. 12, 13, 16 and Table 2.

Setting (paper §4.3): Table 1 line, ε0 = 0.01, a_p = 0.1 m, RK4 with Δt ≈ 1e-3 s, 200 excitation
cycles of which the first 10 ramp the amplitude up linearly, spectra of the last 100 cycles.

* Fig. 12: u and E1 at r = 0.9 L0 for f_p = 0.6 Hz with M = N ∈ {1, 2, 3, 5};
* Fig. 13 and Table 2: E1 at the fairlead r = L0 for f_p ∈ {0.2, 0.4, 0.6, 0.8} Hz, M = N = 5;
  Table 2 is the amplitude of E1 at 2 f_p;
* Fig. 16: kinetic and strain energy rates along the line, a_p = 0.8 m, f_p/f1 ∈ {1, 2, 3}
  (f1 from Eq. 53), over the last two of ``fig16_cycles`` cycles.

Spectra
-------
Single-sided amplitude, rectangular window over exactly the last 100 cycles.  To make the
window an integer number of cycles *and* of samples, the step is set to
``Δt = 1/(f_p · S)`` with S = 10·round(1/(10 f_p Δt0)) steps per cycle (Δt0 = 1e-3 s; Δt differs
from 1e-3 s by at most 0.2 %: 0.998e-3 s for 0.6 Hz) and every 10th step is kept, so 2 f_p
falls exactly on a bin and no harmonic of f_p leaks.

``quick=True`` runs 40 cycles and analyses the last 20 (it skips Fig. 16): the
Table 2 numbers then carry the undamped part of the transient and are indicative only.
"""
from __future__ import annotations

import csv
import logging
import time
from pathlib import Path

import numpy as np

from ...rom import (FairleadExcitation, TautLineParameters, TautLineResult, TautLineROM,
                   amplitude_spectrum)
from ..sweeps import run_sweep

__all__ = ["run", "strain_point", "energy_rate_point", "PAPER_TABLE2"]

logger = logging.getLogger(__name__)

#: Paper's Table 2: f_p [Hz] -> (GNL-FEM, GNL-ANA M = N = 5) amplitude of E1 at 2 f_p, r = L0.
PAPER_TABLE2 = {0.2: (2.94e-7, 3.04e-7), 0.4: (3.66e-5, 3.90e-5), 0.6: (2.75e-6, 2.51e-6),
                0.8: (4.09e-5, 3.57e-5)}

_SAVE_EVERY = 10
_F_MAX_SPECTRUM = 4.0  # Hz kept in the returned spectra


def _step(frequency: float, dt0: float = 1e-3) -> tuple[float, int]:
    """Time step [s] and steps per cycle (a multiple of the save stride), see module docstring."""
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
        ``dt``, ``wall_time`` [s].
    """
    params = TautLineParameters(prestretch=prestretch)
    rom = TautLineROM(params, n_modes, n_modes)
    dt, steps = _step(frequency)
    excitation = FairleadExcitation(amplitude=amplitude, frequency=frequency,
                                    ramp_cycles=ramp_cycles)
    t0 = time.perf_counter()
    res = rom.simulate(excitation, cycles / frequency, dt=dt, save_every=_SAVE_EVERY)
    wall = time.perf_counter() - t0
    per_cycle = steps // _SAVE_EVERY
    z = np.asarray(probes, dtype=float) * params.length
    e1 = res.principal_strain(z)
    u, _ = res.displacement(z)
    n_win = per_cycle * window_cycles
    n_ser = per_cycle * series_cycles
    dt_out = dt * _SAVE_EVERY
    k2 = 2 * window_cycles  # bin of 2 f_p
    out = {"frequency": frequency, "n_modes": n_modes, "dt": dt, "dt_out": dt_out,
           "wall_time": wall, "probes": list(probes), "e1_2fp": [], "spectra": {},
           "series": {"t": res.t[-n_ser:].tolist()}}
    for i, zr in enumerate(probes):
        freq, a_e1 = amplitude_spectrum(e1[-n_win:, i], dt_out)
        _, a_u = amplitude_spectrum(u[-n_win:, i], dt_out)
        out["e1_2fp"].append(float(a_e1[k2]))
        keep = freq <= _F_MAX_SPECTRUM
        out["spectra"][f"{zr:g}"] = {"f": freq[keep].tolist(), "E1": a_e1[keep].tolist(),
                                     "u": a_u[keep].tolist()}
        out["series"][f"E1@{zr:g}"] = e1[-n_ser:, i].tolist()
        out["series"][f"u@{zr:g}"] = u[-n_ser:, i].tolist()
    return out


def energy_rate_point(frequency_ratio: float, amplitude: float = 0.8, prestretch: float = 0.01,
                      n_modes: int = 5, cycles: int = 30, ramp_cycles: int = 10,
                      last_cycles: int = 2, n_z: int = 51, samples_per_cycle: int = 50) -> dict:
    """Fig. 16: kinetic and strain energy rates [W/m] along the line over the last cycles.

    ``frequency_ratio`` is f_p/f1 with f1 from Eq. (53).  Returns the grid (t [s], Z/L0) and the
    two rate fields as nested lists (rows: time).
    """
    params = TautLineParameters(prestretch=prestretch)
    f_p = frequency_ratio * params.string_frequency(1)
    rom = TautLineROM(params, n_modes, n_modes)
    dt, steps = _step(f_p)
    stride = max(1, steps // samples_per_cycle)
    excitation = FairleadExcitation(amplitude=amplitude, frequency=f_p, ramp_cycles=ramp_cycles)
    res = rom.simulate(excitation, cycles / f_p, dt=dt, save_every=stride)
    keep = res.t >= res.t[-1] - last_cycles / f_p - 1e-12
    tail = TautLineResult(model=rom, excitation=excitation, t=res.t[keep], q=res.q[keep],
                          qdot=res.qdot[keep], lift=res.lift[keep])
    zr = np.linspace(0.0, 1.0, n_z)
    kin_rate, pot_rate = tail.energy_rates(zr * params.length)
    return {"frequency_ratio": frequency_ratio, "f_p": f_p, "t": tail.t.tolist(),
            "z_over_L0": zr.tolist(), "kinetic_rate": kin_rate.tolist(),
            "strain_rate": pot_rate.tolist()}


def _write_csv(path: Path, header, rows) -> None:
    with path.open("w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(header)
        writer.writerows(rows)


def _write_outputs(out: Path, result: dict, fig12: list, fig13: list, fig16: list) -> None:
    out.mkdir(parents=True, exist_ok=True)
    _write_csv(out / "table2_gnl_ana.csv",
               ["f_p_Hz", "f_p_over_f1", "E1_2fp_ana", "paper_fem", "paper_ana", "ratio_to_paper_ana",
                "ratio_to_paper_fem"],
               [[r["f_p"], r["f_p_over_f1"], r["E1_2fp"], r["paper_fem"], r["paper_ana"],
                 r["ratio_to_paper_ana"], r["ratio_to_paper_fem"]] for r in result["table2"]])
    for tag, runs, probe in (("fig12", fig12, "0.9"), ("fig13", fig13, "1")):
        for r in runs:
            name = f"{tag}_fp{r['frequency']:g}_M{r['n_modes']}"
            s = r["series"]
            _write_csv(out / f"{name}_series.csv", ["t_s", "u_m", "E1"],
                       zip(s["t"], s[f"u@{probe}"], s[f"E1@{probe}"]))
            sp = r["spectra"][probe]
            _write_csv(out / f"{name}_spectrum.csv", ["f_Hz", "u_amp_m", "E1_amp"],
                       zip(sp["f"], sp["u"], sp["E1"]))
    for r in fig16:
        name = out / f"fig16_ratio{r['frequency_ratio']:g}"
        np.savetxt(f"{name}_kinetic_rate.csv", np.asarray(r["kinetic_rate"]), delimiter=",",
                   header="rows: t (see _t.csv); columns: Z/L0 (see _z.csv) [W/m]")
        np.savetxt(f"{name}_strain_rate.csv", np.asarray(r["strain_rate"]), delimiter=",",
                   header="rows: t; columns: Z/L0 [W/m]")
        np.savetxt(f"{name}_t.csv", np.asarray(r["t"]), delimiter=",")
        np.savetxt(f"{name}_z.csv", np.asarray(r["z_over_L0"]), delimiter=",")
    _plot(out, fig12, fig13, fig16)


def _plot(out: Path, fig12: list, fig13: list, fig16: list) -> None:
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
    if fig16:
        fig, axes = plt.subplots(2, len(fig16), figsize=(4 * len(fig16), 6), squeeze=False)
        for c, r in enumerate(fig16):
            t = (np.asarray(r["t"]) - r["t"][0]) * r["f_p"]
            for row, key in enumerate(("kinetic_rate", "strain_rate")):
                ax = axes[row, c]
                pc = ax.pcolormesh(r["z_over_L0"], t, np.asarray(r[key]), shading="auto",
                                   cmap="RdBu_r")
                fig.colorbar(pc, ax=ax)
                ax.set_title(f"{key}, f_p/f1 = {r['frequency_ratio']:g}", fontsize=8)
                ax.set_xlabel("Z / L0")
                ax.set_ylabel("t f_p (last cycles)")
        fig.tight_layout()
        fig.savefig(out / "fig16.png", dpi=120)
        plt.close(fig)


def run(out=None, quick: bool = False, *, executor: str = "serial", cache_dir=None) -> dict:
    """Compute Table 2 (GNL-ANA column) and the data of Figs. 12, 13 and 16.

    Parameters
    ----------
    out : path-like, optional
        Directory for CSV files (and PNGs when matplotlib imports).
    quick : bool
        40 cycles (last 20 analysed), no Fig. 16: finishes in seconds.
    executor : str
        Passed to :func:`pymoorfem.studies.sweeps.run_sweep` ("serial", "process" or "dask").
    cache_dir : path-like, optional
        Per-run cache of the sweep (resumable).

    Returns
    -------
    dict
        ``table2`` (rows with f_p, f_p/f1, E1_2fp and the paper's values), ``fig12``, ``fig13``
        (per run: spectra up to 4 Hz and the last two cycles), ``fig16`` and ``settings``.
    """
    cycles, window = (40, 20) if quick else (200, 100)
    base = {"cycles": cycles, "window_cycles": window, "ramp_cycles": 10, "amplitude": 0.1,
            "prestretch": 0.01}
    freqs = sorted(PAPER_TABLE2)
    points = [dict(base, frequency=f, n_modes=5) for f in freqs]
    points += [dict(base, frequency=0.6, n_modes=m) for m in (1, 2, 3)]
    t0 = time.perf_counter()
    runs = run_sweep(strain_point, points, executor=executor, cache_dir=cache_dir,
                     progress=False)
    fig13 = runs[:len(freqs)]
    fig12 = [r for r in runs if r["frequency"] == 0.6 and r["n_modes"] != 5] + \
        [r for r in fig13 if r["frequency"] == 0.6]
    fig12.sort(key=lambda r: r["n_modes"])
    fig16 = [] if quick else run_sweep(
        energy_rate_point, [{"frequency_ratio": x} for x in (1.0, 2.0, 3.0)],
        executor=executor, cache_dir=cache_dir, progress=False)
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
    result = {"table2": table, "fig12": fig12, "fig13": fig13, "fig16": fig16,
              "settings": dict(base, quick=quick, dt_nominal=1e-3, window="rectangular",
                               wall_time_s=time.perf_counter() - t0)}
    if out is not None:
        _write_outputs(Path(out), result, fig12, fig13, fig16)
    return result


if __name__ == "__main__":  # pragma: no cover
    logging.basicConfig(level=logging.INFO)
    res = run(out="taut_ana_out", quick=False)
    for row in res["table2"]:
        print(f"{row['f_p']:.1f} Hz  {row['E1_2fp']:.3e}  paper ANA {row['paper_ana']:.2e}  "
              f"ratio {row['ratio_to_paper_ana']:.3f}  vs FEM {row['ratio_to_paper_fem']:.3f}")
