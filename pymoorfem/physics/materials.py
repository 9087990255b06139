"""Axial material laws of a cable, behind one small interface.

A law gives the axial force N(Λ) [N] as a function of the stretch Λ = |t*|/|T*| (Eq. 10), its
derivative dN/dΛ [N], and the strain energy per unit reference length W(Λ) [J/m] with dW/dΛ = N.
Internal (axial) damping adds BA·dΛ/dt (BA in N·s), as MoorDyn's BA·(dl/dt)/l.

Laws
----
``SaintVenantKirchhoff``  the paper's law (Eqs. 11–16 with λ = 0, 2μ = E): the second Piola–Kirchhoff
    stress S = E·e with the Green–Lagrange strain e = (Λ² − 1)/2 (Eq. 37), so the first Piola–Kirchhoff
    force is K = F·S, of magnitude N = EA·e·Λ; it carries compression.
``MoorDynLinear``  MoorDyn's law: N = EA·(Λ − 1) in tension and zero in compression (the switch
    is rounded off over a strain of ±1e-6, see ``SLACK_SMOOTHING``).
``Tabulated``  MoorDyn's nonlinear EA curve: tension against engineering strain ε = Λ − 1, linear
    interpolation between the points, zero in compression, and held constant past the last point
    (MoorDyn clamps the table; it does not extrapolate).
"""
from __future__ import annotations

import enum
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from ..errors import ParameterError

__all__ = ["MaterialLaw", "AxialMaterial", "SaintVenantKirchhoff", "MoorDynLinear", "Tabulated",
           "axial_force", "strain_energy_density"]


class MaterialLaw(enum.IntEnum):
    SVK = 0
    MOORDYN_LINEAR = 1
    TABULATED = 2


@dataclass(frozen=True, eq=False)
class AxialMaterial:
    """An axial law with its data.

    Attributes
    ----------
    law : MaterialLaw
    ea : float
        Axial stiffness EA [N] (for ``Tabulated``: the secant stiffness of the last table point,
        used only for scales and the initial guess).
    ba : float
        Internal axial damping coefficient [N·s], ≥ 0.
    curve_strain, curve_tension : ndarray
        The table of ``Tabulated`` (engineering strain [-], tension [N]); a (0, 0) point is prepended
        when the table starts above zero strain. Empty for the other laws.
    """

    law: MaterialLaw
    ea: float
    ba: float = 0.0
    curve_strain: np.ndarray = field(default_factory=lambda: np.zeros(1))
    curve_tension: np.ndarray = field(default_factory=lambda: np.zeros(1))

    def __post_init__(self):
        if not np.isfinite(self.ea) or self.ea <= 0:
            raise ParameterError("EA", self.ea, "a positive axial stiffness [N]")
        if not np.isfinite(self.ba) or self.ba < 0:
            raise ParameterError("BA", self.ba, "a non-negative internal damping coefficient [N·s]")

    def force(self, stretch):
        """Axial force N(Λ) [N] and dN/dΛ [N] for an array of stretches."""
        s = np.atleast_1d(np.asarray(stretch, dtype=float))
        out = np.empty((2, s.size))
        for k in range(s.size):
            out[0, k], out[1, k] = axial_force(int(self.law), self.ea, self.curve_strain,
                                               self.curve_tension, s[k])
        return out[0], out[1]

    def energy(self, stretch):
        """Strain energy per unit reference length W(Λ) [J/m]."""
        s = np.atleast_1d(np.asarray(stretch, dtype=float))
        return np.array([strain_energy_density(int(self.law), self.ea, self.curve_strain,
                                               self.curve_tension, v) for v in s])


def SaintVenantKirchhoff(ea: float, ba: float = 0.0) -> AxialMaterial:
    """The paper's Saint Venant–Kirchhoff law with λ = 0 (N = EA·e·Λ, e = (Λ² − 1)/2)."""
    return AxialMaterial(MaterialLaw.SVK, float(ea), float(ba))


def MoorDynLinear(ea: float, ba: float = 0.0) -> AxialMaterial:
    """MoorDyn's linear law: N = EA·(Λ − 1) for Λ > 1, zero in compression."""
    return AxialMaterial(MaterialLaw.MOORDYN_LINEAR, float(ea), float(ba))


