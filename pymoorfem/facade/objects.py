"""The ``moordyn`` module's per-object getters: MoorDyn's Body.h, Point.h and Line.h over pymoorfem's
bodies, points and finite-element lines. Node indices are MoorDyn's 0…N; node quantities are taken at the
element vertices that are MoorDyn's nodes (:mod:`pymoorfem.physics.lumped` for its lumped ones)."""
from __future__ import annotations

import numpy as np

from ..physics.materials import MaterialLaw
from ..system.bending import line_vertex_bending, set_line_pressure
from .core import (ERRCODE_INVALID_VALUE, ERRCODE_SUCCESS, _POINT_TYPES, _BODY_TYPES, _ROD_TYPES, _fail, _guard,
                   _integer, _Line, _Point, _Body, _Rod, _non_implemented)

# ---------------------------------------------------------------------- Body.h
def _b(instance) -> _Body:
    if not isinstance(instance, _Body):
        _fail("not a body", ERRCODE_INVALID_VALUE)
    return instance


def GetBodyID(instance):
    return _b(instance).body.id


def GetBodyType(instance):
    return _BODY_TYPES[_b(instance).body.kind]


def GetBodyState(instance):
    b = _b(instance).body
    return tuple(map(float, b.pose)), tuple(map(float, b.rates))


def GetBodyPos(instance):
    return tuple(map(float, _b(instance).body.pose[:3]))


def GetBodyAngle(instance):
    return tuple(map(float, _b(instance).body.pose[3:]))


def GetBodyVel(instance):
    return tuple(map(float, _b(instance).body.rates[:3]))


def GetBodyAngVel(instance):
    return tuple(map(float, _b(instance).body.rates[3:]))


def GetBodyForce(instance):
    return tuple(map(float, _b(instance).body.force))


def _matrix(m) -> tuple:
    return tuple(tuple(float(v) for v in row) for row in m)


def GetBodyM(instance):
    """The body's mass matrix with added mass about its reference point, world axes [kg, kg·m, kg·m²] (6×6):
    that of its own terms (core, points, rods on it), as the kernels' Newton block in c_M. The lines'
    inertia is not lumped onto it (MoorDyn adds the line end nodes' mass)."""
    b = _b(instance)
    return _matrix(b.inst.system.object_mass_matrix("body", b.index))


UseBodyVTK = _non_implemented("UseBodyVTK")


# ---------------------------------------------------------------------- Rod.h
def _r(instance) -> _Rod:
    if not isinstance(instance, _Rod):
        _fail("not a rod", ERRCODE_INVALID_VALUE)
    return instance


def GetRodID(instance):
    return _r(instance).rod.id


def GetRodType(instance):
    return _ROD_TYPES[_r(instance).rod.kind]


def GetRodForce(instance):
    """Net force on the rod [N] and, unless it is pinned, the moment about end A [N·m]."""
    return tuple(map(float, _r(instance).rod.force))


def GetRodM(instance):
    """The rod's mass matrix with added mass about end A, world axes (6×6); see :func:`GetBodyM`."""
    r = _r(instance)
    return _matrix(r.inst.system.object_mass_matrix("rod", r.index))


def GetRodN(instance):
    return int(_r(instance).rod.n_segments)


def GetRodNumberNodes(instance):
    return int(_r(instance).rod.n_segments) + 1


def _rod_node(rod, i) -> int:
    i = int(i)
    if not (0 <= i <= rod.n_segments):
        _fail("MoorDyn reported an error", ERRCODE_INVALID_VALUE)
    return i


def GetRodNodePos(instance, i):
    rod = _r(instance).rod
    return tuple(map(float, rod.node_positions()[_rod_node(rod, i)]))


def GetRodNodeVel(instance, i):
    rod = _r(instance).rod
    return tuple(map(float, rod.node_velocities()[_rod_node(rod, i)]))



# ---------------------------------------------------------------------- Point.h
def _p(instance) -> _Point:
    if not isinstance(instance, _Point):
        _fail("not a point", ERRCODE_INVALID_VALUE)
    return instance


