"""The parsed content of a MoorDyn input file: frozen dataclasses in SI units, no physics.

Every object keeps the 1-based ``line`` of the input file it came from, and :class:`Model` keeps the
``path``, so that the system builder can raise :class:`~pymoorfem.errors.InputError` pointing at the
file. Angles are converted from degrees (file) to radians (``*_rad`` fields); everything else is
stored in the units of the file, which are SI (m, kg, N, s).

IDs are 1-based and sequential, as MoorDyn requires, so ``model.points[i - 1].id == i``; the
``point(i)``, ``line(i)``, ``body(i)``, ``rod(i)`` helpers do that lookup.

Small vectors are tuples of floats; tabulated curves hold read-only numpy arrays.
"""
from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from pymoorfem.io.line_types import (AxialDamping, AxialStiffness, BendingStiffness, Curve, DampingKind,
                                    LineType, RodType, StiffnessKind)
from pymoorfem.io.options import Options

__all__ = [
    "Vec3",
    "Curve",
    "StiffnessKind",
    "DampingKind",
    "AxialStiffness",
    "AxialDamping",
    "BendingStiffness",
    "LineType",
    "RodType",
    "PointKind",
    "BodyKind",
    "RodKind",
    "AttachmentKind",
    "RodEnd",
    "Attachment",
    "Point",
    "Body",
    "Rod",
    "Line",
    "Failure",
    "SyropeIC",
    "OutputObject",
    "OutputQuantity",
    "OutputChannel",
    "ExtraSection",
    "CurrentProfile",
    "Model",
]

Vec3 = tuple[float, float, float]


class PointKind(enum.Enum):
    """Attachment of a point."""

    FIXED = "fixed"
    COUPLED = "coupled"   # position prescribed by the host (absolute, global frame)
    FREE = "free"
    BODY = "body"         # fixed to a body; position in the body frame
    TURBINE = "turbine"   # FAST.Farm TurbineN (MoorDyn-F only)


class BodyKind(enum.Enum):
    """Attachment of a body."""

    FIXED = "fixed"
    COUPLED = "coupled"
    COUPLED_PINNED = "coupled_pinned"
    FREE = "free"


class RodKind(enum.Enum):
    """Attachment of a rod."""

    FIXED = "fixed"
    PINNED = "pinned"
    BODY = "body"
    BODY_PINNED = "body_pinned"
    COUPLED = "coupled"
    COUPLED_PINNED = "coupled_pinned"
    FREE = "free"


class AttachmentKind(enum.Enum):
    """What a line end or failure is attached to."""

    POINT = "point"
    ROD_END = "rod_end"


class RodEnd(str, enum.Enum):
    """End of a rod (A = node 0, B = node N)."""

    A = "A"
    B = "B"


@dataclass(frozen=True)
class Attachment:
    """A line end: a point (``id`` = point id, ``rod_end`` None) or a rod end (``id`` = rod id)."""

    kind: AttachmentKind
    id: int
    rod_end: RodEnd | None = None
    text: str = ""

    def __str__(self) -> str:
        if self.kind is AttachmentKind.POINT:
            return f"P{self.id}"
        return f"R{self.id}{self.rod_end.value}"


@dataclass(frozen=True)
class Point:
    """One row of POINTS / NODE PROPERTIES.

    Attributes
    ----------
    id : int
    kind : PointKind
    body_id : int or None
        For BODY points.
    turbine_id : int or None
        For TURBINE points.
    position : Vec3
        [m]. Global for FIXED/COUPLED (initial guess for FREE); body frame for BODY. In v1 files the
        ``Vessel`` coordinates are relative to the platform reference point.
    mass : float [kg]
    volume : float [m³]
    force : Vec3
        Constant external force [N] (12-column form only, else zeros).
    cda : float [m²]
    ca : float [-]
    attachment_text : str
        The attachment word as written.
    line : int
    """

    id: int
    kind: PointKind
    body_id: int | None
    turbine_id: int | None
    position: Vec3
    mass: float
    volume: float
    force: Vec3
    cda: float
    ca: float
    attachment_text: str
    line: int


@dataclass(frozen=True)
class Body:
    """One row of BODIES.

    Attributes
    ----------
    id : int
    kind : BodyKind
    position : Vec3
        Reference point [m].
    angles_rad : Vec3
        Roll, pitch, yaw [rad] (degrees in the file).
    mass : float [kg]
    cg : Vec3
        Centre of gravity in the body frame [m] (a single value in the file means (0, 0, z)).
    inertia : Vec3
        Principal moments of inertia [kg·m²] (a single value is repeated).
    volume : float [m³]
    cda : tuple of float
        Drag areas as given (1, 2, 3 or 6 values) [m²].
    ca : Vec3
        Added-mass coefficients (a single value is repeated) [-].
    attachment_text : str
    line : int
    """

    id: int
    kind: BodyKind
    position: Vec3
    angles_rad: Vec3
    mass: float
    cg: Vec3
    inertia: Vec3
    volume: float
    cda: tuple[float, ...]
    ca: Vec3
    attachment_text: str
    line: int


@dataclass(frozen=True)
class Rod:
    """One row of RODS: end coordinates [m] (body frame for BODY rods), segments, output flags."""

    id: int
    rod_type: RodType
    kind: RodKind
    body_id: int | None
    end_a: Vec3
    end_b: Vec3
    n_segments: int
    output_flags: str
    attachment_text: str
    line: int


