"""Kinetic and potential energy rates along the taut line with GNL-ANA: the paper's Fig. 16 (§4.3.4).

ε0 = 0.01, a_p = 0.8 m, f_p/f1 ∈ {1, 2, 3} (f1 from Eq. 53), M = N = 5, RK4 with Δt ≈ 1e-3 s (as
:mod:`pymoorfem.studies.reproduce.taut_ana`), C_d = 0.01, ``cycles`` = 60 (10 of ramp: the sweep shows a steady
state by cycle 40 at the resonance peaks), the last ``last_cycles`` = 2 shown.

Per unit reference length (:class:`pymoorfem.rom.TautLineResult`):

* kinetic energy density k = ½ρ0A(u̇² + ẇ²) [J/m], its rate k̇ = ρ0A(u̇ü + ẇẅ) [W/m];
* potential (strain) energy density π = ½ EA E1² [J/m] (SVK, E1 of Eq. 55), π̇ = EA E1 Ė1 [W/m].

Hotspots
--------
The paper calls hotspots the places where both rates peak at the same time.  Here, with
k̂ = |k̇|/max|k̇| and π̂ = |π̇|/max|π̇| over the shown window (t, Z), the simultaneity index is
H(Z) = max_t min(k̂, π̂) ∈ [0, 1], and the hotspot intervals are the Z ranges where H ≥ ``threshold``
(0.5 by default).  The paper reports (0.25, 0.75) L0, (0.25, 0.50) L0 and (0.50, 0.75) L0 for
f_p/f1 = 1, 2, 3.

Consistency check
-----------------
For every Z of the grid, ∫ k̇ dt and ∫ π̇ dt over the window (composite Simpson on every RK4 step)
are compared with the change of k and π; ``check`` holds the largest mismatch relative to the largest
change, for both.
"""
from __future__ import annotations

import csv
import logging
from pathlib import Path

import numpy as np
from scipy.integrate import simpson

from ...rom import FairleadExcitation, TautLineParameters, TautLineResult, TautLineROM
from ..batch import run_batch
from .taut_ana import time_step

__all__ = ["run", "energy_point", "hotspots", "PAPER_HOTSPOTS"]

logger = logging.getLogger(__name__)

#: Hotspot intervals Z/L0 of the paper (§4.3.4) per f_p/f1.
PAPER_HOTSPOTS = {1.0: (0.25, 0.75), 2.0: (0.25, 0.50), 3.0: (0.50, 0.75)}


def hotspots(z, kinetic_rate, strain_rate, threshold: float = 0.5):
    """Simultaneity index H(Z) and the Z intervals where H ≥ ``threshold`` (see module docstring).

    Parameters
    ----------
    z : array (nz,)
        Positions (any unit; the intervals come out in it).
    kinetic_rate, strain_rate : arrays (nt, nz)
        Rates [W/m].

    Returns
    -------
    H : ndarray (nz,)
    intervals : list of (z_start, z_end)
    """
    z = np.asarray(z, dtype=float)
    k = np.abs(np.asarray(kinetic_rate, dtype=float))
    p = np.abs(np.asarray(strain_rate, dtype=float))
    h = np.max(np.minimum(k / k.max(), p / p.max()), axis=0)
    on = h >= threshold
    intervals = []
    i = 0
    while i < len(z):
        if on[i]:
            j = i
            while j + 1 < len(z) and on[j + 1]:
                j += 1
            intervals.append((float(z[i]), float(z[j])))
            i = j + 1
        else:
            i += 1
    return h, intervals


