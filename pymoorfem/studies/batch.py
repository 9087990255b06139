"""A batch of independent runs, each a pure function of its parameters: run serially, on a local
process pool or on a Dask cluster, with an on-disk cache so that an interrupted batch resumes.

This is the generic executor under every multi-run study: the paper's frequency sweeps
(:mod:`pymoorfem.studies.reproduce.frequency_sweep`), its Table 2 and energy figures, and any set of load
cases. It knows nothing of mooring lines.

A batch is ``(func, param_list)``: ``func`` is a picklable top-level function called as
``func(**params)`` for every ``params`` dict of ``param_list``, returning a JSON-serialisable value
(dicts, lists, numbers, strings; numpy arrays and scalars are converted to lists and floats).
:func:`run_batch` returns the results in the order of ``param_list`` whichever executor ran them.

Cache
-----
With ``cache_dir``, every finished run is written to ``<cache_dir>/<key>.json`` as soon as it
completes (atomically: written to a temporary file, then renamed), so an interrupted batch
resumes with the runs still missing.  ``key`` (:func:`run_key`) is the SHA-256 of the function's
qualified name (``module:qualname``) and the canonical JSON of the parameters (sorted keys).
Results are stored through JSON, so a cached result and a freshly computed one are the same Python
value; every result is passed through the same JSON round trip, cache or not.  A caller whose runs are
determined by more than their parameters (the bytes of the files they name, a version) passes its own
``key`` function, which must then hash everything a run depends on. Runs with the same key are done
once (cache or not).

Failures
--------
With ``on_error="raise"`` (the default) the first run that raises stops the batch with its exception.
Then, as after an interruption (Ctrl-C), the local pool's processes are ended at once; the runs that
finished are in the cache.

With ``on_error="record"`` a run that raises gives a :class:`RunFailure` in its place (the exception's
type and message), is logged, is *not* cached (a resumed batch tries it again) and the other runs go
on.
"""
from __future__ import annotations

import concurrent.futures as cf
import hashlib
import json
import logging
import multiprocessing
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable

import numpy as np

from ..errors import ParameterError

__all__ = ["run_batch", "run_key", "RunFailure"]

logger = logging.getLogger(__name__)

_EXECUTORS = ("serial", "process", "dask")
_ON_ERROR = ("raise", "record")


@dataclass(frozen=True)
class RunFailure:
    """A run that raised (``on_error="record"``): the exception's type name and its message."""

    error: str
    message: str

    def __str__(self) -> str:
        return f"{self.error}: {self.message}"


