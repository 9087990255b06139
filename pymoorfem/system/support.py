"""Which parts of a parsed MoorDyn model the finite-element model supports, with file:line for each.

:func:`unsupported_features` lists what the finite-strain model cannot (yet) represent; the system builder
raises the first of them (or all, with :func:`describe`). :func:`feature_warnings` lists inputs that
are accepted but handled differently from MoorDyn (e.g. ``fileIC``: pymoorfem computes its own
equilibrium). :func:`describe` is the text of ``pymoorfem check FILE``.

Supported: line types with constant EA, or an EA table file (tension vs strain); constant, −ζ or curve BA;
MoorDyn's viscoelastic ropes; MoorDyn's Syrope ropes (EA = SYROPE:<file>|α|β and the SYROPE IC section);
constant EI or an EI table file (moment vs curvature) (bending stiffness; line ends pinned, or cantilevered on rods); Fixed, Coupled, Free and Body points;
bodies and rods of every MoorDyn type (:mod:`pymoorfem.system.bodies`), lines on rod ends (pinned; a line with EI
is cantilevered: on prescribed, free and pinned rods and rods on bodies, and on zero-length rods only when they
are Free, MoorDyn's joints), EXTERNAL LOADS; FAILURE rows and BreakLine;
seabed contact with MoorDyn-C's friction (FrictionCoefficient, FricDamp, StatDynFricScale) and MoorDyn-F's
(MU_KT, MU_KA with CV, MC); every MoorDyn-C wave mode but WaveKin 6 and every current mode (Currents 0–5),
MoorDyn-F WaterKin files without waves and SEASTATE (the host's kinematics), 3-D seabeds (SeafloorFile,
MoorDyn-F's WtrDpth file); every OUTPUTS channel on lines, points and bodies. Refused: VIV (Cl > 0).

Line-type properties are checked only for line types used by at least one line.
"""
from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

from ..errors import PymoorfemError, UnsupportedFeatureError
from ..io.model import (
    AttachmentKind, BodyKind, Model, PointKind, RodKind, StiffnessKind,
)

__all__ = ["unsupported_features", "feature_warnings", "FeatureWarning", "creation_error", "describe"]



@dataclass(frozen=True)
class FeatureWarning:
    """An input accepted but not honoured as MoorDyn would (``path:line: feature: detail``)."""

    feature: str
    path: str
    line: int | None
    detail: str

    def __str__(self) -> str:
        where = self.path if self.line is None else f"{self.path}:{self.line}"
        return f"{where}: {self.feature}: {self.detail}"


def _used_line_types(model: Model):
    used = {ln.line_type.name for ln in model.lines}
    return [lt for lt in model.line_types if lt.name in used]


def unsupported_features(model: Model) -> list[UnsupportedFeatureError]:
    """Each feature of ``model`` the finite-element model does not support, in file order.

    Returns
    -------
    list of UnsupportedFeatureError
        ``err.feature`` names the feature; ``err.path``, ``err.line``, ``err.field`` locate it.
    """
    path = model.path
    out: list[UnsupportedFeatureError] = []

    def add(feature: str, line: int | None, field: str | None, detail: str = "") -> None:
        out.append(UnsupportedFeatureError(feature, path, line, field, detail))

    for lt in _used_line_types(model):
        if lt.ea.kind in (StiffnessKind.VISCOELASTIC, StiffnessKind.SYROPE) and not lt.ei.is_zero:
            add(f"{lt.ea.kind.value} rope with bending stiffness", lt.line, "EI",
                f"line type {lt.name}: EA = {lt.ea.text}, EI = {lt.ei.text}")
        if lt.cl != 0.0:
            add("VIV", lt.line, "Cl", f"line type {lt.name}: Cl = {lt.cl:g}")

    kinds = {b.id: b.kind for b in model.bodies}
    for rod in model.rods:
        if rod.kind is RodKind.BODY_PINNED and kinds.get(rod.body_id) is BodyKind.COUPLED_PINNED:
            add("rod pinned to a CoupledPinned body", rod.line, "Attachment", f"rod {rod.id} ({rod.attachment_text})")
    for point in model.points:
        if point.kind is PointKind.TURBINE:
            add("Turbine<n> attachment (FAST.Farm)", point.line, "Attachment",
                f"point {point.id} is {point.attachment_text}")
    rods = {r.id: r for r in model.rods}
    for line in model.lines:
        if not line.line_type.ei.is_zero:
            for field, end in (("AttachA", line.end_a), ("AttachB", line.end_b)):
                rod = rods.get(end.id) if end.kind is AttachmentKind.ROD_END else None
                if rod is not None and _zero_length(rod) and rod.kind is not RodKind.FREE:
                    add("line with EI cantilevered on a zero-length rod that is not free", line.line, field,
                        f"line {line.id} end {end.text}: rod {rod.id} is {rod.attachment_text} with no length; "
                        f"only a Free zero-length rod turns to balance its lines' moments (MoorDyn's joint)")
    attached = {end.id for line in model.lines for end in (line.end_a, line.end_b)
                if end.kind is AttachmentKind.POINT}
    for point in model.points:
        if point.kind is PointKind.FREE and point.id not in attached:
            add("free point with no line attached", point.line, "Attachment",
                f"point {point.id} is Free but no line holds it (it would fall or float away)")
    for extra in model.extra_sections:
        if extra.name == "EXTERNAL LOADS":
            continue
        add(f"{extra.name} section (MoorDyn-F)", extra.line, extra.name, f"{len(extra.rows)} rows")

    opts = model.options
    out.extend(_water_features(model))
    if max(opts["FrictionCoefficient"], opts["MU_KT"], opts["MU_KA"]) > 0 and opts["StatDynFricScale"] <= 0:
        add("static/dynamic seabed friction (StatDynFricScale = 0)", opts.line_of("StatDynFricScale"),
            "StatDynFricScale", "StatDynFricScale = 0 gives no friction below the kinetic level; use a positive ratio")

    out.sort(key=lambda e: (e.line is None, e.line or 0))
    return out


