"""Output files are never written through a symbolic link nor by two writers at once, and the in-memory
record of the rows is bounded (issue 17, items 1 and 10)."""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from pymoorfem.errors import OutputFileError
from pymoorfem.io.moordyn_input import read
from pymoorfem.io.output_record import OutputRecorder
from pymoorfem.io.outputs import LineOutputWriter, MainOutputWriter

CATENARY = Path(__file__).resolve().parents[2] / "r-test-cases" / "paper_catenary" / "catenary.dat"


def _channels():
    """FairTen1 and AnchTen1, as the catenary case's OUTPUTS name them."""
    return read(CATENARY).outputs


def test_an_output_path_that_is_a_symlink_is_refused_and_its_target_untouched(tmp_path):
    victim = tmp_path / "precious.txt"
    victim.write_text("keep me")
    os.symlink(victim, tmp_path / "case.out")
    with pytest.raises(OutputFileError, match="symbolic link") as info:
        MainOutputWriter(tmp_path / "case.out", _channels(), True, 0.0)
    assert info.value.code == -2
    assert victim.read_text() == "keep me"


def test_a_file_being_written_cannot_be_opened_by_a_second_writer(tmp_path):
    first = LineOutputWriter(tmp_path / "case_Line1.out", 1, "p", 4)
    with pytest.raises(OutputFileError, match="another system or process"):
        LineOutputWriter(tmp_path / "case_Line1.out", 1, "p", 4)
    first.write(0.0, positions=np.zeros((5, 3)))
    first.close()
    second = LineOutputWriter(tmp_path / "case_Line1.out", 1, "p", 4)   # free again once closed
    second.close()
    assert (tmp_path / "case_Line1.out").read_text().count("\n") == 2   # header, units: truncated anew


def test_the_record_keeps_the_newest_rows_within_its_bound():
    rec = OutputRecorder(_channels(), max_rows=5)
    for k in range(12):
        rec.append(0.1 * k, [k, -k], dt=0.1)
    assert len(rec) == 5 and rec.dropped == 7
    assert np.allclose(rec.time, 0.1 * np.arange(7, 12))
    assert np.array_equal(rec.values, np.column_stack([np.arange(7, 12), -np.arange(7, 12)]))
    assert rec._data.shape[0] == 5   # the storage never outgrows the bound
    arrays = rec.as_arrays()
    assert list(arrays) == ["Time", "FairTen1", "AnchTen1"] and np.array_equal(arrays["AnchTen1"], -np.arange(7, 12))


def test_the_record_grows_only_up_to_its_bound():
    rec = OutputRecorder(_channels(), max_rows=1000)
    for k in range(600):
        rec.append(float(k), [1.0, 2.0])
    assert len(rec) == 600 and rec.dropped == 0 and rec._data.shape[0] <= 1000
    assert np.array_equal(rec.time, np.arange(600.0))
    with pytest.raises(ValueError, match="max_rows"):
        OutputRecorder(_channels(), max_rows=0)
    with pytest.raises(ValueError, match="max_rows"):
        OutputRecorder(_channels(), max_rows=10**9)
