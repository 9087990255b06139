"""Bending stiffness (pymoorfem/kernels/bending.h): tangents against finite differences, the interior penalty's
coercivity, EI = 0 as today's cable bit for bit, and the closed forms of beams: the elastica, Euler–Bernoulli
deflections and natural frequencies (simply supported and clamped, with and without tension), the string
limit and a beam-column under internal pressure."""
import logging

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.special import ellipe, ellipeinc, ellipk, ellipkinc

from pymoorfem.fem.banded import band_to_dense
from pymoorfem.physics.bending import clamp_moment
from pymoorfem.fem.basis import LineBasis
from pymoorfem.fem.mesh import Mesh1D
from pymoorfem.physics.cable import Cable, default_bending_penalty
from pymoorfem.physics.cable_stack import CableStack
from pymoorfem.physics.ends import FixedEnd, ForceEnd
from pymoorfem.physics.environment import CurrentProfile, Environment
from pymoorfem.physics.materials import SaintVenantKirchhoff
from pymoorfem.physics.reference_curves import straight
from pymoorfem.physics.section import LineSection
from pymoorfem.solvers.newton import NewtonOptions
from pymoorfem.system.line import LineSolver

log = logging.getLogger(__name__)
EX = np.array([1.0, 0.0, 0.0])
STATIC = NewtonOptions(rtol=1e-9, atol=1e-7)


def beam(p, n_el, length=1.0, ei=1.0, ea=1e6, mass=1.0, clamped=(False, False), **kw):
    """A straight line along x of EI [N·m²] (no weight unless ``body_force`` is given)."""
    basis = LineBasis.build(Mesh1D.uniform(length, n_el, p), straight(np.zeros(3), EX, length))
    section = LineSection(kw.pop("diameter", 0.01), mass, SaintVenantKirchhoff(ea, kw.pop("ba", 0.0)), ei=ei,
                          cd=kw.pop("cd", 0.0))
    tangents = tuple(EX if c else None for c in clamped)
    return Cable(basis, section, kw.pop("environment", Environment()), body_force=kw.pop("body_force", [0, 0, 0]),
                 end_tangents=tangents, **kw)


def dense_tangent(cable, x, v, a, coefficients):
    R, ab = cable.assemble(x, v, a, *coefficients)
    return R.copy(), band_to_dense(ab, cable.bandwidth, cable.bandwidth)


# ------------------------------------------------------------------------------------------ tangents
@pytest.mark.parametrize("p", [1, 2, 3])
@pytest.mark.parametrize("clamped", [(False, False), (True, True)])
def test_residual_is_the_gradient_of_the_bending_energy(p, clamped):
    cable = beam(p, 4, length=3.0, ei=2.0, ea=1e-9, clamped=clamped)
    rng = np.random.default_rng(p)
    x = cable.basis.X_nodes + 0.15 * rng.standard_normal(cable.basis.X_nodes.shape)
    z = np.zeros_like(x)
    R, _ = cable.assemble(x, z, z, 0.0, 0.0, 0.0)
    h, grad = 1e-6, np.zeros(x.size)
    for i in range(x.size):
        d = np.zeros(x.size)
        d[i] = h
        grad[i] = (cable.bending_energy(x + d.reshape(x.shape)) - cable.bending_energy(x - d.reshape(x.shape))) / (2 * h)
    assert np.abs(grad - R).max() <= 1e-7 * np.abs(R).max()


@pytest.mark.parametrize("p", [1, 2, 3])
@pytest.mark.parametrize("clamped", [(False, False), (True, False)])
@pytest.mark.parametrize("pressure", [False, True])
def test_tangent_matches_finite_differences(p, clamped, pressure):
    """c_K ∂R/∂x + c_C ∂R/∂v + c_M ∂R/∂a of a line with EI, axial damping, drag in a current and an internal
    pressure, against central differences of R (each coefficient alone)."""
    env = Environment(current=CurrentProfile(np.array([-10.0, 0.0]), np.array([[0.3, 0.1, 0.0], [0.5, 0.0, 0.0]])))
    cable = beam(p, 4, length=3.0, ei=2.0, ea=50.0, ba=3.0, cd=1.2, diameter=0.05, clamped=clamped,
                 environment=env, body_force=[0, 0, -4.0])
    if pressure:
        cable.stack.set_internal_pressure(0, np.linspace(1e3, 3e3, 5))
    rng = np.random.default_rng(10 * p + pressure)
    x = cable.basis.X_nodes + 0.1 * rng.standard_normal(cable.basis.X_nodes.shape) - [0, 0, 2.0]
    v, a = rng.standard_normal(x.shape), rng.standard_normal(x.shape)
    states = [x, v, a]
    for which in range(3):
        coefficients = [0.0, 0.0, 0.0]
        coefficients[which] = 1.0
        _, K = dense_tangent(cable, x, v, a, coefficients)
        fd = np.zeros_like(K)
        h = 1e-6
        for i in range(x.size):
            plus = [s.copy() for s in states]
            minus = [s.copy() for s in states]
            plus[which].reshape(-1)[i] += h
            minus[which].reshape(-1)[i] -= h
            fd[:, i] = (cable.assemble(*plus, 0, 0, 0)[0] - cable.assemble(*minus, 0, 0, 0)[0]) / (2 * h)
        assert np.abs(fd - K).max() <= 1e-6 * np.abs(K).max(), which


