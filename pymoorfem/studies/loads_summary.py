"""The loads a mooring designer checks, from one tension history: extremes, statistics, fatigue.

For a tension history T(t_k), k = 0 … n, sampled at the coupling steps, over the analysed window
t_k ≥ t_transient (the start-up transient left out):

* the maximum and minimum tension and the first time each is reached [N], [s];
* the mean T̄ = Σ T_k / n_w and the standard deviation σ = √(Σ (T_k − T̄)² / n_w) [N] (the population
  value, numpy's ``ddof=0``), over the n_w samples of the window;
* the damage-equivalent load (DEL) [N] for an S–N (T–N) curve of inverse slope m,

      DEL = ( Σ_i n_i S_i^m / N_eq )^(1/m),

  the constant tension range that would do, in N_eq cycles, the Palmgren–Miner damage of the cycles
  counted in the history: ranges S_i counted n_i times (1 for a full cycle, ½ for a half cycle of the
  residue) by rainflow counting (ASTM E1049-85, with the maintained ``rainflow`` package). Ranges are
  counted as they are, with no mean-stress correction (mooring T–N curves, e.g. DNV-OS-E301, are in
  tension range). N_eq defaults to one cycle per second of the analysed window (the "1-Hz DEL"), so
  DELs of runs of different lengths compare; its value is reported with each DEL.

Per campaign, :func:`governing_cases` picks, for every line, the run that governs each of these
quantities (the largest maximum, the smallest minimum, the largest DEL).
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import rainflow

from ..errors import ParameterError

__all__ = ["TensionSummary", "summarise_tension", "rainflow_cycles", "damage_equivalent_load",
           "default_n_eq", "GOVERNING", "governing_cases"]

#: reference frequency of the default number of equivalent cycles [Hz]
DEL_REFERENCE_FREQUENCY = 1.0


@dataclass(frozen=True)
class TensionSummary:
    """Extremes, statistics and fatigue of one tension history (see the module docstring).

    Attributes
    ----------
    max, min : float   [N]
    t_max, t_min : float   first time of the maximum and of the minimum [s]
    mean, std : float   [N] (population standard deviation)
    del_ : float   damage-equivalent load [N]
    """

    max: float
    t_max: float
    min: float
    t_min: float
    mean: float
    std: float
    del_: float

    def as_dict(self) -> dict:
        d = asdict(self)
        d["del"] = d.pop("del_")
        return d


def rainflow_cycles(series) -> tuple[np.ndarray, np.ndarray]:
    """The rainflow-counted ranges S_i and counts n_i (1 or ½) of a history (ASTM E1049-85), in the order
    the ``rainflow`` package extracts them."""
    cycles = list(rainflow.extract_cycles(np.asarray(series, dtype=float)))
    ranges = np.array([c[0] for c in cycles], dtype=float)
    counts = np.array([c[2] for c in cycles], dtype=float)
    return ranges, counts


def damage_equivalent_load(series, m: float, n_eq: float) -> float:
    """DEL = (Σ n_i S_i^m / N_eq)^(1/m) of a history [its unit], rainflow-counted.

    Parameters
    ----------
    series : array_like
        The tension history [N].
    m : float
        Inverse slope of the S–N curve N(S) ∝ S^(−m) [-], > 0.
    n_eq : float
        Number of equivalent cycles [-], > 0.
    """
    if not (np.isfinite(m) and m > 0):
        raise ParameterError("m", m, "an S-N slope > 0")
    if not (np.isfinite(n_eq) and n_eq > 0):
        raise ParameterError("n_eq", n_eq, "a number of equivalent cycles > 0")
    ranges, counts = rainflow_cycles(series)
    if ranges.size == 0:
        return 0.0
    return float((np.sum(counts * ranges ** m) / n_eq) ** (1.0 / m))


def default_n_eq(duration: float) -> float:
    """One equivalent cycle per second of the analysed window: N_eq = f_ref · duration, f_ref = 1 Hz."""
    return DEL_REFERENCE_FREQUENCY * float(duration)


def summarise_tension(time, tension, m: float, n_eq: float, transient: float = 0.0) -> TensionSummary:
    """The :class:`TensionSummary` of ``tension`` [N] at ``time`` [s], over ``time >= transient`` [s]."""
    time = np.asarray(time, dtype=float)
    tension = np.asarray(tension, dtype=float)
    window = time >= transient
    if not window.any():
        raise ParameterError("transient", transient, f"a time before the end of the run ({time[-1]} s)")
    t, x = time[window], tension[window]
    i_max, i_min = int(np.argmax(x)), int(np.argmin(x))
    return TensionSummary(float(x[i_max]), float(t[i_max]), float(x[i_min]), float(t[i_min]),
                          float(np.mean(x)), float(np.std(x)), damage_equivalent_load(x, m, n_eq))


#: the governing criteria: (summary column, "max" or "min", meaning)
GOVERNING = (
    ("fairlead_max_N", "max", "largest fairlead tension"),
    ("anchor_max_N", "max", "largest anchor tension"),
    ("fairlead_min_N", "min", "smallest fairlead tension (slack)"),
    ("fairlead_del_N", "max", "largest fairlead damage-equivalent load"),
    ("anchor_del_N", "max", "largest anchor damage-equivalent load"),
)


def governing_cases(rows: list[dict]) -> list[dict]:
    """Per line and criterion of :data:`GOVERNING`, the row that governs it.

    ``rows`` are summary rows with a ``line`` (int) and the numeric columns named in :data:`GOVERNING`
    (rows of failed runs have ``line`` None and are skipped). Ties go to the first row. Returns rows
    ``{"line", "criterion", "meaning", "value", "row"}`` sorted by line, then in the order of
    :data:`GOVERNING`, ``row`` being the governing input row.
    """
    by_line: dict[int, list[dict]] = {}
    for r in rows:
        if r.get("line") is not None:
            by_line.setdefault(int(r["line"]), []).append(r)
    out = []
    for line in sorted(by_line):
        for column, sense, meaning in GOVERNING:
            candidates = by_line[line]
            values = np.array([c[column] for c in candidates], dtype=float)
            k = int(np.argmax(values) if sense == "max" else np.argmin(values))
            out.append({"line": line, "criterion": column, "meaning": meaning, "value": float(values[k]),
                        "row": candidates[k]})
    return out
