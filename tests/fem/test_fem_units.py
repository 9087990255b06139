"""The finite-element building blocks on their own: quadrature exactness, Lagrange shape functions
(interpolation, partition of unity, derivatives), the mesh-by-basis precomputation, and the banded and
small dense LU factorisations against dense linear algebra."""
import numpy as np
import pytest

from pymoorfem.errors import ParameterError
from pymoorfem.fem.banded import (band_factor, band_factor_nopivot, band_factor_pivot, band_get, band_solve,
                                  band_substitute, band_to_dense, band_zeros)
from pymoorfem.fem.basis import LineBasis
from pymoorfem.fem.dense import dense_lu, dense_solve
from pymoorfem.fem.lagrange import LagrangeElement
from pymoorfem.fem.mesh import Mesh1D
from pymoorfem.fem.quadrature import gauss_legendre
from pymoorfem.physics.reference_curves import straight


@pytest.mark.parametrize("n", [1, 2, 3, 4, 6])
def test_gauss_legendre_is_exact_to_degree_2n_minus_1(n):
    xi, w = gauss_legendre(n)
    for degree in range(2 * n):
        exact = (1.0 - (-1.0) ** (degree + 1)) / (degree + 1)      # ∫_{-1}^{1} ξ^d dξ
        assert abs(np.sum(w * xi ** degree) - exact) < 1e-14
    # and not beyond: ξ^{2n} is integrated with an error
    assert abs(np.sum(w * xi ** (2 * n)) - 2.0 / (2 * n + 1)) > 1e-6


def test_gauss_legendre_rejects_a_bad_count():
    with pytest.raises(ParameterError):
        gauss_legendre(0)


@pytest.mark.parametrize("p", [1, 2, 3, 5])
def test_lagrange_interpolates_partitions_unity_and_differentiates(p):
    el = LagrangeElement(p)
    phi, dphi = el.values(el.nodes)
    np.testing.assert_allclose(phi, np.eye(p + 1), atol=1e-13)           # φ_a(ξ_b) = δ_ab
    xi = np.linspace(-1.0, 1.0, 17)
    phi, dphi = el.values(xi)
    np.testing.assert_allclose(phi.sum(axis=1), 1.0, atol=1e-13)          # Σ φ_a = 1
    np.testing.assert_allclose(dphi.sum(axis=1), 0.0, atol=1e-12)         # Σ φ_a' = 0
    # a polynomial of degree p is reproduced exactly, with its derivative
    c = np.arange(1.0, p + 2.0)
    f = lambda x: np.polyval(c, x)
    np.testing.assert_allclose(phi @ f(el.nodes), f(xi), atol=1e-12)
    np.testing.assert_allclose(dphi @ f(el.nodes), np.polyval(np.polyder(c), xi), atol=1e-11)
    # derivatives against central differences of the shape functions themselves
    h = 1e-6
    fd = (el.values(xi + h)[0] - el.values(xi - h)[0]) / (2 * h)
    np.testing.assert_allclose(dphi, fd, atol=1e-7)


@pytest.mark.parametrize("p", [1, 2, 3])
def test_basis_integrates_the_length_of_a_curve(p):
    """LineBasis on a straight reference of length L: Σ w |J| = L, and the mass of a unit density
    ∫ φ_a φ_b dr sums to L."""
    L = 7.5
    mesh = Mesh1D.uniform(L, 5, p)
    basis = LineBasis.build(mesh, straight(np.zeros(3), np.array([3.0, 4.0, 0.0]) / 5 * L, L))
    assert abs(np.sum(basis.weight_r * basis.J_norm) - L) < 1e-12
    mass = np.einsum("eq,qa,qb->", basis.weight_r, basis.phi, basis.phi)
    assert abs(mass - L) < 1e-12
    np.testing.assert_allclose(basis.dphi_dr.sum(axis=2), 0.0, atol=1e-12)


def _random_band(n, kl, rng, diagonal=8.0):
    ab = band_zeros(n, kl, kl)
    kv = 2 * kl
    for j in range(n):
        for i in range(max(0, j - kl), min(n, j + kl + 1)):
            ab[kv + i - j, j] = rng.normal() + (diagonal if i == j else 0.0)
    return ab


@pytest.mark.parametrize("n,kl", [(12, 2), (40, 8), (9, 5), (50, 11)])
def test_banded_lu_solves_as_dense_without_and_with_pivoting(n, kl):
    rng = np.random.default_rng(n + kl)
    ab = _random_band(n, kl, rng)
    A = band_to_dense(ab, kl, kl)
    b = rng.normal(size=n)
    x = b.copy()
    work = ab.copy()
    assert band_solve(work, x, kl, kl) == 0
    np.testing.assert_allclose(x, np.linalg.solve(A, b), rtol=1e-12, atol=1e-12)
    # a matrix that needs row interchanges (a zero on the diagonal)
    ab2 = _random_band(n, kl, rng, diagonal=0.0)
    ab2[2 * kl, 0] = 0.0
    A2 = band_to_dense(ab2, kl, kl)
    assert band_factor_nopivot(ab2.copy(), kl, kl) != 0
    work = ab2.copy()
    ipiv = np.zeros(n, dtype=np.int64)
    assert band_factor_pivot(work, kl, kl, ipiv) == 0
    x = b.copy()
    band_substitute(work, kl, kl, ipiv, True, x)
    np.testing.assert_allclose(x, np.linalg.solve(A2, b), rtol=1e-9, atol=1e-9)