# ------------------------------------------------------------------------------------------ the penalty
def smallest_transverse_eigenvalues(p, sigma, clamped=(False, False), n_el=8):
    cable = beam(p, n_el, ei=1.0, ea=1e-12, bending_penalty=sigma, clamped=clamped)
    x = cable.basis.X_nodes.copy()
    z = np.zeros_like(x)
    _, K = dense_tangent(cable, x, z, z, (1.0, 0.0, 0.0))
    y = np.arange(1, x.size, 3)
    w = np.linalg.eigvalsh(K[np.ix_(y, y)])
    return w / np.abs(w).max()


@pytest.mark.parametrize("p", [2, 3, 4, 5])
def test_penalty_threshold_of_coercivity_is_near_p_p_minus_1_over_2(p):
    """A free straight beam's bending tangent is positive semi-definite (its kernel: the two rigid motions)
    for σ above about p(p − 1)/2 and has a negative eigenvalue below; the default σ = p² is coercive."""
    threshold = p * (p - 1) / 2.0
    above = smallest_transverse_eigenvalues(p, 1.1 * threshold)
    below = smallest_transverse_eigenvalues(p, 0.85 * threshold)
    assert above.min() > -1e-9 and np.sort(above)[2] > 1e-9
    assert below.min() < -1e-9
    assert default_bending_penalty(p) == p * p
    default = smallest_transverse_eigenvalues(p, None)
    assert default.min() > -1e-9 and np.sort(default)[2] > 1e-9
    clamped = smallest_transverse_eigenvalues(p, None, clamped=(True, False))
    # a clamped tangent leaves one rigid motion (the translation: the end node is not held here)
    assert clamped.min() > -1e-9 and np.sort(clamped)[1] > 1e-9


# ------------------------------------------------------------------------------------------ EI = 0
def test_ei_zero_is_todays_cable_bit_for_bit_beside_a_bending_line():
    """A stack of a cable (EI = 0) and a line with EI: the band widens to 3(2p + 1) − 1, and the cable's residual
    and its matrix entries are those it has alone, bit for bit."""
    cable = beam(2, 6, ei=0.0, ea=1e3, ba=2.0, cd=1.0, diameter=0.1, body_force=[0, 0, -10.0])
    rod = beam(2, 6, ei=5.0, ea=1e3, body_force=[0, 0, -10.0])
    alone, both = CableStack([cable]), CableStack([cable, rod])
    assert alone.bandwidth == 3 * 3 - 1 and both.bandwidth == 3 * 5 - 1 and rod.bandwidth == 14
    rng = np.random.default_rng(3)
    x = np.concatenate([c.basis.X_nodes + 0.05 * rng.standard_normal(c.basis.X_nodes.shape) for c in (cable, rod)])
    v, a = rng.standard_normal(x.shape), rng.standard_normal(x.shape)
    n = cable.n_dof
    R1, K1 = alone.assemble(x[:cable.n_nodes], v[:cable.n_nodes], a[:cable.n_nodes], 1.0, 0.3, 0.7)
    R2, K2 = both.assemble(x, v, a, 1.0, 0.3, 0.7)
    assert np.array_equal(R1, R2[:n])
    D1 = band_to_dense(K1, alone.bandwidth, alone.bandwidth)
    D2 = band_to_dense(K2, both.bandwidth, both.bandwidth)
    assert np.array_equal(D1, D2[:n, :n]) and not np.any(D2[:n, n:]) and not np.any(D2[n:, :n])


