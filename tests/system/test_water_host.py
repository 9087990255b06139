"""The host's wave kinematics (WaveKin 1) reach the lines through a step (MoorDyn_ExternalWaveKinSet, then Step)."""
import numpy as np

import pymoorfem.moordyn as pm


def test_a_uniform_host_current_is_the_water_at_every_node_and_drags_the_jumper(case):
    """Lowe and Langley's jumper (WaveKin 1): a uniform U = 0.5 m/s along x set by the host is the water's
    velocity sampled at every finite-element node of the step, and its drag pushes the line's middle
    downstream (+x) against the same step in still water."""
    path = str(case("mdc_lowe_and_langley_2006/line.txt"))
    ends = []
    for u in (0.0, 0.5):
        s = pm.Create(path)
        r = list(pm.GetPointPos(pm.GetPoint(s, 2)))
        pm.Init(s, r, [0.0, 0.0, 0.0])
        n = pm.ExternalWaveKinInit(s)
        velocity = np.tile([u, 0.0, 0.0], (n, 1))
        pm.ExternalWaveKinSet(s, velocity, np.zeros((n, 3)), 0.05)
        pm.Step(s, r, [0.0, 0.0, 0.0], 0.0, 0.1)
        sampled = pm.GetSystem(s).water.nodes.velocity
        assert np.allclose(sampled, [u, 0.0, 0.0], rtol=0, atol=1e-12)
        line = pm.GetLine(s, 1)
        ends.append(np.array(pm.GetLineNodePos(line, pm.GetLineN(line) // 2)))
        pm.Close(s)
    assert ends[1][0] - ends[0][0] > 1e-6


def test_the_host_values_reach_the_interior_nodes_with_fourth_order_accuracy():
    """The host gives its kinematics at MoorDyn's nodes (our element vertices); at the interior nodes of
    the jumper's P2+ elements they are interpolated by cubic Lagrange polynomials in the unstretched
    coordinate: a cubic field of the node positions along the line is reproduced to round-off, exactly
    at the vertices, and a smooth field (a wave's velocity profile) converges as h⁴: halving the vertex
    spacing divides the largest error at the interior nodes by about 16 (linear interpolation: 4)."""
    from pymoorfem.system.water_sampling import HostNodes

    def largest_error(n_vertices, stride, field):
        nodes = (n_vertices - 1) * stride + 1
        host = HostNodes([nodes], [stride], n_points=0, n_bodies=0)
        s_vertex = np.linspace(0.0, 1.0, n_vertices)
        s_node = np.linspace(0.0, 1.0, nodes)
        values = np.zeros((host.n, 3))
        values[:n_vertices, 0] = field(s_vertex)
        got = host.to_nodes @ values
        assert np.array_equal(got[::stride, 0], values[:n_vertices, 0])     # the vertices keep theirs
        return np.abs(got[:, 0] - field(s_node)).max()

    assert largest_error(9, 3, lambda s: 2.0 - s + 3.0 * s**2 - 5.0 * s**3) < 1e-13
    wave = lambda s: np.exp(-2.0 * s) * np.cos(4.0 * s)                         # decaying with depth
    errors = [largest_error(n, 4, wave) for n in (9, 17, 33)]
    assert 13.0 < errors[0] / errors[1] < 20.0 and 13.0 < errors[1] / errors[2] < 20.0