def GetPointID(instance):
    return _p(instance).point.id


def GetPointType(instance):
    return _POINT_TYPES[_p(instance).point.kind]


def GetPointPos(instance):
    return tuple(map(float, _p(instance).point.position))


def GetPointVel(instance):
    return tuple(map(float, _p(instance).point.velocity))


def GetPointForce(instance):
    """Net force on the point from its lines and its own weight, buoyancy and loads [N]."""
    return tuple(map(float, _p(instance).point.net_force))


def GetPointM(instance):
    """Mass plus added mass of the point [kg], 3×3."""
    p = _p(instance)
    m = p.point.inertia(p.inst.system.environment)
    return tuple(tuple(float(v) for v in row) for row in m * np.eye(3))


def GetPointNAttached(instance):
    return len(_p(instance).point.attached)


def GetPointAttached(instance, i):
    p = _p(instance)
    att = p.point.attached
    i = _integer(i, "attachment")
    if not (0 <= i < len(att)):
        _fail(f"MoorDyn reported an error: point {p.point.id} has {len(att)} attachments, not {i + 1}",
              ERRCODE_INVALID_VALUE)
    li, end = att[i]
    return p.inst.lines[li], end



# ---------------------------------------------------------------------- Line.h
def _l(instance) -> _Line:
    if not isinstance(instance, _Line):
        _fail("not a line", ERRCODE_INVALID_VALUE)
    return instance


def _node(line: _Line, i) -> int:
    i = _integer(i, "node")
    n = line.line.n_segments
    if not (0 <= i <= n):
        _fail(f"MoorDyn reported an error: there is no node {i} (0 … {n})", ERRCODE_INVALID_VALUE)
    return i


def GetLineID(instance):
    return _l(instance).line.id


def GetLineN(instance):
    return _l(instance).line.n_segments


def GetLineNumberNodes(instance):
    return _l(instance).line.n_segments + 1


def GetLineUnstretchedLength(instance):
    return float(_l(instance).line.unstretched_length)


def SetLineUnstretchedLength(instance, length):
    """Give the line a new unstretched length [m], shared by its segments; its nodes stay where they are
    (:mod:`pymoorfem.system.line_properties`)."""
    l = _l(instance)
    _guard(lambda: l.sys.set_line_unstretched_length(l.index, float(length)),
           "MoorDyn_SetLineUnstretchedLength() failed")
    return ERRCODE_SUCCESS


def SetLineUnstretchedLengthVel(instance, v):
    """Reel the line at ``v`` [m/s] (negative: in): its length changes continuously over the next steps."""
    l = _l(instance)
    _guard(lambda: l.sys.set_line_unstretched_length_rate(l.index, float(v)),
           "MoorDyn_SetLineUnstretchedLengthVel() failed")
    return ERRCODE_SUCCESS


def IsLineConstantEA(instance):
    return _l(instance).line.cable.section.material.law is not MaterialLaw.TABULATED


def GetLineConstantEA(instance):
    return float(_l(instance).line.cable.section.material.ea)


def SetLineConstantEA(instance, ea):
    """Give the line a new constant EA [N] (a tabulated EA keeps its curve, as in MoorDyn)."""
    l = _l(instance)
    _guard(lambda: l.sys.set_line_axial_stiffness(l.index, float(ea)), "MoorDyn_SetLineConstantEA() failed")
    return ERRCODE_SUCCESS


def IsLinePressBend(instance):
    """Whether the bending load of the fluid the line conveys acts (pymoorfem/kernels/bending.h)."""
    return bool(_l(instance).line.pressure_bending)


def SetLinePressBend(instance, flag):
    """Switch the bending load −P A dt/dS of the fluid the line conveys (A = π d²/4) on or off."""
    l = _l(instance)
    set_line_pressure(l.sys, l.index, bending=bool(flag))


