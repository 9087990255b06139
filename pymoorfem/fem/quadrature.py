"""Gauss–Legendre quadrature on the reference interval ξ ∈ [−1, 1]."""
from __future__ import annotations

import numpy as np

from ..errors import ParameterError

__all__ = ["gauss_legendre"]


def gauss_legendre(n_points: int) -> tuple[np.ndarray, np.ndarray]:
    """Points ξ_q and weights w_q of the ``n_points``-point Gauss–Legendre rule on [−1, 1].

    The rule integrates polynomials of degree ``2 n_points − 1`` exactly.
    """
    if int(n_points) != n_points or n_points < 1:
        raise ParameterError("n_points", n_points, "an integer >= 1")
    xi, w = np.polynomial.legendre.leggauss(int(n_points))
    return xi, w
