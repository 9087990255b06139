"""The variables of a mooring FMU: the single source of truth of the build and of the binary.

:func:`variables` computes the variable list from the parsed :class:`~pymoorfem.io.model.Model`.
The build (:mod:`pymoorfem.abi.fmu_build`) writes ``modelDescription.xml`` from it, and the binary
(:mod:`pymoorfem.abi.fmu`) recomputes it at instantiation from the input file in ``resources/``;
the instantiation token (:func:`token`, the FMI 2 GUID) is a hash of that list, so an XML, a
binary and resources that do not belong together are refused.

* value reference 0: ``time`` (FMI 3 only: the independent variable);
* inputs, in MoorDyn's coupled-DOF order (:class:`pymoorfem.system.dofmap.CoupledLayout`: bodies,
  then rods, then points, each in file order): positions ``body<i>_x, _y, _z, _roll, _pitch, _yaw`` (m, rad;
  start = the file's values) and ``point<j>_x, _y, _z``; then the velocities ``body<i>_vx …
  _vyaw``, ``point<j>_vx …`` (start 0);
* outputs: the load of the mooring on each coupled DOF, ``body<i>_fx, _fy, _fz, _mroll, _mpitch,
  _myaw``, ``point<j>_fx, _fy, _fz`` (N, N·m, global frame), then ``line<k>_fairlead_tension`` and
  ``line<k>_anchor_tension`` for every line (N), then the state of every free body, ``body<i>_x …
  _yaw`` and ``body<i>_vx … _vyaw`` (m, rad, m/s, rad/s; MoorDyn's GetBodyState);
* parameters: every pymoorfem option of the option table (:data:`pymoorfem.io.options.OPTIONS`,
  dialect ``pymoorfem``), start = the file's value or the table default, checked with the table's
  own range check when set (:func:`check_parameter`).  ``pmf_material`` is a String parameter;
* the host's wave kinematics, last, when the model takes them (``WaveKin 1``, MoorDyn-F's ``WaterKin
  SEASTATE``), at MoorDyn's node list of ``ExternalWaveKinGetCoordinates`` (n nodes: every line's
  nodes 0…N, every point, the ground body, every body; :func:`pymoorfem.system.water.host_node_count`):
  the nodes' current positions (outputs, m), the fluid velocity U (inputs, m/s, start 0) and
  acceleration dU/dt (inputs, m/s2, start 0) at each node.  FMI 3: three Float64 arrays of shape
  (n, 3), ``wavekin_position``, ``wavekin_velocity``, ``wavekin_acceleration`` (row-major: node i's
  x, y, z at 3 i … 3 i + 2).  FMI 2: scalars in the same order, ``wavekin<i>_x, _y, _z`` for every
  node i = 1…n, then ``wavekin<i>_ux, _uy, _uz``, then ``wavekin<i>_ax, _ay, _az``.

:class:`Layout` holds the value-reference tables the binary derives from the list.  An instance keeps
its values in one list of *slots*: a scalar variable has one slot (its value reference), an FMI 3
array 3 n consecutive slots; the FMI 2 scalars of the wave kinematics take the slots of the FMI 3
arrays, so both versions share one slot layout.
"""
from __future__ import annotations

import enum
import hashlib
import itertools
import math
import uuid
from dataclasses import dataclass
from typing import Any

from pymoorfem.io.model import BodyKind, Model
from pymoorfem.io.options import OPTIONS, Dialect, Material, OptionSpec, OptionType
from pymoorfem.system.dofmap import CoupledLayout
from pymoorfem.system.water import host_node_count

__all__ = ["Causality", "Variable", "VarKind", "variables", "coupled_dof_names", "parameter_specs", "token",
           "Layout", "check_parameter", "option_value"]


class Causality(str, enum.Enum):
    INDEPENDENT = "independent"
    INPUT = "input"
    OUTPUT = "output"
    PARAMETER = "parameter"


@dataclass(frozen=True)
class Variable:
    """One FMU variable.

    ``type`` is ``"Real"``, ``"Integer"`` or ``"String"`` (FMI 3: Float64, Int32, String).
    ``role`` says where the value lives: ``"time"``, ``"x"`` / ``"xd"`` (coupled position /
    velocity ``index``), ``"f"`` (load ``index``), ``"fairlead"`` / ``"anchor"`` (line ``index``,
    0-based) or ``"option"`` (the option ``option``).
    """

    name: str
    vr: int
    type: str
    causality: Causality
    variability: str
    start: Any
    unit: str | None
    description: str
    role: str
    index: int = -1
    option: str | None = None
    #: the array's dimensions (FMI 3 arrays), () for a scalar
    shape: tuple[int, ...] = ()

    @property
    def size(self) -> int:
        """The number of values (slots) of the variable."""
        return math.prod(self.shape)

    @property
    def initial(self) -> str | None:
        if self.causality is Causality.OUTPUT:
            return "calculated"
        if self.causality is Causality.PARAMETER:
            return "exact"
        return None


