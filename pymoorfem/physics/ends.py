"""Boundary conditions at the ends of a line (paper Eqs. 29–30): prescribed motion or applied force.

A prescribed end moves the end node with a given position, velocity and acceleration (Dirichlet);
a force end leaves the end node free and applies a force H(t) to it (Neumann).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..errors import ParameterError

__all__ = ["FixedEnd", "PrescribedEnd", "ForceEnd", "HarmonicMotion"]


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


@dataclass(frozen=True)
class HarmonicMotion:
    """x(t) = x₀ + r(t)·A·sin(2π f t) with the amplitude ramped linearly over ``ramp_cycles`` periods.

    Parameters
    ----------
    origin : (3,) [m]       mean position x₀
    amplitude : (3,) [m]    amplitude vector A
    frequency : float [Hz]  f
    ramp_cycles : float     number of periods of the linear ramp r(t) = min(t f / n, 1) (0: none)
    """

    origin: tuple
    amplitude: tuple
    frequency: float
    ramp_cycles: float = 0.0

    def __post_init__(self):
        if not (self.frequency > 0):
            raise ParameterError("frequency", self.frequency, "a positive frequency [Hz]")
        if self.ramp_cycles < 0:
            raise ParameterError("ramp_cycles", self.ramp_cycles, "a non-negative number of cycles")

    def __call__(self, t: float):
        x0 = np.asarray(self.origin, dtype=float)
        A = np.asarray(self.amplitude, dtype=float)
        w = 2.0 * np.pi * self.frequency
        if self.ramp_cycles > 0 and t < self.ramp_cycles / self.frequency:
            r, dr = t * self.frequency / self.ramp_cycles, self.frequency / self.ramp_cycles
        else:
            r, dr = 1.0, 0.0
        s, c = np.sin(w * t), np.cos(w * t)
        pos = x0 + A * r * s
        vel = A * (dr * s + r * w * c)
        acc = A * (2.0 * dr * w * c - r * w * w * s)
        return pos, vel, acc


@dataclass(frozen=True)
class ForceEnd:
    """A free end node loaded by ``force(t) -> (3,)`` [N] (a constant array is accepted too)."""

    force: Callable[[float], np.ndarray] | np.ndarray

    def at(self, t: float) -> np.ndarray:
        f = self.force(t) if callable(self.force) else self.force
        return np.asarray(f, dtype=float).reshape(3)
