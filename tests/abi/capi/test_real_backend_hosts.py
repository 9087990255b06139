"""Plain C hosts on pymoorfem's real physics (the default backend, ``pymoorfem.moordyn``), beside
the same hosts linked against MoorDyn's own libmoordyn from the ``moordyn`` wheel.

``capi/examples/md_host.c`` (no Python in it, its own process) drives Create / NCoupledDOF / Init /
Step / GetLineFairTen / GetFASTtens / Close with a harmonic surge of every coupled point, compiled
once against our headers + library and once against the reference library.  Like quantities are
compared (reference §1.6): ``GetLineFairTen`` is the top-*segment* tension in both; the coupling
force f (``FNORM``) is the end-node force.  Tolerances are those of the comparison issue: static
fairlead tension within 0.1 % (paper case), P_d = Σ(T_ours − T_md)² / ΣT_md² ≤ 0.002 over the
steady part of the dynamic run.

OC4 statics are compared at 1 %, on a copy of the file with ``pmf_elements_per_segment 8``
(``r-test-cases/capi_oc4_refined``): MoorDyn's 20-segment lumped-mass lines carry ~0.6-0.8 % error
in the top-segment tension against the converged catenary, and pymoorfem's own top-segment tension
at 1 element per segment is taken from the element's chord stretch, which is 2-3 % low at
20 segments (see ``test_oc4_static_fairten_unrefined`` and the README of that folder).
"""
from __future__ import annotations

import shutil

import numpy as np
import pytest

from capi_helpers import CATENARY, OC4, OC4_REFINED, REAL_TIMEOUT, clean_env, run, tagged

# md_host arguments: TMAX DT AMP PERIOD EVERY RAMP
CATENARY_RUN = (150.0, 0.075, 0.5, 7.5, 1, 5)      # 20 cycles at 1/7.5 Hz, ramp over 5 cycles
CATENARY_STEADY = 75.0                             # cycles 10..20
OC4_RUN = (40.0, 0.0125, 2.0, 12.5, 1, 1)          # platform-like surge of the three fairleads
OC4_STEADY = 15.0
PD_MAX = 0.002


def drive(exe, src, args, workdir, env):
    """Run md_host on a copy of ``src`` in ``workdir``; the parsed output."""
    workdir.mkdir(parents=True, exist_ok=True)
    inp = workdir / src.name
    shutil.copy(src, inp)
    proc = run([exe, inp, *args], env, cwd=workdir, timeout=REAL_TIMEOUT)
    out = proc.stdout

    def table(tag):
        return np.array([[float(v) for v in r] for r in tagged(out, tag)])

    return {
        "static": [float(v) for v in tagged(out, "STATIC")[0]],
        "rows": table("ROW"),
        "fnorm": table("FNORM"),
        "fast": {int(r[0]): [float(v) for v in r[1:]] for r in tagged(out, "FASTTENS")},
        "forces": [float(v) for v in tagged(out, "FORCES")[0]],
        "steps": int(tagged(out, "STEPS")[0][0]),
        "t": float(tagged(out, "STEPS")[0][2]),
        "wall": float(tagged(out, "WALL")[0][0]),
        "ndof": int(tagged(out, "NDOF")[0][0]),
        "stderr": proc.stderr,
    }


def p_d(ours: np.ndarray, real: np.ndarray, t0: float) -> list[float]:
    """P_d per column over t >= t0; rows are matched by step index (MoorDyn's clock sums dt in
    floating point and may take one extra step at the end)."""
    n = min(len(ours), len(real))
    a, b = ours[:n], real[:n]
    assert np.allclose(a[:, 0], b[:, 0], atol=1e-6), "the two runs are not on the same time grid"
    m = a[:, 0] >= t0
    assert m.sum() > 100
    return [float(np.sum((a[m, j] - b[m, j]) ** 2) / np.sum(b[m, j] ** 2)) for j in range(1, a.shape[1])]


def rel(a, b):
    return abs(a - b) / abs(b)


@pytest.fixture(scope="module")
def catenary(hosts, real_hosts, tmp_path_factory):
    d = tmp_path_factory.mktemp("catenary")
    ours = drive(hosts["md_host"], CATENARY, CATENARY_RUN, d / "ours", clean_env())
    real = drive(real_hosts["md_host"], CATENARY, CATENARY_RUN, d / "real", clean_env())
    return ours, real


