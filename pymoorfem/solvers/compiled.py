"""Calling a compiled (numba) function many times with arguments of unchanging types.

numba's dispatcher types every argument of every call (about 0.1 µs per array, more per named tuple of
arrays) before it finds the compiled code. A problem that calls its one compiled step every few tens of
microseconds with the same workspace pays that at every step. :class:`CompiledCall` dispatches the first
call normally and then calls the compiled entry point of that signature directly.

The caller guarantees that later calls pass arguments of the first call's types: the same workspace
arrays, and outside arrays normalised to C-contiguous float64 (:func:`as_vector`). Passing an argument of
another type to an entry point is undefined behaviour, so only a problem that owns its arguments uses it.
"""
from __future__ import annotations

import numpy as np

__all__ = ["CompiledCall", "as_vector"]


def as_vector(values) -> np.ndarray:
    """``values`` as a 1-D C-contiguous float64 array (no copy when it already is one)."""
    a = np.ascontiguousarray(values, dtype=np.float64)
    return a if a.ndim == 1 else a.ravel()


class CompiledCall:
    """``CompiledCall(dispatcher)(*args)`` is ``dispatcher(*args)``; after the first call, without typing
    the arguments again (see the module docstring for the caller's guarantee)."""

    def __init__(self, dispatcher):
        self.dispatcher = dispatcher
        self._entry = None

    def __call__(self, *args):
        if self._entry is not None:
            return self._entry(*args)
        result = self.dispatcher(*args)
        compiled = self.dispatcher.overloads.get(tuple(self.dispatcher.typeof_pyval(a) for a in args))
        if compiled is not None:
            self._entry = compiled.entry_point
        return result
