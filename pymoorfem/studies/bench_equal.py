"""Equal accuracy on OC4 for ``pymoorfem bench oc4`` and ``pymoorfem bench capi`` (issue 16, item 6).

Both benches time pymoorfem at its default mapping of the OC4 file against MoorDyn at the file's own
settings (20 segments a line, dtM = 1e-3 s); the two are not equally accurate. This module measures
how far each is from a converged run of the same model, and picks the cheapest of pymoorfem's settings
(:data:`CANDIDATES`, each a few ``pmf_`` option rows added to the file, so that the same setting reaches
a C host through the input file) whose error is at most MoorDyn's at the file's settings. The bench
then times that setting beside the default and MoorDyn in the same run, and reports both ratios.

The accuracy runs use the bench's own motion of the three fairleads (amplitude, period, ramp shape and
length, the exact velocities ẋ(t_k) the bench's host passes) at the bench's coupling step, over
:data:`T_END` s, the error measured over the last :data:`WINDOW` s (the bench's long timed run is too
long to be run at a converged resolution). The model is :mod:`.work_precision`'s OC4 case: the file
with its BA fixed at the value the file's ζ = 1 gives at its 20 segments (so that the references, on
finer meshes, model the same line), equal to the file itself at its 20 segments: MoorDyn at the file's
settings and every candidate (all on the file's 20 segments) run the same model as the timed runs of
the unchanged file. The references are work-precision's (pymoorfem 80 P3 at Δt/16, MoorDyn 160
segments at 5e-5 s); each code is measured against its own. Error: the largest |‖f_i‖ − ‖f_i,ref‖|
over the window's coupling steps and the fairleads, in % of the reference's range of ‖f_i‖.

The choice is made on the CPU seconds of the accuracy runs (a shared machine disturbs them less than
the wall clock); the timed run of the bench then measures the chosen setting.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from .. import moordyn as pm
from ..physics.ends import Ramp
from . import work_precision as wp

__all__ = ["Candidate", "CANDIDATES", "DEFAULT", "T_END", "WINDOW", "window", "accuracy_case", "equal_accuracy",
           "cheapest_timed"]

#: simulated time of the accuracy runs [s], and the window of the error at its end [s]
T_END = 40.0
WINDOW = 20.0


@dataclass(frozen=True)
class Candidate:
    """One of pymoorfem's settings of the OC4 file: a label and the ``pmf_`` option rows added to it."""

    label: str
    options: str = ""

    def setting(self) -> wp.Setting:
        """The :class:`~.work_precision.Setting` of this candidate on the file's 20 segments."""
        return wp.Setting(self.label, 20, self.options)


#: the default mapping of the file (what the benches time as "pymoorfem"): P2, one implicit step per
#: coupling step
DEFAULT = Candidate("default: 20 P2, 1 step/coupling step")
#: pymoorfem's candidate settings, the default first (options other than the order keep their defaults)
CANDIDATES = (
    DEFAULT,
    Candidate("20 P2, 1 step/coupling step, Newton tolerance 1e-6", "1e-6 pmf_newton_tol\n"),
    Candidate("20 P2, 1 step/coupling step, Newton tolerance 1e-5", "1e-5 pmf_newton_tol\n"),
    Candidate("20 P1, 1 step/coupling step", "1 pmf_order\n"),
    Candidate("40 P1, 1 step/coupling step", "1 pmf_order\n2 pmf_elements_per_segment\n"),
    Candidate("20 P3, 1 step/coupling step", "3 pmf_order\n"),
)
#: MoorDyn at the file's own settings
MOORDYN_FILE = wp.Setting("file's settings: 20 segments, dtM 0.001 s", 20, "0.001 dtM\n")


def window(t_end: float) -> tuple[float, float]:
    """(simulated time, error window) [s] of the accuracy runs of a bench that runs ``t_end`` s: at most
    :data:`T_END` and :data:`WINDOW`, at most ``t_end`` and half of it (a short bench, a short check)."""
    run = min(T_END, t_end)
    return run, min(WINDOW, 0.5 * run)


