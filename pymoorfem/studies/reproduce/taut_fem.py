"""GNL-FEM on the taut vertical line: the paper's Figs. 9–11 and the GNL-FEM column of Table 2 (§4.3.1).

Setting (paper §4.3.1): Table 1 line (:func:`pymoorfem.studies.cases.taut_line`), ε0 = 0.01, body forces
neglected, 100 quadratic elements, fairlead u_FL = [a_p r(t) sin(2π f_p t), ε0 L0] (Eq. 34b) with
a_p = 0.1 m and a linear ramp r(t) over 10 cycles, Δt = 1/(100 f_p), generalised-α with ρ∞ = 0,
200 cycles, spectra over the last 100 cycles.

* Fig. 9: E1 at the fairlead r = L0 for f_p = 0.4 Hz, the whole record and its per-cycle envelope;
* Fig. 10: u and E1 at r = 0.9 L0 for f_p = 0.6 Hz (time series and spectra);
* Fig. 11: E1 at r = L0 for f_p ∈ {0.2, 0.4, 0.6, 0.8} Hz (time series and spectra);
  Table 2 (GNL-FEM column) is the amplitude of E1 at 2 f_p.

Principal strain
----------------
The reference line is straight, X = [0, 0, r], so |J| = 1 and the stretch is Λ = |x'(r)|; the
principal Green strain is E1 = (Λ² − 1)/2 = w' + ½(u'² + w'²) (Eq. 55).  x'(r) is the derivative of
the quadratic interpolation at r (at r = L0: the last element's end derivative), evaluated after
every step with a precomputed row of shape-function derivatives.

Damping (the same as GNL-ANA's, :mod:`pymoorfem.rom`)
------------------------------------------------------
"A small amount of dissipation … using drag forcing with C_d = 0.01" (§4.3.1): Morison drag on the
normal relative velocity, ½ ρ_w C_d d |v_n| v_n with ρ_w = 1025 kg/m³ and d = √(4A/π) = 0.1128 m,
**per unit reference length** (the paper's weak form, ``Cable(drag_on_stretched_length=False)``; the
library default is MoorDyn's per-stretched-length, 1 % more damping here), no axial drag.  In still
water the relative velocity is minus the absolute one.  GNL-ANA applies c_d |u̇| u̇ per unit reference
length to the absolute transverse velocity u̇ (lift included), which is the normal velocity up to
O(u'²) ≈ 1e-6.

Spectra
-------
Single-sided amplitude with a rectangular window over exactly the last ``window_cycles`` cycles
(:func:`pymoorfem.rom.amplitude_spectrum`): with an integer number of steps per cycle 2 f_p falls on
a bin and no harmonic of f_p leaks.

Time step
---------
Δt = 1/(100 f_p) is the paper's step; near resonance it is not converged: halving it twice moves
E1(2 f_p) by −5.9 % (0.4 Hz) and −6.5 % (0.8 Hz), by < 0.2 % at 0.2 and 0.6 Hz
(:func:`pymoorfem.studies.reproduce.table2.time_step_study`).

``quick=True`` runs 40 cycles and analyses the last 20: the numbers then carry a little of the
transient near resonance (±1.5 % at 0.4/0.8 Hz) and are indicative only.
"""
from __future__ import annotations

import logging
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..cases import TAUT, linear_frequency, taut_fairlead_motion, taut_line
from ...system.line import LineSolver
from ..batch import run_batch
from .probes import probe_spectra, write_csv

__all__ = ["run", "build_line", "strain_point", "FREQUENCIES"]

logger = logging.getLogger(__name__)

#: Excitation frequencies of Figs. 9–11 and Table 2 [Hz].
FREQUENCIES = (0.2, 0.4, 0.6, 0.8)
_FULL_STRIDE = 10       # decimation of the whole-record series (Fig. 9)


def build_line(frequency: float, amplitude: float = 0.1, prestretch: float = 0.01,
               ramp_cycles: float = 10.0, n_elements: int = 100, order: int = 2,
               cd: float = 0.01) -> LineSolver:
    """The Table 1 line with the moving fairlead and the paper's drag, in static equilibrium.

    Parameters
    ----------
    frequency : float
        f_p [Hz].
    amplitude : float
        a_p [m].
    prestretch : float
        ε0 [-]: the fairlead sits at z = L0 (1 + ε0).
    ramp_cycles : float
        Cycles of the linear amplitude ramp.
    n_elements, order : int
        Mesh (paper: 100 quadratic elements).
    cd : float
        Normal drag coefficient C_d [-] (paper: 0.01), applied per unit reference length.

    Returns
    -------
    LineSolver
        At t = 0 on the straight pre-stretched line (E1 = ε0 + ε0²/2 everywhere).
    """
    line = taut_line(order, n_elements, prestretch,
                     fairlead=taut_fairlead_motion(amplitude, frequency, prestretch, ramp_cycles), cd=cd)
    cable = replace(line.cable, drag_on_stretched_length=False)
    line = LineSolver(cable, *line.problem.ends, rho_inf=0.0, rtol=1e-8)
    line.solve_static("straight")
    return line


