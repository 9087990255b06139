"""What the commands share: printing a result (text or JSON), the usage error, the options of prescribed
motion and the step count of ``--tmax``/``--dt``."""
from __future__ import annotations

import argparse
import json
import math
import sys

import numpy as np

from ..limits import MAX_RUN_STEPS

__all__ = ["UsageError", "jsonable", "print_result", "motion_args", "positive_seconds", "steps", "motion_inputs"]


class UsageError(Exception):
    """Arguments that cannot work together (reported as argparse reports its own errors: exit code 2)."""


def jsonable(obj):
    """``obj`` with numpy arrays and scalars as lists and Python numbers, and keys as strings."""
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


def print_result(result, as_json: bool):
    """Print ``result`` as one JSON object, or as indented ``key: value`` lines."""
    if as_json:
        json.dump(jsonable(result), sys.stdout)
        sys.stdout.write("\n")
        return
    def show(d, indent=0):
        for k, v in d.items():
            if isinstance(v, dict):
                print(" " * indent + f"{k}:")
                show(v, indent + 2)
            elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
                print(" " * indent + f"{k}:")
                for i, x in enumerate(v):
                    print(" " * (indent + 2) + f"- [{i}]")
                    show(x, indent + 4)
            elif isinstance(v, float):
                print(" " * indent + f"{k}: {v:.13g}")
            else:
                print(" " * indent + f"{k}: {v}")
    show(jsonable(result) if isinstance(result, dict) else {"result": result})


def motion_args(p):
    """The options of prescribed motion (and --tmax, --dt) of ``run`` and ``compare``."""
    g = p.add_argument_group("prescribed motion of the coupled objects")
    g.add_argument("--motion", metavar="FILE",
                   help="time series of platform motion (time surge sway heave roll pitch yaw), as MoorDyn-F's "
                        "driver reads (InputsMode 1); applied to coupled bodies and, rigidly, to coupled points")
    g.add_argument("--angles", choices=["deg", "rad"], default="deg", help="angle unit of --motion (default deg)")
    g.add_argument("--harmonic", metavar="DOF:AMP:PERIOD", action="append", default=[],
                   help="harmonic motion of one coupled DOF (e.g. point2_x:0.5:7.5 or body1_pitch:2:20; "
                        "metres or degrees, seconds); repeatable")
    g.add_argument("--ramp", type=float, default=5.0, metavar="CYCLES",
                   help="ramp the harmonic amplitudes in over this many periods (default 5)")
    p.add_argument("--tmax", type=positive_seconds, default=None, metavar="T",
                   help="simulated time [s] (default 60, or a driver file's TMax)")
    p.add_argument("--dt", type=positive_seconds, default=None, metavar="DT",
                   help="coupling time step [s] (default 0.01, or a driver file's dtC)")


def positive_seconds(text: str) -> float:
    """An argparse type: a finite number of seconds > 0 (so that --dt 0, -1, nan, inf are usage errors)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"{text!r} must be a finite time > 0 [s]")
    return value


def steps(args) -> int:
    """The number of coupling steps of --tmax and --dt (UsageError beyond MAX_RUN_STEPS)."""
    n = int(round(args.tmax / args.dt))
    if n < 1:
        raise UsageError(f"--tmax {args.tmax:g} is shorter than one step of --dt {args.dt:g}")
    if n > MAX_RUN_STEPS:
        raise UsageError(f"--tmax {args.tmax:g} / --dt {args.dt:g} is {n} steps, above the limit of {MAX_RUN_STEPS} "
                         f"of a run (the run keeps every step's tensions)")
    return n


def motion_inputs(args):
    """The parsed ``--harmonic`` specs and ``--motion`` file of a run."""
    from ..io.motion import parse_harmonic, read_motion_file
    series = read_motion_file(args.motion, angle_unit=args.angles) if args.motion else None
    return [parse_harmonic(h, ramp_cycles=args.ramp) for h in args.harmonic], series
