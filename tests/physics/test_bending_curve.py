"""A nonlinear bending stiffness (MoorDyn's EI table: moment against curvature) as the material law of the bending
energy (pymoorfem/kernels/bending.h): residual and tangent against finite differences of the energy and of the
residual, a linear table as the constant EI it is, and the closed form of pure bending: a line whose two
ends are clamped at tangents θ apart, one end free to move, bends into an arc of uniform curvature θ/L and
carries the table's moment M(θ/L) everywhere."""
import numpy as np
import pytest

from pymoorfem.errors import ParameterError
from pymoorfem.fem.banded import band_to_dense
from pymoorfem.fem.basis import LineBasis
from pymoorfem.fem.mesh import Mesh1D
from pymoorfem.physics.bending import BendingCurve, clamp_moment
from pymoorfem.physics.cable import Cable
from pymoorfem.physics.ends import FixedEnd, ForceEnd
from pymoorfem.physics.environment import Environment
from pymoorfem.physics.materials import SaintVenantKirchhoff
from pymoorfem.physics.reference_curves import straight
from pymoorfem.physics.section import LineSection
from pymoorfem.solvers.newton import NewtonOptions
from pymoorfem.system.line import LineSolver

EX = np.array([1.0, 0.0, 0.0])
#: a softening table [1/m] → [N·m]: slopes 2, 1, 0.5, 0.2 N·m², then constant beyond k = 2 1/m
SOFTENING = BendingCurve([0.0, 0.2, 0.5, 1.0, 2.0], [0.0, 0.4, 0.7, 0.95, 1.15])


def line(p, n_el, law, length=3.0, ea=50.0, clamped=(False, False), **kw):
    """A straight line along x whose bending is ``law`` (a BendingCurve, or a constant EI [N·m²])."""
    basis = LineBasis.build(Mesh1D.uniform(length, n_el, p), straight(np.zeros(3), EX, length))
    bending = dict(bending_curve=law) if isinstance(law, BendingCurve) else dict(ei=float(law))
    section = LineSection(0.01, 1.0, SaintVenantKirchhoff(ea, 0.0), **bending)
    tangents = tuple(None if c is None or c is False else (EX if c is True else c) for c in clamped)
    return Cable(basis, section, Environment(), body_force=[0, 0, 0], end_tangents=tangents, **kw)


def bent(cable, seed, amplitude=0.15):
    rng = np.random.default_rng(seed)
    return cable.basis.X_nodes + amplitude * rng.standard_normal(cable.basis.X_nodes.shape)


def residual(cable, x):
    z = np.zeros_like(x)
    return cable.assemble(x, z, z, 0.0, 0.0, 0.0)[0].copy()


def test_the_table_is_read_as_moordyn_interpolates_it():
    assert SOFTENING.reference_stiffness == pytest.approx(2.0)
    assert SOFTENING.moment_at([0.1, 0.35, 1.5, 7.0]) == pytest.approx([0.2, 0.55, 1.05, 1.15])
    for k, m, what in (([0.0], [0.0], "two"), ([0.0, -1.0], [0.0, 1.0], "increasing"),
                       ([0.1, 1.0], [0.5, 1.0], "zero moment"), ([0.0, 1.0], [0.0, -1.0], "non-negative")):
        with pytest.raises(ParameterError, match=what):
            BendingCurve(k, m)


@pytest.mark.parametrize("p", [1, 2, 3])
@pytest.mark.parametrize("clamped", [(False, False), (True, True)])
def test_residual_is_the_gradient_of_the_energy_and_the_tangent_its_hessian(p, clamped):
    """Vertex curvatures of 0.25 … 8.7 1/m: several segments of the table and, with clamps, its plateau."""
    cable = line(p, 4, SOFTENING, ea=1e-9, clamped=clamped)
    x = bent(cable, 11 * p + clamped[0], amplitude=0.3)
    R = residual(cable, x)
    _, ab = cable.assemble(x, np.zeros_like(x), np.zeros_like(x), 1.0, 0.0, 0.0)
    K = band_to_dense(ab, cable.bandwidth, cable.bandwidth)
    h = 1e-6
    grad, fd = np.zeros(x.size), np.zeros_like(K)
    for i in range(x.size):
        d = np.zeros(x.size)
        d[i] = h
        d = d.reshape(x.shape)
        grad[i] = (cable.bending_energy(x + d) - cable.bending_energy(x - d)) / (2 * h)
        fd[:, i] = (residual(cable, x + d) - residual(cable, x - d)) / (2 * h)
    curvature = cable.vertex_bending(x).curvature
    assert curvature.max() > SOFTENING.curvature[2]
    assert np.abs(grad - R).max() <= 1e-7 * np.abs(R).max()
    assert np.abs(fd - K).max() <= 1e-6 * np.abs(K).max()
    assert np.abs(K - K.T).max() <= 1e-12 * np.abs(K).max()