def _probe_rows(line: LineSolver, r) -> tuple[np.ndarray, np.ndarray]:
    """Rows (n_probe, n_nodes) mapping nodal values to their value and r-derivative at ``r`` [m]."""
    b = line.cable.basis
    eye = np.eye(b.n_nodes)
    r = np.asarray(r, dtype=float)
    return b.interpolate(eye, r), b.interpolate_derivative(eye, r)


def _step_and_record(line: LineSolver, probes, dt: float, n_steps: int):
    """Step ``line`` n_steps times by dt, recording E1 = (|x'|² − 1)/2 (Eq. 55) and u at the probes
    (fractions of L0) after every step, the static state first.

    Returns (E1 (n_steps + 1, n_probes), u (same), Newton iterations per step, wall time [s]).
    """
    rows, drows = _probe_rows(line, np.asarray(probes, dtype=float) * TAUT["length"])
    e1 = np.empty((n_steps + 1, len(probes)))
    u = np.empty((n_steps + 1, len(probes)))

    def record(k):
        x = line.state.q.reshape(-1, 3)
        xp = drows @ x
        e1[k] = 0.5 * (np.einsum("pk,pk->p", xp, xp) - 1.0)
        u[k] = rows @ x[:, 0]

    record(0)
    iterations = 0
    t0 = time.perf_counter()
    for k in range(1, n_steps + 1):
        line.step(dt)
        iterations += line.integrator.last_iterations
        record(k)
    return e1, u, iterations / n_steps, time.perf_counter() - t0


def _whole_record(e1_fairlead: np.ndarray, t: np.ndarray, frequency: float, cycles: int) -> dict:
    """Fig. 9: E1 at the first probe over the whole record (every 10th step) and its per-cycle envelope."""
    per = e1_fairlead[1:].reshape(cycles, -1)
    return {"t": t[::_FULL_STRIDE].tolist(), "E1": e1_fairlead[::_FULL_STRIDE].tolist(),
            "cycle_t": ((np.arange(cycles) + 0.5) / frequency).tolist(),
            "envelope_max": per.max(axis=1).tolist(), "envelope_min": per.min(axis=1).tolist()}


def strain_point(frequency: float, amplitude: float = 0.1, prestretch: float = 0.01,
                 cycles: int = 200, window_cycles: int = 100, ramp_cycles: int = 10,
                 n_elements: int = 100, order: int = 2, steps_per_cycle: int = 100,
                 cd: float = 0.01, probes=(1.0, 0.9), series_cycles: int = 2,
                 full_series: bool = False) -> dict:
    """One GNL-FEM run: E1 (Eq. 55) and u at ``probes`` and their spectra over the last cycles.

    Parameters
    ----------
    frequency : float
        f_p [Hz].
    amplitude, prestretch : float
        a_p [m] and ε0 [-].
    cycles, window_cycles, ramp_cycles : int
        Total, analysed (last) and ramp cycles.
    n_elements, order : int
        Mesh.
    steps_per_cycle : int
        Δt = 1/(steps_per_cycle · f_p) (paper: 100).
    cd : float
        Drag coefficient C_d [-].
    probes : sequence of float
        Positions r/L0 of the monitored points.
    series_cycles : int
        Cycles of the time series kept in the result (the last ones, and the sample before them).
    full_series : bool
        Also keep E1 at the first probe over the whole record (every 10th step) and its per-cycle
        max/min envelope (Fig. 9).

    Returns
    -------
    dict (JSON-ready)
        ``e1_2fp`` (amplitude of E1 at 2 f_p per probe), ``spectra`` (f ≤ 4 Hz, per probe: E1 and u
        amplitudes), ``series`` (t, E1@probe, u@probe over the last ``series_cycles``), ``dt`` [s],
        ``wall_time`` [s], ``newton_per_step``, ``e1_static``, and optionally ``full``.
    """
    line = build_line(frequency, amplitude, prestretch, ramp_cycles, n_elements, order, cd)
    dt = 1.0 / (steps_per_cycle * frequency)
    n_steps = steps_per_cycle * cycles
    e1, u, newton, wall = _step_and_record(line, probes, dt, n_steps)
    t = np.arange(n_steps + 1) * dt
    n_ser = steps_per_cycle * series_cycles + 1
    # the window is the last samples: exactly window_cycles cycles, 2 f_p at bin 2·window_cycles
    rec = probe_spectra(e1, u, probes, dt, steps_per_cycle * window_cycles, n_ser, 2 * window_cycles)
    out = {"frequency": frequency, "amplitude": amplitude, "prestretch": prestretch, "dt": dt,
           "cycles": cycles, "window_cycles": window_cycles, "wall_time": wall,
           "newton_per_step": newton, "e1_static": float(e1[0, 0]), "probes": list(probes),
           "e1_2fp": rec["e1_2fp"], "spectra": rec["spectra"],
           "series": {"t": t[-n_ser:].tolist(), **rec["series"]}}
    if full_series:
        out["full"] = _whole_record(e1[:, 0], t, frequency, cycles)
    return out


