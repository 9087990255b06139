"""Line properties a host changes during a simulation: MoorDyn's winch (a line's unstretched length and
its rate of change) and its constant axial stiffness EA (``SetLineUnstretchedLength``,
``SetLineUnstretchedLengthVel``, ``SetLineConstantEA``).

As in MoorDyn, a new length is shared equally by the line's segments (l = L/N), so each element's
reference length, mass and weight follow it, while the nodes stay where they are: the stretch, and with it
the tension, changes at once (:meth:`pymoorfem.physics.cable_stack.CableStack.set_reference_length`). A line
reeled at a rate L̇ [m/s] gets the length of the end of every internal step before the step is solved,
L(t + h) = L(t) + L̇ h, so the length changes continuously over a coupling step. The line's damping BA is
kept (MoorDyn keeps it too). A line reeled in to zero length is an error.
"""
from __future__ import annotations

import numpy as np

from ..errors import ParameterError

__all__ = ["LineProperties"]


class LineProperties:
    """The run-time lengths, reeling rates and EA of a system's lines.

    Parameters
    ----------
    lines : list of SystemLine
        The system's lines (their ``unstretched_length`` is kept up to date).
    stack : CableStack
        The kernels' data of the same lines, changed in place.
    """

    def __init__(self, lines, stack):
        self.lines = lines
        self.stack = stack
        #: L̇ of every line [m/s]
        self.rates = np.zeros(len(lines))
        self._reeling = False

    def length(self, i: int) -> float:
        """The unstretched length of line index i [m]."""
        return float(self.lines[i].unstretched_length)

    def axial_stiffness(self, i: int) -> float:
        """The constant EA of line index i [N]."""
        return float(self.lines[i].cable.section.material.ea)

    def set_length(self, i: int, length: float) -> None:
        """Give line index i the unstretched length ``length`` [m]."""
        length = float(length)
        if not (np.isfinite(length) and length > 0):
            raise ParameterError(f"unstretched length of line {self.lines[i].id}", length,
                                 "a positive, finite length [m]")
        self.stack.set_reference_length(i, length)
        self.lines[i].unstretched_length = length

    def set_rate(self, i: int, rate: float) -> None:
        """Reel line index i at ``rate`` [m/s] (negative: in) from now on."""
        rate = float(rate)
        if not np.isfinite(rate):
            raise ParameterError(f"unstretched length rate of line {self.lines[i].id}", rate,
                                 "a finite rate [m/s]")
        self.rates[i] = rate
        self._reeling = bool(np.any(self.rates != 0.0))

    def set_axial_stiffness(self, i: int, ea: float) -> None:
        """Give line index i the axial stiffness ``ea`` [N] (a tabulated law keeps its curve)."""
        ea = float(ea)
        if not (np.isfinite(ea) and ea > 0):
            raise ParameterError(f"EA of line {self.lines[i].id}", ea, "a positive, finite axial stiffness [N]")
        self.stack.set_axial_stiffness(i, ea)

    @property
    def reeling(self) -> bool:
        """Whether any line is being reeled."""
        return self._reeling

    def reel(self, h: float) -> None:
        """Advance the length of every reeled line by L̇·h [m] (h [s]: the coming internal step)."""
        for i in np.flatnonzero(self.rates):
            new = self.length(i) + self.rates[i] * h
            if not new > 0:
                raise ParameterError(f"unstretched length of line {self.lines[i].id}", new,
                                     "a positive length: the line has been reeled in completely")
            self.set_length(i, new)

    # ------------------------------------------------------------------ state
    def values(self) -> np.ndarray:
        """(length [m], rate [m/s], EA [N]) of every line, flattened, for a saved state."""
        return np.array([[self.length(i), self.rates[i], self.axial_stiffness(i)]
                         for i in range(len(self.lines))], dtype=float).ravel()

    def restore(self, values) -> None:
        """Set what :meth:`values` saved (only what differs, so that an unchanged line stays bit for bit)."""
        table = np.asarray(values, dtype=float).reshape(len(self.lines), 3)
        for i, (length, rate, ea) in enumerate(table):
            if length != self.length(i):
                self.set_length(i, length)
            if ea != self.axial_stiffness(i):
                self.set_axial_stiffness(i, ea)
            self.set_rate(i, rate)