@pytest.mark.parametrize("p", [1, 2, 3])
def test_clamp_of_a_table_law_matches_finite_differences(p):
    """g = ∂Π_b/∂t₀ and ∂g/∂t₀ of a cantilevered end (what the border couples into a rod's rotation)."""
    tilted = np.array([1.0, 0.3, -0.2]) / np.linalg.norm([1.0, 0.3, -0.2])
    cable = line(p, 4, SOFTENING, clamped=(tilted, None))
    x = bent(cable, 5 + p)
    record = cable.stack.sections.properties[0]
    t0 = np.array([record[f"tangent_a_{c}"] for c in "xyz"])
    g, Ktt, _, _ = cable.stack.kernel.bending_clamp(0, x, 0)
    fd_g, fd_tt, h = np.zeros(3), np.zeros((3, 3)), 1e-6
    for d in range(3):
        values = []
        for sign in (1.0, -1.0):
            for c, value in zip("xyz", t0 + sign * h * np.eye(3)[d]):
                record[f"tangent_a_{c}"] = value
            values.append((cable.bending_energy(x), cable.stack.kernel.bending_clamp(0, x, 0)[0]))
        fd_g[d] = (values[0][0] - values[1][0]) / (2 * h)
        fd_tt[:, d] = (values[0][1] - values[1][1]) / (2 * h)
    assert np.abs(fd_g - g).max() <= 1e-7 * np.abs(g).max()
    assert np.abs(fd_tt - Ktt).max() <= 1e-6 * np.abs(Ktt).max()


@pytest.mark.parametrize("p", [1, 2, 3])
def test_a_linear_table_is_its_constant_ei(p):
    """M = EI k up to far beyond the curvatures reached: the same residual, tangent and energy (to round-off)."""
    ei = 2.0
    table = line(p, 4, BendingCurve([0.0, 100.0], [0.0, 100.0 * ei]), clamped=(True, False))
    constant = line(p, 4, ei, clamped=(True, False))
    x = bent(table, p)
    z = np.zeros_like(x)
    R1, K1 = table.assemble(x, z, z, 1.0, 0.0, 0.0)
    R2, K2 = constant.assemble(x, z, z, 1.0, 0.0, 0.0)
    assert np.abs(R1 - R2).max() <= 1e-12 * np.abs(R2).max()
    assert np.abs(K1 - K2).max() <= 1e-12 * np.abs(K2).max()
    assert table.bending_energy(x) == pytest.approx(constant.bending_energy(x), rel=1e-12)


def rotated(theta):
    """EX turned by θ about +y (towards −z)."""
    return np.array([np.cos(theta), 0.0, -np.sin(theta)])


@pytest.mark.parametrize("p, n_el", [(1, 32), (2, 12), (3, 8)])
@pytest.mark.parametrize("theta", [0.45, 1.2, 2.4])   # k = θ/L = 0.15, 0.4, 0.8 1/m: three segments of the table
@pytest.mark.parametrize("law", [SOFTENING, 2.0], ids=["table", "constant"])
def test_pure_bending_is_an_arc_of_the_tables_curvature(p, n_el, theta, law):
    """End A held at the origin along x, end B free (no force) but clamped along x turned by θ: no force
    anywhere, a uniform moment, so the line is an arc of curvature k = θ/L and the moment is M(θ/L). The
    reaction at A carries it to 1e-3 (p = 1: 0.08 % at θ = 2.4, the hinges' cos(Δθ/2)) or 3e-5; the clamps'
    reported moments are the reaction, their curvatures the law's curvature of it (0.3 % off for p = 2, the
    end element's stretch); inside, the vertex values within 1 % (p = 2, θ = 2.4: 0.99 %)."""
    length = 3.0
    cable = line(p, n_el, law, length=length, ea=1e4, clamped=(EX, rotated(theta)))
    solver = LineSolver(cable, FixedEnd([0.0, 0.0, 0.0]), ForceEnd(np.zeros(3)))
    q = cable.basis.X_nodes.copy()
    for fraction in np.linspace(0.0, 1.0, 7)[1:]:   # turn the clamp at B in steps
        cable.stack.set_end_tangent(0, 1, rotated(fraction * theta))
        q = solver.solve_static(initial=q, options=NewtonOptions(rtol=1e-10, atol=1e-9)).q.reshape(-1, 3)
    k = theta / length
    moment = float(SOFTENING.moment_at(k)) if isinstance(law, BendingCurve) else law * k
    # the arc: every node at distance 1/k from its centre (0, 0, −1/k)
    radius = np.linalg.norm(q - [0.0, 0.0, -1.0 / k], axis=1)
    assert np.abs(radius * k - 1.0).max() < 2e-3
    reaction = clamp_moment(cable.stack, 0, q, 0)
    assert reaction == pytest.approx([0.0, moment, 0.0], rel=1e-3 if p == 1 else 3e-5, abs=1e-9)
    bending = cable.vertex_bending(q)
    assert bending.moment[0] == pytest.approx(reaction, rel=1e-12, abs=1e-12)
    assert bending.moment[-1] == pytest.approx(-clamp_moment(cable.stack, 0, q, 1), rel=1e-12, abs=1e-12)
    assert bending.curvature[[0, -1]] == pytest.approx(k, rel=5e-3)
    assert bending.curvature[1:-1] == pytest.approx(k, rel=1.2e-2)
    assert bending.moment[1:-1, 1] == pytest.approx(moment, rel=1e-2)


def test_moordyns_lumped_bending_forces_take_the_tables_moment():
    """GetLineNodeBendStiff (pymoorfem.physics.lumped): the force pair of an inside node is M(k)/λ, the table's
    moment at MoorDyn's node curvature k = 4 sin(θ/2)/(λ₀ + λ₁), where a constant EI gives EI k/λ."""
    from pymoorfem.physics.lumped import node_bending_forces
    pos = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0 + np.cos(0.5), 0.0, -np.sin(0.5)]])
    k = 4 * np.sin(0.25) / 2.0
    ei = SOFTENING.reference_stiffness
    constant = node_bending_forces(pos, ei)
    table = node_bending_forces(pos, ei, SOFTENING)
    assert np.abs(constant).max() > 0
    assert table == pytest.approx(constant * float(SOFTENING.moment_at(k)) / (ei * k), rel=1e-12)
