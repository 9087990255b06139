"""The commands that build an edge: ``build-fmu``, ``build-capi``."""
from __future__ import annotations

__all__ = ["add_commands"]


def cmd_build_fmu(args):
    from ..abi.fmu_build import build_fmu
    from ..studies.driver import Stages
    stages = Stages(("compiling the binary (cffi, cc)", "done"), "pymoorfem build-fmu")
    stages.begin()
    path = build_fmu(args.input, args.output, fmi_version=args.fmi)
    stages.advance()
    stages.advance()
    print(f"built {path} (FMI {args.fmi}.0 co-simulation)")


def cmd_build_capi(args):
    from ..abi.capi_build import build_capi
    path = build_capi(args.out)
    print(f"built {path}")


def add_commands(sub) -> None:
    """The commands that build an edge: build-fmu, build-capi."""
    fm = sub.add_parser("build-fmu", help="an FMI 2.0 or 3.0 co-simulation FMU of a MoorDyn input file",
                        description="Build a co-simulation FMU whose inputs are the coupled DOFs' positions and "
                                    "velocities, whose outputs are the loads on them and every line's fairlead "
                                    "and anchor tension, and whose parameters are pymoorfem's solver options. "
                                    "The FMU runs in this Python environment (it starts it itself).")
    fm.add_argument("input", help="MoorDyn input file")
    fm.add_argument("-o", "--output", required=True, metavar="NAME.fmu", help="the FMU to write")
    fm.add_argument("--fmi", type=int, choices=[2, 3], default=2, help="FMI version (default 2)")
    fm.set_defaults(func=cmd_build_fmu)

    k = sub.add_parser("build-capi", help="build the MoorDyn-compatible C library (libmoordyn.so.2) and headers")
    k.add_argument("--out", required=True, metavar="DIR", help="output directory (DIR/lib, DIR/include)")
    k.set_defaults(func=cmd_build_capi)
