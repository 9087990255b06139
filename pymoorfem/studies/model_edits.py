"""Edits of a parsed MoorDyn file for load cases: options overridden, a line removed (the damaged case).

Both return a new :class:`~pymoorfem.io.model.Model` (the parsed file is frozen and is not touched), as if
the file had said so, so the system is built from it exactly as from a file.

Options
-------
:func:`with_options` sets any option of the table :data:`pymoorfem.io.options.OPTIONS`: a ``pmf_`` option
through :func:`pymoorfem.system.build.with_option`, a MoorDyn option by replacing its value in the Model's
options (:func:`with_moordyn_option`); where the reader derives data from an option (``Currents`` 1 or 3
loads ``current_profile.txt`` beside the file) the data is derived again.

The damaged case
----------------
:func:`without_lines` removes lines by ID, then whatever the removal leaves dangling:

* every group of remaining lines joined by free points that no longer reaches a support (a fixed,
  coupled or body point, or a rod end), which would float free;
* every point that was attached to a removed line and is attached to no remaining line (the anchor and
  the fairlead of a broken single-segment line).

Bodies and rods are kept. The remaining points and lines are renumbered 1, 2, … in file order, as MoorDyn
requires; :class:`LineRemoval` keeps the original IDs of the remaining lines and, for a host that keeps
driving the intact system's coupled DOFs, which of them the damaged system still has
(:attr:`LineRemoval.coupled_index`). Removing every line is an :class:`~pymoorfem.errors.InputError`.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

import numpy as np

from ..errors import InputError
from ..io.water_inputs import WATER_OPTIONS, read_water_inputs, steady_current_profile
from ..io.model import AttachmentKind, Model, OutputObject, PointKind
from ..io.options import lookup
from ..system.build import replace_given_option, with_option
from ..system.dofmap import CoupledKind, CoupledLayout

__all__ = ["with_moordyn_option", "with_options", "LineRemoval", "without_lines", "referenced_files"]

#: point kinds that hold a line end in place (a free point moves with the lines)
_SUPPORTS = (PointKind.FIXED, PointKind.COUPLED, PointKind.BODY, PointKind.TURBINE)


def with_moordyn_option(model: Model, name: str, value, text: str | None = None) -> Model:
    """``model`` as if its file set the MoorDyn option ``name`` (any spelling) to ``value``.

    ``value`` must already be converted and checked (:func:`pymoorfem.io.options.parse_option_value`);
    ``text`` is the value as written (default ``str(value)``). The water and seabed files are read again
    when an option that names them changes (``WaveKin``, ``Currents``, ``SeafloorFile``, ``WaterKin``,
    ``WtrDpth``). ``pmf_`` options go through :func:`pymoorfem.system.build.with_option`.
    """
    spec = lookup(name)
    if spec is None or spec.name.startswith("pmf_"):
        raise KeyError(f"{name!r} is not a MoorDyn option")
    model = replace_given_option(model, spec, value, text)
    if spec.name in WATER_OPTIONS:
        water = read_water_inputs(model.options, Path(model.path).parent, model.path)
        model = dataclasses.replace(model, current_profile=steady_current_profile(water), water=water)
    return model


def with_options(model: Model, settings: Iterable[tuple[str, object]]) -> Model:
    """``model`` with every ``(name, value)`` of ``settings`` set (values converted and checked)."""
    for name, value in settings:
        spec = lookup(name)
        if spec is not None and spec.name.startswith("pmf_"):
            model = with_option(model, spec.name, value)
        else:
            model = with_moordyn_option(model, name, value)
    return model


def referenced_files(model: Model) -> list[str]:
    """The files besides the input file that ``model`` was read from: curve tables, Syrope configuration
    files, and the water and seabed files (absolute paths, sorted, no repeats)."""
    files = set()
    for lt in model.line_types:
        for curve in (lt.ea.curve, lt.ba.curve, lt.ei.curve):
            if curve is not None and curve.path:
                files.add(curve.path)
        if lt.ea.syrope_file:
            files.add(lt.ea.syrope_file)
    water = model.water
    if water is not None:
        kin = water.files
        for data in (kin.grid, kin.elevation, kin.frequencies, kin.steady_current, kin.dynamic_current,
                     kin.current_4d, water.waterkin, water.bathymetry):
            if data is not None:
                files.add(str(Path(data.path).resolve()))
    return sorted(files)


@dataclass(frozen=True)
class LineRemoval:
    """The damaged system and how it maps onto the intact one.

    Attributes
    ----------
    model : Model
        The system without the removed lines and points, renumbered.
    line_ids : tuple of int
        Original ID of each remaining line (``line_ids[i]`` is the line now numbered i + 1).
    removed_lines : tuple of int
        Original IDs of the lines removed: those asked for and those left floating free.
    removed_points : tuple of int
        Original IDs of the points removed.
    coupled_index : numpy.ndarray of int
        For each coupled DOF of the damaged system, its index in the intact system's coupled vector.
    """

    model: Model
    line_ids: tuple[int, ...]
    removed_lines: tuple[int, ...]
    removed_points: tuple[int, ...]
    coupled_index: np.ndarray


def _end_node(end) -> tuple:
    return ("point", end.id) if end.kind is AttachmentKind.POINT else ("rod", end.id, end.rod_end)


def _is_support(model: Model, node: tuple) -> bool:
    return node[0] == "rod" or model.point(node[1]).kind in _SUPPORTS


def _supported_lines(model: Model, lines: list) -> list:
    """The lines of ``lines`` whose group (lines joined through their end points) reaches a support."""
    parent: dict = {}

    def root(n):
        while parent.setdefault(n, n) != n:
            n = parent[n]
        return n

    for ln in lines:
        parent[root(_end_node(ln.end_a))] = root(_end_node(ln.end_b))
    held = {root(n) for n in list(parent) if _is_support(model, n)}
    return [ln for ln in lines if root(_end_node(ln.end_a)) in held]


def _check_ids(model: Model, line_ids) -> set[int]:
    ids = set()
    for i in line_ids:
        if not (isinstance(i, (int, np.integer)) and 1 <= i <= len(model.lines)):
            raise InputError(f"line {i!r} does not exist: {Path(model.path).name} has lines 1..{len(model.lines)}",
                             field="remove_line")
        ids.add(int(i))
    return ids


def without_lines(model: Model, line_ids: Iterable[int]) -> LineRemoval:
    """``model`` without the lines ``line_ids`` (IDs of the file) and whatever then dangles.

    Raises
    ------
    InputError
        An ID that is not a line of the file, or a removal that leaves no line.
    """
    ids = _check_ids(model, line_ids)
    layout = CoupledLayout.from_model(model)
    if not ids:
        return LineRemoval(model, tuple(ln.id for ln in model.lines), (), (), np.arange(layout.n_dof))
    others = [ln for ln in model.lines if ln.id not in ids]
    kept = _supported_lines(model, others)
    if not kept:
        why = f" (lines {', '.join(str(ln.id) for ln in others)} would float free)" if others else ""
        raise InputError(f"removing line(s) {', '.join(map(str, sorted(ids)))} of {Path(model.path).name} leaves "
                         f"no line{why}", field="remove_line")
    kept_ids = {ln.id for ln in kept}
    used = {e.id for ln in model.lines for e in (ln.end_a, ln.end_b) if e.kind is AttachmentKind.POINT}
    still = {e.id for ln in kept for e in (ln.end_a, ln.end_b) if e.kind is AttachmentKind.POINT}
    points = [p for p in model.points if p.id in still or p.id not in used]
    point_id = {p.id: k for k, p in enumerate(points, start=1)}
    line_id = {ln.id: k for k, ln in enumerate(kept, start=1)}
    damaged = _renumbered(model, points, kept, point_id, line_id)
    return LineRemoval(damaged, tuple(ln.id for ln in kept),
                       tuple(ln.id for ln in model.lines if ln.id not in kept_ids),
                       tuple(p.id for p in model.points if p.id not in point_id),
                       _coupled_index(layout, CoupledLayout.from_model(damaged), point_id))


def _renumbered(model: Model, points, lines, point_id: dict, line_id: dict) -> Model:
    def end(a):
        return dataclasses.replace(a, id=point_id[a.id]) if a.kind is AttachmentKind.POINT else a

    def channel_kept(c):
        return ((c.object_kind is not OutputObject.LINE or c.object_id in line_id)
                and (c.object_kind is not OutputObject.POINT or c.object_id in point_id))

    def channel(c):
        ids = {OutputObject.LINE: line_id, OutputObject.POINT: point_id}.get(c.object_kind)
        return c if ids is None else dataclasses.replace(c, object_id=ids[c.object_id])

    failures = tuple(dataclasses.replace(f, attachment=end(f.attachment),
                                         line_ids=tuple(line_id[i] for i in f.line_ids))
                     for f in model.failures
                     if all(i in line_id for i in f.line_ids)
                     and (f.attachment.kind is not AttachmentKind.POINT or f.attachment.id in point_id))
    syrope = tuple(dataclasses.replace(s, line_ids=tuple(line_id[i] for i in s.line_ids if i in line_id))
                   for s in model.syrope_ic if any(i in line_id for i in s.line_ids))
    return dataclasses.replace(
        model,
        points=tuple(dataclasses.replace(p, id=point_id[p.id]) for p in points),
        lines=tuple(dataclasses.replace(ln, id=line_id[ln.id], end_a=end(ln.end_a), end_b=end(ln.end_b))
                    for ln in lines),
        failures=failures, syrope_ic=syrope,
        outputs=tuple(channel(c) for c in model.outputs if channel_kept(c)))


def _coupled_index(intact: CoupledLayout, damaged: CoupledLayout, point_id: dict) -> np.ndarray:
    original_point = {new: old for old, new in point_id.items()}
    where = {(o.kind, o.id): o for o in intact.objects}
    index = []
    for o in damaged.objects:
        old = where[(o.kind, original_point[o.id] if o.kind is CoupledKind.POINT else o.id)]
        index.extend(range(old.offset, old.offset + o.size))
    return np.array(index, dtype=np.int64)