_BODY_POS = (("x", "m", "surge position"), ("y", "m", "sway position"), ("z", "m", "heave position"),
             ("roll", "rad", "roll angle"), ("pitch", "rad", "pitch angle"), ("yaw", "rad", "yaw angle"))
_BODY_VEL = (("vx", "m/s", "surge velocity"), ("vy", "m/s", "sway velocity"), ("vz", "m/s", "heave velocity"),
             ("vroll", "rad/s", "roll rate"), ("vpitch", "rad/s", "pitch rate"), ("vyaw", "rad/s", "yaw rate"))
_BODY_LOAD = (("fx", "N", "force x"), ("fy", "N", "force y"), ("fz", "N", "force z"),
              ("mroll", "N.m", "moment about x"), ("mpitch", "N.m", "moment about y"),
              ("myaw", "N.m", "moment about z"))
_UNITS = {"m": "m", "s": "s", "-": None}


def _coupled_objects(model: Model) -> list[tuple[str, int, tuple[float, ...]]]:
    """(prefix, number of DOFs, start positions) of each coupled object, in MoorDyn's DOF order
    (:class:`pymoorfem.system.dofmap.CoupledLayout`): a Coupled rod has 6 (``rod<i>_x`` … ``_yaw``), a
    CoupledPinned rod 3 (``rod<i>_x, _y, _z``: its end A)."""
    return [(f"{o.kind.value}{o.id}", o.size, o.start) for o in CoupledLayout.from_model(model).objects]


def coupled_dof_names(model: Model) -> list[str]:
    """The position input names, in coupled-DOF order (``body1_x`` … ``point6_z``)."""
    return CoupledLayout.from_model(model).names


def parameter_specs() -> tuple[OptionSpec, ...]:
    """The options exposed as FMU parameters: pymoorfem's own rows of the option table."""
    return tuple(s for s in OPTIONS if s.dialect is Dialect.PYMOORFEM)


def _option_start(spec: OptionSpec, value) -> Any:
    if spec.kind is OptionType.MATERIAL:
        return value.value if isinstance(value, Material) else str(value)
    if spec.kind is OptionType.INT:
        return int(value)
    if spec.kind is OptionType.FLOAT:
        return float(value)
    return str(value)


_FMI_TYPE = {OptionType.INT: "Integer", OptionType.FLOAT: "Real", OptionType.MATERIAL: "String",
             OptionType.STRING: "String"}


def _dof_variables(objs, table, role: str, vr) -> list[Variable]:
    """One Real variable per coupled DOF: positions (``role`` "x", start = the file's value),
    velocities ("xd", start 0) or loads ("f", outputs)."""
    out, dof = [], 0
    causality = Causality.OUTPUT if role == "f" else Causality.INPUT
    for prefix, n, start in objs:
        for j in range(n):
            name, unit, what = table[j]
            value = start[j] if role == "x" else 0.0 if role == "xd" else None
            text = f"mooring load on {prefix}: {what}" if role == "f" else f"{prefix} {what}"
            out.append(Variable(f"{prefix}_{name}", next(vr), "Real", causality, "continuous", value, unit,
                                f"{text} (global frame)", role, dof))
            dof += 1
    return out


