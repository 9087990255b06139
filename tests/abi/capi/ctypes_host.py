"""A Python host of libmoordyn.so.2 through ctypes, run as its own process by test_ctypes_host.py.

Usage: python ctypes_host.py LIBRARY INPUT SCENARIO
Prints one JSON object with what every call returned.  Scenarios:
  abi      return codes and values of the v2 API with the fake backend
  threads  4 Python threads, each with its own system (ctypes releases the GIL around the call)
  compare  the same stepping sequence on any MoorDyn library (ours with any backend, or MoorDyn's)
  real     the real backend: error codes, indices, two instances, closed handles, Serialize and
           what returns MOORDYN_NON_IMPLEMENTED (INPUT: a file with coupled points; argv[4]: a file
           with a FAILURE section)
  real_threads  two Python threads with their own systems on the real backend, then serially
"""
import ctypes as C
import json
import math
import sys
import threading

vp = C.c_void_p
dbl = C.c_double
P = C.POINTER


def load(path):
    L = C.CDLL(path)
    sig = {
        "MoorDyn_Create": (vp, [C.c_char_p]),
        "MoorDyn_NCoupledDOF": (C.c_int, [vp, P(C.c_uint)]),
        "MoorDyn_Init": (C.c_int, [vp, P(dbl), P(dbl)]),
        "MoorDyn_Init_NoIC": (C.c_int, [vp, P(dbl), P(dbl)]),
        "MoorDyn_Step": (C.c_int, [vp, P(dbl), P(dbl), P(dbl), P(dbl), P(dbl)]),
        "MoorDyn_Close": (C.c_int, [vp]),
        "MoorDyn_GetNumberLines": (C.c_int, [vp, P(C.c_uint)]),
        "MoorDyn_GetNumberPoints": (C.c_int, [vp, P(C.c_uint)]),
        "MoorDyn_GetNumberBodies": (C.c_int, [vp, P(C.c_uint)]),
        "MoorDyn_GetNumberRods": (C.c_int, [vp, P(C.c_uint)]),
        "MoorDyn_GetLine": (vp, [vp, C.c_uint]),
        "MoorDyn_GetPoint": (vp, [vp, C.c_uint]),
        "MoorDyn_GetBody": (vp, [vp, C.c_uint]),
        "MoorDyn_GetRod": (vp, [vp, C.c_uint]),
        "MoorDyn_GetWaves": (vp, [vp]),
        "MoorDyn_GetSeafloor": (vp, [vp]),
        "MoorDyn_GetLineID": (C.c_int, [vp, P(C.c_int)]),
        "MoorDyn_GetLineN": (C.c_int, [vp, P(C.c_uint)]),
        "MoorDyn_GetLineNumberNodes": (C.c_int, [vp, P(C.c_uint)]),
        "MoorDyn_GetLineNodePos": (C.c_int, [vp, C.c_uint, P(dbl)]),
        "MoorDyn_GetLineNodeTen": (C.c_int, [vp, C.c_uint, P(dbl)]),
        "MoorDyn_GetLineNodeM": (C.c_int, [vp, C.c_uint, P(dbl)]),
        "MoorDyn_GetLineFairTen": (C.c_int, [vp, P(dbl)]),
        "MoorDyn_GetLineMaxTen": (C.c_int, [vp, P(dbl)]),
        "MoorDyn_GetLineUnstretchedLength": (C.c_int, [vp, P(dbl)]),
        "MoorDyn_GetLineNodeBendStiff": (C.c_int, [vp, C.c_uint, P(dbl)]),
        "MoorDyn_SaveLineVTK": (C.c_int, [vp, C.c_char_p]),
        "MoorDyn_GetPointType": (C.c_int, [vp, P(C.c_int)]),
        "MoorDyn_GetPointID": (C.c_int, [vp, P(C.c_int)]),
        "MoorDyn_GetPointPos": (C.c_int, [vp, P(dbl)]),
        "MoorDyn_GetPointNAttached": (C.c_int, [vp, P(C.c_uint)]),
        "MoorDyn_GetPointAttached": (C.c_int, [vp, C.c_uint, P(vp), P(C.c_int)]),
        "MoorDyn_GetFASTtens": (C.c_int, [vp, P(C.c_int), P(C.c_float), P(C.c_float), P(C.c_float),
                                          P(C.c_float)]),
        "MoorDyn_GetDt": (C.c_int, [vp, P(dbl)]),
        "MoorDyn_SetDt": (C.c_int, [vp, dbl]),
        "MoorDyn_GetCFL": (C.c_int, [vp, P(dbl)]),
        "MoorDyn_GetTimeScheme": (C.c_int, [vp, C.c_char_p, P(C.c_size_t)]),
        "MoorDyn_SetTimeScheme": (C.c_int, [vp, C.c_char_p]),
        "MoorDyn_Serialize": (C.c_int, [vp, P(C.c_size_t), P(C.c_uint64)]),
        "MoorDyn_Deserialize": (C.c_int, [vp, P(C.c_uint64)]),
        "MoorDyn_SaveState": (C.c_int, [vp, C.c_char_p]),
        "MoorDyn_LoadState": (C.c_int, [vp, C.c_char_p]),
        "MoorDyn_SaveVTK": (C.c_int, [vp, C.c_char_p]),
        "MoorDyn_ExternalWaveKinInit": (C.c_int, [vp, P(C.c_uint)]),
        "MoorDyn_BreakLine": (C.c_int, [vp, vp, vp]),
        "MoorDyn_SetLogFile": (C.c_int, [vp, C.c_char_p]),
        "MoorDyn_SetVerbosity": (C.c_int, [vp, C.c_int]),
        "MoorDyn_Log": (C.c_int, [vp, C.c_int, C.c_char_p]),
        "MoorDyn_GetRodN": (C.c_int, [vp, P(C.c_uint)]),
        "WaveNumber": (dbl, [dbl, dbl, dbl]),
        # used by the real-backend scenarios
        "MoorDyn_ExternalWaveKinGetN": (C.c_int, [vp, P(C.c_uint)]),
        "MoorDyn_ExternalWaveKinGetCoordinates": (C.c_int, [vp, P(dbl)]),
        "MoorDyn_ExternalWaveKinSet": (C.c_int, [vp, P(dbl), P(dbl), dbl]),
        "MoorDyn_SetCFL": (C.c_int, [vp, dbl]),
        "MoorDyn_GetLineNodeVel": (C.c_int, [vp, C.c_uint, P(dbl)]),
        "MoorDyn_GetLineNodeForce": (C.c_int, [vp, C.c_uint, P(dbl)]),
        "MoorDyn_GetLineNodeWeight": (C.c_int, [vp, C.c_uint, P(dbl)]),
        "MoorDyn_GetLineNodeDrag": (C.c_int, [vp, C.c_uint, P(dbl)]),
        "MoorDyn_GetLineNodeFroudeKrilov": (C.c_int, [vp, C.c_uint, P(dbl)]),
        "MoorDyn_GetLineNodeSeabedForce": (C.c_int, [vp, C.c_uint, P(dbl)]),
        "MoorDyn_GetLineNodeCurv": (C.c_int, [vp, C.c_uint, P(dbl)]),
        "MoorDyn_SetLineUnstretchedLength": (C.c_int, [vp, dbl]),
        "MoorDyn_SetLineUnstretchedLengthVel": (C.c_int, [vp, dbl]),
        "MoorDyn_SetLineConstantEA": (C.c_int, [vp, dbl]),
        "MoorDyn_GetLineConstantEA": (C.c_int, [vp, P(dbl)]),
        "MoorDyn_SetLinePressBend": (C.c_int, [vp, C.c_int]),
        "MoorDyn_SetLinePressInt": (C.c_int, [vp, P(dbl)]),
        "MoorDyn_IsLinePressBend": (C.c_int, [vp, P(C.c_int)]),
        "MoorDyn_SavePointVTK": (C.c_int, [vp, C.c_char_p]),
        "MoorDyn_GetPointForce": (C.c_int, [vp, P(dbl)]),
        "MoorDyn_GetPointM": (C.c_int, [vp, P(dbl)]),
        "MoorDyn_GetBodyM": (C.c_int, [vp, P(dbl)]),
        "MoorDyn_SaveBodyVTK": (C.c_int, [vp, C.c_char_p]),
        "MoorDyn_GetBodyType": (C.c_int, [vp, P(C.c_int)]),
        "MoorDyn_GetRodForce": (C.c_int, [vp, P(dbl)]),
        "MoorDyn_GetWavesKin": (C.c_int, [vp, dbl, dbl, dbl, P(dbl), P(dbl), P(dbl), P(dbl), vp]),
        "MoorDyn_GetDepthAt": (C.c_int, [vp, dbl, dbl, P(dbl)]),
        "MoorDynInit": (C.c_int, [P(dbl), P(dbl), C.c_char_p]),
        "MoorDynClose": (C.c_int, []),
        "externalWaveKinInit": (C.c_int, []),
        "getWaveKinCoordinates": (None, [P(dbl)]),
        "setWaveKin": (None, [P(dbl), P(dbl), dbl]),
    }
    for name, (res, args) in sig.items():
        f = getattr(L, name)
        f.restype, f.argtypes = res, args
    return L


