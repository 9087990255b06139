"""MoorDyn's per-node line quantities, evaluated on the finite-element state.

MoorDyn is a lumped-mass model: each of its nodes 0…N carries half of each neighbouring segment, and
its getters (``GetLineNodeWeight``, ``…SeabedForce``, ``…Drag``, ``…M``, ``…Force``) report the loads of
those half-segments. The finite-element model has no such lumps (its loads are integrals against the
shape functions), so these are MoorDyn's definitions applied to the positions and velocities of the
finite-element vertices that are MoorDyn's nodes:

* node length l_i: half the unstretched length of each adjacent segment (L/N inside, L/2N at the ends);
  stretched length λ_i: half of each adjacent chord |r_{i±1} − r_i|;
* node tangent q_i: the mean of the adjacent chords' directions (the chord itself at the ends);
* weight and buoyancy W_i = −(m − ρ_w A) g l_i e_z (fully submerged nodes);
* seabed B_i = (k_b δ − c_b ż) d l_i e_z for a penetration δ = b(x, y) − z > 0 (no smoothing; b the flat or
  3-D seabed, MoorDyn-C's vertical contact), plus the friction −min(μ·FricDamp·|v_h|, μ|B_z|) v_h/|v_h|;
* drag D_i = ½ρ_w Cd d λ_i |v_n| v_n + ½ρ_w CdAx π d λ_i |v_t| v_t, v = U − ṙ split along q_i, U the
  water's velocity at the node;
* Froude–Krylov (with added mass on the water's acceleration a_f) ρ_w A l_i [(1 + Ca)(I − q qᵀ)
  + (1 + CaAx) q qᵀ] a_f;
* mass M_i = m l_i I + ρ_w A l_i [Ca (I − q qᵀ) + CaAx q qᵀ];
* net force: at the ends the line's force on its end point (its support reaction, what MoorDyn's end
  node transmits), inside M_i a_i (a static line: zero);
* bending (``GetLineNodeBendStiff``): at an inside node of curvature k_i = 4 sin(θ_i/2)/(λ_{i−1} + λ_i) (θ_i
  the angle between the chords q_{i−1}, q_i of stretched lengths λ), with p = q_{i−1} × q̂_i (q̂_i the
  direction from node i−1 to node i+1), the pair of forces of magnitude EI k_i/λ_{i−1} along q_{i−1} × p on
  node i−1 and EI k_i/λ_i along q_i × p on node i+1 (unit directions, as MoorDyn scales them: the moment over
  the lever arm), balanced on node i (MoorDyn's lumped bending; pinned ends carry no term of their own);
  with an EI table the moment EI k_i is the table's M(k_i), as MoorDyn's ``getNonlinearEI`` makes it.

Symbols: m mass per unit unstretched length [kg/m], A = π d²/4 [m²], d diameter [m], g [m/s²],
ρ_w water density [kg/m³], k_b [Pa/m], c_b [Pa·s/m] MoorDyn's kBot, cBot.
"""
from __future__ import annotations

import numpy as np

__all__ = ["node_lengths", "node_tangents", "node_weights", "node_seabed_forces", "node_drag",
           "node_froude_krylov", "node_masses", "end_node_mass", "node_bending_forces"]


def node_lengths(length: float, n_segments: int) -> np.ndarray:
    """Unstretched length carried by each of the N+1 nodes [m]."""
    l = np.full(n_segments + 1, length / n_segments)
    l[[0, -1]] *= 0.5
    return l


def _stretched_lengths(pos: np.ndarray) -> np.ndarray:
    chords = np.linalg.norm(np.diff(pos, axis=0), axis=1)
    lam = np.zeros(pos.shape[0])
    lam[:-1] += 0.5 * chords
    lam[1:] += 0.5 * chords
    return lam


def node_tangents(pos: np.ndarray) -> np.ndarray:
    """Unit tangents at the nodes (N+1, 3): the mean direction of the adjacent chords."""
    chords = np.diff(pos, axis=0)
    chords /= np.linalg.norm(chords, axis=1)[:, None]
    q = np.empty_like(pos)
    q[0] = chords[0]
    q[-1] = chords[-1]
    q[1:-1] = chords[:-1] + chords[1:]
    return q / np.linalg.norm(q, axis=1)[:, None]


def node_weights(section, environment, length: float, n_segments: int) -> np.ndarray:
    """Weight plus buoyancy of each node [N], (N+1, 3)."""
    w = section.submerged_weight(environment.gravity, environment.water_density)
    out = np.zeros((n_segments + 1, 3))
    out[:, 2] = -w * node_lengths(length, n_segments)
    return out