def _water_features(model: Model) -> list[UnsupportedFeatureError]:
    """The water inputs the model cannot represent: WaveKin 6 (no file format), MoorDyn-F WaterKin files
    with their own wave grid (WaveKinMod 1, 2) or SeaState's current (CurrentMod 2)."""
    opts, out = model.options, []
    if opts["WaveKin"] == 6:
        out.append(UnsupportedFeatureError("wave kinematics", model.path, opts.line_of("WaveKin"), "WaveKin",
                                           "WaveKin = 6 (a velocity/acceleration/elevation grid) has no input file "
                                           "format in MoorDyn-C"))
    waterkin = model.water.waterkin if model.water is not None else None
    if waterkin is not None:
        for name, value, refused in (("WaveKinMod", waterkin.wave_mode, (1, 2)),
                                     ("CurrentMod", waterkin.current_mode, (2,))):
            if value in refused:
                out.append(UnsupportedFeatureError(
                    "MoorDyn-F water kinematics", model.path, opts.line_of("WaterKin"), "WaterKin",
                    f"{waterkin.path}:{waterkin.lines[name]}: {name} = {value}; WaveKinMod 0 with CurrentMod 0 or "
                    f"1 (or WaterKin SEASTATE: the host's kinematics) is supported"))
    return out


def _zero_length(rod) -> bool:
    """A rod of no length (NumSegs 0, or its two ends in one place): it has no axis of its own."""
    return rod.n_segments == 0 or tuple(rod.end_a) == tuple(rod.end_b)


def feature_warnings(model: Model) -> list[FeatureWarning]:
    """Inputs that are accepted but handled differently from MoorDyn."""
    path = model.path
    opts = model.options
    out: list[FeatureWarning] = []
    if opts.is_set("fileIC") and opts["fileIC"]:
        out.append(FeatureWarning("fileIC", path, opts.line_of("fileIC"),
                                  f"{opts['fileIC']!r} is not loaded; pymoorfem computes its own static "
                                  f"equilibrium"))
    if opts["ICgenDynamic"] == 1:
        out.append(FeatureWarning("ICgenDynamic", path, opts.line_of("ICgenDynamic"),
                                  "dynamic relaxation is not used; pymoorfem solves the static equilibrium "
                                  "with Newton"))
    if opts.is_set("tScheme"):
        out.append(FeatureWarning("tScheme", path, opts.line_of("tScheme"),
                                  f"{opts['tScheme']} ignored: pymoorfem integrates with generalised-alpha"))
    if model.format_version == "v1" and any(p.kind is PointKind.COUPLED for p in model.points):
        first = next(p for p in model.points if p.kind is PointKind.COUPLED)
        out.append(FeatureWarning("v1 Vessel points", path, first.line,
                                  "v1 Vessel coordinates are relative to the platform; they are used as "
                                  "absolute Coupled point positions (as MoorDyn v2 does)"))
    out.extend(_syrope_warnings(model))
    for unknown in opts.unknown:
        out.append(FeatureWarning("unknown option", path, unknown.line, f"{unknown.name} = {unknown.text} ignored"))
    out.sort(key=lambda w: (w.line is None, w.line or 0))
    return out


