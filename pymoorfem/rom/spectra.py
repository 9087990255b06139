"""Single-sided amplitude spectra of steady periodic signals (paper §4.3: E1 at 2f_p, Table 2).

Convention: a signal ``x_k = A cos(2π f t_k + θ)`` sampled over a window that holds an integer
number of its periods has amplitude ``A`` at bin ``f``.  The window is rectangular, which is
exact (no leakage) for every harmonic of f_p when the window spans an integer number of
excitation cycles with an integer number of samples per cycle; the DC bin carries the mean.
"""
from __future__ import annotations

import numpy as np

from ..errors import ParameterError

__all__ = ["amplitude_spectrum", "amplitude_at"]


def amplitude_spectrum(signal, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies [Hz] and single-sided amplitudes (units of ``signal``), rectangular window.

    Parameters
    ----------
    signal : array_like (n,)
        Uniformly sampled signal; the window is the whole array (n samples, duration n·dt).
    dt : float
        Sampling interval [s].
    """
    x = np.asarray(signal, dtype=float)
    if x.ndim != 1 or x.size < 2:
        raise ParameterError("signal", x.shape, "a 1-D array of at least 2 samples")
    if not dt > 0.0:
        raise ParameterError("dt", dt, "a sampling interval > 0 [s]")
    n = x.size
    amp = np.abs(np.fft.rfft(x)) / n
    amp[1:] *= 2.0
    if n % 2 == 0:
        amp[-1] *= 0.5  # the Nyquist bin has no mirror image
    return np.fft.rfftfreq(n, dt), amp


def amplitude_at(signal, dt: float, frequency: float) -> float:
    """Amplitude of ``signal`` at the bin nearest ``frequency`` [Hz] (see :func:`amplitude_spectrum`).

    Raises :class:`ParameterError` when ``frequency`` is further than 1e-6 bin from a bin, i.e.
    when the window does not hold an integer number of its periods.
    """
    freq, amp = amplitude_spectrum(signal, dt)
    df = freq[1] - freq[0]
    k = int(round(frequency / df))
    if abs(frequency / df - k) > 1e-6 or k >= freq.size:
        raise ParameterError("frequency", frequency,
                             f"a multiple of the bin width {df:.6g} Hz below Nyquist")
    return float(amp[k])
