"""MoorDyn's per-line results of a :class:`~pymoorfem.system.system.System` at its current state: node
positions, rates, tensions and the lumped node quantities MoorDyn reports (``GetLineNode*``), end forces
and ``GetFASTtens``. Read-only getters; MoorDyn's node j is the element vertex j of the line.
"""
from __future__ import annotations

import numpy as np

from ..physics import lumped

__all__ = ["LineResults"]


class LineResults:
    """The getters of a system's lines (mixed into :class:`~pymoorfem.system.system.System`, whose
    ``dofmap``, ``lines``, ``state``, ``problem``, ``environment`` and end reactions they read)."""

    def _line_vertices(self, vector, i: int) -> np.ndarray:
        """Line i's values at MoorDyn's nodes 0…N (the element vertices), (N+1, 3)."""
        return self.dofmap.line_nodes(vector, i)[::self.lines[i].nodes_per_segment].copy()

    def line_positions(self, i: int) -> np.ndarray:
        """Positions of MoorDyn's nodes 0…N of line index i [m], shape (N+1, 3)."""
        return self._line_vertices(self.state.q, i)

    def line_velocities(self, i: int) -> np.ndarray:
        return self._line_vertices(self.state.v, i)

    def line_accelerations(self, i: int) -> np.ndarray:
        return self._line_vertices(self.state.a, i)

    def line_segment_tensions(self, i: int) -> np.ndarray:
        """Axial force vectors [N] of MoorDyn's segments 1…N of line index i, (N, 3): the mean of N t over
        the segment (its Gauss points), pointing from node j towards node j+1 (MoorDyn's T[j] + Td[j]).

        The mean along the segment, not a single point: the stretch at the middle of a quadratic element
        is the chord's, short of the curve's by (hκ)²/24, which is a few per cent of a chain's strain.
        """
        x = self.dofmap.line_nodes(self.state.q, i)
        v = self.dofmap.line_nodes(self.state.v, i)
        return self.lines[i].cable.segment_axial_forces(x, v, self.elements_per_segment)

    def line_node_tensions(self, i: int) -> np.ndarray:
        """MoorDyn's GetLineNodeTen for nodes 0…N: end segments at the ends, mean of the two inside."""
        T = self.line_segment_tensions(i)
        out = np.empty((T.shape[0] + 1, 3))
        out[0] = T[0]
        out[-1] = T[-1]
        out[1:-1] = 0.5 * (T[:-1] + T[1:])
        return out

    # MoorDyn's lumped per-node quantities (pymoorfem.physics.lumped), at the vertices that are its nodes
    def line_node_weights(self, i: int) -> np.ndarray:
        """GetLineNodeWeight: weight plus buoyancy of MoorDyn's node lumps [N], (N+1, 3)."""
        sl = self.lines[i]
        return lumped.node_weights(sl.cable.section, self.environment, sl.unstretched_length, sl.n_segments)

    def line_node_seabed_forces(self, i: int) -> np.ndarray:
        """GetLineNodeSeabedForce [N], (N+1, 3)."""
        sl = self.lines[i]
        return lumped.node_seabed_forces(sl.cable.section, self.environment, sl.unstretched_length,
                                         self.line_positions(i), self.line_velocities(i))

    def line_node_water(self, i: int) -> tuple[np.ndarray, np.ndarray]:
        """The water's velocity [m/s] and acceleration [m/s²] at MoorDyn's nodes 0…N of line index i, each
        (N+1, 3): the steady current at the node plus the samples of the last step."""
        pos = self.line_positions(i)
        u, ud = self.environment.current.at(pos[:, 2]), np.zeros_like(pos)
        nodes = self.problem.stack.water.nodes
        if nodes is not None:
            u = u + self._line_vertices(nodes.velocity.ravel(), i)
            ud = self._line_vertices(nodes.acceleration.ravel(), i)
        return u, ud

    def line_node_drag(self, i: int) -> np.ndarray:
        """GetLineNodeDrag [N], (N+1, 3)."""
        sl = self.lines[i]
        return lumped.node_drag(sl.cable.section, self.environment, self.line_positions(i), self.line_velocities(i),
                                self.line_node_water(i)[0])

    def line_node_froude_krylov(self, i: int) -> np.ndarray:
        """GetLineNodeFroudeKrilov [N], (N+1, 3)."""
        sl = self.lines[i]
        return lumped.node_froude_krylov(sl.cable.section, self.environment, sl.unstretched_length,
                                         self.line_positions(i), self.line_node_water(i)[1])

    def line_node_masses(self, i: int) -> np.ndarray:
        """GetLineNodeM: mass plus added mass of MoorDyn's node lumps [kg], (N+1, 3, 3)."""
        sl = self.lines[i]
        return lumped.node_masses(sl.cable.section, self.environment, sl.unstretched_length, self.line_positions(i))

    def line_node_bending_forces(self, i: int) -> np.ndarray:
        """GetLineNodeBendStiff: MoorDyn's lumped bending forces at its nodes [N], (N+1, 3)."""
        section = self.lines[i].cable.section
        return lumped.node_bending_forces(self.line_positions(i), section.ei, section.bending_curve)

    def line_node_forces(self, i: int) -> np.ndarray:
        """GetLineNodeForce [N], (N+1, 3): at the ends the line's force on its end points, inside the node
        lump's mass (with added mass) times its acceleration."""
        f = np.einsum("nij,nj->ni", self.line_node_masses(i), self.line_accelerations(i))
        f[0], f[-1] = self.line_end_forces(i)
        return f

    @property
    def end_reactions(self) -> np.ndarray:
        """The force of every line on its end points A and B at the current state, (n_lines, 2, 3) [N]
        (read-only)."""
        view = self._reactions.view()
        view.flags.writeable = False
        return view

    def line_end_forces(self, i: int) -> tuple[np.ndarray, np.ndarray]:
        """Force [N] of line index i on its end points A and B (support reactions)."""
        return self._reactions[i][0].copy(), self._reactions[i][1].copy()

    def fast_tensions(self, n_lines: int):
        """GetFASTtens: per line, fairlead horizontal |F_xy| and vertical F_z − M_node·g, anchor likewise
        [N], with M_node the mass MoorDyn lumps at the end node (as MoorDyn reports them)."""
        fh, fv, ah, av = [], [], [], []
        g = self.environment.gravity
        for i in range(n_lines):
            fa, fb = self._reactions[i]
            sl = self.lines[i]
            mg = g * lumped.end_node_mass(sl.cable.section, self.environment, sl.unstretched_length, sl.n_segments)
            fh.append(float(np.hypot(fb[0], fb[1])))
            fv.append(float(fb[2]) - mg)
            ah.append(float(np.hypot(fa[0], fa[1])))
            av.append(float(fa[2]) - mg)
        return fh, fv, ah, av
