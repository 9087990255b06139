"""Modal coefficient tensors of the Galerkin projection of Eq. (39) (GNL-ANA, paper §3.2).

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

(the constant term EA e0 (1+ε0) ∫ h_j vanishes).  All integrands are products of cosines with
integer wavenumbers, integrated **exactly** once at set-up:

    ∫_0^L0 Π_i cos(κ_i π Z/L0) dZ = L0 · 2^-n · #{s ∈ {±1}^n : Σ s_i κ_i = 0}.

The tensors are symmetrised and packed as sparse (index, value) lists over k ≤ l (≤ m); the
force kernel :func:`internal_force` contracts them (compiled with numba).  Only rows of the
modal coordinates (j < M + N) are kept: the lift is prescribed, its row is the fairlead reaction.
"""
from __future__ import annotations

import itertools
import logging
from dataclasses import dataclass

import numpy as np
from numba import njit

from ..errors import ParameterError

__all__ = ["ModalTensors", "build_modal_tensors", "cosine_product_integral", "internal_force", "series_force_work",
           "series_force"]

logger = logging.getLogger(__name__)


def cosine_product_integral(wavenumbers, length: float) -> float:
    """Exact ∫_0^L Π_i cos(κ_i π Z/L) dZ for integer wavenumbers κ_i [m].

    Parameters
    ----------
    wavenumbers : sequence of int
        κ_i ≥ 0.
    length : float
        L [m].
    """
    ks = [int(k) for k in wavenumbers]
    if not ks:
        return length
    # distribution of Σ s_i κ_i over the 2^n sign choices, built one factor at a time
    counts = {0: 1}
    for k in ks:
        nxt: dict[int, int] = {}
        for total, c in counts.items():
            for s in (k, -k):
                nxt[total + s] = nxt.get(total + s, 0) + c
        counts = nxt
    return length * counts.get(0, 0) / 2.0 ** len(ks)


@dataclass(frozen=True)
class ModalTensors:
    """Mass, lift-inertia and packed stiffness tensors of GNL-ANA.

    Attributes
    ----------
    n_transverse, n_axial : int
        M and N.
    mass : ndarray (M+N,)
        Diagonal modal mass ρ0A·L0/2 [kg].
    lift_inertia : ndarray (M+N,)
        b_j = ρ0A ∫ U_j Z/L0 dZ = ρ0A L0 (-1)^(j+1)/(jπ) [kg] (0 for axial rows): the lift
        acceleration ä enters the transverse equations as b_j ä.
    lin_idx, lin_val : ndarray (n1, 2) int64, (n1,) float
        K_jk [N/m] over (j, k).
    quad_idx, quad_val : ndarray (n2, 3) int64, (n2,) float
        Symmetrised Q over (j, k ≤ l) [N/m²].
    cub_idx, cub_val : ndarray (n3, 4) int64, (n3,) float
        Symmetrised C over (j, k ≤ l ≤ m) [N/m³].  All three lists are sorted by row j.
    wavenumber, amplitude : ndarray (M+N+1,)
        κ_k and c_k [1/m] of every coordinate of r (last: the lift).
    is_axial : ndarray (M+N+1,) bool
        True where the coordinate enters w' (axial modes).
    axial_stiffness : float
        EA [N] (used by :func:`series_force`).
    """

    n_transverse: int
    n_axial: int
    length: float
    prestretch: float
    mass: np.ndarray
    lift_inertia: np.ndarray
    lin_idx: np.ndarray
    lin_val: np.ndarray
    quad_idx: np.ndarray
    quad_val: np.ndarray
    cub_idx: np.ndarray
    cub_val: np.ndarray
    wavenumber: np.ndarray
    amplitude: np.ndarray
    is_axial: np.ndarray
    axial_stiffness: float = float("nan")

    @property
    def n_modes(self) -> int:
        """M + N, the number of generalised coordinates (without the lift)."""
        return self.n_transverse + self.n_axial

    def internal_force(self, q, lift: float = 0.0) -> np.ndarray:
        """Generalised internal force F(q, a) = ∂Π/∂q [N] for modal amplitudes q [m] and lift a [m]."""
        r = np.empty(self.n_modes + 1)
        r[:-1] = np.asarray(q, dtype=float)
        r[-1] = lift
        out = np.zeros(self.n_modes)
        internal_force(r, *self.packed(), out)
        return out

    def packed(self) -> tuple:
        """(lin_ptr, lin_idx, lin_val, quad_ptr, quad_idx, quad_val, cub_ptr, cub_idx, cub_val)."""
        n = self.n_modes

        def ptr(idx):
            return np.searchsorted(idx[:, 0], np.arange(n + 1)).astype(np.int64)

        return (ptr(self.lin_idx), self.lin_idx, self.lin_val, ptr(self.quad_idx), self.quad_idx,
                self.quad_val, ptr(self.cub_idx), self.cub_idx, self.cub_val)

    def series_parameters(self) -> np.ndarray:
        """(M, N, L0, EA, ε0) as floats, the parameters of :func:`series_force`."""
        return np.array([self.n_transverse, self.n_axial, self.length, self.axial_stiffness,
                         self.prestretch], dtype=float)

    def stiffness(self) -> np.ndarray:
        """Linear stiffness matrix K [N/m] about the pre-stretched straight line (modal block)."""
        n = self.n_modes
        k = np.zeros((n, n + 1))
        k[self.lin_idx[:, 0], self.lin_idx[:, 1]] = self.lin_val
        return k[:, :n]