def Tabulated(strain, tension, ba: float = 0.0) -> AxialMaterial:
    """MoorDyn's tabulated law from (engineering strain [-], tension [N]) points."""
    x = np.asarray(strain, dtype=float).ravel()
    y = np.asarray(tension, dtype=float).ravel()
    if x.size < 1 or x.size != y.size:
        raise ParameterError("curve", (x.size, y.size), "equal, non-zero numbers of strain and tension points")
    if np.any(np.diff(x) <= 0) or x[0] < 0:
        raise ParameterError("curve strain", x, "non-negative, strictly increasing strains")
    if np.any(y < 0) or np.any(np.diff(y) < 0):
        raise ParameterError("curve tension", y, "non-negative, non-decreasing tensions [N]")
    if x[0] > 0:
        x = np.concatenate(([0.0], x))
        y = np.concatenate(([0.0], y))
    if y[-1] <= 0:
        raise ParameterError("curve tension", y, "a table with a positive last tension")
    return AxialMaterial(MaterialLaw.TABULATED, float(y[-1] / x[-1]), float(ba), x, y)


# Tension-only laws switch their stiffness from EA to 0 at zero strain; Newton can cycle for ever
# across such a kink. Below a strain of SLACK_SMOOTHING the switch is made C¹ by a quadratic blend,
# N = EA (ε + ε_s)²/(4 ε_s) for |ε| < ε_s, which is exact for ε ≥ ε_s and moves the force of a
# slack point by at most EA·ε_s/4 (190 N for a 750 MN chain, against MN of line tension).
SLACK_SMOOTHING = 1.0e-6


@njit(cache=True, inline="always", error_model="numpy")
def _slack_blend(eps, slope):
    """The C¹ blend of a tension-only force of initial slope ``slope`` [N] near ε = 0: (N, dN/dε)."""
    es = SLACK_SMOOTHING
    if eps <= -es:
        return 0.0, 0.0
    d = eps + es
    return slope * d * d / (4.0 * es), slope * d / (2.0 * es)


@njit(cache=True, inline="always", error_model="numpy")
def axial_force(law, ea, cx, cy, stretch):
    """Axial force N(Λ) [N] and its derivative dN/dΛ [N] for the law code ``law``."""
    if law == 0:  # Saint Venant–Kirchhoff: N = EA e Λ, e = (Λ² − 1)/2
        e = 0.5 * (stretch * stretch - 1.0)
        return ea * e * stretch, ea * (stretch * stretch + e)
    eps = stretch - 1.0
    if eps < SLACK_SMOOTHING:
        slope = ea if law == 1 else (cy[1] - cy[0]) / (cx[1] - cx[0])
        return _slack_blend(eps, slope)
    if law == 1:  # MoorDyn linear, no compression
        return ea * eps, ea
    n = cx.size
    if eps >= cx[n - 1]:
        return cy[n - 1], 0.0
    k = 0
    while cx[k + 1] < eps:
        k += 1
    slope = (cy[k + 1] - cy[k]) / (cx[k + 1] - cx[k])
    return cy[k] + slope * (eps - cx[k]), slope


@njit(cache=True, error_model="numpy")
def strain_energy_density(law, ea, cx, cy, stretch):
    """Strain energy per unit reference length W(Λ) [J/m], with dW/dΛ = N(Λ)."""
    if law == 0:
        e = 0.5 * (stretch * stretch - 1.0)
        return 0.5 * ea * e * e
    eps = stretch - 1.0
    es = SLACK_SMOOTHING
    if eps <= -es:
        return 0.0
    if eps < es:
        slope = ea if law == 1 else (cy[1] - cy[0]) / (cx[1] - cx[0])
        d = eps + es
        return slope * d * d * d / (12.0 * es)
    correction = (ea if law == 1 else (cy[1] - cy[0]) / (cx[1] - cx[0])) * es * es / 6.0
    if law == 1:
        return 0.5 * ea * eps * eps + correction
    n = cx.size
    w = 0.0
    for k in range(n - 1):
        if eps <= cx[k]:
            break
        hi = min(eps, cx[k + 1])
        slope = (cy[k + 1] - cy[k]) / (cx[k + 1] - cx[k])
        d = hi - cx[k]
        w += cy[k] * d + 0.5 * slope * d * d
    if eps > cx[n - 1]:
        w += cy[n - 1] * (eps - cx[n - 1])
    return w + correction
