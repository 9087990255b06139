"""The ``moordyn`` module's constants, its error type, its opaque handles and the guards that turn
pymoorfem's exceptions into MoorDyn's codes (:func:`pymoorfem.errors.to_code`)."""
from __future__ import annotations

import functools
import logging
import sys

import numpy as np

from ..errors import MoorDynCode, PymoorfemError, to_code
from ..io.model import BodyKind, PointKind, RodKind

log = logging.getLogger(__name__)

LEVEL_NONE = 4096
LEVEL_ERR = 3
LEVEL_WRN = 2
LEVEL_MSG = 1
LEVEL_DBG = 0

# MoorDyn's error codes, as the moordyn module names them (values from errors.MoorDynCode)
ERRCODE_SUCCESS = int(MoorDynCode.SUCCESS)
ERRCODE_INVALID_INPUT_FILE = int(MoorDynCode.INVALID_INPUT_FILE)
ERRCODE_INVALID_OUTPUT_FILE = int(MoorDynCode.INVALID_OUTPUT_FILE)
ERRCODE_INVALID_INPUT = int(MoorDynCode.INVALID_INPUT)
ERRCODE_NAN_ERROR = int(MoorDynCode.NAN_ERROR)
ERRCODE_MEM_ERROR = int(MoorDynCode.MEM_ERROR)
ERRCODE_INVALID_VALUE = int(MoorDynCode.INVALID_VALUE)
ERRCODE_NON_IMPLEMENTED = int(MoorDynCode.NON_IMPLEMENTED)
ERRCODE_UNHANDLED_ERROR = int(MoorDynCode.UNHANDLED_ERROR)

BODY_TYPE_COUPLED = POINT_TYPE_COUPLED = -1
BODY_TYPE_FREE = POINT_TYPE_FREE = 0
BODY_TYPE_FIXED = POINT_TYPE_FIXED = 1
ROD_TYPE_COUPLED = -2
ROD_TYPE_CPLDPIN = -1
ROD_TYPE_FREE = 0
ROD_TYPE_PINNED = 1
ROD_TYPE_FIXED = 2

ENDPOINT_A = ENDPOINT_BOTTOM = 0
ENDPOINT_B = ENDPOINT_TOP = 1

_POINT_TYPES = {PointKind.COUPLED: POINT_TYPE_COUPLED, PointKind.FREE: POINT_TYPE_FREE,
                PointKind.FIXED: POINT_TYPE_FIXED, PointKind.BODY: POINT_TYPE_FIXED}
#: MoorDyn-C reports a CoupledPinned body with type 2 (it has no named constant for it)
BODY_TYPE_COUPLED_PINNED = 2
#: MoorDyn-C's rod types (Rod.hpp): a rod on a body is reported as Fixed or Pinned to it
_ROD_TYPES = {RodKind.COUPLED: -2, RodKind.COUPLED_PINNED: -1, RodKind.FREE: 0, RodKind.PINNED: 1,
              RodKind.BODY_PINNED: 1, RodKind.FIXED: 2, RodKind.BODY: 2}
_BODY_TYPES = {BodyKind.COUPLED: BODY_TYPE_COUPLED, BodyKind.FREE: BODY_TYPE_FREE, BodyKind.FIXED: BODY_TYPE_FIXED,
               BodyKind.COUPLED_PINNED: BODY_TYPE_COUPLED_PINNED}


class MoorDynError(RuntimeError):
    """What ``moordyn`` raises (a RuntimeError), with MoorDyn's error code in :attr:`code`."""

    def __init__(self, message: str, code: int = ERRCODE_UNHANDLED_ERROR):
        super().__init__(message)
        self.code = int(code)


def _fail(message: str, code: int):
    raise MoorDynError(message, code)


class _Instance:
    def __init__(self, system, path, outputs=None):
        self.system = system
        self.path = path
        self.outputs = outputs
        self.closed = False
        self.verbosity = LEVEL_MSG
        self.log_level = LEVEL_NONE
        self.log_file = None
        #: whether the host was told that a time scheme it set is integrated with generalised-alpha
        self.scheme_noted = False
        self.lines = [_Line(self, i) for i in range(len(system.lines))]
        self.points = [_Point(self, i) for i in range(system.n_file_points)]   # rod-end points are not MoorDyn's
        self.bodies = [_Body(self, i) for i in range(len(system.bodies))]
        self.rods = [_Rod(self, i) for i in range(len(system.rods))]

    def check(self):
        if self.closed:
            _fail("the MoorDyn system was closed", ERRCODE_INVALID_VALUE)
        return self.system

    def close(self):
        """Close the files and drop everything the instance holds (the system, its record)."""
        self.closed = True
        if self.outputs is not None:
            self.outputs.close()
        self.system = self.outputs = None
        self.lines, self.points, self.bodies = [], [], []

    def log(self, level, msg):
        """MoorDyn's console and log-file semantics: a message at ``level`` goes to stderr when it is at or
        above the verbosity, and to the log file when at or above the log level."""
        if level >= self.verbosity and self.verbosity != LEVEL_NONE:
            sys.stderr.write(msg.rstrip("\n") + "\n")
        if self.log_file is not None and level >= self.log_level and self.log_level != LEVEL_NONE:
            try:
                with open(self.log_file, "a") as f:
                    f.write(msg + "\n")
            except OSError as exc:  # the log file went away: the message still reaches stderr
                sys.stderr.write(f"cannot write the log file {self.log_file} ({exc.strerror}): {msg}\n")


