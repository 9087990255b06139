"""Numbers in input files: what MoorDyn reads correctly we read (the same value); where it misreads, we raise.

The real MoorDyn-C (the `moordyn` wheel) reads each token in the UnstrLen (atof) or NumSegs (atoi) field
of a small file; :func:`c_atof` / :func:`c_atoi` must predict its reading exactly, and our reader must
either give that same value or raise an InputError naming file, line and field.
"""
from __future__ import annotations

import math

import pytest

from io_cases import MINIMAL, line_number
from pymoorfem.errors import InputError
from pymoorfem.io.moordyn_input import read
from pymoorfem.io.numbers import NumberSyntaxError, c_atof, c_atoi, looks_numeric, read_float, read_int

LINE_ROW = "1  chain    1       2       420.0    20      pt"

# token in UnstrLen → the value we read (None: we raise)
FLOAT_TOKENS = {
    "420": 420.0, "+420": 420.0, "420.": 420.0, ".42e3": 420.0, "4.2E2": 420.0, "4200e-1": 420.0,
    "0x1A4": 420.0, "0x1.a4p8": 420.0,           # hexadecimal floats: strtod reads them exactly
    "420\u00a0": 420.0,                           # trailing NBSP: atof stops before it
    "\u0667\u0669\u0666.\u0667": None,            # ٧٩٦.٧: Arabic-Indic digits, MoorDyn reads 0
    "\uff11\u0660\u0660": None,                   # １٠٠: fullwidth and Arabic-Indic digits, 0
    "\u2003420": None,                            # leading EM SPACE, 0
    "1_000": None,                                # Python reads 1000, MoorDyn 1
    "4.2D2": None,                                # Fortran exponent: MoorDyn-C 4.2, MoorDyn-F 420
    "420m": None, "4x0": None, "1e": None,
    "infinity": None, "NaN": None, "1e400": None,  # not finite
}
# token in NumSegs → the value we read (None: we raise)
INT_TOKENS = {"20": 20, "+20": 20, "20.": 20, "20.0": 20, "20.5": None, "2e1": None, "20_0": None,
              "0x14": None, "\uff12\uff10": None}


def _file(write, length="420.0", n_seg="20"):
    text = MINIMAL.replace("FairTen1\nAnchTen1\n", "")
    return write(text.replace(LINE_ROW, f"1  chain    1       2       {length}    {n_seg}      pt"))


@pytest.mark.parametrize("token", FLOAT_TOKENS)
def test_float_field_read_as_moordyn_reads_it_or_refused(write, token):
    path = _file(write, length=token)
    expected = FLOAT_TOKENS[token]
    if expected is None:
        with pytest.raises(InputError) as info:
            read(path)
        err = info.value
        assert (err.path, err.line, err.field) == (str(path), line_number(path.read_text("utf-8"), "1  chain"),
                                                   "UnstrLen")
        assert f"MoorDyn would read it as {c_atof(token):g}" in err.message or "Fortran" in err.message \
            or "overflows" in err.message
    else:
        assert read(path).line(1).unstretched_length == expected
        assert c_atof(token) == expected


@pytest.mark.parametrize("token", INT_TOKENS)
def test_int_field_read_as_moordyn_reads_it_or_refused(write, token):
    path = _file(write, n_seg=token)
    expected = INT_TOKENS[token]
    if expected is None:
        with pytest.raises(InputError) as info:
            read(path)
        assert info.value.field == "NumSegs" and f"as {c_atoi(token)}" in info.value.message
    else:
        assert read(path).line(1).n_segments == expected == c_atoi(token)


def test_the_issue_examples_name_the_digit():
    with pytest.raises(NumberSyntaxError) as info:
        read_float("\u0667\u0669\u0666.\u0667")
    assert "U+0667 ARABIC-INDIC DIGIT SEVEN" in info.value.reason and "as 0" in info.value.reason
    with pytest.raises(NumberSyntaxError) as info:
        read_float("\uff11\u0660\u0660")
    assert "U+FF11 FULLWIDTH DIGIT ONE" in info.value.reason