# ------------------------------------------------------------------------------------------ closed forms
@pytest.mark.parametrize("p, tolerance", [(2, 1e-4), (3, 4e-5)])
def test_energy_of_a_circular_arc(p, tolerance):
    """A line bent into an arc of radius ρ stores EI L/(2ρ²)."""
    cable, rho = beam(p, 8, ei=1.0), 2.0
    s = cable.basis.X_nodes[:, 0]
    x = np.column_stack([rho * np.sin(s / rho), np.zeros_like(s), rho * (1 - np.cos(s / rho))])
    assert cable.bending_energy(x) == pytest.approx(1.0 / (2 * rho ** 2), rel=tolerance)


def elastica_tip(alpha):
    """Tip deflection v/L and abscissa x/L of a cantilever under a tip load P normal to it, α = PL²/EI:
    √α = K(k) − F(φ₀, k), v/L = 1 − 2 (E(k) − E(φ₀, k))/√α, x/L = √(2 sin θ_L/α), k² = (1 + sin θ_L)/2,
    sin φ₀ = 1/(k√2) (Bisshopp & Drucker 1945)."""
    def parts(theta):
        m = 0.5 * (1 + np.sin(theta))
        return m, np.arcsin(1 / np.sqrt(2 * m))
    def equation(theta):
        m, phi0 = parts(theta)
        return ellipk(m) - ellipkinc(phi0, m) - np.sqrt(alpha)
    theta = brentq(equation, 1e-12, np.pi / 2 - 1e-12)
    m, phi0 = parts(theta)
    return 1 - 2 * (ellipe(m) - ellipeinc(phi0, m)) / np.sqrt(alpha), np.sqrt(2 * np.sin(theta) / alpha)


def solve_cantilever(p, n_el, alpha, steps=8):
    cable = beam(p, n_el, ei=1.0, ea=1e7 * alpha, clamped=(True, False))
    q = cable.basis.X_nodes.copy()
    for fraction in np.linspace(0.0, 1.0, steps + 1)[1:]:
        solver = LineSolver(cable, FixedEnd([0, 0, 0]), ForceEnd(np.array([0.0, 0.0, -fraction * alpha])))
        q = solver.solve_static(initial=q, options=STATIC).q.reshape(-1, 3)
    return -q[-1, 2], q[-1, 0], solver


def test_elastica_closed_form():
    assert elastica_tip(1.0)[0] == pytest.approx(0.30172, abs=1e-5)  # the classical table value


@pytest.mark.parametrize("alpha", [1.0, 5.0])
def test_large_deflection_cantilever_converges_to_the_elastica(alpha):
    """Tip deflection of the elastica: second order in h for p = 1 and 2, fourth for p = 3."""
    v, x = elastica_tip(alpha)
    errors = {p: [abs(solve_cantilever(p, n, alpha)[0] - v) for n in (4, 8)] for p in (1, 2, 3)}
    rates = {p: np.log2(e[0] / e[1]) for p, e in errors.items()}
    assert rates[1] > 1.8 and rates[2] > 1.4 and rates[3] > 3.5, (errors, rates)
    assert errors[3][1] < 5e-6
    v3, x3, solver = solve_cantilever(3, 8, alpha)
    assert x3 == pytest.approx(x, abs=1e-5)
    # the moment at the clamp carries the load: EI κ = P x_tip (the tip's lever arm), MoorDyn's sign
    bending = solver.cable.vertex_bending(solver.positions())
    assert np.linalg.norm(bending.moment[0]) == pytest.approx(alpha * x3, rel=1e-2)
    assert bending.moment[0][1] > 0  # +y: the load −z at +x bends the clamp about +y
    # the moment conjugate to the clamp's tangent (what the line applies on its rod) balances the load exactly
    clamp = clamp_moment(solver.cable.stack, 0, solver.positions(), 0)
    assert clamp == pytest.approx([0.0, alpha * x3, 0.0], rel=1e-10, abs=1e-12)


