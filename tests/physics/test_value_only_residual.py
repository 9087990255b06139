"""The residual alone (zero coefficients: the compiled value-only element, specialised on the element order) is
bit for bit the residual that the assembly of a tangent returns beside it, for every element order, with seabed
contact, friction, current and drag in play."""
import numpy as np
import pytest

from test_tangents import MATERIALS, make_cable, random_state


@pytest.mark.parametrize("order", [1, 2, 3, 4])
@pytest.mark.parametrize("material", ["moordyn", "tabulated"])
@pytest.mark.parametrize("friction", [0.0, 0.6])
def test_value_only_residual_is_the_tangents_residual(order, material, friction):
    cable = make_cable(MATERIALS[material], order, friction=friction)
    x, v, a = random_state(cable, seed=order)
    x[::2, 2] -= 0.4
    assert np.any(x[:, 2] < -20.3)   # nodes in the seabed (at -20.3): its contact (and friction) terms act
    alone, none = cable.assemble(x, v, a, want_matrix=False)
    assert none is None
    for coefficients in [(1.0, 0.0, 0.0), (0.7, 31.0, 2.9e3)]:
        with_tangent, ab = cable.assemble(x, v, a, *coefficients)
        assert np.any(ab != 0.0)
        np.testing.assert_array_equal(alone, with_tangent)
    assert np.max(np.abs(alone)) > 1.0   # a residual of real loads, not zeros