def accuracy_case(amplitude: float, period: float, ramp_cycles: float, ramp: Ramp, dt: float,
                  t_end: float = T_END, window: float = WINDOW) -> wp.Case:
    """Work-precision's OC4 case with a bench's motion (surge ``amplitude`` [m] of period ``period``
    [s], ramped over ``ramp_cycles`` periods with shape ``ramp``, exact velocities) and coupling step
    ``dt`` [s], over ``t_end`` s with the error over its last ``window`` s."""
    base = wp.CASES["oc4"]()
    describe = (f"OC4 semi, 3 lines, the file's model (BA fixed at its zeta 1 at 20 segments), fairleads surging "
                f"{amplitude} m at {period} s ramped over {ramp_cycles} cycles ({ramp.name.lower()}), exact "
                f"velocities, {t_end} s, coupling step {dt} s; error of |f| over the last {window} s in % of "
                f"its range")
    return dataclasses.replace(base, describe=describe, amplitude=amplitude, period=period, ramp_cycles=ramp_cycles,
                               ramp=ramp, exact_velocities=True, dt=dt, t_end=t_end, steady_from=t_end - window)


def equal_accuracy(case: wp.Case, candidates=CANDIDATES, progress=None) -> dict:
    """MoorDyn at the file's settings and pymoorfem's ``candidates`` against each code's reference.

    Returns ``{"case", "window_s": [from, to], "moordyn_file": {"setting", "error_pct", "wall_s",
    "cpu_s"}, "pymoorfem_default": the same for ``candidates[0]``, "candidates": [{"setting",
    "options", "error_pct", "wall_s", "cpu_s"}, ...], "equal_accuracy": the cheapest candidate (CPU
    seconds) whose error is at most MoorDyn's, or None, "references": {"pymoorfem", "moordyn"}}``
    (seconds: the Step calls over the accuracy run).
    """
    import moordyn as md
    ours = wp._side(pm, case, tuple(c.setting() for c in candidates), case.pymoorfem_reference, progress)
    theirs = wp._side(md, case, (MOORDYN_FILE,), case.moordyn_reference, progress)
    runs = [{**run, "options": c.options} for c, run in zip(candidates, ours["runs"])]
    moordyn_file = theirs["runs"][0]
    limit = moordyn_file["error_pct"]
    within = [r for r in runs if None not in (r["error_pct"], limit) and r["error_pct"] <= limit]
    chosen = min(within, key=lambda r: r["cpu_s"]) if within else None
    return {"case": case.describe, "window_s": [case.steady_from, case.t_end], "moordyn_file": moordyn_file,
            "pymoorfem_default": runs[0], "candidates": runs, "equal_accuracy": chosen,
            "references": {"pymoorfem": ours["reference"], "moordyn": theirs["reference"]}}


def cheapest_timed(accuracy: dict, chosen_s: float | None, default_s: float) -> dict | None:
    """Of the settings the bench timed that are within MoorDyn's error (the chosen candidate, timed
    ``chosen_s`` [s], and the default, ``default_s``, when its own error is within), the one the timed
    run found cheaper: ``{"setting", "seconds"}``, or None when neither is within. (The choice among
    the candidates rests on their short accuracy runs; the long timed run may order two close ones the
    other way.)"""
    limit = accuracy["moordyn_file"]["error_pct"]
    default = accuracy["pymoorfem_default"]
    timed = []
    if accuracy["equal_accuracy"] is not None and chosen_s is not None:
        timed.append({"setting": accuracy["equal_accuracy"]["setting"], "seconds": chosen_s})
    if None not in (limit, default["error_pct"]) and default["error_pct"] <= limit:
        timed.append({"setting": default["setting"], "seconds": default_s})
    return min(timed, key=lambda t: t["seconds"]) if timed else None
