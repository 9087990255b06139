"""The r-test files with bodies against the real MoorDyn (issue 12, item 6): per file the largest relative
difference of the static end tensions, the largest P_d of the fairlead and anchor tensions under a harmonic
host motion, and the wall-time ratio pymoorfem / MoorDyn of the dynamic run (Init included).

Statics: pymoorfem's end tensions after Init against MoorDyn's once its own dynamics has settled with the
host at rest (:func:`static_agreement`). MoorDyn's IC stops on its fairlead-tension criterion (``threshIC``)
before some of these systems are at rest: after Init, the buoys of RM3 hang on lines 4–6 with 4 kN where the
dynamics settles at 169 kN, and case8's lines carry 25 % more than they settle at; pymoorfem's Newton is
converged. Run ``python -m pymoorfem.studies.reproduce.rigid_rtests``.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ...io.motion import parse_harmonic
from ..compare import compare

__all__ = ["CASES", "static_agreement", "agreement"]

#: file (under r-test-cases), host motion (DOF:amplitude [m or deg]:period [s]), coupling step [s]
CASES = {
    "mdc_example_driver/body.txt": (["body1_x:5:20", "body1_pitch:2:20"], 0.05),
    "moorpy_cases/case8.dat": (["body1_x:2:10"], 0.05),
    "moorpy_cases/case9.dat": (["body1_x:2:10", "body2_x:-2:10"], 0.05),
    "wecsim_RM3_v2/lines.txt": (["body1_x:2:8", "body1_pitch:3:8"], 0.05),
}


def static_agreement(path, dt: float, t_settle: float = 60.0, window: float = 30.0) -> float:
    """The largest relative difference between pymoorfem's end tensions after Init and MoorDyn's, averaged
    over the last ``window`` [s] of ``t_settle`` [s] with the host at rest (the mean of what still swings:
    RM3's buoys bob for minutes)."""
    res = compare(path, (), t_end=t_settle, dt=dt)
    s = res["series"]
    late = s["time"] >= t_settle - window
    diffs = [np.max(np.abs(s[f"pymoorfem_{w}"][0] / s[f"moordyn_{w}"][late].mean(axis=0) - 1.0))
             for w in ("fairlead", "anchor")]
    return float(max(diffs))


def agreement(path, harmonics, dt: float, t_end: float = 40.0, steady_from: float = 20.0) -> dict:
    """Static and dynamic agreement of one file with MoorDyn, and the speed ratio of the dynamic run."""
    static = static_agreement(path, dt)
    motion = [parse_harmonic(h, ramp_cycles=1) for h in harmonics]
    dyn = compare(path, motion, t_end=t_end, dt=dt, steady_from=steady_from)
    return {"file": str(path), "static_max_rel_diff": static,
            "Pd_max": max(max(ln["Pd_fairlead"], ln["Pd_anchor"]) for ln in dyn["lines"]),
            "wall_s": dyn["wall_s"], "ratio": dyn["ratio"]}


def main() -> None:
    root = Path(__file__).resolve().parents[3] / "r-test-cases"
    rows = [agreement(root / name, *CASES[name]) for name in CASES]
    print(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