def node_seabed_forces(section, environment, length: float, pos: np.ndarray, vel: np.ndarray) -> np.ndarray:
    """Seabed contact force on each node [N], (N+1, 3)."""
    l = node_lengths(length, pos.shape[0] - 1)
    bed = environment.seabed_z if environment.seafloor is None else environment.seafloor.z_at(pos[:, 0], pos[:, 1])
    pen = bed - pos[:, 2]
    out = np.zeros_like(pos)
    touching = pen > 0
    d = section.diameter
    out[touching, 2] = (environment.seabed_stiffness * pen[touching]
                        - environment.seabed_damping * vel[touching, 2]) * d * l[touching]
    mu = environment.seabed_friction
    if mu > 0:
        vh = np.linalg.norm(vel[:, :2], axis=1)
        moving = touching & (vh > 0)
        F = np.minimum(mu * environment.seabed_friction_damping * vh, mu * np.abs(out[:, 2]))
        out[moving, :2] = -(F[moving] / vh[moving])[:, None] * vel[moving, :2]
    return out


def node_drag(section, environment, pos: np.ndarray, vel: np.ndarray, water_velocity: np.ndarray) -> np.ndarray:
    """Morison drag on each node [N], (N+1, 3), against the water's velocity at the node (N+1, 3) [m/s]."""
    q = node_tangents(pos)
    lam = _stretched_lengths(pos)
    vr = water_velocity - vel
    vt = np.einsum("ij,ij->i", vr, q)[:, None] * q
    vn = vr - vt
    rho, d = environment.water_density, section.diameter
    cn = 0.5 * rho * section.cd * d * lam
    ct = 0.5 * rho * section.cdax * np.pi * d * lam
    return (cn * np.linalg.norm(vn, axis=1))[:, None] * vn + (ct * np.linalg.norm(vt, axis=1))[:, None] * vt


def node_froude_krylov(section, environment, length: float, pos: np.ndarray, water_acceleration) -> np.ndarray:
    """MoorDyn's Froude–Krylov force of each node [N], (N+1, 3), for the water's acceleration (N+1, 3)."""
    l = node_lengths(length, pos.shape[0] - 1)
    q = node_tangents(pos)
    along = np.einsum("ij,ij->i", water_acceleration, q)[:, None] * q
    va = environment.water_density * section.displaced_area * l
    return va[:, None] * ((1.0 + section.ca) * (water_acceleration - along) + (1.0 + section.caax) * along)


def node_masses(section, environment, length: float, pos: np.ndarray) -> np.ndarray:
    """Mass plus added mass of each node [kg], (N+1, 3, 3)."""
    l = node_lengths(length, pos.shape[0] - 1)
    q = node_tangents(pos)
    qq = np.einsum("ni,nj->nij", q, q)
    eye = np.eye(3)[None]
    va = environment.water_density * section.displaced_area * l
    return (section.mass_per_length * l)[:, None, None] * eye \
        + va[:, None, None] * (section.ca * (eye - qq) + section.caax * qq)


def end_node_mass(section, environment, length: float, n_segments: int) -> float:
    """The mass of an end node that MoorDyn's GetFASTtens takes off the vertical end tensions (as
    M_node·g): (m + ρ_w A Ca)·L/(2N) [kg]."""
    return (section.mass_per_length + environment.water_density * section.displaced_area * section.ca) \
        * node_lengths(length, n_segments)[0]


def _unit(v: np.ndarray) -> np.ndarray:
    """v/|v|, or v itself when it is zero (a straight node: no bending plane)."""
    n = float(np.linalg.norm(v))
    return v / n if n > 0.0 else v


def node_bending_forces(pos: np.ndarray, ei: float, curve=None) -> np.ndarray:
    """MoorDyn's lumped bending forces of nodes 0…N with pinned ends [N], (N+1, 3) (zero when EI = 0); with
    an EI table ``curve`` (:class:`~pymoorfem.physics.bending.BendingCurve`) the moment EI k_i is its M(k_i)."""
    out = np.zeros_like(pos)
    if ei == 0.0 or pos.shape[0] < 3:
        return out
    chords = np.diff(pos, axis=0)
    lam = np.linalg.norm(chords, axis=1)
    q = chords / lam[:, None]
    across = pos[2:] - pos[:-2]
    tangent = np.zeros_like(pos)
    tangent[1:-1] = across / np.linalg.norm(across, axis=1)[:, None]
    for i in range(1, pos.shape[0] - 1):
        cos = min(float(q[i - 1] @ q[i]), 1.0)
        k = 4.0 / (lam[i - 1] + lam[i]) * np.sqrt(0.5 * (1.0 - cos))
        p = np.cross(q[i - 1], tangent[i])
        moment = ei * k if curve is None else float(curve.moment_at(k))
        before = moment / lam[i - 1] * _unit(np.cross(q[i - 1], p))
        after = moment / lam[i] * _unit(np.cross(q[i], p))
        out[i - 1] += before
        out[i + 1] += after
        out[i] -= before + after
    return out
