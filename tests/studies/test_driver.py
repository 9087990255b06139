"""The standalone driver's prescribed motion: ``run --harmonic DOF:AMP:PERIOD`` on a coupled DOF."""
import math
from pathlib import Path

import numpy as np
import pytest

from pymoorfem.io.moordyn_input import read
from pymoorfem.io.motion import parse_harmonic
from pymoorfem.studies.driver import PrescribedMotion

CATENARY = Path(__file__).resolve().parents[2] / "r-test-cases" / "paper_catenary" / "catenary.dat"


@pytest.fixture(scope="module")
def model():
    return read(CATENARY)


def test_harmonic_spec_with_cosine_ramp(model):
    """d(t) = A r(t) sin(2πt/T) on point2_x, r = (1 − cos(πt/T_r))/2; the host starts at rest."""
    motion = PrescribedMotion(model, [parse_harmonic("point2_x:2.0:10", ramp_cycles=1)])
    assert motion.names == ["point2_x", "point2_y", "point2_z"]
    x0 = motion.x0.copy()
    x, xd = motion(0.0)
    np.testing.assert_array_equal(x, x0)
    np.testing.assert_array_equal(xd, 0.0)
    # after the ramp: the plain sine, on x only
    x, xd = motion(12.5)
    w = 2 * math.pi / 10
    assert x[0] - x0[0] == pytest.approx(2.0 * math.sin(w * 12.5), rel=1e-14)
    assert xd[0] == pytest.approx(2.0 * w * math.cos(w * 12.5), rel=1e-14)
    np.testing.assert_array_equal(x[1:], x0[1:])
    # within the ramp (and across its end) the velocity is the derivative of the position
    for t in (0.7, 2.5, 9.99, 10.01):
        fd = (motion(t + 1e-6)[0][0] - motion(t - 1e-6)[0][0]) / 2e-6
        assert motion(t)[1][0] == pytest.approx(fd, rel=1e-6, abs=1e-9)
    assert motion(2.5)[0][0] - x0[0] == pytest.approx(2.0 * 0.5 * (1 - math.cos(math.pi / 4)), rel=1e-14)


def test_harmonic_spec_without_ramp_starts_from_rest(model):
    """No ramp: x(0) = x₀ and ẋ(0) = 0 (the left-hand limit: Init sees the line at rest), then the sine."""
    motion = PrescribedMotion(model, [parse_harmonic("point2_z:0.5:7.5")])
    x, xd = motion(0.0)
    np.testing.assert_array_equal(xd, 0.0)
    w = 2 * math.pi / 7.5
    x, xd = motion(0.3)
    assert x[2] - motion.x0[2] == pytest.approx(0.5 * math.sin(w * 0.3), rel=1e-14)
    assert xd[2] == pytest.approx(0.5 * w * math.cos(w * 0.3), rel=1e-14)


def test_unknown_dof_names_the_coupled_dofs(model):
    from pymoorfem.errors import InputError
    with pytest.raises(InputError, match="point2_x, point2_y, point2_z") as info:
        PrescribedMotion(model, [parse_harmonic("body1_x:1:10")])
    assert info.value.field == "--harmonic"
