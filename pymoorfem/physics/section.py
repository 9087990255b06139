"""The cross-section of a line: what MoorDyn calls a line type.

Symbols: d volume-equivalent diameter [m], m mass per unit unstretched length [kg/m], A_d = π d²/4
displaced area [m²], Cd and CdAx normal and axial drag coefficients (on d·l and π·d·l, as MoorDyn),
Ca and CaAx normal and axial added-mass coefficients (the paper neglects added mass; MoorDyn has it).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from .bending import BendingCurve
from .materials import AxialMaterial

__all__ = ["LineSection"]


@dataclass(frozen=True, eq=False)
class LineSection:
    """Diameter, mass, material and hydrodynamic coefficients of a line.

    Attributes
    ----------
    diameter : float           d [m], > 0
    mass_per_length : float    m [kg/m] per unit unstretched length, > 0
    material : AxialMaterial
    cd, cdax : float           normal / axial drag coefficients [-]
    ca, caax : float           normal / axial added-mass coefficients [-]
    area : float or None       structural area for stresses [m²]; defaults to π d²/4
    ei : float                 bending stiffness EI [N·m²], ≥ 0 (0: a cable); with ``bending_curve``, set to its
                               reference stiffness (the steepest slope of the table)
    bending_curve : BendingCurve or None
                               a nonlinear bending stiffness: MoorDyn's moment–curvature table
    """

    diameter: float
    mass_per_length: float
    material: AxialMaterial
    cd: float = 0.0
    cdax: float = 0.0
    ca: float = 0.0
    caax: float = 0.0
    area: float | None = None
    ei: float = 0.0
    bending_curve: BendingCurve | None = None

    def __post_init__(self):
        if self.bending_curve is not None:
            object.__setattr__(self, "ei", self.bending_curve.reference_stiffness)
        if not np.isfinite(self.diameter) or self.diameter <= 0:
            raise ParameterError("diameter", self.diameter, "a positive diameter [m]")
        if not np.isfinite(self.mass_per_length) or self.mass_per_length <= 0:
            raise ParameterError("mass_per_length", self.mass_per_length, "a positive mass per length [kg/m]")
        for name in ("cd", "cdax", "ca", "caax"):
            v = getattr(self, name)
            if not np.isfinite(v) or v < 0:
                raise ParameterError(name, v, "a finite, non-negative coefficient")
        if not (np.isfinite(self.ei) and self.ei >= 0):
            raise ParameterError("ei", self.ei, "a finite, non-negative bending stiffness EI [N·m²]")
        if self.area is not None and not (self.area > 0):
            raise ParameterError("area", self.area, "a positive area [m²]")

    @property
    def displaced_area(self) -> float:
        """A_d = π d²/4 [m²]."""
        return 0.25 * np.pi * self.diameter ** 2

    @property
    def structural_area(self) -> float:
        return self.displaced_area if self.area is None else float(self.area)

    def submerged_weight(self, gravity: float, water_density: float) -> float:
        """Weight minus buoyancy per unit unstretched length, (m − ρ_w A_d) g [N/m] (Eqs. 19–20)."""
        return (self.mass_per_length - water_density * self.displaced_area) * gravity