def _syrope_warnings(model: Model) -> list[FeatureWarning]:
    """A SYROPE IC section without Syrope line types (MoorDyn warns and ignores it), and Syrope lines
    without a SYROPE IC row (MoorDyn 2.7.2 crashes on them; pymoorfem starts them at rest on their OWC)."""
    out = []
    syrope_types = {lt.name for lt in model.line_types if lt.ea.kind is StiffnessKind.SYROPE}
    if model.syrope_ic and not syrope_types:
        out.append(FeatureWarning("SYROPE IC", model.path, model.section_lines.get("SYROPE IC"),
                                  "no line type is a Syrope rope: the section is ignored (as MoorDyn does)"))
    given = {i for row in model.syrope_ic for i in row.line_ids}
    for ln in model.lines:
        if ln.line_type.name in syrope_types and ln.id not in given:
            out.append(FeatureWarning("Syrope rope without SYROPE IC", model.path, ln.line,
                                      f"line {ln.id}: a virgin rope, at rest on its original working curve after "
                                      f"the static solve (MoorDyn 2.7.2 needs a SYROPE IC row for it)"))
    return out


def creation_error(model: Model) -> PymoorfemError | None:
    """What ``Create`` would raise for ``model`` (None when it accepts it): the system is built exactly as
    Create builds it (objects, unknowns, initial shapes, output channels), without stepping and without
    creating any output file.  An unexpected exception is returned too, never raised."""
    from .recording import ChannelEvaluator   # imported here: the builder imports this module
    from .system import System
    try:
        ChannelEvaluator(System.from_model(model))
    except PymoorfemError as exc:
        return exc
    except Exception as exc:  # Create reports it as MoorDyn's unhandled error: so does check
        return PymoorfemError(f"{type(exc).__name__}: {exc}")
    return None


def describe(model: Model) -> str:
    """Human summary of a model for ``pymoorfem check FILE``: what it holds, and whether ``Create`` accepts
    it ("supported: yes" only when the system builds, :func:`creation_error`)."""
    points = Counter(p.kind.value for p in model.points)
    bodies = Counter(b.kind.value for b in model.bodies)
    outputs = Counter(o.object_kind.value for o in model.outputs)
    lines = [
        f"{model.path}",
        f"  title: {model.title}",
        f"  format: MoorDyn {model.format_version}",
        f"  line types: {len(model.line_types)} ({', '.join(lt.name for lt in model.line_types)})",
        f"  lines: {len(model.lines)}"
        + (f" ({sum(ln.n_segments for ln in model.lines)} segments, "
           f"{sum(ln.unstretched_length for ln in model.lines):.6g} m unstretched)" if model.lines else ""),
        f"  points: {len(model.points)}" + (f" ({_counts(points)})" if points else ""),
        f"  bodies: {len(model.bodies)}" + (f" ({_counts(bodies)})" if bodies else ""),
        f"  rod types: {len(model.rod_types)}, rods: {len(model.rods)}",
        f"  failures: {len(model.failures)}",
        f"  outputs: {len(model.outputs)}" + (f" ({_counts(outputs)})" if outputs else ""),
    ]
    given = model.options.given
    lines.append(f"  options set: {len(given)}")
    for name, ov in given.items():
        lines.append(f"    {name} = {ov.text}  (line {ov.line})")
    if model.current_profile is not None:
        lines.append(f"  current profile: {len(model.current_profile.z)} rows from {model.current_profile.path}")
    lines.extend(_describe_water(model))
    unsupported = unsupported_features(model)
    warnings = feature_warnings(model)
    refused = None if unsupported else creation_error(model)
    if unsupported:
        lines.append(f"  supported: no, {len(unsupported)} unsupported feature(s)")
    else:
        lines.append("  supported: " + ("yes" if refused is None else "no, Create refuses it"))
    for err in unsupported:
        lines.append(f"    unsupported: {err}")
    if refused is not None:
        lines.append(f"    error ({int(refused.code)}): {refused}")
    for w in warnings:
        lines.append(f"    note: {w}")
    return "\n".join(lines)


def _describe_water(model: Model) -> list[str]:
    """The water and seabed inputs, one line each."""
    water = model.water
    if water is None:
        return []
    out = []
    kin = water.files
    if kin.wave_kin or kin.currents:
        read = [d.path for d in (kin.grid, kin.elevation, kin.frequencies, kin.dynamic_current, kin.current_4d)
                if d is not None]
        out.append(f"  water kinematics: WaveKin {int(kin.wave_kin)} ({kin.wave_kin.name}), Currents "
                   f"{int(kin.currents)} ({kin.currents.name})" + (f" from {', '.join(read)}" if read else ""))
    if water.waterkin_source.name != "NONE":
        where = f" ({water.waterkin.path})" if water.waterkin is not None else ""
        out.append(f"  MoorDyn-F water kinematics: {water.waterkin_source.value}{where}")
    if water.bathymetry is not None:
        b = water.bathymetry
        out.append(f"  seabed: {b.x.size} x {b.y.size} bathymetry grid from {b.path}")
    return out


def _counts(counter: Counter) -> str:
    return ", ".join(f"{n} {k.replace('_', ' ')}" for k, n in sorted(counter.items()))

