"""``pymoorfem reproduce NAME``: regenerate a table or figure of the paper."""
from __future__ import annotations

import importlib

from .common import print_result

__all__ = ["REPRODUCTIONS", "add_commands"]

REPRODUCTIONS = {
    "static-rope": ("pymoorfem.studies.reproduce.static_rope", "§4.2 static parabolic rope (Fig. 8)"),
    "convergence": ("pymoorfem.studies.reproduce.convergence", "§4.1 h/p/Δt convergence (Figs. 5–7)"),
    "taut-ana": ("pymoorfem.studies.reproduce.taut_ana", "GNL-ANA taut line (Figs. 12–13, Table 2 ANA column)"),
    "catenary-moordyn": ("pymoorfem.studies.reproduce.catenary_moordyn", "§4.4 catenary vs MoorDyn (Table 4, Figs. 17–20)"),
    "taut-fem": ("pymoorfem.studies.reproduce.taut_fem", "GNL-FEM taut line (Figs. 9–11)"),
    "table2": ("pymoorfem.studies.reproduce.table2", "Table 2: E1 at 2 f_p, GNL-FEM and GNL-ANA"),
    "sweep": ("pymoorfem.studies.reproduce.frequency_sweep", "frequency sweeps of both models (Figs. 14–15)"),
    "energy": ("pymoorfem.studies.reproduce.energy", "GNL-ANA energy rates along the line (Fig. 16)"),
}


def cmd_reproduce(args):
    if args.name not in REPRODUCTIONS:
        raise SystemExit(f"unknown reproduction '{args.name}'; choose one of: {', '.join(REPRODUCTIONS)}")
    module = importlib.import_module(REPRODUCTIONS[args.name][0])
    kwargs = {"out": args.out, "quick": args.quick}
    if args.scheduler:
        import inspect
        if "scheduler" not in inspect.signature(module.run).parameters:
            raise SystemExit(f"reproduce {args.name} does not run on a Dask cluster (--scheduler is for 'sweep')")
        kwargs["scheduler"] = args.scheduler
    result = module.run(**kwargs)
    print_result(result, args.json)
    if args.out and not args.json:
        print(f"files written to {args.out}")


def add_commands(sub) -> None:
    """The reproduce command."""
    r = sub.add_parser("reproduce", help="regenerate a table or figure of the paper",
                       description="Regenerate a table or figure of the paper. Names: " +
                       "; ".join(f"{k}: {v[1]}" for k, v in REPRODUCTIONS.items()))
    r.add_argument("name", help="one of: " + ", ".join(REPRODUCTIONS))
    r.add_argument("--out", metavar="DIR", help="write CSV (and PNG, with matplotlib) into DIR")
    r.add_argument("--json", action="store_true", help="print the figures as one JSON object on stdout")
    r.add_argument("--quick", action="store_true", help="a faster, coarser variant (for CI)")
    r.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                   help="run the sweep's points on this Dask scheduler (default: a local process pool)")
    r.set_defaults(func=cmd_reproduce)
