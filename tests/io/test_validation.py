"""Physically invalid values MoorDyn accepts are refused at parse time, naming file, line and field.

One case per rule: each replaces one field of a valid file and expects the InputError at that row
and column, with the bound in the message.
"""
from __future__ import annotations

import pytest

from io_cases import MINIMAL, line_number
from pymoorfem.errors import InputError
from pymoorfem.io.moordyn_input import read

LT_ROW = "chain    0.1  150.0  1.0e9  -1.0     0       1.2 1.0 0.2  0.0"
PT1_ROW = "1  Fixed      400.0 0.0 -100.0 0    0      0   0"
LN_ROW = "1  chain    1       2       420.0    20      pt"

BODY = ("---------------------- BODIES ---\nID Att X0 Y0 Z0 r0 p0 y0 M CG I V CdA Ca\n(#) (-) (m)\n"
        "1 Coupled 0 0 0 0 0 0 {mass} 0 {inertia} {volume} {cda} {ca}\n---------------------- POINTS")
RODS = ("---------------------- ROD TYPES ---\nName Diam Mass Cd Ca CdEnd CaEnd\n(-) (m)\n{rod_type}\n"
        "---------------------- RODS ---\nID Type Att Xa Ya Za Xb Yb Zb N Out\n(#) (-)\n"
        "1 can Fixed 0 0 -10 0 0 -5 {n_seg} -\n---------------------- POINTS")
FAILURE = ("---------------------- FAILURE ---\nID Point Lines Time Ten\n(#) (-)\n1 2 1 {time} {ten}\n"
           "---------------------- OPTIONS")


def _row(old: str, new: str):
    return lambda text: text.replace(old, new)


def _body(mass="0", inertia="0", volume="0", cda="0", ca="0"):
    return _row("---------------------- POINTS", BODY.format(mass=mass, inertia=inertia, volume=volume, cda=cda, ca=ca))


def _rods(rod_type="can 1.0 100 0.6 1.0 1.2 1.0", n_seg="4"):
    return _row("---------------------- POINTS", RODS.format(rod_type=rod_type, n_seg=n_seg))


def _failure(time="10", ten="0"):
    return _row("---------------------- OPTIONS", FAILURE.format(time=time, ten=ten))


