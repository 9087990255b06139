"""External and inertial loads per unit reference length at one quadrature point (Eqs. 19–26).

Each function adds its contribution to the point's residual and Jacobian pieces, in the split used by
:mod:`pymoorfem.physics.cable`: the residual at node a is φ_a·f_φ + ψ_a·f_ψ and the Jacobian block
(a, b) is ψ_aψ_b·G_ψψ + φ_aφ_b·G_φφ + φ_aψ_b·G_φψ, already combined as c_K·∂/∂x + c_C·∂/∂v + c_M·∂/∂a.
The residual is "inertia + internal − external", so an external force f enters as −f.
``dm`` is the reference length measure |J|·dr of the quadrature point [m].

Symbols: m mass per unit reference length [kg/m]; m_n = ρ_w A_d Ca, m_t = ρ_w A_d CaAx added mass per
unit reference length [kg/m]; c_n = ½ρ_w Cd d and c_t = ½ρ_w CdAx π d drag factors [kg/m²]; k, c
seabed stiffness and damping per unit length (MoorDyn's kBot·d [N/m²], cBot·d [N·s/m²]).
"""
from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["inertia", "body_force", "seabed", "drag", "current_at"]


@njit(cache=True, inline="always", error_model="numpy")
def inertia(aq, t, jn, m, m_n, m_t, dm, cK, cM, f_phi, G_pp, G_px):
    """ρ₀A ü plus the added mass m_n (I − t⊗t) + m_t t⊗t acting on the acceleration ``aq`` [m/s²]."""
    ta = t[0] * aq[0] + t[1] * aq[1] + t[2] * aq[2]
    dmt = m_t - m_n
    for c in range(3):
        f_phi[c] += dm * (m * aq[c] + m_n * aq[c] + dmt * ta * t[c])
        for d in range(3):
            delta = 1.0 if c == d else 0.0
            G_pp[c, d] += cM * dm * ((m + m_n) * delta + dmt * t[c] * t[d])
    if dmt != 0.0 and cK != 0.0:
        # d[(t·a) t]/dj = (t aᵀ + (t·a) I)(I − t tᵀ)/|j|
        for c in range(3):
            for d in range(3):
                s = 0.0
                for k in range(3):
                    delta_ck = 1.0 if c == k else 0.0
                    delta_kd = 1.0 if k == d else 0.0
                    s += (t[c] * aq[k] + ta * delta_ck) * (delta_kd - t[k] * t[d])
                G_px[c, d] += cK * dm * dmt * s / jn


@njit(cache=True, inline="always", error_model="numpy")
def body_force(f_body, dm, f_phi):
    """A constant force per unit reference length [N/m]: weight minus buoyancy (Eqs. 19–20)."""
    for c in range(3):
        f_phi[c] -= dm * f_body[c]


@njit(cache=True, inline="always", error_model="numpy")
def seabed(z, vz, z_bed, k, c, smoothing, dm, cK, cC, f_phi, G_pp):
    """Spring–damper seabed (Eq. 21): f_z = k δ − c ż s(δ) for a penetration δ = z_bed − z > 0.

    Both terms are rounded off over ``smoothing`` (δ_s) so that Newton does not cycle between contact
    states: the damping is phased in by the C¹ step s(δ) = 3u² − 2u³, u = min(δ/δ_s, 1), and the
    spring is the C¹ blend k (δ + δ_s/2)²/(2δ_s) for |δ| < δ_s/2 (exactly k δ deeper than δ_s/2).
    """
    pen = z_bed - z
    h = 0.5 * smoothing
    if pen <= -h or (smoothing == 0.0 and pen <= 0.0):
        return
    if pen < h:
        d = pen + h
        fk = k * d * d / (2.0 * smoothing)
        dk = k * d / smoothing
    else:
        fk = k * pen
        dk = k
    if pen <= 0.0:
        s = 0.0
        ds = 0.0
    elif smoothing > 0.0 and pen < smoothing:
        u = pen / smoothing
        s = u * u * (3.0 - 2.0 * u)
        ds = 6.0 * u * (1.0 - u) / smoothing
    else:
        s = 1.0
        ds = 0.0
    fz = fk - c * vz * s
    f_phi[2] -= dm * fz
    # ∂(−f_z)/∂z = k'(δ) − c ż s'(δ),  ∂(−f_z)/∂ż = c s
    G_pp[2, 2] += dm * (cK * (dk - c * vz * ds) + cC * c * s)


