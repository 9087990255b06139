"""The compiled kernels of pymoorfem: the cable weak form, the banded and dense LU, the border of free
objects and the generalised-α Newton step, in C (``*.c``, ``*.h`` beside this file), compiled once at
install by cffi (``build.py``) into the extension module ``pymoorfem._kernels``.

``ffi`` and ``lib`` are that module's. The C structs the kernels read point into numpy arrays that the
Python objects own (never copies: code that edits a mesh or a section in place is seen by the next call);
:func:`fill` sets such a struct once, and the caller keeps the arrays alive with it.
"""
from __future__ import annotations

import numpy as np

from .sources import source_digest

try:
    from .._kernels import ffi, lib
except ImportError as exc:  # pragma: no cover - an installation without its extension module
    raise ImportError("pymoorfem's compiled kernels (pymoorfem._kernels) are not built: install pymoorfem with "
                      "`pip install .` or `pip install -e .` (a C compiler is needed once, at install)") from exc

__all__ = ["ffi", "lib", "fill", "buffer_of", "check_built_from_sources"]

_CTYPES = {np.dtype(np.float64): "double[]", np.dtype(np.int64): "int64_t[]", np.dtype(np.bool_): "bool[]"}


def buffer_of(array: np.ndarray, ctype: str | None = None):
    """A cffi array over the memory of ``array`` (no copy), typed from its dtype (float64 → double,
    int64 → int64_t, bool → bool) or as ``ctype``. The array must be C-contiguous (pass a column-major band
    matrix as its transpose). Keeps ``array`` alive."""
    if not isinstance(array, np.ndarray):
        raise TypeError(f"expected a numpy array, got {type(array).__name__}")
    if ctype is None:
        ctype = _CTYPES.get(array.dtype)
        if ctype is None:
            raise TypeError(f"no C type for an array of dtype {array.dtype}")
    if not array.flags.c_contiguous:
        raise ValueError("the kernels read C-contiguous arrays only")
    return ffi.from_buffer(ctype, array, require_writable=False)


def fill(target, keep: list, **fields) -> None:
    """Set the fields of the C struct ``target`` (a cffi pointer or a nested struct): a numpy array becomes a
    pointer to its data (the cffi buffer goes to ``keep``, which must live as long as ``target``), another
    value is copied."""
    for name, value in fields.items():
        if isinstance(value, np.ndarray):
            value = buffer_of(value)
            keep.append(value)
        setattr(target, name, value)


def check_built_from_sources() -> None:
    """Raise ImportError when the C sources beside this module differ from those the extension was built
    from (an editable install whose C changed since ``pip install -e .``)."""
    digest = source_digest()
    if digest is not None and digest != ffi.string(lib.kernels_source_digest()).decode():
        raise ImportError("pymoorfem._kernels was built from other C sources than those beside it: rebuild it "
                          "with `pip install -e .`")


check_built_from_sources()
