"""The command line: every command does its job and reports numbers that can be checked."""
import json
from pathlib import Path

import pytest

from pymoorfem.cli import main
from pymoorfem.io.out_reader import read_out_file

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
    assert "rod" in text and "failures: 4" in text and "supported: yes" in text
    assert main(["check", str(Path(__file__).parent / "abi" / "capi" / "unsupported_turbine.txt")]) == 0
    text = capsys.readouterr().out.lower()
    assert "turbine" in text and "unsupported" in text
    assert main(["check", str(CASES / "mdc_viv/viv.txt")]) == 0
    assert "supported: yes" in capsys.readouterr().out.lower()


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


# ------------------------------------------------------------------------------ reliability (issue 17)
CATENARY = CASES / "paper_catenary/catenary.dat"


@pytest.mark.parametrize("option,value", [("--dt", "0"), ("--dt", "-1"), ("--dt", "nan"), ("--dt", "inf"),
                                          ("--tmax", "-1"), ("--tmax", "nan"), ("--tmax", "0")])
def test_run_refuses_times_that_integrate_nothing(option, value, capsys):
    """argparse's error (exit code 2) naming the option, before anything is read or run."""
    with pytest.raises(SystemExit) as info:
        main(["run", str(CATENARY), option, value])
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert f"argument {option}" in err and "finite time > 0" in err and "Traceback" not in err


def test_run_refuses_a_step_count_beyond_the_limit(capsys):
    assert main(["run", str(CATENARY), "--tmax", "1e9", "--dt", "1e-3"]) == 2
    assert "above the limit" in capsys.readouterr().err


def test_run_outdir_equal_to_the_input_folder_is_a_usage_error(tmp_path, capsys):
    case = tmp_path / "case"
    case.mkdir()
    (case / "catenary.dat").write_text(CATENARY.read_text())
    assert main(["run", str(case / "catenary.dat"), "--outdir", str(case), "--tmax", "0.1", "--dt", "0.1"]) == 2
    err = capsys.readouterr().err
    assert "own folder" in err and "Traceback" not in err
    assert sorted(p.name for p in case.iterdir()) == ["catenary.dat"]


def test_run_outdir_copies_exactly_the_files_the_input_reads(tmp_path, capsys):
    """The input and its curve file in a subfolder are copied (the run works from the copy); hidden files and
    other files beside the input are not."""
    case = tmp_path / "case"
    (case / "curves").mkdir(parents=True)
    (case / "curves" / "chain_ea.txt").write_text("EA curve\nstrain tension\n(-) (N)\n0 0\n0.01 7.536e6\n"
                                                  "0.02 1.5072e7\n")
    text = CATENARY.read_text().replace("7.536000e+08", "curves/chain_ea.txt")
    (case / "catenary.dat").write_text(text)
    (case / ".secret").write_text("not for copying")
    (case / "notes.txt").write_text("nor this")
    out = tmp_path / "out"
    assert main(["run", str(case / "catenary.dat"), "--outdir", str(out), "--tmax", "0.2", "--dt", "0.1",
                 "--json"]) == 0
    copied = sorted(str(p.relative_to(out)) for p in out.rglob("*") if p.is_file() and p.suffix != ".out")
    assert copied == ["catenary.dat", "curves/chain_ea.txt"]
    summary = json.loads(capsys.readouterr().out)
    # a tabulated EA of 7.536e8 N: the Table 3 chain again, its static fairlead tension 1.1039 MN
    assert summary["lines"][0]["fairlead_N"]["static"] == pytest.approx(1.1039e6, rel=2e-3)


def test_build_fmu_into_an_existing_folder_is_a_clean_error(tmp_path, capsys):
    target = tmp_path / "fmus"
    target.mkdir()
    assert main(["build-fmu", str(CATENARY), "-o", str(target)]) == 2
    err = capsys.readouterr().err
    assert "is a folder" in err and "Traceback" not in err
    assert list(target.iterdir()) == [] and list(tmp_path.glob("*.tmp")) == []


def test_compare_when_moordyn_init_fails_is_a_clean_error(tmp_path, capsys):
    """MoorDyn's Init fails (-1) on a missing fileIC, which pymoorfem ignores (it solves its own statics)."""
    pytest.importorskip("moordyn")
    bad = tmp_path / "catenary.dat"
    bad.write_text(CATENARY.read_text().replace("1 disableOutTime", "1 disableOutTime\nmissing_ic.txt fileIC"))
    assert main(["compare", str(bad), "--tmax", "0.2", "--dt", "0.1"]) == 1
    err = capsys.readouterr().err
    assert "moordyn.Init failed with code -1" in err and "Traceback" not in err


def test_check_builds_the_system(tmp_path, capsys):
    """'supported: yes' means Create accepts the file: a file that parses but does not build says no, with
    the error Create gives; a file without lines (MoorDyn accepts one) says yes."""
    import pymoorfem.moordyn as md
    bad = tmp_path / "huge.dat"
    bad.write_text(CATENARY.read_text().replace("835.35 100", "835.35 20000"))
    assert main(["check", str(bad)]) == 0
    text = capsys.readouterr().out
    assert "supported: no, Create refuses it" in text and "NumSegs = 20000" in text and "huge.dat:15" in text
    with pytest.raises(md.MoorDynError, match="NumSegs = 20000"):
        md.Create(str(bad))
    empty = tmp_path / "nolines.dat"
    empty.write_text("\n".join(ln for ln in CATENARY.read_text().splitlines()
                               if not ln.startswith("1 chain") and "Ten1" not in ln))
    assert main(["check", str(empty)]) == 0
    assert "supported: yes" in capsys.readouterr().out
    md.Close(md.Create(str(empty)))


def test_compare_without_tmax_runs_the_documented_default_of_60_s(capsys):
    """``compare`` without --tmax runs 60 s (its documented default), with P_d over the second half."""
    pytest.importorskip("moordyn")
    assert main(["compare", str(CASES / "paper_catenary/catenary.dat"), "--harmonic", "point2_x:0.5:7.5",
                 "--dt", "0.15", "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert res["steady_from"] == pytest.approx(30.0)
    assert abs(res["lines"][0]["static_fairlead_rel_diff"]) < 1e-3
