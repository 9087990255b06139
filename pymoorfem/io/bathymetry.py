"""Bathymetry files: MoorDyn-C's ``SeafloorFile`` and MoorDyn-F's ``WtrDpth`` file, as data.

Both give the seabed on a rectilinear (x, y) grid; :class:`Bathymetry` stores the seabed *elevation*
z [m] (negative below the mean free surface). No physics here: the bilinear depth and normal are in
:mod:`pymoorfem.physics.seafloor`.

MoorDyn-C (``Seafloor.cpp``) reads ``nx ny``, the x ticks, the y ticks, then rows ``x y z``; each row is
snapped to the grid node at or below it, a node without a row keeps z = 0 and the values are parsed
as single precision. Here every node needs exactly one row on the grid (within 1e-6 of the axis span)
and values are read in double precision.

MoorDyn-F (``MoorDyn_IO.f90``, ``setupBathymetry``) takes ``WtrDpth`` as a number or, when the text
holds a letter other than ``e``/``E``, as a file name: a title line, ``nGridX n``, ``nGridY n``, the x
values, then one row ``y d(x1) … d(xn)`` per y with positive-down depths d.
"""
from __future__ import annotations

import logging
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pymoorfem.errors import InputError, InputFileError
from pymoorfem.io.options import is_bathymetry_file_name
from pymoorfem.io.water_kinematics import (
    frozen, increasing, index_on_axis, integer, number, numbers, read_lines, tokens,
)

_log = logging.getLogger(__name__)

__all__ = ["Bathymetry", "read_seafloor_file", "read_moordyn_f_bathymetry", "depth_or_bathymetry_file",
           "find_seafloor_file"]


@dataclass(frozen=True, eq=False)
class Bathymetry:
    """A seabed on a rectilinear grid: axes x (nx,), y (ny,) [m] and seabed elevation z (nx, ny) [m]
    (negative below the mean free surface; MoorDyn-F's positive-down depths are stored negated)."""

    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    path: str




def read_seafloor_file(path) -> Bathymetry:
    """MoorDyn-C's ``SeafloorFile``: ``nx ny``, the x ticks, the y ticks, then rows ``x y z`` (z the seabed
    elevation [m], negative) for every grid node."""
    lines = read_lines(path)
    if len(lines) < 4:
        raise InputError(f"the seafloor file needs at least 4 lines, found {len(lines)}", path, None, "nx ny")
    counts = tokens(lines[0])
    if len(counts) < 2:
        raise InputError(f"line 1 must hold 'nx ny', got {lines[0].strip()!r}", path, 1, "nx ny")
    nx, ny = (integer(t, path, 1, "nx ny") for t in counts[:2])
    axes = []
    for k, (name, n) in enumerate((("x", nx), ("y", ny))):
        values = numbers(tokens(lines[1 + k]), path, 2 + k, name)
        if len(values) != n or n < 1:
            raise InputError(f"expected {n} {name} ticks, got {len(values)}", path, 2 + k, name)
        axes.append(increasing(values, path, 2 + k, name))
    z = np.zeros((nx, ny))
    seen = np.zeros((nx, ny), dtype=np.int64)
    for number_, raw in enumerate(lines[3:], start=4):
        fields = tokens(raw)
        if not fields:
            continue
        if len(fields) != 3:
            raise InputError(f"a row must hold 'x y z', got {raw.strip()!r}", path, number_, "x y z")
        x, y, depth = numbers(fields, path, number_, "x y z")
        index = (index_on_axis(axes[0], x, path, number_, "x"), index_on_axis(axes[1], y, path, number_, "y"))
        if seen[index]:
            raise InputError(f"node ({x}, {y}) given twice (first at line {seen[index]})", path, number_, "x y")
        seen[index] = number_
        z[index] = depth
    missing = np.argwhere(seen == 0)
    if missing.size:
        i, j = missing[0]
        raise InputError(f"{len(missing)} seafloor nodes have no row, e.g. (x, y) = "
                         f"({axes[0][i]}, {axes[1][j]})", path, None, "x y z")
    return Bathymetry(axes[0], axes[1], frozen(z), str(path))




def read_moordyn_f_bathymetry(path) -> Bathymetry:
    """MoorDyn-F's bathymetry file (``WtrDpth`` given as a file name); depths (positive down) → z = −d."""
    lines = read_lines(path)
    counts = []
    for k, name in ((1, "nGridX"), (2, "nGridY")):
        fields = tokens(lines[k]) if k < len(lines) else []
        if len(fields) < 2:
            raise InputError(f"line {k + 1} must hold '{name} n'", path, k + 1, name)
        counts.append(integer(fields[1], path, k + 1, name))
    nx, ny = counts
    if nx < 1 or ny < 1 or len(lines) < 4 + ny:
        raise InputError(f"expected the x values and {ny} rows 'y d(x1) .. d(x{nx})' after line 3, found "
                         f"{max(len(lines) - 3, 0)} lines", path, None, "nGridX nGridY")
    x = numbers(tokens(lines[3]), path, 4, "x")
    if len(x) != nx:
        raise InputError(f"expected {nx} x values, got {len(x)}", path, 4, "x")
    y, depth = [], []
    for number_ in range(5, 5 + ny):
        values = numbers(tokens(lines[number_ - 1]), path, number_, "y depths")
        if len(values) != nx + 1:
            raise InputError(f"a row must hold y and {nx} depths, got {len(values)} values", path, number_,
                             "y depths")
        y.append(values[0])
        depth.append(values[1:])
    return Bathymetry(increasing(x, path, 4, "x"), increasing(y, path, 5, "y"),
                      frozen(-np.array(depth).T), str(path))


def depth_or_bathymetry_file(text: str, path=None, line: int | None = None) -> float | str | None:
    """MoorDyn-F's reading of ``WtrDpth``: None when empty, a depth [m] when the text holds no letter other
    than ``e``/``E``, otherwise the bathymetry file name."""
    text = text.strip().strip('"')
    if not text:
        return None
    if not is_bathymetry_file_name(text):
        return number(text, path, line, "WtrDpth")
    return text


def find_seafloor_file(text: str, input_path) -> Path:
    """The bathymetry file a ``SeafloorFile`` (or MoorDyn-F ``WtrDpth``) value names.

    MoorDyn opens the path as written (relative to the working directory); when no such file exists, the
    path relative to the input file's directory is tried, then (with a warning) the trailing parts of the
    path beside the input file (``Mooring/3D_seafloor/s.txt`` as ``3D_seafloor/s.txt``: a deck copied out
    of the folder its path was written for). InputFileError names the paths tried when none exists.
    """
    as_written = Path(text)
    beside_input = Path(input_path).parent / text
    for candidate in (as_written, beside_input):
        if candidate.is_file():
            return candidate
    parts = as_written.parts
    for k in range(1, len(parts)):
        candidate = Path(input_path).parent.joinpath(*parts[k:])
        if candidate.is_file():
            _log.warning("%s: seafloor file %r not found as written nor beside the input file; using %s",
                         input_path, text, candidate)
            return candidate
    raise InputFileError(f"seafloor file {text!r} not found (tried {os.path.abspath(as_written)} and "
                         f"{os.path.abspath(beside_input)})", input_path)
