"""Time-step error control of the coupling loop: how many implicit steps a coupling step needs.

The error estimate: a shadow run at another resolution, measured on the line-end forces
--------------------------------------------------------------------------------------
A coupling step of Δt is integrated in n equal implicit steps Δt/n (equal, so that the factors of the
Newton matrix are kept from one step to the next). Now and then (from the first coupling step after
Init, then so that the shadows add :data:`OVERHEAD` of the work) a *shadow* state starts from the current one and follows the same coupled
motion for :data:`WINDOW` coupling steps in m steps each: m = n/2 (rounded down) when n ≥ 2, which costs
a quarter of the window's work, else m = 2. Generalised-α is second order, the error of the forces is
≈ C (Δt/n)², so with r = n/m

    e(n) ≈ max over the window and the line ends |f_n − f_m| / |r² − 1|   [N].

A window, not one coupling step: a host's coupled velocities jump at every coupling step (its secant
velocities), which rings the lines' lightly damped axial modes; near the coupling frequency that
response builds up over many coupling steps (on the paper's catenary, mode 9 of the line at 13.9 Hz
against a coupling at 13.3 Hz, damping ratio BA ω/(2EA) ≈ 0.017), and it is what sets the error of
the forces a host receives. The error of one coupling step from a common start (step doubling), or a
local estimate from the Newmark update (c Δt² (a_{n+1} − a_n), Zienkiewicz & Xie), misses it: the
first underestimates the error by several times there, the second stays large however small the step
(the acceleration rings up to the mesh's highest modes).

The control
-----------
The tolerance is ``pmf_time_tol`` times the force scale of the system (its largest line-end force at
Init, or the weight of one element when that is larger) [N]. At the end of a window the next coupling
steps take

    n' = ⌈n √(e(n) / (SAFETY·tol))⌉,

at least n/2 (the error follows the motion, which changes slowly over a few coupling steps) and at most
:data:`MAX_SUBSTEPS`; when n' differs from n the next window starts at once (the control has not
settled), and when the shadow is the finer run (n = 1, m = 2) and e(n) exceeds the tolerance the run
goes on from the shadow. The coupling steps of a window before its end cannot be taken again: the
control follows the error, it does not bound it step by step.

With fixed steps (``pmf_time_tol 0``, or an internal step from ``pmf_dt`` or ``SetDt``) the shadow runs
all the same, every :data:`FIXED_PROBE_EVERY` coupling steps, only to report the error of the fixed
step.
"""
from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError

__all__ = ["StepControl", "force_difference"]

#: the fraction of the tolerance the next coupling steps aim at
SAFETY = 0.7
#: coupling steps a shadow run lasts
WINDOW = 10
#: the share of the work the shadow runs may add, under error control: a window of m steps per coupling
#: step beside a run of n starts WINDOW·m/(n·OVERHEAD) coupling steps after the one before
OVERHEAD = 0.1
#: the same with fixed steps (the shadow then only reports the error)
FIXED_PROBE_EVERY = 500
#: the largest number of steps of one coupling step
MAX_SUBSTEPS = 256


def force_difference(f, g) -> float:
    """max over line ends of |f − g| for line-end forces of shape (k, 3) or (3k,) [N]."""
    d = (np.asarray(f) - np.asarray(g)).reshape(-1, 3)
    return float(np.sqrt(np.max(np.einsum("ij,ij->i", d, d)))) if d.size else 0.0


class StepControl:
    """The number of steps of each coupling step, from a shadow run at twice the resolution.

    Parameters
    ----------
    tolerance : float
        ``pmf_time_tol``: the error allowed in the line-end forces as a fraction of the force scale [-]
        (0: fixed steps, whose error the shadow only reports).
    """

    def __init__(self, tolerance: float):
        tolerance = float(tolerance)
        if not (math.isfinite(tolerance) and tolerance >= 0):
            raise ParameterError("pmf_time_tol", tolerance, "a non-negative, finite fraction")
        self.relative_tolerance = tolerance
        self.set_scale(1.0)

    @property
    def enabled(self) -> bool:
        return self.relative_tolerance > 0

    def set_scale(self, force_scale: float) -> None:
        """Start over (at Init): the tolerance is ``pmf_time_tol`` × ``force_scale`` [N]."""
        self.force_scale = float(force_scale)
        #: the force tolerance [N] (inf with fixed steps)
        self.tolerance = self.relative_tolerance * self.force_scale if self.enabled else math.inf
        #: steps of the next coupling step (under error control)
        self.substeps = 1
        #: estimated force error of the run as it goes [N] (None before the first window ends), and the
        #: largest estimate since Init [N]
        self.last_error = None
        self.max_error = 0.0
        self.windows = 0
        #: the shadow run: its state and steps per coupling step (None between windows)
        self.shadow = None
        self.shadow_substeps = 0
        self._steps = 0
        self._next_window = 0
        self._window_difference = 0.0

    def shadow_due(self, fixed: bool) -> bool:
        """Whether a shadow run starts at this coupling step."""
        return self.shadow is None and self._steps >= self._next_window

    @staticmethod
    def shadow_steps(n: int) -> int:
        """The steps per coupling step of a shadow of a run of n: n/2 (rounded down), or 2 for n = 1."""
        return n // 2 if n >= 2 else 2

    def start_shadow(self, state, n: int) -> None:
        """A shadow run from ``state`` beside a run of n steps per coupling step."""
        self.shadow = state
        self.shadow_substeps = self.shadow_steps(n)
        self._window_length = 0
        self._window_difference = 0.0

    def compare(self, shadow_state, difference: float) -> bool:
        """Record a coupling step of the shadow (its state, and |f_n − f_m| [N]); True when its window
        has ended (then :meth:`end_window`)."""
        self.shadow = shadow_state
        self._window_length += 1
        self._window_difference = max(self._window_difference, difference)
        return self._window_length >= WINDOW

    def end_window(self, n: int, fixed: bool) -> bool:
        """Estimate e(n) and choose the next steps; True when the run is to go on from the shadow."""
        m = self.shadow_substeps
        error = self._window_difference / abs((n / m) ** 2 - 1.0)
        self.windows += 1
        self.shadow = None
        every = FIXED_PROBE_EVERY if fixed else math.ceil(WINDOW * m / (n * OVERHEAD))
        self._next_window = self._steps + every - WINDOW
        if fixed:
            self._record(error)
            return False
        adopt = m > n and error > self.tolerance
        wanted = math.ceil(n * math.sqrt(error / (SAFETY * self.tolerance))) if error > 0 else 1
        self.substeps = min(MAX_SUBSTEPS, max(wanted, max(1, n // 2)))
        if self.substeps != n:
            self._next_window = self._steps
        # the error of what the run goes on with: the shadow's, or that of n' steps
        self._record(error * (n / (m if adopt else self.substeps)) ** 2)
        return adopt

    def _record(self, error: float) -> None:
        self.last_error = error
        self.max_error = max(self.max_error, error)

    def count(self) -> None:
        """One coupling step done."""
        self._steps += 1

    def report(self) -> dict:
        """What the control did since Init: the tolerance [N] (None with fixed steps), the last and the
        largest estimated errors [N] and the largest in % of the force scale, the steps of the next
        coupling step and the number of shadow windows."""
        return {"tolerance_N": self.tolerance if self.enabled else None,
                "last_error_N": self.last_error, "max_error_N": self.max_error,
                "max_error_pct_of_force": 100.0 * self.max_error / self.force_scale,
                "substeps": self.substeps if self.enabled else None, "windows": self.windows}
