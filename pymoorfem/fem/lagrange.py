"""One-dimensional Lagrange elements of any order p on the reference interval ξ ∈ [−1, 1].

The p + 1 element nodes are equispaced, ordered from ξ = −1 to ξ = +1 (so a mesh's vertices and
interior nodes appear in order along the line, which keeps the assembled matrices banded).
"""
from __future__ import annotations

import numpy as np

from ..errors import ParameterError

__all__ = ["LagrangeElement"]


class LagrangeElement:
    """Lagrange shape functions φ_a(ξ) of order ``order`` and their derivatives dφ_a/dξ.

    Parameters
    ----------
    order : int
        Polynomial degree p ≥ 1.
    """

    def __init__(self, order: int):
        if int(order) != order or order < 1:
            raise ParameterError("order", order, "an integer element order p >= 1")
        self.order = int(order)
        self.nodes = np.linspace(-1.0, 1.0, self.order + 1)

    @property
    def n_nodes(self) -> int:
        return self.order + 1

    def values(self, xi) -> tuple[np.ndarray, np.ndarray]:
        """Shape functions and their ξ-derivatives at the points ``xi``.

        Returns
        -------
        phi, dphi : ndarray, shape (len(xi), p + 1)
        """
        xi = np.atleast_1d(np.asarray(xi, dtype=float))
        nodes = self.nodes
        n = nodes.size
        phi = np.ones((xi.size, n))
        dphi = np.zeros((xi.size, n))
        for a in range(n):
            others = [b for b in range(n) if b != a]
            denom = np.prod([nodes[a] - nodes[b] for b in others])
            factors = np.array([xi - nodes[b] for b in others])  # (n-1, nq)
            phi[:, a] = np.prod(factors, axis=0) / denom
            for k in range(n - 1):
                rest = np.delete(factors, k, axis=0)
                dphi[:, a] += np.prod(rest, axis=0) / denom
        return phi, dphi

    def second_derivatives(self, xi) -> np.ndarray:
        """d²φ_a/dξ² at the points ``xi``, shape (len(xi), p + 1) (zero for p = 1)."""
        xi = np.atleast_1d(np.asarray(xi, dtype=float))
        nodes = self.nodes
        n = nodes.size
        d2phi = np.zeros((xi.size, n))
        for a in range(n):
            others = [b for b in range(n) if b != a]
            denom = np.prod([nodes[a] - nodes[b] for b in others])
            factors = np.array([xi - nodes[b] for b in others])  # (n-1, nq)
            for k in range(n - 1):
                for m in range(n - 1):
                    if m != k:
                        rest = np.delete(factors, [k, m], axis=0)
                        d2phi[:, a] += np.prod(rest, axis=0) / denom
        return d2phi
