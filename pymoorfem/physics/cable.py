"""The weak form of a cable (paper Eqs. 45 and 48) in 3-D: residual and consistent Jacobian.

With nodal positions x_a (x = X + u, so the unknowns are displacements shifted by the fixed reference
positions), the discrete residual at node a is

    R_a = ∫ φ_a (ρ₀A + added mass) ü |J| dr                      inertia
        + ∫ ψ_a N t dr                                            internal: (∇_r w·Qᵀ) : K |J| dr
        − ∫ φ_a (B + b_bed + b_drag) |J| dr                       external (Eqs. 19–26)

where N = N(Λ) + BA·Λ̇ is the axial force of the material law (K = F·S has magnitude N per unit
reference area·A). With Q = J/|J|² and K = (N/A)(j/|j|) ⊗ T, the contraction (ψ_a ⊗ Q) : K |J|
reduces to ψ_a N t, which is the term coded here. The Jacobian is returned combined as
c_K ∂R/∂x + c_C ∂R/∂v + c_M ∂R/∂a in banded storage, which is what Newton needs for a static solve
(c_K = 1) and for a generalised-α step.

Symbols: φ_a, ψ_a = dφ_a/dr shape functions; j = x' deformed tangent; Λ = |j|/|J| stretch; t = j/|j|.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from ..fem.banded import band_zeros
from ..fem.basis import LineBasis
from .environment import Environment
from .kinematics import stretch_and_tangent
from .loads import current_at, drag, inertia, seabed_friction, seabed_normal
from .materials import axial_force, strain_energy_density
from .section import LineSection
from .vec3 import ZERO9, axpy, dot, identity, madd, mscale, outer, scale

__all__ = ["Cable", "CableStack", "assemble_cables"]

# layout of the packed parameter vector handed to the compiled kernels
P_EA, P_BA, P_LAW, P_M, P_MN, P_MT, P_CN, P_CT, P_STRETCHED, P_ZBED, P_KBED, P_CBED, P_SMOOTH, P_FB = range(14)
P_FMU, P_FLIN = P_FB + 3, P_FB + 4   # seabed friction: μ, and its linear damping a [N·s/m²]
N_PAR = P_FLIN + 1


@njit(cache=True, inline="always", error_model="numpy")
def internal_force(jd, J, t, jn, lam, law, ea, ba, cx, cy, w, cK, cC):
    """Axial force N t of the material law plus internal damping BA·Λ̇, weighted by dr (``w``).

    Returns (N, f_ψ, G_ψψ)."""
    N_el, kN = axial_force(law, ea, cx, cy, lam)
    tjd = dot(t, jd)
    N = N_el + ba * tjd / J
    f_psi = scale(w * N, t)
    if cK == 0.0 and cC == 0.0:
        return N, f_psi, ZERO9
    # ∂(N t)/∂j = (kN/|J|) t tᵀ + (N/|j|)(I − t tᵀ) + (BA/(|j||J|)) t ⊗ (I − t tᵀ) j̇ ;  ∂/∂j̇ = (BA/|J|) t tᵀ
    pjd = axpy(-tjd, t, jd)
    tt = outer(t, t)
    G = madd(cK * kN / J - cK * N / jn + cC * ba / J, tt, identity(cK * N / jn))
    G = madd(cK * ba / (jn * J), outer(t, pjd), G)
    return N, f_psi, mscale(w, G)


@njit(cache=True, error_model="numpy")
def assemble_cables(x, v, a, line_elements, conn, phi, dphi, wr, Jn, par, cx_all, cy_all, curve_offsets,
                    cur_z, cur_u, cK, cC, cM, want_matrix, R, ab, kl, ku):
    """Residual ``R`` and, if ``want_matrix``, the combined Jacobian in ``ab`` (band) of one or several
    cables whose unknowns are stacked: cable k owns the elements line_elements[k]:line_elements[k+1]
    (``conn`` holds global node numbers), the parameters ``par[k]`` and the curve
    ``cx_all/cy_all[curve_offsets[k]:curve_offsets[k+1]]``. Cables never share a node, so the stacked
    matrix is block-banded with the bandwidth of one cable."""
    R[:] = 0.0
    if want_matrix:
        ab[:, :] = 0.0
    else:  # the residual alone: skip every derivative
        cK = 0.0
        cC = 0.0
        cM = 0.0
    has_current = cur_z.size > 1 or cur_u[0, 0] != 0.0 or cur_u[0, 1] != 0.0 or cur_u[0, 2] != 0.0
    nle = 3 * conn.shape[1]
    Re = np.empty(nle)
    Ke = np.empty((conn.shape[1], conn.shape[1], 9))  # Ke[a, b]: the 3×3 block of nodes a, b, row-major
    G = np.empty((3, 9))       # G_ψψ, G_φφ, G_φψ of one quadrature point
    for line in range(line_elements.size - 1):
        c0, c1 = curve_offsets[line], curve_offsets[line + 1]
        _assemble_line(x, v, a, line_elements[line], line_elements[line + 1], conn, phi, dphi, wr, Jn,
                       par[line], cx_all[c0:c1], cy_all[c0:c1], cur_z, cur_u, has_current,
                       cK, cC, cM, want_matrix, R, ab, kl + ku, Re, Ke, G)


@njit(cache=True, error_model="numpy")
def _assemble_line(x, v, a, e0, e1, conn, phi, dphi, wr, Jn, par, cx, cy, cur_z, cur_u, has_current,
                   cK, cC, cM, want_matrix, R, ab, kv, Re, Ke, G):
    """Elements e0…e1 of one cable (Eq. 48 at every quadrature point, scattered into R and ab)."""
    nq = wr.shape[1]
    npe = conn.shape[1]
    nle = 3 * npe
    law = int(par[P_LAW])
    ea = par[P_EA]
    ba = par[P_BA]
    m = par[P_M]
    m_n = par[P_MN]
    m_t = par[P_MT]
    c_n = par[P_CN]
    c_t = par[P_CT]
    stretched = par[P_STRETCHED] != 0.0
    z_bed = par[P_ZBED]
    k_bed = par[P_KBED]
    c_bed = par[P_CBED]
    smooth = par[P_SMOOTH]
    mu_bed = par[P_FMU]
    a_bed = par[P_FLIN]
    f_body = (par[P_FB], par[P_FB + 1], par[P_FB + 2])
    has_drag = c_n != 0.0 or c_t != 0.0
    U = (0.0, 0.0, 0.0)
    dU = (0.0, 0.0, 0.0)
    for e in range(e0, e1):
        for i in range(nle):
            Re[i] = 0.0
        if want_matrix:
            Ke[:, :, :] = 0.0
        first = conn[e, 0]
        for q in range(nq):
            w = wr[e, q]
            J = Jn[e, q]
            dm = w * J
            x0 = x1 = x2 = v0 = v1 = v2 = a0 = a1 = a2 = 0.0
            j0 = j1 = j2 = jd0 = jd1 = jd2 = 0.0
            for k in range(npe):
                node = conn[e, k]
                ph = phi[q, k]
                ps = dphi[e, q, k]
                x0 += ph * x[node, 0]
                x1 += ph * x[node, 1]
                x2 += ph * x[node, 2]
                v0 += ph * v[node, 0]
                v1 += ph * v[node, 1]
                v2 += ph * v[node, 2]
                a0 += ph * a[node, 0]
                a1 += ph * a[node, 1]
                a2 += ph * a[node, 2]
                # differences within the element keep x' free of cancellation (Σψ_a = 0)
                j0 += ps * (x[node, 0] - x[first, 0])
                j1 += ps * (x[node, 1] - x[first, 1])
                j2 += ps * (x[node, 2] - x[first, 2])
                jd0 += ps * (v[node, 0] - v[first, 0])
                jd1 += ps * (v[node, 1] - v[first, 1])
                jd2 += ps * (v[node, 2] - v[first, 2])
            vq = (v0, v1, v2)
            lam, jn, t = stretch_and_tangent((j0, j1, j2), J)
            _, f_psi, G_ss = internal_force((jd0, jd1, jd2), J, t, jn, lam, law, ea, ba, cx, cy, w, cK, cC)
            f_phi, G_pp, G_px = inertia((a0, a1, a2), t, jn, m, m_n, m_t, dm, cK, cM)
            f_phi = axpy(-dm, f_body, f_phi)                           # weight and buoyancy (Eqs. 19–20)
            fn, dfn_dpen, dfn_dvz = seabed_normal(x2, v2, z_bed, k_bed, c_bed, smooth)   # Eq. 21
            f_phi = (f_phi[0], f_phi[1], f_phi[2] - dm * fn)
            gzz = dm * (cK * dfn_dpen - cC * dfn_dvz)
            if mu_bed > 0.0 and fn != 0.0:
                ff, Gf = seabed_friction(vq, fn, -dfn_dpen, dfn_dvz, mu_bed, a_bed, dm, cK, cC)
                f_phi = axpy(1.0, ff, f_phi)
                if want_matrix:
                    G_pp = madd(1.0, Gf, G_pp)
            if has_drag:
                if has_current:
                    U, dU = current_at(x2, cur_z, cur_u)
                fd, Gd_pp, Gd_px = drag(vq, U, dU, t, lam, jn, J, c_n, c_t, stretched, dm, cK, cC)
                f_phi = axpy(1.0, fd, f_phi)
                if want_matrix:
                    G_pp = madd(1.0, Gd_pp, G_pp)
                    G_px = madd(1.0, Gd_px, G_px)
            for ka in range(npe):
                pa = phi[q, ka]
                sa = dphi[e, q, ka]
                Re[3 * ka] += pa * f_phi[0] + sa * f_psi[0]
                Re[3 * ka + 1] += pa * f_phi[1] + sa * f_psi[1]
                Re[3 * ka + 2] += pa * f_phi[2] + sa * f_psi[2]
            if want_matrix:
                for i in range(9):
                    G[0, i] = G_ss[i]
                    G[1, i] = G_pp[i]
                    G[2, i] = G_px[i]
                G[1, 8] += gzz
                # block (a, b) of the element matrix: ψ_aψ_b G_ψψ + φ_aφ_b G_φφ + φ_aψ_b G_φψ, as 9 entries
                for ka in range(npe):
                    pa = phi[q, ka]
                    sa = dphi[e, q, ka]
                    for kb in range(npe):
                        pb = phi[q, kb]
                        sb = dphi[e, q, kb]
                        ss = sa * sb
                        pp = pa * pb
                        px = pa * sb
                        for i in range(9):
                            Ke[ka, kb, i] += ss * G[0, i] + pp * G[1, i] + px * G[2, i]
        # scatter the element's residual and matrix (row 3a + c, column 3b + d) into the band
        base = 3 * conn[e, 0]
        for i in range(nle):
            R[base + i] += Re[i]
        if want_matrix:
            for kb in range(npe):
                for d in range(3):
                    jj = 3 * kb + d
                    col = base + jj
                    for ka in range(npe):
                        for c in range(3):
                            ab[kv + 3 * ka + c - jj, col] += Ke[ka, kb, 3 * c + d]


@njit(cache=True, error_model="numpy")
def cable_fields(x, v, conn, phi, dphi, wr, Jn, par, cx, cy, out):
    """Per quadrature point: out[e, q] = (Λ, N, W, kinetic energy density, x, y, z) [-, N, J/m, J/m, m…]."""
    ne, nq = wr.shape
    npe = conn.shape[1]
    law = int(par[P_LAW])
    for e in range(ne):
        first = conn[e, 0]
        for q in range(nq):
            J = Jn[e, q]
            j = [0.0, 0.0, 0.0]
            jd = [0.0, 0.0, 0.0]
            vq = [0.0, 0.0, 0.0]
            xq = [0.0, 0.0, 0.0]
            for k in range(npe):
                node = conn[e, k]
                for c in range(3):
                    j[c] += dphi[e, q, k] * (x[node, c] - x[first, c])
                    jd[c] += dphi[e, q, k] * (v[node, c] - v[first, c])
                    vq[c] += phi[q, k] * v[node, c]
                    xq[c] += phi[q, k] * x[node, c]
            lam, jn, t = stretch_and_tangent((j[0], j[1], j[2]), J)
            N_el, _ = axial_force(law, par[P_EA], cx, cy, lam)
            lam_dot = (t[0] * jd[0] + t[1] * jd[1] + t[2] * jd[2]) / J
            out[e, q, 0] = lam
            out[e, q, 1] = N_el + par[P_BA] * lam_dot
            out[e, q, 2] = strain_energy_density(law, par[P_EA], cx, cy, lam)
            out[e, q, 3] = 0.5 * par[P_M] * (vq[0] ** 2 + vq[1] ** 2 + vq[2] ** 2)
            out[e, q, 4] = xq[0]
            out[e, q, 5] = xq[1]
            out[e, q, 6] = xq[2]


@njit(cache=True, error_model="numpy")
def segment_axial_forces(x, v, conn, dphi, wr, Jn, par, cx, cy, k, out):
    """out[s] = the mean of the axial force N t over the quadrature points (weights in r) of the k
    elements s·k … s·k + k − 1 [N]: a segment's tension vector, material law plus damping BA·Λ̇."""
    ne, nq = wr.shape
    npe = conn.shape[1]
    law = int(par[P_LAW])
    ea = par[P_EA]
    ba = par[P_BA]
    for seg in range(ne // k):
        f0 = f1 = f2 = wsum = 0.0
        for e in range(seg * k, seg * k + k):
            first = conn[e, 0]
            for q in range(nq):
                j0 = j1 = j2 = d0 = d1 = d2 = 0.0
                for a in range(npe):
                    node = conn[e, a]
                    ps = dphi[e, q, a]
                    j0 += ps * (x[node, 0] - x[first, 0])
                    j1 += ps * (x[node, 1] - x[first, 1])
                    j2 += ps * (x[node, 2] - x[first, 2])
                    d0 += ps * (v[node, 0] - v[first, 0])
                    d1 += ps * (v[node, 1] - v[first, 1])
                    d2 += ps * (v[node, 2] - v[first, 2])
                J = Jn[e, q]
                lam, jn, t = stretch_and_tangent((j0, j1, j2), J)
                N_el, _ = axial_force(law, ea, cx, cy, lam)
                N = N_el + ba * dot(t, (d0, d1, d2)) / J
                w = wr[e, q]
                wsum += w
                f0 += w * N * t[0]
                f1 += w * N * t[1]
                f2 += w * N * t[2]
        out[seg, 0] = f0 / wsum
        out[seg, 1] = f1 / wsum
        out[seg, 2] = f2 / wsum


@dataclass(frozen=True, eq=False)
class Cable:
    """A discretised cable: basis (mesh, element, reference curve) + section + environment + loads.

    It knows nothing of its ends or of a solver: it maps nodal positions, velocities and accelerations
    to the residual "inertia + internal − external" and its Jacobian.

    Parameters
    ----------
    basis : LineBasis
    section : LineSection
    environment : Environment
    body_force : array (3,) or None
        Force per unit reference length [N/m]; by default the submerged weight −(m − ρ_w A_d) g ẑ.
    drag_on_stretched_length : bool
        Drag per unit stretched length (MoorDyn, default) or per unit reference length (the paper).
    friction_length : float or None
        The length [m] over which MoorDyn's seabed-friction damping μ·FricDamp (a force per node
        and m/s) is spread: MoorDyn's segment length L/N; by default the element length.
    """

    basis: LineBasis
    section: LineSection
    environment: Environment
    body_force: np.ndarray | None = None
    drag_on_stretched_length: bool = True
    friction_length: float | None = None

    def __post_init__(self):
        sec, env = self.section, self.environment
        par = np.zeros(N_PAR)
        par[P_EA] = sec.material.ea
        par[P_BA] = sec.material.ba
        par[P_LAW] = int(sec.material.law)
        par[P_M] = sec.mass_per_length
        Ad = sec.displaced_area
        par[P_MN] = env.water_density * Ad * sec.ca
        par[P_MT] = env.water_density * Ad * sec.caax
        par[P_CN] = 0.5 * env.water_density * sec.cd * sec.diameter
        par[P_CT] = 0.5 * env.water_density * sec.cdax * np.pi * sec.diameter
        par[P_STRETCHED] = 1.0 if self.drag_on_stretched_length else 0.0
        par[P_ZBED] = env.seabed_z if np.isfinite(env.depth) else -np.inf
        par[P_KBED] = env.seabed_stiffness * sec.diameter
        par[P_CBED] = env.seabed_damping * sec.diameter
        par[P_SMOOTH] = env.seabed_smoothing
        if self.body_force is None:
            fb = np.array([0.0, 0.0, -sec.submerged_weight(env.gravity, env.water_density)])
        else:
            fb = np.asarray(self.body_force, dtype=float).reshape(3)
        par[P_FB:P_FB + 3] = fb
        if env.seabed_friction > 0:
            length = self.friction_length
            if length is None:
                mesh = self.basis.mesh
                length = float(np.sum(self.basis.weight_r * self.basis.J_norm)) / mesh.n_elements
            par[P_FMU] = env.seabed_friction
            par[P_FLIN] = env.seabed_friction * env.seabed_friction_damping / length
        object.__setattr__(self, "_par", par)
        object.__setattr__(self, "_cur_z", np.ascontiguousarray(env.current.z))
        object.__setattr__(self, "_cur_u", np.ascontiguousarray(env.current.velocity))
        p = self.basis.mesh.order
        object.__setattr__(self, "bandwidth", 3 * (p + 1) - 1)
        object.__setattr__(self, "_elements", np.array([0, self.basis.mesh.n_elements], dtype=np.int64))
        object.__setattr__(self, "_curves", np.array([0, self.section.material.curve_strain.size], dtype=np.int64))

    # ------------------------------------------------------------------ sizes
    @property
    def n_nodes(self) -> int:
        return self.basis.n_nodes

    @property
    def n_dof(self) -> int:
        return 3 * self.basis.n_nodes

    @property
    def body_force_per_length(self) -> np.ndarray:
        """Constant force per unit reference length [N/m]."""
        return self._par[P_FB:P_FB + 3].copy()

    @property
    def mass_per_reference_length(self) -> float:
        return float(self._par[P_M])

    def new_matrix(self) -> np.ndarray:
        """Zeroed band storage for the Jacobian."""
        return band_zeros(self.n_dof, self.bandwidth, self.bandwidth)

    # ------------------------------------------------------------------ weak form
    def assemble(self, x, v, a, cK=1.0, cC=0.0, cM=0.0, R=None, ab=None, want_matrix=True):
        """Residual and combined Jacobian c_K ∂R/∂x + c_C ∂R/∂v + c_M ∂R/∂a at nodal (x, v, a).

        Parameters
        ----------
        x, v, a : ndarray (n_nodes, 3)
            Nodal positions [m], velocities [m/s], accelerations [m/s²].

        Returns
        -------
        R : ndarray (3·n_nodes,) [N]
        ab : ndarray, band storage (see :mod:`pymoorfem.fem.banded`), or None
        """
        b = self.basis
        if R is None:
            R = np.empty(self.n_dof)
        if ab is None:
            ab = self.new_matrix() if want_matrix else np.zeros((1, 1), order="F")
        mat = self.section.material
        assemble_cables(x, v, a, self._elements, b.connectivity, b.phi, b.dphi_dr, b.weight_r, b.J_norm,
                        self._par[None, :], mat.curve_strain, mat.curve_tension, self._curves,
                        self._cur_z, self._cur_u, float(cK), float(cC), float(cM), bool(want_matrix),
                        R, ab, self.bandwidth, self.bandwidth)
        return R, (ab if want_matrix else None)

    # ------------------------------------------------------------------ post-processing
    def fields(self, x, v=None) -> dict:
        """Fields at the quadrature points: stretch, axial force, energies, positions.

        Returns a dict of arrays of shape (n_elements, n_quad): ``stretch`` Λ [-], ``green_strain`` e [-],
        ``engineering_strain`` ε [-], ``axial_force`` N [N] (material + damping), ``stress`` N/A [Pa],
        ``strain_energy_density`` [J/m], ``kinetic_energy_density`` [J/m] (per unit reference length),
        and ``position`` (…, 3) [m], plus ``weight`` (quadrature measure |J| dr [m]).
        """
        b = self.basis
        if v is None:
            v = np.zeros_like(x)
        out = np.empty(b.weight_r.shape + (7,))
        cable_fields(x, v, b.connectivity, b.phi, b.dphi_dr, b.weight_r, b.J_norm, self._par,
                     self.section.material.curve_strain, self.section.material.curve_tension, out)
        lam = out[..., 0]
        return {
            "stretch": lam,
            "green_strain": 0.5 * (lam * lam - 1.0),
            "engineering_strain": lam - 1.0,
            "axial_force": out[..., 1],
            "stress": out[..., 1] / self.section.structural_area,
            "strain_energy_density": out[..., 2],
            "kinetic_energy_density": out[..., 3],
            "position": out[..., 4:7],
            "weight": b.weight_r * b.J_norm,
        }

    def segment_axial_forces(self, x, v, elements_per_segment: int) -> np.ndarray:
        """The mean axial force vector N t over each group of ``elements_per_segment`` elements [N],
        (n_elements / k, 3): MoorDyn's segment tensions."""
        b = self.basis
        k = int(elements_per_segment)
        out = np.empty((b.mesh.n_elements // k, 3))
        segment_axial_forces(x, v, b.connectivity, b.dphi_dr, b.weight_r, b.J_norm, self._par,
                             self.section.material.curve_strain, self.section.material.curve_tension, k, out)
        return out

    def strain_energy(self, x) -> float:
        """∫ W(Λ) |J| dr [J]."""
        f = self.fields(x)
        return float(np.sum(f["strain_energy_density"] * f["weight"]))

    def kinetic_energy(self, x, v) -> float:
        """½ ∫ ρ₀A |u̇|² |J| dr [J] (structural mass only)."""
        f = self.fields(x, v)
        return float(np.sum(f["kinetic_energy_density"] * f["weight"]))

    def potential_energy(self, x) -> float:
        """Strain energy + potential of the constant body force + seabed spring energy [J]."""
        f = self.fields(x)
        w = f["weight"]
        pos = f["position"]
        e = np.sum(f["strain_energy_density"] * w)
        e -= np.sum((pos @ self._par[P_FB:P_FB + 3]) * w)
        if np.isfinite(self._par[P_ZBED]):
            pen = self._par[P_ZBED] - pos[..., 2]
            h = 0.5 * self._par[P_SMOOTH]
            k = self._par[P_KBED]
            if h > 0:  # the energy of the C¹-blended spring of loads.seabed
                blend = np.where(pen > -h, k * np.clip(pen + h, 0.0, 2 * h) ** 3 / (12.0 * h), 0.0)
                deep = np.where(pen > h, 0.5 * k * (pen * pen - h * h) + 2.0 * k * h * h / 3.0, 0.0)
                e += np.sum(np.where(pen > h, deep, blend) * w)
            else:
                pen = np.where(pen > 0, pen, 0.0)
                e += 0.5 * k * np.sum(pen * pen * w)
        return float(e)

    def deformed_length(self, x) -> float:
        """∫ |j| dr = ∫ Λ |J| dr [m]."""
        f = self.fields(x)
        return float(np.sum(f["stretch"] * f["weight"]))


class CableStack:
    """Several cables whose nodal unknowns are stacked one after the other (a mooring system's lines),
    assembled by one call of the compiled kernel into one residual and one block-banded matrix.

    All cables must share the element order and the quadrature (the same bandwidth) and the
    environment's current.
    """

    def __init__(self, cables):
        cables = list(cables)
        if not cables:
            raise ValueError("a CableStack needs at least one cable")
        first = cables[0]
        for c in cables:
            if c.bandwidth != first.bandwidth or c.basis.n_quad != first.basis.n_quad:
                raise ValueError("the cables of a stack need the same element order and quadrature")
        self.cables = cables
        self.bandwidth = first.bandwidth
        node_offsets = np.cumsum([0] + [c.n_nodes for c in cables])
        self.node_offsets = node_offsets
        self.n_nodes = int(node_offsets[-1])
        self.n_dof = 3 * self.n_nodes
        self._elements = np.cumsum([0] + [c.basis.mesh.n_elements for c in cables]).astype(np.int64)
        self._conn = np.concatenate([c.basis.connectivity + off for c, off in zip(cables, node_offsets)])
        self._phi = first.basis.phi
        self._dphi = np.concatenate([c.basis.dphi_dr for c in cables])
        self._wr = np.concatenate([c.basis.weight_r for c in cables])
        self._Jn = np.concatenate([c.basis.J_norm for c in cables])
        self._par = np.stack([c._par for c in cables])
        self._cx = np.concatenate([c.section.material.curve_strain for c in cables])
        self._cy = np.concatenate([c.section.material.curve_tension for c in cables])
        self._curves = np.cumsum([0] + [c.section.material.curve_strain.size for c in cables]).astype(np.int64)
        self._cur_z, self._cur_u = first._cur_z, first._cur_u
        # the end elements of every cable alone: the residual at an end node only sums its own element,
        # so the end reactions need one or two elements per cable, not all of them
        ends = []
        for k in range(len(cables)):
            e0, e1 = int(self._elements[k]), int(self._elements[k + 1])
            ends.append([e0] if e1 - e0 == 1 else [e0, e1 - 1])
        idx = np.array([e for pair in ends for e in pair], dtype=np.int64)
        self._end_elements = np.cumsum([0] + [len(pair) for pair in ends]).astype(np.int64)
        self._end_conn = np.ascontiguousarray(self._conn[idx])
        self._end_dphi = np.ascontiguousarray(self._dphi[idx])
        self._end_wr = np.ascontiguousarray(self._wr[idx])
        self._end_Jn = np.ascontiguousarray(self._Jn[idx])
        self._no_matrix = np.zeros((1, 1), order="F")

    def new_matrix(self) -> np.ndarray:
        return band_zeros(self.n_dof, self.bandwidth, self.bandwidth)

    def assemble(self, x, v, a, cK=1.0, cC=0.0, cM=0.0, R=None, ab=None, want_matrix=True):
        """As :meth:`Cable.assemble` for the stacked nodal arrays (n_nodes, 3)."""
        if R is None:
            R = np.empty(self.n_dof)
        if ab is None:
            ab = self.new_matrix() if want_matrix else np.zeros((1, 1), order="F")
        assemble_cables(x, v, a, self._elements, self._conn, self._phi, self._dphi, self._wr, self._Jn, self._par,
                        self._cx, self._cy, self._curves, self._cur_z, self._cur_u, float(cK), float(cC),
                        float(cM), bool(want_matrix), R, ab, self.bandwidth, self.bandwidth)
        return R, (ab if want_matrix else None)

    def end_residual(self, x, v, a, R=None):
        """The residual at every cable's end nodes [N] (entries of other nodes are partial sums): the
        kernel over the end elements only, for the end reactions without a full assembly."""
        if R is None:
            R = np.empty(self.n_dof)
        assemble_cables(x, v, a, self._end_elements, self._end_conn, self._phi, self._end_dphi, self._end_wr,
                        self._end_Jn, self._par, self._cx, self._cy, self._curves, self._cur_z, self._cur_u,
                        0.0, 0.0, 0.0, False, R, self._no_matrix, self.bandwidth, self.bandwidth)
        return R
