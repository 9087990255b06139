"""What the bending terms of a line give at its element vertices: curvature and bending moment; and the
nonlinear bending stiffness of MoorDyn's EI tables.

The weak form is compiled (``pymoorfem/kernels/bending.h``); these are its outputs. At a vertex the nodal
curvature per unit reference length is κ_v = {κ} + [t]/h̄ (the mean of the two sides' end curvatures plus the
jump of the tangent spread over the tributary length h̄; for p = 1 only the jump, which is MoorDyn's
4 sin(θ/2)/(l_{i−1} + l_i) measured on the reference lengths). At a pinned end the moment is zero (the
natural condition, met weakly by the elements), and so are the curvature and moment reported there, as
MoorDyn reports them.

* curvature k = |κ_v|/Λ [1/m]: per unit *stretched* length, |dt/ds|, MoorDyn's ``Kurv`` (``K`` line output,
  ``GetLineNodeCurv``), never negative;
* bending moment M = t × M(|κ_v|) κ_v/|κ_v| [N·m] (EI t × κ_v for a constant EI): the moment the part of the
  line beyond the vertex (towards B) applies on the part before it, along the binormal.

At a cantilevered end the moment the line applies on what holds it is the one conjugate to the clamp's
tangent t₀ (a rotation δθ of the clamp turns t₀ by δθ × t₀): −t₀ × ∂Π_b/∂t₀ (:func:`clamp_moment`). The
vertex's curvature and moment are reported from that same boundary term, not from κ_v: κ = {κ} + σ[t]/h̄ and
M = t₀ × ∂E/∂[t] (for a constant EI, M = EI t₀ × κ), so that the reported end moment is the reaction that
balances the line's loads about the clamp (κ_v alone falls short of it by (σ − 1)[t]/h̄: 2.4 % at the clamp of
MoorDyn's BeamCantilevered case with p = 2, σ = 4).

An EI table (:class:`BendingCurve`) is read as MoorDyn-C reads it (``Line::getNonlinearEI``): the moment M
[N·m] against the curvature k [1/m], linear between the points and constant beyond the table's ends, and
MoorDyn's bending force is M(k)/l along the node's normal, i.e. the moment is M(k). Here it is the material
law of the bending energy, W(k) = ∫₀^k M (bending.h), with its exact tangent.

Symbols: t unit tangent, Λ stretch, EI bending stiffness [N·m²], σ the penalty factor, h̄ half the end
element's reference length.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ..errors import ParameterError
from ..kernels import lib

__all__ = ["BendingCurve", "VertexBending", "vertex_bending", "clamp_moment"]

#: the fields bending_vertex_fields writes per vertex (bending.h)
_FIELDS = lib.BENDING_VERTEX_FIELDS


@dataclass(frozen=True, eq=False)
class BendingCurve:
    """A nonlinear bending stiffness: MoorDyn's table of bending moment against curvature.

    Attributes
    ----------
    curvature : numpy.ndarray
        k [1/m], strictly increasing, ≥ 0.
    moment : numpy.ndarray
        M(k) [N·m], ≥ 0, with M = 0 at the first point (MoorDyn holds the first moment below the table's first
        curvature, down to a straight line, which would bend it with no curvature).
    """

    curvature: np.ndarray
    moment: np.ndarray

    def __post_init__(self):
        k = np.array(self.curvature, dtype=float)
        m = np.array(self.moment, dtype=float)
        if k.ndim != 1 or k.shape != m.shape or k.size < 2:
            raise ParameterError("EI curve", f"{k.size} curvatures and {m.size} moments",
                                 "at least two (curvature, moment) points")
        if not (np.all(np.isfinite(k)) and np.all(np.isfinite(m))):
            raise ParameterError("EI curve", "a non-finite value", "finite curvatures [1/m] and moments [N·m]")
        if k[0] < 0 or np.any(np.diff(k) <= 0):
            raise ParameterError("EI curve", f"curvatures {k.tolist()}", "non-negative, strictly increasing "
                                 "curvatures [1/m]")
        if np.any(m < 0):
            raise ParameterError("EI curve", f"moments {m.tolist()}", "non-negative bending moments [N·m]")
        if m[0] != 0.0:
            raise ParameterError("EI curve", f"a first moment of {m[0]:g} N·m at curvature {k[0]:g} 1/m",
                                 "a zero moment at the first point (MoorDyn holds the first moment down to zero "
                                 "curvature: a straight line would carry it)")
        for name, arr in (("curvature", k), ("moment", m)):
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @property
    def reference_stiffness(self) -> float:
        """The steepest slope dM/dk of the table [N·m²]: the stiffness of the interior penalty (bending.h)."""
        return float(np.max(np.diff(self.moment) / np.diff(self.curvature)))

    def moment_at(self, k) -> np.ndarray:
        """M(k) [N·m] at curvatures k ≥ 0 [1/m]: linear between the points, constant beyond the ends (MoorDyn's
        ``interp``)."""
        return np.interp(np.asarray(k, dtype=float), self.curvature, self.moment)


class VertexBending(NamedTuple):
    """Bending quantities at the vertices 0 … n_elements of a line."""

    curvature: np.ndarray         # (n_v,) |dt/ds| [1/m]
    curvature_vector: np.ndarray  # (n_v, 3) κ per unit reference length [1/m]
    moment: np.ndarray            # (n_v, 3) [N·m]
    tangent: np.ndarray           # (n_v, 3) unit tangent [-]


def vertex_bending(stack, index: int, x) -> VertexBending:
    """The curvature and bending moment at the vertices of cable ``index`` of the
    :class:`~pymoorfem.physics.cable_stack.CableStack` ``stack`` (whose records hold its end conditions) at its
    nodal positions ``x`` (n_nodes, 3) [m]; zero moment for a line without bending stiffness."""
    cable = stack.cables[index]
    out = np.empty((cable.basis.mesh.n_elements + 1, _FIELDS))
    stack.kernel.bending_vertex_fields(index, np.ascontiguousarray(x, dtype=float), out)
    kappa, stretch, tangent, moment = out[:, :3], out[:, 3], out[:, 4:7], out[:, 7:10]
    return VertexBending(np.linalg.norm(kappa, axis=1) / stretch, kappa.copy(), moment.copy(), tangent.copy())


def clamp_moment(stack, index: int, x, end: int) -> np.ndarray:
    """The moment [N·m] cable ``index`` of ``stack`` applies at nodal positions ``x`` on the object its
    cantilevered end ``end`` (0: A, 1: B) is clamped to, −t₀ × ∂Π_b/∂t₀ (zero at a pinned end or without EI)."""
    record = stack.sections.properties[index]
    name = "ab"[int(end)]
    if record[f"clamped_{name}"] == 0 or stack.cables[index].section.ei <= 0.0:
        return np.zeros(3)
    g = stack.kernel.bending_clamp(index, np.ascontiguousarray(x, dtype=float), int(end), 0.0)[0]
    clamp = np.array([record[f"tangent_{name}_{c}"] for c in "xyz"])
    return -np.cross(clamp, g)
