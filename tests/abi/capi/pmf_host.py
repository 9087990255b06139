"""A host of libmoordyn.so.2's PMF_ extensions through ctypes: Create, Init at the file's coupled state,
PMF_GetCoupledStiffness/Damping/Mass, and the NULL cases; prints one JSON line (``JSON {...}``).

    python pmf_host.py LIB INPUT
"""
import ctypes as C
import json
import sys

from pymoorfem.system.system import System

lib, path = sys.argv[1], sys.argv[2]
L = C.CDLL(lib)
L.MoorDyn_Create.restype = C.c_void_p
L.MoorDyn_Create.argtypes = [C.c_char_p]
for name in ("MoorDyn_NCoupledDOF",):
    getattr(L, name).argtypes = [C.c_void_p, C.POINTER(C.c_uint)]
L.MoorDyn_Init.argtypes = [C.c_void_p, C.POINTER(C.c_double), C.POINTER(C.c_double)]
L.MoorDyn_Close.argtypes = [C.c_void_p]
for name in ("PMF_GetCoupledStiffness", "PMF_GetCoupledDamping", "PMF_GetCoupledMass"):
    getattr(L, name).argtypes = [C.c_void_p, C.POINTER(C.c_double)]
s = L.MoorDyn_Create(path.encode())
n = C.c_uint(0)
L.MoorDyn_NCoupledDOF(s, C.byref(n))
x0 = System.from_file(path).file_coupled_state()
x = (C.c_double * n.value)(*x0)
xd = (C.c_double * n.value)()
out = {"init": L.MoorDyn_Init(s, x, xd), "n": n.value}
for name in ("PMF_GetCoupledStiffness", "PMF_GetCoupledDamping", "PMF_GetCoupledMass"):
    buf = (C.c_double * (n.value * n.value))()
    out[name] = [getattr(L, name)(s, buf), list(buf)]
out["null_system"] = L.PMF_GetCoupledStiffness(None, (C.c_double * 1)())
out["null_out"] = L.PMF_GetCoupledStiffness(s, None)
L.MoorDyn_Close(s)
out["closed"] = L.PMF_GetCoupledStiffness(s, (C.c_double * (n.value * n.value))())
print("JSON " + json.dumps(out))
