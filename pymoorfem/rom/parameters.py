"""Parameters of the taut vertical line and of its fairlead excitation (paper §2.6, Table 1).

Symbols
-------
rho0A   mass per unit reference length ρ0·A [kg/m]
EA      axial stiffness [N]; with λ = 0 the SVK law has 2μ = E = EA/A
L0      unstretched length [m]
A       cross-section area [m²]; only the drag diameter d = sqrt(4A/π) depends on it
eps0    axial pre-stretch ε0 [-]: the fairlead sits at Z = L0(1 + ε0) (Eq. 34b)
a_p     transverse amplitude of the fairlead motion [m]
f_p     frequency of the fairlead motion [Hz]
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import ParameterError
from ..physics.ends import HarmonicMotion, Ramp

__all__ = ["TautLineParameters", "FairleadExcitation"]


def _require_positive(name: str, value: float) -> None:
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0.0):
        raise ParameterError(name, value, "a finite number > 0")


def _require_nonnegative(name: str, value: float) -> None:
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0.0):
        raise ParameterError(name, value, "a finite number >= 0")


@dataclass(frozen=True)
class TautLineParameters:
    """Physical properties of the taut vertical line (defaults: the paper's Table 1).

    Parameters
    ----------
    mass_per_length : float
        ρ0·A [kg/m].
    axial_stiffness : float
        EA [N].
    length : float
        Unstretched length L0 [m].
    area : float
        Cross-section area A [m²], used only for the drag diameter d = sqrt(4A/π).
    prestretch : float
        Axial pre-stretch ε0 [-] imposed by the fairlead position (Eq. 34b).
    drag_coefficient : float
        Transverse drag coefficient C_d [-] of the small quadratic damping (paper §4.3: 0.01).
    water_density : float
        ρ_w [kg/m³].
    """

    mass_per_length: float = 14.145
    axial_stiffness: float = 10.0e6
    length: float = 100.0
    area: float = 0.01
    prestretch: float = 0.01
    drag_coefficient: float = 0.01
    water_density: float = 1025.0

    def __post_init__(self) -> None:
        _require_positive("mass_per_length", self.mass_per_length)
        _require_positive("axial_stiffness", self.axial_stiffness)
        _require_positive("length", self.length)
        _require_positive("area", self.area)
        _require_nonnegative("prestretch", self.prestretch)
        _require_nonnegative("drag_coefficient", self.drag_coefficient)
        _require_nonnegative("water_density", self.water_density)

    @property
    def diameter(self) -> float:
        """Equivalent drag diameter d = sqrt(4A/π) [m]."""
        return math.sqrt(4.0 * self.area / math.pi)

    @property
    def drag_factor(self) -> float:
        """c_d = ½ ρ_w C_d d [kg/m²]: the drag per reference length is c_d |u̇| u̇ [N/m]."""
        return 0.5 * self.water_density * self.drag_coefficient * self.diameter

    @property
    def green_prestrain(self) -> float:
        """Green–Lagrange pre-strain e0 = ε0 + ε0²/2 [-] (Eq. 37 with w' = ε0)."""
        return self.prestretch + 0.5 * self.prestretch ** 2

    @property
    def pretension(self) -> float:
        """Axial force of the pre-stretched SVK line, EA·e0·(1 + ε0) [N] (physics-notes)."""
        return self.axial_stiffness * self.green_prestrain * (1.0 + self.prestretch)

    def string_frequency(self, n: int) -> float:
        """Eq. (53): f_n = n/(2 L0)·sqrt(EA ε0 / ρ0A) [Hz], the linear string with tension EA ε0."""
        return n / (2.0 * self.length) * math.sqrt(
            self.axial_stiffness * self.prestretch / self.mass_per_length)


@dataclass(frozen=True, init=False)
class FairleadExcitation(HarmonicMotion):
    """Transverse harmonic motion of the fairlead, u_FL = a(t), with the paper's linear amplitude ramp:
    the :class:`~pymoorfem.physics.ends.HarmonicMotion` of one DOF about 0 with ``Ramp.LINEAR``.

    ``a(t) = a_p · r(t) · sin(2π f_p t)`` with ``r(t) = min(t / T_ramp, 1)`` and
    ``T_ramp = ramp_cycles / f_p``.  Because sin(2π f_p T_ramp) = 0 for an integer number of
    ramp cycles, a(t) and ȧ(t) are continuous; ä(t) jumps once at T_ramp.

    Parameters
    ----------
    amplitude : float
        a_p [m].
    frequency : float
        f_p [Hz].
    ramp_cycles : float
        Number of excitation cycles of the ramp [-]; 0 switches the ramp off.
    """

    def __init__(self, amplitude: float = 0.1, frequency: float = 0.4, ramp_cycles: float = 10.0):
        _require_nonnegative("amplitude", amplitude)
        _require_positive("frequency", frequency)
        _require_nonnegative("ramp_cycles", ramp_cycles)
        super().__init__(0.0, float(amplitude), float(frequency), float(ramp_cycles), Ramp.LINEAR)
