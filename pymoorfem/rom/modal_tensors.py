"""The exact generalised internal force of GNL-ANA and its linear part (paper §3.2, Eqs. 49–52).

The generalised internal force is obtained from the strain energy, not by projecting the strong
form term by term; the two agree exactly because the test functions vanish at both ends (one
integration by parts of Eq. 52).  With λ = 0 (so 2μ = E) the first Piola–Kirchhoff components of
Eq. (38) are ``K12 = E e u'`` and ``K22 = E e (1 + w')`` with the Green–Lagrange strain of Eq. (37)

    e = w' + ½ (u'² + w'²),

so the strain energy per reference length is ``½ EA e²`` and ``K = ∂(½ E e²)/∂(u', w')``.

Generalised coordinates
-----------------------
``r = (φ_1 … φ_M, ψ_1 … ψ_N, a)``: the M transverse and N axial modal amplitudes of Eqs. (49–50)
[m] and, last, the lift amplitude a(t) [m] of U0 = a(t)·Z/L0 (a = a_p sin ωt, possibly ramped).
Every coordinate contributes one cosine to the strains:

    u' = Σ_k g_k r_k,          g_k = c_k cos(κ_k π Z/L0) for transverse modes and the lift,
    w' = ε0 + Σ_k h_k r_k,     h_k = c_k cos(κ_k π Z/L0) for axial modes,

with κ = m, c = mπ/L0 for mode m and κ = 0, c = 1/L0 for the lift.  Writing G = g gᵀ + h hᵀ and
e0 = ε0 + ε0²/2,

    e       = e0 + (1 + ε0) h·r + ½ rᵀ G r,
    ∂e/∂r_j = (1 + ε0) h_j + (G r)_j,
    F_j     = EA ∫ e ∂e/∂r_j dZ = Σ_k K_jk r_k + Σ_kl Q_jkl r_k r_l + Σ_klm C_jklm r_k r_l r_m,

    K_jk   = EA ∫ [e0 G_jk + (1 + ε0)² h_j h_k]
    Q_jkl  = EA (1 + ε0) ∫ [h_k G_jl + ½ h_j G_kl]
    C_jklm = ½ EA ∫ G_kl G_jm

(the constant term EA e0 (1+ε0) ∫ h_j vanishes).  The implementation, :func:`series_force`, does
not build Q and C: e is a cosine series of wavenumbers ≤ 2 max(M, N), and F_j is one of its
products' cosine coefficients, exactly.  The linear part K is diagonal (the modes are orthogonal
and ∫ cos(jπZ/L0) dZ = 0 removes the lift column):

    K_jj = EA (L0/2) (jπ/L0)² e0                   (transverse j),
    K_jj = EA (L0/2) (jπ/L0)² [e0 + (1 + ε0)²]     (axial j).
"""
from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
from numba import njit

from ..errors import ParameterError

__all__ = ["ModalTensors", "build_modal_tensors", "series_force_work", "series_force"]

logger = logging.getLogger(__name__)


@dataclass(frozen=True)
class ModalTensors:
    """Modal mass, lift inertia and linear stiffness of GNL-ANA, and the parameters of its force.

    Attributes
    ----------
    n_transverse, n_axial : int
        M and N.
    length : float
        L0 [m].
    prestretch : float
        ε0 [-].
    axial_stiffness : float
        EA [N].
    mass : ndarray (M+N,)
        Diagonal modal mass ρ0A·L0/2 [kg].
    lift_inertia : ndarray (M+N,)
        b_j = ρ0A ∫ U_j Z/L0 dZ = ρ0A L0 (-1)^(j+1)/(jπ) [kg] (0 for axial rows): the lift
        acceleration ä enters the transverse equations as b_j ä.
    linear_stiffness : ndarray (M+N,)
        The diagonal K_jj [N/m] of the module docstring.
    """

    n_transverse: int
    n_axial: int
    length: float
    prestretch: float
    axial_stiffness: float
    mass: np.ndarray
    lift_inertia: np.ndarray
    linear_stiffness: np.ndarray

    @property
    def n_modes(self) -> int:
        """M + N, the number of generalised coordinates (without the lift)."""
        return self.n_transverse + self.n_axial

    def internal_force(self, q, lift: float = 0.0) -> np.ndarray:
        """Generalised internal force F(q, a) = ∂Π/∂q [N] for modal amplitudes q [m] and lift a [m]
        (:func:`series_force`)."""
        r = np.empty(self.n_modes + 1)
        r[:-1] = np.asarray(q, dtype=float)
        r[-1] = lift
        out = np.empty(self.n_modes)
        series_force(r, self.n_transverse, self.n_axial, self.length, self.axial_stiffness, self.prestretch,
                     out)
        return out

    def series_parameters(self) -> np.ndarray:
        """(M, N, L0, EA, ε0) as floats, the parameters of :func:`series_force`."""
        return np.array([self.n_transverse, self.n_axial, self.length, self.axial_stiffness,
                         self.prestretch], dtype=float)

    def stiffness(self) -> np.ndarray:
        """Linear stiffness matrix K [N/m] about the pre-stretched straight line (modal block)."""
        return np.diag(self.linear_stiffness)


