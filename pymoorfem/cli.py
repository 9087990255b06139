"""pymoorfem: finite-strain mooring lines behind MoorDyn's interfaces.

    pymoorfem run INPUT [--motion FILE | --harmonic DOF:AMP:PERIOD ...] [--tmax T] [--dt DT]
                                                               a standalone run with MoorDyn's output files
    pymoorfem compare INPUT [motion options] [--json] [--out DIR]
                                                               pymoorfem and the real MoorDyn side by side
    pymoorfem campaign CASES.csv [--out DIR] [--workers N] [--scheduler tcp://HOST:PORT]
                                                               a table of load cases: extreme and fatigue loads
    pymoorfem reproduce NAME [--out DIR] [--json] [--quick]   regenerate a table or figure of the paper
    pymoorfem bench catenary|scaling|oc4|capi|fmu [--json]     speed beside accuracy, against the real MoorDyn
    pymoorfem check INPUT                                      what a MoorDyn file holds, and what is supported
    pymoorfem linearize INPUT [--json] [--at x1,x2,...] [--modes N]
                                                               the exact coupled stiffness at equilibrium
    pymoorfem build-capi --out DIR                             build libmoordyn.so.2 and its headers
    pymoorfem build-fmu INPUT -o NAME.fmu [--fmi 2|3]          an FMI co-simulation FMU of a MoorDyn file

Run ``pymoorfem COMMAND --help`` for the options of each command.
"""
from __future__ import annotations

import argparse
import logging
import sys
import traceback

from . import __version__
from .commands import bench, build, campaign, reproduce, run
from .commands.common import UsageError
from .errors import InputError, OutputFileError, PymoorfemError

__all__ = ["main", "make_parser", "UsageError"]


def make_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="pymoorfem", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"pymoorfem {__version__}")
    p.add_argument("-v", "--verbose", action="count", default=0, help="more log output (-vv for debug)")
    sub = p.add_subparsers(dest="command", required=True)
    for group in (reproduce, bench, run, campaign, build):   # the order of the commands in --help
        group.add_commands(sub)
    return p


def main(argv=None) -> int:
    """Run a command: 0 on success; 2 for bad arguments or input files (argparse's code, with
    ``pymoorfem: error: …``); 1 for a failure while running (a solver that fails, MoorDyn's own errors in
    ``compare``, a compiler in ``build-*``).  Never a traceback, unless -vv asks for it."""
    parser = make_parser()
    args = parser.parse_args(argv)
    level = logging.WARNING - 10 * min(args.verbose, 2)
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s")
    try:
        args.func(args)
    except (UsageError, InputError, OutputFileError, OSError) as exc:
        return _report(exc, 2, args.verbose)
    except KeyboardInterrupt:
        return _report(KeyboardInterrupt("interrupted"), 130, 0)
    except Exception as exc:  # a failure of the run itself: a clean message, exit code 1
        return _report(exc, 1, args.verbose)
    return 0


def _report(exc: BaseException, code: int, verbose: int) -> int:
    """Print ``pymoorfem: error: …`` (the traceback too with -vv) and return the exit code."""
    if verbose >= 2:
        traceback.print_exception(type(exc), exc, exc.__traceback__, file=sys.stderr)
    if isinstance(exc, OSError) and exc.strerror:
        text = exc.strerror + (f": {exc.filename}" if exc.filename else "")
    elif isinstance(exc, (PymoorfemError, UsageError)) or type(exc) is RuntimeError:
        text = str(exc)
    else:
        text = f"{type(exc).__name__}: {exc}"
    print(f"pymoorfem: error: {text}", file=sys.stderr)
    return code


if __name__ == "__main__":
    sys.exit(main())
