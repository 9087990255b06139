"""Linear (Airy) waves: dispersion, the depth functions, MoorDyn's spectra, and their kinematics.

Symbols: ω angular frequency [rad/s], k wave number [rad/m], h water depth [m], β heading [rad] (the
direction of propagation, from +x towards +y), l = x cos β + y sin β [m], g [m/s²], ρ_w [kg/m³].
A wave field is a sum of components with complex amplitudes A [m] and phases θ = ω t − k l; with
E = A e^{iθ}:

    ζ = Re E                      u_h = ω C(z) Re E   (along β)      u_z = −ω S(z) Im E
    p_dyn = ρ_w g P(z) Re E       a_h = −ω² C(z) Im E                 a_z = −ω² S(z) Re E

    C = cosh k(z+h) / sinh kh,    S = sinh k(z+h) / sinh kh,    P = cosh k(z+h) / cosh kh,

with the dispersion relation ω² = g k tanh kh. The kinematics of a point at z are those of linear theory
at Wheeler's stretched elevation z_s = h̄ (z − b)/(ζ − b) − h̄, which maps the water column [b, ζ] onto
[−h̄, 0] (b the local seabed elevation, h̄ the mean depth; MoorDyn-C's ``WaveGrid::getWaveKin`` and
``SpectrumKin::getWaveKin``).

MoorDyn-C's wave modes reduce to two representations:

* :class:`SpectralBins`: the one-sided FFT of the elevation at (0, 0) on an even number of samples,
  built from ``wave_frequencies.txt`` (WaveKin 2, 4: the spectrum resampled at the smallest frequency
  step, bin m = A_m·(n_w − 1)) or from ``wave_elevation.txt`` (WaveKin 3, 5: the series resampled at
  ``dtWave``, made even, FFT'd, bins above 0.5 Hz set to 0). :func:`wave_grid` synthesises the grid
  (WaveKin 2, 3) by inverse real FFTs (numpy) at every (x, y, z); :func:`components_from_bins` turns the
  bins into components summed exactly at a point (WaveKin 4, 5), equal to the grid at its nodes and
  sample times.
* components read as given (WaveKin 7, :func:`components_from_frequencies`): ζ = Σ |A| sin(θ + arg A),
  i.e. A_cos = −i·A. MoorDyn returns p_dyn = 0 for WaveKin 7; here it is ρ_w g P Re E.

The depth h of the dispersion relation and of C, S, P is the mean depth h̄: WtrDpth over a flat seabed,
minus the mean grid elevation over a 3-D seabed (what the ``moordyn`` 2.7 package computes, in every mode).

In every mode a point above the instantaneous surface takes the surface values (z_s clamped at 0; for
WaveKin 7 this is what the ``moordyn`` 2.7 package computes, not the zero that one revision of MoorDyn's
sources writes);
below the seabed z_s < −h̄ and the formulas are evaluated there (components) or the grid is clamped at
its lowest z (grids).

Kinematics are evaluated by the compiled kernels :func:`grid_wave_at` and :func:`component_wave_at`,
which fill ``out`` = [u (3), a (3), p_dyn, ζ].
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numba import njit

from pymoorfem.errors import InputError, ParameterError
from pymoorfem.physics.grid_interpolation import GridTables, grid_tables, sample

__all__ = [
    "wave_number", "depth_functions", "SpectralBins", "bins_from_frequencies", "bins_from_elevation",
    "ComponentTables", "components_from_bins", "components_from_frequencies", "WaveGrid", "wave_grid",
    "grid_wave_at", "component_wave_at", "OUT_U", "OUT_UD", "OUT_PDYN", "OUT_ZETA", "OUT_SIZE",
]

OUT_U, OUT_UD, OUT_PDYN, OUT_ZETA, OUT_SIZE = slice(0, 3), slice(3, 6), 6, 7, 8
"""Layout of the kernels' ``out`` array: velocity, acceleration, dynamic pressure, elevation."""

_ELEVATION_CUTOFF = math.pi
"""WaveKin 3/5: FFT bins above 0.5 Hz (π rad/s) are dropped, as MoorDyn-C does."""


