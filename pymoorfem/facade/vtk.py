"""MoorDyn's VTK output over pymoorfem's system: ``SaveVTK`` (a ``.vtm`` of every body, point and line) and
the per-object ``SaveLineVTK``, ``SavePointVTK``, ``SaveBodyVTK``, ``SaveRodVTK`` (a ``.vtp`` each).

The arrays are MoorDyn's (``Line::getVTK``, ``Point::getVTK``; :mod:`pymoorfem.io.vtk` writes them):

* a line: its nodes 0…N joined by N segment cells; per node ``rd`` (velocity [m/s]), ``Kurv`` (curvature,
  0: no bending model), ``M`` (the node lump's mass with added mass, 9 values [kg]), ``Fnet`` (the node
  force of ``GetLineNodeForce`` [N]), ``Drag`` [N], ``U`` (the current [m/s]); per segment ``lstr`` (its
  stretched length, node to node [m]), ``ldstr`` (its rate [m/s]), ``V`` (its volume π d²/4 · l [m³]),
  ``T`` (the segment's axial force vector [N]) and ``F`` (the submerged fraction, 1);
* a point: one vertex with ``rd``, ``M`` and ``Fnet``;
* a body: one vertex at its reference point with ``rd`` (the six rates) and ``Fnet`` (force and moment).

* a rod: its nodes 0…N joined by N segment cells, with ``rd`` per node.

The blocks of ``SaveVTK`` come in MoorDyn's order: bodies, rods, points, lines.
"""
from __future__ import annotations

import numpy as np

from ..io.vtk import PolyData, write_vtm, write_vtp
from .core import (ERRCODE_INVALID_OUTPUT_FILE, ERRCODE_INVALID_VALUE, ERRCODE_SUCCESS, MoorDynError, _Body, _Line, _Point,
                   _Rod, _fail, _guard, _instance)

__all__ = ["SaveVTK", "SaveLineVTK", "SavePointVTK", "SaveBodyVTK", "SaveRodVTK", "line_vtk", "point_vtk", "body_vtk",
           "rod_vtk",
           "system_vtk_blocks"]


def line_vtk(system, i: int) -> PolyData:
    """The VTK polyline of line index ``i`` (see the module docstring)."""
    sl = system.lines[i]
    r, rd = system.line_positions(i), system.line_velocities(i)
    chords = np.diff(r, axis=0)
    lstr = np.linalg.norm(chords, axis=1)
    ldstr = np.einsum("ij,ij->i", chords, np.diff(rd, axis=0)) / np.where(lstr > 0, lstr, 1.0)
    d = sl.cable.section.diameter
    return PolyData(r, True,
                    point_data={"rd": rd, "Kurv": np.zeros(len(r)),
                                "M": system.line_node_masses(i).reshape(len(r), 9),
                                "Fnet": system.line_node_forces(i), "Drag": system.line_node_drag(i),
                                "U": system.environment.current.at(r[:, 2])},
                    cell_data={"lstr": lstr, "ldstr": ldstr, "V": 0.25 * np.pi * d * d * lstr,
                               "T": system.line_segment_tensions(i), "F": np.ones(len(lstr))},
                    active_scalars="ldstr", active_vectors="Fnet")


def point_vtk(system, i: int) -> PolyData:
    p = system.points[i]
    m = p.inertia(system.environment) * np.eye(3)
    return PolyData(np.asarray(p.position, float).reshape(1, 3), False,
                    point_data={"rd": np.reshape(p.velocity, (1, 3)), "M": m.reshape(1, 9),
                                "Fnet": np.reshape(p.net_force, (1, 3))}, active_vectors="Fnet")


def body_vtk(system, i: int) -> PolyData:
    b = system.bodies[i]
    return PolyData(np.asarray(b.pose[:3], float).reshape(1, 3), False,
                    point_data={"rd": np.reshape(b.rates, (1, 6)), "Fnet": np.reshape(b.force, (1, 6))})


def rod_vtk(system, i: int) -> PolyData:
    """A rod: its nodes 0…N joined by N segments (one vertex for a zero-length rod), with ``rd`` per node."""
    rod = system.rods[i]
    r = rod.node_positions()
    return PolyData(r, len(r) > 1, point_data={"rd": rod.node_velocities()}, active_vectors="rd")


def system_vtk_blocks(system) -> list:
    """(name, PolyData) of every body, rod, point and line, in MoorDyn's block order."""
    return ([(f"Body{b.id}", body_vtk(system, i)) for i, b in enumerate(system.bodies)]
            + [(f"Rod{r.id}", rod_vtk(system, i)) for i, r in enumerate(system.rods)]
            + [(f"Point{p.id}", point_vtk(system, i)) for i, p in enumerate(system.points[:system.n_file_points])]
            + [(f"Line{sl.id}", line_vtk(system, i)) for i, sl in enumerate(system.lines)])


def _write(write, what: str) -> int:
    """Run ``write``; an unwritable file is MoorDyn's MOORDYN_INVALID_OUTPUT_FILE."""
    try:
        _guard(write, what)
    except MoorDynError as exc:
        if isinstance(exc.__cause__, OSError):
            raise MoorDynError(str(exc), ERRCODE_INVALID_OUTPUT_FILE) from exc.__cause__
        raise
    return ERRCODE_SUCCESS


def SaveVTK(instance, filename):
    """The whole system as a VTK multiblock file (``.vtm`` and a folder of ``.vtp``)."""
    s = _instance(instance).check()
    return _write(lambda: write_vtm(filename, system_vtk_blocks(s)), "MoorDyn_SaveVTK() failed")


def SaveLineVTK(instance, filename):
    if not isinstance(instance, _Line):
        _fail("not a line", ERRCODE_INVALID_VALUE)
    return _write(lambda: write_vtp(filename, line_vtk(instance.sys, instance.index)),
                  "MoorDyn_SaveLineVTK() failed")


def SavePointVTK(instance, filename):
    if not isinstance(instance, _Point):
        _fail("not a point", ERRCODE_INVALID_VALUE)
    return _write(lambda: write_vtp(filename, point_vtk(instance.inst.check(), instance.index)),
                  "MoorDyn_SavePointVTK() failed")


def SaveRodVTK(instance, filename):
    if not isinstance(instance, _Rod):
        _fail("not a rod", ERRCODE_INVALID_VALUE)
    return _write(lambda: write_vtp(filename, rod_vtk(instance.inst.check(), instance.index)),
                  "MoorDyn_SaveRodVTK() failed")


def SaveBodyVTK(instance, filename):
    if not isinstance(instance, _Body):
        _fail("not a body", ERRCODE_INVALID_VALUE)
    return _write(lambda: write_vtp(filename, body_vtk(instance.inst.check(), instance.index)),
                  "MoorDyn_SaveBodyVTK() failed")

