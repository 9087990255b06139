"""Mesh × element × quadrature, precomputed once: shape functions at the quadrature points and the
isoparametric reference geometry (Eqs. 2–3 and 46–47 of the paper).

Symbols
-------
r        reference parameter of the line [m]
X(r)     reference (stress-free) curve [m], interpolated isoparametrically from its nodal values
J        dX/dr, the reference Jacobian (tangent); |J| dr is the reference arc length element
φ_a, ψ_a shape function a and its r-derivative dφ_a/dr at a quadrature point
χ_a      d²φ_a/dr², for the curvature of lines with bending stiffness
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from .lagrange import LagrangeElement
from .mesh import Mesh1D
from .quadrature import gauss_legendre

__all__ = ["LineBasis"]


@dataclass(frozen=True, eq=False)
class LineBasis:
    """Shape functions and reference geometry at every quadrature point of a 1-D mesh in 3-D space.

    Attributes
    ----------
    mesh : Mesh1D
    n_quad : int
        Gauss points per element.
    phi : ndarray (n_quad, p+1)
        φ_a at the quadrature points (the same on every element).
    dphi_dr : ndarray (n_elements, n_quad, p+1)
        ψ_a = dφ_a/dr [1/m].
    weight_r : ndarray (n_elements, n_quad)
        Quadrature weight times dr/dξ [m]: ∫ f dr ≈ Σ f·weight_r.
    connectivity : ndarray (n_elements, p+1)
    X_nodes : ndarray (n_nodes, 3)
        Reference curve at the nodes [m].
    J_norm : ndarray (n_elements, n_quad)
        |J| = |dX_h/dr| at the quadrature points [-].
    d2phi_dr2 : ndarray (n_elements, n_quad, p+1)
        χ_a = d²φ_a/dr² [1/m²] (r is linear in ξ on an element).
    dphi_dr_ends, d2phi_dr2_ends : ndarray (n_elements, 2, p+1)
        ψ_a and χ_a at the element ends ξ = −1, +1.
    J_ends : ndarray (n_elements, 2)
        |J| at the element ends [-].
    element_length : ndarray (n_elements,)
        Reference (stress-free) length of each element, ∫_e |J| dr [m].
    dphi_dr_reduced, weight_r_reduced, J_norm_reduced : ndarray
        ψ_a (n_elements, p, p+1), weights (n_elements, p) and |J| (n_elements, p) at the p Gauss points of
        the reduced rule: the axial term of lines with bending stiffness (no membrane locking).
    """

    mesh: Mesh1D
    n_quad: int
    phi: np.ndarray
    dphi_dr: np.ndarray
    weight_r: np.ndarray
    connectivity: np.ndarray
    X_nodes: np.ndarray
    J_norm: np.ndarray
    d2phi_dr2: np.ndarray
    dphi_dr_ends: np.ndarray
    d2phi_dr2_ends: np.ndarray
    J_ends: np.ndarray
    element_length: np.ndarray
    dphi_dr_reduced: np.ndarray
    weight_r_reduced: np.ndarray
    J_norm_reduced: np.ndarray

    @classmethod
    def build(cls, mesh: Mesh1D, reference_curve, n_quad: int | None = None) -> "LineBasis":
        """Precompute the basis of ``mesh`` with the reference curve ``reference_curve(r) -> (n, 3)``.

        ``n_quad`` defaults to p + 1 Gauss points, which integrates the mass matrix exactly.
        """
        element = LagrangeElement(mesh.order)
        nq = mesh.order + 1 if n_quad is None else int(n_quad)
        xi, w = gauss_legendre(nq)
        phi, dphi_dxi = element.values(xi)
        h = np.diff(mesh.vertices)  # element lengths in r
        dr_dxi = 0.5 * h
        dphi_dr = dphi_dxi[None, :, :] / dr_dxi[:, None, None]
        weight_r = w[None, :] * dr_dxi[:, None]
        conn = mesh.connectivity
        X_nodes = np.asarray(reference_curve(mesh.node_coordinates), dtype=float)
        if X_nodes.shape != (mesh.n_nodes, 3):
            raise ParameterError("reference_curve", reference_curve,
                                 f"a function r -> array of shape (len(r), 3); got shape {X_nodes.shape}")
        J = np.einsum("eqa,eak->eqk", dphi_dr, X_nodes[conn])
        J_norm = np.linalg.norm(J, axis=2)
        if np.any(J_norm <= 0) or not np.all(np.isfinite(J_norm)):
            raise ParameterError("reference_curve", reference_curve, "a regular curve (|dX/dr| > 0 everywhere)")
        d2phi_dr2 = element.second_derivatives(xi)[None, :, :] / (dr_dxi ** 2)[:, None, None]
        _, dphi_ends = element.values([-1.0, 1.0])
        dphi_dr_ends = dphi_ends[None, :, :] / dr_dxi[:, None, None]
        d2phi_dr2_ends = element.second_derivatives([-1.0, 1.0])[None, :, :] / (dr_dxi ** 2)[:, None, None]
        J_ends = np.linalg.norm(np.einsum("eqa,eak->eqk", dphi_dr_ends, X_nodes[conn]), axis=2)
        element_length = np.sum(J_norm * weight_r, axis=1)
        xi_r, w_r = gauss_legendre(mesh.order)
        _, dphi_r = element.values(xi_r)
        dphi_dr_reduced = dphi_r[None, :, :] / dr_dxi[:, None, None]
        J_norm_reduced = np.linalg.norm(np.einsum("eqa,eak->eqk", dphi_dr_reduced, X_nodes[conn]), axis=2)
        return cls(mesh, nq, phi, dphi_dr, weight_r, conn, X_nodes, J_norm, d2phi_dr2, dphi_dr_ends,
                   d2phi_dr2_ends, J_ends, element_length, dphi_dr_reduced, w_r[None, :] * dr_dxi[:, None],
                   J_norm_reduced)

    @property
    def n_nodes(self) -> int:
        return self.mesh.n_nodes

    @property
    def reference_length(self) -> float:
        """Stress-free length of the line, ∫|J| dr [m]."""
        return float(np.sum(self.J_norm * self.weight_r))

    def interpolate(self, nodal: np.ndarray, r) -> np.ndarray:
        """Evaluate a nodal field (n_nodes, k) at reference parameters ``r`` -> (len(r), k)."""
        e, xi = self.mesh.locate(r)
        phi, _ = LagrangeElement(self.mesh.order).values(xi)
        return np.einsum("na,nak->nk", phi, nodal[self.connectivity[e]])

    def interpolate_derivative(self, nodal: np.ndarray, r) -> np.ndarray:
        """d/dr of a nodal field at reference parameters ``r`` -> (len(r), k)."""
        e, xi = self.mesh.locate(r)
        _, dphi = LagrangeElement(self.mesh.order).values(xi)
        h = np.diff(self.mesh.vertices)[e]
        return np.einsum("na,nak->nk", dphi * (2.0 / h)[:, None], nodal[self.connectivity[e]])
