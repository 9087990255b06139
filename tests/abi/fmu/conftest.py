"""Fixtures of the FMU tests: the FMUs are built once per session (FMI 2 and 3)."""
from __future__ import annotations

import os
import shutil

import pytest

from fmu_helpers import FAKE_BACKEND, write_fake_input


@pytest.fixture(scope="session", autouse=True)
def fake_backend_env():
    """In-process hosts (fmpy, ctypes) use the fake backend unless a test says otherwise."""
    old = os.environ.get("PYMOORFEM_FMU_BACKEND")
    os.environ["PYMOORFEM_FMU_BACKEND"] = str(FAKE_BACKEND)
    yield
    if old is None:
        os.environ.pop("PYMOORFEM_FMU_BACKEND", None)
    else:
        os.environ["PYMOORFEM_FMU_BACKEND"] = old


@pytest.fixture(scope="session")
def fake_input(tmp_path_factory):
    return write_fake_input(tmp_path_factory.mktemp("fake_input"))


@pytest.fixture(scope="session")
def fmus(fake_input, tmp_path_factory):
    """{2: path, 3: path} of the fake-input FMUs."""
    if shutil.which(os.environ.get("CC", "cc")) is None:
        pytest.skip("no C compiler")
    from pymoorfem.abi.fmu_build import build_fmu

    d = tmp_path_factory.mktemp("fmus")
    return {v: build_fmu(fake_input, d / f"fake{v}.fmu", v) for v in (2, 3)}


@pytest.fixture(scope="session")
def extracted(fmus, tmp_path_factory):
    """{2: dir, 3: dir}: the FMUs unzipped once."""
    import fmpy

    return {v: fmpy.extract(str(p), unzipdir=str(tmp_path_factory.mktemp(f"x{v}"))) for v, p in fmus.items()}
