"""The r-test files with bodies against the real MoorDyn (issue 12, item 6): per file the largest relative
difference of the static end tensions, the largest P_d of the fairlead and anchor tensions under a harmonic
host motion, and the wall-time ratio pymoorfem / MoorDyn of the dynamic run (Init included).

Statics are compared on a copy of the file whose ``threshIC`` is 1e-5 (:func:`converged_copy`): MoorDyn stops
its IC when the fairlead tensions vary by less than threshIC over its last ten windows (1 % in some of these
files), which leaves its own IC uncertain by that much. Run ``python -m pymoorfem.studies.reproduce.rigid_rtests``.
"""
from __future__ import annotations

import json
import re
import tempfile
from pathlib import Path

from ...io.motion import parse_harmonic
from ..compare import compare

__all__ = ["CASES", "converged_copy", "agreement"]

#: file (under r-test-cases), host motion (DOF:amplitude [m or deg]:period [s]), coupling step [s]
CASES = {
    "mdc_example_driver/body.txt": (["body1_x:5:20", "body1_pitch:2:20"], 0.05),
    "moorpy_cases/case8.dat": (["body1_x:2:10"], 0.05),
    "moorpy_cases/case9.dat": (["body1_x:2:10", "body2_x:-2:10"], 0.05),
    "wecsim_RM3_v2/lines.txt": (["body1_x:2:8", "body1_pitch:3:8"], 0.05),
}


def converged_copy(path, dest_dir) -> Path:
    """The folder of ``path`` copied into ``dest_dir`` with threshIC 1e-5, so that MoorDyn's IC converges."""
    path, dest = Path(path), Path(dest_dir)
    dest.mkdir(parents=True, exist_ok=True)
    for f in path.parent.iterdir():
        if f.is_file():
            (dest / f.name).write_bytes(f.read_bytes())
    text = re.sub(r"(?im)^\s*\S+(\s+)(threshIC|ICthresh)\b", r"1e-5\1\2", path.read_text())
    (dest / path.name).write_text(text)
    return dest / path.name


def agreement(path, harmonics, dt: float, t_end: float = 40.0, steady_from: float = 20.0) -> dict:
    """Static and dynamic agreement of one file with MoorDyn, and the speed ratio of the dynamic run."""
    with tempfile.TemporaryDirectory() as tmp:
        static = compare(converged_copy(path, Path(tmp) / "converged"), (), t_end=dt, dt=dt)
    rel = [abs(ln[w]["pymoorfem"] / ln[w]["moordyn"] - 1.0) for ln in static["lines"]
           for w in ("static_fairlead_N", "static_anchor_N") if ln[w]["moordyn"] > 0]
    motion = [parse_harmonic(h, ramp_cycles=1) for h in harmonics]
    dyn = compare(path, motion, t_end=t_end, dt=dt, steady_from=steady_from)
    return {"file": str(path), "static_max_rel_diff": max(rel),
            "Pd_max": max(max(ln["Pd_fairlead"], ln["Pd_anchor"]) for ln in dyn["lines"]),
            "wall_s": dyn["wall_s"], "ratio": dyn["ratio"]}


def main() -> None:
    root = Path(__file__).resolve().parents[3] / "r-test-cases"
    rows = [agreement(root / name, *CASES[name]) for name in CASES]
    print(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