def variables(model: Model, fmi_version: int = 2) -> tuple[Variable, ...]:
    """Every variable of the FMU of ``model`` for FMI ``fmi_version``, ordered by value reference (vr 0 is
    ``time``); the versions differ only in the wave kinematics (arrays in FMI 3)."""
    objs = _coupled_objects(model)
    out = [Variable("time", 0, "Real", Causality.INDEPENDENT, "continuous", None, "s",
                    "simulation time", "time")]
    vr = itertools.count(1)
    for table, role in ((_BODY_POS, "x"), (_BODY_VEL, "xd"), (_BODY_LOAD, "f")):
        out += _dof_variables(objs, table, role, vr)
    for k, line in enumerate(model.lines):
        out.append(Variable(f"line{line.id}_fairlead_tension", next(vr), "Real", Causality.OUTPUT,
                            "continuous", None, "N", f"line {line.id} tension at end B (fairlead)",
                            "fairlead", k))
    for k, line in enumerate(model.lines):
        out.append(Variable(f"line{line.id}_anchor_tension", next(vr), "Real", Causality.OUTPUT,
                            "continuous", None, "N", f"line {line.id} tension at end A (anchor)",
                            "anchor", k))
    for k, body in enumerate(b for b in model.bodies if b.kind is BodyKind.FREE):
        for j, (name, unit, what) in enumerate(_BODY_POS + _BODY_VEL):
            out.append(Variable(f"body{body.id}_{name}", next(vr), "Real", Causality.OUTPUT, "continuous", None,
                                unit, f"free body{body.id} {what} (global frame)", "body_state", 12 * k + j))
    for spec in parameter_specs():
        out.append(Variable(spec.name, next(vr), _FMI_TYPE[spec.kind], Causality.PARAMETER, "fixed",
                            _option_start(spec, model.options[spec.name]), _UNITS.get(spec.unit),
                            spec.doc, "option", option=spec.name))
    out += _wave_kinematics_variables(host_node_count(model), fmi_version, len(out))
    return tuple(out)


#: (role, causality, unit, what, FMI 2 component suffixes) of the host's wave kinematics
_WAVEKIN = (("wavekin_position", Causality.OUTPUT, "m", "position of node", ("x", "y", "z")),
            ("wavekin_velocity", Causality.INPUT, "m/s", "fluid velocity U at node", ("ux", "uy", "uz")),
            ("wavekin_acceleration", Causality.INPUT, "m/s2", "fluid acceleration dU/dt at node",
             ("ax", "ay", "az")))


def _wave_kinematics_variables(n: int, fmi_version: int, first_vr: int) -> list[Variable]:
    """The host's wave kinematics at MoorDyn's n nodes: three (n, 3) arrays (FMI 3) or 9 n scalars (FMI 2),
    in the slot order of the arrays (module docstring)."""
    out, vr = [], itertools.count(first_vr)
    if n == 0:
        return out
    for role, causality, unit, what, suffixes in _WAVEKIN:
        start = None if causality is Causality.OUTPUT else 0.0
        if fmi_version == 3:
            start = None if start is None else (0.0,) * (3 * n)
            out.append(Variable(role, next(vr), "Real", causality, "continuous", start, unit,
                                f"{what}s 1..{n} of MoorDyn's list (ExternalWaveKinGetCoordinates), x y z "
                                f"each (global frame)", role, shape=(n, 3)))
            continue
        for i in range(n):
            for j, c in enumerate(suffixes):
                out.append(Variable(f"wavekin{i + 1}_{c}", next(vr), "Real", causality, "continuous", start,
                                    unit, f"{what} {i + 1} of MoorDyn's list (ExternalWaveKinGetCoordinates), "
                                    f"{'xyz'[j]} (global frame)", role, 3 * i + j))
    return out


def token(model_identifier: str, fmi_version: int, variables_: tuple[Variable, ...]) -> str:
    """The FMI 2 GUID / FMI 3 instantiation token: a hash of everything the binary relies on."""
    h = hashlib.sha256(f"pymoorfem-fmu/1|{model_identifier}|{int(fmi_version)}".encode())
    for v in variables_:
        h.update((f"\n{v.vr}|{v.name}|{v.type}|{v.causality.value}|{v.variability}|{v.start!r}"
                 + (f"|{v.shape}" if v.shape else "")).encode())
    return "{" + str(uuid.UUID(bytes=h.digest()[:16], version=4)) + "}"


class VarKind(enum.IntEnum):
    """Where a value reference's value goes, for the fast paths of get/set."""

    TIME = 0
    INPUT = 1
    OUTPUT = 2
    PARAMETER = 3


