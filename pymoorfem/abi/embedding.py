"""What the two cffi-embedded edges share: the backend they call, and how a callback never raises.

Both C-facing products, MoorDyn's C ABI (:mod:`pymoorfem.abi.capi`) and the FMUs
(:mod:`pymoorfem.abi.fmu`), are cffi-embedded libraries whose exported C functions call
``extern "Python"`` callbacks.  Each callback forwards to a **backend**: a module with the functions
of the ``moordyn`` PyPI package (``pymoorfem.moordyn`` by default).  This module holds

* :class:`Backend`: the backend named by an environment variable (a module name or the path of a
  ``.py`` file, imported on first use), with a cache of its functions; a function it lacks raises
  :class:`BackendFunctionMissing` (MoorDyn's ``MOORDYN_NON_IMPLEMENTED``);
* :func:`describe`: an exception as a MoorDyn code (through :func:`pymoorfem.errors.to_code`) and
  a message, with the traceback only for unexpected exceptions;
* :func:`guarded` and :func:`attach`: the one way a Python function becomes a cffi callback that
  nothing can escape from (cffi would otherwise print the traceback and return 0, which is
  ``MOORDYN_SUCCESS`` and ``fmi2OK``).
"""
from __future__ import annotations

import hashlib
import importlib
import importlib.util
import os
import sys
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from pymoorfem.errors import MoorDynCode, PymoorfemError, to_code

__all__ = ["DEFAULT_BACKEND", "EdgeError", "BackendUnavailable", "BackendFunctionMissing", "Backend",
           "load_backend", "Failure", "describe", "guarded", "attach"]

DEFAULT_BACKEND = "pymoorfem.moordyn"


class EdgeError(Exception):
    """An error found by an edge itself (bad handle, bad argument, unusable backend); ``code`` is
    the MoorDyn code the C call returns."""

    def __init__(self, code: int, message: str):
        self.code = MoorDynCode(code)
        super().__init__(message)


class BackendUnavailable(EdgeError):
    """The backend module cannot be imported."""

    def __init__(self, message: str):
        super().__init__(MoorDynCode.UNHANDLED_ERROR, message)


class BackendFunctionMissing(EdgeError):
    """The backend has no function of the name asked for."""

    def __init__(self, message: str):
        super().__init__(MoorDynCode.NON_IMPLEMENTED, message)


def load_backend(name: str):
    """The backend module: an importable module name, or the path of a ``.py`` file (loaded once per
    process under a name derived from its path, so it cannot clash with another module)."""
    if not name.endswith(".py"):
        return importlib.import_module(name)
    path = Path(name).resolve()
    key = "_pmf_backend_" + hashlib.sha1(str(path).encode()).hexdigest()[:12]
    mod = sys.modules.get(key)
    if mod is None:
        spec = importlib.util.spec_from_file_location(key, path)
        if spec is None or spec.loader is None:
            raise ImportError(f"cannot load a backend from {path}")
        mod = importlib.util.module_from_spec(spec)
        sys.modules[key] = mod
        try:
            spec.loader.exec_module(mod)
        except BaseException:
            sys.modules.pop(key, None)
            raise
    return mod


class Backend:
    """The backend of one embedded library.

    Parameters
    ----------
    env : str
        Environment variable that may name the backend (module name or ``.py`` path).
    module : module, optional
        A backend object to use instead (tests); otherwise it is imported on first use.
    """

    def __init__(self, env: str, module=None):
        self.env = env
        self._module = module
        self._functions: dict[str, Callable] = {}
        self._optional: dict[str, Callable | None] = {}

    @property
    def module(self):
        """The backend module, imported now if needed; :class:`BackendUnavailable` if that fails."""
        if self._module is None:
            name = os.environ.get(self.env) or DEFAULT_BACKEND
            try:
                self._module = load_backend(name)
            except Exception as exc:
                raise BackendUnavailable(f"cannot import the backend module {name!r} (set {self.env}?): "
                                         f"{type(exc).__name__}: {exc}") from exc
        return self._module

    @property
    def loaded(self):
        """The backend module if it is already imported, else None (never imports)."""
        return self._module

    @property
    def name(self) -> str:
        return getattr(self.module, "__name__", "?")

    def fn(self, name: str) -> Callable:
        """The backend function ``name``; :class:`BackendFunctionMissing` if the backend lacks it."""
        f = self._functions.get(name)
        if f is None:
            f = getattr(self.module, name, None)
            if f is None:
                raise BackendFunctionMissing(f"{name} is not implemented by the backend {self.name}")
            self._functions[name] = f
        return f

    def optional(self, name: str) -> Callable | None:
        """The backend function ``name``, or None when the backend has none (looked up once)."""
        if name not in self._optional:
            self._optional[name] = getattr(self.module, name, None)
        return self._optional[name]


@dataclass(frozen=True)
class Failure:
    """An exception as an edge reports it."""

    code: MoorDynCode     # what a MoorDyn C call returns for it
    expected: bool        # raised on purpose (an edge, pymoorfem, or anything carrying a MoorDyn code)
    text: str             # the message; unexpected exceptions add their traceback


def describe(exc: BaseException) -> Failure:
    """The :class:`Failure` an exception amounts to (its code from :func:`pymoorfem.errors.to_code`)."""
    code = to_code(exc)
    expected = isinstance(exc, (EdgeError, PymoorfemError)) or code is not MoorDynCode.UNHANDLED_ERROR
    text = str(exc)
    if not expected:
        text += "\n" + "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))
    return Failure(code, expected, text)


def guarded(name: str, impl: Callable, on_error: Callable, fallback):
    """A callback named ``name`` that returns ``impl(*args)`` and never raises.

    An exception becomes ``on_error(exc, args)``; should that raise too, ``fallback``.  cffi's
    ``def_extern`` binds a callback by its ``__name__``, hence the name.
    """
    def callback(*args):
        try:
            return impl(*args)
        except BaseException as exc:    # nothing may cross the ABI
            try:
                return on_error(exc, args)
            except BaseException:
                return fallback

    callback.__name__ = callback.__qualname__ = name
    return callback


def _last_resort(exc_type, exc_value, tb) -> None:
    """cffi's ``onerror``: only reached if a guarded callback's result cannot be converted to C."""
    try:
        sys.stderr.write(f"pymoorfem: uncaught {exc_type.__name__} in a C callback: {exc_value}\n")
    except Exception:
        pass


def attach(ffi, callback, error=None) -> None:
    """Bind ``callback`` to the ``extern "Python"`` function of its name; ``error`` is what cffi
    returns if the result cannot be converted (None for void and pointer callbacks)."""
    kwargs = {"name": callback.__name__, "onerror": _last_resort}
    if error is not None:
        kwargs["error"] = error
    ffi.def_extern(**kwargs)(callback)
