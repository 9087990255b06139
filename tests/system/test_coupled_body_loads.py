"""What a Coupled body reports (Step's forces and GetBodyForce, the same six numbers): side by side with the
real MoorDyn 2.7.2 on a coupled body surging harmonically with one line to the seabed and a point on it.

* The body's own Mass, Volume, CdA and Ca do not enter (MoorDyn zeroes them for a coupled body): the loads are
  those of the same deck with them set to 0, in both codes.
* A point on it carries its weight and buoyancy, its drag on the relative velocity ½ρ CdA |U − v| (U − v) (in a
  current across the surge) and its inertia −(m + ρ V Ca) a with the coupling step's acceleration; the point's
  own GetPointForce has the drag but not the inertia.

The line's own response differs between the two codes (lumped against finite elements), so the point's part is
compared as the difference from the same run without the point's properties: the line does not feel them (the
point is prescribed), so that difference is the point's load alone, in either code.
"""
import math

import numpy as np
import pytest

import pymoorfem.moordyn as ours

moordyn = pytest.importorskip("moordyn")

DECK = """--------------------- MoorDyn Input File ---------------------------
a coupled body with its own properties and a point on it, one line to the seabed
---------------------- LINE TYPES -----------------------------------
TypeName Diam Mass/m EA  BA/-zeta EI Cd  Ca  CdAx CaAx
(name)   (m)  (kg/m) (N) (N-s/-)  (-) (-) (-) (-) (-)
rope     0.05 5.0    1e7 -1.0     0  1.2 1.0 0.2  0.0
----------------------- BODIES --------------------------------------
ID Attachment X0 Y0 Z0  r0 p0 y0 Mass CG* I*   Volume CdA* Ca*
(#) (-)       (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)
1  Coupled    0  0  -10  0  0  0  {mass} 0  500  {volume}    {cda}  {ca}
---------------------- POINTS ---------------------------------------
ID Attachment X Y Z Mass Volume CdA Ca
(#) (-)       (m) (m) (m) (kg) (m^3) (m^2) (-)
1  Fixed      60 0 -50 0 0 0 0
2  Body1      1 0 0 {pmass} {pvolume} {pcda} {pca}
---------------------- LINES ----------------------------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name)  (#)     (#)     (m)      (-)     (-)
1  rope     1       2       75.0     10       -
---------------------- OPTIONS --------------------------------------
50.0   WtrDpth
1025   WtrDnsty
9.81   g
1      Currents
0.0005 dtM
0      writeLog
1      disableOutput
---------------------- need this line -------------------------------
"""
#: a uniform current of 0.4 m/s across the surge
PROFILE = "--- a uniform current\nz ux uy uz\n(m) (m/s) (m/s) (m/s)\n-60 0 0.4 0\n1 0 0.4 0\n"
BARE = dict(mass=0, volume=0, cda=0, ca=0, pmass=0, pvolume=0, pcda=0, pca=0)


def surge(t, amplitude=1.0, period=4.0):
    w = 2.0 * math.pi / period
    return [amplitude * math.sin(w * t), 0.0, -10.0, 0.0, 0.0, 0.0], [amplitude * w * math.cos(w * t)] + [0.0] * 5


def loads(module, tmp_path, steps=60, dt=0.05, **properties):
    """Step's forces on the body after each coupling step of the surge, GetBodyForce and the point's
    GetPointForce (15 columns)."""
    (tmp_path / "current_profile.txt").write_text(PROFILE)
    path = tmp_path / "coupled_body.dat"
    path.write_text(DECK.format(**{**BARE, **properties}))
    s = module.Create(str(path))
    module.Init(s, *surge(0.0))
    body, point = module.GetBody(s, 1), module.GetPoint(s, 2)
    rows = []
    for k in range(steps):
        f = list(module.Step(s, *surge(k * dt), k * dt, dt))
        rows.append(f + list(module.GetBodyForce(body)) + list(module.GetPointForce(point)))
    module.Close(s)
    return np.array(rows)


@pytest.fixture(scope="module")
def bare(tmp_path_factory):
    d = tmp_path_factory.mktemp("bare")
    return {m.__name__: loads(m, d) for m in (ours, moordyn)}


def test_the_coupled_bodys_own_properties_do_not_enter(tmp_path, bare):
    for m in (ours, moordyn):
        own = loads(m, tmp_path, mass=1000, volume=2, cda=3, ca=1)
        np.testing.assert_array_equal(own, bare[m.__name__])


def test_a_point_on_it_carries_its_drag_and_inertia_as_in_moordyn(tmp_path, bare):
    props = dict(pmass=200, pvolume=0.5, pcda=2, pca=1)
    mine = loads(ours, tmp_path, **props) - bare[ours.__name__]
    theirs = loads(moordyn, tmp_path, **props) - bare[moordyn.__name__]
    assert np.abs(theirs[:, 0]).max() > 2000.0 and np.abs(theirs[:, 1]).max() > 100.0   # drag and inertia
    np.testing.assert_allclose(mine, theirs, rtol=0, atol=1e-6 * np.abs(theirs).max())
