"""The internal time step of a system and its CFL number, in MoorDyn's terms (``dtM``, ``CFL``,
``MoorDyn_GetDt``/``SetDt``/``GetCFL``/``SetCFL``).

A coupling step of Δt is integrated in internal steps h = min(dt, what remains of Δt) of pymoorfem's
implicit generalised-α scheme, whatever time scheme the file or the host names; dt = 0 means one implicit
step per coupling step. dt is the file's ``pmf_dt`` (default 0), or what a host sets with
``MoorDyn_SetDt``/``SetCFL``. A file's ``dtM`` and ``CFL`` are MoorDyn's explicit-scheme step and its
stability target: they do not set the implicit scheme's step (it needs no stability limit, and taking
MoorDyn's step would only cost time); they are reported as not honoured when the file is read.

The CFL number of a line is MoorDyn's: the internal step over the period of the axial oscillation of one
of its segments,

    CFL = dt / T_seg,    T_seg = 2π l / c,    l = L/N,    c = √(EA/m),

(EA the axial stiffness [N], m the mass per length [kg/m], L the unstretched length [m], N the segment
count), i.e. the Courant number c·dt/l over 2π. A system's CFL is the largest over its lines; setting a
CFL sets dt to the smallest CFL·T_seg over the lines, as MoorDyn's ``SetCFL`` does. A line's T_seg
follows its run-time length and EA (:mod:`pymoorfem.system.line_properties`).
"""
from __future__ import annotations

import numpy as np

from ..errors import ParameterError

__all__ = ["segment_period", "cfl_of", "dt_for_cfl", "file_dt"]


def segment_period(line) -> float:
    """T_seg = 2π (L/N) / √(EA/m) of a SystemLine [s]."""
    section = line.cable.section
    c = np.sqrt(section.material.ea / section.mass_per_length)
    return float(2.0 * np.pi * line.unstretched_length / line.n_segments / c)


def cfl_of(lines, dt: float) -> float:
    """The CFL number of an internal step dt [s] over ``lines``: max dt/T_seg (0 for dt = 0)."""
    if not lines or dt <= 0:
        return 0.0
    return max(float(dt) / segment_period(line) for line in lines)


def dt_for_cfl(lines, cfl: float) -> float:
    """The internal step [s] of CFL number ``cfl`` over ``lines``: min CFL·T_seg."""
    cfl = float(cfl)
    if not (np.isfinite(cfl) and cfl > 0):
        raise ParameterError("CFL", cfl, "a positive, finite CFL number")
    if not lines:
        raise ParameterError("CFL", cfl, "a system with lines (the CFL number is a line's)")
    return min(cfl * segment_period(line) for line in lines)


def file_dt(options, lines) -> float:
    """The internal step a file asks for [s]: its ``pmf_dt`` (0: one implicit step per coupling step)."""
    return float(options["pmf_dt"])
