"""A parsed MoorDyn file (:class:`pymoorfem.io.model.Model`) becomes the objects of a system: the
environment, bodies, points and finite-element lines, validated against each other with file:line.

Mapping of MoorDyn's line discretisation
-----------------------------------------
A line of NumSegs = N segments becomes N·k finite elements of order p (k = ``pmf_elements_per_segment``,
default 1; p = ``pmf_order``, default 2), on a straight stress-free reference of the unstretched length.
MoorDyn's node i (0…N) is the finite-element vertex i·k, so node queries return the same points along
the line as MoorDyn's.
"""
from __future__ import annotations

import dataclasses
import logging
import types
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError, ParameterError, UnsupportedFeatureError
from ..fem.basis import LineBasis
from ..fem.mesh import Mesh1D
from ..io.model import AttachmentKind, BodyKind, DampingKind, Model, PointKind, RodEnd, RodKind, StiffnessKind
from ..io.options import Material, OptionType, OptionValue, spec_by_name
from ..limits import MAX_EA, MAX_EXTENT, MAX_FE_NODES, MAX_MASS, MAX_POINT_FORCE, MAX_SEGMENTS, MAX_VOLUME
from ..physics.bending import BendingCurve
from ..physics.cable import Cable
from ..physics.environment import Environment
from ..physics.materials import (
    MoorDynLinear, SaintVenantKirchhoff, Syrope, Tabulated, Viscoelastic, WithDampingCurve,
)
from ..physics.syrope import SyropeLaw, SyropeShape
from ..physics.viscoelastic import ViscoelasticLaw, ViscoelasticMode
from ..physics.reference_curves import straight
from ..physics.rigid import attached_point_kinematics, rotation
from ..physics.section import LineSection
from .bodies import SystemRod
from .support import unsupported_features
from .water import nominal_depth, water_setup

__all__ = ["SystemBody", "SystemPoint", "SystemLine", "Objects", "build", "check_supported", "with_option",
           "replace_given_option"]

log = logging.getLogger(__name__)


@dataclass
class SystemBody:
    """A body: its pose, rates and accelerations (from the host, the file, or its unknowns) and the load on it."""

    id: int
    kind: BodyKind
    pose: np.ndarray            # (6,) [m, rad]
    rates: np.ndarray           # (6,) [m/s, rad/s]
    accelerations: np.ndarray   # (6,)
    force: np.ndarray = field(default_factory=lambda: np.zeros(6))


@dataclass
class SystemPoint:
    """A point: fixed, coupled, free (unknown), or fixed to a body."""

    id: int
    kind: PointKind
    position: np.ndarray        # global [m]
    mass: float                 # [kg]
    volume: float               # [m³]
    force_const: np.ndarray     # the file's constant force [N]
    cda: float                  # drag area CdA [m²]
    ca: float                   # added-mass coefficient [-]
    body: int | None = None     # index of the body it is fixed to (BODY points)
    offset: np.ndarray | None = None   # its position in the body frame (BODY points; rod frame for rod ends) [m]
    rod: int | None = None      # index of the rod whose end it is (a rod-end point, not one of the file's)
    rod_end: int | None = None  # which end of that rod: 0 (A) or 1 (B) (the same place on a zero-length rod)
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))
    acceleration: np.ndarray = field(default_factory=lambda: np.zeros(3))
    attached: list = field(default_factory=list)   # (line index, end 0|1)
    net_force: np.ndarray = field(default_factory=lambda: np.zeros(3))

    def constant_load(self, environment: Environment) -> np.ndarray:
        """The file's force plus buoyancy minus weight, f₀ = F + (ρV − m) g ẑ [N]."""
        g, rho = environment.gravity, environment.water_density
        return self.force_const + np.array([0.0, 0.0, (rho * self.volume - self.mass) * g])

    def inertia(self, environment: Environment) -> float:
        """Mass plus added mass, m + ρ V Ca [kg]."""
        return self.mass + environment.water_density * self.volume * self.ca


@dataclass
class SystemLine:
    """A line: its cable, its two end points (indices into the system's points) and its segments."""

    id: int
    cable: Cable
    n_segments: int
    point_a: int
    point_b: int
    nodes_per_segment: int      # vertex stride k·p
    unstretched_length: float   # [m]
    internal_pressure: np.ndarray | None = None   # at MoorDyn's nodes 0…N [Pa] (SetLinePressInt)
    pressure_bending: bool = False                # its bending load acts (SetLinePressBend)

    @property
    def n_nodes(self) -> int:
        return self.cable.n_nodes

    @property
    def n_dof(self) -> int:
        return self.cable.n_dof


