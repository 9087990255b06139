"""What a :class:`~pymoorfem.system.system.System` hands out is finite and physically possible.

The bounds are :mod:`pymoorfem.limits`'s: a coupling step ``dt`` is finite and needs at most
:data:`~pymoorfem.limits.MAX_INTERNAL_STEPS` internal steps; after Init and after every step each line's
force on its end points is finite and at most :data:`~pymoorfem.limits.MAX_TENSION_OVER_EA` times its EA,
and the loads on the coupled objects are finite.  A violation is an error naming the line (its number,
the input file and the line of the file that defines it) and the time, never a result: where MoorDyn
reports NaN (``MOORDYN_NAN_ERROR``), so does pymoorfem (:class:`~pymoorfem.errors.NaNError`).
"""
from __future__ import annotations

import math

import numpy as np

from ..errors import NaNError, ParameterError
from ..limits import MAX_INTERNAL_STEPS, MAX_TENSION_OVER_EA

__all__ = ["check_step", "check_results", "non_finite_lines"]


def check_step(dt: float, internal_dt: float) -> None:
    """A coupling step ``dt`` [s] is finite (<= 0 integrates nothing), and with the internal step
    ``internal_dt`` [s] (0: one step) it needs at most MAX_INTERNAL_STEPS internal steps."""
    if not math.isfinite(dt):
        raise ParameterError("dt", dt, "a finite time step [s]")
    if dt > 0 and internal_dt > 0 and dt / internal_dt > MAX_INTERNAL_STEPS:
        raise ParameterError("pmf_dt", internal_dt,
                             f"an internal step of at least dt / {MAX_INTERNAL_STEPS} = {dt / MAX_INTERNAL_STEPS:g} s "
                             f"for the coupling step dt = {dt:g} s: {math.ceil(dt / internal_dt)} internal steps "
                             f"would be above the limit (pymoorfem.limits.MAX_INTERNAL_STEPS)")


def _where(system, i: int) -> str:
    """Line index i as the input names it: ``line 3 (file.dat:27)``."""
    model = system.model
    row = model.lines[i].line if i < len(model.lines) else None
    return f"line {system.lines[i].id} ({model.path}:{row})" if row is not None else f"line {system.lines[i].id}"


def non_finite_lines(system, ends) -> NaNError:
    """The error for end reactions ``ends`` (n_lines·6 values) holding NaN or infinity, naming the lines."""
    bad = [i for i in range(len(system.lines)) if not np.isfinite(ends[6 * i:6 * i + 6]).all()]
    names = ", ".join(_where(system, i) for i in bad) or "a line"
    return NaNError(f"non-finite force of {names} on its end points", time=system.time)


def check_results(system) -> None:
    """Raise NaNError when a line's end force is above MAX_TENSION_OVER_EA × EA or a coupled load is not
    finite (after Init and every Step)."""
    reactions = system.end_reactions
    for i, sl in enumerate(system.lines):
        force = float(np.max(np.linalg.norm(reactions[i], axis=1)))
        limit = MAX_TENSION_OVER_EA * float(sl.cable.section.material.ea)
        if not np.isfinite(force):
            raise NaNError(f"the force of {_where(system, i)} on its end points is not finite", time=system.time)
        if not force <= limit:
            raise NaNError(f"the force of {_where(system, i)} on its end points, {force:.4g} N, is above "
                           f"{MAX_TENSION_OVER_EA:g} EA = {limit:.4g} N, more than any rope, wire or chain can "
                           f"carry (pymoorfem.limits.MAX_TENSION_OVER_EA): the input or the motion of the coupled "
                           f"objects (a jump?) is not physical", time=system.time)
    f = system.forces()
    if not np.isfinite(f).all():
        raise NaNError("non-finite load on the coupled objects", time=system.time)