def test_fortran_exponent_names_both_readings():
    with pytest.raises(NumberSyntaxError) as info:
        read_float("1.0D9")
    assert "MoorDyn-C reads it as 1" in info.value.reason and "MoorDyn-F as 1e+09" in info.value.reason


def test_int_grammar_and_float_grammar_directly():
    assert read_int("-3") == -3 and read_int("7.000") == 7
    assert read_float("-0x.8p1") == -1.0 and read_float("5.") == 5.0
    for bad in ("", "+", ".", "e5", "0x", "1e+", "--1", "1..2", "\u00a0" + "1"):
        with pytest.raises(NumberSyntaxError):
            read_float(bad)
    assert math.isinf(c_atof("inf")) and math.isnan(c_atof("nan(0x1)")) and c_atof("junk") == 0.0


def test_a_field_starting_like_a_number_is_a_number_not_a_curve_file(write):
    # MoorDyn's strtold reads "5mm_rope.txt" as 5: we refuse it rather than open the file
    assert looks_numeric("5mm_rope.txt") and looks_numeric("infinite.txt") and not looks_numeric("ea.txt")
    write("a\nb\nc\n0 0\n1 2\n", "5mm_rope.txt")
    with pytest.raises(InputError) as info:
        read(write(MINIMAL.replace("1.0e9", "5mm_rope.txt")))
    assert info.value.field == "EA" and "as 5" in info.value.message


def test_curve_file_named_with_foreign_digits_says_why(write):
    with pytest.raises(InputError) as info:
        read(write(MINIMAL.replace("1.0e9", "\u0661\u0660")))
    assert info.value.field == "EA" and "U+0661" in info.value.message


def test_curve_rows_use_the_same_grammar(write):
    write("h\nh\nh\n0 0\n0.01 1_000\n", "ea.txt")
    with pytest.raises(InputError) as info:
        read(write(MINIMAL.replace("1.0e9", "ea.txt")))
    assert info.value.path.endswith("ea.txt") and info.value.line == 5 and "'_'" in info.value.message


def test_unicode_line_and_field_separators_are_not_separators(write):
    # U+2028 does not break the line and U+00A0 does not split fields: MoorDyn reads "0.001\u00a0dtM" as
    # the value and the next word, "internal", as the (unknown) option name, and so do we
    text = MINIMAL.replace("0.001  dtM", "0.001\u00a0dtM").replace("One chain line", "One\u2028chain line")
    m = read(write(text))
    assert [u.name for u in m.options.unknown] == ["internal"] and not m.options.is_set("dtM")
    assert m.options.line_of("WtrDpth") == line_number(MINIMAL, "WtrDpth")


def test_attachment_words_fold_ascii_case_only(write):
    # Python upper-cases the ligature "ﬁ" to "FI"; MoorDyn's toupper does not, so "ﬁxed" is no keyword
    with pytest.raises(InputError) as info:
        read(write(MINIMAL.replace("1  Fixed ", "1  \ufb01xed ")))
    assert info.value.field == "Attachment"
    with pytest.raises(InputError):
        read(write(MINIMAL.replace("1  chain    1       2 ", "1  chain    P\u0661       2 ")))


# ------------------------------------------------------------------ the real MoorDyn reads these the same
def _moordyn_reading(moordyn, path):
    system = moordyn.Create(str(path))
    try:
        line = moordyn.GetLine(system, 1)
        return moordyn.GetLineUnstretchedLength(line), moordyn.GetLineN(line)
    finally:
        moordyn.Close(system)


@pytest.mark.parametrize("token", [t for t in FLOAT_TOKENS if math.isfinite(c_atof(t)) and c_atof(t) > 0])
def test_c_atof_predicts_moordyn(write, real_moordyn, token):
    length, _ = _moordyn_reading(real_moordyn, _file(write, length=token))
    assert length == c_atof(token)


@pytest.mark.parametrize("token", [t for t in INT_TOKENS if c_atoi(t) > 0])
def test_c_atoi_predicts_moordyn(write, real_moordyn, token):
    _, n_seg = _moordyn_reading(real_moordyn, _file(write, n_seg=token))
    assert n_seg == c_atoi(token)