@dataclass
class Objects:
    """What :func:`build` makes of a Model."""

    environment: Environment
    bodies: list
    points: list
    lines: list
    rods: list = field(default_factory=list)
    n_file_points: int = 0      # the file's points come first; rod-end points follow


def check_supported(model: Model) -> None:
    """Raise the first feature of ``model`` the finite-strain model does not support (naming all of them)."""
    unsupported = unsupported_features(model)
    if not unsupported:
        return
    first = unsupported[0]
    if len(unsupported) > 1:
        names = "; ".join(f"{u.feature} (line {u.line})" for u in unsupported)
        raise UnsupportedFeatureError(first.feature, path=first.path, line=first.line, field=first.field,
                                      detail=f"{len(unsupported)} unsupported features: {names}")
    raise first


def build(model: Model) -> Objects:
    """The environment, bodies, points and lines of ``model`` (supported features only)."""
    check_supported(model)
    _check_limits(model)
    environment = _environment(model)
    bodies = _bodies(model)
    rods = _rods(model, bodies)
    points = _points(model, bodies)
    n_file_points = len(points)
    lines = _lines(model, environment, points, rods)
    return Objects(environment, bodies, points, lines, rods, n_file_points)


def with_option(model: Model, name: str, value) -> Model:
    """``model`` with the pymoorfem option ``name`` set to ``value`` (as if the file said so); ParameterError
    for an unknown option, one that is not pymoorfem's, or a value of the wrong type or range."""
    try:
        spec = spec_by_name(name)
    except KeyError:
        spec = None
    if spec is None or not spec.name.startswith("pmf_"):
        raise ParameterError(name, value, "a pymoorfem option (pmf_…): the others are fixed once the file is read")
    value = _option_value(spec, value)
    problem = spec.check(value) if getattr(spec, "check", None) is not None else None
    if problem:
        raise ParameterError(name, value, problem)
    return replace_given_option(model, spec, value)


def replace_given_option(model: Model, spec, value, text: str | None = None) -> Model:
    """``model`` with option ``spec`` given as ``value`` (already converted and checked; ``text`` is how it is
    written, default ``str(value)``), as if its file said so."""
    given = dict(model.options.given)
    given[spec.name] = OptionValue(spec, value, str(value) if text is None else text, spec.name, 0)
    options = dataclasses.replace(model.options, given=types.MappingProxyType(given))
    return dataclasses.replace(model, options=options)


def _option_value(spec, value):
    """``value`` converted to the type of option ``spec`` (ParameterError when it is not of that type)."""
    if spec.kind is OptionType.MATERIAL:
        if isinstance(value, Material):
            return value
        try:
            return Material(str(value).lower())
        except ValueError:
            raise ParameterError(spec.name, value, "one of " + ", ".join(m.value for m in Material)) from None
    if spec.kind is OptionType.INT:
        if isinstance(value, bool) or not isinstance(value, (int, np.integer, float, np.floating)) or \
                not float(value).is_integer():
            raise ParameterError(spec.name, value, "an integer")
        return int(value)
    if spec.kind is OptionType.FLOAT:
        if isinstance(value, bool) or not isinstance(value, (int, np.integer, float, np.floating)) or \
                not np.isfinite(value):
            raise ParameterError(spec.name, value, "a finite number")
        return float(value)
    return str(value)


