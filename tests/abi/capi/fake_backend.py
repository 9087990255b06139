"""A tiny backend with exactly known physics, to test the C ABI layer (pymoorfem.abi.capi) for real.

Input file (one keyword per row, ``#`` starts a comment)::

    k 1000.0                 spring stiffness [N/m] (default 1000)
    segments 4               segments per line (default 4)
    dt 0.01                  "internal" time step reported by GetDt (default 0.01)
    line ax ay az  fx fy fz  one line: anchor (fixed point) -> fairlead (coupled point)

Line i has points 2i-1 (its anchor, FIXED) and 2i (its fairlead, COUPLED).  The coupled state is
the fairlead positions, 3 per line, in line order.  Each fairlead is tied to its anchor by a linear
spring, so after ``Init(x, xd)`` the fairlead sits at x, and after ``Step(x, xd, t, dt)`` with
dt > 0 it sits at ``x + xd*dt``, and the force on the host is ``f = -k (r - anchor)``.  Time
accumulates: ``GetTime`` = sum of the dt > 0 of all steps since Init.  Line nodes are evenly spaced
between anchor and fairlead; every node's tension vector is ``k (r - anchor)``.

A NaN in x raises NaNError.  ``SetDt`` with dt <= 0 raises ParameterError (-6).
``SetTimeScheme("explode")`` raises ZeroDivisionError (an unexpected exception, -255).
Rods, waves, seafloor, CFL, VTK, BreakLine and external wave kinematics are not provided.
"""
from __future__ import annotations

import math
import os
import pickle
import sys

from pymoorfem.errors import InputError, InputFileError, NaNError, ParameterError

CALLS = []          # names of backend functions called (for tests run in-process)


class _Line:
    def __init__(self, system, index, anchor, fair):
        self.system = system
        self.index = index
        self.anchor = list(anchor)
        self.r = list(fair)
        self.v = [0.0, 0.0, 0.0]

    def tension(self):
        k = self.system.k
        return [k * (self.r[j] - self.anchor[j]) for j in range(3)]


class _Point:
    def __init__(self, line, is_fairlead):
        self.line = line
        self.is_fairlead = is_fairlead


class FakeSystem:
    def __init__(self, path):
        self.path = path
        self.k = 1000.0
        self.segments = 4
        self.dt = 0.01
        self.t = 0.0
        self.scheme = "Fake Euler"
        self.initialized = False
        self.log_lines = []
        self.log_file = None
        self.verbosity = 1
        self.lines = []
        with open(path) as fh:
            for lineno, row in enumerate(fh, 1):
                words = row.split("#", 1)[0].split()
                if not words:
                    continue
                key, vals = words[0].lower(), words[1:]
                try:
                    if key == "k":
                        self.k = float(vals[0])
                    elif key == "segments":
                        self.segments = int(vals[0])
                    elif key == "dt":
                        self.dt = float(vals[0])
                    elif key == "line":
                        nums = [float(v) for v in vals[:6]]
                        if len(nums) != 6:
                            raise ValueError("6 numbers expected")
                        self.lines.append(_Line(self, len(self.lines) + 1, nums[:3], nums[3:]))
                    else:
                        raise ValueError(f"unknown keyword {key!r}")
                except (ValueError, IndexError) as exc:
                    raise InputError(str(exc), path=path, line=lineno) from None
        self.points = []
        for ln in self.lines:
            self.points += [_Point(ln, False), _Point(ln, True)]

    def set_state(self, x, xd, tau):
        if len(x) != 3 * len(self.lines) or len(xd) != len(x):
            raise ParameterError("x", len(x), f"{3 * len(self.lines)} values")
        if any(math.isnan(v) for v in x) or any(math.isnan(v) for v in xd):
            raise NaNError("NaN in the coupled state", time=self.t)
        for i, ln in enumerate(self.lines):
            ln.r = [x[3 * i + j] + xd[3 * i + j] * tau for j in range(3)]
            ln.v = list(xd[3 * i:3 * i + 3])

    def forces(self):
        out = []
        for ln in self.lines:
            out += [-c for c in ln.tension()]
        return out


def _record(name):
    CALLS.append(name)


# ------------------------------------------------------------------ system
def Create(filepath=""):
    _record("Create")
    if not os.path.isfile(filepath):
        raise InputFileError(f"unable to open file '{filepath}'", path=filepath)
    return FakeSystem(filepath)


def NCoupledDOF(s):
    return 3 * len(s.lines)