@njit(cache=True, inline="always", error_model="numpy")
def current_at(z, cur_z, cur_u, U, dU):
    """Steady current U(z) and dU/dz, linear between table rows and constant outside."""
    n = cur_z.size
    if n == 1 or z <= cur_z[0]:
        for c in range(3):
            U[c] = cur_u[0, c]
            dU[c] = 0.0
        return
    if z >= cur_z[n - 1]:
        for c in range(3):
            U[c] = cur_u[n - 1, c]
            dU[c] = 0.0
        return
    k = 0
    while cur_z[k + 1] < z:
        k += 1
    h = cur_z[k + 1] - cur_z[k]
    w = (z - cur_z[k]) / h
    for c in range(3):
        U[c] = (1.0 - w) * cur_u[k, c] + w * cur_u[k + 1, c]
        dU[c] = (cur_u[k + 1, c] - cur_u[k, c]) / h


@njit(cache=True, inline="always", error_model="numpy")
def drag(vq, U, dU, t, lam, jn, J, c_n, c_t, stretched, dm, cK, cC, f_phi, G_pp, G_px, vr, w, f, Dvr, Dw, dfdt):
    """Morison drag against the relative velocity v_r = U − u̇ (Eqs. 22–26), normal and tangential.

    f = c_n |v_rn| v_rn + c_t |v_rt| v_rt per unit deformed length when ``stretched`` (MoorDyn's choice:
    drag on the stretched segment), else per unit reference length (the paper's weak form).
    ``vr, w, f`` (3,) and ``Dvr, Dw, dfdt`` (3, 3) are scratch arrays.
    """
    for c in range(3):
        vr[c] = U[c] - vq[c]
    s = vr[0] * t[0] + vr[1] * t[1] + vr[2] * t[2]
    for c in range(3):
        w[c] = vr[c] - s * t[c]
    wn = np.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2])
    abs_s = abs(s)
    for c in range(3):
        f[c] = c_n * wn * w[c] + c_t * abs_s * s * t[c]
    L = lam if stretched else 1.0
    meas = dm * L
    for c in range(3):
        f_phi[c] -= meas * f[c]
    if cK == 0.0 and cC == 0.0:
        return
    # df/dv_r: normal c_n(|w| P + w wᵀ/|w|), tangential 2 c_t |s| t tᵀ  (P = I − t tᵀ)
    for c in range(3):
        for d in range(3):
            delta = 1.0 if c == d else 0.0
            ww = w[c] * w[d] / wn if wn > 0.0 else 0.0
            Dw[c, d] = c_n * (wn * delta + ww)
            Dvr[c, d] = c_n * (wn * (delta - t[c] * t[d]) + ww) + 2.0 * c_t * abs_s * t[c] * t[d]
    # residual −f(v_r), v_r = U(z) − v: ∂R/∂v = +Dvr ; ∂R/∂z = −Dvr dU/dz
    for c in range(3):
        for d in range(3):
            G_pp[c, d] += cC * meas * Dvr[c, d]
        G_pp[c, 2] -= cK * meas * (Dvr[c, 0] * dU[0] + Dvr[c, 1] * dU[1] + Dvr[c, 2] * dU[2])
    if cK == 0.0:
        return
    # through the tangent: df/dt = −Dw (t v_rᵀ + s I) + c_t(2|s| t v_rᵀ + |s| s I), dt/dj = P/|j|
    for c in range(3):
        for d in range(3):
            delta = 1.0 if c == d else 0.0
            acc = 0.0
            for k in range(3):
                delta_kd = 1.0 if k == d else 0.0
                acc += Dw[c, k] * (t[k] * vr[d] + s * delta_kd)
            dfdt[c, d] = -acc + c_t * (2.0 * abs_s * t[c] * vr[d] + abs_s * s * delta)
    scale = meas / jn
    for c in range(3):
        for d in range(3):
            acc = 0.0
            for k in range(3):
                delta_kd = 1.0 if k == d else 0.0
                acc += dfdt[c, k] * (delta_kd - t[k] * t[d])
            G_px[c, d] -= cK * scale * acc
            if stretched:
                # dΛ/dx_b = ψ_b tᵀ/|J|
                G_px[c, d] -= cK * dm / J * f[c] * t[d]
