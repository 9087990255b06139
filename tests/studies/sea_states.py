"""Platform motion files of irregular sea states for the campaign tests (test data, made here).

A JONSWAP wave spectrum S(f) (peak period Tp, peak enhancement γ = 3.3) normalised to 4·√m₀ = Hs is split
into components of equal width Δf; each gets the amplitude √(2 S(f_i) Δf) and a random phase from a seeded
generator. Surge and heave are the wave elevation's components scaled by constant response factors
(independent phases) and ramped in over the first ``ramp`` seconds (r = (1 − cos(π t / ramp)) / 2), on top
of a mean surge offset (the drift of a damaged system).
"""
import numpy as np

SURGE_PER_WAVE = 0.6   # [m/m]
HEAVE_PER_WAVE = 0.3   # [m/m]


def jonswap(f, hs, tp, gamma=3.3):
    """JONSWAP spectral density [m²/Hz] at frequencies f [Hz], scaled to significant height hs [m]."""
    fp = 1.0 / tp
    sigma = np.where(f <= fp, 0.07, 0.09)
    shape = f ** -5.0 * np.exp(-1.25 * (fp / f) ** 4) * gamma ** np.exp(-((f - fp) ** 2) / (2 * sigma ** 2 * fp ** 2))
    df = f[1] - f[0]
    return shape * (hs / 4.0) ** 2 / (np.sum(shape) * df)


def irregular_motion(hs, tp, seed, duration, dt=0.05, mean_surge=0.0, ramp=10.0, n_components=120):
    """(time, 6 columns: surge sway heave roll pitch yaw) of one sea state [s, m, deg]."""
    rng = np.random.default_rng(seed)
    f = np.linspace(0.5 / tp, 3.0 / tp, n_components)
    amplitude = np.sqrt(2.0 * jonswap(f, hs, tp) * (f[1] - f[0]))
    t = np.arange(int(round(duration / dt)) + 1) * dt
    values = np.zeros((t.size, 6))
    for column, factor in ((0, SURGE_PER_WAVE), (2, HEAVE_PER_WAVE)):
        phase = rng.uniform(0.0, 2.0 * np.pi, f.size)
        values[:, column] = factor * (amplitude[None, :] * np.cos(2 * np.pi * f[None, :] * t[:, None]
                                                                  + phase[None, :])).sum(axis=1)
    values *= np.where(t < ramp, 0.5 * (1.0 - np.cos(np.pi * t / ramp)), 1.0)[:, None]
    values[:, 0] += mean_surge
    return t, values


def write_motion_file(path, t, values):
    """Write a MoorDyn-F driver motion file (``#`` header; time surge sway heave roll pitch yaw)."""
    with open(path, "w") as f:
        f.write("# time surge sway heave roll pitch yaw\n# (s) (m) (m) (m) (deg) (deg) (deg)\n")
        for ti, row in zip(t, values):
            f.write(" ".join([f"{ti:.4f}"] + [f"{v:.6f}" for v in row]) + "\n")
    return path