def wave_number(omega, gravity: float, depth: float) -> np.ndarray:
    """k [rad/m] solving ω² = g k tanh(k h) to round-off (k = ω²/g for ``depth = inf``; k = 0 for ω = 0).

    Newton's method on x = k h from Fenton's explicit approximation.
    """
    shape = np.shape(omega)
    omega = np.atleast_1d(np.asarray(omega, dtype=float)).reshape(-1)
    if np.any(omega < 0) or not np.all(np.isfinite(omega)):
        raise ParameterError("omega", omega, "finite angular frequencies >= 0 [rad/s]")
    if not gravity > 0 or not depth > 0:
        raise ParameterError("gravity, depth", (gravity, depth), "positive values")
    deep = omega ** 2 / gravity
    if math.isinf(depth):
        return deep.reshape(shape)
    c = (deep * depth)[omega > 0]
    x = c / np.tanh(c ** 0.75) ** (2.0 / 3.0)
    for _ in range(50):
        t = np.tanh(x)
        step = (x * t - c) / (t + x * (1.0 - t * t))
        x = x - step
        if np.all(np.abs(step) <= 4e-16 * x):
            break
    else:  # pragma: no cover - Newton converges in a handful of steps from Fenton's start
        raise ArithmeticError("the dispersion relation did not converge")
    k = np.zeros(omega.shape)
    k[omega > 0] = x / depth
    return k.reshape(shape)


@njit(cache=True)
def depth_functions(k, z, h):
    """(C, S, P) at elevation z [m] for wave number k [rad/m] in depth h [m] (module docstring).

    Written with exponentials so that deep water (large kh, or h = inf) is exact; k = 0 gives (0, 0, 1).
    """
    if k <= 0.0:
        return 0.0, 0.0, 1.0
    up = math.exp(k * z)
    down = math.exp(-k * (z + 2.0 * h))
    decay = math.exp(-2.0 * k * h)
    denominator = -math.expm1(-2.0 * k * h)
    return (up + down) / denominator, (up - down) / denominator, (up + down) / (1.0 + decay)


@dataclass(frozen=True, eq=False)
class SpectralBins:
    """The one-sided FFT of the elevation at (0, 0): bin m at ω_m = m·dω.

    Attributes
    ----------
    omega : ndarray (n_fft/2 + 1,)   [rad/s]
    coefficient : ndarray            complex FFT coefficients Z_m (unnormalised, numpy's rfft convention)
    heading : ndarray                β_m [rad]
    n_fft : int                      number of time samples (even)
    """

    omega: np.ndarray
    coefficient: np.ndarray
    heading: np.ndarray
    n_fft: int

    @property
    def dt(self) -> float:
        """Sample spacing [s] of the synthesised series, 2π/(dω·n_fft)."""
        return (2.0 * math.pi / (self.omega[1] - self.omega[0])) / self.n_fft


def bins_from_frequencies(components) -> SpectralBins:
    """WaveKin 2/4: ``wave_frequencies.txt`` (:class:`~pymoorfem.io.water_kinematics.FrequencyComponents`)
    resampled at its smallest frequency step, amplitude and heading interpolated linearly."""
    omega = components.omega
    if omega[0] != 0.0:
        raise InputError(f"the first frequency must be 0 rad/s, got {omega[0]}", components.path,
                         components.lines[0], "omega")
    steps = np.diff(omega)
    if np.any(steps <= 0):
        bad = int(np.flatnonzero(steps <= 0)[0]) + 1
        raise InputError("frequencies must be strictly increasing for WaveKin 2 and 4", components.path,
                         components.lines[bad], "omega")
    d_omega = float(np.min(steps))
    n_w = int(math.floor(omega[-1] / d_omega)) + 1
    grid_omega = np.arange(n_w) * d_omega
    amplitude = np.interp(grid_omega, omega, components.amplitude)
    heading = np.interp(grid_omega, omega, components.heading)
    return SpectralBins(grid_omega, amplitude * (n_w - 1), heading, 2 * (n_w - 1))


