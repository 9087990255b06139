"""What MoorDyn's API changes in a system during a run: a line's unstretched length, its reeling rate and its
axial stiffness (MoorDyn's winch and ``SetLineConstantEA``, :mod:`pymoorfem.system.line_properties`), the internal
time step or its CFL number (``SetDt``/``SetCFL``, :mod:`pymoorfem.system.time_step`) and the time scheme's name
(``SetTimeScheme``: recorded, the integration stays generalised-α).

:class:`RunSettings` is mixed into :class:`~pymoorfem.system.system.System`, whose lines, problem, state and end
forces it updates after a change.
"""
from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from ..io.time_schemes import DEFAULT_TIME_SCHEME, SchemeName, parse_time_scheme
from . import time_step

__all__ = ["RunSettings", "file_time_scheme"]


class RunSettings:
    """The run-time settings of a system (mixed into :class:`~pymoorfem.system.system.System`)."""

    def set_line_unstretched_length(self, i: int, length: float) -> None:
        """MoorDyn_SetLineUnstretchedLength for line index i [m] (:mod:`pymoorfem.system.line_properties`)."""
        self.line_properties.set_length(i, length)
        self._lines_changed()

    def set_line_unstretched_length_rate(self, i: int, rate: float) -> None:
        """MoorDyn_SetLineUnstretchedLengthVel: reel line index i at ``rate`` [m/s] from the next step on."""
        self.line_properties.set_rate(i, rate)

    def set_line_axial_stiffness(self, i: int, ea: float) -> None:
        """MoorDyn_SetLineConstantEA for line index i [N]."""
        self.line_properties.set_axial_stiffness(i, ea)
        self._lines_changed()

    def _lines_changed(self, refresh: bool = True) -> None:
        """After a change of the lines' data: forget kept factors, rescale the Newton tests, and (unless a
        step is about to be solved) refresh the forces of the current state."""
        self.problem.forget()
        self.problem.element_load, self.problem.step_tolerance = self._problem_scales()
        self._end_forces.set_limits(self._axial_stiffness())
        self._carry_slow_stretch()
        if refresh:
            self._refresh_forces()

    def _axial_stiffness(self) -> list[float]:
        """EA of every line [N] (the limits of the end forces)."""
        return [sl.cable.section.material.ea for sl in self.lines]

    def _carry_slow_stretch(self) -> None:
        """When a viscoelastic line's unstretched length changes, MoorDyn keeps each segment's static-branch
        stretch dl_1 [m]: the strain ε₁ = dl_1/l of the state scales by L_old/L_new."""
        lengths = np.array([sl.unstretched_length for sl in self.lines], dtype=float)
        old, self._slow_lengths = getattr(self, "_slow_lengths", None), lengths
        state = getattr(self, "state", None)
        if old is None or state is None or state.internal is None or np.array_equal(old, lengths):
            return
        stack = self.problem.stack
        internal = state.internal.copy()
        slow = internal[:stack.viscoelastic.slow_strain.size].reshape(stack.viscoelastic.slow_strain.shape)
        first = stack.mesh.first_element
        for k in np.flatnonzero(old != lengths):
            slow[first[k]:first[k + 1]] *= old[k] / lengths[k]
        state.internal = internal
        self.problem.use_internal(state)

    @property
    def cfl(self) -> float:
        """MoorDyn's CFL number of the internal step (:mod:`pymoorfem.system.time_step`; 0 when there is
        one implicit step per coupling step)."""
        return time_step.cfl_of(self.lines, self.internal_dt)

    def set_internal_dt(self, dt: float) -> None:
        """MoorDyn_SetDt: the internal step [s] (0: one implicit step per coupling step)."""
        dt = float(dt)
        if not (np.isfinite(dt) and dt >= 0):
            raise ParameterError("dt", dt, "a non-negative, finite time step [s]")
        self.internal_dt = dt

    def set_cfl(self, cfl: float) -> None:
        """MoorDyn_SetCFL: the internal step of CFL number ``cfl`` (the smallest over the lines)."""
        self.internal_dt = time_step.dt_for_cfl(self.lines, cfl)

    def set_time_scheme(self, name: str) -> SchemeName:
        """MoorDyn_SetTimeScheme: any name MoorDyn accepts (ParameterError otherwise) is recorded; the
        integration stays generalised-α."""
        self.time_scheme = parse_time_scheme(name)
        return self.time_scheme


def file_time_scheme(options) -> SchemeName:
    """The file's tScheme when MoorDyn accepts it, else MoorDyn's RK2 (the reader has warned)."""
    try:
        return parse_time_scheme(options["tScheme"])
    except ParameterError:
        return parse_time_scheme(DEFAULT_TIME_SCHEME)
