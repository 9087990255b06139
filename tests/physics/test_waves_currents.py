"""Currents (steady, dynamic, 4-D, MoorDyn-F's profile), their union with wave grids, and the builder's errors."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pymoorfem.errors import InputError, UnsupportedFeatureError
from pymoorfem.io.water_kinematics import (
    Currents, CurrentGrid4D, DynamicCurrentProfile, ElevationSeries, SteadyCurrentProfile, WaterGrid,
    WaterKinematicsFiles, WaveKin,
)
from pymoorfem.io.waterkin_file import read_waterkin_file
from pymoorfem.physics.water_kinematics import build_water_kinematics, water_kinematics_from_waterkin_file

CASES = Path(__file__).resolve().parents[2] / "r-test-cases"
STEADY = SteadyCurrentProfile(np.array([-30.0, -10.0, 0.0]), np.array([[1.0, 0.0, 0.0], [0.5, 0.2, 0.0],
                                                                      [0.0, 0.4, 0.1]]), "c")
UNEVEN = DynamicCurrentProfile(np.array([-20.0, -10.0, 0.0]), np.array([0.0, 2.0, 5.0]),
                               np.array([[[1, .1, 0], [2, .2, 0], [3, .3, 0]], [[2, .2, 0], [3, .3, 0], [4, .4, 0]],
                                         [[5, .5, 0], [6, .6, 0], [7, .7, 0]]], dtype=float), "d")


def currents_only(mode, **files):
    return build_water_kinematics(WaterKinematicsFiles(WaveKin.NONE, mode, **files), depth=50.0)


def test_steady_profile_is_linear_in_z_and_clamped_above_and_below():
    water = currents_only(Currents.STEADY_GRID, steady_current=STEADY)
    got = water.kinematics_at([[5.0, 3.0, -20.0], [0.0, 0.0, 4.0], [0.0, 0.0, -45.0]], 12.0)
    np.testing.assert_allclose(got.velocity, [[0.75, 0.1, 0.0], [0.0, 0.4, 0.1], [1.0, 0.0, 0.0]])
    assert not got.acceleration.any() and not got.elevation.any()
    node = currents_only(Currents.STEADY_NODE, steady_current=STEADY)
    np.testing.assert_array_equal(node.kinematics_at([[0, 0, -7.5]], 0).velocity, [[0.375, 0.25, 0.025]])


def test_dynamic_profile_is_resampled_at_its_smallest_step_and_periodic():
    """Currents 2 (MoorDyn): samples at 0, 2, 4 s (dt = 2, the smallest step), the 4 s one interpolated
    between the 2 s and 5 s rows; period 6 s with the value held at the 0 s row over [4, 6)."""
    water = currents_only(Currents.DYNAMIC_GRID, dynamic_current=UNEVEN)
    at = lambda t: water.kinematics_at([[0.0, 0.0, -15.0]], t).velocity[0, 0]   # noqa: E731
    for t, want in ((0.0, 1.5), (1.0, 2.0), (3.0, 3.5), (4.0 - 1e-9, 4.5), (4.0, 1.5), (5.9, 1.5), (7.0, 2.0)):
        assert at(t) == pytest.approx(want), t


def test_dynamic_profile_at_the_nodes_is_the_table_clamped_in_time():
    water = currents_only(Currents.DYNAMIC_NODE, dynamic_current=UNEVEN)
    at = lambda t: water.kinematics_at([[0.0, 0.0, -15.0]], t).velocity[0]   # noqa: E731
    np.testing.assert_allclose(at(3.5), [4.0, 0.4, 0.0])          # halfway between 2 s (2.5) and 5 s (5.5)
    np.testing.assert_allclose(at(50.0), [5.5, 0.55, 0.0])
    np.testing.assert_allclose(at(0.0), [1.5, 0.15, 0.0])


def test_4d_current_is_multilinear_in_space_and_time():
    x, y, z, t = np.array([0.0, 10.0]), np.array([-1.0, 1.0]), np.array([-10.0, 0.0]), np.array([0.0, 4.0])
    xx, yy, zz, tt = np.meshgrid(x, y, z, t, indexing="ij")
    u = np.stack([0.1 * xx + 0.2 * tt, yy * zz, 0.05 * zz], axis=-1)
    water = currents_only(Currents.GRID_4D, current_4d=CurrentGrid4D(x, y, z, t, u, "4d"))
    got = water.kinematics_at([[2.5, 0.5, -4.0]], 3.0).velocity[0]
    np.testing.assert_allclose(got, [0.25 + 0.6, 0.5 * -4.0, -0.2], atol=1e-14)


def wave_grid_files(currents, **more):
    grid = WaterGrid(np.linspace(-50, 50, 5), np.array([0.0]), np.linspace(-50, 0, 11), "g")
    series = ElevationSeries(np.arange(0, 20.5, 0.5), np.sin(2 * np.pi * np.arange(0, 20.5, 0.5) / 10.0), "e")
    return WaterKinematicsFiles(WaveKin.ELEVATION_GRID, currents, grid=grid, elevation=series, **more)


def test_current_kept_apart_from_a_wave_grid_is_added_at_the_raw_z():
    waves = build_water_kinematics(wave_grid_files(Currents.NONE), depth=50.0, dt_wave=0.5)
    apart = build_water_kinematics(wave_grid_files(Currents.STEADY_GRID, steady_current=STEADY), depth=50.0,
                                   dt_wave=0.5, unify_current_grid=False)
    merged = build_water_kinematics(wave_grid_files(Currents.STEADY_GRID, steady_current=STEADY), depth=50.0,
                                    dt_wave=0.5)
    pts = np.array([[12.0, 0.0, -7.5], [-30.0, 0.0, -22.0], [0.0, 0.0, 0.7]])
    current = currents_only(Currents.STEADY_GRID, steady_current=STEADY).kinematics_at(pts, 2.2).velocity
    np.testing.assert_allclose(apart.kinematics_at(pts, 2.2).velocity, waves.kinematics_at(pts, 2.2).velocity + current,
                               atol=1e-14)
    assert "merged" in merged.description and not merged.tables.has_current
    diff = merged.kinematics_at(pts, 2.2).velocity - apart.kinematics_at(pts, 2.2).velocity
    assert 1e-4 < np.abs(diff).max() < 0.2          # merged: the current too is read at the stretched z


def test_builder_refuses_wavekin_6_and_missing_files():
    with pytest.raises(UnsupportedFeatureError, match="WaveKin = 6"):
        build_water_kinematics(WaterKinematicsFiles(WaveKin.KINEMATICS_GRID, Currents.NONE), depth=50.0)
    with pytest.raises(InputError, match="wave_elevation.txt"):
        build_water_kinematics(WaterKinematicsFiles(WaveKin.ELEVATION_NODE, Currents.NONE), depth=50.0)
    with pytest.raises(InputError, match="current_profile_4d.txt"):
        currents_only(Currents.GRID_4D)


def test_moordyn_f_current_profile_of_md_viv():
    water = water_kinematics_from_waterkin_file(read_waterkin_file(CASES / "md_VIV" / "WaterKin.dat"), depth=10.0)
    got = water.kinematics_at([[0.0, 0.0, -5.0], [100.0, 3.0, -10.9], [0.0, 0.0, -30.0], [0.0, 0.0, 2.0]], 4.0)
    np.testing.assert_allclose(got.velocity, np.tile([0.2, 0.0, 0.0], (4, 1)), atol=1e-15)


def test_moordyn_f_wave_modes_are_refused_with_the_file_line(tmp_path):
    text = (CASES / "md_VIV" / "WaterKin.dat").read_text().splitlines()
    text[3] = "1   WaveKinMod"
    path = tmp_path / "WaterKin.dat"
    path.write_text("\n".join(text))
    with pytest.raises(UnsupportedFeatureError) as err:
        water_kinematics_from_waterkin_file(read_waterkin_file(path), depth=10.0)
    assert (err.value.path, err.value.line, err.value.field) == (str(path), 4, "WaveKinMod")
