"""Linear (Airy) wave kinematics against the closed form, in finite depth and deep water.

The closed form is written here from the textbook (ζ = a cos(kx − ωt), u = aω cosh k(z+h)/sinh kh cos(kx − ωt),
w = aω sinh k(z+h)/sinh kh sin(kx − ωt), p = ρ g a cosh k(z+h)/cosh kh cos(kx − ωt)), with Wheeler's
stretching z_s = h (z + h)/(ζ + h) − h applied as MoorDyn does; every wave mode must reproduce it.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from pymoorfem.errors import ParameterError
from pymoorfem.io.water_kinematics import Currents, FrequencyComponents, WaterKinematicsFiles, WaveKin
from pymoorfem.physics.water_kinematics import ExternalWaveKinematics, build_water_kinematics
from pymoorfem.physics.waves import depth_functions, wave_number

G, RHO = 9.80665, 1025.0


def airy(a, omega, h, x, z, t, heading=0.0):
    """Closed-form linear wave of amplitude a [m] travelling along ``heading``; deep water for h = inf."""
    k = omega ** 2 / G if math.isinf(h) else wave_number(omega, G, h)
    phase = k * (x[:, 0] * math.cos(heading) + x[:, 1] * math.sin(heading)) - omega * t
    zeta = a * np.cos(phase)
    zs = z if math.isinf(h) else h * (z + h) / (zeta + h) - h
    zs = np.minimum(zs, 0.0)
    if math.isinf(h):
        c = s = p = np.exp(k * zs)
    else:
        c = np.cosh(k * (zs + h)) / np.sinh(k * h)
        s = np.sinh(k * (zs + h)) / np.sinh(k * h)
        p = np.cosh(k * (zs + h)) / np.cosh(k * h)
    along = np.array([math.cos(heading), math.sin(heading), 0.0])
    u = (a * omega * c * np.cos(phase))[:, None] * along
    u[:, 2] = a * omega * s * np.sin(phase)
    du = (a * omega ** 2 * c * np.sin(phase))[:, None] * along
    du[:, 2] = -a * omega ** 2 * s * np.cos(phase)
    return u, du, zeta, RHO * G * a * p * np.cos(phase)


def one_component(omega, amplitude, heading=0.0, mode=WaveKin.COMPONENTS_NODE, extra_bins=0):
    """WaveKin 7 (or 2/4) files holding one wave: rows 0, ω (and 2ω, … for the FFT modes)."""
    omegas = np.arange(2 + extra_bins) * omega
    amp = np.zeros(omegas.size, complex)
    amp[1] = amplitude
    comps = FrequencyComponents(omegas, amp, np.full(omegas.size, heading), tuple(range(1, omegas.size + 1)), "f")
    return WaterKinematicsFiles(mode, Currents.NONE, frequencies=comps)


def sample_points(h, n=40, seed=3):
    rng = np.random.default_rng(seed)
    bottom = -min(h, 80.0)
    return np.column_stack([rng.uniform(-200, 200, n), rng.uniform(-50, 50, n), rng.uniform(bottom, -0.5, n)])


# -------------------------------------------------------------------------------------- dispersion
@pytest.mark.parametrize("depth", [0.5, 10.0, 50.0, 1000.0])
def test_dispersion_relation_to_round_off(depth):
    omega = np.geomspace(1e-3, 30.0, 200)
    k = wave_number(omega, G, depth)
    np.testing.assert_allclose(G * k * np.tanh(k * depth), omega ** 2, rtol=2e-15, atol=0)  # ~ 9 ulp


def test_dispersion_limits():
    assert wave_number(0.0, G, 20.0) == 0.0
    np.testing.assert_array_equal(wave_number([0.5, 2.0], G, math.inf), np.array([0.5, 2.0]) ** 2 / G)
    k = wave_number(1e-4, G, 10.0)      # shallow water: k → ω/√(gh), relative error ≈ (kh)²/6
    assert k == pytest.approx(1e-4 / math.sqrt(G * 10.0), rel=(k * 10.0) ** 2)
    assert wave_number(5.0, G, 100.0) == pytest.approx(25.0 / G, rel=1e-15)   # kh ≈ 255: deep
    with pytest.raises(ParameterError):
        wave_number(-1.0, G, 10.0)


def test_depth_functions_equal_the_hyperbolic_ratios():
    for k, z, h in ((0.05, -7.0, 30.0), (1.3, -0.2, 4.0), (0.01, -50.0, 60.0), (2.0, 1.0, 10.0)):
        c, s, p = depth_functions(k, z, h)
        assert c == pytest.approx(math.cosh(k * (z + h)) / math.sinh(k * h), rel=1e-13)
        assert s == pytest.approx(math.sinh(k * (z + h)) / math.sinh(k * h), rel=1e-13)
        assert p == pytest.approx(math.cosh(k * (z + h)) / math.cosh(k * h), rel=1e-13)
    assert depth_functions(0.7, -3.0, math.inf) == (math.exp(0.7 * -3.0),) * 3
    assert depth_functions(0.0, -3.0, 10.0) == (0.0, 0.0, 1.0)


# ------------------------------------------------------------------------------ kinematics, by mode
@pytest.mark.parametrize("depth, omega", [(30.0, 0.45), (200.0, 0.8), (1000.0, 2.0)])
@pytest.mark.parametrize("heading", [0.0, 0.7])
def test_summed_components_match_airy(depth, omega, heading):
    """WaveKin 7: ζ = |A| sin(θ + arg A); A = i a gives a cos(kx − ωt) (finite depth; kh ≈ 400: deep)."""
    water = build_water_kinematics(one_component(omega, 1j * 1.5, heading), depth=depth)
    pts = sample_points(depth)
    for t in (0.0, 3.3, 17.9):
        got = water.kinematics_at(pts, t)
        want = airy(1.5, omega, depth, pts, pts[:, 2], t, heading)
        for g, w in zip(got, (want[0], want[1], want[2], want[3])):
            np.testing.assert_allclose(g, w, rtol=1e-9, atol=1e-9 * np.abs(w).max())


def test_deep_water_is_the_exponential_decay():
    """kh ≈ 4000: MoorDyn's formulas equal e^{k z} (closed form with h = inf) to round-off."""
    water = build_water_kinematics(one_component(2.0, 1j * 0.5), depth=10000.0)
    pts = sample_points(10000.0)
    got = water.kinematics_at(pts, 1.7)
    want = airy(0.5, 2.0, math.inf, pts, pts[:, 2], 1.7)
    stretch = 10000.0 * (pts[:, 2] + 10000.0) / (want[2] + 10000.0) - 10000.0 - pts[:, 2]
    assert np.abs(stretch).max() < 0.5                            # stretching matters little, and
    want = airy(0.5, 2.0, math.inf, pts, pts[:, 2] + stretch, 1.7)  # is applied as MoorDyn does
    np.testing.assert_allclose(got.velocity, want[0], atol=1e-12)
    np.testing.assert_allclose(got.acceleration, want[1], atol=1e-12)
    np.testing.assert_allclose(got.elevation, want[2], atol=1e-14)


