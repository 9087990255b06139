"""§4.2: the static parabolic rope, to the digits of the paper and of Fries & Schöllhammer (2020)."""
import numpy as np
import pytest

from pymoorfem.studies.cases import static_rope
from pymoorfem.solvers.newton import NewtonOptions


def significant_digits(value, reference):
    return -np.log10(abs(value / reference - 1.0) + 1e-300)


def solve(order, n):
    rope = static_rope(order, n)
    rope.solve_static("reference", options=NewtonOptions(rtol=1e-11))
    L0 = rope.cable.basis.reference_length
    return rope, L0, rope.deformed_length(), rope.strain_energy()


def test_reference_length_matches_corrected_eq54():
    _, L0, _, _ = solve(2, 500)
    assert significant_digits(L0, 1.1540019835742) >= 12


def test_quadratic_500_elements_paper_digits():
    rope, L0, L, W = solve(2, 500)
    assert significant_digits(L, 1.2755932022498) >= 11
    assert significant_digits(L / L0, 1.1053648264096) >= 11
    assert significant_digits(W, 0.7528302282958) >= 11


def test_cubic_elements_reach_the_converged_values():
    _, L0, L, W = solve(3, 500)
    assert significant_digits(L / L0, 1.1053648264108) >= 10
    assert significant_digits(W, 0.7528302283000) >= 10


def test_rope_equilibrium_balances_weight():
    """Support reactions carry the whole weight: 20 N/m over the reference length (vertical balance)."""
    rope, L0, _, _ = solve(2, 100)
    fa, fb = rope.end_forces()
    np.testing.assert_allclose(fa[2] + fb[2], -20.0 * L0, rtol=1e-10)
    np.testing.assert_allclose(fa[0] + fb[0], 0.0, atol=1e-9)
