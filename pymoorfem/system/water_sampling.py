"""The water's motion sampled for the compiled step: once per step, at the lines' nodes and the rigid objects.

Design
------
The kernels read the water's velocity U, acceleration dU/dt and free-surface elevation ζ as arrays at the
lines' finite-element nodes (``Water`` of ``loads.h``), interpolated at the quadrature points with the shape
functions, and at the rigid objects' sample points (``RigidWater`` of ``rigid.h``: the lumps of points, the
bodies' reference points and MoorDyn's rod nodes). :class:`WaterSampler` fills those arrays in place before each
generalised-α step, at the time its balance is taken, t_{n+1−αf} = t_n + (1 − αf) Δt, and at the nodes'
positions extrapolated to that time, x_n + (1 − αf) Δt ẋ_n; within the step (Newton's iterations) they are
data, so the tangent has no ∂U/∂x (only the steady current profile, evaluated at each quadrature point,
carries its dU/dz). The static solve samples at t = 0 at each Newton iterate.

MoorDyn instead evaluates the kinematics at its nodes at every evaluation of its state derivative (every
stage of its explicit schemes), at the nodes' current positions (``Waves::updateWaves``), and applies them
to the lumped node. Sampling once per step keeps the step one compiled call; the positions are off by
O(Δt²), the interpolation between nodes is of the element's order (MoorDyn's nodes are our element
vertices, with interior nodes in between).

The host's kinematics
---------------------
MoorDyn's node list for ``ExternalWaveKinSet`` is the lines' nodes 0…N of each line (our element vertices),
then every point, then the ground body at the origin and every body (what MoorDyn-C 2.7 lists). The host's
values are held until it sets them again; at the finite-element nodes between two vertices they are
interpolated along the line by the cubic Lagrange polynomial through the four nearest vertices in the
unstretched coordinate (the two either side; at the ends the four first or last; fewer on lines of fewer
vertices), exact at the vertices and of fourth order for a smooth field, where linear interpolation
was of second order (issue 14: it moved MoorDyn's ``lowe_and_langley_2006`` end force by 0.010 kN);
a point's lump takes its point's entry and a body its body's (rods' nodes take none, as in MoorDyn-C 2.7). They add to the kinematics of
the file's modes (a current given with ``WaveKin 1``), as in MoorDyn.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..physics.cable_kernel import WaterSamples

if TYPE_CHECKING:  # physics.water_kinematics imports numba (~0.5 s): imported where a system samples its water
    from ..physics.water_kinematics import WaterKinematics

__all__ = ["WaterSampler", "HostNodes", "vertex_interpolation"]


def vertex_interpolation(n_nodes: int, stride: int, width: int = 4) -> tuple[np.ndarray, np.ndarray]:
    """Lagrange interpolation from a line's vertices (every ``stride``-th of its ``n_nodes`` nodes, equally
    spaced in the unstretched coordinate) to all its nodes.

    Returns
    -------
    first : (n_nodes,) int
        The first vertex of each node's window of ``min(width, vertices)`` consecutive vertices.
    weights : (n_nodes, min(width, vertices))
        The Lagrange weights of the window's vertices at each node (rows sum to 1; a vertex's row is exactly
        its own indicator).
    """
    n_vertices = (n_nodes - 1) // stride + 1
    q = min(width, n_vertices)
    s = np.arange(n_nodes) / stride                      # the nodes' coordinate in vertex spacings
    first = np.clip(np.floor(s).astype(np.int64) - (q - 1) // 2, 0, n_vertices - q)
    weights = np.ones((n_nodes, q))
    for i in range(q):
        for m in range(q):
            if m != i:
                weights[:, i] *= (s - (first + m)) / (i - m)
    return first, weights


class HostNodes:
    """MoorDyn's node list of the host's kinematics and its map onto the finite-element nodes.

    Parameters
    ----------
    line_nodes : list of int
        The finite-element nodes of each line (in stack order).
    line_stride : list of int
        The node stride k·p between MoorDyn's nodes (element vertices) of each line.
    n_points : int
        The system's points (all kinds), listed after the lines' nodes.
    n_bodies : int
        The system's bodies (after the ground body).
    object_entries : callable or None
        ``object_entries(n_line_vertices)`` gives the entry of the list at each water sample of the rigid
        objects (−1: none), :meth:`pymoorfem.system.bodies.RigidLayout.water_host_entries`.
    n_object_samples : int
        The rigid objects' water samples.
    """

    def __init__(self, line_nodes, line_stride, n_points: int, n_bodies: int, object_entries=None,
                 n_object_samples: int = 0):
        # imported here, as ExternalWaveKinematics below: only a host that sets kinematics needs them, and
        # ``import pymoorfem.moordyn`` should not pay for scipy.sparse (~0.2 s) and numba (~0.5 s)
        from scipy import sparse
        from ..physics.water_kinematics import ExternalWaveKinematics
        rows, cols, vals = [], [], []
        offset_fe, offset_md = 0, 0
        for n, k in zip(line_nodes, line_stride):
            first, weights = vertex_interpolation(n, k)
            j = np.arange(n)
            for i in range(weights.shape[1]):
                rows.append(offset_fe + j)
                cols.append(offset_md + first + i)
                vals.append(weights[:, i])
            offset_fe += n
            offset_md += (n - 1) // k + 1
        self.n_line_vertices = offset_md
        self.n = offset_md + n_points + 1 + n_bodies
        self.to_nodes = sparse.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                                          shape=(offset_fe, self.n))
        entries = (np.asarray(object_entries(offset_md), dtype=np.int64) if object_entries is not None
                   else np.zeros(0, np.int64))
        rows = np.flatnonzero(entries >= 0)
        self.to_objects = sparse.csr_matrix((np.ones(rows.size), (rows, entries[rows])),
                                            shape=(n_object_samples, self.n))
        self.values = ExternalWaveKinematics(np.zeros((self.n, 3)))


class WaterSampler:
    """Fills the water samples of the lines' nodes and the rigid objects (the kernels' arrays) in place.

    Parameters
    ----------
    kinematics : WaterKinematics
        The water's motion of the file's modes (without the host's).
    nodes, objects : WaterSamples or None
        The kernels' arrays at the lines' nodes and at the rigid objects' sample points.
    host : HostNodes or None
        MoorDyn's node list when the host sets kinematics.
    """

    def __init__(self, kinematics: WaterKinematics, nodes: WaterSamples | None, objects: WaterSamples | None,
                 host: HostNodes | None = None):
        self.kinematics = kinematics
        self.nodes = nodes
        self.objects = objects
        self.host = host
        #: (time, positions) of the last sampling
        self.last = None

    def _fill(self, samples: WaterSamples | None, positions: np.ndarray, t: float, host_map) -> None:
        if samples is None or positions.shape[0] == 0:
            return
        k = self.kinematics.kinematics_at(positions, t)
        samples.velocity[:] = k.velocity
        samples.acceleration[:] = k.acceleration
        samples.elevation[:] = k.elevation
        if self.host is not None and self.host.values.time is not None:
            samples.velocity[...] += host_map @ self.host.values.velocity
            samples.acceleration[...] += host_map @ self.host.values.acceleration

    def still(self) -> None:
        """Still water at every sample (until the next :meth:`sample`)."""
        for samples in (self.nodes, self.objects):
            if samples is not None:
                for array in samples:
                    array[...] = 0.0
        self.last = None

    def velocity_at_point(self, position, t: float, point_index: int) -> np.ndarray:
        """The water's velocity [m/s] of the file's modes at ``position`` [m] and t [s], plus the host's entry of
        point ``point_index`` (0-based, the system's points) when it sets kinematics (without the steady
        profile, which the caller adds)."""
        u = self.kinematics.kinematics_at(np.asarray(position, dtype=float).reshape(1, 3), t).velocity[0]
        host = self.host
        if host is not None and host.values.time is not None:
            u = u + host.values.velocity[host.n_line_vertices + point_index]
        return u

    def sample(self, t: float, node_positions, object_positions) -> None:
        """The water at the nodes' positions (n_nodes, 3) and the rigid objects' samples' (n, 3) [m] at t [s]."""
        node_positions = np.ascontiguousarray(node_positions, dtype=float).reshape(-1, 3)
        object_positions = np.ascontiguousarray(object_positions, dtype=float).reshape(-1, 3)
        host = self.host
        self._fill(self.nodes, node_positions, t, host.to_nodes if host is not None else None)
        self._fill(self.objects, object_positions, t, host.to_objects if host is not None else None)
        self.last = (float(t), node_positions)
