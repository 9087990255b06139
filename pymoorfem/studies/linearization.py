"""``pymoorfem linearize``: the coupled stiffness of a MoorDyn input at its static equilibrium (or about
another coupled state), and optionally its damping and mass, its natural modes and a state-space export.

:func:`linearize_file` does the work and returns plain data; :func:`format_matrix` prints a matrix with
its DOF names. The JSON of the command is ``{"dofs": [...], "x": [...], "K": [[...]]}`` in MoorDyn's
coupled order, in N/m, N/rad, N·m/m, N·m/rad, with extra keys when asked for (``C``, ``M``, ``f``,
``modes_hz``, ``state_space``).
"""
from __future__ import annotations

import logging

import numpy as np

from ..errors import ParameterError
from ..system.linear_dynamics import LinearModel
from ..system.linearize import Condensation
from ..system.system import System

__all__ = ["linearize_file", "format_matrix", "parse_state", "STAGES"]

#: the stages :func:`linearize_file` reports
STAGES = ("building the system", "static equilibrium", "condensing the tangent", "modes and state space")

log = logging.getLogger(__name__)


def parse_state(text: str, n: int, names) -> np.ndarray:
    """``x1,x2,...`` → the coupled state (n values [m, rad]); raises ParameterError naming the DOFs."""
    try:
        values = np.array([float(v) for v in text.replace(" ", "").split(",") if v != ""])
    except ValueError:
        raise ParameterError("--at", text, f"{n} comma-separated numbers ({', '.join(names)})") from None
    if values.size != n:
        raise ParameterError("--at", text, f"{n} comma-separated numbers ({', '.join(names)})")
    return values


def linearize_file(path, at: str | None = None, platform=None, dynamic: bool = False, modes: int = 0,
                   state_space_file=None, progress=None) -> dict:
    """Create the system of ``path``, solve its statics at the file's coupled state (or at ``at``) and
    linearise there.

    Parameters
    ----------
    path : str
        MoorDyn input file.
    at : str, optional
        ``x1,x2,...``: the coupled state to linearise about [m, rad].
    platform : (3,) or None
        Condense onto one rigid platform through the coupled points, about this reference point [m].
    dynamic : bool
        Also C = −∂f/∂ẋ and M = −∂f/∂ẍ.
    modes : int
        Also the ``modes`` lowest natural frequencies of the system with its coupled DOFs held [Hz].
    state_space_file : str, optional
        Write the state-space model (A, B, C, D and the names) to this ``.npz`` file.
    progress : :class:`pymoorfem.studies.driver.Stages`, optional
        Told when each stage is done (build, statics, condensation, modes and state space).
    """
    advance = progress.advance if progress is not None else (lambda: None)
    system = System.from_file(path)
    advance()
    x = system.file_coupled_state()
    if at:
        x = parse_state(at, system.n_coupled_dof, system.coupled.names)
    log.info("%s: static equilibrium at %s", path, x)
    system.init(x)
    advance()
    condensation = Condensation(system, platform)
    cm = condensation.matrices()
    advance()
    result = {"dofs": cm.dofs, "x": cm.x.tolist(), "K": cm.K.tolist()}
    if dynamic:
        result.update(C=cm.C.tolist(), M=cm.M.tolist(), f=cm.f.tolist())
    if modes or state_space_file:
        model = LinearModel(system, platform)
        if modes:
            result["modes_hz"] = model.modes(modes).frequencies_hz.tolist()
        if state_space_file:
            ss = model.state_space()
            np.savez(state_space_file, A=ss.A, B=ss.B, C=ss.C, D=ss.D, inputs=np.array(ss.inputs),
                     outputs=np.array(ss.outputs))
            result["state_space"] = {"file": str(state_space_file), "states": int(ss.A.shape[0]),
                                     "inputs": len(ss.inputs), "outputs": len(ss.outputs)}
    advance()
    return result


def format_matrix(name: str, dofs, matrix, unit: str) -> str:
    """A matrix as a table with its DOF names on both sides."""
    width = max(12, max(len(d) for d in dofs) + 1)
    head = f"{name} [{unit}]\n" + " " * width + "".join(f"{d:>{width}}" for d in dofs)
    rows = [f"{d:<{width}}" + "".join(f"{v:>{width}.5g}" for v in row) for d, row in zip(dofs, matrix)]
    return "\n".join([head] + rows)
