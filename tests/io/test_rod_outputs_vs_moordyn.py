"""Rod files (``<base>_Rod<n>.out``) side by side with the real MoorDyn (the moordyn package, 2.7.2): a coupled
rod held still, tilted through the surface, in a regular wave (WaveKin 7) over a steady current profile
(Currents 1), written with every RodOutputs flag MoorDyn knows (``pvUDctsd``) and with only those that add no
column in MoorDyn-C 2.7.2 (``Dctsd``).

The header and units rows are MoorDyn's, character for character, and so is the number of rows. Positions
and velocities are the held rod's (but in MoorDyn's first row, see below). The water's velocity U at the nodes: MoorDyn evaluates its kinematics at
each stage of its RK2 step and reports those of its last one, at the middle of its last internal step,
dtM/2 = 5e-4 s before the row's time; ours is taken at the row's time. Moved on by that lag (U + (dtM/2)
dU/dt, dU/dt by central differences of its rows, Δt = 0.02 s), MoorDyn's U agrees with ours to 8e-8 of the
largest U (the lag times the error of that estimate, (ωΔt)²/6 = 2.4e-5 of dU/dt at ω = 0.6 rad/s); 1e-6 is
asserted, and 5e-4 without the correction (1.7e-4 found). MoorDyn's first row (t = 0, before it has stepped) holds U = 0: it has not evaluated the water yet;
ours holds the water at t = 0 (rod_water_velocities); its interior nodes are there still where the file
puts them, before the coupled pose moves them.
"""
import numpy as np
import pytest

moordyn = pytest.importorskip("moordyn")
import pymoorfem.moordyn as ours  # noqa: E402  (after the skip: the comparison needs MoorDyn)

from pymoorfem.system.recording import rod_water_velocities  # noqa: E402

WAVE = "0.0 0.0 0.0\n0.6 1.0 0.0\n"
CURRENT = """--------------------- MoorDyn steady currents File ----------------------------------
Tabulated file with the water currents components
z (m), ux (m/s), uy (m/s), uz (m/s)
-40.0 0.2 0.1 0
-10.0 0.5 0.2 0
0.0 0.8 0.3 0
"""
DT, LAG = 0.02, 0.5e-3


def deck(flags: str) -> str:
    return f"""--------------------- MoorDyn Input File ------------------------------------
a coupled rod held still through the surface, in a regular wave over a current profile
---------------------- ROD TYPES ------------------------------------
TypeName      Diam     Mass/m    Cd     Ca      CdEnd    CaEnd
(name)        (m)      (kg/m)    (-)    (-)     (-)      (-)
pile          1.2      800.0     1.1    0.9     0.7      0.6
---------------------- RODS ----------------------------------------
ID   RodType  Attachment  Xa    Ya    Za    Xb    Yb    Zb   NumSegs  RodOutputs
(#)  (name)    (#/key)    (m)   (m)   (m)   (m)   (m)   (m)  (-)       (-)
1      pile     Coupled    0     0    -10    4    0     3    3       {flags}
---------------------- OPTIONS -----------------------------------------
0.001         dtM
1025.0        WtrDnsty
9.81          g
40            WtrDpth
0.0           TmaxIC
7             WaveKin
1             Currents
------------------------- need this line --------------------------------------
"""


def run(module, directory, flags, steps=60):
    """Write the deck and the water files into ``directory``, run the rod held still; the rod file's lines."""
    directory.mkdir()
    (directory / "wave_frequencies.txt").write_text(WAVE)
    (directory / "current_profile.txt").write_text(CURRENT)
    path = directory / "rod.txt"
    path.write_text(deck(flags))
    axis = np.array([4.0, 0.0, 13.0]) / np.hypot(4.0, 13.0)
    x, v = np.concatenate([[0.0, 0.0, -10.0], axis]), np.zeros(6)
    system = module.Create(str(path))
    module.Init(system, x, v)
    water0 = rod_water_velocities(system.system, 0, 0.0) if module is ours else None
    t = 0.0
    for _ in range(steps):
        module.Step(system, x, v, t, DT)
        t += DT
    module.Close(system)
    return (directory / "rod_Rod1.out").read_text().splitlines(), water0


def test_rod_file_with_every_flag_is_moordyns(tmp_path):
    theirs, _ = run(moordyn, tmp_path / "moordyn", "pvUDctsd")
    mine, water0 = run(ours, tmp_path / "ours", "pvUDctsd")
    assert mine[:2] == theirs[:2]                   # names and units, as MoorDyn writes them
    names = theirs[0].split()
    assert names[:2] == ["Time", "Node0px"] and names[25:28] == ["Node0Ux", "Node0Uy", "Node0Uz"]
    assert len(names) == 1 + 3 * 3 * 4              # p, v, U of 4 nodes; D c t s d add nothing
    assert len(mine) == len(theirs) == 2 + 61
    a = np.array([row.split() for row in theirs[2:]], float)
    b = np.array([row.split() for row in mine[2:]], float)
    np.testing.assert_array_equal(b[:, 0], a[:, 0])
    # the held rod's nodes, at rest (MoorDyn's t = 0 row has its interior nodes where the file puts them,
    # between end A and the file's end B, before the coupled pose moves them; its ends are the pose's)
    np.testing.assert_allclose(b[1:, 1:25], a[1:, 1:25], rtol=1e-7, atol=1e-9)
    np.testing.assert_allclose(b[0, [1, 2, 3, 10, 11, 12]], a[0, [1, 2, 3, 10, 11, 12]], rtol=1e-7, atol=1e-9)
    U_theirs, U_mine = a[:, 25:], b[:, 25:]
    assert np.all(U_theirs[0] == 0.0)               # MoorDyn: no water evaluated before its first step
    np.testing.assert_allclose(U_mine[0], water0.ravel(), rtol=1e-7)
    scale = np.abs(U_theirs).max()
    assert np.ptp(U_theirs[1:, 0]) > 0.1 and scale > 0.5   # the wave swings U; the current sets its mean
    moved_on = U_theirs + LAG * np.gradient(U_theirs, DT, axis=0)
    assert np.abs(U_mine - moved_on)[2:-1].max() <= 1e-6 * scale
    assert np.abs(U_mine - U_theirs)[1:].max() <= 5e-4 * scale


def test_rod_file_of_flags_without_columns_is_moordyns(tmp_path):
    theirs, _ = run(moordyn, tmp_path / "moordyn", "Dctsd", steps=5)
    mine, _ = run(ours, tmp_path / "ours", "Dctsd", steps=5)
    assert [row.split() for row in theirs[:2]] == [["Time"], ["(s)"]]
    assert mine == theirs
