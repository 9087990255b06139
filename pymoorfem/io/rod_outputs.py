"""Rod files in MoorDyn-C's layout: ``<base>_Rod<n>.out``.

MoorDyn-C (2.7.2) writes a rod file when the rod's RodOutputs flags hold any of ``pvUDctsd``: a header row
``Time Node0px Node0py Node0pz Node1px …``, a units row (``WriteUnits``), then one row per output time, in the
widths of the line files (time ``%10.4f``, values ``%20.7e``). Nodes are numbered 0…N along the rod from end A
(N = NumSegs; one node for a rod of zero length). Flags ``p`` (node positions [m]) and ``v`` (node velocities
[m/s]) are written here, in that order; the others (fluid velocity, drag, segment loads) are refused.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from ..errors import UnsupportedFeatureError
from .outputs import _data_row, _FileWriter, _header_row, _Throttle

__all__ = ["ROD_FLAGS", "rod_file_wanted", "rod_columns", "check_rod_flags", "RodOutputWriter"]

#: the flags pymoorfem writes, in MoorDyn's column order: name suffixes and units
ROD_FLAGS = {"p": (("px", "py", "pz"), "(m)"), "v": (("vx", "vy", "vz"), "(m/s)")}
_MOORDYN_FLAGS = "pvUDctsd"


def rod_file_wanted(flags: str) -> bool:
    """Whether MoorDyn-C creates ``<base>_Rod<n>.out`` for these RodOutputs flags."""
    return any(ch in _MOORDYN_FLAGS for ch in (flags or ""))


def check_rod_flags(flags: str, path, line, rod_id: int) -> None:
    """UnsupportedFeatureError for a RodOutputs flag MoorDyn writes and pymoorfem does not."""
    for ch in flags or "":
        if ch in _MOORDYN_FLAGS and ch not in ROD_FLAGS:
            raise UnsupportedFeatureError(f"rod output flag '{ch}'", path, line, "RodOutputs",
                                          f"rod {rod_id}: only p (positions) and v (velocities) are written")


def rod_columns(flags: str, n_nodes: int) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(names, units) of the data columns (without Time) of a rod file with ``n_nodes`` nodes."""
    names, units = [], []
    for flag, (suffixes, unit) in ROD_FLAGS.items():
        if flag in (flags or ""):
            for i in range(int(n_nodes)):
                names += [f"Node{i}{s}" for s in suffixes]
                units += [unit] * 3
    return tuple(names), tuple(units)


class RodOutputWriter(_FileWriter):
    """Writer of ``<base>_Rod<n>.out``.

    Parameters
    ----------
    path : str or os.PathLike
    flags : str
        The RodOutputs field (``p``, ``v``).
    n_nodes : int
        N + 1 (1 for a rod of zero length).
    write_units : bool
    dt_out : float
        ``dtOut`` [s] (0: every call writes).
    """

    def __init__(self, path, flags: str, n_nodes: int, *, write_units: bool = True, dt_out: float = 0.0):
        self.flags = "".join(f for f in ROD_FLAGS if f in (flags or ""))
        self.n_nodes = int(n_nodes)
        self._throttle = _Throttle(dt_out)
        names, units = rod_columns(self.flags, self.n_nodes)
        super().__init__(path)
        self._emit(_header_row("Time", names))
        if write_units:
            self._emit(_header_row("(s)", units))

    def write(self, t: float, positions, velocities, dt: float | None = None) -> bool:
        """Append a row of the node ``positions`` [m] and ``velocities`` [m/s], each (n_nodes, 3), as the flags
        ask (if the dtOut throttle lets it through). Returns whether a row was written."""
        parts: Sequence[np.ndarray] = [np.asarray(a, float).reshape(self.n_nodes * 3)
                                       for f, a in (("p", positions), ("v", velocities)) if f in self.flags]
        if not self._throttle.due(t, dt):
            return False
        self._emit(_data_row(t, np.concatenate(parts) if parts else ()))
        return True