def SetLinePressInt(instance, pressures):
    """The pressure of the fluid the line conveys at its nodes 0…N [Pa]."""
    l = _l(instance)
    p = np.asarray(pressures, dtype=float).ravel()
    if p.size != l.line.n_segments + 1 or not np.all(np.isfinite(p)):
        _fail(f"SetLinePressInt: expected {l.line.n_segments + 1} finite pressures, got {p.size}",
              ERRCODE_INVALID_VALUE)
    set_line_pressure(l.sys, l.index, pressure=p)


def GetLineNodePos(instance, i):
    l = _l(instance)
    return tuple(map(float, l.sys.line_positions(l.index)[_node(l, i)]))


def GetLineNodeVel(instance, i):
    l = _l(instance)
    return tuple(map(float, l.sys.line_velocities(l.index)[_node(l, i)]))


def GetLineNodeTen(instance, i):
    """MoorDyn's node tension: the end segment's at the ends, the mean of the two segments inside [N]."""
    l = _l(instance)
    return tuple(map(float, l.sys.line_node_tensions(l.index)[_node(l, i)]))


def _node_vector(getter_name):
    def get(instance, i):
        l = _l(instance)
        k = _node(l, i)
        return tuple(map(float, getattr(l.sys, getter_name)(l.index)[k]))
    return get


GetLineNodeForce = _node_vector("line_node_forces")
GetLineNodeForce.__doc__ = ("Net node force [N]: at the ends the line's force on its end point, inside the "
                            "node lump's mass times its acceleration (pymoorfem.physics.lumped).")
GetLineNodeWeight = _node_vector("line_node_weights")
GetLineNodeWeight.__doc__ = "Weight plus buoyancy of MoorDyn's node lump [N] (pymoorfem.physics.lumped)."
GetLineNodeDrag = _node_vector("line_node_drag")
GetLineNodeDrag.__doc__ = "Morison drag of MoorDyn's node lump at the node's state [N] (pymoorfem.physics.lumped)."
GetLineNodeSeabedForce = _node_vector("line_node_seabed_forces")
GetLineNodeSeabedForce.__doc__ = "Seabed force of MoorDyn's node lump at the node's state [N] (pymoorfem.physics.lumped)."


GetLineNodeBendStiff = _node_vector("line_node_bending_forces")
GetLineNodeBendStiff.__doc__ = ("Bending-stiffness force of MoorDyn's node lump at the node's position [N] "
                                "(pymoorfem.physics.lumped; zero for EI = 0).")


GetLineNodeFroudeKrilov = _node_vector("line_node_froude_krylov")
GetLineNodeFroudeKrilov.__doc__ = ("Froude–Krylov force (with the added mass on the water's acceleration) of "
                                   "MoorDyn's node lump [N] (pymoorfem.physics.lumped).")


def GetLineNodeM(instance, i):
    """Mass plus added mass of MoorDyn's node lump [kg], 3×3 as nested tuples (pymoorfem.physics.lumped)."""
    l = _l(instance)
    k = _node(l, i)
    return tuple(tuple(map(float, row)) for row in l.sys.line_node_masses(l.index)[k])


def GetLineNodeCurv(instance, i):
    """Curvature of the line at node i, |dt/ds| per unit stretched length [1/m] (pymoorfem.physics.bending;
    zero along a line without bending stiffness, as MoorDyn reports it)."""
    l = _l(instance)
    k = _node(l, i)
    if l.sys.lines[l.index].cable.section.ei == 0.0:
        return 0.0
    return float(line_vertex_bending(l.sys, l.index).curvature[k])


def GetLineFairTen(instance):
    """|GetLineNodeTen(N)|: the tension of the top segment [N] (as MoorDyn)."""
    l = _l(instance)
    return float(np.linalg.norm(l.sys.line_node_tensions(l.index)[-1]))


def GetLineMaxTen(instance):
    """max |GetLineNodeTen(i)| over i = 0 … N−1 (MoorDyn skips node N) [N]."""
    l = _l(instance)
    return float(np.max(np.linalg.norm(l.sys.line_node_tensions(l.index)[:-1], axis=1)))