@pytest.fixture(scope="module")
def oc4(hosts, real_hosts, tmp_path_factory):
    d = tmp_path_factory.mktemp("oc4")
    ours = drive(hosts["md_host"], OC4, OC4_RUN, d / "ours", clean_env())
    real = drive(real_hosts["md_host"], OC4, OC4_RUN, d / "real", clean_env())
    return ours, real


def test_catenary_runs_through_the_c_abi(catenary):
    ours, real = catenary
    assert ours["ndof"] == real["ndof"] == 3
    assert ours["steps"] == 2000 and ours["t"] == pytest.approx(150.0, abs=1e-9)
    assert len(ours["rows"]) == 2000
    assert np.all(np.diff(ours["rows"][:, 0]) > 0)


def test_catenary_static_fairlead_tension_within_0p1_percent(catenary):
    ours, real = catenary
    assert rel(ours["static"][0], real["static"][0]) < 1e-3


def test_catenary_dynamic_fairlead_tension_pd(catenary):
    ours, real = catenary
    pd = p_d(ours["rows"], real["rows"], CATENARY_STEADY)
    assert pd[0] <= PD_MAX
    # the coupling force (end-node force in both) agrees as well
    assert p_d(ours["fnorm"], real["fnorm"], CATENARY_STEADY)[0] <= PD_MAX


def test_catenary_fast_tensions_and_forces(catenary):
    """GetFASTtens: the end-node force in both (horizontal parts compared; the vertical ones
    subtract each model's own end-node mass)."""
    ours, real = catenary
    fh, fv, ah, av = ours["fast"][1]
    rfh, rfv, rah, rav = real["fast"][1]
    assert rel(fh, rfh) < 0.01 and rel(ah, rah) < 0.01
    assert fv < 0 and rfv < 0 and rel(fv, rfv) < 0.01
    # f: pulls the fairlead towards the anchor (-x) and down
    assert ours["forces"][0] < 0 and ours["forces"][2] < 0 and ours["forces"][1] == 0.0


def test_oc4_runs_through_the_c_abi(oc4):
    ours, real = oc4
    assert ours["ndof"] == real["ndof"] == 9
    assert ours["steps"] == 3200 and ours["t"] == pytest.approx(40.0, abs=1e-9)
    assert ours["rows"].shape == (3200, 4)


def test_oc4_dynamic_fairlead_tensions_pd(oc4):
    ours, real = oc4
    for pd in p_d(ours["rows"], real["rows"], OC4_STEADY):
        assert pd <= PD_MAX
    for pd in p_d(ours["fnorm"], real["fnorm"], OC4_STEADY):
        assert pd <= PD_MAX


def test_oc4_symmetric_lines_agree(oc4):
    """Lines 1 and 3 are mirror images under a surge: identical tensions in both libraries."""
    for res in oc4:
        assert res["rows"][:, 1] == pytest.approx(res["rows"][:, 3], rel=1e-9)


def test_oc4_static_fairten_refined_within_1_percent(hosts, real_hosts, tmp_path):
    args = (0.0125, 0.0125, 0.0, 12.5, 1, 0)
    ours = drive(hosts["md_host"], OC4_REFINED, args, tmp_path / "ours", clean_env())
    real = drive(real_hosts["md_host"], OC4_REFINED, args, tmp_path / "real", clean_env())
    unref = drive(real_hosts["md_host"], OC4, args, tmp_path / "real0", clean_env())
    # MoorDyn ignores the pymoorfem option: same numbers as the original file
    assert real["static"] == pytest.approx(unref["static"], rel=1e-12)
    for a, b in zip(ours["static"], real["static"]):
        assert rel(a, b) < 0.01
    # the end-node forces are insensitive to how the segment tension is evaluated
    for i in (1, 2, 3):
        assert rel(ours["fast"][i][0], real["fast"][i][0]) < 0.01


def test_oc4_static_fairten_unrefined(oc4):
    """OC4 as shipped (20 segments): MoorDyn's lumped-mass segment tension is ~0.8 % low at 20 segments
    (see the refined case), so the two agree within 1 %."""
    ours, real = oc4
    for a, b in zip(ours["static"], real["static"]):
        assert rel(a, b) < 0.01


# ---------------------------------------------------------------------- legacy v1 API
def v1(text):
    out = {}
    for row in tagged(text, "V1"):
        out.setdefault(row[0], []).append(row[1:])
    return out


