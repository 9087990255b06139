"""Prescribed-motion readers: driver motion files and harmonic specs."""
from __future__ import annotations

import math

import numpy as np
import pytest

from io_cases import CASES
from pymoorfem.errors import InputError, InputFileError
from pymoorfem.io.motion import (
    PLATFORM_DOFS,
    MotionSeries,
    parse_harmonic,
    read_motion_file,
)

EXAMPLE = CASES / "mdc_example_driver" / "MoorDynF_example"


# ------------------------------------------------------------------------------------- motion file

def test_corpus_platform_motion_file():
    m = read_motion_file(EXAMPLE / "PtfmMotions.dat")
    assert m.names == ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
    np.testing.assert_array_equal(m.time, [0.0, 0.5])
    np.testing.assert_array_equal(m.values, [[0.0] * 6, [0.25, 0, 0, 0, 0, 0]])
    pos, vel = m.at(0.2)
    np.testing.assert_allclose(pos, [0.1, 0, 0, 0, 0, 0])
    np.testing.assert_allclose(vel, [0.5, 0, 0, 0, 0, 0])
    # held outside the table, with zero velocity
    np.testing.assert_array_equal(m.at(-1.0)[1], np.zeros(6))
    pos, vel = m.at(3.0)
    np.testing.assert_allclose(pos, [0.25, 0, 0, 0, 0, 0])
    np.testing.assert_array_equal(vel, np.zeros(6))
    # at the last sample: the end value and the last slope
    np.testing.assert_allclose(m.at(0.5)[1], [0.5, 0, 0, 0, 0, 0])


def test_corpus_tab_crlf_file_without_header():
    m = read_motion_file(CASES / "mdc_quasi_static_chain" / "QuasiStatic" / "ZZP1_A1.txt",
                         angle_columns=())
    assert m.names == PLATFORM_DOFS and m.values.shape[1] == 6
    assert m.time[0] == -10.0 and np.all(np.diff(m.time) > 0)
    np.testing.assert_allclose(m.at(-9.9)[0][2], 0.126)


def test_corpus_csv_with_quoted_header():
    m = read_motion_file(CASES / "mdc_polyester" / "motion.csv")
    assert m.names == ("X",) and m.n_dofs == 1
    assert m.values[0, 0] == 1360.0


def test_angles_degrees_by_default_radians_on_request(write):
    text = "# t surge sway heave roll pitch yaw\n0 0 0 0 0 0 0\n1 1 2 3 90 45 180\n"
    p = write(text, "m.dat")
    deg = read_motion_file(p)
    np.testing.assert_allclose(deg.values[1], [1, 2, 3, math.pi / 2, math.pi / 4, math.pi])
    rad = read_motion_file(p, angle_unit="rad")
    np.testing.assert_allclose(rad.values[1], [1, 2, 3, 90, 45, 180])
    # velocity is the derivative of the interpolant (piecewise-constant slope)
    pos, vel = deg.at(0.5)
    np.testing.assert_allclose(pos, deg.values[1] / 2)
    np.testing.assert_allclose(vel, deg.values[1])
    with pytest.raises(ValueError, match="angle_unit"):
        read_motion_file(p, angle_unit="grad")
    with pytest.raises(ValueError, match="angle column"):
        read_motion_file(p, angle_columns=(6,))


def test_interpolation_consistent_with_velocity(write):
    t = np.linspace(0.0, 2.0, 21)
    rows = "\n".join(f"{ti} {np.sin(ti)} {ti**2}" for ti in t)
    m = read_motion_file(write(rows + "\n", "s.dat"))
    assert m.names == ("q0", "q1")
    # integrating the velocity reproduces the position (exact derivative of the interpolant)
    ts = np.linspace(0.0, 2.0, 4001)
    v = np.array([m.at(x)[1] for x in 0.5 * (ts[1:] + ts[:-1])])   # midpoints
    integral = np.sum(v * np.diff(ts)[:, None], axis=0)
    np.testing.assert_allclose(integral, m.at(2.0)[0] - m.at(0.0)[0], atol=1e-12)
    one = MotionSeries([0.0], [[1.0, 2.0]])
    assert one.at(5.0)[0].tolist() == [1.0, 2.0] and one.at(5.0)[1].tolist() == [0.0, 0.0]