def bins_from_elevation(series, dt_wave: float) -> SpectralBins:
    """WaveKin 3/5: an :class:`~pymoorfem.io.water_kinematics.ElevationSeries` resampled at
    ``dt_wave`` from t = 0 to its last time (clamped linear interpolation), trimmed to an even number of
    samples, FFT'd, and cut above 0.5 Hz."""
    if not dt_wave > 0:
        raise ParameterError("dtWave", dt_wave, "a positive wave time step [s]")
    n_t = int(math.floor(series.time[-1] / dt_wave)) + 1
    n_t -= n_t % 2
    if n_t < 2:
        raise InputError(f"the elevation series lasts {series.time[-1]} s: less than 2 samples of dtWave = "
                         f"{dt_wave} s", series.path, None, "time")
    elevation = np.interp(np.arange(n_t) * dt_wave, series.time, series.elevation)
    coefficient = np.fft.rfft(elevation)
    d_omega = math.pi / (dt_wave * (n_t // 2))
    omega = np.arange(coefficient.size) * d_omega
    coefficient[omega > _ELEVATION_CUTOFF] = 0.0
    return SpectralBins(omega, coefficient, np.zeros(omega.size), n_t)


class ComponentTables(NamedTuple):
    """Wave components for :func:`component_wave_at`.

    Attributes
    ----------
    data : ndarray (6, n)   rows ω [rad/s], k [rad/m], Re A, Im A [m], cos β, sin β
    depth : float           h in the depth functions [m]
    rho_g : float           ρ_w g [N/m³]
    """

    data: np.ndarray
    depth: float
    rho_g: float


def _component_tables(omega, amplitude, heading, k, depth, rho_g) -> ComponentTables:
    data = np.ascontiguousarray(np.vstack([omega, k, amplitude.real, amplitude.imag, np.cos(heading),
                                           np.sin(heading)]).astype(np.float64))
    return ComponentTables(data, float(depth), float(rho_g))


def components_from_bins(bins: SpectralBins, gravity: float, depth: float, water_density: float) -> ComponentTables:
    """WaveKin 4/5: the bins as components, A_m = w_m Z_m / n_fft (w = 1 for the 0 and Nyquist bins, else 2)."""
    weight = np.full(bins.omega.size, 2.0)
    weight[0] = 1.0
    weight[-1] = 1.0
    amplitude = bins.coefficient * weight / bins.n_fft
    k = wave_number(bins.omega, gravity, depth)
    return _component_tables(bins.omega, amplitude, bins.heading, k, depth, water_density * gravity)


def components_from_frequencies(components, gravity: float, depth: float, water_density: float) -> ComponentTables:
    """WaveKin 7: every row of ``wave_frequencies.txt`` as given, ζ = Σ |A| sin(θ + arg A)."""
    if components.omega[0] != 0.0:
        raise InputError(f"the first frequency must be 0 rad/s, got {components.omega[0]}", components.path,
                         components.lines[0], "omega")
    k = wave_number(components.omega, gravity, depth)
    return _component_tables(components.omega, -1j * components.amplitude, components.heading, k, depth,
                             water_density * gravity)


@dataclass(frozen=True, eq=False)
class WaveGrid:
    """Wave kinematics on an (x, y, z, t) grid with a uniform periodic time axis.

    Attributes
    ----------
    kinematics : GridTables   data (nx, ny, nz, nt, 7): u (3) [m/s], a (3) [m/s²], p_dyn [Pa]
    elevation : GridTables    data (nx, ny, 1, nt, 1): ζ [m]
    """

    kinematics: GridTables
    elevation: GridTables

    @classmethod
    def from_arrays(cls, x, y, z, dt: float, velocity, acceleration, dynamic_pressure, elevation) -> "WaveGrid":
        """A grid given directly (what MoorDyn calls WaveKin 6): axes [m], time step [s], velocity and
        acceleration (nx, ny, nz, nt, 3), dynamic pressure (nx, ny, nz, nt) [Pa], elevation (nx, ny, nt) [m]."""
        data = np.concatenate([np.asarray(velocity, float), np.asarray(acceleration, float),
                               np.asarray(dynamic_pressure, float)[..., None]], axis=-1)
        zeta = np.asarray(elevation, float)[:, :, None, :, None]
        return cls(grid_tables(x, y, z, data, dt), grid_tables(x, y, [0.0], zeta, dt))


def _depth_table(k, z, depth):
    table = np.empty((3, z.size, k.size))
    _fill_depth_table(k, z, depth, table)
    return table


@njit(cache=True)
def _fill_depth_table(k, z, depth, table):
    for i in range(z.shape[0]):
        for j in range(k.shape[0]):
            table[0, i, j], table[1, i, j], table[2, i, j] = depth_functions(k[j], z[i], depth)


def wave_grid(bins: SpectralBins, x, y, z, gravity: float, depth: float, water_density: float) -> WaveGrid:
    """WaveKin 2/3: the kinematics of ``bins`` on the grid x, y, z [m] by inverse real FFTs (numpy)."""
    x, y, z = (np.asarray(a, dtype=float) for a in (x, y, z))
    omega, beta, n_t = bins.omega, bins.heading, bins.n_fft
    k = wave_number(omega, gravity, depth)
    c, s, p = _depth_table(k, z, depth)                            # (nz, nw) each
    along = (omega * np.cos(beta), omega * np.sin(beta))
    data = np.empty((x.size, y.size, z.size, n_t, 7))
    zeta = np.empty((x.size, y.size, 1, n_t, 1))
    for ix, xi in enumerate(x):
        shift = np.exp(-1j * k * (np.cos(beta) * xi + np.sin(beta) * y[:, None]))
        local = bins.coefficient * shift                            # (ny, nw)
        zeta[ix, :, 0, :, 0] = np.fft.irfft(local, n=n_t)
        spec = local[:, None, :]                                     # (ny, 1, nw)
        u_h = c * spec
        u_z = 1j * omega * s * spec
        velocity = (along[0] * u_h, along[1] * u_h, u_z)
        for m, comp in enumerate(velocity):
            data[ix, :, :, :, m] = np.fft.irfft(comp, n=n_t)
            data[ix, :, :, :, 3 + m] = np.fft.irfft(1j * omega * comp, n=n_t)
        data[ix, :, :, :, 6] = np.fft.irfft(water_density * gravity * p * spec, n=n_t)
    dt = bins.dt
    return WaveGrid(grid_tables(x, y, z, data, dt), grid_tables(x, y, [0.0], zeta, dt))


@njit(cache=True)
def _stretched(z, zeta, bottom, mean_depth):
    """Wheeler's z_s mapping [b, ζ] onto [−h̄, 0]."""
    return mean_depth * (z - bottom) / (zeta - bottom) - mean_depth


@njit(cache=True)
def grid_wave_at(kinematics, elevation, x, y, z, t, bottom, mean_depth, out):
    """Overwrite ``out`` (8,) with the grid's kinematics at (x, y, z, t): ζ interpolated at (x, y, t), then
    u, a, p_dyn at the stretched z, clamped at 0 (the surface values above the surface)."""
    sample(elevation, x, y, 0.0, t, out[OUT_ZETA:OUT_SIZE])
    zs = min(_stretched(z, out[OUT_ZETA], bottom, mean_depth), 0.0)
    sample(kinematics, x, y, zs, t, out[0:OUT_ZETA])


@njit(cache=True)
def component_wave_at(comp, x, y, z, t, bottom, mean_depth, out):
    """Overwrite ``out`` (8,) with the sum of the components at (x, y, z, t) (module docstring)."""
    w = comp.data
    n = w.shape[1]
    zeta = 0.0
    for j in range(n):
        theta = w[0, j] * t - w[1, j] * (x * w[4, j] + y * w[5, j])
        zeta += w[2, j] * math.cos(theta) - w[3, j] * math.sin(theta)
    out[:] = 0.0
    out[OUT_ZETA] = zeta
    zs = min(_stretched(z, zeta, bottom, mean_depth), 0.0)
    for j in range(n):
        omega, k = w[0, j], w[1, j]
        theta = omega * t - k * (x * w[4, j] + y * w[5, j])
        cos_t, sin_t = math.cos(theta), math.sin(theta)
        re = w[2, j] * cos_t - w[3, j] * sin_t
        im = w[2, j] * sin_t + w[3, j] * cos_t
        c, s, p = depth_functions(k, zs, comp.depth)
        u_h, a_h = omega * c * re, -omega * omega * c * im
        out[0] += u_h * w[4, j]
        out[1] += u_h * w[5, j]
        out[2] += -omega * s * im
        out[3] += a_h * w[4, j]
        out[4] += a_h * w[5, j]
        out[5] += -omega * omega * s * re
        out[OUT_PDYN] += comp.rho_g * p * re