def _check_limits(model: Model) -> None:
    """The limits of :mod:`pymoorfem.limits`, checked before anything is allocated: the extent of the points,
    bodies and lines, NumSegs of each line and the finite-element nodes of the whole system."""
    for kind, objects in (("point", model.points), ("body", model.bodies)):
        for o in objects:
            force = max(abs(c) for c in getattr(o, "force", (0.0,)))
            for value, bound, column, unit, name in (
                    (max(abs(c) for c in o.position), MAX_EXTENT, "X Y Z", "m", "MAX_EXTENT"),
                    (o.mass, MAX_MASS, "Mass", "kg", "MAX_MASS"), (o.volume, MAX_VOLUME, "Volume", "m^3", "MAX_VOLUME"),
                    (force, MAX_POINT_FORCE, "FX FY FZ", "N", "MAX_POINT_FORCE")):
                if not value <= bound:
                    raise InputError(f"{kind} {o.id}: {column} = {value:g} {unit} is beyond the physical bound "
                                     f"{bound:g} {unit} (pymoorfem.limits.{name})", model.path, o.line, column)
    p = model.options.pmf_order
    k = model.options.pmf_elements_per_segment
    nodes = 0
    for ln in model.lines:
        if not ln.unstretched_length <= MAX_EXTENT:
            raise InputError(f"UnstrLen = {ln.unstretched_length:g} m is longer than {MAX_EXTENT:g} m "
                             f"(pymoorfem.limits.MAX_EXTENT)", model.path, ln.line, "UnstrLen")
        if ln.n_segments > MAX_SEGMENTS:
            raise InputError(f"NumSegs = {ln.n_segments} is above the limit of {MAX_SEGMENTS} segments per line "
                             f"(pymoorfem.limits.MAX_SEGMENTS)", model.path, ln.line, "NumSegs")
        nodes += ln.n_segments * k * p + 1
        if nodes > MAX_FE_NODES:
            raise InputError(f"the lines up to line {ln.id} need {nodes} finite-element nodes (NumSegs × "
                             f"pmf_elements_per_segment {k} × pmf_order {p} + 1 per line), above the limit of "
                             f"{MAX_FE_NODES} (pymoorfem.limits.MAX_FE_NODES)", model.path, ln.line, "NumSegs")


# ---------------------------------------------------------------------------------- the pieces
def _environment(model: Model) -> Environment:
    opts = model.options
    water = model.water
    depth = nominal_depth(water, float(opts["WtrDpth"]))
    deepest = max([-p.position[2] for p in model.points
                   if p.kind in (PointKind.FIXED, PointKind.COUPLED, PointKind.FREE)] + [0.0])
    if depth < deepest:
        if depth > 0:
            log.warning("%s: WtrDpth = %g m raised to the deepest point, %g m (as MoorDyn does)",
                        model.path, depth, deepest)
        depth = deepest
    if not (depth > 0) and water is not None and not water.is_still:
        raise InputError("waves and currents need a water depth (WtrDpth > 0 or a point below z = 0)", model.path,
                         opts.line_of("WtrDpth"), "WtrDpth")
    setup = water_setup(water, opts, depth if depth > 0 else np.inf)
    try:
        return Environment(gravity=float(opts["g"]), water_density=float(opts["rho"]),
                           depth=depth if depth > 0 else np.inf,
                           seabed_stiffness=float(opts["kBot"]), seabed_damping=float(opts["cBot"]),
                           seabed_smoothing=opts.pmf_seabed_smoothing, current=setup.current,
                           **_seabed_friction(model), seabed_friction_damping=float(opts["FricDamp"]),
                           water=setup.kinematics,
                           free_surface=True, seafloor=setup.seafloor,
                           vertical_seabed_contact=opts.pmf_vertical_seabed_contact)
    except (ParameterError, ValueError) as exc:
        raise InputError(f"the environment of the OPTIONS: {exc}", model.path, model.section_lines.get("OPTIONS"),
                         "OPTIONS") from exc


def _bodies(model: Model) -> list[SystemBody]:
    bodies = []
    for b in model.bodies:
        pose = np.array(list(b.position) + list(b.angles_rad), dtype=float)
        bodies.append(SystemBody(b.id, b.kind, pose, np.zeros(6), np.zeros(6)))
    return bodies


def _points(model: Model, bodies: list[SystemBody]) -> list[SystemPoint]:
    points = []
    for p in model.points:
        sp = SystemPoint(p.id, p.kind, np.array(p.position, dtype=float), p.mass, p.volume,
                         np.array(p.force, dtype=float), p.cda, p.ca)
        if p.kind is PointKind.BODY:
            if p.body_id is None or not (1 <= p.body_id <= len(bodies)):
                raise InputError(f"point {p.id} is attached to body {p.body_id}, which does not exist",
                                 model.path, p.line, "Attachment")
            sp.body = p.body_id - 1
            sp.offset = np.array(p.position, dtype=float)
            body = bodies[sp.body]
            sp.position, _, _ = attached_point_kinematics(body.pose, body.rates, body.accelerations, sp.offset)
        elif p.kind not in (PointKind.FIXED, PointKind.COUPLED, PointKind.FREE):
            raise UnsupportedFeatureError(f"{p.kind.value} point", model.path, p.line)
        points.append(sp)
    return points


