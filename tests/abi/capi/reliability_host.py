"""Misuse of libmoordyn.so.2 on the real backend through ctypes, run as its own process by
test_capi_reliability.py (issue 17).

Usage: python reliability_host.py LIBRARY CATENARY NOLINES
Prints one JSON object: scenario -> what the calls returned.  CATENARY is the paper's catenary (coupled
point 2 at 796.7 0 -14), NOLINES a file without lines (in its own folder).
"""
import ctypes as C
import json
import math
import struct
import sys
import tempfile
import time
from pathlib import Path

vp, dbl, P = C.c_void_p, C.c_double, C.POINTER
X0, V0 = [796.7, 0.0, -14.0], [0.0, 0.0, 0.0]


def load(path):
    L = C.CDLL(path)
    sig = {
        "MoorDyn_Create": (vp, [C.c_char_p]), "MoorDyn_Init": (C.c_int, [vp, P(dbl), P(dbl)]),
        "MoorDyn_Step": (C.c_int, [vp, P(dbl), P(dbl), P(dbl), P(dbl), P(dbl)]), "MoorDyn_Close": (C.c_int, [vp]),
        "MoorDyn_GetLine": (vp, [vp, C.c_uint]), "MoorDyn_GetLineNodePos": (C.c_int, [vp, C.c_uint, P(dbl)]),
        "MoorDyn_Save": (C.c_int, [vp, C.c_char_p]), "MoorDyn_Load": (C.c_int, [vp, C.c_char_p]),
        "MoorDyn_SetDt": (C.c_int, [vp, dbl]),
    }
    for name, (res, args) in sig.items():
        f = getattr(L, name)
        f.restype, f.argtypes = res, args
    return L


def arr(v):
    return (dbl * len(v))(*v)


def main():
    L = load(sys.argv[1])
    catenary, nolines = sys.argv[2].encode(), sys.argv[3].encode()
    out = {}

    def step(s, x=X0, v=V0, dt=0.1, t=0.0):
        f, tt, dd = arr([0.0] * 3), dbl(t), dbl(dt)
        rc = L.MoorDyn_Step(s, arr(x), arr(v), f, C.byref(tt), C.byref(dd))
        return rc, list(f), tt.value

    s = L.MoorDyn_Create(catenary)
    second = L.MoorDyn_Create(catenary)   # writes catenary.2.out: two systems, two sets of files
    out["second_create"] = [bool(second), L.MoorDyn_Close(second) if second else None]
    out["init"] = L.MoorDyn_Init(s, arr(X0), arr(V0))
    out["getline_uintmax"] = bool(L.MoorDyn_GetLine(s, 2**32 - 1))
    out["getline_0"] = bool(L.MoorDyn_GetLine(s, 0))
    pos = arr([0.0] * 3)
    out["node_uintmax"] = L.MoorDyn_GetLineNodePos(L.MoorDyn_GetLine(s, 1), 2**32 - 1, pos)
    out["step"] = step(s)
    out["dt_inf"] = step(s, dt=math.inf, t=0.1)
    out["dt_nan"] = step(s, dt=math.nan, t=0.1)
    out["step_after"] = step(s, t=0.1)
    out["setdt_tiny"] = L.MoorDyn_SetDt(s, 1e-12), step(s)[0]
    out["setdt_back"] = L.MoorDyn_SetDt(s, 0.0)
    d = Path(tempfile.mkdtemp())
    out["save_unwritable"] = L.MoorDyn_Save(s, str(d / "missing" / "state.bin").encode())
    out["save"] = L.MoorDyn_Save(s, str(d / "state.bin").encode())
    data = bytearray((d / "state.bin").read_bytes())
    data[24 + 8 * 42:24 + 8 * 43] = struct.pack("<d", math.nan)   # a node coordinate
    (d / "nan.bin").write_bytes(bytes(data))
    before = step(s, dt=0.0)
    out["load_nan"] = L.MoorDyn_Load(s, str(d / "nan.bin").encode())
    out["load_nan_atomic"] = step(s, dt=0.0)[1] == before[1]
    out["fairlead_1km"] = step(s, x=[1796.7, 0.0, -14.0], v=[1e4, 0.0, 0.0])[0]
    out["close"] = L.MoorDyn_Close(s)
    again = L.MoorDyn_Create(catenary)
    out["create_after_close"] = bool(again)
    L.MoorDyn_Close(again)
    t0 = time.perf_counter()
    out["create_dev_zero"] = bool(L.MoorDyn_Create(b"/dev/zero"))
    out["create_dev_zero_s"] = time.perf_counter() - t0
    n = L.MoorDyn_Create(nolines)
    out["nolines"] = bool(n) and (L.MoorDyn_Init(n, arr(X0), arr(V0)), step(n))
    L.MoorDyn_Close(n)
    print(json.dumps(out))


if __name__ == "__main__":
    main()
