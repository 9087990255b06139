"""Test oracle: GNL-ANA's internal force as the contraction of the modal tensors K, Q, C of Eq. (52).

The library evaluates the force by cosine-series arithmetic (``pymoorfem.rom.modal_tensors.series_force``);
this module builds the dense tensors of that module's docstring from exact cosine-product integrals
and contracts them, an independent road to the same F(q, a):

    F_j = Σ_k K_jk r_k + Σ_kl Q_jkl r_k r_l + Σ_klm C_jklm r_k r_l r_m,   r = (φ, ψ, a).
"""
from __future__ import annotations

import numpy as np


def cosine_product_integral(wavenumbers, length: float) -> float:
    """Exact ∫_0^L Π_i cos(κ_i π Z/L) dZ for integer wavenumbers κ_i ≥ 0 [m]:
    L · 2^-n · #{s ∈ {±1}^n : Σ s_i κ_i = 0}."""
    ks = [int(k) for k in wavenumbers]
    counts = {0: 1}
    for k in ks:
        nxt: dict[int, int] = {}
        for total, c in counts.items():
            for s in (k, -k):
                nxt[total + s] = nxt.get(total + s, 0) + c
        counts = nxt
    return length * counts.get(0, 0) / 2.0 ** len(ks)


class TensorForce:
    """Dense K (nq, nr), Q (nq, nr, nr), C (nq, nr, nr, nr) for M transverse and N axial modes."""

    def __init__(self, n_transverse: int, n_axial: int, length: float, ea: float, eps0: float):
        m_, n_ = n_transverse, n_axial
        nq, nr = m_ + n_, m_ + n_ + 1
        kappa = list(range(1, m_ + 1)) + list(range(1, n_ + 1)) + [0]
        amp = [k * np.pi / length if k > 0 else 1.0 / length for k in kappa]
        axial = [False] * m_ + [True] * n_ + [False]
        e0 = eps0 + 0.5 * eps0 ** 2

        def integral(*ks):
            return cosine_product_integral([kappa[k] for k in ks], length) * float(np.prod([amp[k] for k in ks]))

        def same(k, l):
            return axial[k] == axial[l]

        self.K = np.zeros((nq, nr))
        self.Q = np.zeros((nq, nr, nr))
        self.C = np.zeros((nq, nr, nr, nr))
        for j in range(nq):
            for k in range(nr):
                v = e0 * integral(j, k) if same(j, k) else 0.0
                if axial[j] and axial[k]:
                    v += (1.0 + eps0) ** 2 * integral(j, k)
                self.K[j, k] = ea * v
                for l in range(nr):
                    v = 0.0
                    if axial[k] and same(j, l):
                        v += integral(k, j, l)
                    if axial[j] and same(k, l):
                        v += 0.5 * integral(j, k, l)
                    self.Q[j, k, l] = ea * (1.0 + eps0) * v
                    if same(k, l):
                        for m in range(nr):
                            if same(j, m):
                                self.C[j, k, l, m] = 0.5 * ea * integral(k, l, j, m)

    def __call__(self, q, lift: float) -> np.ndarray:
        """F(q, a) [N]."""
        r = np.append(np.asarray(q, dtype=float), lift)
        return self.K @ r + np.einsum("jkl,k,l->j", self.Q, r, r) + np.einsum("jklm,k,l,m->j", self.C, r, r, r)
