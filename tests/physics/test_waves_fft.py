"""FFT synthesis of wave grids (numpy), the node modes against the grid, and the grid interpolation rules."""
from __future__ import annotations

import math

import numpy as np
import pytest

from pymoorfem.io.water_kinematics import (
    Currents, ElevationSeries, FrequencyComponents, WaterGrid, WaterKinematicsFiles, WaveKin,
)
from pymoorfem.physics.grid_interpolation import grid_tables, periodic_time_weights, sample_points
from pymoorfem.physics.water_kinematics import build_water_kinematics
from pymoorfem.physics.waves import bins_from_elevation, bins_from_frequencies, wave_grid, wave_number

G, RHO, DEPTH = 9.80665, 1025.0, 60.0
GRID = WaterGrid(np.linspace(-300.0, 300.0, 13), np.array([-20.0, 0.0, 20.0]), np.linspace(-60.0, 2.0, 32), "g")


def band_limited_series(dt=0.25, n=96, seed=5):
    """A random elevation made of FFT bins below 0.5 Hz, sampled at i·dt."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) * dt
    omega = 2 * np.pi * np.arange(1, n // 2) / (n * dt)
    keep = omega < math.pi
    a, phase = rng.uniform(0, 0.3, keep.sum()), rng.uniform(0, 2 * np.pi, keep.sum())
    zeta = (a[:, None] * np.cos(omega[keep][:, None] * t + phase[:, None])).sum(0)
    return ElevationSeries(t, zeta, "e")


def test_elevation_grid_reproduces_a_band_limited_series():
    """WaveKin 3: the grid's elevation at (0, 0) at its samples is the input series."""
    series = band_limited_series()
    bins = bins_from_elevation(series, 0.25)
    assert bins.n_fft == 96 and bins.dt == pytest.approx(0.25, rel=1e-15)
    grid = wave_grid(bins, [0.0], [0.0], [-10.0, 0.0], G, DEPTH, RHO)
    np.testing.assert_allclose(grid.elevation.data[0, 0, 0, :, 0], series.elevation, atol=1e-13)


def test_elevation_series_is_resampled_made_even_and_cut_above_half_a_hertz():
    t = np.arange(0.0, 20.01, 0.05)                      # 0 … 20 s at 0.05 s: resampled at 0.5 s → 41 → 40
    slow, fast = np.cos(0.4 * np.pi * t), 0.7 * np.cos(2 * np.pi * 0.75 * t)   # 0.2 Hz and 0.75 Hz
    bins = bins_from_elevation(ElevationSeries(t, slow + fast, "e"), 0.5)
    assert bins.n_fft == 40 and not np.any(bins.coefficient[bins.omega > math.pi])
    zeta = np.fft.irfft(bins.coefficient, n=40)
    np.testing.assert_allclose(zeta, np.cos(0.4 * np.pi * np.arange(40) * 0.5), atol=1e-12)


def test_frequency_file_is_resampled_at_its_smallest_step():
    comps = FrequencyComponents(np.array([0.0, 0.2, 0.3, 0.5]), np.array([0, 1, 2j, 0]), np.array([0, 0, 1.0, 0]),
                                (1, 2, 3, 4), "f")
    bins = bins_from_frequencies(comps)
    np.testing.assert_allclose(bins.omega, np.arange(6) * 0.1, atol=1e-15)
    np.testing.assert_allclose(bins.coefficient / 5, [0, 0.5, 1, 2j, 1j, 0], atol=1e-14)
    np.testing.assert_allclose(bins.heading, [0, 0, 0, 1, 0.5, 0], atol=1e-14)
    assert bins.n_fft == 10 and bins.dt == pytest.approx(2 * math.pi / 0.1 / 10)


def test_grid_propagates_each_bin_with_its_wave_number():
    """One bin: ζ(x, t_n) = a cos(ω t_n − k x) on the grid nodes."""
    comps = FrequencyComponents(np.array([0.0, 0.3, 0.6, 0.9]), np.array([0, 0.8, 0, 0]), np.zeros(4), (1, 2, 3, 4), "f")
    bins = bins_from_frequencies(comps)
    grid = wave_grid(bins, GRID.x, GRID.y, GRID.z, G, DEPTH, RHO)
    k = wave_number(0.3, G, DEPTH)
    t = np.arange(bins.n_fft) * bins.dt
    want = 0.8 * np.cos(0.3 * t[None, :] - k * GRID.x[:, None])
    for iy in range(GRID.y.size):
        np.testing.assert_allclose(grid.elevation.data[:, iy, 0, :, 0], want, atol=1e-13)


