"""Lines with a nonlinear bending stiffness (an EI table file: bending moment against curvature, MoorDyn-C's
``Line::getNonlinearEI``) read from MoorDyn input files, against closed forms and beside the real MoorDyn (the
``moordyn`` package, run in the same test) on MoorDyn's beam inputs with EI replaced by a table:

* the cantilever (BeamCantilevered.txt) is statically determinate: the moment is q (L − x)²/2 whatever the
  law, so the curvature is the table's inverse of it and the tip deflection ∫ k(x) (L − x) dx;
* the simply supported beam (BeamSimplySupported.txt), static and released from its catenary;
* a malformed table is refused naming its file, row and field.
"""
import logging

import numpy as np
import pytest
from scipy.integrate import quad

import pymoorfem.moordyn as pm
from pymoorfem.errors import InputError
from pymoorfem.io import read
from pymoorfem.system import System
from pymoorfem.system.bending import line_end_moments, line_vertex_bending

md = pytest.importorskip("moordyn")
log = logging.getLogger(__name__)

W, G, L, Z0 = 100.0, 9.80665, 10.0, 10.0
Q = W * G
#: softening, then stiffening past the cantilever's static clamp moment q L²/2 = 49 kN·m (k in 1/m, M in N·m)
CANTILEVER_TABLE = ([0.0, 0.002, 0.004, 0.008, 0.016, 0.1], [0.0, 2.0e4, 3.5e4, 5.0e4, 8.0e4, 1.0e6])
#: softening from EI = 1e7 N·m² (the files' constant EI) at small curvature
BEAM_TABLE = ([0.0, 0.0005, 0.001, 0.003, 0.01], [0.0, 5.0e3, 7.5e3, 1.25e4, 5.0e4])


def write_table(folder, table, name="ei_table.txt"):
    """An EI table file as MoorDyn reads it: three header lines, then 'curvature moment' rows (MoorDyn refuses a
    trailing empty line)."""
    rows = "\n".join(f"{k:.6g} {m:.6g}" for k, m in zip(*table))
    (folder / name).write_text("Bending moment against curvature\nCurvature Moment\n(1/m) (N-m)\n" + rows)
    return name


def with_table(path, table, *edits):
    """The input ``path`` with its EI column (1e7) replaced by an EI table file, and other exact edits."""
    name = write_table(path.parent, table)
    text = path.read_text()
    assert "  1e7  " in text.replace("1e7 ", "1e7  ")
    text = text.replace("1e7 ", f"{name} ", 1)
    for old, new in edits:
        assert old in text, old
        text = text.replace(old, new)
    path.write_text(text)
    return path


def inverse(table, moment):
    """The table's curvature of a moment [1/m] (its segments all rise)."""
    return np.interp(moment, table[1], table[0])


def static(module, path):
    s = module.Create(str(path))
    module.Init(s, [], [])
    line = module.GetLine(s, 1)
    n = module.GetLineNumberNodes(line)
    pos = np.array([module.GetLineNodePos(line, i) for i in range(n)])
    curvature = np.array([module.GetLineNodeCurv(line, i) for i in range(n)])
    return s, pos, curvature


def test_cantilever_with_an_ei_table_bends_as_the_inverse_of_its_table(case):
    """Tip deflection 0.15030 m by quadrature (0.1226 m with the constant EI = 1e7): pymoorfem 0.15007 m
    (−0.15 %); MoorDyn 0.1738 m (+16 %, as its constant-EI run is 21 % off). Curvatures within 3 % of the
    inverse of the table along the first 80 % (the vertex estimates ring by 3 % next to the table's kinks,
    1 % elsewhere); at the clamp the reported moment is the reaction, q L²/2 on the deflected line (−0.17 %)."""
    path = with_table(case("mdc_beam/BeamCantilevered.txt"), CANTILEVER_TABLE)
    s, ours, k_ours = static(pm, path)
    moment = line_vertex_bending(s.system, 0).moment
    reaction = line_end_moments(s.system, 0)[0]
    pm.Close(s)
    s, theirs, k_theirs = static(md, path)
    md.Close(s)
    x = ours[:, 0]
    exact_k = inverse(CANTILEVER_TABLE, Q * (L - x) ** 2 / 2)
    breaks = [L - np.sqrt(2 * m / Q) for m in CANTILEVER_TABLE[1][1:4]]
    tip, _ = quad(lambda s_: inverse(CANTILEVER_TABLE, Q * (L - s_) ** 2 / 2) * (L - s_), 0, L, points=breaks,
                  limit=200)
    assert tip == pytest.approx(0.15030, abs=1e-5)
    assert Z0 - ours[-1, 2] == pytest.approx(tip, rel=3e-3)
    assert Z0 - theirs[-1, 2] == pytest.approx(tip, rel=0.25)
    inside = x < 0.8 * L
    assert k_ours[inside] == pytest.approx(exact_k[inside], rel=3.5e-2)
    assert np.median(np.abs(k_ours[inside] / exact_k[inside] - 1)) < 1e-2
    assert k_ours[0] == pytest.approx(exact_k[0], rel=2e-2)
    assert moment[0] == pytest.approx(reaction, rel=1e-12)
    assert reaction[1] == pytest.approx(Q * L * L / 2, rel=3e-3)
    log.info("EI-table cantilever: tip %.5f (pymoorfem) %.5f (MoorDyn) %.5f m (quadrature); clamp curvature "
             "%.5f %.5f %.5f 1/m", Z0 - ours[-1, 2], Z0 - theirs[-1, 2], tip, k_ours[0], k_theirs[0], exact_k[0])


