"""Where the static Newton starts a line: the analytic elastic catenary between its end points when that
exists, else the straight chord.

The catenary (:func:`pymoorfem.physics.catenary.catenary_positions`) needs a sinking line (w > 0) and a
horizontal span; a neutrally buoyant, weightless or buoyant line, a line hanging vertically, or one whose
catenary equations do not converge starts straight, its nodes spread along the chord by unstretched arc
length. When the chord is shorter than the line, that straight start holds the line in compression: a
tension-only law then has no stiffness at all there, and the static solver starts from a
compression-resisting warm start instead (:func:`pymoorfem.solvers.static.solve_static`).
"""
from __future__ import annotations

import logging
from typing import NamedTuple

import numpy as np

from ..errors import ConvergenceError, ParameterError
from ..physics.catenary import catenary_positions

__all__ = ["LineStart", "line_start"]

log = logging.getLogger(__name__)

#: a horizontal span below this fraction of the length is a vertical line (no catenary)
VERTICAL_SPAN = 1e-6


class LineStart(NamedTuple):
    """A line's starting shape: nodal positions (n, 3) [m], whether they are the catenary, and whether the
    start holds the line in compression (straight over a chord shorter than the line)."""

    positions: np.ndarray
    catenary: bool
    compressed: bool


def line_start(end_a, end_b, length: float, s, weight: float, ea: float, seabed_z=None,
               name: str = "line") -> LineStart:
    """The starting shape of a line from ``end_a`` (s = 0) to ``end_b`` (s = ``length``).

    Parameters
    ----------
    end_a, end_b : array (3,)
        End positions [m].
    length : float
        Unstretched length L [m].
    s : array (n,)
        Unstretched arc lengths of the nodes, 0 … L [m].
    weight : float
        Submerged weight per unit length w [N/m] (≤ 0: no catenary).
    ea : float
        Axial stiffness EA [N].
    seabed_z : float or None
        The seabed plane [m] (contact is allowed when the lower end lies on it).
    name : str
        Names the line in log messages.
    """
    a = np.asarray(end_a, dtype=float)
    b = np.asarray(end_b, dtype=float)
    s = np.asarray(s, dtype=float)
    if weight > 0 and np.hypot(*(b - a)[:2]) > VERTICAL_SPAN * length:
        try:
            with np.errstate(all="ignore"):
                pos, _ = catenary_positions(a, b, length, weight, ea, s, seabed_z)
            if np.all(np.isfinite(pos)):
                return LineStart(pos, True, False)
            log.info("%s: the catenary guess is not finite; starting straight", name)
        except (ConvergenceError, ParameterError, ArithmeticError, ValueError) as exc:
            # the catenary equations have no usable solution: start straight (a programming error still raises)
            log.info("%s: catenary guess failed (%s); starting straight", name, exc)
    frac = s / s[-1]
    pos = a[None, :] + frac[:, None] * (b - a)[None, :]
    return LineStart(pos, False, bool(np.linalg.norm(b - a) < length))
