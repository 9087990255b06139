"""A backend with simple, exactly known physics, to test the FMU layer (pymoorfem.abi.fmu) for real.

It reads a real MoorDyn input file with :func:`pymoorfem.io.moordyn_input.read` and has the
functions of the ``moordyn`` package the FMU uses.  The coupled DOFs are those of the file, in
MoorDyn's order (coupled bodies: 6 each, then coupled points: 3 each).

Physics (per coupled DOF i, reference r0_i = the file's position/angle):

* ``Init(s, x, xd)``: r = x, v = xd, z = 0, t = 0.
* ``Step(s, x, xd, t, dt)`` with dt > 0: r = x + xd*dt, v = xd, z += dt*(r - r0) (a memory term,
  so the loads depend on the history and a restored state must really be restored), t += dt.
  With dt <= 0 nothing changes.  Returns ``f_i = -k (r_i - r0_i) - c v_i - k_i z_i`` with
  ``k = 1000 (1 + pmf_rho_inf)``, ``c = 10``, ``k_i = 100``.
* Line tension: with the end positions rA, rB (coupled point: its r; point on a coupled body: body
  position r[0:3] + the point's file offset, rotation ignored; anything else: the file position)
  and d = |rB - rA| (computed once per step): ``GetLineFairTen = EA d / L + w L``, node 0 tension = ``EA d / L`` along
  rB - rA (w = mass per length * 9.80665, EA the line type's stiffness, L unstretched length).

``SetOption(s, name, value)`` accepts the pymoorfem options before Init.  ``Serialize`` /
``Deserialize`` pack (t, r, v, z) as doubles.  Failure injection: a NaN in x raises NaNError; an
xd[0] of exactly 666.0 raises ZeroDivisionError (an "unexpected" exception).
"""
from __future__ import annotations

import math
import struct

from pymoorfem.errors import NaNError, ParameterError
from pymoorfem.io.model import BodyKind, PointKind
from pymoorfem.io.moordyn_input import read
from pymoorfem.io.options import Dialect, lookup

CALLS: list[str] = []
K, C, KI = 1000.0, 10.0, 100.0


class FakeLine:
    def __init__(self, system, line):
        self.system = system
        self.id = line.id
        self.ea = line.line_type.ea.value
        self.w = line.line_type.mass_per_length * 9.80665
        self.length = line.unstretched_length
        self.n = line.n_segments
        self.ends = (system.end_locator(line.end_a.id), system.end_locator(line.end_b.id))
        self._cache = (-1, None, 0.0)

    def geometry(self):
        """(rB - rA, |rB - rA|), computed once per state change."""
        s = self.system
        if self._cache[0] != s.version:
            (ia, oa), (ib, ob) = self.ends
            r = s.r
            ra = oa if ia is None else [r[ia] + oa[0], r[ia + 1] + oa[1], r[ia + 2] + oa[2]]
            rb = ob if ib is None else [r[ib] + ob[0], r[ib + 1] + ob[1], r[ib + 2] + ob[2]]
            d = [rb[0] - ra[0], rb[1] - ra[1], rb[2] - ra[2]]
            self._cache = (s.version, d, math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]))
        return self._cache[1], self._cache[2]


