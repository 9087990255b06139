"""pymoorfem's extensions to the ``moordyn`` module: the coupled stiffness, damping and mass of a system.

``GetCoupledStiffness(system)`` is K = −∂f/∂x of the coupled forces f with respect to the coupled DOFs x
(MoorDyn's coupled order, ``CoupledDOFNames``), every internal unknown condensed, at the system's current
state (after ``Init``: the static equilibrium); ``GetCoupledDamping`` and ``GetCoupledMass`` are −∂f/∂ẋ
and −∂f/∂ẍ with the internal unknowns following statically (:mod:`pymoorfem.system.linearize`). Each
returns NCoupledDOF rows of NCoupledDOF floats, as nested tuples (the ``moordyn`` module's style), in
N/m, N/rad, N·m/m, N·m/rad (stiffness), N·s/m … (damping), kg, kg·m, kg·m² (mass).
"""
from __future__ import annotations

from .core import _guard, _instance

__all__ = ["GetCoupledStiffness", "GetCoupledDamping", "GetCoupledMass"]


def _matrix(instance, which: str, what: str):
    # imported here: system.linearize pulls in scipy.sparse.linalg (~0.15 s), which ``import pymoorfem.moordyn``
    # need not pay for; only these extensions use it
    from ..system.linearize import coupled_matrices
    s = _instance(instance).check()
    m = _guard(lambda: getattr(coupled_matrices(s), which), what)
    return tuple(tuple(float(v) for v in row) for row in m)


def GetCoupledStiffness(instance):
    """K = −∂f/∂x [N/m, N/rad, N·m/m, N·m/rad] at the current state (extension)."""
    return _matrix(instance, "K", "PMF_GetCoupledStiffness() failed")


def GetCoupledDamping(instance):
    """C = −∂f/∂ẋ [N·s/m, …] at the current state, internal unknowns following statically (extension)."""
    return _matrix(instance, "C", "PMF_GetCoupledDamping() failed")


def GetCoupledMass(instance):
    """M = −∂f/∂ẍ [kg, kg·m, kg·m²] at the current state, internal unknowns following statically
    (extension)."""
    return _matrix(instance, "M", "PMF_GetCoupledMass() failed")
