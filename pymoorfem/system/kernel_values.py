"""The values a step hands the compiled kernels beside its states: the stacked cables, the held line
unknowns, the nodal loads, and the C structs that point into them (``HeldValues``, ``NodalLoads`` of
``pymoorfem/kernels/step.h``), for :class:`pymoorfem.system.problem.Problem`."""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..kernels import ffi

__all__ = ["Lines", "HeldValues", "NodalLoads", "IndexedValues", "doubles"]

_F64 = np.dtype(np.float64)


class Lines(NamedTuple):
    """The stacked cables as the kernels read them (:class:`pymoorfem.physics.cable_stack.CableStack`)."""

    mesh: object
    sections: object
    water: object
    bandwidth: int


class HeldValues(NamedTuple):
    """The prescribed line unknowns and their values at the end of a step (1-D float64 arrays, C order,
    as :class:`~pymoorfem.system.dofmap.DofMap` and :class:`~pymoorfem.system.line.LineProblem` make them)."""

    index: np.ndarray   # (m,) int64
    q: np.ndarray       # (m,) [m]
    v: np.ndarray       # (m,) [m/s]
    a: np.ndarray       # (m,) [m/s²]


class NodalLoads(NamedTuple):
    """Forces applied to free unknowns (a line's force end), taken at t_{n+1−αf} for a step (1-D float64
    arrays, C order)."""

    index: np.ndarray   # (m,) int64
    force: np.ndarray   # (m,) [N]


def doubles(values, n: int, name: str):
    """A cffi pointer to ``values`` as n contiguous float64 (no copy when they already are); it keeps the
    array it points into alive."""
    a = values
    if not (type(a) is np.ndarray and a.dtype == _F64 and a.flags.c_contiguous):
        a = np.ascontiguousarray(values, dtype=np.float64)
    if a.size != n:
        raise ValueError(f"{name}: expected {n} values, got {a.size}")
    return ffi.from_buffer("double[]", a)


class IndexedValues:
    """The C struct ``HeldValues`` or ``NodalLoads`` of a step: the index array is checked against the
    problem's unknowns once per new array (it rarely changes), the values at every step."""

    def __init__(self, ctype: str, n: int):
        self.struct = ffi.new(ctype + " *")
        self.n = n
        self.size = 0
        self._index = None
        self._keep = None
        self._bound = None   # the value arrays the struct points into when it points into them directly

    def _set_index(self, index):
        idx = np.ascontiguousarray(index, dtype=np.int64).ravel()
        if idx.size and (idx.min() < 0 or idx.max() >= self.n):
            raise ValueError(f"an index outside the problem's {self.n} unknowns")
        self._index_buffer = ffi.from_buffer("int64_t[]", idx)
        self.struct.index = self._index_buffer
        self.struct.n = self.size = idx.size
        self._index = index
        self._bound = None

    def held(self, held: HeldValues):
        if held.index is not self._index:
            self._set_index(held.index)
        bound = self._bound
        direct = None   # whether the struct points into held's own arrays (checked when they come again)
        if bound is not None and held.q is bound[0] and held.v is bound[1] and held.a is bound[2]:
            direct = bound[3]
            if direct is None:
                direct = all(type(x) is np.ndarray and x.dtype == _F64 and x.flags.c_contiguous for x in held[1:])
                self._bound = (*bound[:3], direct)
            if direct:
                return self.struct   # the arrays of the step before, changed in place
        m, s = self.size, self.struct
        self._keep = (doubles(held.q, m, "held q"), doubles(held.v, m, "held v"), doubles(held.a, m, "held a"))
        s.q, s.v, s.a = self._keep
        self._bound = (held.q, held.v, held.a, direct)
        return s

    def loads(self, loads: NodalLoads):
        if loads.index is not self._index:
            self._set_index(loads.index)
        self._keep = self.struct.force = doubles(loads.force, self.size, "loads")
        return self.struct