def test_v1_host_on_the_real_backend(hosts, real_hosts, tmp_path):
    """MoorDynInit / MoorDynStep / GetFairTen / GetFASTtens / MoorDynClose on the catenary case."""
    res = {}
    for name, exe in (("ours", hosts["md_v1_host"]), ("real", real_hosts["md_v1_host"])):
        d = tmp_path / name
        d.mkdir()
        shutil.copy(CATENARY, d / CATENARY.name)
        res[name] = run([exe, d / CATENARY.name, 5, 0.075], clean_env(), cwd=d, timeout=REAL_TIMEOUT).stdout
    o, r = v1(res["ours"]), v1(res["real"])
    quirks = lambda text: {q[0]: q[1:] for q in tagged(text, "QUIRK")}
    assert quirks(res["ours"]) == quirks(res["real"])
    codes = ("MoorDynInit", "GetFASTtens", "GetFASTtensTooMany", "GetPointPosBad", "GetNodePosBadLine",
             "GetNodePosBadNode", "MoorDynClose", "MoorDynCloseAgain", "GetFairTenClosed")
    assert {c: o[c] for c in codes} == {c: r[c] for c in codes}
    assert o["MoorDynInit"] == [["0"]] and o["MoorDynClose"] == [["0"]]
    assert o["GetFairTenBad"] == [["-1"]]        # MoorDyn's value for a bad line is indeterminate
    assert float(o["T"][0][0]) == pytest.approx(0.375)
    # points held at their static position: the static tension, within 0.1 % of MoorDyn's
    assert rel(float(o["GetFairTen"][0][1]), float(r["GetFairTen"][0][1])) < 1e-3
    fo = [float(v) for v in o["FASTTENS"][0][1:]]
    fr = [float(v) for v in r["FASTTENS"][0][1:]]
    assert rel(fo[0], fr[0]) < 0.01 and rel(fo[2], fr[2]) < 0.01
    # GetPointPos(npoints) is the fairlead, GetNodePos(1, 0) the anchor: exact in both
    assert o["GetPointPos"][0] == r["GetPointPos"][0]
    assert [float(v) for v in o["GetNodePos"][0][1:]] == [0.0, 0.0, -200.0]
    assert o["GetNodePos"][0] == r["GetNodePos"][0]


# ---------------------------------------------------------------------- threads, C host
def test_two_pthreads_on_the_real_backend(hosts, real_hosts, tmp_path):
    """Two host threads, each with its own system, step concurrently: each gets exactly what it
    gets alone, and (up to the impulsive start, xd != 0 at Init) what MoorDyn gets."""
    args = [40, 0.075, 0.05]
    shutil.copy(CATENARY, tmp_path / CATENARY.name)
    inp = tmp_path / CATENARY.name

    def threads(exe, n):
        proc = run([exe, inp, n, *args], clean_env(), cwd=tmp_path, timeout=REAL_TIMEOUT)
        return {int(r[0]): r for r in tagged(proc.stdout, "THREAD")}

    o = threads(hosts["md_threads"], 2)
    alone = threads(hosts["md_threads"], 1)
    m = threads(real_hosts["md_threads"], 2)
    assert sorted(o) == [0, 1]
    assert o[0][6:] == alone[0][6:]                      # bit for bit
    for j in (0, 1):
        assert o[j][2] == "0" and float(o[j][4]) == pytest.approx(3.0, abs=1e-9)
        fo = np.array([float(v) for v in o[j][6:]])
        fm = np.array([float(v) for v in m[j][6:]])
        assert np.linalg.norm(fo - fm) / np.linalg.norm(fm) < 0.03
    assert o[0][6:] != o[1][6:]


# ---------------------------------------------------------------------- benchmark smoke test
def test_capi_rtf_benchmark_runs(capi, real_lib):
    """``pymoorfem bench capi`` on the real backend (pymoorfem.studies.bench_abi.real_backend), tiny settings."""
    from pymoorfem.studies.bench_abi import real_backend
    res = real_backend(n=200, t_sim=0.25, lib=capi["lib"], rounds=1)
    assert res["overhead"]["c_step_us"] > 0 and res["overhead"]["python_step_us"] > 0
    ours, md = res["rtf"]["pymoorfem"], res["rtf"]["moordyn"]
    assert ours["steps"] == md["steps"] == 20
    assert ours["rtf"] > 0 and md["rtf"] > 0
    for a, b in zip(ours["final_fairten_N"], md["final_fairten_N"]):
        assert abs(a - b) / b < 0.05
