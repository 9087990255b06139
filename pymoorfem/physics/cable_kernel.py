"""The compiled weak form of cables (paper Eqs. 45 and 48): what one quadrature point contributes, and
the assembly of one or several stacked cables into a residual and a banded Jacobian.

At a quadrature point of reference measure dm = |J| dr, the residual of node a is

    R_a += φ_a f_φ + ψ_a f_ψ,     f_ψ = N t dr,     f_φ = (inertia − weight − seabed − drag) dm,

and the Jacobian block (a, b), combined as c_K ∂/∂x + c_C ∂/∂v + c_M ∂/∂a, is
ψ_aψ_b G_ψψ + φ_aφ_b G_φφ + φ_aψ_b G_φψ (:mod:`pymoorfem.physics.loads` defines the terms and their
derivatives, :mod:`pymoorfem.physics.materials` the axial force N(Λ)).

The data the kernels read are grouped in named tuples of arrays (numba compiles them as structures):

``LineMesh``      the stacked discretisation: elements of each line, connectivity, shape values and
                  derivatives, quadrature weights, |J| (:class:`pymoorfem.fem.basis.LineBasis`);
``LineSections``  one record of :data:`SECTION` per line (material, mass, hydrodynamic and seabed
                  coefficients) and the tabulated-EA curves;
``Water``         what the water does at a point: today a steady current profile U(z);
``NodalState``    nodal positions x [m], velocities v [m/s] and accelerations a [m/s²], each (n, 3).

Symbols: φ_a, ψ_a = dφ_a/dr shape functions; j = x' deformed tangent; Λ = |j|/|J| stretch; t = j/|j|.
"""
from typing import NamedTuple

import numpy as np
from numba import njit

from .kinematics import stretch_and_tangent
from .loads import current_at, drag, inertia, seabed_friction, seabed_normal
from .materials import axial_force, strain_energy_density
from .vec3 import ZERO9, axpy, dot, identity, madd, mscale, outer, scale

__all__ = ["Section", "SECTION", "LineMesh", "LineSections", "Water", "NodalState", "assemble_cables", "cable_fields",
           "segment_axial_forces"]

class Section(NamedTuple):
    """What the kernels read of one cable's section, environment and loads (per unit reference length
    unless stated). Stored per cable as a record of :data:`SECTION`; the kernels read a record into this
    tuple of scalars once per cable."""

    law: int                     # MaterialLaw code
    ea: float                    # axial stiffness EA [N]
    ba: float                    # internal damping BA [N·s]
    mass: float                  # structural mass m [kg/m]
    added_mass_normal: float     # ρ_w A_d Ca [kg/m]
    added_mass_axial: float      # ρ_w A_d CaAx [kg/m]
    drag_normal: float           # ½ ρ_w Cd d [kg/m²]
    drag_axial: float            # ½ ρ_w CdAx π d [kg/m²]
    drag_on_stretched: int       # 1: drag per unit stretched length (MoorDyn), 0: per reference length
    seabed_z: float              # seabed plane z [m] (−inf: none)
    seabed_stiffness: float      # kBot·d [N/m²]
    seabed_damping: float        # cBot·d [N·s/m²]
    seabed_smoothing: float      # penetration over which contact is phased in [m]
    friction_coefficient: float  # seabed friction μ [-]
    friction_damping: float      # μ·FricDamp per unit length [N·s/m²]
    body_force_x: float          # constant body force (weight and buoyancy) [N/m]
    body_force_y: float
    body_force_z: float


#: the per-cable record of the :class:`Section` fields
SECTION = np.dtype([(name, np.int64 if kind is int else np.float64) for name, kind in Section.__annotations__.items()],
                   align=True)


@njit(cache=True, inline="always")
def _section(r):
    """A :data:`SECTION` record as a :class:`Section` of scalars (held in registers by the kernels)."""
    return Section(r.law, r.ea, r.ba, r.mass, r.added_mass_normal, r.added_mass_axial, r.drag_normal, r.drag_axial,
                   r.drag_on_stretched, r.seabed_z, r.seabed_stiffness, r.seabed_damping, r.seabed_smoothing,
                   r.friction_coefficient, r.friction_damping, r.body_force_x, r.body_force_y, r.body_force_z)


