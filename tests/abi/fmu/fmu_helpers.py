"""Helpers of the FMU tests (kept out of conftest.py, whose module name is not unique).

The fake backend (``fake_backend.py`` here) is selected by path:
``PYMOORFEM_FMU_BACKEND=<this dir>/fake_backend.py``, so it cannot clash with the C ABI tests'
module of the same name.  ``drive_backend`` drives a backend directly, exactly the way
``fmpy.simulate_fmu`` drives the FMU (same communication points, inputs set at the start of each
interval), so the two tension series can be compared to round-off.
"""
from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[2]
FAKE_BACKEND = HERE / "fake_backend.py"
OC4 = REPO / "r-test-cases" / "OC4Semi_WSt_WavesWN" / "NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat"
PYTHON = sys.executable

FAKE_INPUT = """\
--------------------- MoorDyn Input File ---------------------------
FMU test system: a coupled body with two fairleads and a coupled point
---------------------- LINE TYPES -----------------------------------
TypeName Diam Mass/m EA                 BA/-zeta EI      Cd  Ca  CdAx CaAx
(name)   (m)  (kg/m) (N)                (N-s/-)  (N-m^2) (-) (-) (-)  (-)
chain    0.1  150.0  1.0e9              -1.0     0       1.2 1.0 0.2  0.0
poly     0.2  20.0   curves/poly_ea.txt -1.0     0       1.2 1.0 0.2  0.0
----------------------- BODIES --------------------------------------
ID Attachment X0 Y0 Z0  r0    p0    y0    Mass CG* I*       Volume CdA*  Ca*
(#) (-)       (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3)  (m^2) (-)
1  Coupled    0  0  -10 0     0     5     0    0   0        0      0     0
---------------------- POINTS ---------------------------------------
ID Attachment X      Y     Z      Mass Volume CdA   Ca
(#) (-)       (m)    (m)   (m)    (kg) (m^3)  (m^2) (-)
1  Fixed      400.0  0.0   -100.0 0    0      0     0
2  Body1      5.0    0.0   0.0    0    0      0     0
3  Fixed      -400.0 0.0   -100.0 0    0      0     0
4  Body1      -5.0   0.0   0.0    0    0      0     0
5  Fixed      0.0    400.0 -100.0 0    0      0     0
6  Coupled    0.0    30.0  -12.0  0    0      0     0
---------------------- LINES ----------------------------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name)  (#)     (#)     (m)      (-)     (-)
1  chain    1       2       420.0    20      -
2  chain    3       4       420.0    20      -
3  poly     5       6       390.0    10      -
---------------------- OPTIONS --------------------------------------
0.001  dtM            internal time step (s)
100.0  WtrDpth        water depth (m)
3      pmf_order      element order
1e-9   pmf_newton_tol Newton tolerance
1      disableOutput
---------------------- OUTPUTS --------------------------------------
FairTen1
---------------------- need this line -------------------------------
"""

POLY_CURVE = """\
strain tension
(-)    (N)
0.0    0.0
0.01   1.0e6
0.02   2.5e6
"""


def write_fake_input(directory: Path) -> Path:
    directory.mkdir(parents=True, exist_ok=True)
    (directory / "curves").mkdir(exist_ok=True)
    (directory / "curves" / "poly_ea.txt").write_text(POLY_CURVE)
    path = directory / "fmu_test_system.dat"
    path.write_text(FAKE_INPUT)
    return path


def clean_env(**extra) -> dict:
    """A host process environment without Python variables, plus ``extra``."""
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("PYTHON", "PYMOORFEM_")) and k != "VIRTUAL_ENV"}
    env.update({k: str(v) for k, v in extra.items()})
    return env


def fake_env(**extra) -> dict:
    return clean_env(PYMOORFEM_FMU_BACKEND=FAKE_BACKEND, **extra)


def surge(t, amplitude=2.0, period=5.0):
    """Harmonic surge x(t) = A sin(2 pi t / T) added to the start position, and its velocity."""
    w = 2.0 * math.pi / period
    return amplitude * math.sin(w * t), amplitude * w * math.cos(w * t)


def communication_points(start: float, stop: float, h: float) -> list[float]:
    """The communication points of ``fmpy.simulate_fmu`` with ``output_interval = h``."""
    pts, n = [start], 0
    while not (pts[-1] > stop or math.isclose(pts[-1], stop)):
        pts.append(start + (n + 1) * h)
        n += 1
    return pts


def surge_signal(var_start: dict, surge_names: list[str], times: list[float]) -> np.ndarray:
    """An fmpy input signal for every input in ``var_start`` (name -> start value): the positions in
    ``surge_names`` (``*_x``) follow ``surge`` on top of their start value and their velocities
    (``*_vx``) its derivative; every other input stays at its start value."""
    sig = np.zeros(len(times), dtype=[("time", float)] + [(n, float) for n in var_start])
    sig["time"] = times
    for n, v in var_start.items():
        sig[n] = v
    for n in surge_names:
        xs = [surge(t) for t in times]
        sig[n] = [var_start[n] + a for a, _ in xs]
        sig[n.replace("_x", "_vx")] = [b for _, b in xs]
    return sig


def drive_backend(backend, input_path: Path, names: list[str], starts: list[float], surge_names,
                  times: list[float], lines: int, options: dict | None = None):
    """Drive ``backend`` directly the way simulate_fmu drives the FMU; returns (t, fairlead tension
    series per line, anchor series per line, loads per step)."""
    s = backend.Create(str(input_path))
    for k, v in (options or {}).items():
        backend.SetOption(s, k, v)
    n = backend.NCoupledDOF(s)
    x, xd = list(starts[:n]), [0.0] * n
    index = {name: i for i, name in enumerate(names)}

    def inputs(t):
        for nm in surge_names:
            a, b = surge(t)
            x[index[nm]] = starts[index[nm]] + a
            xd[index[nm]] = b

    inputs(times[0])
    backend.Init(s, list(x), list(xd))
    f = backend.Step(s, list(x), list(xd), times[0], 0.0)
    handles = [backend.GetLine(s, i) for i in range(1, lines + 1)]

    def sample():
        fair.append([backend.GetLineFairTen(ln) for ln in handles])
        anch.append([math.hypot(*backend.GetLineNodeTen(ln, 0)) for ln in handles])
        loads.append(list(f))

    fair, anch, loads = [], [], []
    sample()
    for t0, t1 in zip(times[:-1], times[1:]):
        inputs(t0)
        f = backend.Step(s, list(x), list(xd), t0, t1 - t0)
        sample()
    backend.Close(s)
    return np.array(times), np.array(fair), np.array(anch), np.array(loads)


def compile_c(src: Path, out: Path, include: Path, extra=()) -> Path:
    cc = os.environ.get("CC", "cc").split()
    cmd = [*cc, "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", f"-I{include}", str(src), "-o", str(out),
           *extra, "-ldl", "-lm"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise AssertionError(f"compiling {src.name} failed:\n{' '.join(cmd)}\n{proc.stderr}")
    return out
