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
