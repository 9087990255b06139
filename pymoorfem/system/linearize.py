"""The coupled stiffness, damping and mass of a mooring system: its tangent condensed onto the coupled DOFs.

The coupled DOFs x move the prescribed line ends P (a coupled point's ends with it; a coupled body's
attached points rigidly, p = x_ref + R(θ) r); the rest of the system, the free unknowns F (line interiors,
free points), follows. The coupled forces are

    f = Σ_p B_p F_p,   F_p = f₀,p − Σ_(ends k at p) R_k − m_p a_p   (m_p only for a body's points),

with B_p = [I; [arm_p]×] for a point of a body (force, and moment about the body's reference point) and
B_p = I for a coupled point (:meth:`pymoorfem.system.system.System.forces`).

Static condensation (exact, from the consistent tangent of :mod:`pymoorfem.system.jacobian`): with the
free equations kept satisfied, δq_F = Φ δq_P, Φ = −K_FF⁻¹ K_FP, the end residuals change by
S_K δq_P, S_K = K_PP + K_PF Φ (the Schur complement), so

    K_c = −∂f/∂x = Hᵀ S_K J_q − G_geo,   Hᵀ = [B_p(k)]_k,   J_q = ∂q_P/∂x,

where G_geo holds the rotation's geometric terms of the moment rows, ∂arm/∂θ_j × F_p (and the terms of
the attached points' inertia and of the rates of a moving body, zero at rest). The damping and mass are
condensed with the same static modes on both sides (Guyan 1965), Ψ = −K_PF K_FF⁻¹: the held ends
move with their own rates (J_v = ∂q̇_P/∂ẋ: ω × arm for a body, MoorDyn's convention) and the free
unknowns follow the rates of the held ends' positions statically (Φ J_q ẋ), so

    C_c = Hᵀ [(C_PP + Ψ C_FP) J_v + (C_PF + Ψ C_FF) Φ J_q],

which is exactly the first-order term in iω of the condensed dynamic stiffness Z(ω) (:func:`dynamic_stiffness`
gives Z exactly at any frequency); M_c likewise with M (its second-order term when the lines are
undamped). Units: K_c in N/m, N/rad, N·m/m, N·m/rad; C_c in N·s/m …; M_c in kg, kg·m, kg·m².

Platform mode (``platform_reference``): the coupled points are taken as points of one rigid platform
whose reference point is at ``platform_reference`` (MoorDyn-F's platform reference point, the origin in
OpenFAST), so the result is the 6×6 matrix of surge, sway, heave, roll, pitch, yaw about it.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse.linalg as spla

from ..errors import ParameterError
from ..io.model import PointKind
from ..physics.rigid import rotation
from .dofmap import BODY_COMPONENTS, CoupledKind
from .jacobian import system_matrices

__all__ = ["CoupledMatrices", "coupled_matrices", "dynamic_stiffness", "rotation_derivatives", "Condensation"]


def _skew(a) -> np.ndarray:
    """[a]×, so that [a]× b = a × b."""
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def rotation_derivatives(angles) -> np.ndarray:
    """∂R/∂θ_j (3, 3, 3) of R = Rx(roll) Ry(pitch) Rz(yaw) (:func:`pymoorfem.physics.rigid.rotation`)."""
    r, p, y = angles
    cr, sr, cp, s_p, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, s_p], [0, 1, 0], [-s_p, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    dRx = np.array([[0, 0, 0], [0, -sr, -cr], [0, cr, -sr]])
    dRy = np.array([[-s_p, 0, cp], [0, 0, 0], [-cp, 0, -s_p]])
    dRz = np.array([[-sy, -cy, 0], [cy, -sy, 0], [0, 0, 0]])
    return np.array([dRx @ Ry @ Rz, Rx @ dRy @ Rz, Rx @ Ry @ dRz])


@dataclass(frozen=True)
class _Mover:
    """A point that the coupled DOFs move: alone (3 DOFs) or as a point of a rigid object (6 DOFs)."""

    point: int               # index in System.points
    offset: int              # first of its object's DOFs in the linearised vector
    rigid: bool
    arm: np.ndarray          # R(θ) r, from the reference point [m] (rigid)
    darm: np.ndarray         # (3, 3): column j = ∂arm/∂θ_j [m/rad] (rigid)
    rates: np.ndarray        # (6,) [m/s, rad/s] of the object (rigid)
    accelerations: np.ndarray
    mass: float              # the point mass whose inertia f carries [kg]

    def jacobians(self, n: int) -> dict[str, np.ndarray]:
        """∂(q, v, a of the point)/∂(x, ẋ, ẍ) as (3, n) arrays, keys "q_x", "v_x", "v_xd", "a_x", "a_xd",
        "a_xdd"."""
        J = {k: np.zeros((3, n)) for k in ("q_x", "v_x", "v_xd", "a_x", "a_xd", "a_xdd")}
        t = slice(self.offset, self.offset + 3)
        for k in ("q_x", "v_xd", "a_xdd"):
            J[k][:, t] = np.eye(3)
        if self.rigid:
            r = slice(self.offset + 3, self.offset + 6)
            w, alpha, arm = self.rates[3:], self.accelerations[3:], self.arm
            J["q_x"][:, r] = self.darm
            J["v_x"][:, r] = _skew(w) @ self.darm
            J["v_xd"][:, r] = -_skew(arm)
            J["a_x"][:, r] = (_skew(alpha) + _skew(w) @ _skew(w)) @ self.darm
            J["a_xd"][:, r] = np.outer(w, arm) + float(w @ arm) * np.eye(3) - 2.0 * np.outer(arm, w)
            J["a_xdd"][:, r] = -_skew(arm)
        return J

    def output(self, n: int) -> np.ndarray:
        """B_p (n, 3): where the point's force goes in f (force rows, and moment rows of a rigid object)."""
        B = np.zeros((n, 3))
        B[self.offset:self.offset + 3] = np.eye(3)
        if self.rigid:
            B[self.offset + 3:self.offset + 6] = _skew(self.arm)
        return B


