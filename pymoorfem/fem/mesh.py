"""A one-dimensional mesh of the reference domain Ω_r = [r_0, r_1] for Lagrange elements of order p."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError

__all__ = ["Mesh1D"]


@dataclass(frozen=True)
class Mesh1D:
    """Vertices of the reference domain and the element order.

    Attributes
    ----------
    vertices : ndarray (n_elements + 1,)
        Strictly increasing element boundaries in the reference parameter r [m].
    order : int
        Element order p; each element carries p + 1 nodes, equispaced in r.
    """

    vertices: np.ndarray
    order: int

    @classmethod
    def uniform(cls, length: float, n_elements: int, order: int, start: float = 0.0) -> "Mesh1D":
        """``n_elements`` equal elements on [start, start + length] [m]."""
        if not np.isfinite(length) or length <= 0:
            raise ParameterError("length", length, "a positive finite reference length [m]")
        if int(n_elements) != n_elements or n_elements < 1:
            raise ParameterError("n_elements", n_elements, "an integer >= 1")
        return cls(np.linspace(start, start + length, int(n_elements) + 1), order)

    def __post_init__(self):
        v = np.asarray(self.vertices, dtype=float)
        if v.ndim != 1 or v.size < 2 or np.any(np.diff(v) <= 0):
            raise ParameterError("vertices", self.vertices, "at least two strictly increasing values")
        if int(self.order) != self.order or self.order < 1:
            raise ParameterError("order", self.order, "an integer element order p >= 1")
        object.__setattr__(self, "vertices", v)
        object.__setattr__(self, "order", int(self.order))

    @property
    def n_elements(self) -> int:
        return self.vertices.size - 1

    @property
    def n_nodes(self) -> int:
        return self.n_elements * self.order + 1

    @property
    def connectivity(self) -> np.ndarray:
        """Node indices of each element, shape (n_elements, p + 1), in increasing r."""
        p = self.order
        return (np.arange(self.n_elements)[:, None] * p + np.arange(p + 1)[None, :]).astype(np.int64)

    @property
    def node_coordinates(self) -> np.ndarray:
        """Reference parameter r of every node [m], shape (n_nodes,)."""
        p = self.order
        v = self.vertices
        local = np.linspace(0.0, 1.0, p + 1)[:-1]
        r = (v[:-1, None] + (v[1:] - v[:-1])[:, None] * local[None, :]).ravel()
        return np.append(r, v[-1])

    def vertex_nodes(self) -> np.ndarray:
        """Indices of the nodes that sit on element boundaries (MoorDyn's 'nodes'), shape (n_elements+1,)."""
        return np.arange(self.n_elements + 1, dtype=np.int64) * self.order

    def locate(self, r) -> tuple[np.ndarray, np.ndarray]:
        """Element index and local coordinate ξ ∈ [−1, 1] of each reference parameter value ``r``."""
        r = np.atleast_1d(np.asarray(r, dtype=float))
        v = self.vertices
        if np.any(r < v[0] - 1e-12 * abs(v[-1] - v[0])) or np.any(r > v[-1] + 1e-12 * abs(v[-1] - v[0])):
            raise ParameterError("r", r, f"values inside the reference domain [{v[0]}, {v[-1]}]")
        e = np.clip(np.searchsorted(v, r, side="right") - 1, 0, self.n_elements - 1)
        xi = 2.0 * (r - v[e]) / (v[e + 1] - v[e]) - 1.0
        return e, np.clip(xi, -1.0, 1.0)
