"""MoorDyn's lumped node getters (pymoorfem.physics.lumped) against the real MoorDyn on the paper's catenary."""
import numpy as np
import pytest

import pymoorfem.moordyn as pm
from pymoorfem.studies.compare import stdout_to_stderr

md = pytest.importorskip("moordyn")

X0 = [796.7, 0.0, -14.0]


def _node_values(module, path, steps=0):
    """Every node getter at every node, after Init and ``steps`` steps of a ramped 0.5 m surge."""
    s = module.Create(str(path))
    module.Init(s, X0, [0.0, 0.0, 0.0])
    t, dt = 0.0, 0.0125
    for _ in range(steps):
        ramp = min(t / 7.5, 1.0)
        w = 2 * np.pi / 7.5
        module.Step(s, [X0[0] + 0.5 * ramp * np.sin(w * t), 0.0, X0[2]],
                    [0.5 * ramp * w * np.cos(w * t), 0.0, 0.0], t, dt)
        t += dt
    line = module.GetLine(s, 1)
    n = module.GetLineN(line)
    out = {name: np.array([getattr(module, "GetLineNode" + name)(line, i) for i in range(n + 1)])
           for name in ("Weight", "SeabedForce", "Drag", "Force", "M", "BendStiff", "FroudeKrilov")}
    module.Close(s)
    return out


@pytest.fixture(scope="module")
def static(tmp_path_factory):
    from pathlib import Path
    path = Path(__file__).resolve().parents[2] / "r-test-cases" / "paper_catenary" / "catenary.dat"
    with stdout_to_stderr():
        return _node_values(md, path), _node_values(pm, path)


def test_weight_and_mass_are_moordyns(static):
    ref, ours = static
    np.testing.assert_allclose(ours["Weight"], ref["Weight"], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(ours["M"], ref["M"], rtol=1e-12, atol=1e-9)
    # the lumps add up to the line: 835.35 m of (113.35 − ρ A) kg/m
    w = (113.35 - 1025.0 * np.pi * 0.0766 ** 2 / 4) * 9.80665
    assert -ours["Weight"][:, 2].sum() == pytest.approx(w * 835.35, rel=1e-12)


def test_seabed_carries_the_grounded_weight_as_in_moordyn(static):
    ref, ours = static
    touching = ours["SeabedForce"][:, 2] > 0
    np.testing.assert_array_equal(touching, ref["SeabedForce"][:, 2] > 0)
    assert ours["SeabedForce"][:, 2].sum() == pytest.approx(ref["SeabedForce"][:, 2].sum(), rel=0.01)
    # grounded nodes far from the touchdown carry their own weight
    i = np.flatnonzero(touching)[len(np.flatnonzero(touching)) // 2]
    assert ours["SeabedForce"][i, 2] == pytest.approx(-ours["Weight"][i, 2], rel=1e-3)


def test_end_forces_and_static_interior(static):
    ref, ours = static
    for end in (0, -1):
        assert np.linalg.norm(ours["Force"][end]) == pytest.approx(np.linalg.norm(ref["Force"][end]), rel=2e-3)
    # at rest the interior nodes are in balance (MoorDyn leaves a few newtons of its relaxation)
    assert np.max(np.abs(ours["Force"][1:-1])) < 1e-3 * np.max(np.abs(ours["Force"]))
    assert np.all(ours["BendStiff"] == 0) and np.all(ours["FroudeKrilov"] == 0)
    assert np.max(np.abs(ours["Drag"])) == 0.0   # nothing moves


def test_drag_in_motion_against_moordyn(tmp_path):
    from pathlib import Path
    path = Path(__file__).resolve().parents[2] / "r-test-cases" / "paper_catenary" / "catenary.dat"
    with stdout_to_stderr():
        ref = _node_values(md, path, steps=400)
        ours = _node_values(pm, path, steps=400)
    total_ref, total = ref["Drag"].sum(axis=0), ours["Drag"].sum(axis=0)
    assert np.linalg.norm(total_ref) > 1e3   # the line is being dragged through the water
    np.testing.assert_allclose(total, total_ref, rtol=0, atol=0.01 * np.linalg.norm(total_ref))


def test_line_file_drag_and_seabed_columns_as_moordyn(tmp_path):
    """LineOutputs ``pDb``: the same columns as MoorDyn's line file, the seabed lumps carrying the
    same grounded weight and the drag lumps the same total in motion."""
    from pathlib import Path
    from pymoorfem.io.out_reader import read_out_file
    src = Path(__file__).resolve().parents[2] / "r-test-cases" / "paper_catenary" / "catenary.dat"
    text = src.read_text()
    head, rest = text.split("---------------------- LINES", 1)
    rows = rest.splitlines()
    # the line's row ends with its output flags
    k = next(i for i, r in enumerate(rows) if r.split() and r.split()[0] == "1")
    rows[k] = " ".join(rows[k].split()[:-1] + ["pDb"])
    files = {}
    for name, module in (("ref", md), ("ours", pm)):
        folder = tmp_path / name
        folder.mkdir()
        path = folder / "catenary.dat"
        path.write_text(head + "---------------------- LINES" + "\n".join(rows) + "\n")
        with stdout_to_stderr():
            _node_values(module, path, steps=200)
        files[name] = read_out_file(folder / "catenary_Line1.out")
    (names_ref, units_ref, ref), (names, units, ours) = files["ref"], files["ours"]
    assert names == names_ref and units == units_ref
    bz = [j for j, n in enumerate(names) if n.endswith("bz")]
    dx = [j for j, n in enumerate(names) if n.endswith("Dx")]
    assert len(bz) == len(dx) == 101
    # first row (t = 0): at rest on the seabed; last row: 2.5 s into the surge
    assert ours[0, bz].sum() == pytest.approx(ref[0, bz].sum(), rel=0.01)
    assert abs(ref[-1, dx].sum()) > 100.0
    assert ours[-1, dx].sum() == pytest.approx(ref[-1, dx].sum(), rel=0.05)
