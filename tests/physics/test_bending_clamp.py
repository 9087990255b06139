"""The clamp of a cantilevered end as a function of its tangent t₀ (``bending_clamp``, pymoorfem/kernels/bending.h):
what the border needs when t₀ turns with a rod's rotation unknowns, against central differences.

* g = ∂Π_b/∂t₀ is the difference of the bending energy Π_b in t₀;
* ∂g/∂t₀ is the difference of g in t₀;
* ∂g/∂x (= (∂R/∂t₀)ᵀ, the energy being symmetric in x and t₀) is the difference of g in the nodal
  positions and the difference of the line's residual R in t₀;
* −t₀ × g is the moment the line applies on what holds it (:func:`pymoorfem.physics.bending.clamp_moment`).
"""
import numpy as np
import pytest

from pymoorfem.fem.basis import LineBasis
from pymoorfem.fem.mesh import Mesh1D
from pymoorfem.physics.bending import clamp_moment
from pymoorfem.physics.cable import Cable
from pymoorfem.physics.environment import Environment
from pymoorfem.physics.materials import SaintVenantKirchhoff
from pymoorfem.physics.reference_curves import straight
from pymoorfem.physics.section import LineSection

EX = np.array([1.0, 0.0, 0.0])
H = 1e-6


def clamped_line(p, end):
    """A 3-m line of EI = 2 N·m² along x, cantilevered at ``end`` along a tilted tangent."""
    basis = LineBasis.build(Mesh1D.uniform(3.0, 4, p), straight(np.zeros(3), EX, 3.0))
    section = LineSection(0.01, 1.0, SaintVenantKirchhoff(50.0, 0.0), ei=2.0)
    tangent = np.array([1.0, 0.3, -0.2])
    tangents = (tangent, None) if end == 0 else (None, tangent)
    return Cable(basis, section, Environment(), body_force=[0, 0, 0], end_tangents=tangents)


def set_t0(cable, end, t0):
    """t₀ written as it is (not normalised: the energy is a function of any vector t₀)."""
    record = cable.stack.sections.properties[0]
    for c, value in zip("xyz", t0):
        record[f"tangent_{'ab'[end]}_{c}"] = value


def t0_of(cable, end):
    record = cable.stack.sections.properties[0]
    return np.array([record[f"tangent_{'ab'[end]}_{c}"] for c in "xyz"])


def residual(cable, x):
    z = np.zeros_like(x)
    return cable.assemble(x, z, z, 0.0, 0.0, 0.0)[0].copy()


@pytest.mark.parametrize("p", [1, 2, 3])
@pytest.mark.parametrize("end", [0, 1])
def test_clamp_derivatives_match_finite_differences(p, end):
    cable = clamped_line(p, end)
    kernel = cable.stack.kernel
    rng = np.random.default_rng(7 * p + end)
    x = cable.basis.X_nodes + 0.15 * rng.standard_normal(cable.basis.X_nodes.shape)
    t0 = t0_of(cable, end)
    g, Ktt, Kxt, first = kernel.bending_clamp(0, x, end)
    npe = p + 1
    assert first == (0 if end == 0 else x.shape[0] - npe)
    fd_g, fd_tt, fd_rt = np.zeros(3), np.zeros((3, 3)), np.zeros((x.size, 3))
    for d in range(3):
        e = np.zeros(3)
        e[d] = H
        set_t0(cable, end, t0 + e)
        plus = (cable.bending_energy(x), kernel.bending_clamp(0, x, end)[0], residual(cable, x))
        set_t0(cable, end, t0 - e)
        minus = (cable.bending_energy(x), kernel.bending_clamp(0, x, end)[0], residual(cable, x))
        fd_g[d] = (plus[0] - minus[0]) / (2 * H)
        fd_tt[:, d] = (plus[1] - minus[1]) / (2 * H)
        fd_rt[:, d] = (plus[2] - minus[2]) / (2 * H)
    set_t0(cable, end, t0)
    assert np.abs(fd_g - g).max() <= 1e-7 * np.abs(g).max()
    assert np.abs(fd_tt - Ktt).max() <= 1e-6 * np.abs(Ktt).max()
    # ∂R/∂t₀ (the line's rows) is non-zero on the end element's nodes only, where it is (∂g/∂x)ᵀ
    dense = np.zeros((x.size, 3))
    for i in range(npe):
        dense[3 * (first + i):3 * (first + i + 1)] = Kxt[i].T
    assert np.abs(fd_rt - dense).max() <= 1e-6 * np.abs(dense).max()
    fd_gx = np.zeros((3, x.size))
    for j in range(x.size):
        dx = np.zeros(x.size)
        dx[j] = H
        fd_gx[:, j] = (kernel.bending_clamp(0, x + dx.reshape(x.shape), end)[0]
                       - kernel.bending_clamp(0, x - dx.reshape(x.shape), end)[0]) / (2 * H)
    assert np.abs(fd_gx - dense.T).max() <= 1e-6 * np.abs(dense).max()
    # the moment on the holder: a rotation δθ of the clamp turns t₀ by δθ × t₀, δΠ = δθ·(t₀ × g)
    assert clamp_moment(cable.stack, 0, x, end) == pytest.approx(-np.cross(t0 / np.linalg.norm(t0), g), abs=1e-9)


def test_a_pinned_end_has_no_clamp():
    cable = clamped_line(2, 0)
    x = cable.basis.X_nodes.copy()
    assert cable.stack.kernel.bending_clamp(0, x, 1) is None


@pytest.mark.parametrize("p", [1, 2, 3])
@pytest.mark.parametrize("n_el", [4, 16])
def test_reported_clamp_moment_and_curvature_are_the_reaction(p, n_el):
    """A cantilever of EI = 1e3 N·m² under a tip load P = 1 N (P L²/EI = 1e-3): the moment reported at the clamp
    vertex (the K output and GetLineNodeCurv through its curvature) is the reaction P x_tip = P L (1 − 7e-8) to
    round-off, and the curvature P L/EI. Measured on the vertex curvature {κ} + [t]/h̄ it was 10.8 % (4
    elements) and 2.7 % (16) low for p = 2 (σ = 4: the boundary term's (σ − 1)[t]/h̄ missing); p = 1 and 3 were
    within 1e-8."""
    from pymoorfem.physics.ends import FixedEnd, ForceEnd
    from pymoorfem.solvers.newton import NewtonOptions
    from pymoorfem.system.line import LineSolver
    basis = LineBasis.build(Mesh1D.uniform(1.0, n_el, p), straight(np.zeros(3), EX, 1.0))
    cable = Cable(basis, LineSection(0.01, 1.0, SaintVenantKirchhoff(1e6, 0.0), ei=1e3), Environment(),
                  body_force=[0, 0, 0], end_tangents=(EX, None))
    solver = LineSolver(cable, FixedEnd([0.0, 0.0, 0.0]), ForceEnd(np.array([0.0, 0.0, -1.0])))
    x = solver.solve_static(initial=basis.X_nodes.copy(), options=NewtonOptions(rtol=1e-10, atol=1e-9)).q.reshape(-1, 3)
    bending = cable.vertex_bending(x)
    lever = x[-1, 0]
    assert lever == pytest.approx(1.0, abs=1e-7)
    assert bending.moment[0] == pytest.approx([0.0, lever, 0.0], rel=1e-12, abs=1e-12)
    assert clamp_moment(cable.stack, 0, x, 0) == pytest.approx(bending.moment[0], rel=1e-12, abs=1e-12)
    assert bending.curvature[0] == pytest.approx(1e-3, rel=1e-6)
