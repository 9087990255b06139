"""Fixtures of the io tests."""
from __future__ import annotations

import pytest


@pytest.fixture
def write(tmp_path):
    """write(text, name="in.dat", binary=False) -> Path of a file in tmp_path."""
    def _write(text, name="in.dat"):
        p = tmp_path / name
        p.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(text, bytes):
            p.write_bytes(text)
        else:
            p.write_bytes(text.encode("utf-8"))
        return p
    return _write


@pytest.fixture
def real_moordyn():
    """The real MoorDyn-C (the `moordyn` wheel); the test is skipped without it."""
    return pytest.importorskip("moordyn")
