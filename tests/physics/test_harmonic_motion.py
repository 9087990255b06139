"""The one harmonic motion (physics.ends): x₀ + A·r(t)·sin ωt with a linear or cosine ramp r(t)."""
import math

import numpy as np
import pytest

from pymoorfem.errors import ParameterError
from pymoorfem.physics.ends import HarmonicMotion, Ramp, harmonic_kinematics

W = 2 * math.pi / 7.5
T_RAMP = 3 * 7.5


def _fd(f, t, h=1e-6):
    return (f(t + h) - f(t - h)) / (2 * h)


@pytest.mark.parametrize("ramp", [Ramp.LINEAR, Ramp.COSINE])
@pytest.mark.parametrize("t", [0.3, 4.0, 11.1, 22.0, 23.0, 40.0])
def test_velocity_and_acceleration_are_the_time_derivatives(ramp, t):
    """Away from the ramp's ends, ṡ = ds/dt and s̈ = dṡ/dt (central differences)."""
    def s(tt, k=0):
        return harmonic_kinematics(tt, W, T_RAMP, ramp)[k]
    pos, vel, acc = harmonic_kinematics(t, W, T_RAMP, ramp)
    assert vel == pytest.approx(_fd(s, t), rel=1e-6, abs=1e-9)
    assert acc == pytest.approx(_fd(lambda tt: s(tt, 1), t), rel=1e-6, abs=1e-9)


@pytest.mark.parametrize("ramp", [Ramp.LINEAR, Ramp.COSINE])
def test_ramp_shapes(ramp):
    """r(T/4) and ṙ(T/2) of each shape (r(T/2) = 1/2 for both); r = 1 from the end of the ramp on."""
    T = 20.0
    if ramp == Ramp.LINEAR:
        r_quarter, dr_half = 0.25, 1 / T
    else:
        r_quarter, dr_half = 0.5 * (1 - math.cos(math.pi / 4)), 0.5 * math.pi / T
    s, v, _ = harmonic_kinematics(T / 4, W, T, ramp)
    assert s == pytest.approx(r_quarter * math.sin(W * T / 4), rel=1e-14)
    _, v, _ = harmonic_kinematics(T / 2, W, T, ramp)
    assert v == pytest.approx(dr_half * math.sin(W * T / 2) + 0.5 * W * math.cos(W * T / 2), rel=1e-14)
    for tt in (T, T + 1.7, 100.0):
        assert harmonic_kinematics(tt, W, T, ramp) == pytest.approx(
            (math.sin(W * tt), W * math.cos(W * tt), -W * W * math.sin(W * tt)), abs=1e-12)


def test_the_motion_starts_at_zero_and_the_limits_at_its_jumps():
    """Nothing before t = 0; at the jumps of the derivatives the right-hand limit, or the left one."""
    for ramp in Ramp:
        assert harmonic_kinematics(-1.0, W, T_RAMP, ramp) == (0.0, 0.0, 0.0)
        assert harmonic_kinematics(0.0, W, T_RAMP, ramp, True) == (0.0, 0.0, 0.0)
    # no ramp: the velocity jumps from 0 to ω at t = 0
    assert harmonic_kinematics(0.0, W, 0.0, Ramp.LINEAR) == pytest.approx((0.0, W, 0.0))
    assert harmonic_kinematics(0.0, W, 0.0, Ramp.LINEAR, True) == (0.0, 0.0, 0.0)
    # linear ramp: the acceleration jumps from 0 to 2ω/T at t = 0, and ṙ from 1/T to 0 at T
    assert harmonic_kinematics(0.0, W, T_RAMP, Ramp.LINEAR)[2] == pytest.approx(2 * W / T_RAMP)
    right = harmonic_kinematics(T_RAMP, W, T_RAMP, Ramp.LINEAR)
    left = harmonic_kinematics(T_RAMP, W, T_RAMP, Ramp.LINEAR, True)
    assert right[0] == pytest.approx(left[0], abs=1e-15) and right[1] == pytest.approx(left[1], abs=1e-15)
    assert left[2] - right[2] == pytest.approx(2 * W * math.cos(W * T_RAMP) / T_RAMP)
    # cosine ramp: s and ṡ are continuous at both ends (it starts at rest)
    assert harmonic_kinematics(0.0, W, T_RAMP, Ramp.COSINE) == (0.0, 0.0, 0.0)


def test_vector_motion_scales_the_unit_motion():
    """Eq. 34b / §4.4: x₀ + A s(t) for a vector amplitude, frequency in Hz, ramp in cycles."""
    m = HarmonicMotion((796.7, 0.0, -14.0), (0.5, 0.1, 0.0), 1 / 7.5, 3)
    assert m.omega == pytest.approx(W) and m.ramp_time == pytest.approx(T_RAMP)
    s = np.array(harmonic_kinematics(5.0, W, T_RAMP, Ramp.LINEAR))
    pos, vel, acc = m(5.0)
    np.testing.assert_allclose(pos, [796.7 + 0.5 * s[0], 0.1 * s[0], -14.0], rtol=1e-15)
    np.testing.assert_allclose(vel, np.array([0.5, 0.1, 0.0]) * s[1], rtol=1e-15)
    np.testing.assert_allclose(acc, np.array([0.5, 0.1, 0.0]) * s[2], rtol=1e-15)
    d, v, a = HarmonicMotion(0.0, 2.0, 0.1, 1, Ramp.COSINE).at(3.0)
    assert np.ndim(d) == 0 and float(d) == pytest.approx(2.0 * harmonic_kinematics(3.0, 0.2 * math.pi, 10.0,
                                                                                    Ramp.COSINE)[0])


@pytest.mark.parametrize("kwargs", [dict(frequency=0.0), dict(frequency=-1.0), dict(ramp_cycles=-1.0),
                                    dict(ramp=1)])
def test_bad_parameters(kwargs):
    args = dict(origin=(0, 0, 0), amplitude=(1, 0, 0), frequency=0.5) | kwargs
    with pytest.raises(ParameterError):
        HarmonicMotion(**args)