def test_small_deflection_cantilever_and_simply_supported_beam():
    """Euler–Bernoulli: P L³/(3EI) at the tip of a cantilever, 5 q L⁴/(384 EI) at the middle of a simply
    supported beam; cubic elements reproduce the cantilever's cubic exactly."""
    P, q = 1e-3, 1e-3
    v, _, _ = solve_cantilever(3, 4, P, steps=1)
    assert v == pytest.approx(P / 3, rel=1e-5)
    for p, tolerance in ((2, 1.5e-2), (3, 1e-4)):  # p = 3: the sag stretches the pinned beam, 4e-5
        cable = beam(p, 8, ei=1.0, ea=1e6, body_force=[0, 0, -q])
        solver = LineSolver(cable, FixedEnd([0, 0, 0]), FixedEnd([1.0, 0, 0]))
        x = solver.solve_static(initial="straight", options=STATIC).q.reshape(-1, 3)
        middle = x[np.argmin(np.abs(cable.basis.X_nodes[:, 0] - 0.5))]
        assert -middle[2] == pytest.approx(5 * q / 384, rel=tolerance)


# ------------------------------------------------------------------------------------------ frequencies
L_B, EI_B, M_B = 2.0, 3.0, 1.5


def simply_supported(tension, n=3):
    """ω_n = k_n² √(EI/m) √(1 + T/(EI k_n²)), k_n = nπ/L."""
    k = np.arange(1, n + 1) * np.pi / L_B
    return k * k * np.sqrt(EI_B / M_B) * np.sqrt(1 + tension / (EI_B * k * k))


def clamped_clamped(tension, n=3):
    """Roots of 2 s₁s₂ (1 − cosh s₁L cos s₂L) + (s₁² − s₂²) sinh s₁L sin s₂L = 0 with
    s₁,₂² = √(α² + mω²/EI) ± α, α = T/(2EI) (a tensioned Euler–Bernoulli beam clamped at both ends)."""
    alpha = tension / (2 * EI_B)

    def f(w):
        r = np.sqrt(alpha ** 2 + M_B * w * w / EI_B)
        s1, s2 = np.sqrt(r + alpha), np.sqrt(r - alpha)
        scaled = 2 * s1 * s2 * (np.exp(-s1 * L_B) - 0.5 * (1 + np.exp(-2 * s1 * L_B)) * np.cos(s2 * L_B))
        return scaled + (s1 * s1 - s2 * s2) * 0.5 * (1 - np.exp(-2 * s1 * L_B)) * np.sin(s2 * L_B)
    grid = np.linspace(0.5, 400.0, 40000)
    values = f(grid)
    roots = [brentq(f, grid[i], grid[i + 1]) for i in np.flatnonzero(np.sign(values[:-1]) != np.sign(values[1:]))]
    return np.array(roots[:n])


def beam_frequencies(p, n_el, stretch, clamped, ei=EI_B, ea=1e9):
    cable = beam(p, n_el, length=L_B, ei=ei, ea=ea, mass=M_B, clamped=(clamped, clamped))
    solver = LineSolver(cable, FixedEnd([0, 0, 0]), FixedEnd([L_B * stretch, 0, 0]))
    solver.solve_static(initial="straight", options=STATIC)
    tension = float(np.mean(solver.fields()["axial_force"]))
    f, shapes = solver.natural_frequencies(30)
    axial = np.abs(shapes[..., 0]).sum(axis=1) / np.abs(shapes).sum(axis=(1, 2))
    return 2 * np.pi * f[axial < 0.1][::2][:3], tension  # the y and z modes come in pairs


@pytest.mark.parametrize("clamped", [False, True])
@pytest.mark.parametrize("stretch", [1.0, 1.0 + 1e-7])
def test_natural_frequencies_of_euler_bernoulli_beams(clamped, stretch):
    """The first three bending frequencies, simply supported or clamped, without tension and with T = 100 N
    (T L²/EI ≈ 133): within 0.01 % for p = 3 on 16 elements; p = 2 converges at second order."""
    w3, tension = beam_frequencies(3, 16, stretch, clamped)
    exact = (clamped_clamped if clamped else simply_supported)(tension)
    assert np.abs(w3 / exact - 1).max() < 1e-4, (w3, exact)
    coarse, _ = beam_frequencies(2, 8, stretch, clamped)
    fine, _ = beam_frequencies(2, 16, stretch, clamped)
    assert np.log2(abs(coarse[0] / exact[0] - 1) / abs(fine[0] / exact[0] - 1)) > 1.4


def test_clamped_closed_form_without_tension():
    """(βL)² = 22.373, 61.673, 120.903 of a clamped-clamped beam."""
    beta_l_squared = clamped_clamped(0.0) * L_B ** 2 * np.sqrt(M_B / EI_B)
    assert beta_l_squared == pytest.approx([22.3733, 61.6728, 120.9034], rel=1e-5)


