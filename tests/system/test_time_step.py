"""The internal time step and its CFL number as MoorDyn defines them (dtM, CFL, GetDt/SetDt/GetCFL/SetCFL),
checked against the real MoorDyn; time schemes are accepted and change nothing of the integration."""
import logging

import numpy as np
import pytest

import pymoorfem.moordyn as pm
from pymoorfem.system import System

DECK = """--- MoorDyn input ---
----------------------- LINE TYPES ------------------------------------------
TypeName   Diam    Mass/m     EA         BA/-zeta    EI         Cd     Ca     CdAx    CaAx
(name)     (m)     (kg/m)     (N)        (N-s/-)     (N-m^2)    (-)    (-)    (-)     (-)
chain      0.1     40.0       4.0E8      -1.0        0          1.2    1.0    0.2     0.0
rope       0.2     20.0       1.0E8      -1.0        0          1.2    1.0    0.2     0.0
---------------------- POINT PROPERTIES --------------------------------
ID    Type      X       Y       Z       Mass   Volume  CdA    Ca
(#)   (-)       (m)     (m)     (m)     (kg)   (mˆ3)   (m^2)  (-)
1     Fixed     0       0       -100    0      0       0      0
2     Coupled   180     0       -10     0      0       0      0
3     Fixed     360     0       -100    0      0       0      0
---------------------- LINES ----------------------------------------
ID   LineType   AttachA  AttachB  UnstrLen  NumSegs  LineOutputs
(#)   (name)     (#)      (#)       (m)       (-)     (-)
1     chain      1        2         220       20      -
2     rope       3        2         210       30      -
---------------------- OPTIONS -----------------------------------------
{options}100           WtrDpth
------------------------- need this line --------------------------------------
"""
X0 = [180.0, 0.0, -10.0]


@pytest.fixture(autouse=True)
def quiet_options(caplog):
    caplog.set_level(logging.ERROR, logger="pymoorfem.io")


def deck(tmp_path, options=""):
    path = tmp_path / "two_lines.txt"
    path.write_text(DECK.format(options=options))
    return path


def segment_period(L, n, ea, m):
    return 2 * np.pi * (L / n) / np.sqrt(ea / m)


PERIODS = (segment_period(220, 20, 4e8, 40.0), segment_period(210, 30, 1e8, 20.0))


@pytest.mark.parametrize("options, dt", [
    ("", 0.0),                                        # one implicit step per coupling step
    ("0.002 dtM\n", 0.0),                              # MoorDyn's explicit step: not the implicit scheme's
    ("0.3 CFL\n", 0.0),
    ("0.002 dtM\n0.05 pmf_dt\n", 0.05),                # pmf_dt is the internal step
    ("0.05 pmf_dt\n", 0.05),
])
def test_internal_step_from_the_file(tmp_path, options, dt):
    s = pm.Create(str(deck(tmp_path, options)))
    assert pm.GetDt(s) == pytest.approx(dt, rel=1e-14)
    assert pm.GetCFL(s) == pytest.approx(dt / min(PERIODS), rel=1e-14)


def test_dt_and_cfl_as_the_real_moordyn(tmp_path):
    """MoorDyn's CFL of a line is dt over its segment's axial period 2π(L/N)/√(EA/m); the system's is the
    largest, and SetCFL takes the smallest step over the lines."""
    pytest.importorskip("moordyn")
    import cmoordyn
    import moordyn as md
    path = deck(tmp_path, "0.002 dtM\n")
    ours, theirs = pm.Create(str(path)), md.Create(str(path))
    pm.Init(ours, X0, [0, 0, 0])
    md.Init(theirs, X0, [0, 0, 0])
    pm.SetDt(ours, 0.002)        # the host's step (the file's dtM is MoorDyn's explicit step only)
    assert pm.GetCFL(ours) == pytest.approx(cmoordyn.get_cfl(theirs), rel=1e-12)
    for cfl in (0.5, 2.0):
        pm.SetCFL(ours, cfl)
        md.SetCFL(theirs, cfl)
        assert pm.GetDt(ours) == pytest.approx(cmoordyn.get_dt(theirs), rel=1e-12)
    pm.SetDt(ours, 0.01)
    md.SetDt(theirs, 0.01)
    assert pm.GetCFL(ours) == pytest.approx(cmoordyn.get_cfl(theirs), rel=1e-12)
    md.Close(theirs)


def test_internal_steps_are_steps_of_the_same_scheme(tmp_path):
    """One coupling step of 0.2 s in internal steps of 0.05 s is four coupling steps of 0.05 s (of one
    step each: no error control)."""
    path = deck(tmp_path, "0 pmf_time_tol\n")
    one, four = System.from_file(path), System.from_file(path)
    xd = np.array([0.5, 0.0, 0.2])
    for s in (one, four):
        s.init(X0, xd)          # moving at xd already: no acceleration of the fairlead in either
    one.set_internal_dt(0.05)
    one.step(X0, xd, 0.2)
    for k in range(4):
        four.step(np.array(X0) + 0.05 * k * xd, xd, 0.05)
    # to Newton's tolerance: the error control's shadow run (which reports the error of fixed steps)
    # refreshes the Newton factors, so the two converge to iterates a little apart
    np.testing.assert_allclose(one.state.q, four.state.q, rtol=0, atol=1e-7)
    np.testing.assert_allclose(one.forces(), four.forces(), rtol=1e-8)
    coarse = System.from_file(path)
    coarse.init(X0, xd)
    coarse.step(X0, xd, 0.2)
    assert np.max(np.abs(coarse.state.q - one.state.q)) > 1e-6   # the internal step matters


def test_any_moordyn_scheme_is_accepted_and_changes_nothing(tmp_path, capsys):
    path = deck(tmp_path, "ACA10 tScheme\n")
    s, ref = pm.Create(str(path)), pm.Create(str(path))
    assert "ACA10" in pm.GetTimeScheme(s) and "generalised-alpha" in pm.GetTimeScheme(s)
    assert pm.SetTimeScheme(s, "wilson20") == 0 and pm.SetTimeScheme(s, "rk4") == 0
    assert capsys.readouterr().err.count("pymoorfem integrates with its implicit generalised-alpha") == 1
    assert "rk4" in pm.GetTimeScheme(s)
    with pytest.raises(pm.MoorDynError) as err:
        pm.SetTimeScheme(s, "rk3")
    assert err.value.code == pm.ERRCODE_INVALID_VALUE and "rk4" in pm.GetTimeScheme(s)
    for inst in (s, ref):
        pm.Init(inst, X0, [0, 0, 0])
    assert pm.Step(s, X0, [0.1, 0, 0], 0.0, 0.1) == pm.Step(ref, X0, [0.1, 0, 0], 0.0, 0.1)


def test_invalid_dt_and_cfl_are_refused(tmp_path):
    s = pm.Create(str(deck(tmp_path)))
    for call, value in ((pm.SetDt, -1.0), (pm.SetDt, float("nan")), (pm.SetCFL, 0.0), (pm.SetCFL, -0.5)):
        with pytest.raises(pm.MoorDynError) as err:
            call(s, value)
        assert err.value.code == pm.ERRCODE_INVALID_VALUE
    assert pm.GetDt(s) == 0.0
