"""pymoorfem's own C entry points (``capi/include/pymoorfem_ext.h``, prefix ``PMF_``) over the backend.

``PMF_GetCoupledStiffness/Damping/Mass(system, double* out)``: the backend's ``GetCoupledStiffness`` …
(NCoupledDOF rows of NCoupledDOF values) written row by row into ``out``. A NULL system or ``out``, or a
closed system, is MOORDYN_INVALID_VALUE; a backend without the function gives MOORDYN_NON_IMPLEMENTED
(:mod:`pymoorfem.abi.capi`, semantics 12).
"""
from __future__ import annotations

from pymoorfem.abi.handles import invalid
from pymoorfem.errors import MoorDynCode

__all__ = ["Extensions"]

SUCCESS = int(MoorDynCode.SUCCESS)


class Extensions:
    """The ``PMF_`` rows of :data:`pymoorfem.abi.capi_entries.ENTRY_POINTS` (``extensions.<method>``)."""

    def __init__(self, binding):
        self.b = binding

    def coupled_matrix(self, system, out, name: str) -> int:
        """NCoupledDOF² values of the backend function ``name``, row by row into ``out``."""
        b = self.b
        e = b.registry.system(system)
        b.need(out)
        with e.lock:
            if e.closed:
                raise invalid("the system was closed")
            values = b.fn(name)(e.s)
        b.put(out, e.ndof * e.ndof, values, "matrix entries")
        return SUCCESS

    def coupled_stiffness(self, system, K):
        return self.coupled_matrix(system, K, "GetCoupledStiffness")

    def coupled_damping(self, system, C):
        return self.coupled_matrix(system, C, "GetCoupledDamping")

    def coupled_mass(self, system, M):
        return self.coupled_matrix(system, M, "GetCoupledMass")
