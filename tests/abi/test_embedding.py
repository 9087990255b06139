"""The pieces both C-facing edges share (pymoorfem.abi.embedding): the backend, exception → code,
and the callback guard that lets nothing cross the ABI."""
import types

import pytest

from pymoorfem.abi.embedding import (Backend, BackendFunctionMissing, BackendUnavailable, EdgeError, describe,
                                     guarded, load_backend)
from pymoorfem.errors import InputError, MoorDynCode, NaNError


def test_backend_function_cache_and_missing_function():
    calls = []
    mod = types.ModuleType("tiny_backend")
    mod.Step = lambda *a: calls.append(a) or (1.0,)
    b = Backend("PMF_TEST_BACKEND_UNUSED", mod)
    assert b.fn("Step") is b.fn("Step") is mod.Step
    with pytest.raises(BackendFunctionMissing) as info:
        b.fn("GetCFL")
    assert info.value.code is MoorDynCode.NON_IMPLEMENTED
    assert "GetCFL" in str(info.value) and "tiny_backend" in str(info.value)
    assert b.optional("GetTime") is None
    mod.GetTime = lambda s: 0.0
    assert b.optional("GetTime") is None          # looked up once


def test_backend_named_by_the_environment(monkeypatch, tmp_path):
    script = tmp_path / "my_backend.py"
    script.write_text("def Create(path):\n    return ('system', path)\n")
    monkeypatch.setenv("PMF_TEST_BACKEND", str(script))
    b = Backend("PMF_TEST_BACKEND")
    assert b.loaded is None                       # imported on first use only
    assert b.fn("Create")("x.txt") == ("system", "x.txt")
    assert load_backend(str(script)) is b.module  # a .py backend is loaded once per process
    monkeypatch.setenv("PMF_TEST_BACKEND", "no_such_module_for_pymoorfem")
    with pytest.raises(BackendUnavailable) as info:
        Backend("PMF_TEST_BACKEND").module
    assert info.value.code is MoorDynCode.UNHANDLED_ERROR
    assert "no_such_module_for_pymoorfem" in str(info.value) and "PMF_TEST_BACKEND" in str(info.value)


class _CodedRuntimeError(RuntimeError):      # the shape of the moordyn facade's MoorDynError
    def __init__(self, code):
        self.code = code
        super().__init__("coded")


@pytest.mark.parametrize("exc, code, expected", [
    (InputError("bad field", "f.txt", 3, "EA"), MoorDynCode.INVALID_INPUT, True),
    (NaNError("NaN in the state"), MoorDynCode.NAN_ERROR, True),
    (EdgeError(MoorDynCode.INVALID_VALUE, "Null system received"), MoorDynCode.INVALID_VALUE, True),
    (_CodedRuntimeError(-6), MoorDynCode.INVALID_VALUE, True),
    (NotImplementedError("rods"), MoorDynCode.NON_IMPLEMENTED, True),
    (FloatingPointError("overflow"), MoorDynCode.NAN_ERROR, True),
    (MemoryError(), MoorDynCode.MEM_ERROR, True),
    (ZeroDivisionError("asked to explode"), MoorDynCode.UNHANDLED_ERROR, False),
    (_CodedRuntimeError(0), MoorDynCode.UNHANDLED_ERROR, False),     # 0 would be success: never
])
def test_describe_maps_through_to_code(exc, code, expected):
    try:
        raise exc
    except BaseException as caught:
        f = describe(caught)
    assert f.code is code and f.expected is expected
    assert f.text.startswith(str(exc))
    assert ("Traceback" in f.text) is (not expected)


def test_guarded_never_raises():
    def boom(x):
        raise ValueError(f"bad {x}")

    seen = []
    cb = guarded("_pymd_Thing", boom, lambda exc, args: seen.append((str(exc), args)) or -6, -255)
    assert cb.__name__ == "_pymd_Thing"           # cffi's def_extern binds by name
    assert cb(3) == -6 and seen == [("bad 3", (3,))]
    worse = guarded("_pymd_Other", boom, lambda exc, args: 1 / 0, -255)
    assert worse(1) == -255                       # the error handler failing too: the fallback
    assert guarded("_pymd_Ok", lambda x: x + 1, None, -255)(1) == 2
