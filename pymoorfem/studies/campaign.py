"""Design load-case campaigns: a table of runs in, per-line extreme and fatigue loads out.

``pymoorfem campaign CASES.csv`` reads the table (:mod:`pymoorfem.studies.case_table`), checks every row
against its input file before anything runs (option values, removed lines, harmonic DOFs: errors name
the table, line and column), then runs every case through the batch executor of the paper's sweeps
(:func:`pymoorfem.studies.batch.run_batch`: a local process pool on all cores, or a Dask cluster) and
writes the tables of :mod:`pymoorfem.studies.campaign_report` into the output folder.

One run (:func:`run_case`, in a worker) reads the input file, applies the row's options and removed
lines (:mod:`pymoorfem.studies.model_edits`), builds the :class:`~pymoorfem.system.system.System`,
drives its coupled objects with the row's motion (:class:`pymoorfem.studies.driver.PrescribedMotion`
on the *intact* system's coupled DOFs, of which a damaged system keeps those still attached), and
records, at t = 0 (static equilibrium) and after every coupling step, the tension at both ends of every
line: the magnitude of the force of the line on its end point, |F_B| at end B (the fairlead, MoorDyn's
``FairTen``) and |F_A| at end A (the anchor, ``AnchTen``) [N]. Only the summary of each history
(:mod:`pymoorfem.studies.loads_summary`) leaves the worker.

With the motion prescribed, the lines do not feel each other: a damaged case changes the loads of the
remaining lines only through its motion, so its row should name the damaged platform's motion (its drift
and response without the line), as the tests' damaged sea states do. A motion file is checked when its
run reads it (a bad row of it fails that run, naming the file and line); the table's check only hashes it.

Cache and reproducibility
-------------------------
Every finished run is stored in ``OUT/cache/<key>.json`` as soon as it ends, ``key`` the SHA-256 of
everything that determines it (:func:`case_key`): the bytes of the input file and of every file it
refers to (curves, current profile), of the motion file, the harmonic specs, the options, the removed
lines, tmax, dt, the statistics' settings and pymoorfem's version, and not the file names, the run's
name or the executor. A campaign run again (after an interruption, or with rows added) computes only
the runs not yet in the cache. A worker checks that the files it reads still hash to the key, so a
cluster whose workers see other files fails the run instead of caching a wrong answer. The results are
the same whichever executor ran them (the tests compare a local pool and a Dask cluster byte for byte).

A run that raises (no convergence, a bad motion file) is recorded with its error, is not cached, and
does not stop the others.

Scale
-----
Measured on the 2-core development machine while other jobs shared it (load average 2.3–4.8): OC4
(3 lines × 20 quadratic elements) in a one-hour irregular sea state (surge and heave, Hs 2–6 m, Tp 8–12 s)
at dt = 0.05 s, 72 000 steps, takes 31–42 s on one worker (0.42–0.56 ms per step), measured on the whole
hour; 600 s runs, times 6, give the same within 5 %, so the cost is linear in the steps. About 1 s of it
is reading and hashing the 5 MB motion file; a fresh worker first spends about 2–3 s loading numba's cached
kernels. That is about 100 runs per hour per worker (at dt = 0.1 s: 19–21 s a run, about 180 per hour).
Two workers on this machine did 4 one-hour runs in 205 s (each 79–114 s, the cores being shared): 70 runs
per hour. The runs are independent and send back a few kB each, so a 1000-case campaign of one-hour sea
states takes about 1000 × 36 s / N ≈ 10 h / N on N free cores: 5 h on 2, 40 min on 16, 10 min on 64
(planning in the parent adds about 10 ms per distinct 5 MB motion file for hashing).
"""
from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import time as _time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import __version__
from ..errors import InputError, PymoorfemError
from ..io.model import Model
from ..io.moordyn_input import read
from ..io.motion import parse_harmonic, read_motion_file
from ..io.options import lookup, parse_option_value
from ..system.build import check_supported
from ..system.system import System
from .batch import run_batch
from .campaign_report import CampaignResult, write_reports
from .case_table import Case, read_case_table
from .driver import PrescribedMotion
from .loads_summary import default_n_eq, summarise_tension
from .model_edits import referenced_files, with_options, without_lines

__all__ = ["PlannedRun", "plan_runs", "case_key", "run_case", "simulate", "run_campaign", "CampaignResult",
           "DEFAULT_SN_SLOPE"]

log = logging.getLogger(__name__)