@pytest.mark.slow
def test_simply_supported_beam_with_an_ei_table_matches_moordyn(case):
    """Static: mid sag 24.69 mm (pymoorfem) and 24.81 mm (MoorDyn with its IC converged: TmaxIC 150 s,
    threshIC 1e-7; with the file's 40 s it stops at 28.6 mm), 12.6 mm with the constant EI; 26.96 mm without
    the tension the pins' stretching adds (the quadrature of the table's inverse). Curvatures within 3 %."""
    path = with_table(case("mdc_beam/BeamSimplySupported.txt"), BEAM_TABLE,
                      ("40.0          TmaxIC", "150.0         TmaxIC"), ("1e-5          threshIC", "1e-7          threshIC"))
    s, ours, k_ours = static(pm, path)
    pm.Close(s)
    s, theirs, k_theirs = static(md, path)
    md.Close(s)
    middle = len(ours) // 2
    no_tension, _ = quad(lambda x: inverse(BEAM_TABLE, Q * x * (L - x) / 2) * x, 0, L / 2, limit=400)
    assert no_tension == pytest.approx(0.02696, abs=1e-5)
    assert Z0 - ours[middle, 2] == pytest.approx(Z0 - theirs[middle, 2], rel=1e-2)
    assert 0.85 * no_tension < Z0 - ours[middle, 2] < no_tension
    assert np.abs(ours - theirs).max() < 5e-4
    assert k_ours[1:-1] == pytest.approx(k_theirs[1:-1], rel=4e-2)
    log.info("EI-table beam: mid sag %.5f (pymoorfem) %.5f (MoorDyn) %.5f m (no tension)", Z0 - ours[middle, 2],
             Z0 - theirs[middle, 2], no_tension)


def mid_span_history(module, path, t_end: float, dt: float):
    s = module.Create(str(path))
    module.Init(s, [], [])
    line = module.GetLine(s, 1)
    middle = module.GetLineNumberNodes(line) // 2
    z = [module.GetLineNodePos(line, middle)[2]]
    for k in range(int(round(t_end / dt))):
        module.Step(s, [], [], k * dt, dt)
        z.append(module.GetLineNodePos(line, middle)[2])
    module.Close(s)
    return np.array(z) - Z0


def mean_period(z, dt: float) -> float:
    zz = z - z.mean()
    c = np.flatnonzero((zz[:-1] < 0) & (zz[1:] >= 0))
    return float(np.mean(np.diff((c - zz[c] / (zz[c + 1] - zz[c])) * dt)))


@pytest.mark.slow
def test_simply_supported_beam_with_an_ei_table_released_from_its_catenary_vibrates_like_moordyn(case):
    """TmaxIC = 0: both start from the same catenary (5.3 cm sag) and swing; over 0.8 s the mid-span histories
    differ by 3.6 mm at most (swing 64 mm, rms difference 1.5 mm) and the periods by 0.01 % (0.2717 s; the
    constant EI's 0.195 s: the table softens the beam). MoorDyn needs dtM = 5 µs (its bending is explicit)."""
    path = with_table(case("mdc_beam/BeamSimplySupported.txt"), BEAM_TABLE, ("40.0          TmaxIC", "0             TmaxIC"),
                      ("0.1           cfl ", "0.000005      dtM "))
    dt = 1e-3
    ours = mid_span_history(pm, path, 0.8, dt)
    theirs = mid_span_history(md, path, 0.8, dt)
    assert ours[0] == pytest.approx(theirs[0], abs=1e-4)
    assert np.abs(ours - theirs).max() < 6e-3 and np.sqrt(np.mean((ours - theirs) ** 2)) < 2.5e-3
    assert mean_period(ours, dt) == pytest.approx(mean_period(theirs, dt), rel=5e-3)
    assert mean_period(ours, dt) > 1.3 * 0.195
    log.info("EI-table beam released: periods %.5f s (pymoorfem) %.5f s (MoorDyn); max difference %.2e m",
             mean_period(ours, dt), mean_period(theirs, dt), np.abs(ours - theirs).max())


@pytest.mark.parametrize("rows, row, field", [
    ("0.0 10.0\n0.01 100.0", 4, "moment"),         # a moment on a straight line
    ("0.0 0.0\n0.01 -100.0", 5, "moment"),         # a negative moment
    ("-0.01 0.0\n0.01 100.0", 4, "curvature"),     # a negative curvature
    ("0.0 0.0", 4, "curvature moment"),            # a single point
])
def test_a_malformed_ei_table_names_its_file_row_and_field(case, rows, row, field):
    path = case("mdc_beam/BeamCantilevered.txt")
    (path.parent / "bad.txt").write_text("header\nk M\n(1/m) (N-m)\n" + rows)
    path.write_text(path.read_text().replace("1e7 ", "bad.txt ", 1))
    with pytest.raises(InputError) as err:
        System(read(path))
    assert err.value.path.endswith("bad.txt") and err.value.line == row and err.value.field == field