@njit(cache=True)
def internal_force(r, lin_ptr, lin_idx, lin_val, quad_ptr, quad_idx, quad_val, cub_ptr, cub_idx,
                   cub_val, out):  # pragma: no cover
    """Contract the packed tensors with r = (q, a) into ``out`` [N].

    The entries are sorted by row j; ``*_ptr[j]:*_ptr[j+1]`` is row j (CSR), so each row is
    accumulated in a register.
    """
    for j in range(out.shape[0]):
        s = 0.0
        for i in range(lin_ptr[j], lin_ptr[j + 1]):
            s += lin_val[i] * r[lin_idx[i, 1]]
        for i in range(quad_ptr[j], quad_ptr[j + 1]):
            s += quad_val[i] * r[quad_idx[i, 1]] * r[quad_idx[i, 2]]
        for i in range(cub_ptr[j], cub_ptr[j + 1]):
            s += cub_val[i] * r[cub_idx[i, 1]] * r[cub_idx[i, 2]] * r[cub_idx[i, 3]]
        out[j] = s


@njit(cache=True)
def series_force(r, n_t, n_a, length, ea, eps0, out):  # pragma: no cover
    """The same F(q, a) as :func:`internal_force`, by exact cosine-series arithmetic [N].

    With U = (a/L0, (mπ/L0) φ_m) the cosine coefficients of u' and W = (ε0, (nπ/L0) ψ_n) those of
    w', the strain e = w' + ½(u'² + w'²) is a cosine series of wavenumbers ≤ 2 max(M, N), built with
    cos iθ cos kθ = ½[cos (i−k)θ + cos (i+k)θ].  Then, exactly,

        F_j = EA (jπ/L0)(L0/2) [e·u']_j         (transverse j),
        F_j = EA (jπ/L0)(L0/2) [e·(1 + w')]_j   (axial j),

    where [·]_j is the j-th cosine coefficient.  O((M + N)²) operations instead of the O((M + N)⁴)
    entries of the cubic tensor; equal to :func:`internal_force` to round-off.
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


def _pack(dense: np.ndarray, order: int, tol: float):
    """Symmetrise the trailing ``order`` indices of ``dense`` and keep k ≤ l (≤ m) non-zeros."""
    n_rows, n = dense.shape[0], dense.shape[1]
    idx, val = [], []
    for j in range(n_rows):
        for combo in itertools.combinations_with_replacement(range(n), order):
            v = sum(dense[(j,) + p] for p in set(itertools.permutations(combo)))
            if abs(v) > tol:
                idx.append((j,) + combo)
                val.append(v)
    idx_arr = np.array(idx, dtype=np.int64).reshape(-1, order + 1)
    return idx_arr, np.array(val, dtype=float)


def build_modal_tensors(n_transverse: int, n_axial: int, *, mass_per_length: float,
                        axial_stiffness: float, length: float, prestretch: float) -> ModalTensors:
    """Precompute the GNL-ANA tensors exactly (see the module docstring).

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
    nq = m_ + n_
    nr = nq + 1
    kappa = np.array(list(range(1, m_ + 1)) + list(range(1, n_ + 1)) + [0], dtype=np.int64)
    amp = np.where(kappa > 0, kappa * np.pi / length, 1.0 / length)
    axial = np.zeros(nr, dtype=bool)
    axial[m_:nq] = True
    ea, eps0 = axial_stiffness, prestretch
    e0 = eps0 + 0.5 * eps0 ** 2

    cache: dict[tuple, float] = {}

    def integral(*ks):
        key = tuple(sorted(int(kappa[k]) for k in ks))
        if key not in cache:
            cache[key] = cosine_product_integral(key, length)
        return cache[key] * float(np.prod(amp[list(ks)]))

    def same(k, l):
        return axial[k] == axial[l]

    lin = np.zeros((nq, nr))
    quad = np.zeros((nq, nr, nr))
    cub = np.zeros((nq, nr, nr, nr))
    for j in range(nq):
        for k in range(nr):
            v = e0 * integral(j, k) if same(j, k) else 0.0
            if axial[j] and axial[k]:
                v += (1.0 + eps0) ** 2 * integral(j, k)
            lin[j, k] = ea * v
            for l in range(nr):
                v = 0.0
                if axial[k] and same(j, l):
                    v += integral(k, j, l)
                if axial[j] and same(k, l):
                    v += 0.5 * integral(j, k, l)
                quad[j, k, l] = ea * (1.0 + eps0) * v
                if same(k, l):
                    for m in range(nr):
                        if same(j, m):
                            cub[j, k, l, m] = 0.5 * ea * integral(k, l, j, m)
    lin_idx = np.array([(j, k) for j in range(nq) for k in range(nr) if lin[j, k] != 0.0],
                       dtype=np.int64).reshape(-1, 2)
    lin_val = np.array([lin[j, k] for j, k in lin_idx], dtype=float)
    scale = ea / length ** 3
    quad_idx, quad_val = _pack(quad, 2, 1e-14 * scale)
    cub_idx, cub_val = _pack(cub, 3, 1e-14 * scale)
    logger.debug("GNL-ANA tensors M=%d N=%d: %d linear, %d quadratic, %d cubic terms",
                 m_, n_, lin_val.size, quad_val.size, cub_val.size)

    j = np.arange(1, m_ + 1)
    mass = np.full(nq, 0.5 * mass_per_length * length)
    lift_inertia = np.zeros(nq)
    lift_inertia[:m_] = mass_per_length * length * (-1.0) ** (j + 1) / (j * np.pi)
    return ModalTensors(n_transverse=m_, n_axial=n_, length=length, prestretch=eps0, mass=mass,
                        lift_inertia=lift_inertia, lin_idx=lin_idx, lin_val=lin_val,
                        quad_idx=quad_idx, quad_val=quad_val, cub_idx=cub_idx, cub_val=cub_val,
                        wavenumber=kappa, amplitude=amp, is_axial=axial, axial_stiffness=float(ea))
