"""Boundary conditions at the ends of a line (paper Eqs. 29–30): prescribed motion or applied force.

A prescribed end moves the end node with a given position, velocity and acceleration (Dirichlet);
a force end leaves the end node free and applies a force H(t) to it (Neumann).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import IntEnum
from typing import Callable

import numpy as np

from ..errors import ParameterError

__all__ = ["FixedEnd", "PrescribedEnd", "ForceEnd", "HarmonicMotion", "Ramp", "harmonic_kinematics"]


@dataclass(frozen=True)
class PrescribedEnd:
    """An end that follows ``motion(t) -> (position [m], velocity [m/s], acceleration [m/s²])``."""

    motion: Callable[[float], tuple]

    def kinematics(self, t: float):
        p, v, a = self.motion(t)
        return np.asarray(p, dtype=float), np.asarray(v, dtype=float), np.asarray(a, dtype=float)


def FixedEnd(position) -> PrescribedEnd:
    """An end held at ``position`` [m]."""
    p = np.asarray(position, dtype=float).reshape(3)
    zero = np.zeros(3)
    return PrescribedEnd(lambda t: (p, zero, zero))


class Ramp(IntEnum):
    """Shape of the amplitude ramp r(t) of a :class:`HarmonicMotion` over its ramp time T_r.

    ``LINEAR``: r = t/T_r (the paper's studies, §4.3–4.4); ṙ jumps at 0 and T_r.
    ``COSINE``: r = (1 − cos(π t/T_r))/2 (``pymoorfem run --harmonic``); ṙ is continuous, r̈ jumps.
    """

    LINEAR = 0
    COSINE = 1


def harmonic_kinematics(t, omega, ramp_time, ramp, left=False):
    """s(t) = r(t)·sin(ωt) and its first two time derivatives, for a unit amplitude.

    Plain Python on floats (a call costs a microsecond, and nothing is compiled on the path of a coupled
    run); :mod:`pymoorfem.rom.integrators` compiles this same function with numba for its compiled loops,
    so it keeps to what numba compiles.

    The motion starts at t = 0: s = 0 before. The amplitude ramp r(t) of shape ``ramp`` (a
    :class:`Ramp`) rises from 0 to 1 over ``ramp_time`` = T_r [s] (T_r ≤ 0: no ramp, r = 1); after
    it, s = sin ωt. Where a derivative jumps (t = 0, t = T_r) the right-hand limit is returned, or
    the left-hand one if ``left``.

    Parameters
    ----------
    t : float [s]
    omega : float [rad/s]
    ramp_time : float [s]
    ramp : Ramp or int
    left : bool

    Returns
    -------
    (s [-], ṡ [1/s], s̈ [1/s²]), with ṡ = ṙ s₀ + r ω c₀ and s̈ = r̈ s₀ + 2 ṙ ω c₀ − r ω² s₀ for
    s₀ = sin ωt, c₀ = cos ωt.
    """
    if t < 0.0 or (left and t <= 0.0):
        return 0.0, 0.0, 0.0
    s = math.sin(omega * t)
    c = math.cos(omega * t)
    if ramp_time > 0.0 and (t < ramp_time or (left and t <= ramp_time)):
        if ramp == Ramp.COSINE:
            k = math.pi / ramp_time
            r = 0.5 * (1.0 - math.cos(k * t))
            dr = 0.5 * k * math.sin(k * t)
            ddr = 0.5 * k * k * math.cos(k * t)
        else:
            r = t / ramp_time
            dr = 1.0 / ramp_time
            ddr = 0.0
        return (r * s, dr * s + r * omega * c, ddr * s + 2.0 * dr * omega * c - r * omega * omega * s)
    return s, omega * c, -omega * omega * s


@dataclass(frozen=True)
class HarmonicMotion:
    """x(t) = x₀ + A·r(t)·sin(2π f t), the amplitude ramped in over ``ramp_cycles`` periods.

    Evaluated by :func:`harmonic_kinematics` (zero before t = 0). Callable as a
    :class:`PrescribedEnd` motion: ``motion(t) -> (position, velocity, acceleration)``.

    Parameters
    ----------
    origin : (3,) or float [m]      mean position x₀ (a float for one coupled DOF)
    amplitude : (3,) or float [m]   amplitude A (vector or scalar, as ``origin``)
    frequency : float [Hz]          f
    ramp_cycles : float             periods of the ramp, T_r = ramp_cycles / f (0: none)
    ramp : Ramp                     shape of the ramp (default linear, as in the paper)
    """

    origin: tuple | float
    amplitude: tuple | float
    frequency: float
    ramp_cycles: float = 0.0
    ramp: Ramp = Ramp.LINEAR

    _origin: np.ndarray = field(init=False, repr=False, compare=False)
    _amplitude: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        if not (self.frequency > 0):
            raise ParameterError("frequency", self.frequency, "a positive frequency [Hz]")
        if not (self.ramp_cycles >= 0):
            raise ParameterError("ramp_cycles", self.ramp_cycles, "a non-negative number of cycles")
        if not isinstance(self.ramp, Ramp):
            raise ParameterError("ramp", self.ramp, "a Ramp (Ramp.LINEAR or Ramp.COSINE)")
        # the arrays of x₀ and A, read-only, made once (the motion is evaluated every time step)
        for name, value in (("_origin", self.origin), ("_amplitude", self.amplitude)):
            array = np.array(value, dtype=float)
            array.setflags(write=False)
            object.__setattr__(self, name, array)

    @property
    def omega(self) -> float:
        """ω = 2π f [rad/s]."""
        return 2.0 * np.pi * self.frequency

    @property
    def ramp_time(self) -> float:
        """T_r = ramp_cycles / f [s]."""
        return self.ramp_cycles / self.frequency

    def at(self, t: float, left: bool = False):
        """(position [m], velocity [m/s], acceleration [m/s²]) at t [s]; ``left``: the left-hand
        limits where the motion's derivatives jump (its start at t = 0, the end of a linear ramp)."""
        s, ds, dds = harmonic_kinematics(float(t), self.omega, self.ramp_time, int(self.ramp), bool(left))
        A = self._amplitude
        return self._origin + A * s, A * ds, A * dds

    def __call__(self, t: float):
        return self.at(t)


@dataclass(frozen=True)
class ForceEnd:
    """A free end node loaded by ``force(t) -> (3,)`` [N] (a constant array is accepted too)."""

    force: Callable[[float], np.ndarray] | np.ndarray

    def at(self, t: float) -> np.ndarray:
        f = self.force(t) if callable(self.force) else self.force
        return np.asarray(f, dtype=float).reshape(3)
