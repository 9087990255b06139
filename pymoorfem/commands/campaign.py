"""``pymoorfem campaign CASES.csv``: a table of load cases through the batch executor."""
from __future__ import annotations

import argparse
import sys

__all__ = ["CAMPAIGN_EPILOG", "add_commands"]


def cmd_campaign(args):
    from ..studies.campaign import run_campaign
    try:
        res = run_campaign(args.cases, args.out, workers=args.workers, scheduler=args.scheduler,
                           sn_slope=args.sn_slope, n_eq=args.n_eq, progress=not args.no_progress)
    except KeyboardInterrupt:
        print("\npymoorfem: campaign interrupted; the runs that finished are cached: the same command resumes it",
              file=sys.stderr)
        raise SystemExit(130) from None
    print(f"{res.n_runs} runs, {res.n_failed} failed")
    for what, path in (("summary", res.summary), ("governing cases", res.governing), ("runs", res.runs),
                       ("plot", res.plot)):
        if path is not None:
            print(f"{what}: {path}")
    if res.n_failed:
        raise SystemExit(1)


CAMPAIGN_EPILOG = """\
the table (CSV, one run per row; an empty cell takes the default):
  input        MoorDyn input file, relative to the table (required)
  motion       motion file as 'run --motion' reads; angles: deg (default) or rad
  harmonic     DOF:AMP:PERIOD specs as 'run --harmonic', separated by spaces; ramp: periods (default 5)
  tmax, dt     simulated time and coupling step [s] (required)
  name         the run's name (default row<N>)
  remove_line  line IDs to remove (damaged case), with whatever then dangles
  transient    statistics and fatigue from t >= transient [s] (default 0)
  sn_slope     S-N slope m of the DEL (default --sn-slope); n_eq: equivalent cycles (default --n-eq)
  any MoorDyn or pmf_ option (kBot, WtrDpth, Currents, pmf_order, pmf_material ...) overrides the file

writes DIR/summary.csv (one row per run and line: max and min tension and their times, mean, standard
deviation and damage-equivalent load DEL = (sum n_i S_i^m / N_eq)^(1/m) of the rainflow-counted ranges, at
the fairlead = end B and the anchor = end A, |force of the line on its end point| as MoorDyn's
FairTen/AnchTen), DIR/governing.csv and DIR/governing.png (the governing run per line), DIR/runs.csv, and
DIR/cache/ (one file per finished run, keyed by a hash of the files' bytes and the settings: run the same
command again to resume an interrupted campaign or to add rows). A failed run is recorded, not fatal; the
exit status is 1 when any run failed. On a Dask cluster every worker must see the files at the same paths.

throughput, measured on the 2-core development machine shared with other jobs: OC4 semi-submersible (3 lines x
20 quadratic elements), a one-hour irregular sea state (Hs 2-6 m), dt = 0.05 s (72 000 steps): 31-42 s per run
on one worker, i.e. about 100 runs per hour per worker (dt = 0.1 s: 19-21 s, about 180 runs per hour); 2
workers here: 70 runs per hour. A 1000-case campaign: about 10 h / N on N free cores (5 h on 2, 40 min on 16,
10 min on 64), plus a few seconds of start-up per worker.
"""


def add_commands(sub) -> None:
    """The campaign command: a table of load cases through the batch executor."""
    cg = sub.add_parser("campaign", help="a table of load cases: extreme and fatigue loads per line",
                        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=CAMPAIGN_EPILOG,
                        description="Run every row of a load-case table (sea states, headings, intact and "
                                    "damaged, seeds) with prescribed motion, on a local process pool or a Dask "
                                    "cluster, and tabulate per run and line the extreme and fatigue loads, and "
                                    "per line the governing cases.")
    cg.add_argument("cases", metavar="CASES.csv", help="the load-case table")
    cg.add_argument("--out", metavar="DIR", help="output folder (default: <CASES>_campaign beside the table)")
    cg.add_argument("--workers", type=int, metavar="N",
                    help="processes of the local pool (default: all cores; not used with --scheduler)")
    cg.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="run on this Dask scheduler instead")
    cg.add_argument("--sn-slope", type=float, default=3.0, metavar="M",
                    help="S-N slope m of the DEL for rows without sn_slope (default 3)")
    cg.add_argument("--n-eq", type=float, metavar="N",
                    help="equivalent cycles of the DEL for rows without n_eq (default: 1 per second analysed, "
                         "the 1-Hz DEL)")
    cg.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    cg.set_defaults(func=cmd_campaign)
