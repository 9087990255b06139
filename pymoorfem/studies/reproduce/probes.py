"""What both taut-line studies (GNL-FEM and GNL-ANA) report at their probe points, and their CSV writer.

At each probe r/L0 a study records the principal strain E1 (Eq. 55) and the transverse displacement u
at every output sample; :func:`probe_spectra` turns the two records into the amplitude of E1 at 2 f_p,
the single-sided spectra of both over the analysed window (rectangular, an integer number of cycles:
:func:`pymoorfem.rom.amplitude_spectrum`) and the last samples of both.
"""
from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from ...rom import amplitude_spectrum

__all__ = ["probe_spectra", "write_csv", "F_MAX_SPECTRUM"]

#: Frequencies kept in the returned spectra [Hz].
F_MAX_SPECTRUM = 4.0


def probe_spectra(e1: np.ndarray, u: np.ndarray, probes, dt: float, n_window: int, n_series: int,
                  bin_2fp: int) -> dict:
    """Spectra and last samples of E1 and u at the probes.

    Parameters
    ----------
    e1, u : ndarray (n_samples, n_probes)
        E1 [-] and u [m] at every output sample.
    probes : sequence of float
        The probes' r/L0 (they name the entries, e.g. ``"E1@0.9"``).
    dt : float
        Sample interval [s].
    n_window : int
        Samples of the analysed window (the last ones: an integer number of cycles).
    n_series : int
        Last samples kept as time series (0: none).
    bin_2fp : int
        Index of the 2 f_p bin of the window's spectrum (2 × the window's cycles).

    Returns
    -------
    dict (JSON-ready)
        ``e1_2fp`` (per probe), ``spectra`` (per probe: ``f`` ≤ :data:`F_MAX_SPECTRUM`, ``E1``, ``u``
        amplitudes) and ``series`` (per probe: ``E1@r``, ``u@r``).
    """
    out = {"e1_2fp": [], "spectra": {}, "series": {}}
    first = e1.shape[0] - n_series
    for i, zr in enumerate(probes):
        freq, a_e1 = amplitude_spectrum(e1[-n_window:, i], dt)
        _, a_u = amplitude_spectrum(u[-n_window:, i], dt)
        out["e1_2fp"].append(float(a_e1[bin_2fp]))
        keep = freq <= F_MAX_SPECTRUM
        out["spectra"][f"{zr:g}"] = {"f": freq[keep].tolist(), "E1": a_e1[keep].tolist(), "u": a_u[keep].tolist()}
        out["series"][f"E1@{zr:g}"] = e1[first:, i].tolist()
        out["series"][f"u@{zr:g}"] = u[first:, i].tolist()
    return out


def write_csv(path: Path, header, rows) -> None:
    """One CSV file: a header row, then ``rows``."""
    with Path(path).open("w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(header)
        writer.writerows(rows)