def _rigid_mover(point, index, offset, pose, rates, accelerations, reference_arm, mass):
    R, dR = rotation(pose[3:6]), rotation_derivatives(pose[3:6])
    return _Mover(index, offset, True, R @ reference_arm, np.column_stack([d @ reference_arm for d in dR]),
                  np.asarray(rates, float), np.asarray(accelerations, float), mass)


def _movers(system, platform_reference):
    """The points the linearised DOFs move, their names and values."""
    movers = []
    if platform_reference is not None:
        if system.coupled.of_kind(CoupledKind.BODY):
            raise ParameterError("platform_reference", platform_reference,
                                 "a system without coupled bodies (their DOFs already are a platform's)")
        ref = np.asarray(platform_reference, dtype=float).reshape(3)
        for o in system.coupled.of_kind(CoupledKind.POINT):
            p = system.points[o.index]
            movers.append(_rigid_mover(p, o.index, 0, np.zeros(6), np.zeros(6), np.zeros(6), p.position - ref, 0.0))
        return movers, [f"platform_{c}" for c in BODY_COMPONENTS], np.concatenate([ref, np.zeros(3)])
    body_offset = {o.index: o.offset for o in system.coupled.of_kind(CoupledKind.BODY)}
    if any(o.used != o.size for o in system.coupled.objects):
        raise ParameterError("system", "pinned coupled objects", "coupled bodies (6 DOFs) and points (3 DOFs)")
    for o in system.coupled.of_kind(CoupledKind.POINT):
        movers.append(_Mover(o.index, o.offset, False, np.zeros(3), np.zeros((3, 3)), np.zeros(6), np.zeros(6), 0.0))
    for i, p in enumerate(system.points):
        if p.kind is PointKind.BODY and p.body in body_offset:
            b = system.bodies[p.body]
            movers.append(_rigid_mover(p, i, body_offset[p.body], b.pose, b.rates, b.accelerations, p.offset, p.mass))
    x = system.coupled.pack([system.bodies[o.index].pose for o in system.coupled.of_kind(CoupledKind.BODY)]
                            + [system.points[o.index].position for o in system.coupled.of_kind(CoupledKind.POINT)])
    return movers, system.coupled.names, x


