"""pymoorfem's C extensions (pymoorfem_ext.h): PMF_GetCoupledStiffness/Damping/Mass from a C host
(ctypes, its own process) equal the Python module's matrices; NULL and closed handles give -6."""
import json
from pathlib import Path

import numpy as np

from capi_helpers import OC4, REAL_TIMEOUT, clean_env, run
from test_ctypes_host import PYTHON

import pymoorfem.moordyn as md

HOST = Path(__file__).with_name("pmf_host.py")


def test_coupled_matrices_through_the_c_abi(capi, tmp_path):
    proc = run([PYTHON, HOST, capi["lib"], OC4], clean_env(), cwd=tmp_path, timeout=REAL_TIMEOUT)
    r = json.loads([l for l in proc.stdout.splitlines() if l.startswith("JSON ")][-1][5:])
    assert r["init"] == 0 and r["n"] == 9
    system = md.Create(str(OC4))
    md.Init(system, md.GetSystem(system).file_coupled_state(), np.zeros(9))
    for cname, python in (("PMF_GetCoupledStiffness", md.GetCoupledStiffness),
                          ("PMF_GetCoupledDamping", md.GetCoupledDamping),
                          ("PMF_GetCoupledMass", md.GetCoupledMass)):
        code, values = r[cname]
        expected = np.array(python(system))
        assert code == 0
        assert np.allclose(np.reshape(values, (9, 9)), expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max())
    md.Close(system)
    assert r["null_system"] == -6 and r["null_out"] == -6 and r["closed"] == -6
    assert np.reshape(r["PMF_GetCoupledStiffness"][1], (9, 9))[0, 0] > 1e4     # N/m along the fairlead line