# name → (edit of MINIMAL, text of the offending row, field, words of the message)
CASES = {
    "zero diameter": (_row(LT_ROW, LT_ROW.replace("0.1  150.0", "0  150.0")), "chain    ", "Diam", "> 0"),
    "negative diameter": (_row(LT_ROW, LT_ROW.replace("0.1  150.0", "-0.1  150.0")), "chain    ", "Diam", "> 0"),
    "diameter with infinite area": (_row(LT_ROW, LT_ROW.replace("0.1  150.0", "1e300  150.0")), "chain    ", "Diam",
                                    "infinite cross-section"),
    "nan diameter": (_row(LT_ROW, LT_ROW.replace("0.1  150.0", "nan  150.0")), "chain    ", "Diam", "not finite"),
    "zero mass per length": (_row(LT_ROW, LT_ROW.replace("150.0", "0")), "chain    ", "MassDen", "> 0"),
    "negative mass per length": (_row(LT_ROW, LT_ROW.replace("150.0", "-150")), "chain    ", "MassDen", "> 0"),
    "zero EA": (_row(LT_ROW, LT_ROW.replace("1.0e9", "0")), "chain    ", "EA", "> 0"),
    "negative EA": (_row(LT_ROW, LT_ROW.replace("1.0e9", "-1e9")), "chain    ", "EA", "> 0"),
    "infinite EA": (_row(LT_ROW, LT_ROW.replace("1.0e9", "inf")), "chain    ", "EA", "not finite"),
    "zero static viscoelastic EA": (_row(LT_ROW, LT_ROW.replace("1.0e9", "0|1e9")), "chain    ", "EA", "> 0"),
    "negative dynamic viscoelastic EA": (_row(LT_ROW, LT_ROW.replace("1.0e9", "1e9|-1e9")), "chain    ", "EA",
                                         ">= 0"),
    "negative dynamic viscoelastic BA": (_row(LT_ROW, LT_ROW.replace("1.0e9  -1.0", "1e9|2e9  -1.0|-5")), "chain    ",
                                         "BA", ">= 0"),
    "nan BA": (_row(LT_ROW, LT_ROW.replace("-1.0", "NaN")), "chain    ", "BA", "not finite"),
    "negative EI": (_row(LT_ROW, LT_ROW.replace("-1.0     0 ", "-1.0     -5 ")), "chain    ", "EI", ">= 0"),
    "negative Cd": (_row(LT_ROW, LT_ROW.replace("1.2 1.0", "-1.2 1.0")), "chain    ", "Cd", ">= 0"),
    "negative Ca": (_row(LT_ROW, LT_ROW.replace("1.2 1.0", "1.2 -1.0")), "chain    ", "Ca", ">= 0"),
    "negative CdAx": (_row(LT_ROW, LT_ROW.replace("0.2  0.0", "-0.2  0.0")), "chain    ", "CdAx", ">= 0"),
    "negative CaAx": (_row(LT_ROW, LT_ROW.replace("0.2  0.0", "0.2  -0.1")), "chain    ", "CaAx", ">= 0"),
    "negative Cl": (_row(LT_ROW, LT_ROW + " -0.5"), "chain    ", "Cl", ">= 0"),
    "zero length": (_row(LN_ROW, LN_ROW.replace("420.0", "0")), "1  chain", "UnstrLen", "> 0"),
    "negative length": (_row(LN_ROW, LN_ROW.replace("420.0", "-420")), "1  chain", "UnstrLen", "> 0"),
    "infinite length": (_row(LN_ROW, LN_ROW.replace("420.0", "inf")), "1  chain", "UnstrLen", "not finite"),
    "zero segments": (_row(LN_ROW, LN_ROW.replace(" 20 ", " 0 ")), "1  chain", "NumSegs", ">= 1"),
    "negative segments": (_row(LN_ROW, LN_ROW.replace(" 20 ", " -3 ")), "1  chain", "NumSegs", ">= 1"),
    "both ends on one point": (_row(LN_ROW, LN_ROW.replace("1       2 ", "2       P2 ")), "1  chain", "AttachB",
                               "two different ends"),
    "nan point coordinate": (_row(PT1_ROW, PT1_ROW.replace("0.0 -100.0", "nan -100.0")), "1  Fixed", "Y",
                             "not finite"),
    "infinite point coordinate": (_row(PT1_ROW, PT1_ROW.replace("-100.0", "-inf")), "1  Fixed", "Z", "not finite"),
    "negative point mass": (_row(PT1_ROW, PT1_ROW.replace("-100.0 0 ", "-100.0 -5 ")), "1  Fixed", "Mass", ">= 0"),
    "negative point volume": (_row(PT1_ROW, PT1_ROW.replace("0    0      0", "0    -1      0")), "1  Fixed",
                              "Volume", ">= 0"),
    "negative point CdA": (_row(PT1_ROW, PT1_ROW.replace("0      0   0", "0      -1   0")), "1  Fixed", "CdA",
                           ">= 0"),
    "negative point Ca": (_row(PT1_ROW, PT1_ROW[:-1] + "-1"), "1  Fixed", "Ca", ">= 0"),
    "negative body mass": (_body(mass="-1"), "1 Coupled", "Mass", ">= 0"),
    "negative body inertia": (_body(inertia="1|-1|1"), "1 Coupled", "I", ">= 0"),
    "negative body volume": (_body(volume="-2"), "1 Coupled", "Volume", ">= 0"),
    "negative body CdA": (_body(cda="1|-1"), "1 Coupled", "CdA", ">= 0"),
    "negative body Ca": (_body(ca="-1"), "1 Coupled", "Ca", ">= 0"),
    "negative rod diameter": (_rods(rod_type="can -1 100 0.6 1.0 1.2 1.0"), "can -1", "Diam", ">= 0"),
    "negative rod mass": (_rods(rod_type="can 1 -100 0.6 1.0 1.2 1.0"), "can 1 -100", "MassDen", ">= 0"),
    "negative rod segments": (_rods(n_seg="-1"), "1 can Fixed", "NumSegs", ">= 0"),
    "negative failure time": (_failure(time="-1"), "1 2 1", "FailTime", ">= 0"),
    "negative failure tension": (_failure(ten="-5"), "1 2 1", "FailTen", ">= 0"),
    "infinite option": (_row("100.0  WtrDpth", "inf  WtrDpth"), "inf  WtrDpth", "WtrDpth", "not finite"),
    "nan option": (_row("100.0  WtrDpth", "100.0  WtrDpth\nnan kBot"), "nan kBot", "kBot", "not finite"),
    "negative gravity": (_row("100.0  WtrDpth", "100.0  WtrDpth\n-9.81 g"), "-9.81 g", "g", "in [0, 100"),
}


@pytest.mark.parametrize("case", CASES)
def test_invalid_value_is_refused_with_file_line_and_field(write, case):
    edit, needle, field, words = CASES[case]
    text = edit(MINIMAL)
    assert text != MINIMAL
    path = write(text)
    with pytest.raises(InputError) as info:
        read(path)
    err = info.value
    assert (err.path, err.line, err.field) == (str(path), line_number(text, needle), field), err
    assert words in err.message, err.message


def test_zero_point_and_body_masses_are_valid(write):
    m = read(write(_body()(MINIMAL)))
    assert m.point(1).mass == 0.0 and m.body(1).mass == 0.0 and m.body(1).inertia == (0.0, 0.0, 0.0)


def test_a_line_between_two_points_at_one_place_parses(write):
    """Two different points may coincide (the builder judges the geometry); only one point for both ends is refused."""
    text = MINIMAL.replace("2  Coupled    0.0   0.0 -10.0", "2  Coupled    400.0 0.0 -100.0")
    assert read(write(text)).line(1).end_b.id == 2


def test_same_rod_end_twice_is_refused_but_both_ends_of_a_rod_are_fine(write):
    with_rod = _rods()(MINIMAL)
    same = with_rod.replace(LN_ROW, LN_ROW.replace("1       2 ", "R1B     R1B "))
    with pytest.raises(InputError) as info:
        read(write(same))
    assert info.value.field == "AttachB" and "R1B" in info.value.message
    both = with_rod.replace(LN_ROW, LN_ROW.replace("1       2 ", "R1A     R1B "))
    line = read(write(both)).line(1)
    assert (str(line.end_a), str(line.end_b)) == ("R1A", "R1B")
