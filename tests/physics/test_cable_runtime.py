"""Run-time changes of a cable's reference length and EA, in place in the kernels' data: the changed
stack is the cable built afresh with the new length or EA (residual, tangent, fields, energies), in a
stack of several cables and for the cable's own stack, and a length set back restores the arrays."""
import dataclasses

import numpy as np
import pytest

from pymoorfem.errors import ParameterError
from pymoorfem.fem.banded import band_to_dense
from pymoorfem.fem.basis import LineBasis
from pymoorfem.fem.mesh import Mesh1D
from pymoorfem.physics.cable import Cable
from pymoorfem.physics.cable_stack import CableStack
from pymoorfem.physics.environment import Environment
from pymoorfem.physics.materials import MoorDynLinear, SaintVenantKirchhoff, Tabulated
from pymoorfem.physics.reference_curves import straight
from pymoorfem.physics.section import LineSection

ENV = Environment(depth=60.0, seabed_friction=0.4)   # friction: its damping per length scales with L/N


def cable(length, ea=2.0e6, material=None, n=6):
    mesh = Mesh1D.uniform(length, n, 2)
    basis = LineBasis.build(mesh, straight(np.array([0.0, 0.0, -50.0]), np.array([1.0, 0.0, -49.0]), length))
    section = LineSection(0.1, 30.0, material or MoorDynLinear(ea, ba=1e3), cd=1.1, ca=0.8)
    return Cable(basis, section, ENV, friction_length=length / n)


def state(n_nodes, seed=3):
    rng = np.random.default_rng(seed)
    x = np.column_stack([np.linspace(0.0, 45.0, n_nodes), np.zeros(n_nodes), np.linspace(-50.0, -30.0, n_nodes)])
    x += 0.2 * rng.normal(size=x.shape)
    return x, rng.normal(size=x.shape), rng.normal(size=x.shape)


def assembled(stack, x, v, a):
    R, ab = stack.assemble(x, v, a, 1.0, 0.3, 0.7)
    return R, band_to_dense(ab, stack.bandwidth, stack.bandwidth)


def test_new_reference_length_is_the_cable_built_for_it():
    changed, fresh = cable(40.0), cable(47.5)
    stack = CableStack([cable(30.0), changed])
    stack.set_reference_length(1, 47.5)
    ref = CableStack([cable(30.0), fresh])
    x, v, a = state(stack.n_nodes)
    for got, want in zip(assembled(stack, x, v, a), assembled(ref, x, v, a)):
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-9 * np.max(np.abs(want)))
    np.testing.assert_allclose(stack.end_residual(x, v, a)[-3:], ref.end_residual(x, v, a)[-3:], rtol=1e-12)
    # the cable's own view (fields, energies) follows
    xc = x[stack.node_offsets[1]:]
    assert changed.basis.reference_length == pytest.approx(47.5, rel=1e-14)
    assert changed.potential_energy(xc) == pytest.approx(fresh.potential_energy(xc), rel=1e-12)
    np.testing.assert_allclose(changed.fields(xc)["stretch"], fresh.fields(xc)["stretch"], rtol=1e-13)
    assert changed.properties["friction_damping"] == pytest.approx(fresh.properties["friction_damping"], rel=1e-14)


def test_length_set_back_restores_the_arrays_exactly():
    c = cable(40.0)
    stack = CableStack([c])
    before = [stack.mesh.dphi_dr.copy(), stack.mesh.weight_r.copy(), c.basis.X_nodes.copy()]
    for length in np.linspace(40.0, 20.0, 200):
        stack.set_reference_length(0, length)
    stack.set_reference_length(0, 40.0)
    for got, want in zip([stack.mesh.dphi_dr, stack.mesh.weight_r, c.basis.X_nodes], before):
        np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("material", [MoorDynLinear(2.0e6, ba=1e3), SaintVenantKirchhoff(2.0e6, ba=1e3)])
def test_new_axial_stiffness_is_the_cable_built_with_it(material):
    stack = CableStack([cable(30.0, material=material)])
    stack.set_axial_stiffness(0, 7.0e6)
    ref = CableStack([cable(30.0, material=dataclasses.replace(material, ea=7.0e6))])
    x, v, a = state(stack.n_nodes)
    for got, want in zip(assembled(stack, x, v, a), assembled(ref, x, v, a)):
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-9 * np.max(np.abs(want)))
    assert stack.cables[0].section.material.ea == 7.0e6


def test_tabulated_law_keeps_its_curve():
    law = Tabulated([0.01, 0.05], [1.0e4, 1.5e5])
    stack = CableStack([cable(30.0, material=law)])
    x, v, a = state(stack.n_nodes)
    R0, _ = stack.assemble(x, v, a, want_matrix=False)
    R0 = R0.copy()
    stack.set_axial_stiffness(0, 1.0e9)
    R1, _ = stack.assemble(x, v, a, want_matrix=False)
    np.testing.assert_array_equal(R1, R0)


@pytest.mark.parametrize("value", [0.0, -3.0, np.nan, np.inf])
def test_invalid_values_are_refused(value):
    stack = CableStack([cable(30.0)])
    with pytest.raises(ParameterError):
        stack.set_reference_length(0, value)
    with pytest.raises(ParameterError):
        stack.set_axial_stiffness(0, value)


def test_compression_resisting_copy_is_independent():
    c = cable(30.0)
    stack = CableStack([c])
    warm = stack.compression_resisting({0: 25.0})
    assert warm.cables[0].section.material.law == SaintVenantKirchhoff(1.0).law
    assert warm.cables[0].basis.reference_length == pytest.approx(25.0, rel=1e-14)
    assert c.basis.reference_length == pytest.approx(30.0, rel=1e-14)
