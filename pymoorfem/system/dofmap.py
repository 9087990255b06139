"""Where every unknown and every coupled value lives.

Two orders are owned here and nowhere else:

* **The coupled-DOF order** of MoorDyn's coupling vectors x, ẋ and f (MoorDyn-C v2, reference §1.5):
  every coupled body first (6 values: x, y, z [m], roll, pitch, yaw [rad]; a CoupledPinned body is
  counted with 6 but only its 3 translations are read and written, MoorDyn's own indexing), then every
  coupled rod (6, or 3 when CoupledPinned), then every coupled point (3), each group in file order.
  :class:`CoupledLayout` gives the offsets, the names (``body1_x`` … ``point6_z``), the values the input
  file gives, and the packing of per-object arrays into one vector; every edge (the ``moordyn`` module,
  the FMU, the studies' drivers) reads the order from it.
* **The unknowns of the implicit problem** (:class:`DofMap`): the lines' nodal positions, one banded
  block per line stacked one after the other, followed by a border of object DOFs (3 per free point;
  6 per free body or rod, 3 per pinned one), which the solver condenses onto the line blocks once per
  factorisation.
"""
from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

from ..io.model import BodyKind, Model, PointKind, RodKind

__all__ = ["CoupledKind", "CoupledObject", "CoupledLayout", "DofMap", "BODY_COMPONENTS", "POINT_COMPONENTS"]

#: names of the six values of a coupled body or rod, and of the three of a point
BODY_COMPONENTS = ("x", "y", "z", "roll", "pitch", "yaw")
POINT_COMPONENTS = ("x", "y", "z")


class CoupledKind(enum.Enum):
    """The kind of object a group of coupled values belongs to."""

    BODY = "body"
    ROD = "rod"
    POINT = "point"


@dataclass(frozen=True)
class CoupledObject:
    """One coupled object: its values x[offset:offset + size] of which the first ``used`` are read.

    Attributes
    ----------
    kind : CoupledKind
    id : int                the object's ID in the input file
    index : int             its 0-based position among the file's objects of its kind
    offset : int            first value in the coupled vectors
    size : int              values counted in NCoupledDOF (6 for every coupled body)
    used : int              values read and written (3 for a CoupledPinned body or rod)
    start : tuple[float]    the ``size`` values the input file places it at [m, rad]
    """

    kind: CoupledKind
    id: int
    index: int
    offset: int
    size: int
    used: int
    start: tuple

    @property
    def names(self) -> tuple[str, ...]:
        """``body1_x`` … ``body1_yaw``, ``rod2_x`` …, ``point3_z``: one name per counted value."""
        components = POINT_COMPONENTS if self.kind is CoupledKind.POINT else BODY_COMPONENTS
        return tuple(f"{self.kind.value}{self.id}_{c}" for c in components[:self.size])

    def values(self, vector) -> np.ndarray:
        """The ``used`` values of this object in a coupled vector."""
        return np.asarray(vector[self.offset:self.offset + self.used], dtype=float)


@dataclass(frozen=True)
class CoupledLayout:
    """The coupled DOFs of a MoorDyn system, in MoorDyn's order.

    Build it from a parsed input file with :meth:`from_model`; it needs nothing else, so an FMU's
    variables and a host loop's vectors can be laid out before any system exists.
    """

    objects: tuple

    @classmethod
    def from_model(cls, model: Model) -> "CoupledLayout":
        objects = []
        offset = 0
        for index, b in enumerate(model.bodies):
            if b.kind in (BodyKind.COUPLED, BodyKind.COUPLED_PINNED):
                used = 3 if b.kind is BodyKind.COUPLED_PINNED else 6
                start = tuple(float(v) for v in (*b.position, *b.angles_rad))
                objects.append(CoupledObject(CoupledKind.BODY, b.id, index, offset, 6, used, start))
                offset += 6
        for index, r in enumerate(model.rods):
            if r.kind in (RodKind.COUPLED, RodKind.COUPLED_PINNED):
                size = 3 if r.kind is RodKind.COUPLED_PINNED else 6
                start = tuple(float(v) for v in (*r.end_a, *_rod_angles(r.end_a, r.end_b)))[:size]
                objects.append(CoupledObject(CoupledKind.ROD, r.id, index, offset, size, size, start))
                offset += size
        for index, p in enumerate(model.points):
            if p.kind is PointKind.COUPLED:
                objects.append(CoupledObject(CoupledKind.POINT, p.id, index, offset, 3, 3,
                                             tuple(float(v) for v in p.position)))
                offset += 3
        return cls(tuple(objects))

    @property
    def n_dof(self) -> int:
        """NCoupledDOF."""
        return sum(o.size for o in self.objects)

    @property
    def names(self) -> list[str]:
        """One name per coupled value, in order."""
        return [n for o in self.objects for n in o.names]

    def start(self) -> np.ndarray:
        """The coupled vector the input file describes [m, rad]."""
        x = np.zeros(self.n_dof)
        for o in self.objects:
            x[o.offset:o.offset + o.size] = o.start
        return x

    def of_kind(self, kind: CoupledKind) -> list[CoupledObject]:
        return [o for o in self.objects if o.kind is kind]

    def pack(self, values_by_object) -> np.ndarray:
        """One coupled vector from ``values_by_object`` (one array per object, in order, each with at
        least ``used`` values; the unused values of a pinned body stay 0)."""
        f = np.zeros(self.n_dof)
        for o, v in zip(self.objects, values_by_object):
            f[o.offset:o.offset + o.used] = np.asarray(v, dtype=float)[:o.used]
        return f