def _write_outputs(out: Path, result: dict) -> None:
    out.mkdir(parents=True, exist_ok=True)
    write_csv(out / "table2_gnl_fem.csv", ["f_p_Hz", "f_p_over_f1", "E1_2fp_fem", "paper_fem", "ratio_to_paper"],
               [[r["f_p"], r["f_p_over_f1"], r["E1_2fp"], r["paper_fem"], r["ratio_to_paper"]]
                for r in result["table2"]])
    for r in result["runs"]:
        name = f"fem_fp{r['frequency']:g}"
        s = r["series"]
        cols = [k for k in s if k != "t"]
        write_csv(out / f"{name}_series.csv", ["t_s"] + cols, zip(s["t"], *(s[c] for c in cols)))
        for probe, sp in r["spectra"].items():
            write_csv(out / f"{name}_r{probe}_spectrum.csv", ["f_Hz", "E1_amp", "u_amp_m"],
                       zip(sp["f"], sp["E1"], sp["u"]))
        if "full" in r:
            f = r["full"]
            write_csv(out / f"fig9_fp{r['frequency']:g}_E1_fairlead.csv", ["t_s", "E1"], zip(f["t"], f["E1"]))
            write_csv(out / f"fig9_fp{r['frequency']:g}_envelope.csv", ["t_s", "E1_max", "E1_min"],
                       zip(f["cycle_t"], f["envelope_max"], f["envelope_min"]))
    _plot(out, result)


def _plot(out: Path, result: dict) -> None:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:  # matplotlib is optional
        logger.info("matplotlib not available: CSV only")
        return
    f1 = linear_frequency(1, 0.01)
    runs = {r["frequency"]: r for r in result["runs"]}
    # Fig. 9
    r9 = runs.get(0.4)
    if r9 is not None and "full" in r9:
        fig, axes = plt.subplots(1, 2, figsize=(11, 3.5), gridspec_kw={"width_ratios": [3, 1]})
        f = r9["full"]
        axes[0].plot(f["t"], f["E1"], lw=0.3, color="0.5")
        axes[0].plot(f["cycle_t"], f["envelope_max"], "r-", lw=1, label="envelope")
        axes[0].plot(f["cycle_t"], f["envelope_min"], "r-", lw=1)
        axes[0].axvline(result["settings"]["ramp_cycles"] / 0.4, color="k", ls="--", lw=0.8)
        axes[0].set_xlabel("t [s]"); axes[0].set_ylabel("E1 at r = L0"); axes[0].legend(fontsize=7)
        axes[1].plot(r9["series"]["t"], r9["series"]["E1@1"])
        axes[1].set_xlabel("t [s] (last two cycles)")
        fig.suptitle("Fig. 9 (GNL-FEM): ε0 = 0.01, a_p = 0.1 m, f_p = 0.4 Hz", fontsize=9)
        fig.tight_layout(); fig.savefig(out / "fig9.png", dpi=120); plt.close(fig)
    # Fig. 10
    r10 = runs.get(0.6)
    if r10 is not None and "0.9" in r10["spectra"]:
        fig, axes = plt.subplots(2, 2, figsize=(10, 6))
        s, sp = r10["series"], r10["spectra"]["0.9"]
        fr = np.asarray(sp["f"]) / f1
        axes[0, 0].plot(s["t"], s["u@0.9"]); axes[0, 0].set_ylabel("u(0.9 L0) [m]")
        axes[0, 1].plot(s["t"], s["E1@0.9"]); axes[0, 1].set_ylabel("E1(0.9 L0)")
        axes[1, 0].semilogy(fr[1:], np.asarray(sp["u"])[1:]); axes[1, 0].set_ylabel("|u| [m]")
        axes[1, 1].semilogy(fr[1:], np.asarray(sp["E1"])[1:]); axes[1, 1].set_ylabel("|E1|")
        for ax in axes[1]:
            ax.set_xlabel("f / f1")
        fig.suptitle("Fig. 10 (GNL-FEM): f_p = 0.6 Hz, r = 0.9 L0", fontsize=9)
        fig.tight_layout(); fig.savefig(out / "fig10.png", dpi=120); plt.close(fig)
    # Fig. 11
    fig, axes = plt.subplots(2, 1, figsize=(9, 7))
    for fp, r in sorted(runs.items()):
        s, sp = r["series"], r["spectra"]["1"]
        t = np.asarray(s["t"])
        axes[0].plot((t - t[0]) * fp, s["E1@1"], label=f"f_p = {fp:g} Hz")
        axes[1].semilogy(np.asarray(sp["f"])[1:] / f1, np.asarray(sp["E1"])[1:], lw=0.8, label=f"f_p = {fp:g} Hz")
    axes[0].set_xlabel("t f_p (last two cycles)"); axes[0].set_ylabel("E1 at r = L0"); axes[0].legend(fontsize=7)
    axes[1].set_xlabel("f / f1"); axes[1].set_ylabel("|E1|"); axes[1].legend(fontsize=7)
    fig.suptitle("Fig. 11 (GNL-FEM): E1 at the fairlead", fontsize=9)
    fig.tight_layout(); fig.savefig(out / "fig11.png", dpi=120); plt.close(fig)