@pytest.mark.parametrize("mode", [WaveKin.FFT_NODE, WaveKin.FFT_GRID])
def test_fft_modes_match_airy_with_the_cosine_convention(mode):
    """WaveKin 2 and 4: ζ = Re(A e^{i(ωt − kx)}), so a real A = a is a cos(kx − ωt); the grid at its nodes
    and sample times equals the closed form."""
    depth, omega = 40.0, 0.5
    files = one_component(omega, 2.0, mode=mode, extra_bins=2)
    if mode is WaveKin.FFT_GRID:
        from pymoorfem.io.water_kinematics import WaterGrid
        z = np.linspace(-40.0, 0.0, 9)
        files = WaterKinematicsFiles(mode, Currents.NONE, grid=WaterGrid(np.linspace(-100, 100, 9), np.array([0.0]),
                                                                         z, "g"), frequencies=files.frequencies)
    water = build_water_kinematics(files, depth=depth)
    dt = 2 * math.pi / omega / 6                                   # 4 bins → 6 samples per period
    x = np.linspace(-100, 100, 9)
    for n in (0, 1, 4, 7):
        t = n * dt
        zeta = airy(2.0, omega, depth, np.column_stack([x, 0 * x]), 0 * x, t)[2]
        zs = -15.0                                                # a grid node, reached at the physical z:
        z = (zs + depth) * (zeta + depth) / depth - depth
        pts = np.column_stack([x, 0 * x, z])
        got = water.kinematics_at(pts, t)
        want = airy(2.0, omega, depth, pts, z, t)
        for g, w in zip(got, want):
            np.testing.assert_allclose(g, w, rtol=1e-9, atol=1e-9 * np.abs(w).max())


def test_above_the_surface_the_surface_values_are_used():
    water = build_water_kinematics(one_component(0.6, 1j), depth=25.0)
    pts = np.array([[3.0, 1.0, 0.0]])
    zeta = water.kinematics_at(pts, 2.0).elevation[0]
    at_surface = water.kinematics_at([[3.0, 1.0, zeta]], 2.0)
    above = water.kinematics_at([[3.0, 1.0, zeta + 4.0]], 2.0)
    for a, b in zip(at_surface, above):
        np.testing.assert_array_equal(a, b)
    assert np.abs(above.velocity).max() > 0.1


def test_external_wave_kinematics_store_the_hosts_values():
    nodes = np.array([[0.0, 0.0, -5.0], [10.0, 0.0, -20.0]])
    files = WaterKinematicsFiles(WaveKin.EXTERNAL, Currents.NONE)
    water = build_water_kinematics(files, depth=50.0, external_nodes=nodes)
    np.testing.assert_array_equal(water.external.coordinates, nodes)
    u, ud = np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]), np.array([[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]])
    water.external.set(u.ravel(), ud, 7.5)
    got = water.kinematics_at(nodes, 8.0)
    np.testing.assert_array_equal(got.velocity, u)
    np.testing.assert_array_equal(got.acceleration, ud)
    assert water.external.time == 7.5 and not got.elevation.any() and not got.dynamic_pressure.any()
    with pytest.raises(ParameterError):
        water.external.set(u[:1], ud[:1], 8.0)
    with pytest.raises(ParameterError):
        water.kinematics_at(nodes[:1], 8.0)
    with pytest.raises(ParameterError):
        ExternalWaveKinematics(np.zeros((0, 3))).set([], [], 0.0)