def energy_point(frequency_ratio: float, amplitude: float = 0.8, prestretch: float = 0.01,
                 n_modes: int = 5, cycles: int = 60, ramp_cycles: int = 10, last_cycles: int = 2,
                 n_z: int = 101, samples_per_cycle: int = 100, threshold: float = 0.5) -> dict:
    """Fig. 16 for one f_p/f1: energy rates along the line over the last cycles, hotspots, check.

    Parameters
    ----------
    frequency_ratio : float
        f_p/f1, f1 from Eq. (53).
    amplitude, prestretch : float
        a_p [m], ε0 [-].
    n_modes : int
        M = N.
    cycles, ramp_cycles, last_cycles : int
        Total, ramp and shown cycles.
    n_z : int
        Points of the uniform Z grid on [0, L0].
    samples_per_cycle : int
        Time samples per cycle in the returned fields (the check uses every RK4 step).
    threshold : float
        Hotspot threshold on H(Z).

    Returns
    -------
    dict (JSON-ready)
        ``t`` [s], ``z_over_L0``, ``kinetic_rate`` and ``strain_rate`` (rows: t) [W/m], ``H``,
        ``hotspots`` (intervals in Z/L0), ``check`` and the run settings.
    """
    params = TautLineParameters(prestretch=prestretch)
    f_p = frequency_ratio * params.string_frequency(1)
    rom = TautLineROM(params, n_modes, n_modes)
    dt, steps = time_step(f_p)
    ex = FairleadExcitation(amplitude=amplitude, frequency=f_p, ramp_cycles=ramp_cycles)
    res = rom.simulate(ex, cycles / f_p, dt=dt, save_every=1)
    n_tail = last_cycles * steps + 1
    tail = TautLineResult(model=rom, excitation=ex, t=res.t[-n_tail:], q=res.q[-n_tail:],
                          qdot=res.qdot[-n_tail:], lift=res.lift[-n_tail:])
    zr = np.linspace(0.0, 1.0, n_z)
    z = zr * params.length
    kin_rate, pot_rate = tail.energy_rates(z)
    kin, pot = tail.energy_densities(z)
    check = {}
    for name, rate, dens in (("kinetic", kin_rate, kin), ("strain", pot_rate, pot)):
        integral = simpson(rate, x=tail.t, axis=0)
        change = dens[-1] - dens[0]
        scale = float(np.max(np.abs(change)))
        check[name] = {"max_mismatch_over_max_change": float(np.max(np.abs(integral - change)) / scale),
                       "max_change_J_per_m": scale,
                       "line_integral_of_rate_J": float(np.trapezoid(integral, z)),
                       "line_energy_change_J": float(np.trapezoid(change, z))}
    stride = max(1, steps // samples_per_cycle)
    h, intervals = hotspots(zr, kin_rate, pot_rate, threshold)
    return {"frequency_ratio": frequency_ratio, "f_p": f_p, "amplitude": amplitude, "prestretch": prestretch,
            "dt": dt, "cycles": cycles, "last_cycles": last_cycles,
            "t": tail.t[::stride].tolist(), "z_over_L0": zr.tolist(),
            "kinetic_rate": kin_rate[::stride].tolist(), "strain_rate": pot_rate[::stride].tolist(),
            "H": h.tolist(), "threshold": threshold, "hotspots": intervals, "check": check}


def _plot(out: Path, runs: list) -> None:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:  # matplotlib is optional
        return
    fig, axes = plt.subplots(3, len(runs), figsize=(4.5 * len(runs), 9), squeeze=False,
                             gridspec_kw={"height_ratios": [3, 3, 1.3]})
    for c, r in enumerate(runs):
        tt = (np.asarray(r["t"]) - r["t"][0]) * r["f_p"]
        for row, (key, lab) in enumerate((("kinetic_rate", "kinetic energy rate [W/m]"),
                                          ("strain_rate", "potential energy rate [W/m]"))):
            ax = axes[row, c]
            f = np.asarray(r[key])
            lim = float(np.max(np.abs(f)))
            pc = ax.contourf(r["z_over_L0"], tt, f, levels=np.linspace(-lim, lim, 41), cmap="RdBu_r")
            fig.colorbar(pc, ax=ax)
            ax.set_title(f"f_p/f1 = {r['frequency_ratio']:g}: {lab}", fontsize=8)
            ax.set_ylabel("t·f_p (last cycles)")
            for a, b in r["hotspots"]:
                ax.axvspan(a, b, color="k", alpha=0.08)
        ax = axes[2, c]
        ax.plot(r["z_over_L0"], r["H"], "k-")
        ax.axhline(r["threshold"], color="r", lw=0.7, ls="--")
        pa = PAPER_HOTSPOTS.get(r["frequency_ratio"])
        if pa:
            ax.axvspan(*pa, color="g", alpha=0.15, label="paper")
            ax.legend(fontsize=7)
        ax.set_xlabel("Z / L0"); ax.set_ylabel("H(Z)"); ax.set_ylim(0, 1)
    fig.tight_layout()
    fig.savefig(out / "fig16.png", dpi=120)
    plt.close(fig)


def run(out=None, quick: bool = False, *, executor: str = "process", cache_dir=None) -> dict:
    """Fig. 16: energy-rate fields for f_p/f1 ∈ {1, 2, 3} and their hotspots.

    Parameters
    ----------
    out : path-like, optional
        Directory for the CSV files (``fig16_ratio{R}_kinetic_rate.csv`` …, ``fig16_hotspots.csv``)
        and ``fig16.png``.
    quick : bool
        20 cycles instead of 60 (not yet steady near resonance: indicative only).
    executor, cache_dir
        Passed to :func:`pymoorfem.studies.batch.run_batch`.

    Returns
    -------
    dict
        ``runs`` (per ratio: the fields, H(Z), hotspots, check), ``hotspots`` {ratio: intervals},
        ``paper_hotspots``.
    """
    cycles = 20 if quick else 60
    points = [{"frequency_ratio": x, "cycles": cycles} for x in (1.0, 2.0, 3.0)]
    runs = run_batch(energy_point, points, executor=executor, cache_dir=cache_dir, progress=False,
                     max_workers=2)
    result = {"runs": runs, "hotspots": {f"{r['frequency_ratio']:g}": r["hotspots"] for r in runs},
              "paper_hotspots": {f"{k:g}": list(v) for k, v in PAPER_HOTSPOTS.items()},
              "check": {f"{r['frequency_ratio']:g}": r["check"] for r in runs}}
    if out is not None:
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        for r in runs:
            name = out / f"fig16_ratio{r['frequency_ratio']:g}"
            header = "rows: t [s] (first column); columns: Z/L0 (first row) [W/m]"
            for key in ("kinetic_rate", "strain_rate"):
                grid = np.zeros((len(r["t"]) + 1, len(r["z_over_L0"]) + 1))
                grid[0, 0] = np.nan
                grid[0, 1:] = r["z_over_L0"]
                grid[1:, 0] = r["t"]
                grid[1:, 1:] = r[key]
                np.savetxt(f"{name}_{key}.csv", grid, delimiter=",", header=header)
            np.savetxt(f"{name}_H.csv", np.column_stack([r["z_over_L0"], r["H"]]), delimiter=",",
                       header="Z/L0, H (simultaneity index)")
        with (out / "fig16_hotspots.csv").open("w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["f_p_over_f1", "z_start_over_L0", "z_end_over_L0", "paper_start", "paper_end"])
            for r in runs:
                pa = PAPER_HOTSPOTS.get(r["frequency_ratio"], ("", ""))
                for a, b in r["hotspots"] or [("", "")]:
                    w.writerow([r["frequency_ratio"], a, b, *pa])
        _plot(out, runs)
    return result


if __name__ == "__main__":  # pragma: no cover
    logging.basicConfig(level=logging.INFO)
    res = run(out="energy_out")
    print(res["hotspots"], res["check"])
