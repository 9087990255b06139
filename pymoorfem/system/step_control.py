"""Time-step error control of the coupling loop: how many implicit steps a coupling step needs.

The error estimate: a shadow run at twice the resolution, measured on the line-end forces
-----------------------------------------------------------------------------------------
A coupling step of Δt is integrated in n equal implicit steps Δt/n (equal, so that the factors of the
Newton matrix are kept from one step to the next). Now and then (from the first coupling step after
Init, then as often as :data:`OVERHEAD` of the work allows) a *shadow* state starts from the current one
and follows the same coupled motion for :data:`WINDOW` coupling steps in 2n steps each. Generalised-α is
second order, the error of the forces ≈ C (Δt/n)², so

    e(n) ≈ (4/3) max over the window and the line ends |f_n − f_2n|   [N].

A window, not one coupling step: a host's coupled velocities jump at every coupling step (its secant
velocities), which rings the lines' lightly damped axial modes; near the coupling frequency that
response builds up over several coupling steps (on the paper's catenary, mode 9 of the line at 13.9 Hz
against a coupling at 13.3 Hz, damping ratio BA ω/(2EA) ≈ 0.017), and it is what sets the error of the
forces a host receives. The error of one coupling step from a common start (step doubling), or a local
estimate from the Newmark update (c Δt² (a_{n+1} − a_n), Zienkiewicz & Xie), misses it: the first
underestimates the error by several times there, the second stays large however small the step (the
acceleration rings up to the mesh's highest modes). The shadow is the finer run, not the coarser: on
that case the forces at 2 to 8 steps per coupling step agree with each other to 0.1 % of their range
(the scheme's numerical damping removes the ringing alike) and are 0.5 % off the converged forces, which
a coarser shadow cannot see.

The tolerance
-------------
``pmf_time_tol`` is a fraction of the range of the line-end forces: the tolerance is pmf_time_tol ×
max(R, R_min) [N], R the largest range (max − min over the run so far) of the magnitude of a line-end
force, R_min = :data:`RANGE_FLOOR` × the largest line-end force at Init (before the motion has built a
range). Default 0 (fixed steps, the error only reported): the control was measured too dear to be
on by default. At 1e-3 it bounds the time-step error only, not the mesh's: on the paper's catenary
driven as in the issue (:mod:`pymoorfem.studies.work_precision`), 40 P2 elements under the default take
82 steps per coupling step on average and are 0.37 % of the range off the converged solution (80 P3 at
Δt/128) and 0.45 % off MoorDyn's converged one, the rest being the mesh's error; the velocity jumps of
the host's coupling ring the line's axial modes, and resolving that ringing in time is what costs the
steps (80 P3 at Δt/64 and Δt/128 still differ by 0.14 %). On OC4 at 0.0125 s it takes 2.4 times the
work of one step per coupling step for 0.42 % instead of 0.61 % (the mesh's error dominates), and on a
line with bending stiffness it made a run 2.4 times slower than MoorDyn's instead of 10 times faster.

The control
-----------
At the end of a window the next coupling steps take n' = ⌈n √(e(n) / (SAFETY·tol))⌉ steps, at least n/2
(the error follows the motion, which changes slowly) and at most :data:`MAX_SUBSTEPS`; when e(n)
exceeds the tolerance the run goes on from the shadow (with e(2n) ≈ e(n)/4), and when n' differs from n
the next window starts at once (the control has not settled). Coupling steps before the end of a window
are not taken again: the control follows the error, it does not bound it step by step.

With fixed steps (``pmf_time_tol 0``, or an internal step from ``pmf_dt`` or ``SetDt``) the shadow runs
all the same, as often as :data:`FIXED_OVERHEAD` of the work allows, only to report the error of the
fixed step (:attr:`StepControl.report_fixed` False: never). The windows are not equally spaced (with fixed
steps or under control alike): the k-th
spacing is (½ + frac(k φ)) times the mean, φ the golden ratio's fractional part, so that the windows
fall at phases spread evenly over any periodic motion of the host (equal spacings alias with it: OC4
surging at 10 s, coupled every 0.0125 s, with a window every 2000 coupling steps = 2.5 periods, saw the
error at two phases only and reported 126 N where windows 500 steps apart report 1946 N).

The shadow never changes the run
--------------------------------
The shadow steps with a twin of the system's implicit problem (:meth:`pymoorfem.system.problem.Problem.twin`):
its own workspace, kept Newton factors and predictor. The run's own steps are bit for bit those of a
run without any estimate, and each of the two keeps its factors from one coupling step to the next
(when they shared a workspace, each coupling step of a window factorised twice more, and the run's
forces moved by the round-off of the refreshed factors).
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
#: the share of the work the shadow runs may add under error control (a window of 2n steps per
#: coupling step starts 2·WINDOW/OVERHEAD coupling steps after the one before)
OVERHEAD = 0.1
#: the share of the work the shadow runs add with fixed steps, where they only report the error (a
#: window starts 2·WINDOW/FIXED_OVERHEAD = 1000 coupling steps after the one before on average, see
#: :meth:`StepControl._window_every`)
FIXED_OVERHEAD = 0.02
#: the golden ratio's fractional part: the spacing of the fixed-step windows
_GOLDEN = 0.5 * (math.sqrt(5.0) - 1.0)
#: the largest number of steps of one coupling step
MAX_SUBSTEPS = 256
#: the smallest force range the tolerance refers to, as a fraction of the largest line-end force at Init
RANGE_FLOOR = 0.02
#: the scalars of :meth:`StepControl.snapshot` before the two arrays of end-force bounds
SNAPSHOT_SCALARS = 12


def force_difference(f, g) -> float:
    """max over line ends of |f − g| for line-end forces of shape (k, 3) or (3k,) [N]."""
    d = (np.asarray(f) - np.asarray(g)).reshape(-1, 3)
    return float(np.sqrt(np.max(np.einsum("ij,ij->i", d, d)))) if d.size else 0.0


class StepControl:
    """The number of steps of each coupling step, from a shadow run at twice the resolution.

    Parameters
    ----------
    tolerance : float
        ``pmf_time_tol``: the error allowed in the line-end forces as a fraction of their range [-]
        (0: fixed steps, whose error the shadow only reports).
    """

    def __init__(self, tolerance: float):
        tolerance = float(tolerance)
        if not (math.isfinite(tolerance) and tolerance >= 0):
            raise ParameterError("pmf_time_tol", tolerance, "a non-negative, finite fraction")
        self.relative_tolerance = tolerance
        #: whether the shadow runs with fixed steps, to report their error
        self.report_fixed = True
        self.start(np.zeros((0, 3)))

    @property
    def enabled(self) -> bool:
        return self.relative_tolerance > 0

    def start(self, end_forces) -> None:
        """Start over (at Init) from the line-end forces ``end_forces`` (k, 3) [N]."""
        magnitudes = np.linalg.norm(np.asarray(end_forces, dtype=float).reshape(-1, 3), axis=1)
        self.force_scale = max(float(magnitudes.max()) if magnitudes.size else 0.0, 1.0)
        self._low = magnitudes.copy()
        self._high = magnitudes.copy()
        self._range = 0.0   # :attr:`force_range`, None until asked for after a change
        #: steps of the next coupling step (under error control)
        self.substeps = 1
        #: estimated force error of the run as it goes [N] (None before the first window ends), the
        #: largest estimate since Init [N] and the tolerance it was held to then [N]
        self.last_error = None
        self.max_error = 0.0
        self.windows = 0
        #: the shadow run: its state and steps per coupling step (None between windows)
        self.shadow = None
        self.shadow_substeps = 0
        self._steps = 0
        self._next_window = 0
        self._window_length = 0
        self._window_difference = 0.0

    @property
    def tolerance(self) -> float:
        """The force tolerance [N] now: pmf_time_tol × max(range so far, RANGE_FLOOR × force scale)
        (inf with fixed steps)."""
        if not self.enabled:
            return math.inf
        return self.relative_tolerance * max(self.force_range, RANGE_FLOOR * self.force_scale)

    def observe(self, end_forces) -> None:
        """The line-end forces (k, 3) [N] after a coupling step: they widen the range."""
        f = np.asarray(end_forces).reshape(-1, 3)
        self.observe_magnitudes(np.sqrt(np.einsum("ek,ek->e", f, f)))

    def observe_magnitudes(self, magnitudes) -> None:
        """The magnitudes of the line-end forces (k,) [N] after a coupling step: they widen the range."""
        if self._low.size == 0:
            return
        np.minimum(self._low, magnitudes, out=self._low)
        np.maximum(self._high, magnitudes, out=self._high)
        self._range = None

    def bounds_to_widen(self) -> tuple[np.ndarray, np.ndarray]:
        """The arrays (min, max) of the line-end forces' magnitudes so far [N], for a caller that widens
        them in place by the magnitudes after a coupling step (as :meth:`observe_magnitudes` does)."""
        if self._low.size:
            self._range = None
        return self._low, self._high

    @property
    def force_range(self) -> float:
        """The largest range of a line-end force's magnitude so far [N] (max − min since Init)."""
        if self._range is None:
            self._range = float(np.max(self._high - self._low)) if self._low.size else 0.0
        return self._range

    def shadow_due(self, fixed: bool) -> bool:
        """Whether a shadow run starts at this coupling step (of ``fixed`` steps or under control)."""
        return self.shadow is None and self._steps >= self._next_window and (self.report_fixed or not fixed)

    def start_shadow(self, state, n: int) -> None:
        """A shadow run from ``state`` at 2n steps per coupling step."""
        self.shadow = state
        self.shadow_substeps = 2 * n
        self._window_length = 0
        self._window_difference = 0.0

    def compare(self, shadow_state, difference: float) -> bool:
        """Record a coupling step of the shadow (its state, and |f_n − f_2n| [N]); True when its window
        has ended (then :meth:`end_window`)."""
        self.shadow = shadow_state
        self._window_length += 1
        self._window_difference = max(self._window_difference, difference)
        return self._window_length >= WINDOW

    def end_window(self, n: int, fixed: bool) -> bool:
        """Estimate e(n) and choose the next steps; True when the run is to go on from the shadow."""
        error = 4.0 / 3.0 * self._window_difference
        self.windows += 1
        self.shadow = None
        every = self._window_every(fixed)
        self._next_window = self._steps + every - WINDOW
        if fixed:
            self._record(error)
            return False
        tol = self.tolerance
        adopt = error > tol
        wanted = math.ceil(n * math.sqrt(error / (SAFETY * tol))) if error > 0 else 1
        self.substeps = min(MAX_SUBSTEPS, max(wanted, 2 * n if adopt else max(1, n // 2)))
        if self.substeps != n:
            self._next_window = self._steps
        # the error of what the run goes on with: the shadow's (2n), or that of n' steps
        self._record(error * (n / (2 * n if adopt else self.substeps)) ** 2)
        return adopt

    def abandon(self, fixed: bool) -> None:
        """Drop the shadow run under way (its Newton failed) without an estimate; the next one starts
        when a window would have."""
        self.shadow = None
        every = self._window_every(fixed)
        self._next_window = self._steps + every - WINDOW

    def _window_every(self, fixed: bool) -> int:
        """Coupling steps from the start of one window to the next: after the k-th window (½ + frac(k φ))
        × the mean (2·WINDOW/FIXED_OVERHEAD with fixed steps, 2·WINDOW/OVERHEAD under control), never
        less than two windows."""
        spread = 0.5 + math.fmod(self.windows * _GOLDEN, 1.0)
        return max(2 * WINDOW, round(spread * 2 * WINDOW / (FIXED_OVERHEAD if fixed else OVERHEAD)))

    def _record(self, error: float) -> None:
        self.last_error = error
        self.max_error = max(self.max_error, error)

    def count(self) -> None:
        """One coupling step done."""
        self._steps += 1

    def snapshot(self) -> np.ndarray:
        """The control's state as floats, :data:`SNAPSHOT_SCALARS` + 2k for k line ends (Serialize; the
        shadow state, when one runs, is saved beside it by the caller)."""
        last = -1.0 if self.last_error is None else self.last_error   # no estimate yet: −1
        scalars = [self.substeps, self._steps, self._next_window, self.force_scale, self.force_range, last,
                   self.max_error, self.windows, self.shadow_substeps, self._window_length,
                   self._window_difference, float(self.shadow is not None)]
        return np.concatenate([np.array(scalars, dtype=float), self._low, self._high])

    @staticmethod
    def snapshot_size(line_ends: int) -> int:
        """The length of :meth:`snapshot` for ``line_ends`` line ends."""
        return SNAPSHOT_SCALARS + 2 * line_ends

    @staticmethod
    def snapshot_has_shadow(values) -> bool:
        """Whether a :meth:`snapshot` was taken while a shadow ran."""
        return bool(values[SNAPSHOT_SCALARS - 1])

    def restore(self, values, shadow) -> None:
        """Back to a :meth:`snapshot` (``values``), with the shadow state ``shadow`` (None between windows)."""
        values = np.asarray(values, dtype=float)
        k = (values.size - SNAPSHOT_SCALARS) // 2
        (substeps, steps, next_window, self.force_scale, self._range, last, self.max_error, windows,
         shadow_substeps, window_length, self._window_difference, _) = values[:SNAPSHOT_SCALARS].tolist()
        self.substeps, self._steps, self._next_window = int(substeps), int(steps), int(next_window)
        self.windows, self.shadow_substeps, self._window_length = int(windows), int(shadow_substeps), int(window_length)
        self.last_error = None if last < 0 else last
        self._low = values[SNAPSHOT_SCALARS:SNAPSHOT_SCALARS + k].copy()
        self._high = values[SNAPSHOT_SCALARS + k:].copy()
        self.shadow = shadow

    def report(self) -> dict:
        """What the control did since Init: the tolerance now [N] (None with fixed steps), the last and the
        largest estimated errors [N], the largest in % of the range of the line-end forces so far, the steps
        of the next coupling step and the number of shadow windows."""
        width = max(self.force_range, RANGE_FLOOR * self.force_scale)
        return {"tolerance_N": self.tolerance if self.enabled else None,
                "last_error_N": self.last_error, "max_error_N": self.max_error,
                "max_error_pct_of_end_force_range": 100.0 * self.max_error / width,
                "substeps": self.substeps if self.enabled else None, "windows": self.windows}
