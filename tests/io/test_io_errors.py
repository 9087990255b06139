"""Bad input raises InputError naming the file, the line and the field."""
from __future__ import annotations

import pytest

from io_cases import MINIMAL, line_number
from pymoorfem.errors import InputError, InputFileError, MoorDynCode
from pymoorfem.io.moordyn_input import read


def _fails(write, text, name="in.dat", exc=InputError):
    path = write(text, name)
    with pytest.raises(exc) as info:
        read(path)
    return path, info.value


def test_missing_main_file(tmp_path):
    missing = tmp_path / "nope.dat"
    with pytest.raises(InputFileError) as info:
        read(missing)
    assert info.value.path == str(missing) and info.value.code is MoorDynCode.INVALID_INPUT_FILE


def test_directory_instead_of_file(tmp_path):
    with pytest.raises(InputFileError):
        read(tmp_path)


def test_no_lines_section_is_a_system_without_lines(write):
    """MoorDyn reads a file of bodies, rods and points only (its rotation and rod tests have no line)."""
    start = MINIMAL.index("---------------------- LINES")
    end = MINIMAL.index("---------------------- OPTIONS")
    model = read(write(MINIMAL[:start] + MINIMAL[end:].replace("FairTen1\nAnchTen1\n", "")))
    assert model.lines == () and len(model.points) == 2


def test_lines_without_line_types(write):
    start = MINIMAL.index("---------------------- LINE TYPES")
    end = MINIMAL.index("---------------------- POINTS")
    text = MINIMAL[:start] + MINIMAL[end:]
    path, err = _fails(write, text)
    assert err.field == "LINE TYPES" and err.line == line_number(text, "- LINES -")


def test_too_few_fields(write):
    text = MINIMAL.replace("1  chain    1       2       420.0    20      pt", "1  chain    1       2       420.0")
    path, err = _fails(write, text)
    assert (err.path, err.line, err.field) == (str(path), line_number(text, "1  chain    1"), "NumSegs")
    assert "7 fields are required, but only 5" in err.message


def test_twelve_field_line_type(write):
    text = MINIMAL.replace("0.2  0.0\n", "0.2  0.0  0.9 0.1\n", 1)
    _, err = _fails(write, text)
    assert err.line == line_number(text, "chain    0.1") and err.field == "dF"


def test_unknown_line_type_is_case_sensitive(write):
    text = MINIMAL.replace("1  chain    1       2 ", "1  Chain    1       2 ")
    _, err = _fails(write, text)
    assert err.line == line_number(text, "1  Chain") and err.field == "LineType" and "'Chain'" in err.message


def test_unknown_attachment_point(write):
    text = MINIMAL.replace("1  chain    1       2 ", "1  chain    1       7 ")
    _, err = _fails(write, text)
    assert err.field == "AttachB" and "point 7 does not exist" in err.message


def test_unknown_attachment_word(write):
    text = MINIMAL.replace("1  chain    1       2 ", "1  chain    1       X2 ")
    _, err = _fails(write, text)
    assert err.field == "AttachB" and err.line == line_number(text, "X2")


def test_unknown_point_attachment_keyword(write):
    text = MINIMAL.replace("2  Coupled ", "2  Floating ")
    _, err = _fails(write, text)
    assert (err.line, err.field) == (line_number(text, "Floating"), "Attachment")


def test_point_on_missing_body(write):
    text = MINIMAL.replace("2  Coupled ", "2  Body1 ")
    _, err = _fails(write, text)
    assert err.field == "Attachment" and "body 1 does not exist" in err.message


def test_line_to_missing_rod(write):
    text = MINIMAL.replace("1  chain    1       2 ", "1  chain    1       R1B ")
    _, err = _fails(write, text)
    assert err.field == "AttachB" and "rod 1 does not exist" in err.message


def test_non_sequential_ids(write):
    text = MINIMAL.replace("2  Coupled ", "3  Coupled ")
    _, err = _fails(write, text)
    assert (err.line, err.field) == (line_number(text, "3  Coupled"), "ID") and "sequential" in err.message


def test_non_numeric_value(write):
    text = MINIMAL.replace("420.0    20", "4x0.0    20")
    _, err = _fails(write, text)
    assert (err.line, err.field) == (line_number(text, "4x0.0"), "UnstrLen") and "'4x0.0'" in err.message


def test_non_integer_segments(write):
    text = MINIMAL.replace("420.0    20 ", "420.0    20.5 ")
    _, err = _fails(write, text)
    assert err.field == "NumSegs"


def test_non_numeric_point_coordinate(write):
    text = MINIMAL.replace("400.0 0.0 -100.0", "400.0 abc -100.0")
    _, err = _fails(write, text)
    assert (err.line, err.field) == (line_number(text, "abc"), "Y")