@dataclass(frozen=True)
class Line:
    """One row of LINES (v2) or LINE PROPERTIES (v1).

    Attributes
    ----------
    id : int
    line_type : LineType
        The resolved type.
    end_a, end_b : Attachment
        End A = node 0 ("anchor"), end B = node N ("fairlead").
    unstretched_length : float [m]
    n_segments : int
        MoorDyn segments N (nodes 0..N).
    output_flags : str
        Flags as written; ``""`` when ``-``.
    line : int
    """

    id: int
    line_type: LineType
    end_a: Attachment
    end_b: Attachment
    unstretched_length: float
    n_segments: int
    output_flags: str
    line: int


@dataclass(frozen=True)
class Failure:
    """One row of FAILURE: the lines detached from a point or rod end at a time [s] or tension [N]."""

    id: int
    attachment: Attachment
    line_ids: tuple[int, ...]
    fail_time: float
    fail_tension: float
    line: int


@dataclass(frozen=True)
class SyropeIC:
    """One row of SYROPE IC: lines, Tmax0 [N], Tmean0 [N]."""

    line_ids: tuple[int, ...]
    tmax0: float
    tmean0: float
    line: int


class OutputObject(enum.Enum):
    """Object an output channel refers to."""

    LINE = "line"
    POINT = "point"
    ROD = "rod"
    BODY = "body"


class OutputQuantity(enum.Enum):
    """Output quantities (reference §4.6). Units: P m, R deg, V m/s, RV deg/s, A m/s², RA deg/s², T/F N, M N·m."""

    PX = "PX"
    PY = "PY"
    PZ = "PZ"
    RX = "RX"
    RY = "RY"
    RZ = "RZ"
    VX = "VX"
    VY = "VY"
    VZ = "VZ"
    RVX = "RVX"
    RVY = "RVY"
    RVZ = "RVZ"
    AX = "AX"
    AY = "AY"
    AZ = "AZ"
    RAX = "RAX"
    RAY = "RAY"
    RAZ = "RAZ"
    TEN = "TEN"
    TENA = "TENA"
    TENB = "TENB"
    FX = "FX"
    FY = "FY"
    FZ = "FZ"
    MX = "MX"
    MY = "MY"
    MZ = "MZ"
    SUB = "SUB"


@dataclass(frozen=True)
class OutputChannel:
    """One output channel request.

    Attributes
    ----------
    name_as_typed : str
        Printed verbatim in the .out header.
    object_kind : OutputObject
    object_id : int
    node : int or None
        Node index 0..N for ``L<n>N<k><Q>`` / ``R<n>N<k><Q>``.
    end : RodEnd or None
        A (node 0) or B (node N) for ``…NA<Q>``/``…NB<Q>``, ``AnchTen``/``FairTen``.
    quantity : OutputQuantity
        ``FairTen<n>`` = LINE n, end B, TEN; ``AnchTen<n>`` = LINE n, end A, TEN.
    line : int
    """

    name_as_typed: str
    object_kind: OutputObject
    object_id: int
    node: int | None
    end: RodEnd | None
    quantity: OutputQuantity
    line: int


@dataclass(frozen=True)
class ExtraSection:
    """A section pymoorfem does not model (MoorDyn-F CONTROL, EXTERNAL LOADS), kept verbatim.

    ``rows`` holds (line number, tokens) for each data row after the 2 header rows.
    """

    name: str
    header_text: str
    line: int
    rows: tuple[tuple[int, tuple[str, ...]], ...]


@dataclass(frozen=True, eq=False)
class CurrentProfile:
    """Steady current profile (``current_profile.txt``, Currents = 1 or 3): z [m] → (ux, uy, uz) [m/s]."""

    z: np.ndarray
    ux: np.ndarray
    uy: np.ndarray
    uz: np.ndarray
    path: str


@dataclass(frozen=True)
class Model:
    """A parsed MoorDyn input file.

    Attributes
    ----------
    path : str
        Absolute path of the input file.
    title : str
        First line of free text before the first section.
    format_version : str
        ``"v1"`` or ``"v2"`` (see :func:`pymoorfem.io.moordyn_input.read`).
    line_types, rod_types : tuple
    bodies, rods, points, lines : tuple
        In file order; ``x[i - 1].id == i``.
    failures : tuple of Failure
    syrope_ic : tuple of SyropeIC
    options : Options
    outputs : tuple of OutputChannel
    extra_sections : tuple of ExtraSection
    current_profile : CurrentProfile or None
        The steady current of ``Currents`` 1 or 3 (also in ``water``).
    water : WaterInputs or None
        The water-kinematics and seabed files the options call for (:mod:`pymoorfem.io.water_inputs`).
    section_lines : Mapping[str, int]
        Canonical section name → header line number, for every section present.
    """

    path: str
    title: str
    format_version: str
    line_types: tuple[LineType, ...]
    rod_types: tuple[RodType, ...]
    bodies: tuple[Body, ...]
    rods: tuple[Rod, ...]
    points: tuple[Point, ...]
    lines: tuple[Line, ...]
    failures: tuple[Failure, ...]
    syrope_ic: tuple[SyropeIC, ...]
    options: Options
    outputs: tuple[OutputChannel, ...]
    extra_sections: tuple[ExtraSection, ...] = ()
    current_profile: CurrentProfile | None = None
    water: "WaterInputs | None" = None
    section_lines: Mapping[str, int] = field(default_factory=dict)

    def line_type(self, name: str) -> LineType:
        """Line type by (case-sensitive) name; KeyError if absent."""
        for lt in self.line_types:
            if lt.name == name:
                return lt
        raise KeyError(name)

    def point(self, point_id: int) -> Point:
        return self.points[point_id - 1]

    def line(self, line_id: int) -> Line:
        return self.lines[line_id - 1]

    def body(self, body_id: int) -> Body:
        return self.bodies[body_id - 1]

    def rod(self, rod_id: int) -> Rod:
        return self.rods[rod_id - 1]
