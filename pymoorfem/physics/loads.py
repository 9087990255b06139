"""External and inertial loads per unit reference length at one quadrature point (Eqs. 19–26).

Each function adds its contribution to the point's residual and Jacobian pieces, in the split used by
:mod:`pymoorfem.physics.cable`: the residual at node a is φ_a·f_φ + ψ_a·f_ψ and the Jacobian block
(a, b) is ψ_aψ_b·G_ψψ + φ_aφ_b·G_φφ + φ_aψ_b·G_φψ, already combined as c_K·∂/∂x + c_C·∂/∂v + c_M·∂/∂a.
The residual is "inertia + internal − external", so an external force f enters as −f.
Vectors are 3-tuples and matrices row-major 9-tuples (:mod:`pymoorfem.physics.vec3`): each function
returns its contributions (f_φ and the G blocks) rather than writing into arrays.
``dm`` is the reference length measure |J|·dr of the quadrature point [m].

Symbols: m mass per unit reference length [kg/m]; m_n = ρ_w A_d Ca, m_t = ρ_w A_d CaAx added mass per
unit reference length [kg/m]; c_n = ½ρ_w Cd d and c_t = ½ρ_w CdAx π d drag factors [kg/m²]; k, c
seabed stiffness and damping per unit length (MoorDyn's kBot·d [N/m²], cBot·d [N·s/m²]).
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .vec3 import ZERO9, axpy, dot, identity, madd, matvec, mscale, outer, scale

__all__ = ["inertia", "seabed_normal", "seabed_friction", "drag", "current_at"]


@njit(cache=True, inline="always", error_model="numpy")
def inertia(aq, t, jn, m, m_n, m_t, dm, cK, cM):
    """ρ₀A ü plus the added mass m_n (I − t⊗t) + m_t t⊗t acting on the acceleration ``aq`` [m/s²].

    Returns (f_φ, G_φφ, G_φψ)."""
    ta = dot(t, aq)
    dmt = m_t - m_n
    f_phi = axpy(dm * (m + m_n), aq, scale(dm * dmt * ta, t))
    tt = outer(t, t)
    G_pp = mscale(cM * dm, madd(dmt, tt, identity(m + m_n)))
    if dmt == 0.0 or cK == 0.0:
        return f_phi, G_pp, ZERO9
    # ∂/∂t of (t·a) t, projected by (I − t⊗t)/|j|: t_c a_d + (t·a) δ_cd − 2 (t·a) t_c t_d
    S = madd(-2.0 * ta, tt, madd(1.0, outer(t, aq), identity(ta)))
    return f_phi, G_pp, mscale(cK * dm * dmt / jn, S)


@njit(cache=True, inline="always", error_model="numpy")
def seabed_normal(z, vz, z_bed, k, c, smoothing):
    """Seabed normal force per unit reference length (Eq. 21) f_z = k δ − c ż s(δ) for a penetration
    δ = z_bed − z, and its derivatives (f_z, ∂f_z/∂δ, ∂f_z/∂ż) [N/m, N/m², N·s/m²].

    Both terms are rounded off over ``smoothing`` (δ_s) so that Newton does not cycle between contact
    states: the damping is phased in by the C¹ step s(δ) = 3u² − 2u³, u = min(δ/δ_s, 1), and the
    spring is the C¹ blend k (δ + δ_s/2)²/(2δ_s) for |δ| < δ_s/2 (exactly k δ deeper than δ_s/2).
    """
    pen = z_bed - z
    h = 0.5 * smoothing
    if pen <= -h or (smoothing == 0.0 and pen <= 0.0):
        return 0.0, 0.0, 0.0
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
    return fk - c * vz * s, dk - c * vz * ds, -c * s


#: half-width of the C¹ blend between the linear and the saturated friction, relative to saturation
FRICTION_BLEND = 0.02


@njit(cache=True, inline="always", error_model="numpy")
def seabed_friction(vq, fz, dfz_dz, dfz_dvz, mu, a, dm, cK, cC):
    """MoorDyn's seabed friction (saturated damping) per unit reference length, horizontal:
    f = −F v_h/|v_h| with F = min(a |v_h|, μ |f_z|), v_h = (u̇_x, u̇_y, 0) and f_z the seabed normal
    force [N/m]; ``a`` = μ·FricDamp / (MoorDyn's node length) [N·s/m²].

    The kink where the damping meets the saturation is rounded off (C¹) over ±FRICTION_BLEND of it.
    Returns (f_φ, G_φφ)."""
    fmax = mu * abs(fz)
    if fmax <= 0.0 or a <= 0.0:
        return (0.0, 0.0, 0.0), ZERO9
    sgn = 1.0 if fz > 0.0 else -1.0
    sh = np.sqrt(vq[0] * vq[0] + vq[1] * vq[1])
    r = a * sh / fmax
    lo = 1.0 - FRICTION_BLEND
    if r <= lo:  # linear damping: f = −a v_h, smooth through v_h = 0
        f_phi = (dm * a * vq[0], dm * a * vq[1], 0.0)
        G = (cC * dm * a, 0.0, 0.0, 0.0, cC * dm * a, 0.0, 0.0, 0.0, 0.0)
        return f_phi, G
    if r >= 1.0 + FRICTION_BLEND:
        h = 1.0
        dh = 0.0
    else:
        e = r - lo
        h = r - e * e / (4.0 * FRICTION_BLEND)
        dh = 1.0 - e / (2.0 * FRICTION_BLEND)
    F = fmax * h
    dF_ds = a * dh                 # ∂F/∂|v_h|
    dF_dfmax = h - r * dh          # ∂F/∂F_max
    ex = vq[0] / sh
    ey = vq[1] / sh
    f_phi = (dm * F * ex, dm * F * ey, 0.0)   # −(−F ê) per reference length: residual sign
    # ∂(F ê)/∂v_h = F'(s) ê êᵀ + (F/s)(I − ê êᵀ);  through F_max = μ|f_z|: ∂/∂z and ∂/∂ż of f_z
    Fs = F / sh
    gxx = dF_ds * ex * ex + Fs * (1.0 - ex * ex)
    gxy = dF_ds * ex * ey - Fs * ex * ey
    gyy = dF_ds * ey * ey + Fs * (1.0 - ey * ey)
    cz = dF_dfmax * mu * sgn
    G = (cC * dm * gxx, cC * dm * gxy, dm * cz * ex * (cK * dfz_dz + cC * dfz_dvz),
         cC * dm * gxy, cC * dm * gyy, dm * cz * ey * (cK * dfz_dz + cC * dfz_dvz),
         0.0, 0.0, 0.0)
    return f_phi, G


@njit(cache=True, inline="always", error_model="numpy")
def current_at(z, cur_z, cur_u):
    """Steady current U(z) and dU/dz, linear between table rows and constant outside: (U, dU/dz)."""
    n = cur_z.size
    if n == 1 or z <= cur_z[0]:
        return (cur_u[0, 0], cur_u[0, 1], cur_u[0, 2]), (0.0, 0.0, 0.0)
    if z >= cur_z[n - 1]:
        return (cur_u[n - 1, 0], cur_u[n - 1, 1], cur_u[n - 1, 2]), (0.0, 0.0, 0.0)
    k = 0
    while cur_z[k + 1] < z:
        k += 1
    h = cur_z[k + 1] - cur_z[k]
    w = (z - cur_z[k]) / h
    U = ((1.0 - w) * cur_u[k, 0] + w * cur_u[k + 1, 0], (1.0 - w) * cur_u[k, 1] + w * cur_u[k + 1, 1],
         (1.0 - w) * cur_u[k, 2] + w * cur_u[k + 1, 2])
    dU = ((cur_u[k + 1, 0] - cur_u[k, 0]) / h, (cur_u[k + 1, 1] - cur_u[k, 1]) / h,
          (cur_u[k + 1, 2] - cur_u[k, 2]) / h)
    return U, dU


@njit(cache=True, inline="always", error_model="numpy")
def drag(vq, U, dU, t, lam, jn, J, c_n, c_t, stretched, dm, cK, cC):
    """Morison drag against the relative velocity v_r = U − u̇ (Eqs. 22–26), normal and tangential.

    f = c_n |v_rn| v_rn + c_t |v_rt| v_rt per unit deformed length when ``stretched`` (MoorDyn's choice:
    drag on the stretched segment), else per unit reference length (the paper's weak form).
    Returns (f_φ, G_φφ, G_φψ).
    """
    vr = axpy(-1.0, vq, U)
    s = dot(vr, t)
    w = axpy(-s, t, vr)
    wn = np.sqrt(dot(w, w))
    abs_s = abs(s)
    f = axpy(c_n * wn, w, scale(c_t * abs_s * s, t))
    meas = dm * (lam if stretched else 1.0)
    f_phi = scale(-meas, f)
    if cK == 0.0 and cC == 0.0:
        return f_phi, ZERO9, ZERO9
    ww = mscale(1.0 / wn, outer(w, w)) if wn > 0.0 else ZERO9
    tt = outer(t, t)
    Dw = mscale(c_n, madd(1.0, ww, identity(wn)))                      # ∂f/∂w
    Dvr = madd(2.0 * c_t * abs_s, tt, mscale(c_n, madd(1.0, ww, madd(-wn, tt, identity(wn)))))  # ∂f/∂v_r
    # v_r = U(z) − u̇: ∂/∂u̇ = −Dvr, ∂/∂z = Dvr dU/dz (column z)
    DvrdU = matvec(Dvr, dU)
    G_pp = madd(cC * meas, Dvr, mscale(-cK * meas, outer(DvrdU, (0.0, 0.0, 1.0))))
    if cK == 0.0:
        return f_phi, G_pp, ZERO9
    # ∂f/∂t = −(Dw t) ⊗ v_r − s Dw + c_t (2|s| t ⊗ v_r + |s| s I), then projected by (I − t⊗t)/|j|
    dfdt = madd(c_t, madd(2.0 * abs_s, outer(t, vr), identity(abs_s * s)),
                madd(-1.0, outer(matvec(Dw, t), vr), mscale(-s, Dw)))
    proj = madd(-1.0, outer(matvec(dfdt, t), t), dfdt)
    G_px = mscale(-cK * meas / jn, proj)
    if stretched:
        G_px = madd(-cK * dm / J, outer(f, t), G_px)
    return f_phi, G_pp, G_px
