"""The seabed: bilinear elevation, its normal (against finite differences), MoorDyn's summaries."""
from __future__ import annotations

import numpy as np
import pytest

from pymoorfem.errors import ParameterError
from pymoorfem.io.bathymetry import Bathymetry
from pymoorfem.physics.seafloor import Seafloor

X, Y = np.array([-20.0, 0.0, 5.0, 30.0]), np.array([-10.0, 10.0, 12.0])


def bilinear_seabed(x, y):
    return -40.0 + 0.1 * x - 0.05 * y + 0.002 * x * y


def grid_seafloor():
    z = bilinear_seabed(X[:, None], Y[None, :])
    return Seafloor.from_bathymetry(Bathymetry(X, Y, z, "sea.txt"))


def test_elevation_is_exact_for_a_bilinear_seabed_and_clamped_outside():
    sea = grid_seafloor()
    rng = np.random.default_rng(4)
    x, y = rng.uniform(-20, 30, 50), rng.uniform(-10, 12, 50)
    np.testing.assert_allclose(sea.z_at(x, y), bilinear_seabed(x, y), atol=1e-13)
    assert sea.z_at(-100.0, 50.0) == pytest.approx(bilinear_seabed(-20.0, 12.0))
    assert sea.mean_z == pytest.approx(np.mean(bilinear_seabed(X[:, None], Y[None, :])))
    assert sea.highest_z == pytest.approx(bilinear_seabed(30.0, 12.0))     # the shallowest node
    assert sea.path == "sea.txt" and not sea.is_flat


def test_normal_is_the_unit_normal_of_the_interpolated_surface():
    sea = grid_seafloor()
    rng = np.random.default_rng(5)
    h = 1e-6
    for x, y in zip(rng.uniform(-19, 29, 20), rng.uniform(-9, 11, 20)):
        if np.min(np.abs(X - x)) < 1e-3 or np.min(np.abs(Y - y)) < 1e-3:
            continue
        dzdx = (sea.z_at(x + h, y) - sea.z_at(x - h, y)) / (2 * h)
        dzdy = (sea.z_at(x, y + h) - sea.z_at(x, y - h)) / (2 * h)
        want = np.array([-dzdx, -dzdy, 1.0]) / np.sqrt(dzdx ** 2 + dzdy ** 2 + 1.0)
        np.testing.assert_allclose(sea.normal_at(x, y), want, atol=1e-8)
    outside = sea.normal_at(50.0, 0.0)                    # beyond x: no slope along x
    assert outside[0] == 0.0 and outside[1] != 0.0 and np.linalg.norm(outside) == pytest.approx(1.0)


def test_flat_seabed():
    sea = Seafloor.flat(120.0)
    assert sea.is_flat and sea.mean_z == sea.highest_z == -120.0
    np.testing.assert_array_equal(sea.z_at([0.0, 1e4], [5.0, -3e3]), [-120.0, -120.0])
    np.testing.assert_array_equal(sea.normal_at(3.0, 4.0), [0.0, 0.0, 1.0])
    with pytest.raises(ParameterError):
        Seafloor.flat(0.0)
    with pytest.raises(ParameterError):
        Seafloor.from_grid(X, Y, np.zeros((3, 3)))
