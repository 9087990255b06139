"""What the bending terms of a line give at its element vertices: curvature and bending moment.

The weak form is compiled (``pymoorfem/kernels/bending.h``); these are its outputs. At a vertex the nodal
curvature per unit reference length is κ_v = {κ} + [t]/h̄ (the mean of the two sides' end curvatures plus the
jump of the tangent spread over the tributary length h̄; for p = 1 only the jump, which is MoorDyn's
4 sin(θ/2)/(l_{i−1} + l_i) measured on the reference lengths). At a pinned end the moment is zero (the
natural condition, met weakly by the elements), and so are the curvature and moment reported there, as
MoorDyn reports them.

* curvature k = |κ_v|/Λ [1/m]: per unit *stretched* length, |dt/ds|, MoorDyn's ``Kurv`` (``K`` line output,
  ``GetLineNodeCurv``), never negative;
* bending moment M = EI t × κ_v [N·m]: the moment the part of the line beyond the vertex (towards B) applies
  on the part before it, along the binormal (right hand about t × κ), of magnitude EI |κ_v| (EI per unit
  reference length, the energy's).

Symbols: t unit tangent, Λ stretch, EI bending stiffness [N·m²].
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

__all__ = ["VertexBending", "vertex_bending"]


class VertexBending(NamedTuple):
    """Bending quantities at the vertices 0 … n_elements of a line."""

    curvature: np.ndarray         # (n_v,) |dt/ds| [1/m]
    curvature_vector: np.ndarray  # (n_v, 3) κ_v = dt/dS per unit reference length [1/m]
    moment: np.ndarray            # (n_v, 3) EI t × κ_v [N·m]
    tangent: np.ndarray           # (n_v, 3) unit tangent [-]


def vertex_bending(stack, index: int, x) -> VertexBending:
    """The curvature and bending moment at the vertices of cable ``index`` of the
    :class:`~pymoorfem.physics.cable.CableStack` ``stack`` (whose records hold its end conditions) at its
    nodal positions ``x`` (n_nodes, 3) [m]; zero moment for a line without bending stiffness."""
    cable = stack.cables[index]
    out = np.empty((cable.basis.mesh.n_elements + 1, 7))
    stack.kernel.bending_vertex_fields(index, np.ascontiguousarray(x, dtype=float), out)
    record = stack.sections.properties[index]
    for end, vertex in (("a", 0), ("b", -1)):
        if record[f"clamped_{end}"] == 0:
            out[vertex, :3] = 0.0
    kappa, stretch, tangent = out[:, :3], out[:, 3], out[:, 4:7]
    moment = cable.section.ei * np.cross(tangent, kappa)
    return VertexBending(np.linalg.norm(kappa, axis=1) / stretch, kappa, moment, tangent)