@njit(cache=True)
def series_force(r, n_t, n_a, length, ea, eps0, out):  # pragma: no cover
    """The generalised internal force F(q, a) = ∂Π/∂q [N], by exact cosine-series arithmetic.

    With U = (a/L0, (mπ/L0) φ_m) the cosine coefficients of u' and W = (ε0, (nπ/L0) ψ_n) those of
    w', the strain e = w' + ½(u'² + w'²) is a cosine series of wavenumbers ≤ 2 max(M, N), built with
    cos iθ cos kθ = ½[cos (i−k)θ + cos (i+k)θ].  Then, exactly,

        F_j = EA (jπ/L0)(L0/2) [e·u']_j         (transverse j),
        F_j = EA (jπ/L0)(L0/2) [e·(1 + w')]_j   (axial j),

    where [·]_j is the j-th cosine coefficient: O((M + N)²) operations where the cubic tensor C of
    the module docstring has O((M + N)⁴) entries (the tests contract those tensors as an oracle).

    Parameters
    ----------
    r : ndarray (M+N+1,)
        (φ_1 … φ_M, ψ_1 … ψ_N, a) [m].
    n_t, n_a : int
        M and N.
    length, ea, eps0 : float
        L0 [m], EA [N], ε0 [-].
    out : ndarray (M+N,)
        F [N], written.
    """
    nu, nw = n_t + 1, n_a + 1
    ne = 2 * max(n_t, n_a) + 1
    series_force_work(r, n_t, n_a, length, ea, eps0, out, np.empty(nu + 2 * nw + ne))


@njit(cache=True)
def series_force_work(r, n_t, n_a, length, ea, eps0, out, wk):  # pragma: no cover
    """:func:`series_force` with its work array ``wk`` (size ≥ n_t + 2 n_a + 2 max(n_t, n_a) + 4)
    supplied, for loops that call it many times."""
    nu, nw = n_t + 1, n_a + 1
    ne = 2 * max(n_t, n_a) + 1
    U = wk[:nu]
    W = wk[nu:nu + nw]
    E = wk[nu + nw:]
    pi_l = np.pi / length
    U[0] = r[n_t + n_a] / length
    for m in range(1, nu):
        U[m] = m * pi_l * r[m - 1]
    W[0] = eps0
    for n in range(1, nw):
        W[n] = n * pi_l * r[n_t + n - 1]
    for p in range(ne):
        E[p] = 0.0
    for p in range(nw):
        E[p] += W[p]
    for i in range(nu):
        for k in range(nu):
            h = 0.25 * U[i] * U[k]
            E[abs(i - k)] += h
            E[i + k] += h
    for i in range(nw):
        for k in range(nw):
            h = 0.25 * W[i] * W[k]
            E[abs(i - k)] += h
            E[i + k] += h
    # [A·B]_j = ½ Σ_i A_i (B_{i−j} + B_{i+j} + B_{j−i}), B_k = 0 outside its range; over B's index k
    # (0 ≤ k < len B, and k + j < len A always): Σ_k B_k (A_{k+j} + A_{|k−j|}) + B_j A_0
    scale = 0.25 * ea * length * pi_l
    for j in range(1, nu):
        s = U[j] * E[0]
        for k in range(nu):
            s += U[k] * (E[k + j] + E[k - j if k >= j else j - k])
        out[j - 1] = scale * j * s
    B = wk[nu + nw + ne:nu + 2 * nw + ne]   # 1 + w'
    for k in range(nw):
        B[k] = W[k]
    B[0] += 1.0
    for j in range(1, nw):
        s = B[j] * E[0]
        for k in range(nw):
            s += B[k] * (E[k + j] + E[k - j if k >= j else j - k])
        out[n_t + j - 1] = scale * j * s


def build_modal_tensors(n_transverse: int, n_axial: int, *, mass_per_length: float,
                        axial_stiffness: float, length: float, prestretch: float) -> ModalTensors:
    """Modal mass, lift inertia and linear stiffness of GNL-ANA (see the module docstring).

    Parameters
    ----------
    n_transverse, n_axial : int
        M ≥ 1 and N ≥ 1 sine modes.
    mass_per_length : float
        ρ0A [kg/m].
    axial_stiffness : float
        EA [N].
    length : float
        L0 [m].
    prestretch : float
        ε0 [-].
    """
    for name, value in (("n_transverse", n_transverse), ("n_axial", n_axial)):
        if not isinstance(value, (int, np.integer)) or value < 1:
            raise ParameterError(name, value, "an integer >= 1")
    m_, n_ = int(n_transverse), int(n_axial)
    ea, eps0 = float(axial_stiffness), float(prestretch)
    e0 = eps0 + 0.5 * eps0 ** 2
    j = np.arange(1, m_ + 1)
    k = np.concatenate([j, np.arange(1, n_ + 1)]) * np.pi / length
    factor = np.concatenate([np.full(m_, e0), np.full(n_, e0 + (1.0 + eps0) ** 2)])
    mass = np.full(m_ + n_, 0.5 * mass_per_length * length)
    lift_inertia = np.zeros(m_ + n_)
    lift_inertia[:m_] = mass_per_length * length * (-1.0) ** (j + 1) / (j * np.pi)
    logger.debug("GNL-ANA modes M=%d N=%d", m_, n_)
    return ModalTensors(n_transverse=m_, n_axial=n_, length=float(length), prestretch=eps0,
                        axial_stiffness=ea, mass=mass, lift_inertia=lift_inertia,
                        linear_stiffness=ea * 0.5 * length * k ** 2 * factor)
