"""Interfaces of bodies and rods (issue 12, item 5): MoorDyn's rod files, and the state of free bodies and rods
through Serialize/Deserialize."""
import numpy as np
import pytest

import pymoorfem.moordyn as pm

from test_bodies_rods import RHO, system


def test_rod_files_have_moordyns_layout_and_the_rod_nodes(case, tmp_path):
    """mdc_BodiesAndRods (RodOutputs p): the header and units rows of <base>_Rod<n>.out are MoorDyn's own,
    byte for byte, with as many rows for the same steps; the values are the nodes GetRodNodePos gives."""
    md = pytest.importorskip("moordyn")
    path = case("mdc_BodiesAndRods/BodiesAndRods.dat")
    ours_dir, ref_dir = tmp_path / "ours", tmp_path / "ref"
    for d in (ours_dir, ref_dir):
        d.mkdir()
        (d / path.name).write_bytes(path.read_bytes())
    nodes = {}
    for module, d in ((pm, ours_dir), (md, ref_dir)):
        s = module.Create(str(d / path.name))
        module.Init(s, [], [])
        if module is pm:
            rods = [pm.GetRod(s, i) for i in (1, 2)]
            nodes = {i: np.array([pm.GetRodNodePos(r, k) for k in range(4)]) for i, r in zip((1, 2), rods)}
        for _ in range(3):
            module.Step(s, [], [], 0.0, 0.05)
        module.Close(s)
    for i in (1, 2):
        ours = (ours_dir / f"BodiesAndRods_Rod{i}.out").read_text().splitlines()
        ref = (ref_dir / f"BodiesAndRods_Rod{i}.out").read_text().splitlines()
        assert ours[:2] == ref[:2] and len(ours) == len(ref)
        first = np.array(ours[2].split(), float)
        assert first[0] == 0.0
        np.testing.assert_allclose(first[1:].reshape(4, 3), nodes[i], rtol=1e-7, atol=1e-9)


def test_state_of_free_bodies_and_rods_restores_bit_for_bit(tmp_path):
    """A free body carrying a pinned rod, and a free rod on a line from a surging coupled point: Serialize
    after some steps, step on, Deserialize and step again: the same numbers, to the bit (orientations
    included)."""
    s = system(tmp_path, rod_types="pole 0.5 50 1.0 1.0 0.5 0.5",
               bodies="1 free 0 0 -20 5 0 0 5000 0 2000 8 1 1",
               rods="1 pole Body1Pinned 1 0 0 4 1 3 4 -\n2 pole Free 10 0 -30 12 1 -29 3 -",
               points="1 Fixed 30 0 -100 0 0 0 0\n2 Body1 1 0 -1 0 0 0 0\n3 Fixed -30 0 -100 0 0 0 0\n"
                      "4 Body1 -1 0 -1 0 0 0 0\n5 Coupled 10 0 -100 0 0 0 0",
               lines="1 rope 1 2 90 8 -\n2 rope 3 4 90 8 -\n3 rope 5 R2A 75 6 -")
    def host(k):   # the coupled point surges 2 m with a period of 2 s
        t = 0.1 * k
        return np.array([10 + 2 * np.sin(np.pi * t), 0, -100]), np.array([2 * np.pi * np.cos(np.pi * t), 0, 0])

    s.init(*host(0))
    for k in range(5):
        s.step(*host(k), 0.1)
    from pymoorfem.system.snapshot import deserialize, serialize
    saved = serialize(s)

    def run():
        out = []
        for k in range(5, 10):
            s.step(*host(k), 0.1)
            out.append(np.concatenate([s.state.q, s.state.v, s.state.frames.ravel(), s.bodies[0].pose,
                                       s.rods[1].position]))
        return np.array(out)

    first = run()
    deserialize(s, saved)
    second = run()
    assert np.array_equal(first, second)
    assert np.ptp(first[:, -3]) > 1e-4      # the free rod moves


def test_rod_node_channels_are_the_rod_nodes(tmp_path):
    """OUTPUTS channels R<n>N<k>P… and V… (NA, NB: the ends) read the rod's nodes 0…N from end A. (MoorDyn
    2.7.2 parses none of these spellings: "Rod ID or Node ID missing", and drops them.)"""
    from pymoorfem.system.recording import ChannelEvaluator
    s = system(tmp_path, rod_types="pole 0.5 50 1.0 1.0 0.5 0.5", bodies="1 free 0 0 -20 5 0 0 5000 0 2000 8 1 1",
               rods="1 pole Body1Pinned 1 0 0 4 1 3 4 -",
               points="1 Fixed 30 0 -100 0 0 0 0\n2 Body1 1 0 -1 0 0 0 0\n3 Fixed -30 0 -100 0 0 0 0\n"
                      "4 Body1 -1 0 -1 0 0 0 0",
               lines="1 rope 1 2 90 8 -\n2 rope 3 4 90 8 -",
               options="100 WtrDpth\n---------------------- OUTPUTS ---------\nR1NAPZ\nRod1NBPX\nR1N2PY\nR1N4VZ")
    s.init()
    for _ in range(3):
        s.step(np.zeros(0), np.zeros(0), 0.1)
    nodes, rates = s.rods[0].node_positions(), s.rods[0].node_velocities()
    np.testing.assert_array_equal(ChannelEvaluator(s).values(), [nodes[0, 2], nodes[4, 0], nodes[2, 1], rates[4, 2]])


def test_coupled_rod_loads_reach_the_host(tmp_path):
    """f of a Coupled (6 DOFs) and a CoupledPinned rod (3) is the net load on the rod: in still water, for a
    submerged vertical rod, buoyancy minus weight (ρ π d²/4 − μ) L g upward and no moment about end A; the
    rods' rows of f come after the bodies' and before the points' (MoorDyn's order)."""
    from pymoorfem.system.dofmap import CoupledLayout
    s = system(tmp_path, rod_types="pole 0.5 50 1.0 1.0 0.5 0.5",
               bodies="1 coupled 50 0 -10 0 0 0 0 0 0 0 0 0",
               rods="1 pole Coupled 0 0 -20 0 0 -30 4 -\n2 pole CoupledPinned 10 0 -20 10 0 -30 4 -",
               points="1 Coupled -10 0 -5 0 0 0 0")
    x = CoupledLayout.from_model(s.model).start()
    s.init(x)
    f = s.step(x, np.zeros_like(x), 0.1)
    net = (RHO * np.pi * 0.25 ** 2 - 50.0) * 10.0 * s.environment.gravity
    assert f.size == 6 + 6 + 3 + 3
    np.testing.assert_allclose(f[6:12], [0, 0, net, 0, 0, 0], atol=1e-6 * net)
    np.testing.assert_allclose(f[12:15], [0, 0, net], atol=1e-6 * net)
    np.testing.assert_allclose(f[:6], 0.0, atol=1e-9)      # a body of nothing, nothing on it
