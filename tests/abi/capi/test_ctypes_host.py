"""libmoordyn.so.2 driven through ctypes from a Python process (the embedded code then runs in
the host's own interpreter).  Every scenario runs in a fresh process (ctypes_host.py)."""
import json
import math
import sys
from pathlib import Path

import pytest

from capi_helpers import PYTHON, clean_env, fake_env, run

HOST = Path(__file__).with_name("ctypes_host.py")
K = 1000.0


def ctypes_host(lib, path, scenario, env, cwd=None):
    proc = run([PYTHON, HOST, lib, path, scenario], env, cwd=cwd)
    line = [l for l in proc.stdout.splitlines() if l.startswith("JSON ")][-1]
    return json.loads(line[5:]), proc


@pytest.fixture(scope="module")
def abi(capi, tmp_path_factory):
    from capi_helpers import FAKE_INPUT
    d = tmp_path_factory.mktemp("abi")
    (d / "fake.txt").write_text(FAKE_INPUT)
    res, proc = ctypes_host(capi["lib"], d / "fake.txt", "abi", fake_env(), cwd=d)
    return res, proc.stderr


def test_null_and_bogus_handles_give_invalid_value(abi):
    r, _ = abi
    for k in ("null_ncdof", "null_init", "null_step", "null_close", "null_fairten", "bogus_close",
              "bogus_fairten", "ncdof_nullout", "init_null_x", "nodepos_nullout", "step_nullf",
              "step_nullt", "fasttens_nulln", "line_as_point", "point_as_line", "attached_bad"):
        assert r[k] == -6, k
    assert r["null_getline"] is None


def test_missing_file_gives_null(abi):
    r, err = abi
    assert r["create_missing"] is None
    assert "Error (-1) during the Mooring System creation" in err


def test_counts_and_one_based_object_indices(abi):
    r, _ = abi
    assert r["ndof"] == 6
    assert r["nLines"] == [0, 2] and r["nPoints"] == [0, 4]
    assert r["nBodies"] == [0, 0] and r["nRods"] == [0, 0]
    for k in ("getline0", "getline3", "getpoint5", "getbody1", "getrod1"):
        assert r[k] is None, k
    assert r["getline_same_handle"]
    assert r["lineid"] == [0, 1]


def test_node_indices_run_from_0_to_N(abi):
    r, _ = abi
    assert r["lineN"] == [0, 4] and r["linenodes"] == [0, 5]
    assert r["nodepos0"] == [0, [10.0, 0.0, -100.0]]      # anchor
    assert r["nodeposN"] == [0, [0.0, 0.0, -10.0]]       # fairlead
    assert r["nodeposN1"] == -6
    assert r["nodeM2"] == [0, [3.0, 0, 0, 0, 3.0, 0, 0, 0, 3.0]]   # matrices flattened row by row


def test_step_overwrites_t_with_internal_time_and_keeps_dt(abi):
    r, _ = abi
    assert r["step"] == 0
    assert r["step_t"] == 0.5            # the host passed t = 100: ignored
    assert r["step_dt"] == 0.5
    # f = -k (x + xd dt - a), xd = 0.1 (k+1)
    want = []
    for i, (a, r0) in enumerate(zip([(10, 0, -100), (-10, 0, -100)], [(0, 0, -10), (0, 5, -10)])):
        want += [-K * (r0[j] + 0.1 * (3 * i + j + 1) * 0.5 - a[j]) for j in range(3)]
    assert r["step_f"] == pytest.approx(want)
    assert r["step_again"] == [0, 1.0]   # internal time accumulates


def test_step_with_nonpositive_dt_only_returns_forces(abi):
    r, _ = abi
    for k in ("step_dt0", "step_dtneg"):
        rc, t, f = r[k]
        assert rc == 0 and t == 7.0       # *t untouched
        assert f == pytest.approx(r["step_f"])


def test_nan_gives_nan_error_and_leaves_t(abi):
    r, _ = abi
    assert r["step_nan"] == [-4, 5.0]


def test_fast_tensions(abi):
    r, _ = abi
    rc, (fh, fv, ah, av) = r["fasttens"]
    assert rc == 0
    assert fv == pytest.approx([K * 90.15, K * 90.3])
    assert r["fasttens_toomany"] == -6 and r["fasttens_zero"] == 0


def test_exceptions_map_to_codes_and_never_cross(abi):
    r, err = abi
    assert r["setdt_bad"] == -6                 # ParameterError.code
    assert r["settscheme_explode"] == -255      # ZeroDivisionError
    assert "ZeroDivisionError" in err and "Traceback" in err
    assert r["setdt"] == 0 and r["getdt"] == [0, 0.01] and r["getdt2"] == [0, 0.02]


