"""Kinematics of a cable by tangential differential calculus (paper §2.1–2.2, Eqs. 2–14), in 3-D.

For a 1-D manifold the surface deformation gradient F_r = I + ∇_r u·Qᵀ (Eq. 5, Q = J/|J|², Eq. 3)
maps the reference tangent T* = J to the deformed tangent t* = F_r·J = x' (with x = X + u and
' = d/dr). Everything the cable needs follows from j = x' and |J|:

    stretch          Λ = |j| / |J|                                  (Eq. 10)
    unit tangent     t = j / |j|                                    (Eq. 7: p = t ⊗ t)
    Green strain     e = (Λ² − 1)/2, E_tang = e·T ⊗ T               (Eqs. 11–12)
    engineering      ε = Λ − 1
    stretch rate     dΛ/dt = (j̇ · t) / |J|

The kernels compute Λ and t at the quadrature points in C (``pymoorfem/kernels/cable.c``,
``stretch_and_tangent``); the strains of a stretch are here.
"""
from __future__ import annotations

import numpy as np

__all__ = ["green_strain", "engineering_strain"]


def green_strain(stretch):
    """Green–Lagrange tangential strain e = (Λ² − 1)/2 (Eq. 12, the only non-zero component)."""
    stretch = np.asarray(stretch, dtype=float)
    return 0.5 * (stretch * stretch - 1.0)


def engineering_strain(stretch):
    """Engineering strain ε = Λ − 1 (MoorDyn's strain)."""
    return np.asarray(stretch, dtype=float) - 1.0