class LineMesh(NamedTuple):
    """The discretisation of stacked cables: cable k owns elements ``first_element[k]:first_element[k+1]``."""

    first_element: np.ndarray   # (n_cables + 1,) int64
    connectivity: np.ndarray    # (n_elements, p + 1) global node numbers
    phi: np.ndarray             # (n_quad, p + 1) φ_a at the quadrature points
    dphi_dr: np.ndarray         # (n_elements, n_quad, p + 1) ψ_a [1/m]
    weight_r: np.ndarray        # (n_elements, n_quad) quadrature weight × dr/dξ [m]
    J_norm: np.ndarray          # (n_elements, n_quad) |J| [-]


class LineSections(NamedTuple):
    """Per-cable section records and the tabulated-EA curves of all cables, concatenated."""

    properties: np.ndarray      # (n_cables,) records of SECTION
    curve_strain: np.ndarray    # engineering strain [-]
    curve_tension: np.ndarray   # tension [N]
    curve_start: np.ndarray     # (n_cables + 1,) int64: cable k's curve is [curve_start[k]:curve_start[k+1]]


class Water(NamedTuple):
    """The water's velocity field: a steady current profile U(z), linear between rows."""

    current_z: np.ndarray         # (n,) strictly increasing z [m]
    current_velocity: np.ndarray  # (n, 3) [m/s]


class NodalState(NamedTuple):
    """Nodal positions [m], velocities [m/s] and accelerations [m/s²], each (n_nodes, 3)."""

    x: np.ndarray
    v: np.ndarray
    a: np.ndarray


@njit(cache=True, inline="always", error_model="numpy")
def _at_quadrature_point(state, mesh, e, q):
    """x, ẋ, ẍ and the tangents j = x', j̇ at quadrature point q of element e (3-tuples).

    The tangents are summed from differences to the element's first node (Σψ_a = 0), which keeps them
    free of the cancellation of large coordinates."""
    x, v, a = state.x, state.v, state.a
    conn = mesh.connectivity
    first = conn[e, 0]
    x0 = x1 = x2 = v0 = v1 = v2 = a0 = a1 = a2 = 0.0
    j0 = j1 = j2 = jd0 = jd1 = jd2 = 0.0
    for k in range(conn.shape[1]):
        node = conn[e, k]
        ph = mesh.phi[q, k]
        ps = mesh.dphi_dr[e, q, k]
        x0 += ph * x[node, 0]
        x1 += ph * x[node, 1]
        x2 += ph * x[node, 2]
        v0 += ph * v[node, 0]
        v1 += ph * v[node, 1]
        v2 += ph * v[node, 2]
        a0 += ph * a[node, 0]
        a1 += ph * a[node, 1]
        a2 += ph * a[node, 2]
        j0 += ps * (x[node, 0] - x[first, 0])
        j1 += ps * (x[node, 1] - x[first, 1])
        j2 += ps * (x[node, 2] - x[first, 2])
        jd0 += ps * (v[node, 0] - v[first, 0])
        jd1 += ps * (v[node, 1] - v[first, 1])
        jd2 += ps * (v[node, 2] - v[first, 2])
    return (x0, x1, x2), (v0, v1, v2), (a0, a1, a2), (j0, j1, j2), (jd0, jd1, jd2)


@njit(cache=True, inline="always", error_model="numpy")
def axial_force_and_tangent(jd, J, t, jn, lam, sec, cx, cy, w, cK, cC):
    """Axial force N = N(Λ) + BA·Λ̇ of the material law and its internal damping; f_ψ = N t dr (``w``).

    Returns (N, f_ψ, G_ψψ)."""
    N_el, kN = axial_force(sec.law, sec.ea, cx, cy, lam)
    ba = sec.ba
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


@njit(cache=True, inline="always", error_model="numpy")
def _add_blocks(Ke, G, G_ss, G_pp, G_px, mesh, e, q):
    """Ke[a, b] += ψ_aψ_b G_ψψ + φ_aφ_b G_φφ + φ_aψ_b G_φψ at quadrature point q (9 entries per block)."""
    npe = mesh.connectivity.shape[1]
    for i in range(9):
        G[0, i] = G_ss[i]
        G[1, i] = G_pp[i]
        G[2, i] = G_px[i]
    for ka in range(npe):
        pa = mesh.phi[q, ka]
        sa = mesh.dphi_dr[e, q, ka]
        for kb in range(npe):
            pb = mesh.phi[q, kb]
            sb = mesh.dphi_dr[e, q, kb]
            ss = sa * sb
            pp = pa * pb
            px = pa * sb
            for i in range(9):
                Ke[ka, kb, i] += ss * G[0, i] + pp * G[1, i] + px * G[2, i]