@pytest.mark.parametrize("grid_mode, node_mode, files", [
    (WaveKin.FFT_GRID, WaveKin.FFT_NODE, "frequencies"),
    (WaveKin.ELEVATION_GRID, WaveKin.ELEVATION_NODE, "elevation"),
])
def test_node_modes_equal_the_grid_at_its_nodes_and_samples(grid_mode, node_mode, files):
    """WaveKin 4/5 sum the same components exactly: equal to the grid samples of 2/3 (stretching undone)."""
    data = dict(frequencies=FrequencyComponents(np.arange(7) * 0.15, np.array([0, 0.3, 1j, 0.2 - 0.4j, 0, 0.1, 0]),
                                                np.linspace(0, 1, 7), tuple(range(1, 8)), "f"),
                elevation=band_limited_series(0.5, 64))[files]
    grid = build_water_kinematics(WaterKinematicsFiles(grid_mode, Currents.NONE, grid=GRID, **{files: data}),
                                  depth=DEPTH, dt_wave=0.5)
    node = build_water_kinematics(WaterKinematicsFiles(node_mode, Currents.NONE, **{files: data}), depth=DEPTH,
                                  dt_wave=0.5)
    kin = grid.tables.wave_grid
    rng = np.random.default_rng(1)
    ix, iy, iz = (rng.integers(0, n, 50) for n in (GRID.x.size, GRID.y.size, 31))   # z nodes up to 0
    for it in (0, 5, kin.data.shape[3] - 1):
        zeta = grid.tables.elevation.data[ix, iy, 0, it, 0]
        z = (kin.z[iz] + DEPTH) * (zeta + DEPTH) / DEPTH - DEPTH
        got = node.kinematics_at(np.column_stack([kin.x[ix], kin.y[iy], z]), kin.t[it])
        raw = kin.data[ix, iy, iz, it]
        np.testing.assert_allclose(got.elevation, zeta, atol=1e-13)
        np.testing.assert_allclose(got.velocity, raw[:, :3], atol=1e-13)
        np.testing.assert_allclose(got.acceleration, raw[:, 3:6], atol=1e-13)
        np.testing.assert_allclose(got.dynamic_pressure, raw[:, 6], rtol=1e-12, atol=1e-9)


# ------------------------------------------------------------------------------- grid interpolation
def linear_field(x, y, z, t):
    return 1.5 - 0.3 * x + 2.0 * y + 0.7 * z - 0.25 * t + 0.01 * x * y * z * t


def test_interpolation_is_exact_for_multilinear_fields():
    x, y, z, t = np.array([-3.0, 0.0, 1.0, 7.0]), np.array([-1.0, 2.0]), np.array([-9.0, -4.0, 0.0]), np.array([0, 1, 3.0])
    data = linear_field(*np.meshgrid(x, y, z, t, indexing="ij"))[..., None] * np.array([1.0, -2.0])
    grid = grid_tables(x, y, z, data, t=t)
    rng = np.random.default_rng(0)
    pts = np.column_stack([rng.uniform(-3, 7, 30), rng.uniform(-1, 2, 30), rng.uniform(-9, 0, 30)])
    for time in (0.0, 0.4, 2.9):
        out = np.empty((30, 2))
        sample_points(grid, pts, time, out)
        want = linear_field(pts[:, 0], pts[:, 1], pts[:, 2], time)
        np.testing.assert_allclose(out[:, 0], want, atol=1e-13)
        np.testing.assert_allclose(out[:, 1], -2 * want, atol=1e-13)
    out = np.empty((1, 2))
    sample_points(grid, np.array([[-10.0, 5.0, 3.0]]), 9.0, out)        # clamped on every axis
    assert out[0, 0] == pytest.approx(linear_field(-3.0, 2.0, 0.0, 3.0), abs=1e-13)


def test_periodic_time_axis_follows_moordyn():
    """Samples at i·dt, period nt·dt; over the last interval of each period the value is v[0]."""
    assert periodic_time_weights(4, 0.5, 0.0) == (0, 0, 0.0)
    assert periodic_time_weights(4, 0.5, 0.75) == (1, 2, 0.5)
    assert periodic_time_weights(4, 0.5, 1.6) == (0, 0, 0.0)         # in [1.5, 2): held at v[0]
    lo, hi, f = periodic_time_weights(4, 0.5, 2.25)                   # next period
    assert (lo, hi) == (0, 1) and f == pytest.approx(0.5)
    assert periodic_time_weights(1, 0.5, 3.0) == (0, 0, 0.0)
    grid = grid_tables([0.0], [0.0], [0.0], np.array([1.0, 2.0, 4.0, 8.0]).reshape(1, 1, 1, 4, 1), dt=0.5)
    out = np.empty((1, 1))
    for t, want in ((0.25, 1.5), (1.25, 6.0), (1.75, 1.0), (2.75, 3.0)):
        sample_points(grid, np.zeros((1, 3)), t, out)
        assert out[0, 0] == pytest.approx(want)


def test_grid_tables_refuse_bad_axes():
    with pytest.raises(ValueError, match="strictly increasing"):
        grid_tables([0.0, 0.0], [0.0], [0.0], np.zeros((2, 1, 1, 1, 1)), t=[0.0])
    with pytest.raises(ValueError, match="does not match"):
        grid_tables([0.0, 1.0], [0.0], [0.0], np.zeros((3, 1, 1, 1, 1)), t=[0.0])
