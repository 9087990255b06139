"""The tables and the plot a campaign writes into its output folder.

``summary.csv``
    One row per run and line: ``name``, the table's own columns as written, ``status`` (``ok`` or
    ``failed``), ``error``, ``line`` (the line's ID in the input file), ``removed_lines`` (those asked for
    and those left dangling), ``sn_slope`` and ``n_eq`` of the DEL, then for each end, ``fairlead``
    (end B) and ``anchor`` (end A): ``_max_N``, ``_t_max_s``, ``_min_N``, ``_t_min_s``, ``_mean_N``,
    ``_std_N``, ``_del_N`` (see :mod:`pymoorfem.studies.loads_summary`). A failed run has one row, with
    its error and no line.
``governing.csv``
    Per line and criterion (largest fairlead and anchor tension, smallest fairlead tension, largest
    fairlead and anchor DEL): the value, the governing run and its time.
``runs.csv``
    Per run: status, steps, wall time of its time stepping [s] (the time of the run that filled the
    cache), error.
``governing.png``
    Per line, the maximum fairlead tension and the fairlead DEL of every run, the governing one marked
    (with matplotlib only).

Rows are in table order, lines in ID order; numbers are written in Python's shortest round-trip form, so
the same results give the same bytes.
"""
from __future__ import annotations

import csv
import logging
from dataclasses import dataclass
from pathlib import Path

from .batch import RunFailure
from .loads_summary import governing_cases

__all__ = ["ENDS", "QUANTITIES", "CampaignResult", "summary_rows", "write_reports"]

log = logging.getLogger(__name__)

ENDS = ("fairlead", "anchor")
#: (key of TensionSummary.as_dict, column suffix)
QUANTITIES = (("max", "max_N"), ("t_max", "t_max_s"), ("min", "min_N"), ("t_min", "t_min_s"),
              ("mean", "mean_N"), ("std", "std_N"), ("del", "del_N"))


@dataclass(frozen=True)
class CampaignResult:
    """What a campaign wrote: the summary, governing-case and run tables, the plot (None without
    matplotlib), and how many runs there were and failed."""

    summary: Path
    governing: Path
    runs: Path
    plot: Path | None
    n_runs: int
    n_failed: int


def _text(value) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, tuple)):
        return " ".join(map(str, value))
    return str(value)


def _case_columns(planned) -> list[str]:
    columns = []
    for p in planned:
        for name, _ in p.case.cells:
            if name != "name" and name not in columns:
                columns.append(name)
    return columns


def summary_rows(planned, results) -> list[dict]:
    """The rows of ``summary.csv`` (values as Python numbers; ``line`` None for a failed run)."""
    rows = []
    for p, result in zip(planned, results):
        base = {"name": p.case.name, **{k: v for k, v in p.case.cells if k != "name"}}
        if isinstance(result, RunFailure):
            rows.append({**base, "status": "failed", "error": str(result), "line": None})
            continue
        for ln in result["lines"]:
            row = {**base, "status": "ok", "error": "", "line": ln["line"],
                   "removed_lines": result["removed_lines"], "sn_slope": result["sn_slope"],
                   "n_eq": result["n_eq"]}
            for end in ENDS:
                for key, suffix in QUANTITIES:
                    row[f"{end}_{suffix}"] = ln[end][key]
            rows.append(row)
    return rows


def _write_csv(path: Path, columns: list[str], rows: list[dict]) -> None:
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(columns)
        for r in rows:
            writer.writerow([_text(r.get(c)) for c in columns])


def _governing_rows(rows: list[dict]) -> list[dict]:
    out = []
    for g in governing_cases(rows):
        time_column = g["criterion"].replace("_max_N", "_t_max_s").replace("_min_N", "_t_min_s")
        out.append({"line": g["line"], "criterion": g["criterion"], "meaning": g["meaning"], "value": g["value"],
                    "name": g["row"]["name"], "time_s": g["row"].get(time_column) if time_column != g["criterion"]
                    else None, "removed_lines": g["row"]["removed_lines"]})
    return out


def _plot(path: Path, rows: list[dict], governing: list[dict]) -> Path | None:
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        log.info("matplotlib is not installed: no %s", path.name)
        return None
    ok = [r for r in rows if r["line"] is not None]
    if not ok:
        return None
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, column, label in zip(axes, ("fairlead_max_N", "fairlead_del_N"),
                                 ("maximum fairlead tension [kN]", "fairlead DEL [kN]")):
        damaged = [bool(r["removed_lines"]) for r in ok]
        for flag, marker, text in ((False, "o", "intact"), (True, "^", "damaged")):
            pts = [(r["line"], r[column] / 1e3) for r, d in zip(ok, damaged) if d is flag]
            if pts:
                ax.scatter(*zip(*pts), marker=marker, s=18, color="0.55", label=text)
        for n, g in enumerate(x for x in governing if x["criterion"] == column):
            ax.scatter([g["line"]], [g["value"] / 1e3], marker="*", s=140, color="tab:red", zorder=3,
                       label="governing" if n == 0 else None)
            ax.annotate(g["name"], (g["line"], g["value"] / 1e3), textcoords="offset points", xytext=(6, 4),
                        fontsize=8, color="tab:red")
        ax.set_xlabel("line")
        ax.set_ylabel(label)
        ax.set_xticks(sorted({r["line"] for r in ok}))
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, loc="best")
    fig.suptitle("every run per line, the governing one named")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_reports(out: Path, planned, results) -> CampaignResult:
    """Write ``summary.csv``, ``governing.csv``, ``runs.csv`` and ``governing.png`` into ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    rows = summary_rows(planned, results)
    values = [f"{end}_{suffix}" for end in ENDS for _, suffix in QUANTITIES]
    columns = ["name", *_case_columns(planned), "status", "error", "line", "removed_lines", "sn_slope", "n_eq",
               *values]
    _write_csv(out / "summary.csv", columns, rows)
    governing = _governing_rows(rows)
    _write_csv(out / "governing.csv", ["line", "criterion", "meaning", "value", "name", "time_s", "removed_lines"],
               governing)
    runs = [{"name": p.case.name, "status": "failed" if isinstance(r, RunFailure) else "ok",
             "steps": None if isinstance(r, RunFailure) else r["steps"],
             "wall_s": None if isinstance(r, RunFailure) else r["wall_s"],
             "error": str(r) if isinstance(r, RunFailure) else ""} for p, r in zip(planned, results)]
    _write_csv(out / "runs.csv", ["name", "status", "steps", "wall_s", "error"], runs)
    plot = _plot(out / "governing.png", rows, governing)
    n_failed = sum(isinstance(r, RunFailure) for r in results)
    return CampaignResult(out / "summary.csv", out / "governing.csv", out / "runs.csv", plot, len(results), n_failed)
