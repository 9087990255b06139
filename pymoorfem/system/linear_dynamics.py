"""The linearised dynamics of a whole mooring system about a state: M, C, K with every internal unknown
kept, its natural modes, and a state-space model from the coupled motions to the coupled forces.

About a state (usually the static equilibrium, at rest) the free unknowns F (line interiors, free
points) obey, to first order,

    M_FF δq̈_F + C_FF δq̇_F + K_FF δq_F = −(K_FP δq_P + C_FP δq̇_P + M_FP δq̈_P),

where the prescribed line ends P follow the coupled DOFs x: δq_P = J_q δx, δq̇_P = J_v,x δx + J_v,ẋ δẋ,
δq̈_P = J_a,x δx + J_a,ẋ δẋ + J_a,ẍ δẍ (:class:`pymoorfem.system.linearize.Condensation`). With the
state z = (δq_F, δq̇_F) and the input u = (δx, δẋ, δẍ), the coupled forces δf are the output of

    ż = A z + B u,   δf = C z + D u.

The natural modes are those of the system with its coupled DOFs held: K_FF φ = ω² M_FF φ (damping left
out; with a current K_FF is not symmetric and the eigenvalues are those of the general problem).
Units: z in m and m/s; u in m, rad (and their rates); δf in N, N·m.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as la
import scipy.sparse.linalg as spla

from .linearize import Condensation

__all__ = ["LinearModel", "Modes", "StateSpace"]

#: above this many free unknowns the modes come from a sparse shift-invert solver
DENSE_LIMIT = 3000


@dataclass(frozen=True)
class Modes:
    """Natural modes of the system with its coupled DOFs held.

    Attributes
    ----------
    frequencies_hz : ndarray (n,)      f_k = ω_k / 2π [Hz], ascending
    shapes : ndarray (n_unknowns, n)   mode shapes over all unknowns (0 on the held ones), max |φ| = 1 [m]
    """

    frequencies_hz: np.ndarray
    shapes: np.ndarray


@dataclass(frozen=True)
class StateSpace:
    """ż = A z + B u, y = C z + D u (see the module docstring); ``inputs`` and ``outputs`` name u and y."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    inputs: list
    outputs: list

    def transfer(self, omega: float) -> np.ndarray:
        """G(iω) = C (iωI − A)⁻¹ B + D, (n_outputs, n_inputs) complex."""
        n = self.A.shape[0]
        return self.C @ np.linalg.solve(1j * omega * np.eye(n) - self.A, self.B) + self.D


class LinearModel:
    """M, C, K of ``system`` about its current state, internal unknowns kept (see the module docstring).

    Parameters
    ----------
    system : System
    platform_reference : (3,) or None
        Take the coupled points as points of one rigid platform (:mod:`pymoorfem.system.linearize`).
    """

    def __init__(self, system, platform_reference=None):
        self.condensation = Condensation(system, platform_reference)
        c = self.condensation
        self.free = c.mats.free
        self.n_unknowns = system.n_unknowns
        self.K_FF, self.K_FP, self.K_PF, self.K_PP = c.blocks["K"]
        self.C_FF, self.C_FP, self.C_PF, self.C_PP = c.blocks["C"]
        self.M_FF, self.M_FP, self.M_PF, self.M_PP = c.blocks["M"]

    @property
    def dofs(self) -> list:
        return list(self.condensation.dofs)

    def modes(self, count: int) -> Modes:
        """The ``count`` lowest natural modes (coupled DOFs held)."""
        n = self.free.size
        count = max(0, min(int(count), n))
        if n <= DENSE_LIMIT:
            values, vectors = la.eig(self.K_FF.toarray(), self.M_FF.toarray())
        else:
            values, vectors = spla.eigs(self.K_FF, k=count, M=self.M_FF, sigma=0.0)
        omega2 = np.real(values)
        order = np.argsort(omega2)[:count]
        shapes = np.zeros((self.n_unknowns, order.size))
        for k, j in enumerate(order):
            v = np.real(vectors[:, j])
            shapes[self.free, k] = v / np.max(np.abs(v))
        return Modes(np.sqrt(np.clip(omega2[order], 0.0, None)) / (2.0 * np.pi), shapes)

    def _input_maps(self):
        """δq_P, δq̇_P, δq̈_P per unit input u = (δx, δẋ, δẍ), each (|P|, 3n)."""
        J = self.condensation.J
        z = np.zeros_like(J["q_x"])
        return (np.hstack([J["q_x"], z, z]), np.hstack([J["v_x"], J["v_xd"], z]),
                np.hstack([J["a_x"], J["a_xd"], J["a_xdd"]]))

    def state_space(self) -> StateSpace:
        """The state-space model (A, B, C, D) from u = (δx, δẋ, δẍ) to δf."""
        c = self.condensation
        n = self.free.size
        lu = spla.splu(self.M_FF.tocsc())
        Q, V, Acc = self._input_maps()
        A21 = -lu.solve(self.K_FF.toarray())
        A22 = -lu.solve(self.C_FF.toarray())
        B2 = -lu.solve(self.K_FP @ Q + self.C_FP @ V + self.M_FP @ Acc)
        A = np.block([[np.zeros((n, n)), np.eye(n)], [A21, A22]])
        B = np.vstack([np.zeros((n, B2.shape[1])), B2])
        H = c.H_T
        C = -H @ (np.hstack([self.K_PF, self.C_PF]) + self.M_PF @ np.hstack([A21, A22]))
        direct = np.hstack([c.geometric(), c.inertia("a_xd"), c.inertia("a_xdd")])
        D = -(H @ (self.K_PP @ Q + self.C_PP @ V + self.M_PP @ Acc + self.M_PF @ B2) + direct)
        names = c.dofs
        inputs = list(names) + [f"{d}_rate" for d in names] + [f"{d}_acceleration" for d in names]
        return StateSpace(A, B, C, D, inputs, [f"f_{d}" for d in names])
