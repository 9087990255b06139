"""Readers of MoorDyn's water-kinematics and bathymetry files: the r-test decks' numbers, and file:line errors."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from pymoorfem.errors import InputError, InputFileError, UnsupportedFeatureError
from pymoorfem.io import bathymetry as bathy
from pymoorfem.io import water_kinematics as wk
from pymoorfem.io.moordyn_input import read
from pymoorfem.io.waterkin_file import WaterKinSource, parse_waterkin_option, read_waterkin_file

CASES = Path(__file__).resolve().parents[2] / "r-test-cases"
WAVEKIN_2 = CASES / "mdc_wavekin_2"


# ---------------------------------------------------------------------------------- the r-test files
def test_water_grid_of_wavekin_2():
    grid = wk.read_water_grid(WAVEKIN_2 / "water_grid.txt")
    np.testing.assert_array_equal(grid.x, np.arange(-450.0, 51.0))
    np.testing.assert_array_equal(grid.y, [-2.0, -1.0, 0.0, 1.0, 2.0])
    np.testing.assert_array_equal(grid.z, np.arange(-51.0, 6.0))


def test_wave_elevation_of_wavekin_2_is_a_15_s_sine():
    series = wk.read_wave_elevation(WAVEKIN_2 / "wave_elevation.txt")
    assert series.time.size == 101 and series.time[-1] == 15.0
    np.testing.assert_allclose(series.elevation, np.sin(2 * np.pi * series.time / 15.0), atol=1e-12)


def test_current_profiles_of_wavekin_2():
    steady = wk.read_current_profile(WAVEKIN_2 / "current_profile.txt")
    assert steady.z.size == 57
    np.testing.assert_array_equal(steady.velocity[steady.z == -10.0], [[1.25, 0.0, 0.0]])
    dynamic = wk.read_current_profile_dynamic(WAVEKIN_2 / "current_profile_dynamic.txt")
    np.testing.assert_array_equal(dynamic.z, np.arange(-41.0, 1.0))
    np.testing.assert_array_equal(dynamic.time, np.arange(60.0))
    assert dynamic.velocity.shape == (60, 42, 3) and not dynamic.velocity[..., 2].any()


def test_wave_frequencies_of_wavekin_2_and_7():
    freq = wk.read_wave_frequencies(WAVEKIN_2 / "wave_frequencies.txt")
    assert freq.omega.size == 14 and freq.omega[-1] == 6.0
    assert freq.amplitude[freq.omega == 0.4][0] == 1j and not freq.heading.any()
    seven = wk.read_wave_frequencies(CASES / "mdc_wavekin_7" / "wave_frequencies.txt")
    np.testing.assert_array_equal(seven.heading, [0.0, 0.0, 1.57, 0.0])
    assert seven.lines == (1, 2, 3, 4)


def test_4d_current_of_wavekin_4_follows_its_generator():
    grid = wk.read_current_profile_4d(CASES / "mdc_wavekin_4" / "current_profile_4d.txt")
    assert grid.velocity.shape == (11, 2, 36, 2, 3)
    x, t = grid.x[:, None, None, None], grid.t[None, None, None, :]
    np.testing.assert_allclose(grid.velocity[..., 0], np.broadcast_to(0.1 * x + 0.1 * t, (11, 2, 36, 2)),
                               atol=1e-5)
    assert not grid.velocity[..., 1:].any()
    assert grid.velocity[0, 0, 0, 0, 0] == -5.0   # the first data row, which MoorDyn-C 2.7 skips


def test_seafloor_of_mdc_seafloor_is_a_plane():
    sea = bathy.read_seafloor_file(CASES / "mdc_seafloor" / "3D_seafloor" / "seafloor_profile_3d.txt")
    assert sea.z.shape == (100, 5)
    np.testing.assert_allclose(sea.z, np.broadcast_to(-30.0 + 0.2 * sea.x[:, None], (100, 5)), atol=1e-12)


def test_moordyn_f_waterkin_file_of_md_viv():
    w = read_waterkin_file(CASES / "md_VIV" / "WaterKin.dat")
    assert (w.wave_mode, w.wave_kin_file, w.dt_wave, w.heading, w.current_mode) == (0, "", 0.5, 0.0, 1)
    np.testing.assert_allclose(w.grid.x[[0, -1]], [-24.0, 150.0])
    assert (w.grid.x.size, w.grid.y.size, w.grid.z.size) == (100, 5, 60)
    np.testing.assert_allclose(w.current.z[[0, -1]], [-11.0, 0.0])
    np.testing.assert_array_equal(w.current.velocity, np.tile([0.2, 0.0, 0.0], (50, 1)))


def test_waterkin_options_of_the_r_test_decks():
    viv = read(CASES / "md_VIV" / "moordyn.dat").options["WaterKin"]
    assert parse_waterkin_option(viv) == (WaterKinSource.FILE, "WaterKin.dat")
    frm = read(CASES / "MHK_RM1_Floating_Tank-scaled" / "FRM1Q_MoorDyn.dat").options["WaterKin"]
    assert parse_waterkin_option(frm) == (WaterKinSource.SEASTATE, "")
    assert parse_waterkin_option("  ") == (WaterKinSource.NONE, "")
    with pytest.raises(InputError, match="file name or SEASTATE") as err:
        parse_waterkin_option("3", "deck.dat", 12)
    assert (err.value.line, err.value.field) == (12, "WaterKin")


# ------------------------------------------------------------------------------------- mode → files
def test_files_needed_per_mode():
    assert wk.files_needed(wk.WaveKin.NONE, wk.Currents.NONE) == ()
    assert wk.files_needed(2, 1) == ("wave_frequencies.txt", "water_grid.txt", "current_profile.txt")
    assert wk.files_needed(3, 5) == ("wave_elevation.txt", "water_grid.txt", "current_profile_4d.txt")
    assert wk.files_needed(5, 4) == ("wave_elevation.txt", "current_profile_dynamic.txt")
    assert wk.files_needed(7, 3) == ("wave_frequencies.txt", "current_profile.txt")
    with pytest.raises(UnsupportedFeatureError, match="WaveKin = 6"):
        wk.files_needed(6, 0)


def test_read_files_for_wavekin_2_reads_what_the_mode_needs():
    files = wk.read_water_kinematics_files(WAVEKIN_2, 2, 1)
    assert files.frequencies is not None and files.grid is not None and files.steady_current is not None
    assert files.elevation is None and files.dynamic_current is None and files.current_4d is None


def test_missing_file_is_an_input_file_error(tmp_path):
    with pytest.raises(InputFileError) as err:
        wk.read_water_kinematics_files(tmp_path, 3, 0)
    assert err.value.path.endswith("wave_elevation.txt")


# --------------------------------------------------------------------------------------- bad content
GRID_HEAD = "h1\nh2\nh3\n"


@pytest.mark.parametrize("body, line, field, message", [
    ("1\n0 1 2\n0\n\n", 7, "grid", "needs 9 lines"),
    ("3\n0 1\n0\n\n0\n\n", 4, "x", "0, 1 or 2"),
    ("2\n-5 5 1\n0\n\n0\n\n", 5, "x", "n >= 2"),
    ("0\n\n1\n1 0 2\n0\n\n", 7, "y", "strictly increasing"),
    ("0\n\n0\n\n1\n-1 zero\n", 9, "z", "expected a number"),
])
def test_water_grid_errors(write, body, line, field, message):
    path = write(GRID_HEAD + body, "water_grid.txt")
    with pytest.raises(InputError, match=message) as err:
        wk.read_water_grid(path)
    assert (err.value.path, err.value.line, err.value.field) == (str(path), line, field)


def test_water_grid_lattice(write):
    grid = wk.read_water_grid(write(GRID_HEAD + "2\n-10, 10, 5\n0\nignored\n1\n-3 -1\n", "g.txt"))
    np.testing.assert_array_equal(grid.x, [-10, -5, 0, 5, 10])
    np.testing.assert_array_equal(grid.y, [0.0])


@pytest.mark.parametrize("text, line, field, message", [
    ("0 0\n1 0.5\n1 0.2\n", 3, "time", "strictly increasing"),
    ("0 0\n1\n", 2, "time elevation", "time elevation"),
    ("0 0\n1 x\n", 2, "time elevation", "expected a number"),
])
def test_wave_elevation_errors(write, text, line, field, message):
    with pytest.raises(InputError, match=message) as err:
        wk.read_wave_elevation(write(text, "e.txt"))
    assert (err.value.line, err.value.field) == (line, field)


def test_moordyn_f_elevation_series_may_have_a_header(write):
    series = wk.read_wave_elevation(write("Time Elev\n(s) (m)\n0 0\n1 2\n", "e.txt"), skip_text_header=True)
    np.testing.assert_array_equal(series.elevation, [0.0, 2.0])


@pytest.mark.parametrize("text, line, field, message", [
    ("0 0 0\n0.1 1 0 7.0\n", 2, "heading", "±2π"),
    ("0 0 0\n0.1 1\n", 2, "omega re im heading", "omega re im"),
    ("0 0 0\n-0.1 1 0\n", 2, "omega", ">= 0"),
    ("0 0 0\n", None, "omega", "at least 2"),
])
def test_wave_frequency_errors(write, text, line, field, message):
    with pytest.raises(InputError, match=message) as err:
        wk.read_wave_frequencies(write(text, "f.txt"))
    assert (err.value.line, err.value.field) == (line, field)


def test_current_profile_errors(write):
    with pytest.raises(InputError, match="strictly increasing") as err:
        wk.read_current_profile(write("a\nb\nc\n-10 1\n-5 1\n-7 1\n", "c.txt"))
    assert (err.value.line, err.value.field) == (6, "z")
    profile = wk.read_current_profile(write("a\nb\nc\n-10 1\n-5 2 3\n", "c2.txt"))
    np.testing.assert_array_equal(profile.velocity, [[1, 0, 0], [2, 3, 0]])


def test_dynamic_current_rows(write):
    head = "1\n2\n3\n4\n-10 0\n6\n"
    prof = wk.read_current_profile_dynamic(write(head + "0 1 2\n5 3 4 0.1 0.2\n", "d.txt"))
    np.testing.assert_array_equal(prof.velocity[1], [[3, 0.1, 0], [4, 0.2, 0]])
    with pytest.raises(InputError, match="the time and 2, 4 or 6 velocities") as err:
        wk.read_current_profile_dynamic(write(head + "0 1 2 3\n", "d2.txt"))
    assert err.value.line == 7


FOUR_D = "2 1 1 1\n0 1\n0\n-5\n0\n"


def test_4d_current_grid_errors(write):
    ok = wk.read_current_profile_4d(write(FOUR_D + "0 0 -5 0 1 2 3\n1 0 -5 0 4 5 6\n", "a.txt"))
    np.testing.assert_array_equal(ok.velocity[:, 0, 0, 0], [[1, 2, 3], [4, 5, 6]])
    with pytest.raises(InputError, match="have no row") as err:
        wk.read_current_profile_4d(write(FOUR_D + "0 0 -5 0 1 2 3\n", "b.txt"))
    assert err.value.field == "x y z t"
    with pytest.raises(InputError, match="given twice") as err:
        wk.read_current_profile_4d(write(FOUR_D + "0 0 -5 0 1 2 3\n0 0 -5 0 1 2 3\n", "c.txt"))
    assert err.value.line == 7
    with pytest.raises(InputError, match="not on the grid axis") as err:
        wk.read_current_profile_4d(write(FOUR_D + "0.5 0 -5 0 1 2 3\n", "d.txt"))
    assert (err.value.line, err.value.field) == (6, "x")


SEA_HEAD = "2 2\n0 10\n-1 1\n"


def test_seafloor_file_errors(write):
    with pytest.raises(InputError, match="expected 2 x ticks") as err:
        bathy.read_seafloor_file(write("2 2\n0 10 20\n-1 1\n0 -1 -5\n", "s.txt"))
    assert (err.value.line, err.value.field) == (2, "x")
    with pytest.raises(InputError, match="have no row"):
        bathy.read_seafloor_file(write(SEA_HEAD + "0 -1 -5\n", "s2.txt"))
    with pytest.raises(InputError, match="'x y z'") as err:
        bathy.read_seafloor_file(write(SEA_HEAD + "0 -1\n", "s3.txt"))
    assert err.value.line == 4


def test_moordyn_f_bathymetry_is_depth_positive_down(write):
    text = "title\nnGridX 3\nnGridY 2\n-10 0 10\n-5 100 110 120\n5 200 210 220\n"
    sea = bathy.read_moordyn_f_bathymetry(write(text, "bath.txt"))
    np.testing.assert_array_equal(sea.x, [-10, 0, 10])
    np.testing.assert_array_equal(sea.y, [-5, 5])
    np.testing.assert_array_equal(sea.z, [[-100, -200], [-110, -210], [-120, -220]])
    with pytest.raises(InputError, match="y and 3 depths") as err:
        bathy.read_moordyn_f_bathymetry(write(text.replace("5 200 210 220", "5 200 210"), "b2.txt"))
    assert err.value.line == 6


def test_moordyn_f_depth_text():
    assert bathy.depth_or_bathymetry_file("2.0E2") == 200.0
    assert bathy.depth_or_bathymetry_file('"bathymetry.txt"') == "bathymetry.txt"
    assert bathy.depth_or_bathymetry_file("") is None


def test_find_seafloor_file(tmp_path, monkeypatch):
    deck = tmp_path / "deck" / "lines.txt"
    (tmp_path / "deck").mkdir()
    (tmp_path / "deck" / "sea.txt").write_text("x")
    assert bathy.find_seafloor_file("sea.txt", deck) == tmp_path / "deck" / "sea.txt"
    monkeypatch.chdir(tmp_path)
    (tmp_path / "sea.txt").write_text("y")
    assert bathy.find_seafloor_file("sea.txt", deck) == Path("sea.txt")
    with pytest.raises(InputFileError, match="not found"):
        bathy.find_seafloor_file("other.txt", deck)


def test_moordyn_f_waterkin_errors(write):
    text = (CASES / "md_VIV" / "WaterKin.dat").read_text()
    lines = text.splitlines()
    lines[3] = "5   WaveKinMod"
    with pytest.raises(InputError, match="WaveKinMod must be 0, 1 or 2") as err:
        read_waterkin_file(write("\n".join(lines), "w.dat"))
    assert (err.value.line, err.value.field) == (4, "WaveKinMod")
    flipped = text.splitlines()[:17] + ["-1 0.3 0", "-5 0.1 0", "-9 0.2 0.1", "----"]
    w = read_waterkin_file(write("\n".join(flipped), "w2.dat"))
    np.testing.assert_array_equal(w.current.z, [-9, -5, -1])
    np.testing.assert_array_equal(w.current.velocity[0], [0.2, 0.1, 0.0])
    assert math.isclose(w.heading, 0.0)
