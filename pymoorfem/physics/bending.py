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

At a cantilevered end the moment the line applies on what holds it is the one conjugate to the clamp's
tangent t₀ (a rotation δθ of the clamp turns t₀ by δθ × t₀): M = −t₀ × ∂Π_b/∂t₀. With the end term
EI ({κ}·[t] + σ/(2h̄)|[t]|²) of ``kernels/bending.h`` and κ_v = {κ} + [t]/h̄ this is
M_A = EI t₀ × (κ_v + (σ − 1)[t]/h̄) at end A ([t] = t₁ − t₀) and M_B = −EI t_B × (κ_v + (σ − 1)[t]/h̄) at
end B ([t] = t_B − t_N): exactly what balances the line's loads about the clamp (:func:`clamp_moment`).

Symbols: t unit tangent, Λ stretch, EI bending stiffness [N·m²], σ the penalty factor, h̄ half the end
element's reference length.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

__all__ = ["VertexBending", "vertex_bending", "clamp_moment"]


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


def clamp_moment(stack, index: int, x, end: int) -> np.ndarray:
    """The moment [N·m] cable ``index`` of ``stack`` applies at nodal positions ``x`` on the object its
    cantilevered end ``end`` (0: A, 1: B) is clamped to (zero at a pinned end or without EI)."""
    cable = stack.cables[index]
    record = stack.sections.properties[index]
    name = "ab"[int(end)]
    if record[f"clamped_{name}"] == 0 or cable.section.ei <= 0.0:
        return np.zeros(3)
    out = np.empty((cable.basis.mesh.n_elements + 1, 7))
    stack.kernel.bending_vertex_fields(index, np.ascontiguousarray(x, dtype=float), out)
    vertex = 0 if end == 0 else -1
    kappa, mean = out[vertex, :3], out[vertex, 4:7]
    clamp = np.array([record[f"tangent_{name}_{c}"] for c in "xyz"])
    inner = 2.0 * float(mean @ clamp) * mean - clamp       # the end element's tangent (mean bisects the two)
    first = int(stack.mesh.first_element[index])
    element = first if end == 0 else int(stack.mesh.first_element[index + 1]) - 1
    h_bar = 0.5 * float(stack.mesh.element_length[element])
    jump = inner - clamp if end == 0 else clamp - inner
    conjugate = cable.section.ei * (kappa + (float(record["bending_penalty"]) - 1.0) * jump / h_bar)
    return np.cross(clamp, conjugate) if end == 0 else -np.cross(clamp, conjugate)
