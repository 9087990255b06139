"""What every ``pymoorfem bench`` case measures besides speed: the machine, what numba compiled on the
first (cold) run and how long it took, and how far a result is from its reference.

The rule of the benchmarks: a case runs its work once before it times it (the *first run*: the C kernels
built at install are loaded, numpy and scipy make their first calls, and numba compiles what is still
numba, none of it on the path of a coupled run: the ROM's and a few studies' functions, which load from
numba's on-disk cache after their first use), reports that first run beside the timed one, and reports
the accuracy of what it timed.
"""
from __future__ import annotations

import os
import platform
import time
from dataclasses import dataclass, field

import numpy as np
from numba.core import event

__all__ = ["describe_machine", "CompileRecord", "FirstRun", "range_difference", "value_range"]


def describe_machine() -> dict:
    """CPU model, core count, Python version and platform of this machine."""
    cpu = platform.processor() or "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(),
            "platform": platform.platform()}


class CompileRecord(event.Listener):
    """The numba compilations made inside a ``with`` block: which functions, for which argument types,
    and the seconds spent (a kernel compiled as part of another counts inside its caller's time).

    A kernel loaded from numba's on-disk cache is not compiled and is not listed; its loading time is in
    the first run's time all the same.
    """

    def __init__(self):
        self.compiled: list[str] = []
        self.seconds = 0.0
        self._depth = 0
        self._start = 0.0
        self._installed = None

    def on_start(self, ev):
        if self._depth == 0:
            self._start = time.perf_counter()
        self._depth += 1
        d = ev.data["dispatcher"].py_func
        self.compiled.append(f"{d.__module__}.{d.__qualname__}")

    def on_end(self, ev):
        self._depth -= 1
        if self._depth == 0:
            self.seconds += time.perf_counter() - self._start

    def __enter__(self) -> "CompileRecord":
        self._installed = event.install_listener("numba:compile", self)
        self._installed.__enter__()
        return self

    def __exit__(self, *exc):
        self._installed.__exit__(*exc)
        return False

    def summary(self) -> dict:
        """``{"functions": pymoorfem's compiled functions (sorted, unique), "compilations": how many
        compilations in all (numba's own library functions that ours call included), "compile_s": seconds}``."""
        ours = sorted({name for name in self.compiled if name.startswith("pymoorfem.")})
        return {"functions": ours, "compilations": len(self.compiled), "compile_s": self.seconds}


@dataclass
class FirstRun:
    """The untimed first run of a case's work and the same work repeated warm.

    ``cold_s`` is the first run's wall time (compilation or cache loading included), ``warm_s`` the same
    work once compiled; ``compiled`` the :meth:`CompileRecord.summary` of the first run.
    """

    cold_s: float = 0.0
    warm_s: float = 0.0
    compiled: dict = field(default_factory=dict)

    def report(self, **extra) -> dict:
        return {"cold_s": self.cold_s, "warm_s": self.warm_s, "first_run_overhead_s": self.cold_s - self.warm_s,
                **self.compiled, **extra}


def range_difference(ours, reference) -> dict:
    """How far a [min, max] range is from a reference one, in % of the reference's width.

    Returns ``{"min_pct": 100 (min − min_ref)/(max_ref − min_ref), "max_pct": … the same for max}``.
    """
    lo, hi = (float(v) for v in ours)
    lo_ref, hi_ref = (float(v) for v in reference)
    width = hi_ref - lo_ref
    if not width > 0:
        return {"min_pct": None, "max_pct": None}
    return {"min_pct": 100.0 * (lo - lo_ref) / width, "max_pct": 100.0 * (hi - hi_ref) / width}


def value_range(values) -> list[float]:
    """[min, max] of an array, as floats."""
    v = np.asarray(values, dtype=float)
    return [float(v.min()), float(v.max())]