class FakeSystem:
    def __init__(self, path):
        self.model = read(path)
        m = self.model
        self.options = {}
        self.slots = {}          # ("body"|"point", id) -> first DOF index
        r0 = []
        for b in m.bodies:
            if b.kind in (BodyKind.COUPLED, BodyKind.COUPLED_PINNED):
                self.slots[("body", b.id)] = len(r0)
                r0 += [*b.position, *b.angles_rad]
        for p in m.points:
            if p.kind is PointKind.COUPLED:
                self.slots[("point", p.id)] = len(r0)
                r0 += list(p.position)
        self.r0 = [float(v) for v in r0]
        self.n = len(r0)
        self.r = list(self.r0)
        self.v = [0.0] * self.n
        self.z = [0.0] * self.n
        self.t = 0.0
        self.initialized = False
        self.closed = False
        self.version = 0          # bumped on every state change (line geometry cache)
        self.lines = [FakeLine(self, ln) for ln in m.lines]

    @property
    def k(self):
        return K * (1.0 + float(self.options.get("pmf_rho_inf", self.model.options["pmf_rho_inf"])))

    def end_locator(self, pid):
        """(first DOF index or None, offset): a line end at r[i:i+3] + offset, or at offset."""
        p = self.model.point(pid)
        if p.kind is PointKind.COUPLED:
            return self.slots[("point", pid)], (0.0, 0.0, 0.0)
        if p.kind is PointKind.BODY and ("body", p.body_id) in self.slots:
            return self.slots[("body", p.body_id)], tuple(p.position)
        return None, tuple(p.position)

    def set(self, x, xd, dt):
        if len(x) != self.n or len(xd) != self.n:
            raise ParameterError("x", len(x), f"{self.n} values")
        if any(math.isnan(v) for v in x):
            raise NaNError("NaN in the coupled positions", time=self.t)
        if xd and xd[0] == 666.0:
            raise ZeroDivisionError("the fake backend was asked to explode")
        self.r = [a + b * dt for a, b in zip(x, xd)]
        self.v = list(xd)
        self.version += 1

    def forces(self):
        k = self.k
        return tuple(-k * (r - r0) - C * v - KI * z for r, r0, v, z in zip(self.r, self.r0, self.v, self.z))


def _live(s):
    if s.closed:
        raise ParameterError("system", "closed", "a live system")
    return s


def Create(filepath=""):
    CALLS.append("Create")
    return FakeSystem(filepath)


def NCoupledDOF(s):
    return _live(s).n


def SetOption(s, name, value):
    CALLS.append(f"SetOption {name}={value!r}")
    spec = lookup(name)
    if spec is None or spec.dialect is not Dialect.PYMOORFEM:
        raise ParameterError("option", name, "a pymoorfem option")
    if _live(s).initialized:
        raise ParameterError(name, value, "to be set before Init")
    s.options[spec.name] = value


def Init(s, x, xd):
    CALLS.append("Init")
    _live(s).set(list(x), list(xd), 0.0)
    s.z = [0.0] * s.n
    s.t = 0.0
    s.initialized = True
    return 0


def Init_NoIC(s, x, xd):
    return Init(s, x, xd)


def Step(s, x, xd, t, dt):
    _live(s)
    if not s.initialized:
        raise ParameterError("system", "not initialised", "Init before Step")
    if dt > 0:
        s.set(x, xd, dt)
        s.z = [z + dt * (r - r0) for z, r, r0 in zip(s.z, s.r, s.r0)]
        s.t += dt
    return s.forces()


def GetTime(s):
    return s.t


def Close(s):
    CALLS.append("Close")
    s.closed = True
    return 0


def GetNumberLines(s):
    return len(s.lines)


def GetLine(s, i):
    return s.lines[i - 1] if 1 <= i <= len(s.lines) else None


def GetLineN(line):
    return line.n


def GetLineFairTen(line):
    _, dist = line.geometry()
    return line.ea * dist / line.length + line.w * line.length


def GetLineNodeTen(line, i):
    d, dist = line.geometry()
    if i == 0:
        mag = line.ea * dist / line.length
    elif i == line.n:
        mag = GetLineFairTen(line)
    else:
        mag = line.ea * dist / line.length + line.w * line.length * i / line.n
    return tuple(mag * c / dist for c in d) if dist > 0 else (0.0, 0.0, 0.0)


def Serialize(s):
    n = s.n
    return struct.pack(f"<dI{3 * n}d", s.t, n, *s.r, *s.v, *s.z)


def Deserialize(s, data):
    t, n = struct.unpack_from("<dI", data, 0)
    if n != s.n:
        raise ParameterError("state", n, f"{s.n} DOFs")
    vals = struct.unpack_from(f"<{3 * n}d", data, struct.calcsize("<dI"))
    s.t = t
    s.r, s.v, s.z = list(vals[:n]), list(vals[n:2 * n]), list(vals[2 * n:])
    s.version += 1
    s.initialized = True
    return 0