def _rods(model: Model, bodies: list[SystemBody]) -> list[SystemRod]:
    rods = []
    for r in model.rods:
        body = None
        if r.kind in (RodKind.BODY, RodKind.BODY_PINNED):
            if r.body_id is None or not (1 <= r.body_id <= len(bodies)):
                raise InputError(f"rod {r.id} is attached to body {r.body_id}, which does not exist", model.path,
                                 r.line, "Attachment")
            body = r.body_id - 1
        if r.n_segments < 0:
            raise InputError(f"NumSegs {r.n_segments} must be >= 0", model.path, r.line, "NumSegs")
        rod = SystemRod(r.id, r.kind, r.rod_type, body, np.array(r.end_a, float), np.array(r.end_b, float),
                        r.n_segments, r.output_flags, r.line)
        if body is None:
            rod.position = rod.end_a.copy()
        else:
            b = bodies[body]
            rod.frame = rotation(b.pose[3:6])
            rod.position = b.pose[:3] + rod.frame @ rod.end_a
        rods.append(rod)
    return rods


def _rod_end_point(model: Model, ln, end, field_name: str, points: list, rods: list) -> int:
    """The point standing for a rod end a line is attached to (made once per rod end)."""
    if not (1 <= end.id <= len(rods)):
        raise InputError(f"line {ln.id} refers to rod {end.id}, which does not exist", model.path, ln.line,
                         field_name)
    r = end.id - 1
    rod_end = 0 if end.rod_end is RodEnd.A else 1
    offset = np.zeros(3) if rod_end == 0 else rods[r].offset
    for i, p in enumerate(points):
        if p.rod == r and p.rod_end == rod_end:
            return i
    rod = rods[r]
    position = rod.position + rod.frame @ offset
    points.append(SystemPoint(-(len(points) + 1), PointKind.BODY, position, 0.0, 0.0, np.zeros(3), 0.0, 0.0,
                              body=rod.body, offset=offset, rod=r, rod_end=rod_end))
    return len(points) - 1


