"""The compiled kernels (C, ``pymoorfem/kernels``) as their Python users rely on them: they read the numpy
arrays of a CableStack in place (an edit of a mesh or a section is seen by the next call), they refuse
arrays of the wrong size instead of reading past them, and a build older than its C sources is noticed."""
from pathlib import Path

import numpy as np
import pytest

from pymoorfem.fem.basis import LineBasis
from pymoorfem.fem.mesh import Mesh1D
from pymoorfem.kernels import ffi, lib
from pymoorfem.kernels.sources import HEADERS, HERE, SOURCES, source_digest
from pymoorfem.physics.cable import Cable
from pymoorfem.physics.environment import Environment
from pymoorfem.physics.materials import SaintVenantKirchhoff
from pymoorfem.physics.reference_curves import straight
from pymoorfem.physics.section import LineSection
from pymoorfem.solvers.generalised_alpha import GeneralisedAlpha, State
from pymoorfem.system.problem import HeldValues, Problem

EA = 1.0e6     # [N]
L = 10.0       # reference length [m]


def straight_cable(order=2, n_elements=4):
    """A weightless cable along x in still deep water (no seabed), so that only the axial force acts."""
    mesh = Mesh1D.uniform(L, n_elements, order)
    basis = LineBasis.build(mesh, straight(np.zeros(3), np.array([L, 0.0, 0.0]), L))
    section = LineSection(0.1, 5.0, SaintVenantKirchhoff(EA))
    return Cable(basis, section, Environment(depth=np.inf), body_force=np.zeros(3))


def svk_force(stretch):
    """N = EA e Λ, e = (Λ² − 1)/2 (the paper's Saint Venant–Kirchhoff law) [N]."""
    return EA * 0.5 * (stretch ** 2 - 1.0) * stretch


def end_force(cable, stretch):
    """The residual at node 0 of the cable stretched uniformly by ``stretch``: −N t (t = x̂) [N]."""
    x = cable.basis.X_nodes * np.array([stretch, 1.0, 1.0])
    zero = np.zeros_like(x)
    return cable.stack.end_residual(x, zero, zero)[:3]


def test_a_uniform_stretch_gives_the_law_at_the_ends():
    cable = straight_cable()
    np.testing.assert_allclose(end_force(cable, 1.02), [-svk_force(1.02), 0.0, 0.0], rtol=1e-12, atol=1e-9)


def test_in_place_edits_of_the_stack_reach_the_kernels():
    """The kernels point into the stack's arrays: EA doubled in the section record doubles the force; the
    reference length scaled by f in the mesh (dr × f, d/dr ÷ f) divides the stretch by f."""
    cable = straight_cable()
    stack = cable.stack
    stack.sections.properties["ea"] *= 2.0
    np.testing.assert_allclose(end_force(cable, 1.02), [-2.0 * svk_force(1.02), 0.0, 0.0], rtol=1e-12)
    stack.sections.properties["ea"] /= 2.0
    f = 1.01
    stack.mesh.weight_r[...] *= f
    stack.mesh.dphi_dr[...] /= f
    np.testing.assert_allclose(end_force(cable, 1.02), [-svk_force(1.02 / f), 0.0, 0.0], rtol=1e-12)


def test_arrays_of_the_wrong_size_are_refused():
    cable = straight_cable()
    x = cable.basis.X_nodes
    with pytest.raises(ValueError):
        cable.assemble(x[:-1], x[:-1], x[:-1])
    with pytest.raises(ValueError):
        cable.assemble(x, x, x, R=np.empty(3))
    problem = Problem(cable.stack, np.arange(3))
    n = problem.n
    state = State(0.0, x.ravel().copy(), np.zeros(n), np.zeros(n))
    with pytest.raises(ValueError):   # three held indices, two values
        problem.step(GeneralisedAlpha(), state, 0.1, HeldValues(np.arange(3), np.zeros(2), np.zeros(3), np.zeros(3)))
    with pytest.raises(ValueError):   # an index outside the unknowns
        problem.step(GeneralisedAlpha(), state, 0.1, HeldValues(np.array([n]), np.zeros(1), np.zeros(1), np.zeros(1)))


def test_a_singular_tangent_raises():
    """An unstressed straight cable with no end held has no transverse stiffness: K is singular."""
    cable = straight_cable()
    problem = Problem(cable.stack, np.zeros(0, dtype=np.int64))
    problem.static_residual(cable.basis.X_nodes.ravel())
    with pytest.raises(np.linalg.LinAlgError):
        problem.solve(np.ones(problem.n))


def test_the_built_module_carries_the_digest_of_its_sources(tmp_path):
    """An editable install whose C changed since its build is refused at import: the module's digest is
    that of the sources beside it, and any change to them changes it."""
    built = ffi.string(lib.kernels_source_digest()).decode()
    assert source_digest(HERE) == built
    for name in HEADERS + SOURCES:
        (tmp_path / name).write_bytes((Path(HERE) / name).read_bytes())
    assert source_digest(str(tmp_path)) == built
    with open(tmp_path / SOURCES[0], "a") as f:
        f.write("\n/* changed */\n")
    assert source_digest(str(tmp_path)) != built
