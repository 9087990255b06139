"""The analytic elastic catenary with (frictionless) seabed contact, for a line of unstretched length L,
submerged weight w per unit length and axial stiffness EA (tension T = EA·ε, MoorDyn's law).

With H the horizontal tension and V the vertical tension at the fairlead, and a line hanging from the
anchor (s = 0) to the fairlead (s = L) over a horizontal span X_F and a rise Z_F:

* fully suspended (V_A = V − wL is the vertical tension at the anchor):
    X_F = (H/w)[asinh(V/H) − asinh(V_A/H)] + HL/EA
    Z_F = (H/w)[√(1 + (V/H)²) − √(1 + (V_A/H)²)] + (VL − wL²/2)/EA
* resting on the seabed over L_B = L − V/w (when the anchor is on the seabed and V < wL):
    X_F = L_B + (H/w) asinh(V/H) + HL/EA
    Z_F = (H/w)[√(1 + (V/H)²) − 1] + V²/(2EA w)

These are the classical equations (e.g. Jonkman 2007; MoorPy's catenary routine solves the same ones).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ConvergenceError, ParameterError

__all__ = ["Catenary", "solve_catenary", "catenary_positions"]


@dataclass(frozen=True)
class Catenary:
    """A solved catenary in its vertical plane (x horizontal from the anchor, z up from the anchor).

    Attributes
    ----------
    H : float            horizontal tension [N]
    V : float            vertical tension at the fairlead [N]
    length, weight, ea : the line's L [m], w [N/m], EA [N]
    contact : bool       whether part of the line rests on the seabed
    """

    H: float
    V: float
    length: float
    weight: float
    ea: float
    contact: bool

    @property
    def grounded_length(self) -> float:
        """Length resting on the seabed L_B [m]."""
        return max(self.length - self.V / self.weight, 0.0) if self.contact else 0.0

    @property
    def fairlead_tension(self) -> float:
        return float(np.hypot(self.H, self.V))

    @property
    def anchor_tension(self) -> float:
        if self.contact and self.grounded_length > 0:
            return float(self.H)
        return float(np.hypot(self.H, self.V - self.weight * self.length))

    def tension(self, s) -> np.ndarray:
        """Tension T(s) [N] at unstretched arc length s from the anchor."""
        s = np.asarray(s, dtype=float)
        if self.contact and self.grounded_length > 0:
            vs = np.maximum(self.weight * (s - self.grounded_length), 0.0)
        else:
            vs = self.V - self.weight * self.length + self.weight * s
        return np.hypot(self.H, vs)

    def profile(self, s) -> tuple[np.ndarray, np.ndarray]:
        """Horizontal and vertical coordinates (x(s), z(s)) [m] relative to the anchor."""
        s = np.asarray(s, dtype=float)
        H, w, EA, L = self.H, self.weight, self.ea, self.length
        if self.contact and self.grounded_length > 0:
            LB = self.grounded_length
            sh = np.maximum(s - LB, 0.0)
            x = np.where(s <= LB, s, LB + (H / w) * np.arcsinh(w * sh / H)) + H * s / EA
            z = (H / w) * (np.sqrt(1.0 + (w * sh / H) ** 2) - 1.0) + w * sh * sh / (2.0 * EA)
            return x, z
        VA = self.V - w * L
        x = (H / w) * (np.arcsinh((VA + w * s) / H) - np.arcsinh(VA / H)) + H * s / EA
        z = (H / w) * (np.sqrt(1.0 + ((VA + w * s) / H) ** 2) - np.sqrt(1.0 + (VA / H) ** 2)) \
            + (VA * s + 0.5 * w * s * s) / EA
        return x, z


def _span(H, V, L, w, EA, contact):
    if contact and V < w * L:
        LB = L - V / w
        xf = LB + (H / w) * np.arcsinh(V / H) + H * L / EA
        zf = (H / w) * (np.sqrt(1.0 + (V / H) ** 2) - 1.0) + V * V / (2.0 * EA * w)
    else:
        VA = V - w * L
        xf = (H / w) * (np.arcsinh(V / H) - np.arcsinh(VA / H)) + H * L / EA
        zf = (H / w) * (np.sqrt(1.0 + (V / H) ** 2) - np.sqrt(1.0 + (VA / H) ** 2)) + (V * L - 0.5 * w * L * L) / EA
    return xf, zf


def solve_catenary(xf: float, zf: float, length: float, weight: float, ea: float,
                   seabed_contact: bool = True) -> Catenary:
    """Solve the catenary equations for (H, V) given the span ``xf`` > 0 and rise ``zf`` ≥ 0 [m].

    ``seabed_contact`` allows the line to rest on a seabed through the anchor (the anchor must be on it).
    """
    # imported here, not at the top: scipy.optimize costs ~0.5 s, and only a line's start shape (at Create)
    # needs it, so that ``import pymoorfem.moordyn`` does not pay for it
    from scipy.optimize import root

    for name, val in (("length", length), ("weight", weight), ("EA", ea)):
        if not (np.isfinite(val) and val > 0):
            raise ParameterError(name, val, "a positive finite value")
    if not (xf > 0):
        raise ParameterError("xf", xf, "a positive horizontal span [m]")
    if zf < 0:
        raise ParameterError("zf", zf, "a non-negative rise of the fairlead above the anchor [m]")
    L, w = float(length), float(weight)
    chord = np.hypot(xf, zf)
    lam0 = 0.2 if L <= chord else np.sqrt(3.0 * ((L * L - zf * zf) / (xf * xf) - 1.0))
    H0 = max(abs(w * xf / (2.0 * lam0)), 1e-6 * w * L)
    V0 = 0.5 * w * (zf / np.tanh(lam0) + L)

    def fun(p):
        H = np.exp(p[0])
        x, z = _span(H, p[1], L, w, ea, seabed_contact)
        return [(x - xf) / L, (z - zf) / L]

    best = None
    for guess in ((np.log(H0), V0), (np.log(H0), w * L), (np.log(w * L), 0.5 * w * L)):
        for method in ("hybr", "lm"):
            sol = root(fun, guess, method=method, tol=1e-15)
            res = np.max(np.abs(fun(sol.x)))
            if best is None or res < best[0]:
                best = (res, sol.x)
            if res < 1e-12:
                H, V = float(np.exp(sol.x[0])), float(sol.x[1])
                return Catenary(H, V, L, w, float(ea), bool(seabed_contact and V < w * L))
    raise ConvergenceError("the catenary equations did not converge", residual_history=[best[0]])


def catenary_positions(anchor, fairlead, length, weight, ea, s, seabed_z=None) -> tuple[np.ndarray, Catenary]:
    """3-D positions [m] at unstretched arc lengths ``s`` (0 at ``anchor``) of the hanging line.

    The end lower down is treated as the anchor; seabed contact is allowed when that end lies on the
    seabed plane ``seabed_z``.
    """
    A = np.asarray(anchor, dtype=float)
    B = np.asarray(fairlead, dtype=float)
    s = np.asarray(s, dtype=float)
    flipped = B[2] < A[2]
    lo, hi = (B, A) if flipped else (A, B)
    s_lo = length - s if flipped else s
    d = hi - lo
    xf = float(np.hypot(d[0], d[1]))
    zf = float(d[2])
    contact = seabed_z is not None and np.isfinite(seabed_z) and abs(lo[2] - seabed_z) < 1e-6 * max(1.0, abs(seabed_z))
    cat = solve_catenary(xf, zf, length, weight, ea, seabed_contact=contact)
    x, z = cat.profile(s_lo)
    eh = d[:2] / xf
    pos = np.empty((s.size, 3))
    pos[:, 0] = lo[0] + x * eh[0]
    pos[:, 1] = lo[1] + x * eh[1]
    pos[:, 2] = lo[2] + z
    return pos, cat