def Init(s, x, v):
    _record("Init")
    s.set_state(x, v, 0.0)
    s.t = 0.0
    s.initialized = True
    return 0


def Init_NoIC(s, x, v):
    return Init(s, x, v)


def Step(s, x, v, t, dt):
    _record("Step")
    if not s.initialized:
        raise ParameterError("system", "not initialised", "Init before Step")
    if dt > 0:
        s.set_state(x, v, dt)
        s.t += dt
    return s.forces()


def GetTime(s):
    return s.t


def Close(s):
    _record("Close")
    s.lines = []
    return 0


def GetNumberLines(s):
    return len(s.lines)


def GetNumberPoints(s):
    return len(s.points)


def GetNumberBodies(s):
    return 0


def GetNumberRods(s):
    return 0


def GetLine(s, i):
    return s.lines[i - 1]


def GetPoint(s, i):
    return s.points[i - 1]


def GetBody(s, i):
    return None


def GetFASTtens(s, n):
    fh, fv, ah, av = [], [], [], []
    for ln in s.lines[:n]:
        t = ln.tension()
        h = math.hypot(t[0], t[1])
        fh.append(h)
        fv.append(t[2])
        ah.append(h)
        av.append(t[2])
    return fh, fv, ah, av


def GetDt(s):
    return s.dt


def SetDt(s, dt):
    if not dt > 0:
        raise ParameterError("dt", dt, "a positive time step")
    s.dt = dt


def GetTimeScheme(s):
    return s.scheme


def SetTimeScheme(s, name):
    if name == "explode":
        return 1 / 0
    s.scheme = name


def Serialize(s):
    return pickle.dumps((s.t, [(ln.r, ln.v) for ln in s.lines]))


def Deserialize(s, data):
    t, states = pickle.loads(data)
    s.t = t
    for ln, (r, v) in zip(s.lines, states):
        ln.r, ln.v = list(r), list(v)


def SaveState(s, path):
    with open(path, "wb") as fh:
        fh.write(Serialize(s))


def LoadState(s, path):
    with open(path, "rb") as fh:
        Deserialize(s, fh.read())


Save = SaveState
Load = LoadState


def SetVerbosity(s, level):
    s.verbosity = level


def SetLogLevel(s, level):
    pass


def SetLogFile(s, path):
    s.log_file = path


def Log(s, level, msg):
    s.log_lines.append((level, msg))
    if s.log_file:
        with open(s.log_file, "a") as fh:
            fh.write(msg.rstrip("\n") + "\n")
    if level >= s.verbosity:
        sys.stderr.write(msg.rstrip("\n") + "\n")
    return 0


# ------------------------------------------------------------------ lines
def GetLineID(ln):
    return ln.index


def GetLineN(ln):
    return ln.system.segments


def GetLineNumberNodes(ln):
    return ln.system.segments + 1


def GetLineUnstretchedLength(ln):
    return math.dist(ln.anchor, ln.r)


def _node(ln, i):
    n = ln.system.segments
    return [ln.anchor[j] + (ln.r[j] - ln.anchor[j]) * i / n for j in range(3)]


def GetLineNodePos(ln, i):
    return _node(ln, i)


def GetLineNodeVel(ln, i):
    return [c * i / ln.system.segments for c in ln.v]


def GetLineNodeTen(ln, i):
    return ln.tension()


def GetLineNodeForce(ln, i):
    n = ln.system.segments
    t = ln.tension()
    if i == 0:
        return t
    if i == n:
        return [-c for c in t]
    return [0.0, 0.0, 0.0]


def GetLineNodeM(ln, i):
    return [[1.0 * (r == c) * (i + 1) for c in range(3)] for r in range(3)]


def GetLineNodeCurv(ln, i):
    return 0.0


def GetLineFairTen(ln):
    return math.hypot(*ln.tension())


def GetLineMaxTen(ln):
    return math.hypot(*ln.tension())


# ------------------------------------------------------------------ points
def GetPointID(p):
    return 2 * p.line.index - (0 if p.is_fairlead else 1)


def GetPointType(p):
    return -1 if p.is_fairlead else 1


def GetPointPos(p):
    return tuple(p.line.r if p.is_fairlead else p.line.anchor)


def GetPointVel(p):
    return tuple(p.line.v if p.is_fairlead else (0.0, 0.0, 0.0))


def GetPointForce(p):
    t = p.line.tension()
    return [-c for c in t] if p.is_fairlead else t


def GetPointNAttached(p):
    return 1


def GetPointAttached(p, i):
    return p.line, 1 if p.is_fairlead else 0
