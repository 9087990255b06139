"""The load-case table: every bad cell is an error naming the table, the line and the column."""
import shutil
from pathlib import Path

import pytest

from pymoorfem.errors import InputError
from pymoorfem.io.options import Material
from pymoorfem.studies.campaign import plan_runs
from pymoorfem.studies.case_table import read_case_table

OC4 = (Path(__file__).resolve().parents[2] / "r-test-cases/OC4Semi_WSt_WavesWN/"
       "NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat")
HEADER = "name,input,harmonic,tmax,dt,remove_line,kBot,pmf_material"
GOOD = "a,oc4.dat,point4_x:2:10 point5_x:1:12,30,0.1,,,"


@pytest.fixture()
def folder(tmp_path):
    shutil.copy(OC4, tmp_path / "oc4.dat")
    (tmp_path / "m.dat").write_text("0 0 0 0 0 0 0\n100 1 0 0 0 0 0\n")
    return tmp_path


def _table(folder, *rows, header=HEADER):
    path = folder / "cases.csv"
    path.write_text("\n".join([header, *rows]) + "\n")
    return path


def test_a_good_table_is_read_with_its_options_and_defaults(folder):
    path = _table(folder, "# a comment row", GOOD, "", ",oc4.dat,point6_y:1:8,60,0.05,1,1e6,svk")
    a, b = read_case_table(path)
    assert (a.name, a.line, a.tmax, a.dt, a.ramp, a.remove_line, a.options) == ("a", 3, 30.0, 0.1, 5.0, (), ())
    assert [h.dof for h in a.harmonic] == ["point4_x", "point5_x"] and a.input == (folder / "oc4.dat").resolve()
    assert b.name == "row5" and b.remove_line == (1,)
    assert [(col, spec.name, value) for col, spec, value, _ in b.options] == [("kBot", "kBot", 1e6),
                                                                             ("pmf_material", "pmf_material",
                                                                              Material.SVK)]


@pytest.mark.parametrize("header,row,line,column,message", [
    (HEADER + ",colour", GOOD + ",red", 1, "colour", "unknown column 'colour'"),
    (HEADER + ",dtM", GOOD + ",0.001", 1, "dtM", "not honoured"),
    (HEADER + ",kb", GOOD + ",1e6", 1, "kb", "repeats column 'kBot'"),
    ("name,harmonic,tmax,dt", "a,point4_x:1:10,30,0.1", 1, "input", "needs an 'input' column"),
    (HEADER, "a,missing.dat,point4_x:2:10,30,0.1,,,", 2, "input", "file not found"),
    (HEADER, "a,oc4.dat,,30,0.1,,,", 2, "motion", "needs a motion file"),
    (HEADER, "a,oc4.dat,point4_x:2,30,0.1,,,", 2, "harmonic", "DOF:AMP:PERIOD"),
    (HEADER, "a,oc4.dat,point4_x:2:10,thirty,0.1,,,", 2, "tmax", "not a number"),
    (HEADER, "a,oc4.dat,point4_x:2:10,30,,,,", 2, "dt", "required"),
    (HEADER, "a,oc4.dat,point4_x:2:10,30,-0.1,,,", 2, "dt", "> 0"),
    (HEADER, "a,oc4.dat,point4_x:2:10,30,0.1,one,,", 2, "remove_line", "not a line ID"),
    (HEADER, "a,oc4.dat,point4_x:2:10,30,0.1,,-5,", 2, "kBot", ">= 0"),
    (HEADER, "a,oc4.dat,point4_x:2:10,30,0.1,,,steel", 2, "pmf_material", "moordyn or svk"),
    (HEADER, GOOD + ",extra", 2, None, "9 cells"),
    (HEADER + ",motion", GOOD + ",nowhere.dat", 2, "motion", "file not found"),
    (HEADER + ",transient", GOOD + ",30", 2, "transient", "leaves nothing"),
])
def test_bad_cells_name_table_line_and_column(folder, header, row, line, column, message):
    path = _table(folder, row, header=header)
    with pytest.raises(InputError, match=message) as err:
        read_case_table(path)
    assert (err.value.path, err.value.line, err.value.field) == (str(path.resolve()), line, column)


def test_repeated_names_and_empty_tables(folder):
    with pytest.raises(InputError, match="already the name of line 2") as err:
        read_case_table(_table(folder, GOOD, GOOD))
    assert err.value.line == 3 and err.value.field == "name"
    with pytest.raises(InputError, match="no run"):
        read_case_table(_table(folder))


@pytest.mark.parametrize("row,column,message", [
    ("a,oc4.dat,point4_x:2:10,30,0.1,4,,", "remove_line", "line 4 does not exist"),
    ("a,oc4.dat,point4_x:2:10,30,0.1,1 2 3,,", "remove_line", "leaves no line"),
    ("a,oc4.dat,point9_x:2:10,30,0.1,,,", "harmonic", "no coupled DOF 'point9_x'"),
    ("a,oc4.dat,body1_x:2:10,30,0.1,,,", "harmonic", "point4_x"),
])
def test_rows_are_checked_against_their_input_file_before_running(folder, row, column, message):
    path = _table(folder, row)
    with pytest.raises(InputError, match=message) as err:
        plan_runs(path)
    assert (err.value.path, err.value.line, err.value.field) == (str(path.resolve()), 2, column)


def test_an_option_the_model_does_not_support_is_the_error_of_its_column(folder):
    path = folder / "cases.csv"
    # WaveKin 6 (a velocity/acceleration/elevation grid): MoorDyn-C defines no file for it
    path.write_text("name,input,harmonic,tmax,dt,wavekin\na,oc4.dat,point4_x:2:10,30,0.1,6\n")
    with pytest.raises(InputError, match="unsupported feature: wave kinematics") as err:
        plan_runs(path)
    assert (err.value.line, err.value.field) == (2, "wavekin") and "oc4.dat" not in str(err.value)


def test_an_unreadable_input_file_is_an_error_of_its_row(folder):
    (folder / "bad.dat").write_text(OC4.read_text().replace("835.35", "835,35x"))
    path = _table(folder, "a,bad.dat,point4_x:2:10,30,0.1,,,")
    with pytest.raises(InputError, match=r"bad\.dat:\d+.*UnstrLen") as err:
        plan_runs(path)
    assert (err.value.line, err.value.field) == (2, "input")


def test_the_cache_key_follows_the_contents_not_the_names(folder):
    from pymoorfem.studies.campaign import case_key
    path = _table(folder, GOOD, "b,oc4.dat,point4_x:2:10 point5_x:1:12,30.0,0.1,,,", "c,oc4.dat,point4_x:2:10,30,0.1,,,",
                  "d,oc4.dat,point4_x:2:10,30,0.1,,1e6,SVK", "e,oc4.dat,point4_x:2:10,30,0.1,,1000000.0,svk")
    a, b, c, d, e = plan_runs(path)
    assert case_key(a.params) == case_key(b.params) != case_key(c.params)
    assert case_key(d.params) == case_key(e.params) != case_key(c.params)
    shutil.copy(folder / "oc4.dat", folder / "copy.dat")
    moved = _table(folder, GOOD.replace("oc4.dat", "copy.dat"))
    assert case_key(plan_runs(moved)[0].params) == case_key(a.params)
    (folder / "copy.dat").write_text((folder / "oc4.dat").read_text().replace("3.0e6    kbot", "2.0e6    kbot"))
    assert case_key(plan_runs(moved)[0].params) != case_key(a.params)
