"""VTK XML files: polygonal data (``.vtp``) and multiblock collections (``.vtm``), written as text.

The layout is the one ParaView and VTK's ``vtkXMLPolyDataReader`` / ``vtkXMLMultiBlockDataReader`` read:
a ``.vtp`` holds points, vertex or polyline cells and named point and cell arrays; a ``.vtm`` lists
``.vtp`` files (relative paths) as the blocks of one dataset, the way ``vtkXMLMultiBlockDataWriter``
lays them out: ``NAME.vtm`` beside a folder ``NAME/`` holding ``NAME_<k>.vtp``.

This module knows no mooring physics: :class:`PolyData` is arrays in, a file out.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from ..errors import ParameterError

__all__ = ["PolyData", "write_vtp", "write_vtm"]


@dataclass
class PolyData:
    """Points with either vertex cells (one per point) or two-point line cells (i, i + 1).

    Attributes
    ----------
    points : (n, 3) array [m]
    lines : bool
        True: the points are joined by n − 1 two-point line cells; False: one vertex cell per point.
    point_data, cell_data : dict of name → array
        (n, k) or (n,) per point; (n_cells, k) or (n_cells,) per cell.
    active_scalars, active_vectors : str or None
        Names of the arrays a viewer shows by default (cell scalars, point vectors).
    """

    points: np.ndarray
    lines: bool
    point_data: dict = field(default_factory=dict)
    cell_data: dict = field(default_factory=dict)
    active_scalars: str | None = None
    active_vectors: str | None = None

    @property
    def n_cells(self) -> int:
        n = len(self.points)
        return max(n - 1, 0) if self.lines else n


def _numbers(values) -> str:
    flat = np.asarray(values, dtype=float).ravel()
    return " ".join(repr(float(v)) for v in flat)


def _array_xml(name: str, values, n_tuples: int, what: str) -> str:
    a = np.asarray(values, dtype=float)
    if a.shape[0] != n_tuples:
        raise ParameterError(name, a.shape, f"{n_tuples} {what} values")
    components = 1 if a.ndim == 1 else int(np.prod(a.shape[1:]))
    return (f'        <DataArray type="Float64" Name={quoteattr(name)} NumberOfComponents="{components}" '
            f'format="ascii">\n          {_numbers(a)}\n        </DataArray>\n')


def _data_block(tag: str, arrays: dict, n: int, what: str, scalars=None, vectors=None) -> str:
    attrs = "".join(f' {k}={quoteattr(v)}' for k, v in (("Scalars", scalars), ("Vectors", vectors)) if v)
    body = "".join(_array_xml(name, values, n, what) for name, values in arrays.items())
    return f"      <{tag}{attrs}>\n{body}      </{tag}>\n"


def write_vtp(path, data: PolyData) -> Path:
    """Write ``data`` as a VTK XML PolyData file (ascii); returns the path."""
    path = Path(path)
    pts = np.asarray(data.points, dtype=float).reshape(-1, 3)
    n, nc = len(pts), data.n_cells
    if data.lines:
        conn = np.column_stack([np.arange(nc), np.arange(1, nc + 1)]).ravel()
        offsets = 2 * np.arange(1, nc + 1)
        kind = "Lines"
    else:
        conn, offsets, kind = np.arange(n), np.arange(1, n + 1), "Verts"
    counts = {"Verts": nc if kind == "Verts" else 0, "Lines": nc if kind == "Lines" else 0}
    text = ['<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" '
            'header_type="UInt64">\n  <PolyData>\n',
            f'    <Piece NumberOfPoints="{n}" NumberOfVerts="{counts["Verts"]}" NumberOfLines="{counts["Lines"]}" '
            'NumberOfStrips="0" NumberOfPolys="0">\n',
            _data_block("PointData", data.point_data, n, "point", vectors=data.active_vectors),
            _data_block("CellData", data.cell_data, nc, "cell", scalars=data.active_scalars),
            f'      <Points>\n        <DataArray type="Float64" NumberOfComponents="3" format="ascii">\n'
            f'          {_numbers(pts)}\n        </DataArray>\n      </Points>\n',
            f'      <{kind}>\n'
            f'        <DataArray type="Int64" Name="connectivity" format="ascii">\n'
            f'          {" ".join(map(str, conn))}\n        </DataArray>\n'
            f'        <DataArray type="Int64" Name="offsets" format="ascii">\n'
            f'          {" ".join(map(str, offsets))}\n        </DataArray>\n      </{kind}>\n',
            "    </Piece>\n  </PolyData>\n</VTKFile>\n"]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("".join(text))
    return path


def write_vtm(path, blocks) -> Path:
    """Write a multiblock file ``NAME.vtm`` whose blocks are ``blocks`` (a sequence of (name,
    :class:`PolyData`)), each in ``NAME/NAME_<k>.vtp`` beside it; returns the ``.vtm`` path."""
    path = Path(path)
    if path.suffix.lower() != ".vtm":
        path = path.with_suffix(".vtm")
    folder = path.with_suffix("")
    entries = []
    for k, (name, data) in enumerate(blocks):
        piece = write_vtp(folder / f"{folder.name}_{k}.vtp", data)
        rel = os.path.relpath(piece, path.parent).replace(os.sep, "/")
        entries.append(f'    <DataSet index="{k}" name={quoteattr(name)} file={quoteattr(rel)}/>\n')
    path.write_text('<?xml version="1.0"?>\n<VTKFile type="vtkMultiBlockDataSet" version="1.0" '
                    'byte_order="LittleEndian" header_type="UInt64">\n  <vtkMultiBlockDataSet>\n'
                    + "".join(entries) + "  </vtkMultiBlockDataSet>\n</VTKFile>\n")
    return path