def test_pretensioned_string_with_small_ei_tends_to_the_cable():
    """With EI → 0 a taut line's first frequency tends to the string's π/L √(T/m) and to the cable's (EI = 0),
    the gap shrinking as √(EI/(T L²)) (the boundary layers at the ends)."""
    stretch = 1.0 + 1e-4
    cable_w, tension = beam_frequencies(2, 16, stretch, False, ei=0.0, ea=1e6)
    string = np.pi / L_B * np.sqrt(tension / M_B)
    assert cable_w[0] == pytest.approx(string, rel=2e-4)
    gaps = []
    for ei in (1e-2, 1e-4, 1e-6):
        w, _ = beam_frequencies(2, 16, stretch, False, ei=ei, ea=1e6)
        gaps.append(w[0] / cable_w[0] - 1)
    assert gaps[0] > gaps[1] > gaps[2] > 0 and gaps[2] < 1e-6
    # simply supported: ω² = ω_string² (1 + EI k²/T), so the gap is EI π²/(2 T L²) to first order
    assert gaps[0] == pytest.approx(1e-2 * np.pi ** 2 / (2 * tension * L_B ** 2), rel=0.02)


def test_internal_pressure_amplifies_deflection_as_a_beam_column():
    """A simply supported beam under q with internal pressure P: the effective tension is the wall's minus P A
    (A = π d²/4), a compression C = P A − N that amplifies the mid deflection 5qL⁴/(384EI) by
    12(2 sec u − 2 − u²)/(5u⁴), u = (L/2)√(C/EI) (N: the small tension of the sag between fixed pins)."""
    q, ei, length, d = 1e-3, 1.0, 1.0, 0.1
    area = np.pi * d * d / 4
    pressure = 3.0 / area  # P A = 3, u ≈ 0.87
    cable = beam(3, 8, ei=ei, ea=1e8, body_force=[0, 0, -q], diameter=d)
    cable.stack.set_internal_pressure(0, pressure)
    solver = LineSolver(cable, FixedEnd([0, 0, 0]), FixedEnd([length, 0, 0]))
    x = solver.solve_static(initial="straight", options=STATIC).q.reshape(-1, 3)
    compression = pressure * area - float(np.mean(solver.fields()["axial_force"]))
    u = 0.5 * length * np.sqrt(compression / ei)
    amplification = 12 * (2 / np.cos(u) - 2 - u * u) / (5 * u ** 4)
    middle = x[np.argmin(np.abs(cable.basis.X_nodes[:, 0] - 0.5))]
    assert -middle[2] == pytest.approx(5 * q * length ** 4 / (384 * ei) * amplification, rel=2e-4)


# ------------------------------------------------------------------------------------------ rates in h and p
def loaded_cantilever_error(p, n_el, q=1e-6):
    """Largest nodal deflection error of a cantilever under a uniform load q [N/m], relative to the tip's
    q L⁴/(8 EI); exact w(s) = q s² (6L² − 4Ls + s²)/(24 EI) (small q: the linear regime)."""
    cable = beam(p, n_el, ei=1.0, ea=1e6, clamped=(True, False), body_force=[0, 0, -q])
    solver = LineSolver(cable, FixedEnd([0, 0, 0]), ForceEnd(np.zeros(3)))
    x = solver.solve_static(initial="straight", options=STATIC).q.reshape(-1, 3)
    s = cable.basis.X_nodes[:, 0]
    exact = q * s * s * (6 - 4 * s + s * s) / 24
    return np.abs(-x[:, 2] - exact).max() / (q / 8)


def observed_rates(errors):
    e = np.asarray(errors)
    return np.log2(e[:-1] / e[1:])


# the interior-penalty Kirchhoff rod: deflections and eigenvalues converge as h^min(p+1, 2(p−1)) for p ≥ 2;
# p = 1 (all the curvature in the kinks) as the second-order discrete rod
THEORY = {1: 2.0, 2: 2.0, 3: 4.0}
MESHES = {1: (8, 16, 32), 2: (8, 16, 32), 3: (4, 8, 16)}
LOADED_MESHES = {3: (2, 4, 8)}  # p = 3 reaches 3e-6 on 16 elements
# p = 3 on 16 elements: the frequency error (1e-6) is at the floor the axial term's round-off sets (moving the
# nodes by 7e-16 m shifts it by 2e-6 at EA = 1e9 N)
FREQUENCY_MESHES = {3: (4, 8)}