def _section(model: Model, lt, n_segments: int, length: float, line_id: int) -> LineSection:
    ea = lt.ea
    if ea.kind in (StiffnessKind.CONSTANT, StiffnessKind.CURVE) and not ea.value <= MAX_EA:
        raise InputError(f"line type {lt.name}: EA = {ea.value:g} N is above the physical bound of {MAX_EA:g} N "
                         f"(pymoorfem.limits.MAX_EA; a solid steel bar of 10 m diameter has 1.6e13 N)",
                         model.path, lt.line, "EA")
    ba_parts = (lt.ba.value,) + lt.ba.dynamic if lt.ba.kind is DampingKind.VISCOELASTIC else (lt.ba.value,)
    if ea.kind is StiffnessKind.SYROPE and lt.ba.kind not in (DampingKind.CONSTANT, DampingKind.VISCOELASTIC):
        raise InputError(f"line type {lt.name}: a Syrope rope takes BA = BA_s|BA_d [N·s] (or BA_s alone), got "
                         f"{lt.ba.text}", model.path, lt.line, "BA/-zeta")
    if lt.ba.kind is DampingKind.CRITICAL_FRACTION or (lt.ba.kind is DampingKind.VISCOELASTIC and ba_parts[0] < 0):
        # MoorDyn: BA = ζ·(L/N)·√(EA·m), per segment of the MoorDyn discretisation (EA: the static one)
        ba = abs(ba_parts[0]) * (length / n_segments) * np.sqrt(ea.value * lt.mass_per_length)
    elif lt.ba.kind in (DampingKind.CONSTANT, DampingKind.VISCOELASTIC):
        ba = ba_parts[0]
    elif lt.ba.kind is DampingKind.CURVE:
        ba = 0.0   # the curve replaces BA (below)
    else:
        raise UnsupportedFeatureError(f"{lt.ba.kind.value} BA", model.path, lt.line, "BA/-zeta")
    if lt.ba.kind is DampingKind.VISCOELASTIC and ea.kind not in (StiffnessKind.VISCOELASTIC, StiffnessKind.SYROPE):
        raise InputError(f"line type {lt.name}: a BA of bar-separated values ({lt.ba.text}) needs a "
                         f"viscoelastic EA (EA_s|EA_D or EA_s|EA_Dc|EA_D_Lm)", model.path, lt.line, "BA")
    if ea.kind is StiffnessKind.CURVE:
        material = Tabulated(ea.curve.x, ea.curve.y, ba)
    elif ea.kind is StiffnessKind.CONSTANT:
        material = (SaintVenantKirchhoff(ea.value, ba) if model.options.pmf_material is Material.SVK
                    else MoorDynLinear(ea.value, ba))
    elif ea.kind is StiffnessKind.VISCOELASTIC:
        material = _viscoelastic(model, lt, ba, ba_parts[1] if len(ba_parts) > 1 else 0.0)
    elif ea.kind is StiffnessKind.SYROPE:
        material = _syrope(model, lt, ba_parts, line_id)
    else:
        raise UnsupportedFeatureError(f"{ea.kind.value} EA", model.path, lt.line, "EA")
    if lt.ba.kind is DampingKind.CURVE:
        if ea.kind is StiffnessKind.VISCOELASTIC:
            raise InputError(f"line type {lt.name}: a BA curve ({lt.ba.text}) with a viscoelastic EA; MoorDyn's "
                             f"viscoelastic model takes numbers BA_s|BA_D", model.path, lt.line, "BA")
        try:
            material = WithDampingCurve(material, lt.ba.curve.x, lt.ba.curve.y)
        except ParameterError as exc:
            raise InputError(f"line type {lt.name}: BA curve {lt.ba.text}: {exc}", model.path, lt.line,
                             "BA") from exc
    if ea.kind in (StiffnessKind.VISCOELASTIC, StiffnessKind.SYROPE) and not lt.ei.is_zero:
        raise UnsupportedFeatureError(f"{ea.kind.value} rope with bending stiffness", model.path, lt.line, "EI",
                                      f"line type {lt.name}: EA = {ea.text}, EI = {lt.ei.text}")
    if not (np.isfinite(lt.ei.value) and lt.ei.value >= 0):
        raise InputError(f"line type {lt.name}: EI = {lt.ei.text} must be a non-negative bending stiffness [N·m^2]",
                         model.path, lt.line, "EI")
    try:
        bending_curve = None if lt.ei.curve is None else BendingCurve(lt.ei.curve.x, lt.ei.curve.y)
        return LineSection(lt.diameter, lt.mass_per_length, material, cd=lt.cd, cdax=lt.cdax, ca=lt.ca,
                           caax=lt.caax, ei=lt.ei.value, bending_curve=bending_curve)
    except (ParameterError, ValueError, ArithmeticError) as exc:
        raise InputError(f"line type {lt.name}: {exc}", model.path, lt.line) from exc


def _viscoelastic(model: Model, lt, ba: float, ba_dynamic: float):
    """MoorDyn's viscoelastic rope of a line type: EA = EA_s|EA_D (ElasticMod 2) or EA_s|EA_Dc|EA_D_Lm
    (ElasticMod 3), BA = BA_s|BA_D (a single BA: BA_D = 0)."""
    dyn = lt.ea.dynamic
    mode = ViscoelasticMode.CONSTANT if len(dyn) == 1 else ViscoelasticMode.LOAD_DEPENDENT
    law = ViscoelasticLaw(mode, float(dyn[0]), float(dyn[1]) if len(dyn) > 1 else 0.0, float(ba_dynamic))
    try:
        return Viscoelastic(lt.ea.value, ba, law)
    except ParameterError as exc:
        raise InputError(f"line type {lt.name}: viscoelastic EA = {lt.ea.text}, BA = {lt.ba.text}: {exc}",
                         model.path, lt.line, "EA") from exc


def _syrope(model: Model, lt, ba_parts, line_id: int):
    """MoorDyn's Syrope rope of a line type for line ``line_id``: EA = SYROPE:<file>|α|β, BA = BA_s|BA_d,
    with the line's SYROPE IC row (Tmax0, Tmean0) when it has one."""
    cfg = lt.ea.syrope
    rows = [r for r in model.syrope_ic if line_id in r.line_ids]
    if len(rows) > 1:
        raise InputError(f"line {line_id} is in {len(rows)} SYROPE IC rows (lines {rows[0].line} and "
                         f"{rows[1].line})", model.path, rows[1].line, "Line(s)")
    tmax0, tmean0 = (rows[0].tmax0, rows[0].tmean0) if rows else (0.0, -1.0)
    try:
        law = SyropeLaw(SyropeShape[cfg.shape], cfg.k1, cfg.k2, lt.ea.dynamic[0], lt.ea.dynamic[1],
                        ba_parts[0], ba_parts[1] if len(ba_parts) > 1 else 0.0, np.array(cfg.owc.x),
                        np.array(cfg.owc.y), tmax0, tmean0)
    except ParameterError as exc:
        where = (model.path, rows[0].line, "Tmax0") if rows and exc.name == "Tmax0" else (model.path, lt.line, "EA")
        raise InputError(f"line type {lt.name} (Syrope file {cfg.path}): {exc}", *where) from exc
    return Syrope(law)