@njit(cache=True, inline="always", error_model="numpy")
def _element(state, mesh, e, sec, cx, cy, water, has_current, coefficients, Re, Ke, G):
    """Residual ``Re`` (3·(p+1),) and, with non-zero coefficients, the matrix blocks ``Ke`` of element e:
    at each quadrature point the internal force (Eq. 48) and the loads of Eqs. 19–26."""
    cK, cC, cM = coefficients
    want_matrix = cK != 0.0 or cC != 0.0 or cM != 0.0
    npe = mesh.connectivity.shape[1]
    f_body = (sec.body_force_x, sec.body_force_y, sec.body_force_z)
    has_drag = sec.drag_normal != 0.0 or sec.drag_axial != 0.0
    stretched = sec.drag_on_stretched != 0
    U = (0.0, 0.0, 0.0)
    dU = (0.0, 0.0, 0.0)
    for i in range(3 * npe):
        Re[i] = 0.0
    if want_matrix:
        Ke[:, :, :] = 0.0
    for q in range(mesh.weight_r.shape[1]):
        w = mesh.weight_r[e, q]
        J = mesh.J_norm[e, q]
        dm = w * J
        xq, vq, aq, j, jd = _at_quadrature_point(state, mesh, e, q)
        lam, jn, t = stretch_and_tangent(j, J)
        _, f_psi, G_ss = axial_force_and_tangent(jd, J, t, jn, lam, sec, cx, cy, w, cK, cC)
        f_phi, G_pp, G_px = inertia(aq, t, jn, sec.mass, sec.added_mass_normal, sec.added_mass_axial, dm, cK, cM)
        f_phi = axpy(-dm, f_body, f_phi)                                          # weight, buoyancy (19–20)
        fn, dfn_dpen, dfn_dvz = seabed_normal(xq[2], vq[2], sec.seabed_z, sec.seabed_stiffness,
                                              sec.seabed_damping, sec.seabed_smoothing)   # Eq. 21
        f_phi = (f_phi[0], f_phi[1], f_phi[2] - dm * fn)
        gzz = dm * (cK * dfn_dpen - cC * dfn_dvz)
        if sec.friction_coefficient > 0.0 and fn != 0.0:
            ff, Gf = seabed_friction(vq, fn, -dfn_dpen, dfn_dvz, sec.friction_coefficient, sec.friction_damping,
                                     dm, cK, cC)
            f_phi = axpy(1.0, ff, f_phi)
            if want_matrix:
                G_pp = madd(1.0, Gf, G_pp)
        if has_drag:                                                              # Eqs. 22–26
            if has_current:
                U, dU = current_at(xq[2], water.current_z, water.current_velocity)
            fd, Gd_pp, Gd_px = drag(vq, U, dU, t, lam, jn, J, sec.drag_normal, sec.drag_axial, stretched, dm,
                                    cK, cC)
            f_phi = axpy(1.0, fd, f_phi)
            if want_matrix:
                G_pp = madd(1.0, Gd_pp, G_pp)
                G_px = madd(1.0, Gd_px, G_px)
        for ka in range(npe):
            pa = mesh.phi[q, ka]
            sa = mesh.dphi_dr[e, q, ka]
            Re[3 * ka] += pa * f_phi[0] + sa * f_psi[0]
            Re[3 * ka + 1] += pa * f_phi[1] + sa * f_psi[1]
            Re[3 * ka + 2] += pa * f_phi[2] + sa * f_psi[2]
        if want_matrix:
            G_pp = (G_pp[0], G_pp[1], G_pp[2], G_pp[3], G_pp[4], G_pp[5], G_pp[6], G_pp[7], G_pp[8] + gzz)
            _add_blocks(Ke, G, G_ss, G_pp, G_px, mesh, e, q)


@njit(cache=True, inline="always")
def _scatter(mesh, e, Re, Ke, want_matrix, R, ab, kv):
    """Add element e's residual into R and its matrix (row 3a + c, column 3b + d) into the band ``ab``."""
    npe = mesh.connectivity.shape[1]
    base = 3 * mesh.connectivity[e, 0]
    for i in range(3 * npe):
        R[base + i] += Re[i]
    if want_matrix:
        for kb in range(npe):
            for d in range(3):
                jj = 3 * kb + d
                col = base + jj
                for ka in range(npe):
                    for c in range(3):
                        ab[kv + 3 * ka + c - jj, col] += Ke[ka, kb, 3 * c + d]


