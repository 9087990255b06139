"""MoorDyn_BreakLine (pymoorfem.system.failure): the end of a line comes loose on a new free point, side by
side with MoorDyn on MoorDyn's own line_break scenario (its tests' Mooring/lines.txt: three chains to three
coupled fairleads, the first fairlead moved at 10 m/s, line 1 broken at point 4 after 0.5 s)."""
import shutil
from pathlib import Path

import numpy as np
import pytest

import pymoorfem.moordyn as pmd
from pymoorfem.studies.compare import stdout_to_stderr

moordyn = pytest.importorskip("moordyn")
DECK = Path("/work/shared/moordyn-suite/snapshot/tests/Mooring/lines.txt")


def _scenario(module, path):
    s = module.Create(str(path))
    x = [c for i in range(3) for c in module.GetPointPos(module.GetPoint(s, i + 4))]
    dx = [0.0] * 9
    module.Init(s, x, dx)
    dx[0] = 10.0
    t, dt = 0.0, 0.5
    module.Step(s, x, dx, t, dt)
    t, x[0] = t + dt, x[0] + dx[0] * dt
    before = module.GetNumberPoints(s)
    line = module.GetLine(s, 1)
    loose = np.array(module.GetLineNodePos(line, module.GetLineN(line)))
    module.BreakLine(s, module.GetPoint(s, 4), module.GetLine(s, 1))
    after = module.GetNumberPoints(s)
    out = []
    for _ in range(3):
        f = module.Step(s, x, dx, t, dt)
        t, x[0] = t + dt, x[0] + dx[0] * dt
        line = module.GetLine(s, 1)
        out.append((np.array(f), np.array(module.GetLineNodePos(line, module.GetLineN(line))),
                    np.array(module.GetPointPos(module.GetPoint(s, after)))))
    module.Close(s)
    return before, after, out, loose


@pytest.mark.skipif(not DECK.exists(), reason="MoorDyn's test decks are not here")
def test_broken_line_end_falls_as_in_moordyn(tmp_path):
    shutil.copy(DECK, tmp_path / "lines.txt")
    shutil.copy(DECK.with_name("lines.txt.ic"), tmp_path / "lines.txt.ic")
    with stdout_to_stderr():
        ref = _scenario(moordyn, tmp_path / "lines.txt")
    ours = _scenario(pmd, tmp_path / "lines.txt")
    assert ours[:2] == ref[:2] == (6, 7)   # a new point, appended
    assert np.linalg.norm(ours[3] - ref[3]) < 0.05   # where the line broke
    for (f, end, new_point), (f_ref, end_ref, _) in zip(ours[2], ref[2]):
        assert np.all(f[:3] == 0.0) and np.all(f_ref[:3] == 0.0)   # the first fairlead holds nothing
        np.testing.assert_allclose(f[3:], f_ref[3:], rtol=0.02)    # the other two fairleads as before
        np.testing.assert_allclose(new_point, end, atol=1e-9)      # the new point is the line's end
        # the loose end swings and falls by metres; the lumped and the finite-element masses of the end
        # (and MoorDyn's explicit against the implicit step) part it from MoorDyn's by a fifth of that
        travel = np.linalg.norm(end_ref - ref[3])
        assert travel > 1.0 and np.linalg.norm(end - end_ref) < 0.2 * travel, (end, end_ref, travel)


def test_break_line_refuses_a_line_not_at_the_point(tmp_path):
    shutil.copy(DECK, tmp_path / "lines.txt")
    s = pmd.Create(str(tmp_path / "lines.txt"))
    x = [c for i in range(3) for c in pmd.GetPointPos(pmd.GetPoint(s, i + 4))]
    with pytest.raises(pmd.MoorDynError, match="not initialised"):
        pmd.BreakLine(s, pmd.GetPoint(s, 4), pmd.GetLine(s, 1))
    pmd.Init(s, x, [0.0] * 9)
    with pytest.raises(pmd.MoorDynError, match="attached"):
        pmd.BreakLine(s, pmd.GetPoint(s, 5), pmd.GetLine(s, 1))
    assert pmd.GetNumberPoints(s) == 6
    pmd.Close(s)


def _with_failure(tmp_path, row):
    text = DECK.read_text()
    head, tail = text.split("---------------------- OPTIONS", 1)
    failure = ("---------------------- FAILURE ----------------------\n"
               "FailureID  Point  Line(s)  FailTime  FailTen\n()  ()  (,)  (s or 0)  (N or 0)\n" + row + "\n")
    path = tmp_path / "failing.txt"
    path.write_text(head + failure + "---------------------- OPTIONS" + tail)
    shutil.copy(DECK.with_name("lines.txt.ic"), tmp_path / "failing.txt.ic")
    return path