def _seabed_friction(model: Model) -> dict:
    """The seabed friction coefficients of the OPTIONS: MoorDyn-C's FrictionCoefficient (one μ for the whole
    velocity along the seabed), or MoorDyn-F's MU_KT and MU_KA (transverse and axial parts apart)."""
    opts = model.options
    mu_t, mu_a, mu = float(opts["MU_KT"]), float(opts["MU_KA"]), float(opts["FrictionCoefficient"])
    if mu_t == 0 and mu_a == 0:
        return {"seabed_friction": mu}
    if mu > 0:
        name = "MU_KT" if mu_t > 0 else "MU_KA"
        raise InputError(f"{name} (MoorDyn-F's seabed friction, per direction) and FrictionCoefficient = {mu:g} "
                         f"(MoorDyn-C's) are both given: give one of them", model.path, opts.line_of(name), name)
    return {"seabed_friction": mu_t, "seabed_friction_axial": mu_a}


def _check_syrope_ic(model: Model) -> None:
    """Every line of a SYROPE IC row is a Syrope rope (when any line type is one; else the section is
    ignored, as MoorDyn ignores it)."""
    types = {ln.id: ln.line_type for ln in model.lines}
    if not any(lt.ea.kind is StiffnessKind.SYROPE for lt in types.values()):
        return
    for row in model.syrope_ic:
        for i in row.line_ids:
            if types[i].ea.kind is not StiffnessKind.SYROPE:
                raise InputError(f"SYROPE IC: line {i} (line type {types[i].name}) is not a Syrope rope",
                                 model.path, row.line, "Line(s)")


def _line_ends(model: Model, ln, points: list, rods: list) -> list[int]:
    ends = []
    n_points = len(model.points)
    for end, name in ((ln.end_a, "AttachA"), (ln.end_b, "AttachB")):
        if end.kind is AttachmentKind.ROD_END:
            ends.append(_rod_end_point(model, ln, end, name, points, rods))
            continue
        if not (1 <= end.id <= n_points):
            raise InputError(f"line {ln.id} refers to point {end.id}, which does not exist", model.path, ln.line, name)
        ends.append(end.id - 1)
    return ends


def _lines(model: Model, environment: Environment, points: list[SystemPoint], rods: list) -> list[SystemLine]:
    p = model.options.pmf_order
    k = model.options.pmf_elements_per_segment
    _check_syrope_ic(model)
    lines = []
    for ln in model.lines:
        a, b = _line_ends(model, ln, points, rods)
        A, B = points[a].position, points[b].position
        L = ln.unstretched_length
        if not (L > 0):
            raise InputError(f"unstretched length {L} must be positive", model.path, ln.line, "UnstrLen")
        if ln.n_segments < 1:
            raise InputError(f"NumSegs {ln.n_segments} must be >= 1", model.path, ln.line, "NumSegs")
        direction = B - A if np.linalg.norm(B - A) > 0 else np.array([1.0, 0.0, 0.0])
        section = _section(model, ln.line_type, ln.n_segments, L, ln.id)
        try:
            basis = LineBasis.build(Mesh1D.uniform(L, ln.n_segments * k, p), straight(A, A + direction, L))
            # MoorDyn's friction damping acts per node, i.e. per segment length L/N; every line (with or
            # without bending stiffness) is wet below the free surface of its environment only
            cable = Cable(basis, section, environment, friction_length=L / ln.n_segments,
                          friction_static_scale=float(model.options["StatDynFricScale"]))
        except (ParameterError, ValueError, ArithmeticError) as exc:
            raise InputError(f"line {ln.id} (line type {ln.line_type.name}, line {ln.line_type.line}): {exc}",
                             model.path, ln.line) from exc
        points[a].attached.append((len(lines), 0))
        points[b].attached.append((len(lines), 1))
        lines.append(SystemLine(ln.id, cable, ln.n_segments, a, b, k * p, L))
    return lines
