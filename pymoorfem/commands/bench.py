"""``pymoorfem bench CASE``: speed beside accuracy, against the real MoorDyn (pymoorfem.studies.bench)."""
from __future__ import annotations

import argparse
import json
import sys
import textwrap

from .common import jsonable, print_result

__all__ = ["add_commands"]


def cmd_bench(args):
    from ..studies import bench
    if args.case == "scaling":
        rows = bench.scaling(n_elements=args.elements, orders=args.orders)
        if not args.json:
            print(f"{'p':>2} {'N':>6} {'dofs':>6} {'ms/step':>9} {'Newton/step':>12} {'us/step/element':>16} "
                  f"{'range vs finest [%]':>22}")
            for r in rows:
                d = r["range_difference_pct_vs_finest"]
                print(f"{r['order']:>2} {r['n_elements']:>6} {r['n_dof']:>6} {r['ms_per_step']:>9.3f} "
                      f"{r['newton_per_step']:>12.2f} {r['us_per_step_per_element']:>16.3f} "
                      f"{d['min_pct']:>10.3f} {d['max_pct']:>10.3f}")
            return
        result = {"scaling": rows}
    elif args.case == "oc4":
        result = bench.oc4(t_end=args.tmax)
    elif args.case == "work-precision":
        _work_precision(args)
        return
    else:
        result = bench.CASES[args.case][0]()
    print_result(result, args.json)


def _work_precision(args):
    from pathlib import Path
    from ..studies import work_precision as wp
    names = list(wp.CASES) if args.case_name == "all" else [args.case_name]
    results = []
    for name in names:
        result = wp.work_precision(name, progress=None if args.json else print)
        if args.out:
            out = Path(args.out)
            out.mkdir(parents=True, exist_ok=True)
            (out / f"work_precision_{name}.json").write_text(json.dumps(jsonable(result), indent=1))
            wp.plot(result, out / f"work_precision_{name}.png")
        results.append({"case": result["case"], "targets": result["targets"]})
        if not args.json:
            print(wp.table(result))
    if args.json:
        json.dump(jsonable(results[0] if len(results) == 1 else results), sys.stdout)
        sys.stdout.write("\n")


def _bench_cases() -> dict:
    from ..studies.bench import CASES
    return CASES


def add_commands(sub) -> None:
    """The bench command."""
    b = sub.add_parser("bench", help="speed beside accuracy, against the real MoorDyn",
                       formatter_class=argparse.RawDescriptionHelpFormatter,
                       description="Benchmarks. Every case runs its work once untimed before it times it and "
                                   "reports that first run ('first_run': its time, what numba compiled and how "
                                   "long compiling took), and reports the accuracy of what it timed beside the "
                                   "speed ('accuracy'). Other agents on a shared machine make the times noisy; "
                                   "the ratios come from one run, the two codes taking turns where they can.",
                       epilog="cases:\n" + "\n".join(textwrap.fill(doc, 110, initial_indent=f"  {name:9s} ",
                                                                    subsequent_indent=" " * 12)
                                                      for name, (_, doc) in _bench_cases().items()))
    b.add_argument("case", choices=list(_bench_cases()))
    b.add_argument("--tmax", type=float, default=600.0, help="simulated time of 'oc4' [s] (default 600)")
    b.add_argument("--json", action="store_true", help="print one JSON object")
    b.add_argument("--elements", type=int, nargs="+", default=[25, 50, 100, 200, 400, 800, 1600],
                   help="element counts for 'scaling'")
    b.add_argument("--orders", type=int, nargs="+", default=[1, 2, 3], help="element orders for 'scaling'")
    b.add_argument("--case", dest="case_name", choices=["catenary", "oc4", "all"], default="catenary",
                   help="the case of 'work-precision' (default catenary)")
    b.add_argument("--out", metavar="DIR", help="'work-precision': write the full results and the plot into DIR")
    b.set_defaults(func=cmd_bench)