def _surge(path, n=6, dt=0.25, breaks=()):
    """Fairlead 4 surged at 2 m/s; the forces on it after each step (and BreakLine after the steps in
    ``breaks``)."""
    s = pmd.Create(str(path))
    x = [c for i in range(3) for c in pmd.GetPointPos(pmd.GetPoint(s, i + 4))]
    dx = [0.0] * 9
    pmd.Init(s, x, dx)
    dx[0], t, out = 2.0, 0.0, []
    for k in range(n):
        f = pmd.Step(s, x, dx, t, dt)
        t, x[0] = t + dt, x[0] + dx[0] * dt
        if k in breaks:
            pmd.BreakLine(s, pmd.GetPoint(s, 4), pmd.GetLine(s, 1))
            f = tuple(-np.asarray(pmd.GetPointForce(pmd.GetPoint(s, 4))))
        out.append(np.array(f[:3]))
    n_points = pmd.GetNumberPoints(s)
    pmd.Close(s)
    return np.array(out), n_points


@pytest.mark.skipif(not DECK.exists(), reason="MoorDyn's test decks are not here")
def test_failure_at_a_time_is_a_break_at_that_step(tmp_path):
    """FAILURE (point 4, line 1, FailTime 1 s): the same as BreakLine after the step that reaches 1 s."""
    timed, n_timed = _surge(_with_failure(tmp_path, "1  4  1  1.0  0"))
    shutil.copy(DECK, tmp_path / "plain.txt")
    shutil.copy(DECK.with_name("lines.txt.ic"), tmp_path / "plain.txt.ic")
    manual, n_manual = _surge(tmp_path / "plain.txt", breaks=(3,))
    assert n_timed == n_manual == 7
    assert np.all(timed[3:] == 0.0) and np.all(np.abs(timed[:3, 0]) > 1e4)   # from the step ending at 1 s
    np.testing.assert_allclose(timed, manual, rtol=1e-12, atol=1e-6)


@pytest.mark.skipif(not DECK.exists(), reason="MoorDyn's test decks are not here")
def test_failure_at_a_tension(tmp_path):
    """FailTen between the static tension and the surge's peak: the line breaks at the end of the first
    step at which its force on the point reaches FailTen, and never before."""
    shutil.copy(DECK, tmp_path / "plain.txt")
    shutil.copy(DECK.with_name("lines.txt.ic"), tmp_path / "plain.txt.ic")
    intact, _ = _surge(tmp_path / "plain.txt")
    tension = np.linalg.norm(intact, axis=1)
    limit = 0.5 * (tension[0] + tension.max())
    first = int(np.argmax(tension >= limit))
    assert 0 < first < len(tension) - 1
    failing, n_points = _surge(_with_failure(tmp_path, f"1  4  1  0  {limit:.6e}"))
    assert n_points == 7
    np.testing.assert_allclose(failing[:first], intact[:first], rtol=1e-12)
    assert np.all(failing[first:] == 0.0)


def test_md_line_fail_runs_its_four_failures(case):
    """OpenFAST's md_lineFail (MoorDyn-F): a free rod on three lines and a fairlead line; failure 3 (line 3
    at R1A, 100 kN, which the 475 m chain exceeds from the start) at the first step, then failure 4 at 5 s
    (line 4 at R1B: the fairlead keeps only its 10 m line), failure 2 at 11 s, failure 1 at 15 s: one new
    point each."""
    s = pmd.Create(str(case("md_lineFail/moordyn.dat")))
    x = list(pmd.GetPointPos(pmd.GetPoint(s, 4)))
    pmd.Init(s, x, [0.0] * 3)
    t, dt, points, force = 0.0, 0.1, {}, {}
    while t < 16.0 - 1e-9:
        f = pmd.Step(s, x, [0.0] * 3, t, dt)
        t += dt
        points[round(t, 1)], force[round(t, 1)] = pmd.GetNumberPoints(s), np.linalg.norm(f)
    pmd.Close(s)
    assert [points[k] for k in (0.1, 4.9, 5.0, 10.9, 11.0, 14.9, 15.0, 16.0)] == [5, 5, 6, 6, 7, 7, 8, 8]
    w = 685.0 * 9.80665 * 10.0 * (1.0 - 1025.0 * np.pi / 4 * 0.333 ** 2 / 685.0)   # the 10 m line's weight
    assert force[4.9] > 1e6 and force[16.0] == pytest.approx(w, rel=0.1)
