"""Exceptions of pymoorfem, each carrying the MoorDyn error code it maps to at the C ABI edge.

Inside the library errors are exceptions; MoorDyn's integer codes appear only at the edges
(:mod:`pymoorfem.moordyn`, the C ABI and the FMU), through :attr:`PymoorfemError.code`.
"""
from __future__ import annotations

import enum

__all__ = [
    "MoorDynCode",
    "PymoorfemError",
    "ParameterError",
    "InputError",
    "InputFileError",
    "UnsupportedFeatureError",
    "OutputFileError",
    "ConvergenceError",
    "NaNError",
    "to_code",
]


class MoorDynCode(enum.IntEnum):
    """MoorDyn's return codes (``MoorDynAPI.h``)."""

    SUCCESS = 0
    INVALID_INPUT_FILE = -1
    INVALID_OUTPUT_FILE = -2
    INVALID_INPUT = -3
    NAN_ERROR = -4
    MEM_ERROR = -5
    INVALID_VALUE = -6
    NON_IMPLEMENTED = -7
    UNHANDLED_ERROR = -255


class PymoorfemError(Exception):
    """Base class of every error pymoorfem raises on purpose."""

    code: MoorDynCode = MoorDynCode.UNHANDLED_ERROR


class ParameterError(PymoorfemError, ValueError):
    """An invalid physical or numerical parameter, named together with the offending value."""

    code = MoorDynCode.INVALID_VALUE

    def __init__(self, name: str, value, expected: str):
        self.name = name
        self.value = value
        self.expected = expected
        super().__init__(f"invalid {name} = {_shown(value)}: expected {expected}")


def _shown(value) -> str:
    """``repr(value)`` for data; for a function or an object whose repr is its address, its type only
    (a message never prints a memory address)."""
    text = repr(value)
    if callable(value) or " at 0x" in text:
        return f"<{type(value).__name__}>"
    return text if len(text) <= 200 else text[:200] + "…"


class InputError(PymoorfemError):
    """Bad content in an input file: names the file, the line (1-based) and the field."""

    code = MoorDynCode.INVALID_INPUT

    def __init__(self, message: str, path=None, line: int | None = None, field: str | None = None):
        self.path = None if path is None else str(path)
        self.line = line
        self.field = field
        self.message = message
        where = []
        if self.path is not None:
            where.append(self.path if line is None else f"{self.path}:{line}")
        if field is not None:
            where.append(f"field '{field}'")
        prefix = ", ".join(where)
        super().__init__(f"{prefix}: {message}" if prefix else message)


class InputFileError(InputError):
    """The main input file (or a file it needs) is missing or unreadable."""

    code = MoorDynCode.INVALID_INPUT_FILE


class UnsupportedFeatureError(InputError):
    """A MoorDyn feature the finite-strain model does not support yet (named in :attr:`feature`)."""

    code = MoorDynCode.NON_IMPLEMENTED

    def __init__(self, feature: str, path=None, line: int | None = None, field: str | None = None,
                 detail: str = ""):
        self.feature = feature
        msg = f"unsupported feature: {feature}" + (f" ({detail})" if detail else "")
        super().__init__(msg, path=path, line=line, field=field)


class OutputFileError(PymoorfemError):
    """An output file (a ``.out`` file, a state file, an FMU) that cannot or may not be written: its folder
    is missing or read-only, it is a symbolic link, or another live system writes it."""

    code = MoorDynCode.INVALID_OUTPUT_FILE

    def __init__(self, message: str, path=None):
        self.path = None if path is None else str(path)
        super().__init__(message if path is None or str(path) in message else f"{path}: {message}")


class ConvergenceError(PymoorfemError):
    """Newton did not converge; :attr:`residual_history` holds the residual norm of every iteration."""

    code = MoorDynCode.UNHANDLED_ERROR

    def __init__(self, message: str, residual_history=(), time: float | None = None):
        self.residual_history = list(residual_history)
        self.time = time
        hist = ", ".join(f"{r:.3e}" for r in self.residual_history[-8:])
        at = "" if time is None else f" at t = {time:.6g} s"
        super().__init__(f"{message}{at}; residual history (last 8): [{hist}]")


class NaNError(PymoorfemError, FloatingPointError):
    """A NaN or infinity appeared in the state or the residual."""

    code = MoorDynCode.NAN_ERROR

    def __init__(self, message: str, time: float | None = None):
        self.time = time
        at = "" if time is None else f" at t = {time:.6g} s"
        super().__init__(f"{message}{at}")


_CODES = frozenset(int(c) for c in MoorDynCode)


def to_code(exc: BaseException) -> MoorDynCode:
    """The MoorDyn code an exception maps to at an edge (the C ABI, the FMUs, the ``moordyn`` module).

    A :class:`PymoorfemError` carries its own code; so does any exception with an integer ``code``
    attribute that is a MoorDyn code (the ``moordyn`` module's ``MoorDynError``); ``NotImplementedError``
    is ``NON_IMPLEMENTED``, ``MemoryError`` is ``MEM_ERROR``, ``FloatingPointError`` and ``OverflowError``
    (a number that became infinite) are ``NAN_ERROR``; anything else is ``UNHANDLED_ERROR``, never a
    success.
    """
    if isinstance(exc, PymoorfemError):
        return MoorDynCode(exc.code)
    code = getattr(exc, "code", None)
    if isinstance(code, int) and not isinstance(code, bool) and code in _CODES and code != 0:
        return MoorDynCode(code)
    if isinstance(exc, NotImplementedError):
        return MoorDynCode.NON_IMPLEMENTED
    if isinstance(exc, MemoryError):
        return MoorDynCode.MEM_ERROR
    if isinstance(exc, (FloatingPointError, OverflowError)):
        return MoorDynCode.NAN_ERROR
    return MoorDynCode.UNHANDLED_ERROR
