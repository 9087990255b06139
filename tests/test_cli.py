"""The command line: every command does its job and reports numbers that can be checked."""
import json
from pathlib import Path

import pytest

from pymoorfem.cli import main
from pymoorfem.io.outputs import read_out_file

CASES = Path(__file__).resolve().parents[1] / "r-test-cases"


def test_help_lists_every_command(capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    text = capsys.readouterr().out
    for cmd in ("run", "compare", "check", "reproduce", "bench", "build-capi", "build-fmu"):
        assert cmd in text


def test_check_reports_contents_and_unsupported_features(capsys):
    assert main(["check", str(CASES / "md_lineFail/moordyn.dat")]) == 0
    text = capsys.readouterr().out.lower()
    assert "rod" in text and "failure" in text and "unsupported" in text


def test_check_names_the_line_of_bad_input(tmp_path, capsys):
    bad = tmp_path / "bad.dat"
    src = (CASES / "paper_catenary/catenary.dat").read_text().replace("835.35", "835,35x")
    bad.write_text(src)
    assert main(["check", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "bad.dat:" in err and "UnstrLen" in err


def test_run_writes_moordyn_files_with_the_physics(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["run", str(CASES / "paper_catenary/catenary.dat"), "--harmonic", "point2_x:0.5:7.5",
                 "--ramp", "1", "--tmax", "22.5", "--dt", "0.075", "--outdir", str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    names, units, data = read_out_file(out / "catenary.out")
    assert list(names[:3]) == ["Time", "FairTen1", "AnchTen1"]
    assert list(units[:2]) == ["(s)", "N"]
    assert data.shape[0] == 301 and data[-1, 0] == pytest.approx(22.5)
    # the static fairlead tension of the Table 3 chain (analytic elastic catenary: 1.1039 MN)
    assert data[0, 1] == pytest.approx(1.1039e6, rel=1e-3)
    assert summary["lines"][0]["fairlead_N"]["static"] == pytest.approx(data[0, 1], rel=1e-6)  # 7 digits in .out
    # surging 0.5 m towards and away from the anchor swings the tension both ways
    assert data[:, 1].max() > data[0, 1] * 1.02 and data[:, 1].min() < data[0, 1] * 0.98


def test_bad_harmonic_dof_is_reported(capsys):
    assert main(["run", str(CASES / "paper_catenary/catenary.dat"), "--harmonic", "body1_x:1:10",
                 "--tmax", "1"]) == 2
    assert "point2_x" in capsys.readouterr().err


def test_compare_json_is_clean_and_agrees(capsys):
    pytest.importorskip("moordyn")
    assert main(["compare", str(CASES / "paper_catenary/catenary.dat"), "--harmonic", "point2_x:0.5:7.5",
                 "--tmax", "30", "--dt", "0.075", "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    line = res["lines"][0]
    assert abs(line["static_fairlead_rel_diff"]) < 1e-3
    assert line["Pd_fairlead"] < 2e-3 and line["Pd_anchor"] < 2e-3
    assert res["wall_s"]["pymoorfem"] > 0 and res["wall_s"]["moordyn"] > 0


def test_reproduce_static_rope_json(capsys):
    assert main(["reproduce", "static-rope", "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert res["elongation"] == pytest.approx(1.1053648264096, rel=1e-11)
    assert res["energy"] == pytest.approx(0.7528302282958, rel=1e-11)


def test_bench_oc4_short_run_agrees_with_moordyn():
    """The coupled benchmark's two runs are the same physics: their coupled forces agree."""
    pytest.importorskip("moordyn")
    from pymoorfem.studies import bench
    res = bench.oc4(t_end=2.0)
    assert res["steps"] == 160
    for key in ("static_s", "wall_s", "moordyn_wall_s", "ratio", "static_ratio"):
        assert res[key] > 0
    # fairlead loads of MN; the two models within 2 % of the largest over the ramp-up
    assert res["max_force_difference"] < 0.02
    assert 1.0 <= res["residuals_per_step"] <= 6.0
