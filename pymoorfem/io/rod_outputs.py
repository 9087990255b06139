"""Rod files in MoorDyn-C's layout: ``<base>_Rod<n>.out``.

MoorDyn-C (2.7.2) writes a rod file when the rod's RodOutputs flags hold any of ``pvUDctsd``: a header row
``Time Node0px Node0py Node0pz Node1px …``, a units row (``WriteUnits``), then one row per output time, in the
widths of the line files (time ``%10.4f``, values ``%20.7e``). Nodes are numbered 0…N along the rod from end A
(N = NumSegs; one node for a rod of zero length). Its columns, in this order whatever the flags' order:
``p`` the node positions ``Node<i>px…pz`` [m], ``v`` their velocities ``Node<i>vx…vz`` [m/s], ``U`` the water's
velocity at them ``Node<i>Ux…Uz`` [m/s] (current and waves). The flags ``D c t s d`` (drag, curvature,
tension, strain, its rate in a line file) add no column to a rod file in MoorDyn-C 2.7.2: with only those,
its rows hold the time alone (checked against the real moordyn, tests/io/test_rod_outputs_vs_moordyn.py).
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from .outputs import _data_row, _TableWriter

__all__ = ["ROD_FLAGS", "rod_file_wanted", "rod_columns", "RodOutputWriter"]

#: the flags that make columns, in MoorDyn's column order: name suffixes and units
ROD_FLAGS = {"p": (("px", "py", "pz"), "(m)"), "v": (("vx", "vy", "vz"), "(m/s)"),
             "U": (("Ux", "Uy", "Uz"), "(m/s)")}
_MOORDYN_FLAGS = "pvUDctsd"


def rod_file_wanted(flags: str) -> bool:
    """Whether MoorDyn-C creates ``<base>_Rod<n>.out`` for these RodOutputs flags."""
    return any(ch in _MOORDYN_FLAGS for ch in (flags or ""))


def rod_columns(flags: str, n_nodes: int) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(names, units) of the data columns (without Time) of a rod file with ``n_nodes`` nodes."""
    names, units = [], []
    for flag, (suffixes, unit) in ROD_FLAGS.items():
        if flag in (flags or ""):
            for i in range(int(n_nodes)):
                names += [f"Node{i}{s}" for s in suffixes]
                units += [unit] * 3
    return tuple(names), tuple(units)


class RodOutputWriter(_TableWriter):
    """Writer of ``<base>_Rod<n>.out``.

    Parameters
    ----------
    path : str or os.PathLike
    flags : str
        The RodOutputs field (``p``, ``v``, ``U`` make columns).
    n_nodes : int
        N + 1 (1 for a rod of zero length).
    write_units : bool
    dt_out : float
        ``dtOut`` [s] (0: every call writes).
    """

    def __init__(self, path, flags: str, n_nodes: int, *, write_units: bool = True, dt_out: float = 0.0):
        self.flags = "".join(f for f in ROD_FLAGS if f in (flags or ""))
        self.n_nodes = int(n_nodes)
        super().__init__(path, *rod_columns(self.flags, self.n_nodes), write_units, dt_out)

    def write(self, t: float, positions, velocities, water_velocities=None, dt: float | None = None) -> bool:
        """Append a row of the node ``positions`` [m], ``velocities`` [m/s] and ``water_velocities`` [m/s] (the
        water's at the nodes; read only with the flag U), each (n_nodes, 3), as the flags ask (if the dtOut
        throttle lets it through). Returns whether a row was written."""
        if not self._throttle.due(t, dt):
            return False
        values = (("p", positions), ("v", velocities), ("U", water_velocities))
        parts: Sequence[np.ndarray] = [np.asarray(a, float).reshape(self.n_nodes * 3)
                                       for f, a in values if f in self.flags]
        self._emit(_data_row(t, np.concatenate(parts) if parts else ()))
        return True