@pytest.mark.parametrize("p", [1, 2, 3])
def test_convergence_rates_with_h(p):
    """Observed rates on the two finest pairs of meshes (h halved), three analytic cases: the nodal deflection
    of a uniformly loaded cantilever, the tip of the elastica (α = PL²/EI = 5), the first frequency of a
    clamped-clamped beam. Rates: p = 1 and 2 second order, p = 3 fourth order (or better)."""
    meshes = MESHES[p]
    v_exact, _ = elastica_tip(5.0)
    loaded = [loaded_cantilever_error(p, n) for n in LOADED_MESHES.get(p, meshes)]
    elastica = [abs(solve_cantilever(p, n, 5.0)[0] - v_exact) / v_exact for n in meshes]
    frequency = []
    for n in FREQUENCY_MESHES.get(p, meshes):
        w, tension = beam_frequencies(p, n, 1.0, True)
        frequency.append(abs(w[0] / clamped_clamped(tension)[0] - 1))
    table = {"loaded cantilever": loaded, "elastica tip": elastica, "clamped frequency": frequency}
    log.info("p = %d, elements %s (loaded cantilever %s): %s", p, meshes, LOADED_MESHES.get(p, meshes),
             {k: (np.round(v, 10).tolist(), np.round(observed_rates(v), 2).tolist()) for k, v in table.items()})
    for name, errors in table.items():
        rates = observed_rates(errors)
        if p < 3:
            assert np.abs(rates[-1] - THEORY[p]) < 0.12 and rates[0] > THEORY[p] - 0.3, (name, errors, rates)
        else:
            assert rates.min() > THEORY[p] - 0.2, (name, errors, rates)


def test_convergence_with_p_on_a_fixed_mesh():
    """Four elements: raising p from 1 to 4 divides the loaded cantilever's error by more than 10⁴ (p = 4
    holds the quartic exactly) and the clamped beam's frequency error by more than 10²."""
    loaded = [loaded_cantilever_error(p, 4) for p in (1, 2, 3, 4)]
    frequency = []
    for p in (1, 2, 3, 4):
        w, tension = beam_frequencies(p, 4, 1.0, True)
        frequency.append(abs(w[0] / clamped_clamped(tension)[0] - 1))
    log.info("n = 4, p = 1..4: loaded %s, frequency %s", np.round(loaded, 16).tolist(), np.round(frequency, 10).tolist())
    assert np.all(np.diff(loaded) < 0) and np.all(np.diff(frequency) < 0)
    assert loaded[3] < 1e-10 and loaded[0] / loaded[2] > 50
    assert frequency[0] / frequency[3] > 100


def test_energy_of_a_line_leaving_the_water_is_the_potential_of_its_residual():
    """A line with EI through the free surface (still water: z = 0) has no buoyancy on its dry part
    (kernels/surface.h): its potential energy, with the dry part's B ∫ (1 − s) z |J| dr, has the residual as
    its gradient (the static Newton's merit), at random states around the waterline."""
    basis = LineBasis.build(Mesh1D.uniform(1.0, 4, 2), straight(np.array([0.0, 0, -0.4]), np.array([0.6, 0, 0.8]), 1.0))
    section = LineSection(0.2, 30.0, SaintVenantKirchhoff(1e3, 0.0), ei=2.0)
    cable = Cable(basis, section, Environment(free_surface=True))
    wet = Cable(basis, section, Environment())
    rng = np.random.default_rng(4)
    x = cable.basis.X_nodes + 0.02 * rng.standard_normal(cable.basis.X_nodes.shape)
    z = np.zeros_like(x)
    R, _ = cable.assemble(x, z, z, 0.0, 0.0, 0.0)
    R_wet, _ = wet.assemble(x, z, z, 0.0, 0.0, 0.0)
    # the dry part's missing buoyancy, downwards: ρ_w g A over the length above z = 0 (the line is straight)
    bottom, top = cable.basis.X_nodes[0, 2], cable.basis.X_nodes[-1, 2]
    dry = section.displaced_area * 1025.0 * 9.80665 * 1.0 * top / (top - bottom)
    assert abs(np.sum(R[2::3] - R_wet[2::3]) - dry) < 0.05 * dry
    h, grad = 1e-6, np.zeros(x.size)
    for i in range(x.size):
        d = np.zeros(x.size)
        d[i] = h
        grad[i] = (cable.potential_energy(x + d.reshape(x.shape)) - cable.potential_energy(x - d.reshape(x.shape))) / (2 * h)
    assert np.abs(grad - R).max() <= 1e-6 * np.abs(R).max()