class Layout:
    """Per-FMU constants: the variables and the value-reference tables derived from them.

    The values of an instance are one list indexed by slot (= value reference for a scalar): ``[0]``
    time, then ``[x0:xd0]`` the coupled positions, ``[xd0:f0]`` the velocities, ``[f0:fair0]`` the loads,
    ``[fair0:anch0]`` the fairlead tensions, ``[anch0:body0]`` the anchor tensions, ``[body0:body0 +
    12 · len(free_bodies)]`` the free bodies' states, then the parameters, then (``nwave`` > 0) the host's
    wave kinematics: ``[wave_x0:wave_u0]`` the nodes' positions, ``[wave_u0:wave_a0]`` U and
    ``[wave_a0:wave_a0 + 3 nwave]`` dU/dt, node-major.
    """

    def __init__(self, model: Model, model_identifier: str, fmi_version: int):
        self.model = model
        self.variables = variables(model, fmi_version)
        self.token = token(model_identifier, fmi_version, self.variables)
        vs = self.variables
        if any(v.vr != i for i, v in enumerate(vs)):
            raise RuntimeError("FMU variables must be numbered 0, 1, 2, ... in order")
        self.n = sum(1 for v in vs if v.role == "x")
        self.nlines = len(model.lines)
        self.x0 = 1
        self.xd0 = 1 + self.n
        self.f0 = 1 + 2 * self.n
        self.fair0 = 1 + 3 * self.n
        self.anch0 = self.fair0 + self.nlines
        self.body0 = self.anch0 + self.nlines
        #: the numbers (file ids) of the free bodies whose states are outputs
        self.free_bodies = [b.id for b in model.bodies if b.kind is BodyKind.FREE]
        self.nvr = len(vs)
        self.type = [v.type for v in vs]
        self.kind = [VarKind.TIME if v.role == "time" else
                     VarKind.INPUT if v.causality is Causality.INPUT else
                     VarKind.OUTPUT if v.causality is Causality.OUTPUT else VarKind.PARAMETER for v in vs]
        self.by_type = {t: frozenset(v.vr for v in vs if v.type == t) for t in ("Real", "Integer", "String")}
        self.inputs = frozenset(v.vr for v in vs if v.causality is Causality.INPUT)
        self.outputs = frozenset(v.vr for v in vs if v.causality is Causality.OUTPUT)
        self.params = [v for v in vs if v.role == "option"]
        self.spec = {s.name: s for s in parameter_specs()}
        self.file_values = {v.option: v.start for v in self.params}
        self._slots(vs)
        self.nwave = host_node_count(model)
        first = {role: next((self.slot[v.vr] for v in vs if v.role == role), self.nslots) for role, *_ in _WAVEKIN}
        self.wave_x0, self.wave_u0, self.wave_a0 = (first[role] for role, *_ in _WAVEKIN)

    def _slots(self, vs) -> None:
        """The slot of each variable, the slots' types and start values (arrays after every scalar)."""
        self.slot, self.slot_type, self.starts = [], [], []
        for v in vs:
            self.slot.append(len(self.starts))
            size = v.size
            self.slot_type += [v.type] * size
            if v.shape:
                self.starts += list(v.start) if v.start is not None else [0.0] * size
            else:
                self.starts.append(0.0 if v.start is None else v.start)
        self.nslots = len(self.starts)
        self.first_array = next((v.vr for v in vs if v.shape), self.nvr)
        if any(not v.shape for v in vs[self.first_array:]):
            raise RuntimeError("FMU array variables must come after every scalar variable")

    def slots(self, vrs) -> list[int]:
        """The slots of the values of the (valid) value references ``vrs``, in order."""
        if not vrs or max(vrs) < self.first_array:
            return list(vrs)
        out, slot, vs = [], self.slot, self.variables
        for r in vrs:
            out += range(slot[r], slot[r] + vs[r].size) if r >= self.first_array else [r]
        return out


def check_parameter(var: Variable, value):
    """``value`` for parameter ``var`` as stored, after the option table's own check; ValueError
    naming the parameter and what was expected otherwise."""
    spec = next(s for s in parameter_specs() if s.name == var.option)
    if spec.kind is OptionType.MATERIAL:
        try:
            return Material(str(value).lower()).value
        except ValueError:
            raise ValueError(f"invalid {var.name} = {value!r}: expected "
                             f"{' or '.join(m.value for m in Material)}") from None
    if spec.kind is OptionType.FLOAT and not math.isfinite(value):
        raise ValueError(f"invalid {var.name} = {value!r}: expected a finite number")
    if spec.check is not None:
        problem = spec.check(value)
        if problem is not None:
            raise ValueError(f"invalid {var.name} = {value!r}: expected {problem}")
    return value


def option_value(spec: OptionSpec, value):
    """The Python value handed to the backend's ``SetOption`` (as :class:`~pymoorfem.io.options.Options`
    would give it)."""
    return Material(value) if spec.kind is OptionType.MATERIAL else value