def test_unsupported_features_are_non_implemented(abi):
    r, err = abi
    for k in ("getcfl", "savevtk", "savelinevtk", "wavekininit", "breakline", "nodeBendStiff"):
        assert r[k] == -7, k
    assert r["getwaves"] is None and r["getseafloor"] is None
    assert "not implemented by the backend" in err


def test_time_scheme_name(abi):
    r, _ = abi
    assert r["tscheme_len"] == [0, len("Fake Euler") + 1]
    assert r["tscheme"] == [0, "Fake Euler"]


def test_serialize_round_trip(abi):
    r, _ = abi
    assert r["serialize_size"][0] == 0 and r["serialize_size"][1] % 8 == 0
    assert r["serialize"] == 0 and r["deserialize"] == 0 and r["deserialize_null"] == -6
    before, moved, restored = r["restore"]
    assert moved != before and restored == before


def test_two_instances_and_closed_handles(abi):
    r, _ = abi
    assert r["second_distinct"] and r["second_line_distinct"]
    assert r["second_fairten"] == pytest.approx(K * math.hypot(10, 90))
    assert r["close"] == 0
    for k in ("close_again", "closed_step", "closed_line"):
        assert r[k] == -6, k
    assert r["closed_getline"] is None
    assert r["second_alive"] == 0 and r["close2"] == 0


def test_log_reaches_the_backend(abi):
    r, err = abi
    assert r["log"] == 0 and "hello from the host" in err


def test_wave_number_matches_moordyn(abi, real_lib):
    import ctypes
    r, _ = abi
    lib = ctypes.CDLL(str(real_lib))
    lib.WaveNumber.restype = ctypes.c_double
    lib.WaveNumber.argtypes = [ctypes.c_double] * 3
    want = [lib.WaveNumber(w, 9.81, h) for w, h in ((0.5, 200.0), (1.0, 20.0), (2.0, 5.0))]
    assert r["wavenumber"] == pytest.approx(want, rel=1e-6)
    for w, h, k in zip((0.5, 1.0, 2.0), (200.0, 20.0, 5.0), r["wavenumber"]):
        assert 9.81 * k * math.tanh(k * h) == pytest.approx(w * w, rel=1e-12)


def test_python_threads_through_ctypes(capi, fake_input):
    res, _ = ctypes_host(capi["lib"], fake_input, "threads", fake_env(), cwd=fake_input.parent)
    anchors, fair = [(10, 0, -100), (-10, 0, -100)], [(0, 0, -10), (0, 5, -10)]
    for j, th in enumerate(res["threads"]):
        assert th["rc"] == 0 and th["close"] == 0
        assert th["t"] == pytest.approx(2.0)
        shift = 0.05 * (j + 1) * 2.0
        want = [-K * (r0[i] + shift - a[i]) for a, r0 in zip(anchors, fair) for i in range(3)]
        assert th["f"] == pytest.approx(want, rel=1e-9)


def test_forwarding_is_exact_against_moordyn(capi, real_lib, oc4_input):
    """Our library with the real ``moordyn`` Python package as backend gives MoorDyn's own numbers.

    (Only the time differs in the last bits: without a backend GetTime the C layer sums dt.)
    """
    ours, _ = ctypes_host(capi["lib"], oc4_input, "compare",
                          clean_env(PYMOORFEM_CAPI_BACKEND="moordyn"), cwd=oc4_input.parent)
    real, _ = ctypes_host(real_lib, oc4_input, "compare", clean_env(), cwd=oc4_input.parent)
    assert ours["rc"] == real["rc"] == 0
    assert ours["f"] == real["f"]
    assert ours["fairten"] == real["fairten"]
    assert ours["t"] == pytest.approx(real["t"], abs=1e-12)


def test_version_guard_in_a_foreign_python(capi, fake_input):
    """A 3.11-built library loaded into another Python version refuses to start (no hang)."""
    import glob
    import shutil
    me = f"{sys.version_info.major}.{sys.version_info.minor}"
    others = [p for p in glob.glob("/root/.pyenv/versions/3.1[0-9]*/bin/python3")
              if f"/{me}." not in p] + [shutil.which(f"python3.{m}") or "" for m in (10, 12, 13)]
    others = [p for p in others if p and Path(p).exists()]
    if not others:
        pytest.skip("no other Python version available")
    code = ("import ctypes as C, sys\n"
            "L = C.CDLL(sys.argv[1]); L.MoorDyn_Create.restype = C.c_void_p\n"
            "print('CREATE', L.MoorDyn_Create(sys.argv[2].encode()))\n"
            "print('STEP', L.MoorDyn_Step(None, None, None, None, None, None))\n")
    proc = run([others[0], "-c", code, capi["lib"], fake_input], fake_env(), timeout=60)
    assert "CREATE None" in proc.stdout and "STEP -255" in proc.stdout
    assert "built for Python" in proc.stderr
