"""The prescribed line ends of a system without bodies and rods: each is on a fixed point or on a coupled
point, so its values at the end of a step are the fixed position (v = a = 0) or three entries of the host's
coupled motion over the coupling step,

    q = x₀ + ẋ s,   v = ẋ,   a = acc,    s = t − t₀ [s]

(x₀ [m], ẋ [m/s] and acc [m/s²] the coupled vectors at the start t₀ of the coupling step). The held values
of a step (:class:`~pymoorfem.system.problem.HeldValues`) list the ends on coupled points first (the order
of the held unknowns does not matter to the step); the values on fixed points are set once, the others in
one compiled call per step (``coupled_held_values`` of ``pymoorfem/kernels/step.c``) into the same
arrays, which the problem keeps its pointers to.
"""
from __future__ import annotations

import numpy as np

from ..kernels import ffi, lib
from .kernel_values import HeldValues

__all__ = ["CoupledEnds"]


def _pointer_to(values: np.ndarray):
    """A pointer to a float64 vector's data (a copy's when it is not contiguous float64: then the copy is
    what the pointer keeps alive)."""
    return ffi.from_buffer("double[]", np.ascontiguousarray(values, dtype=np.float64))


class CoupledEnds:
    """The held values of the prescribed line ends on fixed and coupled points.

    Parameters
    ----------
    prescribed_index : array of int
        The prescribed line unknowns (3 per end, :attr:`~pymoorfem.system.dofmap.DofMap.prescribed_index`).
    fixed : array
        Their values on fixed points [m] (anything on coupled points).
    coupled_rows : array of int
        The entries of ``prescribed_index`` on coupled points.
    coupled_dofs : array of int
        The coupled DOF each of them takes.
    """

    def __init__(self, prescribed_index, fixed, coupled_rows, coupled_dofs):
        index = np.asarray(prescribed_index, dtype=np.int64)
        rows = np.asarray(coupled_rows, dtype=np.int64)
        order = np.concatenate([rows, np.setdiff1d(np.arange(index.size), rows)]).astype(np.int64)
        m = index.size
        #: the held values of every step (changed in place)
        self.held = HeldValues(np.ascontiguousarray(index[order]), np.asarray(fixed, dtype=float)[order],
                               np.zeros(m), np.zeros(m))
        self.dofs = np.ascontiguousarray(coupled_dofs, dtype=np.int64)
        self._pointers = (ffi.from_buffer("int64_t[]", self.dofs),
                          *(ffi.from_buffer("double[]", values) for values in self.held[1:]))
        self._motion = (None, None, None)   # (x₀, ẋ, acc, pointers to them) of the coupling step

    def use_block(self, block: np.ndarray) -> tuple:
        """The coupling step's motion as the rows (x₀, ẋ, acc) of ``block`` (3, n) of contiguous float64,
        read through one pointer; returns the three rows (the arrays to pass to :meth:`held_at`)."""
        p, n = ffi.from_buffer("double[]", block), block.shape[1]
        self._motion = (block[0], block[1], block[2], p, p + n, p + 2 * n)
        return self._motion[:3]

    def held_at(self, x0: np.ndarray, xd: np.ndarray, acc: np.ndarray, s: float) -> HeldValues:
        """The held values s [s] after the start of the coupling step whose motion is (x₀, ẋ, acc)."""
        motion = self._motion
        if motion[0] is not x0 or motion[1] is not xd or motion[2] is not acc:   # (not a step's block)
            motion = self._motion = (x0, xd, acc, _pointer_to(x0), _pointer_to(xd), _pointer_to(acc))
        dofs, q, v, a = self._pointers
        lib.coupled_held_values(self.dofs.size, dofs, motion[3], motion[4], motion[5], s, q, v, a)
        return self.held