def _rod_angles(end_a, end_b) -> tuple[float, float, float]:
    """Roll, pitch, yaw [rad] of a rod from end A to end B (MoorDyn's coupled-rod values 3–5 hold the
    orientation; until rods are modelled only their count and order matter here)."""
    d = np.asarray(end_b, dtype=float) - np.asarray(end_a, dtype=float)
    n = float(np.linalg.norm(d))
    if n == 0.0:
        return 0.0, 0.0, 0.0
    return 0.0, float(np.arccos(np.clip(d[2] / n, -1.0, 1.0))), float(np.arctan2(d[1], d[0]))


class DofMap:
    """The unknowns of a system: each line's nodal positions (node-major, 3 per node) stacked in line order,
    then the rigid objects' unknowns (the border: 3 per free point, 3 or 6 per body or rod, in object order).

    Every line end is held: *prescribed* when its point is fixed, coupled or on a prescribed body or rod
    (its values are data at each step), *slaved* when its point is carried by an object (it moves with
    the object's unknowns through the object's rigid map).

    Parameters
    ----------
    line_sizes : sequence of int
        Unknowns of each line (3 × its nodes).
    line_points : sequence of (int, int)
        The point (index) at end A and end B of each line.
    free_points : sequence of bool
        Per point: whether it is a free point (an object of 3 unknowns of its own).
    carriers : sequence of (int, array) or None, optional
        Per point: the object carrying it and its position in the object's frame, or None when it is
        prescribed. Default: each free point carries itself (objects = the free points).
    object_sizes : sequence of int, optional
        Unknowns of each object (default 3 per free point).
    """

    def __init__(self, line_sizes, line_points, free_points, carriers=None, object_sizes=None):
        sizes = np.asarray(line_sizes, dtype=np.int64)
        self.line_offsets = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.int64)
        self.line_sizes = sizes
        self.n_line_dof = int(sizes.sum())
        free = [i for i, f in enumerate(free_points) if f]
        if carriers is None:
            order = {pt: k for k, pt in enumerate(free)}
            carriers = [(order[i], np.zeros(3)) if f else None for i, f in enumerate(free_points)]
            object_sizes = [3] * len(free)
        object_sizes = np.asarray(object_sizes, dtype=np.int64).reshape(-1)
        self.carriers = list(carriers)
        self.object_sizes = object_sizes
        #: index of the object of each free point (−1 for the other points)
        self.object_of_point = np.full(len(free_points), -1, dtype=np.int64)
        for i in free:
            self.object_of_point[i] = carriers[i][0]
        self.free_points = np.array(free, dtype=np.int64)
        self.object_dof = self.n_line_dof + np.concatenate([[0], np.cumsum(object_sizes)])[:-1].astype(np.int64)
        self.n = self.n_line_dof + int(object_sizes.sum())
        #: (first unknown, point) of every line end, in the order line 0 A, line 0 B, line 1 A, …
        self.end_slots = [(int(o + (0 if end == 0 else n - 3)), int(pts[end]))
                          for o, n, pts in zip(self.line_offsets, sizes, line_points) for end in (0, 1)]
        self.end_rows = np.array([d + c for d, _ in self.end_slots for c in range(3)], dtype=np.int64)
        prescribed = [(d, pt) for d, pt in self.end_slots if carriers[pt] is None]
        slaved = [(d, pt) for d, pt in self.end_slots if carriers[pt] is not None]
        #: the prescribed line unknowns (3 per end) and the point each end follows
        self.prescribed_index = np.array([d + c for d, _ in prescribed for c in range(3)], dtype=np.int64)
        self.prescribed_point = np.array([pt for _, pt in prescribed], dtype=np.int64)
        #: the line ends slaved to an object: first unknown, object index, position in the object's frame
        self.slaved_dof = np.array([d for d, _ in slaved], dtype=np.int64)
        self.slaved_object = np.array([carriers[pt][0] for _, pt in slaved], dtype=np.int64)
        self.slaved_offset = np.array([carriers[pt][1] for _, pt in slaved], dtype=float).reshape(-1, 3)

    def line_slice(self, i: int) -> slice:
        """The unknowns of line i."""
        o = int(self.line_offsets[i])
        return slice(o, o + int(self.line_sizes[i]))

    def line_nodes(self, vector, i: int) -> np.ndarray:
        """Line i's nodal values of a state vector, (n_nodes, 3) (a view)."""
        return vector[self.line_slice(i)].reshape(-1, 3)

    def point_slice(self, point: int) -> slice:
        """The unknowns of a free point."""
        u = int(self.object_dof[self.object_of_point[point]])
        return slice(u, u + 3)

    def object_slice(self, obj: int) -> slice:
        """The unknowns of object ``obj``."""
        u = int(self.object_dof[obj])
        return slice(u, u + int(self.object_sizes[obj]))

    def prescribed_values(self, positions, velocities, accelerations):
        """Positions, velocities and accelerations of the prescribed line unknowns, from those of every
        point (n_points, 3): three flat arrays in :attr:`prescribed_index` order."""
        p = self.prescribed_point
        return (np.ascontiguousarray(positions[p]).ravel(), np.ascontiguousarray(velocities[p]).ravel(),
                np.ascontiguousarray(accelerations[p]).ravel())