#: the S–N slope of the DEL when neither the table nor the command gives one (steel wire and chain: 3)
DEFAULT_SN_SLOPE = 3.0
#: the parameters that locate files rather than determine results (left out of the cache key)
_LOCATIONS = ("input", "motion_file")


@dataclass(frozen=True)
class PlannedRun:
    """A checked row and the keyword parameters of its :func:`run_case` (JSON values)."""

    case: Case
    params: dict


def _fingerprint(input_path, model: Model, motion_file) -> str:
    """SHA-256 of the input file, the files it refers to and the motion file (bytes, in that order)."""
    digest = hashlib.sha256()
    for path in [str(input_path), *referenced_files(model), *([str(motion_file)] if motion_file else [])]:
        digest.update(hashlib.sha256(Path(path).read_bytes()).digest())
    return digest.hexdigest()


def case_key(params: dict) -> str:
    """The cache key of a run: SHA-256 of its parameters without the file locations (their contents are
    in ``fingerprint``)."""
    what = {k: v for k, v in params.items() if k not in _LOCATIONS}
    text = f"{run_case.__module__}:{run_case.__qualname__}\n" + json.dumps(what, sort_keys=True,
                                                                           separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


@contextlib.contextmanager
def _quiet_reader():
    """The reader's warnings (options not honoured …) were shown when the table was checked; not again
    for every run."""
    logger = logging.getLogger("pymoorfem.io")
    level = logger.level
    logger.setLevel(logging.ERROR)
    try:
        yield
    finally:
        logger.setLevel(level)


def _checked(case: Case, column: str, action):
    """``action()``, its InputError re-raised as the error of the table's row and ``column``."""
    try:
        return action()
    except InputError as exc:
        raise InputError(str(exc) if exc.path else exc.message, case.table, case.line, column) from None


def _check_supported(case: Case, model: Model) -> None:
    """What the model does not support, as the error of the option column that asked for it, or of the
    input file."""
    try:
        check_supported(model)
    except InputError as exc:
        column = next((col for col, spec, _, _ in case.options if spec.name == exc.field), None)
        if column is None:
            raise InputError(str(exc), case.table, case.line, "input") from None
        raise InputError(exc.message, case.table, case.line, column) from None


def _option_text(value) -> str:
    """One text per option value (``1e6`` and ``1000000`` give the same key), read back to the same value."""
    if isinstance(value, float):
        return repr(value)
    return str(getattr(value, "value", value))


def _plan(case: Case, model: Model, sn_slope: float, n_eq: float | None) -> PlannedRun:
    intact = model
    for column, spec, value, _ in case.options:
        intact = _checked(case, column, lambda m=intact, s=spec, v=value: with_options(m, [(s.name, v)]))
    removal = _checked(case, "remove_line", lambda: without_lines(intact, case.remove_line))
    _check_supported(case, removal.model)
    _checked(case, "harmonic", lambda: PrescribedMotion(intact, case.harmonic))
    params = {
        "input": str(case.input),
        "options": [[spec.name, _option_text(value)] for _, spec, value, _ in case.options],
        "remove_line": list(case.remove_line),
        "motion_file": None if case.motion is None else str(case.motion),
        "motion": {"angles": case.angles, "harmonic": [h.spec for h in case.harmonic], "ramp": case.ramp},
        "timing": {"tmax": case.tmax, "dt": case.dt, "transient": case.transient},
        "fatigue": {"sn_slope": case.sn_slope or sn_slope, "n_eq": case.n_eq or n_eq},
        "fingerprint": _fingerprint(case.input, intact, case.motion),
        "version": __version__,
    }
    return PlannedRun(case, params)


def plan_runs(table, sn_slope: float = DEFAULT_SN_SLOPE, n_eq: float | None = None) -> list[PlannedRun]:
    """Read and check the table ``table`` and every row against its input file; the runs to do.

    Parameters
    ----------
    table : path-like
        The case table (CSV).
    sn_slope : float
        S–N slope m of the rows that do not give one [-].
    n_eq : float, optional
        Equivalent cycles of the rows that do not give them (default one per second analysed).
    """
    cases = read_case_table(table)
    models: dict[Path, Model] = {}
    runs = []
    for case in cases:
        if case.input not in models:
            models[case.input] = _checked(case, "input", lambda: read(case.input))
        runs.append(_plan(case, models[case.input], sn_slope, n_eq))
    return runs


def simulate(model: Model, motion: PrescribedMotion, coupled_index, tmax: float, dt: float):
    """Static equilibrium, then round(tmax / dt) coupling steps of ``model`` driven by ``motion``.

    ``motion`` gives the intact system's coupled vector; ``coupled_index`` picks the values of
    ``model``'s coupled DOFs from it. Returns the times (n + 1,) [s] and the end tensions at the
    fairlead (end B) and at the anchor (end A), each (n + 1, n_lines) [N].
    """
    system = System.from_model(model)
    n_steps = int(round(tmax / dt))
    idx = np.asarray(coupled_index, dtype=np.int64)
    x, xd = motion(0.0)
    system.init(x[idx], xd[idx])
    fairlead = np.empty((n_steps + 1, len(system.lines)))
    anchor = np.empty_like(fairlead)
    for k in range(n_steps + 1):
        if k:
            x, xd = motion((k - 1) * dt)
            system.step(x[idx], xd[idx], dt)
        reactions = system.end_reactions
        anchor[k] = np.linalg.norm(reactions[:, 0, :], axis=1)
        fairlead[k] = np.linalg.norm(reactions[:, 1, :], axis=1)
    return np.arange(n_steps + 1) * dt, fairlead, anchor


def run_case(input, options, remove_line, motion_file, motion, timing, fatigue, fingerprint, version) -> dict:
    """One run of a campaign (a worker's job; see the module docstring). Returns the summary of every
    remaining line, under its ID in the input file."""
    if version != __version__:
        raise PymoorfemError(f"this worker runs pymoorfem {__version__}, the campaign was planned with {version}")
    with _quiet_reader():
        model = read(input)
    settings = [(name, parse_option_value(lookup(name), text)) for name, text in options]
    intact = with_options(model, settings)
    if _fingerprint(input, intact, motion_file) != fingerprint:
        raise PymoorfemError(f"{input} (or a file it refers to, or the motion file {motion_file}) changed since "
                             f"the campaign was planned, or this worker sees another file")
    series = read_motion_file(motion_file, angle_unit=motion["angles"]) if motion_file else None
    harmonics = [parse_harmonic(h, ramp_cycles=motion["ramp"]) for h in motion["harmonic"]]
    removal = without_lines(intact, remove_line)
    start = _time.perf_counter()
    t, fairlead, anchor = simulate(removal.model, PrescribedMotion(intact, harmonics, series),
                                   removal.coupled_index, timing["tmax"], timing["dt"])
    wall = _time.perf_counter() - start
    m = fatigue["sn_slope"]
    n_eq = fatigue["n_eq"] or default_n_eq(t[-1] - timing["transient"])
    lines = [{"line": line_id,
              "fairlead": summarise_tension(t, fairlead[:, i], m, n_eq, timing["transient"]).as_dict(),
              "anchor": summarise_tension(t, anchor[:, i], m, n_eq, timing["transient"]).as_dict()}
             for i, line_id in enumerate(removal.line_ids)]
    return {"lines": lines, "removed_lines": list(removal.removed_lines), "steps": len(t) - 1,
            "sn_slope": m, "n_eq": n_eq, "wall_s": wall}


def run_campaign(table, out=None, *, workers: int | None = None, scheduler=None,
                 sn_slope: float = DEFAULT_SN_SLOPE, n_eq: float | None = None,
                 progress: bool = True) -> CampaignResult:
    """Plan, run (or take from the cache) and summarise every row of the case table ``table``.

    Parameters
    ----------
    table : path-like
        The case table (see :mod:`pymoorfem.studies.case_table`).
    out : path-like, optional
        Output folder (default: ``<table>_campaign`` beside the table); holds ``cache/``.
    workers : int, optional
        Processes of the local pool (default: all cores).
    scheduler : str or dask cluster, optional
        Run on this Dask scheduler (``tcp://host:port``) instead of the local pool; every worker must
        see the table's files at the same paths.
    sn_slope, n_eq : float
        Defaults of the fatigue columns (:func:`plan_runs`).
    progress : bool
        Draw a progress bar on stderr.
    """
    table = Path(table)
    out = Path(out) if out is not None else table.with_name(table.stem + "_campaign")
    planned = plan_runs(table, sn_slope, n_eq)
    log.info("campaign %s: %d runs into %s", table, len(planned), out)
    results = run_batch(run_case, [p.params for p in planned], executor="process", scheduler=scheduler,
                        cache_dir=out / "cache", progress=progress, max_workers=workers, key=case_key,
                        on_error="record")
    return write_reports(out, planned, results)