def run(out=None, quick: bool = False, *, executor: str = "process", cache_dir=None) -> dict:
    """Figs. 9–11 and the GNL-FEM column of Table 2.

    Parameters
    ----------
    out : path-like, optional
        Directory for CSV files (and PNGs when matplotlib imports).
    quick : bool
        40 cycles, the last 20 analysed (a few seconds per frequency).
    executor : str
        Passed to :func:`pymoorfem.studies.batch.run_batch` ("process", "serial" or "dask").
    cache_dir : path-like, optional
        Per-run cache (resumable).

    Returns
    -------
    dict
        ``table2`` (rows: f_p, f_p/f1, E1_2fp, the paper's GNL-FEM value and the ratio), ``runs`` (per
        frequency: spectra up to 4 Hz, the last two cycles, and for 0.4 Hz the whole record) and
        ``settings``.
    """
    from .taut_ana import PAPER_TABLE2

    cycles, window = (40, 20) if quick else (200, 100)
    base = {"cycles": cycles, "window_cycles": window, "ramp_cycles": 10, "amplitude": 0.1,
            "prestretch": 0.01, "n_elements": 100, "order": 2, "steps_per_cycle": 100, "cd": 0.01}
    points = [dict(base, frequency=f, probes=[1.0, 0.9], full_series=(f == 0.4)) for f in FREQUENCIES]
    t0 = time.perf_counter()
    runs = run_batch(strain_point, points, executor=executor, cache_dir=cache_dir, progress=False,
                     max_workers=2)
    f1 = linear_frequency(1, 0.01)
    table = []
    for r in runs:
        val = r["e1_2fp"][0]
        paper = PAPER_TABLE2[r["frequency"]][0]
        table.append({"f_p": r["frequency"], "f_p_over_f1": r["frequency"] / f1, "E1_2fp": val,
                      "paper_fem": paper, "ratio_to_paper": val / paper, "wall_time_s": r["wall_time"],
                      "newton_per_step": r["newton_per_step"]})
        logger.info("GNL-FEM f_p = %.1f Hz: E1(2f_p) = %.4e (paper %.2e)", r["frequency"], val, paper)
    result = {"table2": table, "runs": runs,
              "settings": dict(base, quick=quick, window="rectangular", drag="per reference length",
                               wall_time_s=time.perf_counter() - t0)}
    if out is not None:
        _write_outputs(Path(out), result)
    return result


if __name__ == "__main__":  # pragma: no cover
    logging.basicConfig(level=logging.INFO)
    for row in run(out="taut_fem_out")["table2"]:
        print(f"{row['f_p']:.1f} Hz  {row['E1_2fp']:.4e}  paper {row['paper_fem']:.2e}  ratio {row['ratio_to_paper']:.3f}")