class _Line:
    def __init__(self, inst, index):
        self.inst, self.index = inst, index

    @property
    def sys(self):
        return self.inst.check()

    @property
    def line(self):
        return self.sys.lines[self.index]


class _Point:
    def __init__(self, inst, index):
        self.inst, self.index = inst, index

    @property
    def point(self):
        return self.inst.check().points[self.index]


class _Body:
    def __init__(self, inst, index):
        self.inst, self.index = inst, index

    @property
    def body(self):
        return self.inst.check().bodies[self.index]


class _Rod:
    def __init__(self, inst, index):
        self.inst, self.index = inst, index

    @property
    def rod(self):
        return self.inst.check().rods[self.index]


def _instance(instance) -> _Instance:
    if not isinstance(instance, _Instance):
        _fail("not a pymoorfem MoorDyn instance", ERRCODE_INVALID_VALUE)
    return instance


class ArgumentTypeError(TypeError):
    """An argument of the wrong type, raised before anything runs (as the ``moordyn`` package: TypeError)."""


class ArgumentValueError(ValueError):
    """An argument of the wrong size or shape, raised before anything runs (as ``moordyn``: ValueError)."""


def _vec(values, n, which):
    if type(values) is np.ndarray and values.dtype == np.float64 and values.ndim == 1 and values.size == n:
        return values.copy()
    if type(values) in (list, tuple):
        try:
            arr = np.array(values, dtype=float)
        except (TypeError, ValueError):
            raise ArgumentValueError(f"{which} argument must be a sequence of {n} numbers") from None
        if arr.ndim == 1 and arr.size == n:
            return arr
    try:
        arr = np.asarray(list(values), dtype=float).ravel()
    except (TypeError, ValueError):
        raise ArgumentValueError(f"{which} argument must be a sequence of {n} numbers") from None
    if arr.size != n:
        raise ArgumentValueError(f"{which} argument must have {n} components")
    return arr


def _coupled_motion(system, x, v):
    """The host's x and v (NCoupledDOF numbers each) as the block ``system.step_motion`` takes
    (:meth:`pymoorfem.system.system.System.coupled_motion`); ArgumentValueError as :func:`_vec`."""
    n = system.n_coupled_dof
    if type(x) is list and type(v) is list and len(x) == n and len(v) == n:   # (what scripts and the ABI pass)
        try:
            return system.coupled_motion(x, v)
        except (TypeError, ValueError):
            pass   # an entry that is not a number: _vec says so
    return system.coupled_motion(_vec(x, n, "1st"), _vec(v, n, "2nd"))


def _integer(value, what: str) -> int:
    """An integer argument, as the ``moordyn`` package takes it: an ``int`` (or a numpy integer); anything
    else, 1.5 or "1" included, is a TypeError, as there."""
    if isinstance(value, (int, np.integer)) and not isinstance(value, bool):
        return int(value)
    raise ArgumentTypeError(f"{what}: '{type(value).__name__}' object cannot be interpreted as an integer")


def _real(value, what: str) -> float:
    """A real argument (any number, as the ``moordyn`` package takes it), TypeError otherwise."""
    if type(value) is float:
        return value
    if isinstance(value, (bool, str, bytes)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ArgumentTypeError(f"{what} must be a real number, not '{type(value).__name__}'")
    return float(value)


def _describe(exc: BaseException) -> str:
    """The message of an exception at the edge: ours as they are, others with their type (never a
    traceback, never an object's address)."""
    if isinstance(exc, (PymoorfemError, MoorDynError)):
        return str(exc)
    if isinstance(exc, OSError) and exc.strerror:
        return exc.strerror + (f": {exc.filename}" if exc.filename else "")
    return f"{type(exc).__name__}: {exc}"


def _guard(func, what: str):
    """Run ``func``; any error becomes :class:`MoorDynError` with MoorDyn's code
    (:func:`pymoorfem.errors.to_code`).  Bad arguments are checked before (ValueError and TypeError, as
    the ``moordyn`` package raises them); whatever comes from inside is a MoorDynError."""
    try:
        return func()
    except MoorDynError:
        raise
    except Exception as exc:  # never a silent success, never a raw exception
        raise MoorDynError(f"{what}: {_describe(exc)}", int(to_code(exc))) from exc


def _edge(func):
    """``func`` as the ``moordyn`` module exposes it: argument errors (:class:`ArgumentTypeError`,
    :class:`ArgumentValueError`) and :class:`MoorDynError` pass; any other exception becomes a
    MoorDynError naming the function (so no raw exception ever reaches a script or the C ABI)."""
    @functools.wraps(func)
    def edge(*args, **kwargs):
        try:
            return func(*args, **kwargs)
        except (MoorDynError, ArgumentTypeError, ArgumentValueError):
            raise
        except Exception as exc:
            raise MoorDynError(f"MoorDyn_{func.__name__}() failed: {_describe(exc)}", int(to_code(exc))) from exc
    return edge


def _code(func, inst: _Instance, what: str) -> int:
    """Run ``func``; 0 on success, else MoorDyn's error code with the message logged."""
    try:
        func()
        return ERRCODE_SUCCESS
    except Exception as exc:  # an unexpected failure is still an error, never a success
        code = int(to_code(exc))
        detail = _describe(exc)
    inst.log(LEVEL_ERR, f"Error ({code}) {what}: {detail}")
    return code


def _non_implemented(what):
    def f(*args, **kwargs):
        _fail(f"{what} is not supported by the finite-strain model", ERRCODE_NON_IMPLEMENTED)
    f.__name__ = what
    f.__doc__ = "Not supported by pymoorfem: raises MoorDynError (ERRCODE_NON_IMPLEMENTED)."
    return f


