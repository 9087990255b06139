"""Reference (stress-free) curves X(r) of a line: callables r -> array (len(r), 3) [m].

For a cable without bending stiffness the equilibrium depends on the reference curve only through
its length and the mass per unit reference length, so MoorDyn lines use a straight reference of the
unstretched length; the curve still matters for the discrete answer and for the initial guess.
"""
from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from .catenary import catenary_positions

__all__ = ["straight", "parabola", "catenary", "parametric"]


def straight(start, end, length: float | None = None):
    """Unit-speed straight reference from ``start`` towards ``end``; r ∈ [0, length] [m].

    ``length`` defaults to |end − start|; a longer line simply overshoots ``end`` in its reference state.
    """
    a = np.asarray(start, dtype=float)
    d = np.asarray(end, dtype=float) - a
    n = np.linalg.norm(d)
    if n == 0:
        raise ParameterError("end", end, "a point different from start")
    e = d / n
    if length is not None and not (length > 0):
        raise ParameterError("length", length, "a positive length [m]")

    def curve(r):
        r = np.asarray(r, dtype=float)
        return a[None, :] + r[:, None] * e[None, :]

    curve.length = float(n if length is None else length)
    return curve


def parabola(start, end, sag: float):
    """X(r) = start + r (end − start) − 4·sag·r(1 − r) ẑ, r ∈ [0, 1] (sag [m] below the chord)."""
    a = np.asarray(start, dtype=float)
    d = np.asarray(end, dtype=float) - a

    def curve(r):
        r = np.asarray(r, dtype=float)
        X = a[None, :] + r[:, None] * d[None, :]
        X[:, 2] -= 4.0 * sag * r * (1.0 - r)
        return X

    return curve


def catenary(anchor, fairlead, length: float, weight: float, seabed_z=None):
    """Unit-speed reference along the shape of the inextensible catenary through ``anchor`` and
    ``fairlead`` (with seabed contact when the anchor is on ``seabed_z``); r ∈ [0, length] [m]."""
    def curve(r):
        pos, _ = catenary_positions(anchor, fairlead, length, weight, 1e30 * max(weight, 1.0),
                                    np.asarray(r, dtype=float), seabed_z)
        return pos

    curve.length = float(length)
    return curve


def parametric(fn):
    """Any callable r -> (len(r), 3) or (len(r), 2) (a 2-D curve in the x–z plane)."""
    def curve(r):
        X = np.asarray(fn(np.asarray(r, dtype=float)), dtype=float)
        if X.ndim == 2 and X.shape[1] == 2:
            X = np.stack([X[:, 0], np.zeros(len(X)), X[:, 1]], axis=1)
        return X

    return curve
