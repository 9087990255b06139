"""What a run can show besides its output files: VTK frames every N steps and a picture of the lines.

Both are observers ``(system, step, t)`` for :func:`pymoorfem.studies.driver.run_driver` and
:func:`pymoorfem.studies.driver_run.run_driver_file`:

* :class:`VtkFrames` writes ``DIR/<base>_<step>.vtm`` (MoorDyn's ``SaveVTK`` layout,
  :mod:`pymoorfem.facade.vtk`) every N steps and, on :meth:`VtkFrames.close`, ``DIR/<base>.pvd``: the
  frames with their times, which ParaView opens as one animated dataset.
* :class:`ShapeRecorder` keeps the lines' node positions and tensions every N steps; :meth:`plot` draws
  the shapes (x–z view, coloured by tension) and each line's fairlead tension over time (matplotlib).
"""
from __future__ import annotations

import logging
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from ..facade.vtk import system_vtk_blocks
from ..io.vtk import write_vtm

__all__ = ["VtkFrames", "ShapeRecorder"]

log = logging.getLogger(__name__)


class VtkFrames:
    """Write a VTK multiblock frame of the system every ``every`` steps into ``directory``."""

    def __init__(self, directory, base: str, every: int = 1):
        if int(every) < 1:
            raise ValueError(f"--vtk-every must be at least 1, got {every}")
        self.directory = Path(directory)
        self.base = base
        self.every = int(every)
        self.frames: list[tuple[float, Path]] = []

    def __call__(self, system, step: int, t: float):
        if step % self.every:
            return
        path = write_vtm(self.directory / f"{self.base}_{step:07d}.vtm", system_vtk_blocks(system))
        self.frames.append((float(t), path))

    def close(self) -> Path:
        """Write the ``.pvd`` time collection of the frames; returns its path."""
        rows = "".join(f'    <DataSet timestep="{t!r}" part="0" file={quoteattr(p.name)}/>\n' for t, p in self.frames)
        pvd = self.directory / f"{self.base}.pvd"
        self.directory.mkdir(parents=True, exist_ok=True)
        pvd.write_text('<?xml version="1.0"?>\n<VTKFile type="Collection" version="1.0">\n  <Collection>\n'
                       + rows + "  </Collection>\n</VTKFile>\n")
        return pvd


class ShapeRecorder:
    """Node positions [m] and node tension magnitudes [N] of every line, every ``every`` steps."""

    def __init__(self, every: int = 1):
        self.every = max(int(every), 1)
        self.times: list[float] = []
        self.shapes: list[list[np.ndarray]] = []
        self.tensions: list[list[np.ndarray]] = []

    def __call__(self, system, step: int, t: float):
        if step % self.every:
            return
        self.times.append(float(t))
        self.shapes.append([system.line_positions(i) for i in range(len(system.lines))])
        self.tensions.append([np.linalg.norm(system.line_node_tensions(i), axis=1) for i in range(len(system.lines))])

    def plot(self, path, title: str = "") -> Path | None:
        """Draw the shapes and the fairlead tensions into ``path`` (PNG); None without matplotlib."""
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
            from matplotlib.collections import LineCollection
        except ImportError:
            log.warning("matplotlib is not installed: no plot (pip install 'pymoorfem[plot]')")
            return None
        if not self.times:
            return None
        fig, (ax_shape, ax_t) = plt.subplots(1, 2, figsize=(13, 5))
        t_all = np.concatenate([np.concatenate(ts) for ts in self.tensions])
        norm = plt.Normalize(t_all.min(), t_all.max())
        picks = np.unique(np.linspace(0, len(self.times) - 1, min(6, len(self.times))).astype(int))
        for k in picks:
            for r, ten in zip(self.shapes[k], self.tensions[k]):
                seg = np.stack([r[:-1, [0, 2]], r[1:, [0, 2]]], axis=1)
                lc = LineCollection(seg, cmap="viridis", norm=norm, alpha=0.3 + 0.7 * (k == picks[-1]))
                lc.set_array(0.5 * (ten[:-1] + ten[1:]))
                ax_shape.add_collection(lc)
        ax_shape.autoscale()
        ax_shape.set_xlabel("x [m]")
        ax_shape.set_ylabel("z [m]")
        ax_shape.set_title("line shapes (x-z), coloured by tension")
        fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap="viridis"), ax=ax_shape, label="tension [N]")
        for i in range(len(self.shapes[0])):
            ax_t.plot(self.times, [ts[i][-1] for ts in self.tensions], label=f"line {i + 1}")
        ax_t.set_xlabel("time [s]")
        ax_t.set_ylabel("fairlead tension [N]")
        ax_t.legend()
        fig.suptitle(title)
        fig.tight_layout()
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        return path
