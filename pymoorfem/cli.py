"""The ``pymoorfem`` command line.

    pymoorfem reproduce NAME [--out DIR] [--json] [--quick]   regenerate a table or figure of the paper
    pymoorfem bench catenary|scaling [--json]                  speed against the real MoorDyn
    pymoorfem check INPUT                                      what a MoorDyn file holds, and what is supported
    pymoorfem build-capi --out DIR                             build libmoordyn.so.2 and its headers

Run ``pymoorfem COMMAND --help`` for the options of each command.
"""
from __future__ import annotations

import argparse
import importlib
import json
import logging
import sys

import numpy as np

from . import __version__
from .errors import PymoorfemError

REPRODUCTIONS = {
    "static-rope": ("pymoorfem.reproduce.static_rope", "§4.2 static parabolic rope (Fig. 8)"),
    "convergence": ("pymoorfem.reproduce.convergence", "§4.1 h/p/Δt convergence (Figs. 5–7)"),
    "taut-ana": ("pymoorfem.reproduce.taut_ana", "GNL-ANA taut line (Figs. 12–13, Table 2 ANA column)"),
}


def _jsonable(obj):
    if isinstance(obj, dict):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


def _print(result, as_json: bool):
    if as_json:
        json.dump(_jsonable(result), sys.stdout)
        sys.stdout.write("\n")
        return
    def show(d, indent=0):
        for k, v in d.items():
            if isinstance(v, dict):
                print(" " * indent + f"{k}:")
                show(v, indent + 2)
            elif isinstance(v, float):
                print(" " * indent + f"{k}: {v:.13g}")
            else:
                print(" " * indent + f"{k}: {v}")
    show(_jsonable(result) if isinstance(result, dict) else {"result": result})


def cmd_reproduce(args):
    if args.name not in REPRODUCTIONS:
        raise SystemExit(f"unknown reproduction '{args.name}'; choose one of: {', '.join(REPRODUCTIONS)}")
    module = importlib.import_module(REPRODUCTIONS[args.name][0])
    result = module.run(out=args.out, quick=args.quick)
    _print(result, args.json)
    if args.out and not args.json:
        print(f"files written to {args.out}")


def cmd_bench(args):
    from . import bench
    if args.case == "catenary":
        result = bench.catenary()
    else:
        rows = bench.scaling(n_elements=args.elements, orders=args.orders)
        result = {"scaling": rows}
        if not args.json:
            print(f"{'p':>2} {'N':>6} {'dofs':>6} {'ms/step':>9} {'Newton/step':>12} {'us/step/element':>16}")
            for r in rows:
                print(f"{r['order']:>2} {r['n_elements']:>6} {r['n_dof']:>6} {r['ms_per_step']:>9.3f} "
                      f"{r['newton_per_step']:>12.2f} {r['us_per_step_per_element']:>16.3f}")
            return
    _print(result, args.json)


def cmd_check(args):
    from .io.features import describe
    from .io.moordyn_input import read
    model = read(args.input)
    print(describe(model))


def cmd_build_capi(args):
    from .capi_build import build_capi
    path = build_capi(args.out)
    print(f"built {path}")


def make_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="pymoorfem", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"pymoorfem {__version__}")
    p.add_argument("-v", "--verbose", action="count", default=0, help="more log output (-vv for debug)")
    sub = p.add_subparsers(dest="command", required=True)

    r = sub.add_parser("reproduce", help="regenerate a table or figure of the paper",
                       description="Regenerate a table or figure of the paper. Names: " +
                       "; ".join(f"{k}: {v[1]}" for k, v in REPRODUCTIONS.items()))
    r.add_argument("name", help="one of: " + ", ".join(REPRODUCTIONS))
    r.add_argument("--out", metavar="DIR", help="write CSV (and PNG, with matplotlib) into DIR")
    r.add_argument("--json", action="store_true", help="print the figures as one JSON object on stdout")
    r.add_argument("--quick", action="store_true", help="a faster, coarser variant (for CI)")
    r.set_defaults(func=cmd_reproduce)

    b = sub.add_parser("bench", help="speed against the real MoorDyn",
                       description="Benchmarks: 'catenary' runs the paper's catenary case in pymoorfem and in "
                                   "MoorDyn in one run and reports wall time, ms per step, Newton iterations per "
                                   "step and the ratio; 'scaling' times the same case over meshes and orders.")
    b.add_argument("case", choices=["catenary", "scaling"])
    b.add_argument("--json", action="store_true", help="print one JSON object")
    b.add_argument("--elements", type=int, nargs="+", default=[25, 50, 100, 200, 400, 800, 1600],
                   help="element counts for 'scaling'")
    b.add_argument("--orders", type=int, nargs="+", default=[1, 2, 3], help="element orders for 'scaling'")
    b.set_defaults(func=cmd_bench)

    c = sub.add_parser("check", help="what a MoorDyn input file holds, and what of it is supported")
    c.add_argument("input", help="MoorDyn input file")
    c.set_defaults(func=cmd_check)

    k = sub.add_parser("build-capi", help="build the MoorDyn-compatible C library (libmoordyn.so.2) and headers")
    k.add_argument("--out", required=True, metavar="DIR", help="output directory (DIR/lib, DIR/include)")
    k.set_defaults(func=cmd_build_capi)
    return p


def main(argv=None) -> int:
    parser = make_parser()
    args = parser.parse_args(argv)
    level = logging.WARNING - 10 * min(args.verbose, 2)
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s")
    try:
        args.func(args)
    except PymoorfemError as exc:
        print(f"pymoorfem: error: {exc}", file=sys.stderr)
        return 2
    except FileNotFoundError as exc:
        print(f"pymoorfem: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
