"""What an input may make pymoorfem read (issue 17, items 2, 8 and 10): only regular files of bounded size,
only inside the input's own folder tree (unless PYMOORFEM_INPUT_ROOT allows more), and numbers of motion
and driver files in ASCII digits only."""
from __future__ import annotations

import os
import time
from pathlib import Path

import numpy as np
import pytest

from pymoorfem.errors import InputError, InputFileError
from pymoorfem.io.driver_file import read_driver_file
from pymoorfem.io.files import copy_case, read_limited, referenced_files
from pymoorfem.io.moordyn_input import read
from pymoorfem.io.motion import read_motion_file
from pymoorfem.limits import MAX_INPUT_FILE_BYTES

CATENARY = Path(__file__).resolve().parents[2] / "r-test-cases" / "paper_catenary" / "catenary.dat"
#: the Table 3 chain's EA as a table: 7.536e8 N per unit strain
CURVE = "EA of the chain\nstrain tension\n(-) (N)\n0 0\n0.01 7.536e6\n0.02 1.5072e7\n"
SECRET = "0.03 SECRET-CONTENT-OF-AN-OUTSIDE-FILE\n"


def _case(folder: Path, ea_field: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    p = folder / "catenary.dat"
    p.write_text(CATENARY.read_text().replace("7.536000e+08", ea_field))
    return p


def test_a_curve_file_in_a_subfolder_is_read(tmp_path):
    p = _case(tmp_path / "case", "curves/ea.txt")
    (tmp_path / "case" / "curves").mkdir()
    (tmp_path / "case" / "curves" / "ea.txt").write_text(CURVE)
    curve = read(p).line_types[0].ea.curve
    assert curve.secant_last == pytest.approx(7.536e8)
    assert referenced_files(read(p)) == [Path("curves/ea.txt")]


@pytest.mark.parametrize("how", ["absolute", "dotdot", "symlink"])
def test_a_file_outside_the_input_folder_is_refused_and_never_echoed(tmp_path, how):
    outside = tmp_path / "elsewhere" / "ea.txt"
    outside.parent.mkdir()
    outside.write_text(CURVE + SECRET)   # its last row would be a parse error quoting the row
    case = tmp_path / "case"
    name = {"absolute": str(outside), "dotdot": "../elsewhere/ea.txt", "symlink": "link.txt"}[how]
    p = _case(case, name)
    if how == "symlink":
        os.symlink(outside, case / "link.txt")
    with pytest.raises(InputFileError) as info:
        read(p)
    err = info.value
    assert (err.path, err.line, err.field) == (str(p), 6, "EA")
    assert "outside the input file's folder" in str(err) and "PYMOORFEM_INPUT_ROOT" in str(err)
    assert "SECRET" not in str(err)


def test_pymoorfem_input_root_allows_a_wider_tree(tmp_path, monkeypatch):
    (tmp_path / "shared").mkdir()
    (tmp_path / "shared" / "ea.txt").write_text(CURVE)
    p = _case(tmp_path / "case", "../shared/ea.txt")
    monkeypatch.setenv("PYMOORFEM_INPUT_ROOT", str(tmp_path))
    assert read(p).line_types[0].ea.curve.secant_last == pytest.approx(7.536e8)
    monkeypatch.setenv("PYMOORFEM_INPUT_ROOT", str(tmp_path / "case"))
    with pytest.raises(InputFileError, match="outside"):
        read(p)


def test_a_current_profile_linked_from_outside_is_refused(tmp_path):
    outside = tmp_path / "profile.txt"
    outside.write_text("z ux\n(m) (m/s)\n---\n-200 0\n0 1\n")
    case = tmp_path / "case"
    p = _case(case, "7.536e8")
    p.write_text(p.read_text().replace("200.0 WtrDpth", "200.0 WtrDpth\n1 Currents"))
    os.symlink(outside, case / "current_profile.txt")
    with pytest.raises(InputFileError, match="outside the input file's folder") as info:
        read(p)
    assert info.value.field == "Currents"


@pytest.mark.parametrize("what", ["dev_zero", "fifo", "folder"])
def test_what_is_not_a_regular_file_is_refused_without_reading(tmp_path, what):
    path = {"dev_zero": Path("/dev/zero"), "fifo": tmp_path / "fifo", "folder": tmp_path}[what]
    if what == "fifo":
        os.mkfifo(path)   # opening it would block until a writer comes
    t0 = time.perf_counter()
    with pytest.raises(InputFileError, match="a regular file|a folder"):
        read(path)
    assert time.perf_counter() - t0 < 1.0


def test_a_file_above_the_size_limit_is_refused(tmp_path):
    big = tmp_path / "big.dat"
    with open(big, "wb") as f:   # sparse: no disk used
        f.truncate(MAX_INPUT_FILE_BYTES + 1)
    with pytest.raises(InputFileError, match="above the limit"):
        read(big)
    small = tmp_path / "small.dat"
    small.write_bytes(b"x" * 100)
    with pytest.raises(OSError, match="above the limit"):
        read_limited(small, limit=99)
    assert read_limited(small, limit=100) == b"x" * 100


def test_copy_case_copies_exactly_the_referenced_files(tmp_path):
    case = tmp_path / "case"
    p = _case(case, "curves/ea.txt")
    (case / "curves").mkdir()
    (case / "curves" / "ea.txt").write_text(CURVE)
    (case / ".hidden").write_text("x")
    (case / "other.txt").write_text("y")
    copied = copy_case(read(p), tmp_path / "copy")
    files = sorted(str(f.relative_to(tmp_path / "copy")) for f in (tmp_path / "copy").rglob("*") if f.is_file())
    assert files == ["catenary.dat", "curves/ea.txt"]
    assert read(copied).line_types[0].ea.curve.secant_last == pytest.approx(7.536e8)
    with pytest.raises(InputFileError, match="own folder"):
        copy_case(read(p), case)


@pytest.mark.parametrize("token", ["\u0667\u0669\u0666.\u0667", "\uff11\u0660\u0660", "1_000"])
def test_motion_files_read_ascii_digits_only(write, token):
    """MoorDyn reads ٧٩٦.٧ as 0 where Python's float reads 796.7: the same file would move two ways."""
    p = write(f"time surge\n0 0\n1 {token}\n", "motion.txt")
    with pytest.raises(InputError) as info:
        read_motion_file(p)
    assert (info.value.line, info.value.field) == (3, "column 2")


def test_motion_files_keep_fortran_exponents(write):
    """The driver files are Fortran's: 1.5D1 is 15 there."""
    series = read_motion_file(write("time surge\n0 0\n1 1.5D1\n", "motion.txt"))
    assert np.array_equal(series.values[:, 0], [0.0, 15.0])


def test_driver_files_read_ascii_digits_only(write):
    text = ('MoorDyn driver\n---\n"case.dat" MDInputFile\n\u0666\u0660 TMax\n0.01 dtC\n0 InputsMode\n'
            "---------------------- Initial Positions ---\nref_X ref_Y surge sway heave roll pitch yaw\n"
            "(m) (m) (m) (m) (m) (deg) (deg) (deg)\n0 0 0 0 0 0 0 0\nEND\n")
    d = read_driver_file(write(text, "md_driver.inp"))
    assert d.t_max is None and d.dt_c == 0.01
    assert any("t_max" in u and "not a number" in u for u in d.unread)