def test_missing_curve_file(write):
    text = MINIMAL.replace("1.0e9", "missing_ea.txt")
    path, err = _fails(write, text, exc=InputFileError)
    assert (err.path, err.line, err.field) == (str(path), line_number(text, "missing_ea"), "EA")


def test_bad_curve_row(write):
    write("h\nh\nh\n0 0\n1 x\n", "ea.txt")
    path, err = _fails(write, MINIMAL.replace("1.0e9", "ea.txt"))
    assert err.path.endswith("ea.txt") and err.line == 5


def test_unterminated_last_section(write):
    text = MINIMAL[:MINIMAL.index("---------------------- need this line")]
    path, err = _fails(write, text)
    assert (err.path, err.line, err.field) == (str(path), line_number(text, "- OUTPUTS -"), "OUTPUTS")
    assert "not closed" in err.message


def test_missing_header_rows(write):
    text = MINIMAL.replace("ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs\n(#) (name)  (#)     (#)"
                           "     (m)      (-)     (-)\n1  chain", "1  chain")
    _, err = _fails(write, text)
    assert err.field == "LINES" and "2 header rows" in err.message


def test_duplicate_section(write):
    text = MINIMAL.replace("---------------------- need this line", "---------------------- OPTIONS ---\n1 g\n"
                           "---------------------- need this line")
    _, err = _fails(write, text)
    assert err.field == "OPTIONS" and "twice" in err.message


def test_output_object_does_not_exist(write):
    text = MINIMAL.replace("AnchTen1\n", "AnchTen1\nFairTen2\n")
    _, err = _fails(write, text)
    assert (err.line, err.field) == (line_number(text, "FairTen2"), "FairTen2")


def test_output_node_out_of_range(write):
    text = MINIMAL.replace("AnchTen1\n", "AnchTen1\nL1N21PZ\n")
    _, err = _fails(write, text)
    assert err.field == "L1N21PZ" and "0..20" in err.message


def test_output_point_does_not_exist(write):
    text = MINIMAL.replace("AnchTen1\n", "AnchTen1\nPoint3FZ\n")
    _, err = _fails(write, text)
    assert err.field == "Point3FZ"


def test_unknown_body_attachment(write):
    text = MINIMAL.replace(
        "---------------------- POINTS",
        "---------------------- BODIES ---\nID Att X0 Y0 Z0 r0 p0 y0 M CG I V CdA Ca\n(#) (-) (m)\n"
        "1 Wobbly 0 0 0 0 0 0 0 0 0 0 0 0\n---------------------- POINTS", 1)
    _, err = _fails(write, text)
    assert (err.line, err.field) == (line_number(text, "Wobbly"), "Attachment")


def test_ba_more_parts_than_ea(write):
    _, err = _fails(write, MINIMAL.replace("1.0e9  -1.0", "1.0e9  1|2"))
    assert err.field == "BA"


def test_mixed_v1_v2_line_types(write):
    text = MINIMAL.replace("chain    0.1  150.0  1.0e9  -1.0     0       1.2 1.0 0.2  0.0\n",
                           "chain    0.1  150.0  1.0e9  -1.0     0       1.2 1.0 0.2  0.0\n"
                           "old 0.1 150.0 1.0e9 -1.0 1.0 0.0 1.6 0.05\n")
    _, err = _fails(write, text)
    assert err.line == line_number(text, "old 0.1")


@pytest.mark.parametrize("option, value", [
    ("pmf_order", "0"), ("pmf_order", "2.5"), ("pmf_order", "two"),
    ("pmf_elements_per_segment", "0"), ("pmf_rho_inf", "1.5"), ("pmf_rho_inf", "-0.1"),
    ("pmf_material", "neo-hooke"), ("pmf_newton_tol", "0"), ("pmf_newton_maxit", "0"),
    ("pmf_dt", "-1"), ("pmf_seabed_smoothing", "-1e-3"),
    ("dtM", "fast"), ("kBot", "-1"), ("WaveKin", "9"), ("ICgenDynamic", "2"),
])
def test_bad_option_value(write, option, value):
    text = MINIMAL.replace("100.0  WtrDpth", f"100.0  WtrDpth\n{value}  {option}  comment")
    path, err = _fails(write, text)
    assert (err.path, err.line) == (str(path), line_number(text, f"{value}  {option}"))
    assert err.field.lower() == option.lower()


def test_currents_without_profile_file(write):
    text = MINIMAL.replace("100.0  WtrDpth", "100.0  WtrDpth\n1 Currents")
    _, err = _fails(write, text, exc=InputFileError)
    assert err.field == "Currents" and err.line == line_number(text, "1 Currents")
