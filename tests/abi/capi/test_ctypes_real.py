"""libmoordyn.so.2 from a Python process through ctypes, on the real backend (pymoorfem.moordyn),
with the paper's catenary file (one fixed anchor, one coupled fairlead, 100 segments).

Error codes for NULL and bad arguments, a closed handle, a missing file and a file with an
unsupported feature; two instances at once; two Python threads; and the list of functions that
return ``MOORDYN_NON_IMPLEMENTED`` (-7) or NULL on the real backend, with the host surviving them.
"""
import pytest

from capi_helpers import CATENARY, REAL_TIMEOUT, UNSUPPORTED, clean_env
from test_ctypes_host import HOST, PYTHON, run

import json
import shutil

INVALID, NON_IMPLEMENTED, NAN, UNHANDLED = -6, -7, -4, -255

#: What the finite-strain model does not support: every one returns -7 (handle getters NULL).
NON_IMPLEMENTED_CODES = (
)
#: the conveyed fluid's pressure (pymoorfem/kernels/bending.h): set (0), and IsLinePressBend says so after
PRESSURE_SETTERS = ("SetLinePressBend", "SetLinePressInt")
#: MoorDyn's VTK writers (pymoorfem.facade.vtk): 0, and the files are written in the host's folder
VTK_WRITERS = ("SaveVTK", "SaveLineVTK", "SavePointVTK")
NULL_HANDLES = ("GetSeafloor", "GetRod")
#: the host's wave kinematics of a file without them (WaveKin 0): no nodes, and nothing to set
STILL_WATER = {"GetWaves": "handle", "ExternalWaveKinInit": 0, "ExternalWaveKinGetN": 0,
               "ExternalWaveKinGetCoordinates": 0, "ExternalWaveKinSet": -6}


def host(lib, scenario, workdir, *extra):
    shutil.copy(CATENARY, workdir / CATENARY.name)
    proc = run([PYTHON, HOST, lib, workdir / CATENARY.name, scenario, *extra], clean_env(), cwd=workdir,
               timeout=REAL_TIMEOUT)
    line = [l for l in proc.stdout.splitlines() if l.startswith("JSON ")][-1]
    return json.loads(line[5:]), proc.stderr


@pytest.fixture(scope="module")
def real(capi, tmp_path_factory):
    return host(capi["lib"], "real", tmp_path_factory.mktemp("ctypes_real"), UNSUPPORTED)


def test_null_handles_give_invalid_value(real):
    r, err = real
    for k in ("null_ncdof", "null_init", "null_step", "null_close", "null_fairten", "null_nodepos",
              "null_pointpos", "null_rodforce", "null_waveskin", "null_depthat", "bogus_close"):
        assert r[k] == INVALID, k
    assert r["null_getline"] is None
    assert "Error (-6) in MoorDyn_Step: Null system received" in err


def test_missing_file(real):
    r, err = real
    assert r["create_missing"] is None
    assert r["v1_init_missing"] == UNHANDLED
    assert r["v1_close_none"] == INVALID
    assert "Error (-1) during the Mooring System creation" in err and "/no/such/dir/lines.txt" in err


def test_unsupported_feature_gives_null_and_names_it(real):
    r, err = real
    assert r["create_failing"] is None
    assert "Error (-7) during the Mooring System creation" in err
    assert "Turbine" in err