@dataclass(frozen=True)
class CoupledMatrices:
    """K_c = −∂f/∂x, C_c = −∂f/∂ẋ, M_c = −∂f/∂ẍ of a system at a state (see the module docstring).

    Attributes
    ----------
    dofs : list of str     the linearised DOFs (MoorDyn's coupled order, or ``platform_x`` …)
    x : ndarray            their values at the state [m, rad]
    f : ndarray            the coupled forces at the state [N, N·m]
    K, C, M : ndarray      (n, n)
    """

    dofs: list
    x: np.ndarray
    f: np.ndarray
    K: np.ndarray
    C: np.ndarray
    M: np.ndarray


class Condensation:
    """The system's tangent at its current state, split into free and prescribed unknowns, with the maps
    between the prescribed line ends and the linearised DOFs (one factorisation of K_FF).

    Parameters
    ----------
    system : System
    platform_reference : (3,) or None
        Linearise about one rigid platform through the coupled points (see the module docstring).
    """

    def __init__(self, system, platform_reference=None):
        s = system.state
        self.system = system
        self.mats = system_matrices(system.problem, s.q, s.v, s.a)
        self.movers, self.dofs, self.x = _movers(system, platform_reference)
        n = len(self.dofs)
        self.n = n
        F, P = self.mats.free, self.mats.prescribed
        self.blocks = {name: (m[F][:, F].tocsc(), m[F][:, P].toarray(), m[P][:, F].toarray(), m[P][:, P].toarray())
                       for name, m in (("K", self.mats.K), ("C", self.mats.C), ("M", self.mats.M))}
        K_FF = self.blocks["K"][0]
        self.lu = spla.splu(K_FF) if K_FF.shape[0] else None
        by_point = {m.point: m for m in self.movers}
        self.end_mover = [by_point.get(int(pi)) for pi in system.dofmap.prescribed_point]
        self.H_T = np.zeros((n, P.size))
        self.J = {k: np.zeros((P.size, n)) for k in ("q_x", "v_x", "v_xd", "a_x", "a_xd", "a_xdd")}
        for k, m in enumerate(self.end_mover):
            if m is None:
                continue
            self.H_T[:, 3 * k:3 * k + 3] = m.output(n)
            for key, val in m.jacobians(n).items():
                self.J[key][3 * k:3 * k + 3] = val

    def _solve(self, rhs, trans: str = "N") -> np.ndarray:
        if self.lu is None:
            return np.zeros_like(rhs)
        return self.lu.solve(np.asarray(rhs, dtype=float), trans=trans)

    def schur(self) -> dict[str, np.ndarray]:
        """The condensed matrices on the prescribed unknowns (|P| × |P|): ``"K"`` = S_K = K_PP + K_PF Φ, and
        for A = C, M the part ``"A_ends"`` = A_PP + Ψ A_FP that acts on the held ends' own rates and the
        part ``"A_inside"`` = (A_PF + Ψ A_FF) Φ that acts on the rates of the held ends' positions, which
        the free unknowns follow statically (at zero angles they are the same rates)."""
        K_FF, K_FP, K_PF, K_PP = self.blocks["K"]
        Phi = -self._solve(K_FP)
        Psi = -self._solve(K_PF.T, trans="T").T
        out = {"K": K_PP + K_PF @ Phi}
        for name in ("C", "M"):
            A_FF, A_FP, A_PF, A_PP = self.blocks[name]
            out[f"{name}_ends"] = A_PP + Psi @ A_FP
            out[f"{name}_inside"] = (A_PF + (A_FF.T @ Psi.T).T) @ Phi
        return out

    def point_forces(self, mover: _Mover) -> np.ndarray:
        return np.asarray(self.system.points[mover.point].net_force, dtype=float)

    def geometric(self) -> np.ndarray:
        """The terms of −∂f/∂x that do not come through the line ends: ∂arm/∂θ × F_p of the moment rows,
        and the attached points' inertia m_p ∂a_p/∂x."""
        G = np.zeros((self.n, self.n))
        for m in self.movers:
            J = m.jacobians(self.n)
            G += m.mass * m.output(self.n) @ J["a_x"]
            if m.rigid:
                F = self.point_forces(m)
                for j in range(3):
                    G[m.offset + 3:m.offset + 6, m.offset + 3 + j] -= np.cross(m.darm[:, j], F)
        return G

    def inertia(self, key: str) -> np.ndarray:
        """Σ_p m_p B_p ∂a_p/∂(key)."""
        out = np.zeros((self.n, self.n))
        for m in self.movers:
            if m.mass:
                out += m.mass * m.output(self.n) @ m.jacobians(self.n)[key]
        return out

    def forces(self) -> np.ndarray:
        f = np.zeros(self.n)
        for m in self.movers:
            f += m.output(self.n) @ self.point_forces(m)
        return f

    def matrices(self) -> CoupledMatrices:
        S = self.schur()
        H, J = self.H_T, self.J
        K = H @ (S["K"] @ J["q_x"] + S["C_ends"] @ J["v_x"] + S["M_ends"] @ J["a_x"]) + self.geometric()
        C = (H @ (S["C_ends"] @ J["v_xd"] + S["C_inside"] @ J["q_x"] + S["M_ends"] @ J["a_xd"])
             + self.inertia("a_xd"))
        M = H @ (S["M_ends"] @ J["a_xdd"] + S["M_inside"] @ J["q_x"]) + self.inertia("a_xdd")
        return CoupledMatrices(list(self.dofs), self.x.copy(), self.forces(), K, C, M)

    def dynamic_stiffness(self, omega: float) -> np.ndarray:
        """Z(ω) = −δf/δx (complex, n × n) for harmonic motion δx e^{iωt} about a state at rest: the exact
        condensation of K + iωC − ω²M (the internal DOFs respond dynamically)."""
        w = float(omega)
        F, P = self.mats.free, self.mats.prescribed
        mats, J = self.mats, self.J

        def through_ends(rows):
            """δR of ``rows`` per unit δx through the held ends' own q, v and a."""
            return (mats.K[rows][:, P] @ J["q_x"] + 1j * w * (mats.C[rows][:, P] @ J["v_xd"])
                    - w * w * (mats.M[rows][:, P] @ J["a_xdd"]))

        dR_P = through_ends(P)
        if F.size:
            A = (mats.K + 1j * w * mats.C - w * w * mats.M).tocsr()
            dq_F = spla.splu(A[F][:, F].tocsc()).solve(-np.asarray(through_ends(F), dtype=complex))
            dR_P = dR_P + A[P][:, F] @ dq_F
        return self.H_T @ dR_P + self.geometric() - w * w * self.inertia("a_xdd")


def coupled_matrices(system, platform_reference=None) -> CoupledMatrices:
    """K_c, C_c, M_c of ``system`` at its current state (see the module docstring)."""
    return Condensation(system, platform_reference).matrices()


def dynamic_stiffness(system, omega: float, platform_reference=None) -> np.ndarray:
    """The exact condensed dynamic stiffness Z(ω) [N/m …] at the system's current state (at rest)."""
    return Condensation(system, platform_reference).dynamic_stiffness(omega)
