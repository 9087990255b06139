"""``pymoorfem run DRIVER`` (pymoorfem.studies.driver_run): OpenFAST's MoorDyn-F driver inputs with their
environment, platform motion and output files; the real MoorDyn's output of the same driver file; and
MoorPy reading our output files (both MoorDyn-F's and MoorDyn-C's names)."""
from __future__ import annotations

import io
import contextlib
import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from pymoorfem.cli import main
from pymoorfem.errors import InputError
from pymoorfem.physics.rigid import rotation
from pymoorfem.studies.driver_run import is_driver_file, prepare_driver_run, run_driver_file
from pymoorfem.system.system import System

CASES = Path(__file__).resolve().parents[2] / "r-test-cases"


def copy_case(name, tmp_path) -> Path:
    dest = tmp_path / name
    shutil.copytree(CASES / name, dest)
    return dest


def read_out(path):
    """A MoorDyn output file: (names, numbers)."""
    lines = Path(path).read_text().splitlines()
    start = next(i for i, l in enumerate(lines) if l.split()[:1] == ["Time"])
    rows = [[float(v) for v in l.split()] for l in lines[start + 2:] if l.strip()]
    return lines[start].split(), np.array(rows)


def quiet_moorpy():
    mp = pytest.importorskip("moorpy")
    return mp, contextlib.redirect_stdout(io.StringIO())


def test_driver_files_are_recognised(tmp_path):
    assert is_driver_file(CASES / "md_5MW_OC4Semi" / "md_driver.inp")
    assert is_driver_file(CASES / "mdc_example_driver" / "MoorDynF_example" / "md_driver.dvr")
    assert not is_driver_file(CASES / "md_5MW_OC4Semi" / "moordyn.dat")


def test_missing_files_are_named(tmp_path):
    with pytest.raises(InputError) as err:          # the corpus's OC4 driver has no ptfm_motion.dat
        prepare_driver_run(copy_case("md_5MW_OC4Semi", tmp_path) / "md_driver.inp")
    assert err.value.field == "InputsFile" and "ptfm_motion.dat" in str(err.value)
    with pytest.raises(InputError) as err:          # md_case2's driver names case2.dat
        prepare_driver_run(copy_case("md_case2", tmp_path) / "md_driver.inp")
    assert err.value.field == "MDInputFile" and "case2.dat" in str(err.value)


def test_environment_from_the_driver_unless_the_file_sets_it(tmp_path):
    folder = copy_case("md_case2", tmp_path)
    driver = folder / "md_driver.inp"
    driver.write_text(driver.read_text().replace('"case2.dat"', '"moordyn.dat"')
                      .replace("9.80665            Gravity", "9.5            Gravity")
                      .replace("200.0              WtrDpth", "321.0              WtrDpth"))
    env = System.from_model(prepare_driver_run(driver).model).environment
    assert env.gravity == 9.5                 # moordyn.dat gives no g: the driver's
    assert env.depth == 200.0                 # moordyn.dat gives WtrDpth 200: its own
    assert env.water_density == 1025.0


def test_oc4_driver_initial_pose_and_motion_file_moorpy_reads_the_outputs(tmp_path):
    folder = copy_case("md_5MW_OC4Semi", tmp_path)
    period, amplitude = 4.0, 0.5
    t = np.arange(0.0, 2.01, 0.05)
    np.savetxt(folder / "ptfm_motion.dat",
               np.column_stack([t, amplitude * np.sin(2 * np.pi * t / period), 0 * t, 0 * t, 0 * t, 0 * t, 0 * t]),
               header="Time Surge Sway Heave Roll Pitch Yaw", comments="# ")
    summary = run_driver_file(folder / "md_driver.inp", t_max=1.0)
    assert summary["steps"] == 80 and Path(summary["outputs"]).name == "driver.MD.out"
    names, data = read_out(folder / "driver.MD.out")
    row = data[-1]
    # the driver's initial pose (surge 5 m, pitch 1.9 deg) plus the file's surge, rigid about the origin
    s = amplitude * math.sin(2 * math.pi * row[0] / period)
    expected = np.array([5.0 + s, 0, 0]) + rotation([0, math.radians(1.9), 0]) @ np.array([20.434, 35.393, -14.0])
    got = [row[names.index(f"P4P{c}")] for c in "xyz"]
    assert got == pytest.approx(expected, abs=0.5 * amplitude * 2 * math.pi / period * 0.0125 + 1e-9)
    mp, quiet = quiet_moorpy()
    with quiet:
        ms = mp.System()
        ms.loadData(str(folder) + "/", "driver", sep=".MD.")
    assert ms.data.shape == data.shape
    assert ms.data[:, ms.ch["P4Px"]] == pytest.approx(data[:, names.index("P4Px")])
    assert ms.data[:, ms.ch["FairTen1"]] == pytest.approx(data[:, names.index("FairTen1")])


def test_moorpy_reads_line_files_with_moordyn_c_names(tmp_path, capsys):
    folder = copy_case("md_case2", tmp_path)
    assert main(["run", str(folder / "moordyn.dat"), "--tmax", "0.5", "--dt", "0.01", "--json"]) == 0
    capsys.readouterr()
    mp, quiet = quiet_moorpy()
    with quiet:
        ms = mp.System(file=str(folder / "moordyn.dat"), depth=200)
        for line in ms.lineList:
            line.loadData(str(folder) + "/", "moordyn", sep="_")
    names, data = read_out(folder / "moordyn_Line1.out")
    line = ms.lineList[0]
    assert line.Tdata == pytest.approx(data[:, 0])
    assert line.xp.shape == (data.shape[0], 25)
    assert line.xp[:, 0] == pytest.approx(-800.0) and line.zp[:, 0] == pytest.approx(-200.0)   # the anchor
    assert line.xp[-1, 12] == pytest.approx(data[-1, names.index("Node12px")])


@pytest.mark.slow
def test_md_case5_driver_against_moordyns_own_output(tmp_path, capsys):
    """md_case5 (a chain dropped from a straight start onto the seabed, no IC): after the transient
    our fairlead tension is MoorDyn's (v2.2, the r-test's driver.MD.out) to 3 %; during the first
    seconds the lumped-mass and finite-element transients differ by up to ~20 %."""
    folder = copy_case("md_case5", tmp_path)
    _, reference = read_out(folder / "driver.MD.out")
    assert main(["run", str(folder / "md_driver.inp"), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["steps"] == 60000 and summary["line_outputs"][0].endswith("driver.MD.Line1.out")
    _, ours = read_out(folder / "driver.MD.out")
    late = reference[:, 0] >= 50.0
    ours_late = np.interp(reference[late, 0], ours[:, 0], ours[:, 1])
    assert np.mean(ours_late) == pytest.approx(np.mean(reference[late, 1]), rel=0.03)


def test_run_plot_draws_the_lines(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    folder = copy_case("md_5MW_OC4Semi", tmp_path)
    target = tmp_path / "shapes.png"
    assert main(["run", str(folder / "moordyn.dat"), "--harmonic", "point4_x:2:5", "--tmax", "1", "--dt", "0.05",
                 "--plot", str(target), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["plot"] == str(target)
    assert target.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and target.stat().st_size > 20_000