@njit(cache=True, inline="always")
def _has_current(water):
    u = water.current_velocity
    return water.current_z.size > 1 or u[0, 0] != 0.0 or u[0, 1] != 0.0 or u[0, 2] != 0.0


@njit(cache=True, error_model="numpy")
def assemble_cables(state, mesh, sections, water, coefficients, R, ab, kl):
    """Residual ``R`` and, when ``coefficients`` = (c_K, c_C, c_M) are not all zero, the combined Jacobian
    c_K ∂R/∂x + c_C ∂R/∂v + c_M ∂R/∂a into the band ``ab`` (kl = ku = ``kl``), of the stacked cables.

    Cables never share a node, so the stacked matrix is block-banded with the bandwidth of one cable."""
    cK, cC, cM = coefficients
    want_matrix = cK != 0.0 or cC != 0.0 or cM != 0.0
    R[:] = 0.0
    if want_matrix:
        ab[:, :] = 0.0
    npe = mesh.connectivity.shape[1]
    Re = np.empty(3 * npe)
    Ke = np.empty((npe, npe, 9))   # Ke[a, b]: the 3×3 block of nodes a, b, row-major
    G = np.empty((3, 9))           # G_ψψ, G_φφ, G_φψ of one quadrature point
    has_current = _has_current(water)
    first = mesh.first_element
    for k in range(first.size - 1):
        sec = _section(sections.properties[k])
        c0, c1 = sections.curve_start[k], sections.curve_start[k + 1]
        cx = sections.curve_strain[c0:c1]
        cy = sections.curve_tension[c0:c1]
        for e in range(first[k], first[k + 1]):
            _element(state, mesh, e, sec, cx, cy, water, has_current, coefficients, Re, Ke, G)
            _scatter(mesh, e, Re, Ke, want_matrix, R, ab, 2 * kl)


@njit(cache=True, error_model="numpy")
def cable_fields(state, mesh, sections, out):
    """Per quadrature point of one cable: out[e, q] = (Λ, N, W, kinetic energy density, x, y, z)
    [-, N, J/m, J/m, m, m, m]."""
    sec = _section(sections.properties[0])
    cx = sections.curve_strain
    cy = sections.curve_tension
    for e in range(mesh.weight_r.shape[0]):
        for q in range(mesh.weight_r.shape[1]):
            J = mesh.J_norm[e, q]
            xq, vq, _, j, jd = _at_quadrature_point(state, mesh, e, q)
            lam, jn, t = stretch_and_tangent(j, J)
            N, _, _ = axial_force_and_tangent(jd, J, t, jn, lam, sec, cx, cy, 1.0, 0.0, 0.0)
            out[e, q, 0] = lam
            out[e, q, 1] = N
            out[e, q, 2] = strain_energy_density(sec.law, sec.ea, cx, cy, lam)
            out[e, q, 3] = 0.5 * sec.mass * dot(vq, vq)
            out[e, q, 4] = xq[0]
            out[e, q, 5] = xq[1]
            out[e, q, 6] = xq[2]


@njit(cache=True, error_model="numpy")
def segment_axial_forces(state, mesh, sections, elements_per_segment, out):
    """out[s] = the mean of the axial force N t over the quadrature points (weights in r) of the k elements
    s·k … s·k + k − 1 of one cable [N]: a MoorDyn segment's tension vector, material law plus damping."""
    sec = _section(sections.properties[0])
    cx = sections.curve_strain
    cy = sections.curve_tension
    k = elements_per_segment
    for seg in range(mesh.weight_r.shape[0] // k):
        f = (0.0, 0.0, 0.0)
        wsum = 0.0
        for e in range(seg * k, seg * k + k):
            for q in range(mesh.weight_r.shape[1]):
                J = mesh.J_norm[e, q]
                _, _, _, j, jd = _at_quadrature_point(state, mesh, e, q)
                lam, jn, t = stretch_and_tangent(j, J)
                w = mesh.weight_r[e, q]
                _, f_psi, _ = axial_force_and_tangent(jd, J, t, jn, lam, sec, cx, cy, w, 0.0, 0.0)
                f = axpy(1.0, f_psi, f)
                wsum += w
        out[seg, 0] = f[0] / wsum
        out[seg, 1] = f[1] / wsum
        out[seg, 2] = f[2] / wsum