@pytest.mark.parametrize("text, where, field, match", [
    ("# h\n0 0 0\n0.5 0 x\n", ":3", "column 3", "not a finite number: 'x'"),
    ("0 0 0\n0.5 0\n", ":2", None, "2 fields, but the first data row"),
    ("0 0 0\n0.5 0 0\n0.5 1 1\n", ":3", "time", "does not increase"),
    ("0 0 0\n0.5 0 0\n0.2 1 1\n", ":3", "time", "does not increase"),
    ("0 0\n1 nan\n", ":2", "column 2", "not a finite number"),
    ("0\n", ":1", None, "needs a time and at least one value"),
    ("# only a comment\n\n", "", None, "no data rows"),
])
def test_motion_file_errors(write, text, where, field, match):
    p = write(text, "bad.dat")
    with pytest.raises(InputError, match=match) as info:
        read_motion_file(p)
    err = info.value
    assert err.path == str(p)
    assert str(err).startswith(f"{p}{where}")
    assert err.field == field


def test_motion_file_missing(tmp_path):
    with pytest.raises(InputFileError, match="cannot read motion file"):
        read_motion_file(tmp_path / "nope.dat")


# ------------------------------------------------------------------------------------- harmonic

def test_parse_harmonic_translation_with_ramp():
    h = parse_harmonic("body1_x:2.0:10", ramp_cycles=1)
    assert (h.object_kind, h.object_id, h.component, h.index) == ("body", 1, 0, None)
    assert h.amplitude == 2.0 and h.period == 10.0 and h.ramp_cycles == 1.0 and not h.is_angle
    assert h.spec == "body1_x:2.0:10" and h.dof == "body1_x"


def test_parse_harmonic_angles_points_and_indices():
    h = parse_harmonic("body2_pitch:5:8")
    assert h.component == 4 and h.is_angle and h.amplitude == pytest.approx(math.radians(5))
    assert parse_harmonic("body1_rz:1:8").component == 5
    p = parse_harmonic("point4_z:0.5:6")
    assert (p.object_kind, p.object_id, p.component) == ("point", 4, 2)
    r = parse_harmonic("Rod3_Y:1:2")
    assert (r.object_kind, r.object_id, r.component) == ("rod", 3, 1)
    i = parse_harmonic("7:0.1:3")
    assert (i.index, i.object_kind, i.component, i.amplitude) == (7, None, None, 0.1)


@pytest.mark.parametrize("spec, field, match", [
    ("body1_x:2", "spec", "must be DOF:AMP:PERIOD"),
    ("body1_x:2:10:0", "spec", "must be DOF:AMP:PERIOD"),
    ("body1_x::10", "spec", "must be DOF:AMP:PERIOD"),
    ("hull_x:2:10", "DOF", "neither"),
    ("point1_roll:2:10", "DOF", "bad DOF 'point1_roll'"),
    ("body0_x:2:10", "DOF", "start at 1"),
    ("body1_w:2:10", "DOF", "bad DOF"),
    ("body1_x:two:10", "AMP", "AMP 'two' is not a number"),
    ("body1_x:2:0", "PERIOD", "must be a number > 0"),
    ("body1_x:2:-3", "PERIOD", "must be a number > 0"),
])
def test_parse_harmonic_errors(spec, field, match):
    with pytest.raises(InputError, match=match) as info:
        parse_harmonic(spec)
    assert info.value.field == field
    assert repr(spec) in str(info.value)


def test_parse_harmonic_bad_ramp():
    with pytest.raises(InputError, match="ramp cycles"):
        parse_harmonic("body1_x:1:1", ramp_cycles=-1)
