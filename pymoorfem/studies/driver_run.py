"""Runs of OpenFAST's MoorDyn-F standalone driver files (``md_driver.inp``, ``.dvr``) with pymoorfem.

What the driver does (and so what this does):

* **Environment**: the driver's Gravity, rhoW and WtrDpth are MoorDyn's g, rho and WtrDpth unless the
  MoorDyn input file sets them itself (MoorDyn-F reads its options after the glue code's values).
* **Platform motion**: OpenFAST mode (NumTurbines 0) only; the platform starts at the "Initial
  Positions" row (surge, sway, heave, roll, pitch, yaw) and with InputsMode 1 follows the InputsFile
  (time surge sway heave roll pitch yaw, angles in the unit of the driver's Initial Positions units row),
  added to the initial pose; coupled bodies take the platform's pose, coupled points move rigidly with it
  about the origin (:class:`pymoorfem.studies.driver.PrescribedMotion`). InputsMode 0: the platform
  stays at its initial pose.
* **Time**: TMax and the coupling step dtC (one pymoorfem step per dtC unless ``pmf_dt`` says less).
* **Outputs**: MoorDyn-F's names in the driver's folder, ``<OutRootName>.MD.out`` and
  ``<OutRootName>.MD.Line<n>.out``, at the input file's dtOut, with the input file's channels.

Every run reports progress through a callback (:class:`pymoorfem.studies.driver.Progress` on a terminal)
and may call observers after Init and after every step (the CLI's VTK frames and plot).
"""
from __future__ import annotations

import dataclasses
import logging
import os
import time as _time
import types
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import InputError, UnsupportedFeatureError
from ..io.driver_file import DriverInput, read_driver_file
from ..io.moordyn_input import read
from ..io.motion import MotionSeries, read_motion_file
from ..io.options import OptionValue, spec_by_name
from ..system.recording import OutputFiles
from ..system.system import System
from .driver import PrescribedMotion

__all__ = ["DriverRun", "prepare_driver_run", "run_driver_file", "is_driver_file"]

log = logging.getLogger(__name__)


def is_driver_file(path) -> bool:
    """Whether ``path`` is a MoorDyn-F driver input (a ``.dvr``, or a file naming its MDInputFile)."""
    p = Path(path)
    if p.suffix.lower() == ".dvr":
        return True
    try:
        head = p.read_text(encoding="utf-8", errors="replace")[:20000].lower()
    except OSError:
        return False
    return "mdinputfile" in head


def _with_default_option(model, name: str, value: float):
    """``model`` with MoorDyn option ``name`` = ``value`` unless its file gives it."""
    spec = spec_by_name(name)
    if spec.name in model.options.given:
        return model
    given = dict(model.options.given)
    given[spec.name] = OptionValue(spec, float(value), str(value), spec.name, 0)
    options = dataclasses.replace(model.options, given=types.MappingProxyType(given))
    return dataclasses.replace(model, options=options)


class _PlatformPath:
    """The platform's pose: the initial pose plus the motion file's (or nothing), as a motion series."""

    def __init__(self, initial, series: MotionSeries | None):
        self.initial = np.asarray(initial, dtype=float)
        self.series = series

    def at(self, t: float):
        if self.series is None:
            return self.initial.copy(), np.zeros(6)
        pos, vel = self.series.at(t)
        return self.initial + np.resize(pos, 6), np.resize(vel, 6)


@dataclass
class DriverRun:
    """A driver file made ready: its fields, the system's model (environment applied, outputs renamed),
    the platform motion and the output root."""

    driver: DriverInput
    model: object
    motion: PrescribedMotion
    t_max: float
    dt: float
    out_root: Path

    def line_file(self, line_id: int) -> Path:
        return Path(f"{self.out_root}.MD.Line{line_id}.out")

    @property
    def main_file(self) -> Path:
        return Path(f"{self.out_root}.MD.out")


def prepare_driver_run(path, t_max: float | None = None) -> DriverRun:
    """Read a driver file, its MoorDyn input and its motion file; raises InputError naming what is missing."""
    d = read_driver_file(path)
    missing = [u for u in d.unread if "missing required field" in u]
    if missing:
        raise InputError("; ".join(missing), path=d.path, field="MDInputFile/TMax/dtC")
    if d.num_turbines >= 1:
        raise UnsupportedFeatureError("FAST.Farm mode (NumTurbines >= 1)", d.path, field="NumTurbines")
    if not d.md_input_file or not os.path.isfile(d.md_input_file):
        raise InputError(f"the MoorDyn input file {d.md_input_file!r} does not exist", path=d.path,
                         field="MDInputFile")
    model = read(d.md_input_file)
    for name, value in (("g", d.gravity), ("rho", d.water_density), ("WtrDpth", d.water_depth)):
        if value is not None:
            model = _with_default_option(model, name, value)
    series = None
    if d.inputs_mode == 1:
        if not d.inputs_file or not os.path.isfile(d.inputs_file):
            raise InputError(f"InputsMode 1 needs the motion file {d.inputs_file!r}, which does not exist",
                             path=d.path, field="InputsFile")
        series = read_motion_file(d.inputs_file, angle_unit=d.angle_unit)
    elif d.inputs_mode != 0:
        raise InputError(f"InputsMode {d.inputs_mode}: expected 0 or 1", path=d.path, field="InputsMode")
    root = Path(d.path).parent / (d.out_root_name or Path(d.path).stem)
    # MoorDyn-C names its outputs after the input file: <root>.MD.dat gives <root>.MD.out
    model = dataclasses.replace(model, path=str(Path(f"{root}.MD.dat")))
    motion = PrescribedMotion(model, (), _PlatformPath(d.initial_platform_position, series))
    return DriverRun(d, model, motion, float(t_max if t_max is not None else d.t_max), float(d.dt_c), root)


def run_driver_file(path, t_max: float | None = None, progress=None, observers=()) -> dict:
    """Run a driver file (see the module docstring); returns a summary with the output files.

    ``observers``: callables ``(system, step, t)`` called after Init (step 0) and after every step.
    """
    run = prepare_driver_run(path, t_max)
    system = System.from_model(run.model)
    outputs = OutputFiles(system)
    n_steps = int(round(run.t_max / run.dt))
    t0 = _time.perf_counter()
    x, xd = run.motion(0.0)
    system.init(x, xd)
    outputs.start()
    init_s = _time.perf_counter() - t0
    for observe in observers:
        observe(system, 0, 0.0)
    t = 0.0
    wall0 = _time.perf_counter()
    try:
        for k in range(n_steps):
            x, xd = run.motion(t)
            system.step(x, xd, run.dt)
            t = system.time
            outputs.write(t, run.dt)
            for observe in observers:
                observe(system, k + 1, t)
            if progress is not None:
                progress(k + 1)
    finally:
        outputs.close()
    lines = _rename_line_files(run)
    return {"driver": run.driver.path, "input": run.driver.md_input_file, "steps": n_steps, "dt": run.dt,
            "tmax": run.t_max, "static_s": init_s, "wall_s": _time.perf_counter() - wall0,
            "outputs": str(run.main_file), "line_outputs": [str(p) for p in lines]}


def _rename_line_files(run: DriverRun) -> list:
    """MoorDyn-C's ``<root>.MD_Line<n>.out`` → MoorDyn-F's ``<root>.MD.Line<n>.out``."""
    done = []
    for ln in run.model.lines:
        c_name = Path(f"{run.out_root}.MD_Line{ln.id}.out")
        if c_name.exists():
            target = run.line_file(ln.id)
            os.replace(c_name, target)
            done.append(target)
    return done