def test_system_counts_and_indices(real):
    r, _ = real
    assert r["create_ok"] and r["ndof"] == 3 and r["x0"] == [796.7, 0.0, -14.0]
    assert r["init"] == 0 and r["init_null_x"] == INVALID and r["ncdof_nullout"] == INVALID
    assert r["nLines"] == [0, 1] and r["nPoints"] == [0, 2]
    assert r["nBodies"] == [0, 0] and r["nRods"] == [0, 0]
    for k in ("getline0", "getline2", "getpoint0", "getpoint3", "getbody1", "getrod1"):
        assert r[k] is None, k
    assert r["same_handle"]
    assert r["lineN"] == [0, 100]
    assert r["nodepos0"] == [0, [0.0, 0.0, -200.0]]
    assert r["nodeposN"] == [0, [796.7, 0.0, -14.0]]
    assert r["nodeposN1"] == INVALID and r["nodepos_nullout"] == INVALID
    assert r["point_type"] == [0, -1]
    assert r["point_as_line"] == INVALID and r["line_as_point"] == INVALID
    assert r["attached"] == [0, True, 1] and r["attached_bad"] == INVALID


def test_tensions_on_the_real_physics(real):
    r, _ = real
    rc, ten = r["fairten"]
    assert rc == 0 and ten == pytest.approx(1.1e6, rel=0.01)        # MoorDyn: 1.10087e6
    # GetLineFairTen = |GetLineNodeTen(N)|, which points along the top segment (+x, +z)
    rc, tn = r["nodeten_N"]
    assert rc == 0 and sum(v * v for v in tn) ** 0.5 == pytest.approx(ten, rel=1e-12)
    assert tn[0] > 0 and tn[2] > 0
    assert r["maxten"][0] == 0 and r["maxten"][1] < ten
    rc, (fh, fv, ah, av) = r["fasttens"]
    assert rc == 0 and fh == pytest.approx(9.06e5, rel=0.01) and fv < 0
    assert r["fasttens_toomany"] == INVALID


def test_step_semantics_on_the_real_physics(real):
    r, _ = real
    rc, t, dt, f = r["step"]
    assert rc == 0 and t == pytest.approx(0.075) and dt == 0.075      # t overwritten, dt kept
    assert f[0] < 0 and f[1] == 0.0 and f[2] < 0                        # towards the anchor, down
    rc, t0, f0 = r["step_dt0"]
    assert rc == 0 and t0 == 7.0 and f0 == f
    assert r["step_nullf"] == INVALID and r["step_nullt"] == INVALID
    rc, t3 = r["step_nan"]
    assert rc == NAN and t3 == 1.0                                      # t left alone
    assert r["close3"] == 0


def test_serialize_round_trip(real):
    r, _ = real
    assert r["serialize_size"] == 0 and r["serialize"] == 0 and r["deserialize"] == 0
    before, moved, after = r["restore"]
    assert moved != pytest.approx(before, rel=1e-3)
    assert after == before


def test_break_line_with_the_real_backend(real):
    """MoorDyn_BreakLine: 0, a new point, and the broken point holds nothing after the next step."""
    rc, before, after, rc_step, force = real[0]["break_line"]
    assert (rc, after - before, rc_step) == (0, 1, 0)


def test_non_implemented_with_the_real_backend(real):
    r, err = real
    ni = r["non_implemented"]
    assert set(ni) == (set(NON_IMPLEMENTED_CODES) | set(NULL_HANDLES) | set(VTK_WRITERS) | set(STILL_WATER)
                       | set(PRESSURE_SETTERS))
    for name, expected in STILL_WATER.items():
        assert (ni[name] is not None) if expected == "handle" else ni[name] == expected, name
    for name in PRESSURE_SETTERS:
        assert ni[name] == 0, name
    for name in VTK_WRITERS:
        assert ni[name] == 0, name
    for name in NON_IMPLEMENTED_CODES:
        assert ni[name] == NON_IMPLEMENTED, name
        assert f"Error (-7) in MoorDyn_{name}" in err, name
    for name in NULL_HANDLES:
        assert ni[name] is None, name
    # MoorDyn's lumped node quantities at node 1 of the catenary (100 segments of 8.3535 m):
    # submerged weight (113.35 − 1025·π·0.0766²/4)·9.80665 N/m per node length, mass m·l (Ca = 0)
    nodes = r["node_getters"]
    assert all(code == 0 for code, _ in nodes.values()), nodes
    l_node = 835.35 / 100
    w = (113.35 - 1025.0 * 3.141592653589793 * 0.0766 ** 2 / 4) * 9.80665
    assert nodes["Weight"][1] == pytest.approx([0.0, 0.0, -w * l_node], rel=1e-12, abs=1e-9)
    assert nodes["BendStiff"][1] == [0.0, 0.0, 0.0] and nodes["FroudeKrilov"][1] == [0.0, 0.0, 0.0]
    m = nodes["M"][1]
    assert m[0] == pytest.approx(113.35 * l_node, rel=1e-12) and m[1] == 0.0 and m[4] == m[0] == m[8]
    # pressure bending switched on by SetLinePressBend (a zero pressure: no load); a cable (EI = 0) reports
    # MoorDyn's zero curvature
    assert r["press_bend"] == [0, 1] and r["curv"] == [0, 0.0]
    assert r["v1_wavekin"] == 0 and r["v1_wavekin_live"] == 0
    # the system keeps working after every one of them
    assert r["alive_after"][0] == 0 and r["alive_after"][1][0] == 0