def _substitute_column_by_column(ab, kl, ku, ipiv, pivoted, b):
    """dgbtrs's substitution written out, one operation at a time (the reference for its arithmetic)."""
    kv, n = kl + ku, b.size
    for j in range(n - 1):
        if pivoted and ipiv[j] != j:
            b[j], b[ipiv[j]] = b[ipiv[j]], b[j]
        if b[j] != 0.0:
            for i in range(1, min(kl, n - 1 - j) + 1):
                b[j + i] -= ab[kv + i, j] * b[j]
    reach = kv if pivoted else ku
    for j in range(n - 1, -1, -1):
        b[j] /= ab[kv, j]
        if b[j] != 0.0:
            for i in range(max(j - reach, 0), j):
                b[i] -= ab[kv + i - j, j] * b[j]


@pytest.mark.parametrize("n,kl", [(40, 8), (9, 5), (50, 11), (7, 11), (30, 3)])
@pytest.mark.parametrize("pivoted", [False, True])
def test_band_substitute_is_the_column_substitution_bit_for_bit(n, kl, pivoted):
    """The compiled substitution (unrolled for the bandwidths of P1–P3 elements) does each entry's
    operations in the order of the column-by-column substitution: the same doubles."""
    rng = np.random.default_rng(7 * n + kl)
    ab = _random_band(n, kl, rng, diagonal=0.0 if pivoted else 8.0)
    ipiv = np.zeros(n, dtype=np.int64)
    work = ab.copy()
    assert (band_factor_pivot(work, kl, kl, ipiv) if pivoted else band_factor_nopivot(work, kl, kl)) == 0
    assert not pivoted or np.any(ipiv != np.arange(n))
    b = rng.normal(size=n)
    b[n // 2] = 0.0   # a column skipped
    x, reference = b.copy(), b.copy()
    band_substitute(work, kl, kl, ipiv, pivoted, x)
    _substitute_column_by_column(work, kl, kl, ipiv, pivoted, reference)
    np.testing.assert_array_equal(x, reference)
    np.testing.assert_allclose(x, np.linalg.solve(band_to_dense(ab, kl, kl), b), rtol=1e-8, atol=1e-8)


def test_band_factor_holds_constrained_unknowns_and_pivots_only_when_needed():
    rng = np.random.default_rng(5)
    n, kl = 30, 5
    held = np.zeros(n, dtype=bool)
    held[[0, 1, 2, 27, 28, 29]] = True
    ab = _random_band(n, kl, rng)
    factors = np.zeros_like(ab)
    ipiv = np.zeros(n, dtype=np.int64)
    status, pivoted = band_factor(ab, factors, ipiv, held, kl)
    assert status == 0 and not pivoted
    A = band_to_dense(ab, kl, kl)
    free = ~held
    b = rng.normal(size=n)
    b[held] = 0.0
    x = b.copy()
    band_substitute(factors, kl, kl, ipiv, pivoted, x)
    np.testing.assert_allclose(x[held], 0.0)
    np.testing.assert_allclose(x[free], np.linalg.solve(A[np.ix_(free, free)], b[free]), rtol=1e-11, atol=1e-12)
    np.testing.assert_array_equal(band_to_dense(ab, kl, kl), A)       # the matrix itself is kept
    ab[2 * kl, 3] = 0.0      # a zero pivot at the first free unknown (the held ones before it add nothing)
    status, pivoted = band_factor(ab, factors, ipiv, held, kl)
    assert status == 0 and pivoted
    A = band_to_dense(ab, kl, kl)
    x = b.copy()
    band_substitute(factors, kl, kl, ipiv, pivoted, x)
    np.testing.assert_allclose(x[free], np.linalg.solve(A[np.ix_(free, free)], b[free]), rtol=1e-9, atol=1e-10)


def test_band_get_reads_blocks_and_zero_outside_the_band():
    rng = np.random.default_rng(2)
    ab = _random_band(10, 2, rng)
    A = band_to_dense(ab, 2, 2)
    rows, cols = np.array([0, 4, 9]), np.array([1, 3, 5, 8])
    np.testing.assert_array_equal(band_get(ab, 2, 2, rows, cols), A[np.ix_(rows, cols)])
    assert A[0, 5] == 0.0 and A[9, 0] == 0.0


@pytest.mark.parametrize("n", [1, 3, 6, 12])
def test_dense_lu_solves_as_numpy(n):
    rng = np.random.default_rng(n)
    A = rng.normal(size=(n, n))
    b = rng.normal(size=n)
    lu, piv = A.copy(), np.zeros(n, dtype=np.int64)
    assert dense_lu(lu, piv) == 0
    x = b.copy()
    dense_solve(lu, piv, x)
    np.testing.assert_allclose(x, np.linalg.solve(A, b), rtol=1e-10, atol=1e-12)
    singular = np.zeros((n, n))
    assert dense_lu(singular, piv) == 1
