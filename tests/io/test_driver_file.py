"""The MoorDyn-F standalone driver's input file: the corpus, fields, units, leniency and errors."""
from __future__ import annotations

import math

import pytest

from io_cases import CASES
from pymoorfem.errors import InputError, InputFileError
from pymoorfem.io.driver_file import read_driver_file

EXAMPLE = CASES / "mdc_example_driver" / "MoorDynF_example"

DRIVERS = sorted(CASES.glob("md_*/md_driver.inp")) + [EXAMPLE / "md_driver.dvr"]


@pytest.mark.parametrize("path", DRIVERS, ids=lambda p: p.parent.name)
def test_corpus_driver_files(path):
    d = read_driver_file(path)
    assert d.unread == ()
    assert d.md_input_file and d.md_input_file.startswith(str(CASES))
    assert d.t_max > 0 and d.dt_c > 0 and d.gravity == 9.80665
    assert d.water_density in (1000.0, 1025.0) and d.water_depth > 0
    assert d.num_turbines == 0 and len(d.initial_positions) == 1
    assert d.out_root_name in ("driver", "body")


def test_driver_oc4semi_fields_and_degrees():
    d = read_driver_file(CASES / "md_5MW_OC4Semi" / "md_driver.inp")
    assert (d.t_max, d.dt_c, d.inputs_mode) == (60.0, 0.0125, 1)
    assert d.inputs_file == str(CASES / "md_5MW_OC4Semi" / "ptfm_motion.dat")
    assert d.md_input_file == str(CASES / "md_5MW_OC4Semi" / "moordyn.dat")
    assert d.angle_unit == "deg"                       # the units row says (deg)
    assert d.initial_platform_position == pytest.approx((5.0, 0, 0, 0, math.radians(1.9), 0))
    assert d.water_depth == 200.0


def test_driver_example_dvr_relative_paths_and_rad_label():
    d = read_driver_file(EXAMPLE / "md_driver.dvr")
    assert d.md_input_file == str(CASES / "mdc_example_driver" / "body.txt")
    assert d.inputs_file == str(EXAMPLE / "PtfmMotions.dat") and d.inputs_mode == 0
    assert d.angle_unit == "rad" and (d.t_max, d.dt_c) == (0.5, 0.5)
    assert read_driver_file(EXAMPLE / "md_driver.dvr", angle_unit="deg").angle_unit == "deg"


def test_driver_lenient_with_echo_unknowns_and_gaps(write):
    text = """MoorDyn driver input file
comment
False   Echo   - echo
---------------------- ENVIRONMENTAL CONDITIONS -------------------------------
9.81    Gravity
abc     WtrDpth   - not a number
---------------------- MOORDYN ------------------------------------------------
"my dir/md.dat"   MDInputFile
30      TMax
1       InputsMode
"motion.dat"  InputsFile
2       NumTurbines
7       Mystery   - unknown
lonely
---------------------- Initial Positions --------------------------------------
ref_X ref_Y surge sway heave roll pitch yaw
(m) (m) (m) (m) (m) (deg) (deg) (deg)
0 0 1 2 3 10 20 30
END of driver input file
"""
    p = write(text, "drv.inp")
    d = read_driver_file(p)
    assert d.md_input_file == str(p.parent / "my dir" / "md.dat")
    assert d.inputs_file == str(p.parent / "motion.dat")
    assert (d.gravity, d.water_depth, d.t_max, d.dt_c, d.num_turbines) == (9.81, None, 30.0, None, 2)
    assert d.echo is False and d.extra == {"Mystery": "7"}
    assert d.initial_positions[0][5:] == pytest.approx(tuple(map(math.radians, (10, 20, 30))))
    unread = "\n".join(d.unread)
    assert "water_depth 'abc' is not a number" in unread
    assert "missing required field dtc" in unread
    assert "line 14: not a 'value name' line" in unread
    assert "1 initial position rows for max(1, NumTurbines) = 2" in unread


def test_driver_errors(write, tmp_path):
    with pytest.raises(InputFileError):
        read_driver_file(tmp_path / "missing.inp")
    with pytest.raises(InputError, match="no MoorDyn driver fields"):
        read_driver_file(write("title\nline\n1 2 3\n", "junk.inp"))