def test_two_instances_and_a_closed_handle(real):
    r, _ = real
    assert r["second_distinct"] and r["second_init"] == 0 and r["second_line_distinct"]
    a, b = r["second_untouched"]
    assert a == b                                        # stepping s did not move s2
    assert r["close"] == 0
    for k in ("close_again", "closed_step", "closed_init", "closed_line", "closed_point"):
        assert r[k] == INVALID, k
    assert r["closed_getline"] is None
    assert r["second_alive"] == [0, 0] and r["close2"] == 0
    assert r["v1_init"] == 0 and r["v1_close"] == 0


def test_two_python_threads_on_the_real_backend(capi, tmp_path):
    res, _ = host(capi["lib"], "real_threads", tmp_path)
    par, ser = res["parallel"], res["serial"]
    assert [p["rc"] for p in par] == [0, 0] and [p["close"] for p in par] == [0, 0]
    for p, s in zip(par, ser):
        assert p["t"] == pytest.approx(30 * 0.075)
        assert p["f"] == s["f"] and p["fairten"] == s["fairten"]     # bit for bit
    assert par[0]["f"] != par[1]["f"]


def test_time_step_scheme_and_winch_with_the_real_backend(real):
    """SetCFL/GetDt in MoorDyn's terms (the catenary chain: 100 segments of 8.3535 m, EA 753.6 MN,
    113.35 kg/m), any MoorDyn scheme name accepted, a name MoorDyn refuses gives -6; the line's length,
    reeling rate and EA set at run time."""
    r, err = real
    rt = r["runtime"]
    period = 2 * 3.141592653589793 * (835.35 / 100) / (753.6e6 / 113.35) ** 0.5
    assert rt["SetTimeScheme_aca10"] == 0 and rt["SetTimeScheme_rk3"] == INVALID
    assert rt["SetCFL"] == 0 and rt["GetDt"][0] == 0 and rt["GetDt"][1] == pytest.approx(0.5 * period, rel=1e-12)
    assert rt["SetCFL_bad"] == INVALID and rt["SetDt"] == 0
    assert rt["GetCFL"][0] == 0 and rt["GetCFL"][1] == pytest.approx(0.025 / period, rel=1e-12)
    assert rt["SetLineConstantEA"] == 0 and rt["GetLineConstantEA"] == [0, 1e9]
    assert rt["SetLineUnstretchedLength"] == 0 and rt["SetLineUnstretchedLength_bad"] == INVALID
    assert rt["SetLineUnstretchedLengthVel"] == 0 and rt["SetLineUnstretchedLengthVel_stop"] == 0
    assert rt["GetLineUnstretchedLength"][1] == pytest.approx(830.0 + 0.5 * 4 * 0.075, rel=1e-12)
    assert "Error (-6) in MoorDyn_SetTimeScheme" in err
