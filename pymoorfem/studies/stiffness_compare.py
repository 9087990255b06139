"""The platform stiffness of a MoorDyn input three ways: pymoorfem's exact condensed tangent, MoorPy's
analytic catenary stiffness, and central differences of the real MoorDyn's static solve.

All three are the 6×6 K = −∂F/∂x of the total mooring force and moment about the platform's reference
point (at the origin in the undisplaced position, OpenFAST's convention) with respect to the platform's surge, sway, heave, roll, pitch, yaw, the coupled
points moving rigidly with it:

* pymoorfem: :func:`pymoorfem.system.linearize.coupled_matrices` with ``platform_reference=(0, 0, 0)``;
* MoorPy (an approximation: quasi-static elastic catenaries, a frictionless rigid seabed): a coupled body
  at the origin holding the file's coupled points, ``Body.getStiffnessA(lines_only=True)``;
* MoorDyn: ``Init`` (its static solve, to a tightened ``threshIC``) at x ± h for each DOF, the forces of the
  coupled points and their moments about the platform's reference point differenced.

:func:`compare_platform_stiffness` returns the matrices and the relative differences of the diagonal.
"""
from __future__ import annotations

import contextlib
import io
import logging
import os
import re
import tempfile
from pathlib import Path

import numpy as np

from ..physics.rigid import rotation
from ..system.linearize import coupled_matrices
from ..system.system import System

__all__ = ["pymoorfem_platform_stiffness", "moorpy_platform_stiffness", "moordyn_platform_stiffness",
           "compare_platform_stiffness"]

log = logging.getLogger(__name__)


def pymoorfem_platform_stiffness(path, options=()) -> np.ndarray:
    """pymoorfem's exact 6×6 platform stiffness at the static equilibrium [N/m, N/rad, N·m/m, N·m/rad]."""
    from ..system.build import with_option
    system = System.from_file(path)
    if options:
        model = system.model
        for name, value in options:
            model = with_option(model, name, value)
        system = System.from_model(model)
    system.init(system.file_coupled_state())
    return coupled_matrices(system, platform_reference=(0.0, 0.0, 0.0)).K


def moorpy_platform_stiffness(path, depth: float) -> np.ndarray:
    """MoorPy's analytic 6×6 stiffness of the coupled points held by one body at the origin."""
    import moorpy as mp
    with contextlib.redirect_stdout(io.StringIO()):
        ms = mp.System(file=str(path), depth=depth)
        body = ms.addBody(-1, np.zeros(6))
        for p in ms.pointList:
            if p.type == -1:
                p.type = 1
                body.attachPoint(p.number, np.array(p.r, dtype=float))
        ms.initialize()
        ms.solveEquilibrium()
        return np.array(body.getStiffnessA(lines_only=True))


@contextlib.contextmanager
def _quiet_fd(fd: int = 1):
    """Silence a file descriptor (MoorDyn's C++ writes its banner to stdout)."""
    saved = os.dup(fd)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), fd)
        yield
    finally:
        os.dup2(saved, fd)
        os.close(saved)


def _moordyn_platform_force(md, path, offsets, pose) -> np.ndarray:
    """Force, and moment about the platform's reference point, of the coupled points of the real MoorDyn
    with the platform at ``pose``."""
    R = rotation(pose[3:])
    arms = [R @ r for r in offsets]
    x = np.concatenate([pose[:3] + a for a in arms])
    with _quiet_fd():
        system = md.Create(str(path))
        md.Init(system, x.tolist(), [0.0] * x.size)
        f = np.array(md.Step(system, x.tolist(), [0.0] * x.size, 0.0, 0.0)).reshape(-1, 3)
        md.Close(system)
    return np.concatenate([f.sum(axis=0), sum(np.cross(a, fi) for a, fi in zip(arms, f))])


def moordyn_platform_stiffness(path, h_translation: float = 1.0, h_rotation: float = 0.01,
                               thresh_ic: float = 1e-5) -> np.ndarray:
    """Central differences of the real MoorDyn's static solve [N/m, …], on a copy of the input whose
    ``threshIC`` is tightened to ``thresh_ic`` (MoorDyn's default stops its relaxation far from the
    equilibrium for a difference quotient) and whose TmaxIC is at least 200 s."""
    import moordyn as md
    s = System.from_file(path)
    offsets = [np.asarray(s.points[o.index].position, float) for o in s.coupled.objects]
    with tempfile.TemporaryDirectory(prefix="pmf-md-fd-") as tmp:
        copy = Path(tmp) / Path(path).name
        copy.write_text(_with_ic_options(Path(path).read_text(), thresh_ic))
        K = np.zeros((6, 6))
        for j in range(6):
            h = h_translation if j < 3 else h_rotation
            e = np.zeros(6)
            e[j] = h
            K[:, j] = -(_moordyn_platform_force(md, copy, offsets, e)
                        - _moordyn_platform_force(md, copy, offsets, -e)) / (2 * h)
    return K


def _with_ic_options(text: str, thresh_ic: float) -> str:
    """The input text with ``threshIC`` and ``TmaxIC`` replaced (or added before the OUTPUTS section)."""
    lines = [l for l in text.splitlines() if not re.match(r"\s*\S+\s+(threshIC|TmaxIC)\b", l, re.I)]
    at = next(i for i, l in enumerate(lines) if re.match(r"\s*-+.*OUTPUT", l, re.I))
    return "\n".join(lines[:at] + [f"{thresh_ic:g} threshIC", "200 TmaxIC"] + lines[at:]) + "\n"


def compare_platform_stiffness(path, depth: float, with_moordyn: bool = True, options=()) -> dict:
    """The three 6×6 matrices and the relative differences of their diagonals from pymoorfem's."""
    ours = pymoorfem_platform_stiffness(path, options)
    out = {"pymoorfem": ours, "moorpy": moorpy_platform_stiffness(path, depth)}
    if with_moordyn:
        out["moordyn_fd"] = moordyn_platform_stiffness(path)
    diag = np.diag(ours)
    out["diagonal_difference"] = {k: (np.diag(v) - diag) / diag for k, v in out.items() if k != "pymoorfem"}
    return out
