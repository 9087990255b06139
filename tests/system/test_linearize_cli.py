"""``pymoorfem linearize``: the JSON's exact layout, the DOF names in MoorDyn's order, ``--at``, the modes
and the state-space file; bad input names the option."""
from __future__ import annotations

import json

import numpy as np
import pytest

import pymoorfem.moordyn as md
from pymoorfem.cli import main

OC4 = "md_5MW_OC4Semi/moordyn.dat"


def run_json(capsys, *argv):
    assert main(["linearize", *map(str, argv), "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_json_is_dofs_x_k_and_matches_the_python_module(case, capsys):
    path = case(OC4)
    r = run_json(capsys, path)
    assert list(r) == ["dofs", "x", "K"]
    assert r["dofs"] == [f"point{p}_{c}" for p in (4, 5, 6) for c in "xyz"]
    assert r["x"] == pytest.approx([20.434, 35.393, -14.0, -40.868, 0.0, -14.0, 20.434, -35.393, -14.0])
    system = md.Create(str(path))
    md.Init(system, r["x"], [0.0] * 9)
    assert np.allclose(r["K"], md.GetCoupledStiffness(system), rtol=1e-9)
    md.Close(system)


def test_at_another_state_and_the_extras(case, capsys, tmp_path):
    path = case(OC4)
    base = run_json(capsys, path)
    x = np.array(base["x"])
    x[[0, 3, 6]] += 5.0                               # the fairleads 5 m along +x
    r = run_json(capsys, path, "--at", ",".join(str(float(v)) for v in x), "--dynamic", "--modes", "3",
                 "--state-space", tmp_path / "ss.npz")
    assert r["x"] == pytest.approx(list(x))
    K0, K1 = np.array(base["K"]), np.array(r["K"])
    assert K1[3, 3] > K0[3, 3]                        # line 2 (anchor at x = −837.6) tightens
    assert K1[0, 0] < K0[0, 0]                        # line 1 (anchor at x = +418.8) slackens
    assert set(r) >= {"C", "M", "f", "modes_hz", "state_space"}
    assert len(r["modes_hz"]) == 3 and 0 < r["modes_hz"][0] <= r["modes_hz"][2]
    ss = np.load(tmp_path / "ss.npz")
    assert ss["A"].shape[0] == r["state_space"]["states"] and ss["D"].shape == (9, 27)
    assert list(ss["outputs"])[:1] == ["f_point4_x"]


def test_table_output_names_the_dofs(case, capsys):
    path = case(OC4)
    assert main(["linearize", str(path), "--platform"]) == 0
    out = capsys.readouterr().out
    assert "platform_pitch" in out and "K = -df/dx [N/m, N/rad, N m/m, N m/rad]" in out


def test_bad_state_names_the_option_and_the_dofs(case, capsys):
    assert main(["linearize", str(case(OC4)), "--at", "1,2,3"]) == 2
    err = capsys.readouterr().err
    assert "--at" in err and "9 comma-separated numbers" in err and "point4_x" in err
