"""The commands that run an input file: ``run``, ``compare``, ``linearize``, ``check``."""
from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from .common import UsageError, motion_args, motion_inputs, print_result, steps

__all__ = ["add_commands"]


def _run_views(args, base: str, n_steps: int):
    """The observers a run was asked for (VTK frames, the plot's recorder)."""
    from ..studies.run_views import ShapeRecorder, VtkFrames
    frames = VtkFrames(args.vtk, base, args.vtk_every) if args.vtk else None
    shapes = ShapeRecorder(max(1, n_steps // 200)) if args.plot is not None else None
    return frames, shapes


def _finish_views(args, frames, shapes, default_plot, summary):
    if frames is not None:
        summary["vtk"] = {"frames": len(frames.frames), "collection": str(frames.close())}
    if shapes is not None:
        target = args.plot or default_plot
        made = shapes.plot(target, title=str(args.input))
        summary["plot"] = str(made) if made else None


def cmd_run(args):
    from ..studies.driver import Progress
    from ..studies.driver_run import is_driver_file
    if is_driver_file(args.input):
        return _run_driver_file(args)
    from .. import moordyn as md
    from ..io.files import copy_case
    from ..io.moordyn_input import read
    from ..io.outputs import output_base
    from ..studies.driver import PrescribedMotion, run_driver
    args.tmax = 60.0 if args.tmax is None else args.tmax
    args.dt = 0.01 if args.dt is None else args.dt
    n = steps(args)
    path = args.input
    model = read(path)
    if args.outdir:
        from pathlib import Path
        dest = Path(args.outdir)
        if dest.exists() and dest.resolve() == Path(model.path).parent.resolve():
            raise UsageError(f"--outdir {args.outdir} is the input file's own folder; leave --outdir out to write "
                             f"the outputs beside the input")
        path = str(copy_case(model, dest))  # the input and exactly the files it refers to
        model = read(path)
    motion = PrescribedMotion(model, *motion_inputs(args))
    folder, base = output_base(path)
    frames, shapes = _run_views(args, base, n)
    res = run_driver(md, path, motion, args.tmax, args.dt,
                     progress=Progress(n, "pymoorfem", force=args.progress),
                     observers=[v for v in (frames, shapes) if v is not None])
    summary = {"input": str(path), "steps": n, "dt": args.dt, "tmax": args.tmax,
               "static_s": res.init_s, "wall_s": res.wall_s, "ms_per_step": 1e3 * res.wall_s / max(n, 1),
               "outputs": str(folder / f"{base}.out"), "time_step_error": res.time_error,
               "lines": [{"line": i + 1, "fairlead_N": {"static": float(res.fairlead[0, i]),
                                                        "min": float(res.fairlead[:, i].min()),
                                                        "max": float(res.fairlead[:, i].max())},
                          "anchor_N": {"static": float(res.anchor[0, i]), "min": float(res.anchor[:, i].min()),
                                       "max": float(res.anchor[:, i].max())}}
                         for i in range(res.fairlead.shape[1])]}
    _finish_views(args, frames, shapes, folder / f"{base}_run.png", summary)
    print_result(summary, args.json)


def _run_driver_file(args):
    """``pymoorfem run DRIVER.dvr``: OpenFAST's MoorDyn driver input (pymoorfem.studies.driver_run)."""
    from pathlib import Path
    from ..studies.driver import Progress
    from ..studies.driver_run import prepare_driver_run, run_driver_file
    if args.motion or args.harmonic or args.outdir:
        raise SystemExit("pymoorfem run DRIVER: the motion and the output folder come from the driver file "
                         "(--motion, --harmonic and --outdir are for MoorDyn input files)")
    plan = prepare_driver_run(args.input, args.tmax)
    n = int(round(plan.t_max / plan.dt))
    frames, shapes = _run_views(args, Path(plan.out_root).name, n)
    summary = run_driver_file(args.input, t_max=args.tmax, progress=Progress(n, "pymoorfem", force=args.progress),
                              observers=[v for v in (frames, shapes) if v is not None])
    _finish_views(args, frames, shapes, Path(f"{plan.out_root}.MD.png"), summary)
    print_result(summary, args.json)


def cmd_compare(args):
    from ..studies.compare import compare, plot
    args.tmax = 60.0 if args.tmax is None else args.tmax
    args.dt = 0.01 if args.dt is None else args.dt
    steps(args)
    harmonics, motion_file = motion_inputs(args)
    res = compare(args.input, harmonics, motion_file, args.tmax, args.dt, steady_from=args.steady_from,
                  progress=args.progress)
    series = res.pop("series")
    if args.out:
        from pathlib import Path
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        res["series"] = series
        res["plot"] = str(out / "compare.png") if plot(res, out / "compare.png") else None
        cols = [series["time"]]
        names = ["time_s"]
        for i in range(series["pymoorfem_fairlead"].shape[1]):
            for key in ("pymoorfem_fairlead", "moordyn_fairlead", "pymoorfem_anchor", "moordyn_anchor"):
                cols.append(series[key][:, i])
                names.append(f"line{i + 1}_{key}_N")
        for side in ("pymoorfem", "moordyn"):
            for obj, track in series["free_objects"][side].items():
                for j, label in enumerate(_free_object_columns(obj, track.shape[1])):
                    cols.append(track[:, j])
                    names.append(f"{obj}_{side}_{label}")
        np.savetxt(out / "compare.csv", np.column_stack(cols), delimiter=",", header=",".join(names), comments="")
        res.pop("series")
    if args.json:
        print_result(res, True)
        return
    print(f"{args.input}: {args.tmax} s at dt = {args.dt} s, P_d from t = {res['steady_from']} s")
    print(f"{'line':>4} {'fairlead static [N]':>36} {'anchor static [N]':>36} {'P_d fair':>10} {'P_d anch':>10}")
    print(f"{'':>4} {'pymoorfem':>17} {'MoorDyn':>18} {'pymoorfem':>17} {'MoorDyn':>18}")
    for ln in res["lines"]:
        print(f"{ln['line']:>4} {ln['static_fairlead_N']['pymoorfem']:17.1f} {ln['static_fairlead_N']['moordyn']:18.1f} "
              f"{ln['static_anchor_N']['pymoorfem']:17.1f} {ln['static_anchor_N']['moordyn']:18.1f} "
              f"{ln['Pd_fairlead']:10.2e} {ln['Pd_anchor']:10.2e}")
    for obj in res["free_objects"]:
        angles = (f", angles {obj['static_angle_diff_deg']:.3g} deg at Init, {obj['max_angle_diff_deg']:.3g} deg "
                  f"at most" if "max_angle_diff_deg" in obj else "")
        print(f"{obj['object']}: {obj['static_offset_m']:.4g} m apart after Init, {obj['max_offset_m']:.4g} m at "
              f"most over the run{angles}")
    w = res["wall_s"]
    print(f"wall time: pymoorfem {w['pymoorfem']:.2f} s, MoorDyn {w['moordyn']:.2f} s (ratio {res['ratio']:.2f})")
    print(_time_error_line(res["time_step_error"]))
    if res.get("plot"):
        print(f"plot: {res['plot']}")


def _free_object_columns(name: str, width: int) -> list[str]:
    """Column labels of a free object's positions in compare.csv (units in the label)."""
    if name.startswith("body"):
        return ["x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"][:width]
    if name.startswith("rod"):
        return ["Ax_m", "Ay_m", "Az_m", "Bx_m", "By_m", "Bz_m"][:width]
    return ["x_m", "y_m", "z_m"][:width]


def _time_error_line(report) -> str:
    """pymoorfem's estimated time-step error, in one line."""
    if report is None:
        return "estimated time-step error: none"
    pct = report["max_error_pct_of_range"]
    where = f" ({pct:.3g} % of the coupled forces' range)" if pct is not None else ""
    tol = report["tolerance_N"]
    how = (f"error control, tolerance {tol:.4g} N, {report['substeps']} steps per coupling step at the end"
           if tol is not None else "fixed steps")
    return f"estimated time-step error of pymoorfem's line-end forces: {report['max_error_N']:.4g} N{where}; {how}"


def cmd_linearize(args):
    from ..studies.driver import Stages
    from ..studies.linearization import STAGES, format_matrix, linearize_file
    platform = None
    if args.platform is not None:
        platform = [float(v) for v in args.platform.split(",")]
    stages = Stages(STAGES, "pymoorfem linearize", force=args.progress)
    stages.begin()
    try:
        res = linearize_file(args.input, at=args.at, platform=platform, dynamic=args.dynamic, modes=args.modes,
                             state_space_file=args.state_space, progress=stages)
    except ParameterError as exc:
        if exc.name != "--at":
            raise
        raise UsageError(str(exc)) from None
    if args.json:
        print_result(res, True)
        return
    dofs = res["dofs"]
    print(f"{args.input}: linearised at x = [{', '.join(f'{v:.6g}' for v in res['x'])}]")
    print(format_matrix("K = -df/dx", dofs, res["K"], "N/m, N/rad, N m/m, N m/rad"))
    if args.dynamic:
        print(format_matrix("C = -df/dxdot", dofs, res["C"], "N s/m, N s/rad, ..."))
        print(format_matrix("M = -df/dxddot", dofs, res["M"], "kg, kg m, kg m^2"))
    if "modes_hz" in res:
        print("natural frequencies, coupled DOFs held [Hz]: " + ", ".join(f"{f:.6g}" for f in res["modes_hz"]))
    if "state_space" in res:
        print(f"state-space model written to {res['state_space']['file']}")


def cmd_check(args):
    """What the file holds; "supported: yes" only when Create accepts it (the system is built, not run)."""
    from ..system.support import describe
    from ..io.moordyn_input import read
    model = read(args.input)
    print(describe(model))


def add_commands(sub) -> None:
    """The commands that run an input file: run, compare, linearize, check."""
    rn = sub.add_parser("run", help="a standalone run of a MoorDyn input file with prescribed motion",
                        description="Create, Init (static equilibrium) and Step a MoorDyn input file with the "
                                    "finite-strain model, driving the coupled objects with a harmonic motion or "
                                    "a motion file, and write MoorDyn's output files beside the input "
                                    "(<base>.out, <base>_Line<n>.out, <base>_Body<n>.out).")
    rn.add_argument("input", help="MoorDyn input file, or a MoorDyn-F driver file (md_driver.inp, .dvr)")
    motion_args(rn)
    rn.add_argument("--outdir", metavar="DIR",
                    help="copy the input (and the files beside it) into DIR and write the outputs there "
                         "(default: beside the input, as MoorDyn does)")
    rn.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    rn.add_argument("--progress", action="store_true", help="show the progress bar even when not on a terminal")
    rn.add_argument("--vtk", metavar="DIR", help="write VTK frames (MoorDyn's SaveVTK layout, .vtm) and a "
                                                  "ParaView .pvd time collection into DIR")
    rn.add_argument("--vtk-every", type=int, default=1, metavar="N", help="a VTK frame every N steps (default 1)")
    rn.add_argument("--plot", nargs="?", const="", metavar="FILE.png",
                    help="draw the lines' shapes and tensions over time (default: beside the outputs)")
    rn.set_defaults(func=cmd_run)

    cp = sub.add_parser("compare", help="pymoorfem and the real MoorDyn on the same input and motion",
                        description="Run the real MoorDyn (the moordyn package) and pymoorfem on the same input "
                                    "file and motion; report per line the static fairlead and anchor tensions, "
                                    "the paper's P_d at fairlead and anchor over the steady part, and wall times.")
    cp.add_argument("input", help="MoorDyn input file")
    motion_args(cp)
    cp.add_argument("--steady-from", type=float, default=None, metavar="T",
                    help="start of the steady part for P_d [s] (default: the second half of the run)")
    cp.add_argument("--out", metavar="DIR", help="write compare.csv and compare.png into DIR")
    cp.add_argument("--json", action="store_true", help="print one JSON object")
    cp.add_argument("--progress", action="store_true", help="show progress bars")
    cp.set_defaults(func=cmd_compare)

    ln = sub.add_parser("linearize", help="the exact coupled stiffness (and damping, mass, modes) at equilibrium",
                        description="Solve the static equilibrium of a MoorDyn input file and print the exact "
                                    "coupled stiffness K = -df/dx of the coupled forces with respect to the "
                                    "coupled DOFs (MoorDyn's coupled order), every internal unknown condensed "
                                    "from the consistent tangent.")
    ln.add_argument("input", help="MoorDyn input file")
    ln.add_argument("--json", action="store_true",
                    help='print {"dofs": [...], "x": [...], "K": [[...]]} (and the extra keys asked for)')
    ln.add_argument("--at", metavar="x1,x2,...", help="linearise about this coupled state [m, rad] "
                                                      "(default: where the file places the coupled objects)")
    ln.add_argument("--platform", nargs="?", const="0,0,0", metavar="X,Y,Z",
                    help="take the coupled points as points of one rigid platform and give its 6x6 matrix "
                         "about this reference point (default 0,0,0)")
    ln.add_argument("--dynamic", action="store_true", help="also C = -df/dxdot and M = -df/dxddot")
    ln.add_argument("--modes", type=int, default=0, metavar="N",
                    help="also the N lowest natural frequencies with the coupled DOFs held")
    ln.add_argument("--state-space", metavar="FILE.npz",
                    help="write the state-space model (A, B, C, D) from the coupled motions to the forces")
    ln.add_argument("--progress", action="store_true", help="show the stages even when not on a terminal")
    ln.set_defaults(func=cmd_linearize)

    c = sub.add_parser("check", help="what a MoorDyn input file holds, and what of it is supported")
    c.add_argument("input", help="MoorDyn input file")
    c.set_defaults(func=cmd_check)