def _to_jsonable(obj: Any) -> Any:
    """Convert numpy containers and scalars (recursively) into plain JSON types."""
    if isinstance(obj, dict):
        return {str(k): _to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_to_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _to_jsonable(obj.tolist())
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


def _canonical(obj: Any) -> str:
    return json.dumps(_to_jsonable(obj), sort_keys=True, separators=(",", ":"), allow_nan=True)


def _func_name(func: Callable) -> str:
    return f"{func.__module__}:{func.__qualname__}"


def run_key(func: Callable, params: dict) -> str:
    """Stable cache key of one run: SHA-256 of the function name and its parameters."""
    text = _func_name(func) + "\n" + _canonical(params)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _normalise(result: Any) -> Any:
    return json.loads(_canonical(result))


def _call(func: Callable, params: dict) -> Any:
    """Do one run (top level, so it pickles for process pools and Dask)."""
    return _normalise(func(**params))


class _Progress:
    """A one-line text progress bar on stderr."""

    def __init__(self, total: int, enabled: bool, width: int = 30):
        self.total, self.enabled, self.width = total, enabled, width
        self.done = 0
        self.start = time.perf_counter()

    def update(self, n: int = 1) -> None:
        self.done += n
        if not self.enabled:
            return
        frac = self.done / self.total if self.total else 1.0
        filled = int(round(frac * self.width))
        elapsed = time.perf_counter() - self.start
        sys.stderr.write(f"\r[{'#' * filled}{'.' * (self.width - filled)}] "
                         f"{self.done}/{self.total} {elapsed:7.1f} s")
        if self.done >= self.total:
            sys.stderr.write("\n")
        sys.stderr.flush()


def _write_cache(path: Path, func: Callable, params: dict, result: Any) -> None:
    tmp = path.with_suffix(f".tmp{os.getpid()}")
    payload = {"func": _func_name(func), "params": _to_jsonable(params), "result": result}
    tmp.write_text(json.dumps(payload, allow_nan=True))
    os.replace(tmp, path)


def _read_cache(path: Path) -> tuple[bool, Any]:
    try:
        payload = json.loads(path.read_text())
    except (OSError, ValueError):
        return False, None
    return True, payload["result"]


def run_batch(func: Callable, param_list: Iterable[dict], *, executor: str = "process",
              scheduler: str | None = None, cache_dir=None, progress: bool = True,
              max_workers: int | None = None, key: Callable[[dict], str] | None = None,
              on_error: str = "raise") -> list:
    """Run ``func(**params)`` for every ``params`` in ``param_list``; results in input order.

    Parameters
    ----------
    func : callable
        A picklable top-level function (pure: its result depends on its parameters only).
    param_list : iterable of dict
        One keyword dict per run; values must be JSON-serialisable (numbers, strings, lists).
    executor : {"process", "serial", "dask"}
        Local :class:`concurrent.futures.ProcessPoolExecutor` (all cores by default), the current
        process, or a Dask cluster.  Giving ``scheduler`` implies "dask".
    scheduler : str or object, optional
        Dask scheduler address (``"tcp://host:8786"``) or a ``dask.distributed`` cluster object;
        the run connects with ``dask.distributed.Client(scheduler)``.  Dask is an optional
        extra (``pip install "pymoorfem[dask]"``).
    cache_dir : path-like, optional
        Directory of the per-run cache (see the module docstring).
    progress : bool
        Draw a text progress bar on stderr.
    max_workers : int, optional
        Processes of the local pool; default ``os.cpu_count()``.
    key : callable, optional
        ``key(params) -> str``: the cache file name of a run (hex digest); default :func:`run_key`.
    on_error : {"raise", "record"}
        Stop at the first failing run, or put a :class:`RunFailure` in its place and go on (see the
        module docstring).

    Returns
    -------
    list
        ``results[i]`` belongs to ``param_list[i]`` (as JSON round-tripped values, or a
        :class:`RunFailure`).
    """
    params = [dict(p) for p in param_list]
    if scheduler is not None:
        executor = "dask"
    if executor not in _EXECUTORS:
        raise ParameterError("executor", executor, " | ".join(repr(e) for e in _EXECUTORS))
    if on_error not in _ON_ERROR:
        raise ParameterError("on_error", on_error, " | ".join(repr(e) for e in _ON_ERROR))
    keys = [run_key(func, p) if key is None else key(p) for p in params]
    results, same = _from_cache(keys, cache_dir)
    paths = [None if cache_dir is None else Path(cache_dir) / f"{k}.json" for k in keys]
    todo = [group[0] for group in same.values()]
    bar = _Progress(len(params), progress)
    bar.update(len(params) - sum(len(g) for g in same.values()))
    logger.info("batch %s: %d runs, %d to do, executor %s", _func_name(func), len(params), len(todo), executor)

    def finish(i: int, outcome: Callable[[], Any]) -> None:
        """Store run i's result (``outcome()`` returns it or raises the run's exception)."""
        try:
            value = outcome()
        except Exception as exc:
            if on_error == "raise":
                raise
            logger.warning("run %d of %s failed: %s: %s", i, _func_name(func), type(exc).__name__, exc)
            value = RunFailure(type(exc).__name__, str(exc))
        else:
            if paths[i] is not None:
                _write_cache(paths[i], func, params[i], value)
        for j in same[keys[i]]:
            results[j] = value
        bar.update(len(same[keys[i]]))

    if not todo:
        return results
    if executor == "serial":
        for i in todo:
            finish(i, lambda i=i: _call(func, params[i]))
    elif executor == "process":
        workers = max_workers or os.cpu_count() or 1
        _run_pool(func, params, todo, min(workers, len(todo)), finish)
    else:
        _run_dask(func, params, todo, scheduler, finish)
    return results


def _from_cache(keys: list[str], cache_dir) -> tuple[list, dict[str, list[int]]]:
    """The cached results (None where missing), and the runs still to do grouped by key (runs with the
    same key are done once)."""
    results: list = [None] * len(keys)
    same: dict[str, list[int]] = {}
    cache = None if cache_dir is None else Path(cache_dir)
    if cache is not None:
        cache.mkdir(parents=True, exist_ok=True)
    for i, k in enumerate(keys):
        found, value = (False, None) if cache is None else _read_cache(cache / f"{k}.json")
        if found:
            results[i] = value
        else:
            same.setdefault(k, []).append(i)
    return results, same


def _run_pool(func, params, todo, workers, finish) -> None:
    """The runs ``todo`` on a local process pool. When the batch stops early (Ctrl-C, or a failure with
    ``on_error="raise"``) the queued runs are cancelled and the pool's processes ended, so that the
    command stops at once (the runs cut short are done again on resume)."""
    before = set(multiprocessing.active_children())
    with cf.ProcessPoolExecutor(max_workers=workers) as pool:
        futures = {pool.submit(_call, func, params[i]): i for i in todo}
        started = [p for p in multiprocessing.active_children() if p not in before]
        try:
            for fut in cf.as_completed(futures):
                finish(futures[fut], fut.result)
        except BaseException:
            pool.shutdown(wait=False, cancel_futures=True)
            for process in started:
                process.terminate()
            raise


def _run_dask(func, params, todo, scheduler, finish) -> None:
    try:
        from dask.distributed import Client, as_completed
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("executor='dask' needs the optional dependency dask[distributed]: "
                          "pip install \"pymoorfem[dask]\"") from exc
    if scheduler is None:
        raise ParameterError("scheduler", None, "a Dask scheduler address or cluster for executor='dask'")
    client = Client(scheduler)
    try:
        futures = {client.submit(_call, func, params[i], pure=False): i for i in todo}
        for fut in as_completed(list(futures)):
            finish(futures[fut], fut.result)
    finally:
        client.close()