def darr(n, values=()):
    a = (dbl * max(n, 1))()
    for i, v in enumerate(values):
        a[i] = v
    return a


def coupled_positions(L, s):
    n = C.c_uint()
    L.MoorDyn_NCoupledDOF(s, C.byref(n))
    npts = C.c_uint()
    L.MoorDyn_GetNumberPoints(s, C.byref(npts))
    x = []
    for i in range(1, npts.value + 1):
        p = L.MoorDyn_GetPoint(s, i)
        t = C.c_int()
        L.MoorDyn_GetPointType(p, C.byref(t))
        if t.value == -1:
            pos = darr(3)
            L.MoorDyn_GetPointPos(p, pos)
            x += list(pos)
    return n.value, x


def scenario_abi(L, path):
    r = {}
    u = C.c_uint()
    d = dbl()
    NULL = None
    # --- NULL and bogus handles
    r["null_ncdof"] = L.MoorDyn_NCoupledDOF(NULL, C.byref(u))
    r["null_init"] = L.MoorDyn_Init(NULL, NULL, NULL)
    r["null_step"] = L.MoorDyn_Step(NULL, NULL, NULL, NULL, NULL, NULL)
    r["null_close"] = L.MoorDyn_Close(NULL)
    r["null_fairten"] = L.MoorDyn_GetLineFairTen(NULL, C.byref(d))
    r["null_getline"] = L.MoorDyn_GetLine(NULL, 1)
    r["bogus_close"] = L.MoorDyn_Close(12345)
    r["bogus_fairten"] = L.MoorDyn_GetLineFairTen(0xdeadbeef, C.byref(d))
    r["create_missing"] = L.MoorDyn_Create(b"/no/such/file.txt")
    # --- a system
    s = L.MoorDyn_Create(path.encode())
    r["create_ok"] = s is not None
    n, x = coupled_positions(L, s)
    r["ndof"] = n
    r["ncdof_nullout"] = L.MoorDyn_NCoupledDOF(s, NULL)
    xd = [0.0] * n
    r["init_null_x"] = L.MoorDyn_Init(s, NULL, NULL)
    r["init"] = L.MoorDyn_Init(s, darr(n, x), darr(n, xd))
    for name in ("Lines", "Points", "Bodies", "Rods"):
        r[f"n{name}"] = (getattr(L, f"MoorDyn_GetNumber{name}")(s, C.byref(u)), u.value)
    r["getline0"] = L.MoorDyn_GetLine(s, 0)
    r["getline3"] = L.MoorDyn_GetLine(s, 3)
    line = L.MoorDyn_GetLine(s, 1)
    r["getline_same_handle"] = L.MoorDyn_GetLine(s, 1) == line
    r["getpoint5"] = L.MoorDyn_GetPoint(s, 5)
    r["getbody1"] = L.MoorDyn_GetBody(s, 1)
    r["getrod1"] = L.MoorDyn_GetRod(s, 1)
    r["getwaves"] = L.MoorDyn_GetWaves(s)
    r["getseafloor"] = L.MoorDyn_GetSeafloor(s)
    i = C.c_int()
    r["lineid"] = (L.MoorDyn_GetLineID(line, C.byref(i)), i.value)
    r["lineN"] = (L.MoorDyn_GetLineN(line, C.byref(u)), u.value)
    r["linenodes"] = (L.MoorDyn_GetLineNumberNodes(line, C.byref(u)), u.value)
    pos = darr(3)
    r["nodepos0"] = (L.MoorDyn_GetLineNodePos(line, 0, pos), list(pos))
    r["nodeposN"] = (L.MoorDyn_GetLineNodePos(line, 4, pos), list(pos))
    r["nodeposN1"] = L.MoorDyn_GetLineNodePos(line, 5, pos)
    r["nodepos_nullout"] = L.MoorDyn_GetLineNodePos(line, 0, NULL)
    m = darr(9)
    r["nodeM2"] = (L.MoorDyn_GetLineNodeM(line, 2, m), list(m))
    r["nodeBendStiff"] = L.MoorDyn_GetLineNodeBendStiff(line, 0, pos)   # not in the fake backend
    r["fairten_init"] = (L.MoorDyn_GetLineFairTen(line, C.byref(d)), d.value)
    point2 = L.MoorDyn_GetPoint(s, 2)
    r["line_as_point"] = L.MoorDyn_GetPointType(line, C.byref(i))
    r["point_as_line"] = L.MoorDyn_GetLineFairTen(point2, C.byref(d))
    att_line, end = vp(), C.c_int()
    r["attached"] = (L.MoorDyn_GetPointAttached(point2, 0, C.byref(att_line), C.byref(end)),
                     att_line.value == line, end.value)
    r["attached_bad"] = L.MoorDyn_GetPointAttached(point2, 1, C.byref(att_line), C.byref(end))
    # --- Step semantics
    f = darr(n)
    t, dt = dbl(100.0), dbl(0.5)
    xs, xds = darr(n, x), darr(n, [0.1 * (k + 1) for k in range(n)])
    r["step"] = L.MoorDyn_Step(s, xs, xds, f, C.byref(t), C.byref(dt))
    r["step_t"], r["step_dt"], r["step_f"] = t.value, dt.value, list(f)
    t2 = dbl(7.0)
    for label, h in (("step_dt0", 0.0), ("step_dtneg", -1.0)):
        hh = dbl(h)
        f0 = darr(n)
        r[label] = (L.MoorDyn_Step(s, xs, xds, f0, C.byref(t2), C.byref(hh)), t2.value, list(f0))
    r["step_nullf"] = L.MoorDyn_Step(s, xs, xds, NULL, C.byref(t), C.byref(dt))
    r["step_nullt"] = L.MoorDyn_Step(s, xs, xds, f, NULL, C.byref(dt))
    t = dbl(0.0)
    r["step_again"] = (L.MoorDyn_Step(s, xs, xds, f, C.byref(t), C.byref(dt)), t.value)
    nan_x = darr(n, [math.nan] + x[1:])
    t3 = dbl(5.0)
    r["step_nan"] = (L.MoorDyn_Step(s, nan_x, xds, f, C.byref(t3), C.byref(dt)), t3.value)
    # --- FAST tensions
    fl = [(C.c_float * 4)() for _ in range(4)]
    nl = C.c_int(2)
    r["fasttens"] = (L.MoorDyn_GetFASTtens(s, C.byref(nl), *fl), [list(a)[:2] for a in fl])
    nl = C.c_int(3)
    r["fasttens_toomany"] = L.MoorDyn_GetFASTtens(s, C.byref(nl), *fl)
    nl = C.c_int(0)
    r["fasttens_zero"] = L.MoorDyn_GetFASTtens(s, C.byref(nl), NULL, NULL, NULL, NULL)
    r["fasttens_nulln"] = L.MoorDyn_GetFASTtens(s, NULL, *fl)
    # --- dt, schemes, unsupported, unexpected exceptions
    r["getdt"] = (L.MoorDyn_GetDt(s, C.byref(d)), d.value)
    r["setdt_bad"] = L.MoorDyn_SetDt(s, -1.0)
    r["setdt"] = L.MoorDyn_SetDt(s, 0.02)
    r["getdt2"] = (L.MoorDyn_GetDt(s, C.byref(d)), d.value)
    r["getcfl"] = L.MoorDyn_GetCFL(s, C.byref(d))
    ln = C.c_size_t(0)
    r["tscheme_len"] = (L.MoorDyn_GetTimeScheme(s, NULL, C.byref(ln)), ln.value)
    buf = C.create_string_buffer(ln.value)
    r["tscheme"] = (L.MoorDyn_GetTimeScheme(s, buf, NULL), buf.value.decode())
    r["settscheme_explode"] = L.MoorDyn_SetTimeScheme(s, b"explode")
    r["savevtk"] = L.MoorDyn_SaveVTK(s, b"x.vtm")
    r["savelinevtk"] = L.MoorDyn_SaveLineVTK(line, b"x.vtp")
    r["wavekininit"] = L.MoorDyn_ExternalWaveKinInit(s, C.byref(u))
    r["breakline"] = L.MoorDyn_BreakLine(s, point2, line)
    # --- serialise, step, restore
    size = C.c_size_t(0)
    r["serialize_size"] = (L.MoorDyn_Serialize(s, C.byref(size), NULL), size.value)
    blob = (C.c_uint64 * (size.value // 8))()
    r["serialize"] = L.MoorDyn_Serialize(s, C.byref(size), blob)
    t = dbl(0.0)
    L.MoorDyn_GetLineFairTen(line, C.byref(d))
    before = d.value
    xs2 = darr(n, [v + 3.0 for v in x])
    L.MoorDyn_Step(s, xs2, xds, f, C.byref(t), C.byref(dt))
    L.MoorDyn_GetLineFairTen(line, C.byref(d))
    moved = d.value
    r["deserialize_null"] = L.MoorDyn_Deserialize(s, NULL)
    r["deserialize"] = L.MoorDyn_Deserialize(s, blob)
    L.MoorDyn_GetLineFairTen(line, C.byref(d))
    r["restore"] = (before, moved, d.value)
    # --- logging
    r["log"] = L.MoorDyn_Log(s, 3, b"hello from the host")
    # --- a second instance is independent
    s2 = L.MoorDyn_Create(path.encode())
    r["second_distinct"] = s2 != s
    L.MoorDyn_Init(s2, darr(n, x), darr(n))
    line2 = L.MoorDyn_GetLine(s2, 1)
    L.MoorDyn_GetLineFairTen(line2, C.byref(d))
    r["second_fairten"] = d.value
    r["second_line_distinct"] = line2 != line
    # --- close: handles of the closed system become invalid
    r["close"] = L.MoorDyn_Close(s)
    r["close_again"] = L.MoorDyn_Close(s)
    r["closed_step"] = L.MoorDyn_Step(s, xs, xds, f, C.byref(t), C.byref(dt))
    r["closed_line"] = L.MoorDyn_GetLineFairTen(line, C.byref(d))
    r["closed_getline"] = L.MoorDyn_GetLine(s, 1)
    r["second_alive"] = L.MoorDyn_GetLineFairTen(line2, C.byref(d))
    r["close2"] = L.MoorDyn_Close(s2)
    r["wavenumber"] = [L.WaveNumber(w, 9.81, h) for w, h in ((0.5, 200.0), (1.0, 20.0), (2.0, 5.0))]
    return r


def scenario_threads(L, path, nthreads=4, nsteps=200):
    out = [None] * nthreads

    def work(j):
        s = L.MoorDyn_Create(path.encode())
        n, x = coupled_positions(L, s)
        xd = [0.05 * (j + 1)] * n
        xs, xds, f = darr(n, x), darr(n, xd), darr(n)
        rc = L.MoorDyn_Init(s, xs, xds)
        t, dt = dbl(0.0), dbl(0.01)
        for _ in range(nsteps):
            rc = rc or L.MoorDyn_Step(s, xs, xds, f, C.byref(t), C.byref(dt))
            for k in range(n):
                xs[k] += xds[k] * dt.value
        out[j] = {"rc": rc, "t": t.value, "f": list(f), "close": L.MoorDyn_Close(s)}

    threads = [threading.Thread(target=work, args=(j,)) for j in range(nthreads)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    return {"threads": out}


def scenario_compare(L, path, nsteps=10, dt=0.1):
    s = L.MoorDyn_Create(path.encode())
    n, x = coupled_positions(L, s)
    xs, xds, f = darr(n, x), darr(n), darr(n)
    rc = L.MoorDyn_Init(s, xs, xds)
    t, h = dbl(0.0), dbl(dt)
    for _ in range(nsteps):
        xs[0] += 0.01
        xds[0] = 0.01 / dt
        rc = rc or L.MoorDyn_Step(s, xs, xds, f, C.byref(t), C.byref(h))
    nl = C.c_uint()
    L.MoorDyn_GetNumberLines(s, C.byref(nl))
    ten = []
    d = dbl()
    for i in range(1, nl.value + 1):
        L.MoorDyn_GetLineFairTen(L.MoorDyn_GetLine(s, i), C.byref(d))
        ten.append(d.value)
    return {"rc": rc, "t": t.value, "f": list(f), "fairten": ten, "close": L.MoorDyn_Close(s)}


def fairten(L, s, i=1):
    d = dbl()
    rc = L.MoorDyn_GetLineFairTen(L.MoorDyn_GetLine(s, i), C.byref(d))
    return rc, d.value


def surge(L, s, x, nsteps, dt, amp, period=7.5):
    """Step a harmonic surge of every coupled x; (first failing code, t, f)."""
    n = len(x)
    xs, xds, f = darr(n, x), darr(n), darr(n)
    t, h, rc = dbl(0.0), dbl(dt), 0
    w = 2 * math.pi / period
    for k in range(nsteps):
        tk = k * dt
        for j in range(0, n, 3):
            xs[j] = x[j] + amp * math.sin(w * tk)
            xds[j] = amp * w * math.cos(w * tk)
        rc = rc or L.MoorDyn_Step(s, xs, xds, f, C.byref(t), C.byref(h))
    return rc, t.value, list(f)


def scenario_real(L, path):
    """The real backend (pymoorfem.moordyn) on a MoorDyn file with one coupled point (the paper's
    catenary): error codes, object and node indices, two instances, a closed handle, Serialize,
    and every function the model does not support.  Needs UNSUPPORTED (a file with a feature the model does not support) in argv[4]."""
    r = {}
    u, d, i = C.c_uint(), dbl(), C.c_int()
    NULL = None
    pos = darr(3)
    # --- NULL handles, no system at all
    r["null_ncdof"] = L.MoorDyn_NCoupledDOF(NULL, C.byref(u))
    r["null_init"] = L.MoorDyn_Init(NULL, NULL, NULL)
    r["null_step"] = L.MoorDyn_Step(NULL, NULL, NULL, NULL, NULL, NULL)
    r["null_close"] = L.MoorDyn_Close(NULL)
    r["null_fairten"] = L.MoorDyn_GetLineFairTen(NULL, C.byref(d))
    r["null_getline"] = L.MoorDyn_GetLine(NULL, 1)
    r["null_nodepos"] = L.MoorDyn_GetLineNodePos(NULL, 0, pos)
    r["null_pointpos"] = L.MoorDyn_GetPointPos(NULL, pos)
    r["null_rodforce"] = L.MoorDyn_GetRodForce(NULL, darr(6))
    r["null_waveskin"] = L.MoorDyn_GetWavesKin(NULL, 0.0, 0.0, -10.0, darr(3), darr(3), C.byref(d),
                                               C.byref(d), NULL)
    r["null_depthat"] = L.MoorDyn_GetDepthAt(NULL, 0.0, 0.0, C.byref(d))
    r["bogus_close"] = L.MoorDyn_Close(0x1234)
    # --- files that cannot be loaded
    r["create_missing"] = L.MoorDyn_Create(b"/no/such/dir/lines.txt")
    r["create_failing"] = L.MoorDyn_Create(sys.argv[4].encode())
    r["v1_init_missing"] = L.MoorDynInit(darr(3), darr(3), b"/no/such/dir/lines.txt")
    r["v1_close_none"] = L.MoorDynClose()
    # --- a system
    s = L.MoorDyn_Create(path.encode())
    r["create_ok"] = s is not None
    n, x = coupled_positions(L, s)
    r["ndof"], r["x0"] = n, x
    r["ncdof_nullout"] = L.MoorDyn_NCoupledDOF(s, NULL)
    r["init_null_x"] = L.MoorDyn_Init(s, NULL, NULL)
    r["init"] = L.MoorDyn_Init(s, darr(n, x), darr(n))
    for name in ("Lines", "Points", "Bodies", "Rods"):
        r[f"n{name}"] = (getattr(L, f"MoorDyn_GetNumber{name}")(s, C.byref(u)), u.value)
    r["getline0"] = L.MoorDyn_GetLine(s, 0)
    r["getline2"] = L.MoorDyn_GetLine(s, 2)
    r["getpoint0"] = L.MoorDyn_GetPoint(s, 0)
    r["getpoint3"] = L.MoorDyn_GetPoint(s, 3)
    r["getbody1"] = L.MoorDyn_GetBody(s, 1)
    r["getrod1"] = L.MoorDyn_GetRod(s, 1)
    line = L.MoorDyn_GetLine(s, 1)
    r["same_handle"] = L.MoorDyn_GetLine(s, 1) == line
    r["lineN"] = (L.MoorDyn_GetLineN(line, C.byref(u)), u.value)
    r["nodepos0"] = (L.MoorDyn_GetLineNodePos(line, 0, pos), list(pos))
    r["nodeposN"] = (L.MoorDyn_GetLineNodePos(line, 100, pos), list(pos))
    r["nodeposN1"] = L.MoorDyn_GetLineNodePos(line, 101, pos)
    r["nodepos_nullout"] = L.MoorDyn_GetLineNodePos(line, 0, NULL)
    r["nodeten_N"] = (L.MoorDyn_GetLineNodeTen(line, 100, pos), list(pos))
    r["fairten"] = fairten(L, s)
    r["maxten"] = (L.MoorDyn_GetLineMaxTen(line, C.byref(d)), d.value)
    point2 = L.MoorDyn_GetPoint(s, 2)
    r["point_type"] = (L.MoorDyn_GetPointType(point2, C.byref(i)), i.value)
    r["point_as_line"] = L.MoorDyn_GetLineFairTen(point2, C.byref(d))
    r["line_as_point"] = L.MoorDyn_GetPointPos(line, pos)
    att, end = vp(), C.c_int()
    r["attached"] = (L.MoorDyn_GetPointAttached(point2, 0, C.byref(att), C.byref(end)), att.value == line,
                     end.value)
    r["attached_bad"] = L.MoorDyn_GetPointAttached(point2, 1, C.byref(att), C.byref(end))
    fl = [(C.c_float * 2)() for _ in range(4)]
    nl = C.c_int(1)
    r["fasttens"] = (L.MoorDyn_GetFASTtens(s, C.byref(nl), *fl), [a[0] for a in fl])
    nl = C.c_int(2)
    r["fasttens_toomany"] = L.MoorDyn_GetFASTtens(s, C.byref(nl), *fl)
    # --- Step semantics on the real physics
    f = darr(n)
    t, h = dbl(100.0), dbl(0.075)
    xs, xds = darr(n, x), darr(n)
    r["step"] = (L.MoorDyn_Step(s, xs, xds, f, C.byref(t), C.byref(h)), t.value, h.value, list(f))
    hz = dbl(0.0)
    t0 = dbl(7.0)
    r["step_dt0"] = (L.MoorDyn_Step(s, xs, xds, f, C.byref(t0), C.byref(hz)), t0.value, list(f))
    r["step_nullf"] = L.MoorDyn_Step(s, xs, xds, NULL, C.byref(t), C.byref(h))
    r["step_nullt"] = L.MoorDyn_Step(s, xs, xds, f, NULL, C.byref(h))
    # --- Serialize / step / Deserialize restores the state
    size = C.c_size_t(0)
    r["serialize_size"] = L.MoorDyn_Serialize(s, C.byref(size), NULL)
    blob = (C.c_uint64 * (size.value // 8))()
    r["serialize"] = L.MoorDyn_Serialize(s, C.byref(size), blob)
    before = fairten(L, s)[1]
    surge(L, s, x, 10, 0.075, 2.0)
    moved = fairten(L, s)[1]
    r["deserialize"] = L.MoorDyn_Deserialize(s, blob)
    r["restore"] = (before, moved, fairten(L, s)[1])
    # --- what the model does not support: NON_IMPLEMENTED (-7), or NULL from handle getters
    p3 = darr(303)
    ni = {
        "GetWaves": L.MoorDyn_GetWaves(s),
        "GetSeafloor": L.MoorDyn_GetSeafloor(s),
        "GetRod": L.MoorDyn_GetRod(s, 1),
        "ExternalWaveKinInit": L.MoorDyn_ExternalWaveKinInit(s, C.byref(u)),
        "ExternalWaveKinGetN": L.MoorDyn_ExternalWaveKinGetN(s, C.byref(u)),
        "ExternalWaveKinGetCoordinates": L.MoorDyn_ExternalWaveKinGetCoordinates(s, p3),
        "ExternalWaveKinSet": L.MoorDyn_ExternalWaveKinSet(s, p3, p3, 0.0),
        "SaveVTK": L.MoorDyn_SaveVTK(s, b"x.vtm"),
        "SetLinePressBend": L.MoorDyn_SetLinePressBend(line, 1),
        "SetLinePressInt": L.MoorDyn_SetLinePressInt(line, darr(101)),
        "SaveLineVTK": L.MoorDyn_SaveLineVTK(line, b"x.vtp"),
        "SavePointVTK": L.MoorDyn_SavePointVTK(point2, b"x.vtp"),
    }
    r["non_implemented"] = ni
    # MoorDyn's lumped node quantities at node 1
    nodes = {}
    for name in ("Force", "BendStiff", "Weight", "Drag", "FroudeKrilov", "SeabedForce"):
        out3 = darr(3)
        nodes[name] = (getattr(L, f"MoorDyn_GetLineNode{name}")(line, 1, out3), list(out3))
    m9 = darr(9)
    nodes["M"] = (L.MoorDyn_GetLineNodeM(line, 1, m9), list(m9))
    r["node_getters"] = nodes
    r["press_bend"] = (L.MoorDyn_IsLinePressBend(line, C.byref(i)), i.value)
    r["curv"] = (L.MoorDyn_GetLineNodeCurv(line, 1, C.byref(d)), d.value)
    r["v1_wavekin"] = L.externalWaveKinInit()
    # --- time step, CFL and time scheme; run-time line length, reeling and EA
    rt = {"SetTimeScheme_aca10": L.MoorDyn_SetTimeScheme(s, b"aca10"),
          "SetTimeScheme_rk3": L.MoorDyn_SetTimeScheme(s, b"rk3"),
          "SetCFL": L.MoorDyn_SetCFL(s, 0.5), "GetDt": (L.MoorDyn_GetDt(s, C.byref(d)), d.value),
          "SetCFL_bad": L.MoorDyn_SetCFL(s, -1.0)}
    rt["SetDt"] = L.MoorDyn_SetDt(s, 0.025)
    rt["GetCFL"] = (L.MoorDyn_GetCFL(s, C.byref(d)), d.value)
    rt["SetLineConstantEA"] = L.MoorDyn_SetLineConstantEA(line, 1e9)
    rt["GetLineConstantEA"] = (L.MoorDyn_GetLineConstantEA(line, C.byref(d)), d.value)
    rt["SetLineUnstretchedLength"] = L.MoorDyn_SetLineUnstretchedLength(line, 830.0)
    rt["SetLineUnstretchedLength_bad"] = L.MoorDyn_SetLineUnstretchedLength(line, -1.0)
    rt["SetLineUnstretchedLengthVel"] = L.MoorDyn_SetLineUnstretchedLengthVel(line, 0.5)
    surge(L, s, x, 4, 0.075, 0.0)
    rt["GetLineUnstretchedLength"] = (L.MoorDyn_GetLineUnstretchedLength(line, C.byref(d)), d.value)
    rt["SetLineUnstretchedLengthVel_stop"] = L.MoorDyn_SetLineUnstretchedLengthVel(line, 0.0)
    r["runtime"] = rt
    # ... and the system still works after all of them
    r["alive_after"] = (surge(L, s, x, 4, 0.075, 0.5)[0], fairten(L, s))
    # --- two instances at once: independent
    s2 = L.MoorDyn_Create(path.encode())
    r["second_distinct"] = s2 is not None and s2 != s
    r["second_init"] = L.MoorDyn_Init(s2, darr(n, x), darr(n))
    ft2 = fairten(L, s2)
    surge(L, s, x, 8, 0.075, 2.0)
    r["second_untouched"] = (ft2, fairten(L, s2))
    r["second_line_distinct"] = L.MoorDyn_GetLine(s2, 1) != line
    # --- close: the handles of the closed system become invalid, the other lives on
    r["close"] = L.MoorDyn_Close(s)
    r["close_again"] = L.MoorDyn_Close(s)
    r["closed_step"] = L.MoorDyn_Step(s, xs, xds, f, C.byref(t), C.byref(h))
    r["closed_init"] = L.MoorDyn_Init(s, darr(n, x), darr(n))
    r["closed_line"] = L.MoorDyn_GetLineFairTen(line, C.byref(d))
    r["closed_point"] = L.MoorDyn_GetPointPos(point2, pos)
    r["closed_getline"] = L.MoorDyn_GetLine(s, 1)
    r["second_alive"] = (surge(L, s2, x, 4, 0.075, 0.5)[0], fairten(L, s2)[0])
    r["close2"] = L.MoorDyn_Close(s2)
    # --- a NaN coupled state
    s3 = L.MoorDyn_Create(path.encode())
    L.MoorDyn_Init(s3, darr(n, x), darr(n))
    t3 = dbl(1.0)
    r["step_nan"] = (L.MoorDyn_Step(s3, darr(n, [math.nan] + x[1:]), darr(n), f, C.byref(t3), C.byref(h)),
                     t3.value)
    # --- a line breaks at its second point: the loose end on a new point, the point then holds nothing
    u3, n_before, n_after = C.c_uint(0), None, None
    L.MoorDyn_GetNumberPoints(s3, C.byref(u3))
    n_before = u3.value
    rc_break = L.MoorDyn_BreakLine(s3, L.MoorDyn_GetPoint(s3, 2), L.MoorDyn_GetLine(s3, 1))
    L.MoorDyn_GetNumberPoints(s3, C.byref(u3))
    n_after = u3.value
    t3.value = 0.0
    rc_step = L.MoorDyn_Step(s3, darr(n, x), darr(n), f, C.byref(t3), C.byref(h))
    r["break_line"] = (rc_break, n_before, n_after, rc_step, list(f)[:3])
    r["close3"] = L.MoorDyn_Close(s3)
    # --- the legacy singleton on the real backend
    r["v1_init"] = L.MoorDynInit(darr(n, x), darr(n), path.encode())
    r["v1_wavekin_live"] = L.externalWaveKinInit()
    L.getWaveKinCoordinates(p3)
    L.setWaveKin(p3, p3, 0.0)
    r["v1_close"] = L.MoorDynClose()
    return r


def scenario_real_threads(L, path, nthreads=2, nsteps=30):
    """Two Python threads, each driving its own system with its own amplitude, at the same time;
    then the same two runs one after the other.  ctypes releases the GIL around each call."""
    def work(j, out):
        s = L.MoorDyn_Create(path.encode())
        n, x = coupled_positions(L, s)
        rc = L.MoorDyn_Init(s, darr(n, x), darr(n))
        rc2, t, f = surge(L, s, x, nsteps, 0.075, 1.0 + j)
        out[j] = {"rc": rc or rc2, "t": t, "f": f, "fairten": fairten(L, s)[1], "close": L.MoorDyn_Close(s)}

    par = [None] * nthreads
    threads = [threading.Thread(target=work, args=(j, par)) for j in range(nthreads)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    ser = [None] * nthreads
    for j in range(nthreads):
        work(j, ser)
    return {"parallel": par, "serial": ser}


def main():
    lib, path, scenario = sys.argv[1:4]
    L = load(lib)
    res = {"abi": scenario_abi, "threads": scenario_threads, "compare": scenario_compare,
           "real": scenario_real, "real_threads": scenario_real_threads}[scenario](L, path)
    sys.stdout.write("\nJSON " + json.dumps(res) + "\n")
    sys.stdout.flush()


if __name__ == "__main__":
    main()
