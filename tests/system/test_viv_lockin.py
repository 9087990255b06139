"""VIV lock-in of lines, verified against what the physics and the model predict (pymoorfem.physics.viv).

1. A taut vertical string in a uniform current U across it: its first natural frequency in water
   f₁ = (1/2L) √(T/(m + ρ_w A Ca)) is set inside the model's synchronisation range [cF − dF, cF + dF] U/D
   (MoorDyn's defaults: 0.10 … 0.26); the line locks in: it vibrates across the flow at f₁ (within 3 %),
   an effective Strouhal number f D/U = 0.19 inside the published range of subcritical flow around a
   circular cylinder (St ≈ 0.17 … 0.22) and inside the synchronisation range. With f₁ beyond the range
   (f₁ three times higher) nothing locks in: the string's response stays below a tenth of the locked one.
2. MoorDyn's own VIV case (Thorsen's catenary riser in 0.2 m/s, r-test-cases/mdc_viv): after 10 s its
   fairlead tension oscillates at twice the cross-flow frequency; MoorDyn's test asks for the period
   1/(2·1.04 Hz) within 0.01 s; the cross-flow frequency this makes, f D/U, is inside the synchronisation
   range. Then a state serialized mid-run goes on exactly as the run it was taken from.
"""
import logging
import time

import numpy as np
import pytest

import pymoorfem.moordyn as pm

log = logging.getLogger(__name__)

RHO, D, U, CA, MASS, LENGTH = 1025.0, 0.05, 0.5, 1.0, 4.0, 20.0
M_EFF = MASS + RHO * np.pi * D ** 2 / 4 * CA


def _string(tmp_path, tension: float, name: str):
    ea = 100.0 * tension                                      # 1 % strain
    text = f"""taut vertical string across a uniform current
---------------------- LINE TYPES -----------------------------------
TypeName  Diam  Mass/m  EA    BA/-zeta  EI  Cd   Ca   CdAx  CaAx  Cl
(name)    (m)   (kg/m)  (N)   (N-s/-)   (-) (-)  (-)  (-)   (-)   (-)
string    {D}   {MASS}  {ea}  -0.5      0   1.2  {CA} 0     0     0.8
---------------------- POINTS ---------------------------------------
ID  Attachment  X    Y    Z      Mass  Volume  CdA  Ca
(#)   (-)       (m)  (m)  (m)    (kg)  (m^3)   (m^2) (-)
1   Fixed       0.0  0.0  -22.0  0     0       0    0
2   Fixed       0.0  0.0  {-22.0 + LENGTH * 1.01}  0  0  0    0
---------------------- LINES ----------------------------------------
ID  LineType  AttachA  AttachB  UnstrLen  NumSegs  LineOutputs
(#)  (name)   (#)      (#)      (m)       (-)      (-)
1   string    1        2        {LENGTH}  20       -
---------------------- OPTIONS --------------------------------------
0     g
{RHO}  rho
30    WtrDpth
1     Currents
--------------------- need this line --------------------------------
"""
    folder = tmp_path / name
    folder.mkdir()
    (folder / "current_profile.txt").write_text("steady current\nz ux uy uz\n(m) (m/s) (m/s) (m/s)\n"
                                                f"-30.0 {U} 0 0\n0.0 {U} 0 0\n")
    path = folder / "string.txt"
    path.write_text(text)
    return path


def _cross_flow(path, t_end: float, dt: float):
    """Times [s] and the mid node's cross-flow displacement y [m] of a run, and its wall time [s]."""
    s = pm.Create(str(path))
    pm.Init(s, [], [])
    line = pm.GetLine(s, 1)
    mid = pm.GetLineNumberNodes(line) // 2
    times, y = [], []
    start = time.perf_counter()
    for k in range(int(round(t_end / dt))):
        pm.Step(s, [], [], k * dt, dt)
        times.append((k + 1) * dt)
        y.append(pm.GetLineNodePos(line, mid)[1])
    wall = time.perf_counter() - start
    pm.Close(s)
    return np.array(times), np.array(y), wall


def _frequency(t, y):
    """The mean frequency [Hz] of y from its upward zero crossings (linearly interpolated)."""
    y = y - y.mean()
    k = np.where((y[:-1] < 0) & (y[1:] >= 0))[0]
    crossings = t[k] - y[k] * (t[k + 1] - t[k]) / (y[k + 1] - y[k])
    return (len(crossings) - 1) / (crossings[-1] - crossings[0])


def test_taut_string_locks_in_at_its_natural_frequency_within_the_strouhal_range(tmp_path):
    f1 = 1.9                                            # [Hz], St = f1 D/U = 0.19
    tension = (2 * LENGTH * f1) ** 2 * M_EFF            # f1 = (1/2L) sqrt(T/m_eff)
    t, y, wall = _cross_flow(_string(tmp_path, tension, "locked"), 16.0, 0.01)
    late = t > 8.0
    f = _frequency(t[late], y[late])
    amplitude = 0.5 * (y[late].max() - y[late].min())
    strouhal = f * D / U
    log.info("locked string: f = %.4f Hz (f1 = %.4f), St = %.4f, A/D = %.3f; 16 s in %.1f s", f, f1, strouhal,
             amplitude / D, wall)
    assert f == pytest.approx(f1, rel=0.03)
    assert 0.17 <= strouhal <= 0.22 and 0.10 <= strouhal <= 0.26
    assert 0.1 < amplitude / D < 2.0                    # a lock-in amplitude (of order one diameter)

    stiff = (2 * LENGTH * 3 * f1) ** 2 * M_EFF         # f1' = 5.7 Hz, beyond (cF + dF) U/D = 2.6 Hz
    t2, y2, _ = _cross_flow(_string(tmp_path, stiff, "free"), 8.0, 0.01)
    late = t2 > 4.0
    free = 0.5 * (y2[late].max() - y2[late].min())
    log.info("stiff string: A/D = %.4f", free / D)
    assert free < 0.1 * amplitude


@pytest.mark.slow
def test_moordyn_viv_case_fairlead_period(case):
    """MoorDyn's viv deck (its tests/viv.cpp asks for the period 1/(2·1.04) s within 0.01 s after 10 s)."""
    path = case("mdc_viv/viv.txt")
    s = pm.Create(str(path))
    pm.Init(s, [], [])
    line = pm.GetLine(s, 1)
    dt, times, tension = 0.01, [], []
    start = time.perf_counter()
    for k in range(1500):
        pm.Step(s, [], [], k * dt, dt)
        times.append((k + 1) * dt)
        tension.append(pm.GetLineFairTen(line))
    wall = time.perf_counter() - start
    times, tension = np.array(times), np.array(tension)
    late = times > 10.0
    period = 1.0 / _frequency(times[late], tension[late])
    cross_flow = 0.5 / period
    log.info("viv deck: fairlead period %.4f s (MoorDyn's target %.4f), cross-flow %.3f Hz, f D/U = %.3f; "
             "15 s in %.1f s", period, 1 / (2 * 1.04), cross_flow, cross_flow * 0.024 / 0.2, wall)
    assert period == pytest.approx(1 / (2 * 1.04), abs=0.01)
    assert 0.10 <= cross_flow * 0.024 / 0.2 <= 0.26

    # a state serialized mid-run goes on as the run itself
    data = pm.Serialize(s)
    ahead = []
    for k in range(1500, 1510):
        pm.Step(s, [], [], k * dt, dt)
        ahead.append(pm.GetLineFairTen(line))
    pm.Deserialize(s, data)
    again = []
    for k in range(1500, 1510):
        pm.Step(s, [], [], k * dt, dt)
        again.append(pm.GetLineFairTen(line))
    pm.Close(s)
    assert again == ahead


def test_line_file_v_columns_are_the_lift_on_moordyns_nodes(case):
    """The ``V`` flag writes MoorDyn's Node<i>Vx/Vy/Vz [N]: zero at the two end nodes, elsewhere across the
    line and the flow (⊥ the node tangent and the relative velocity) with |V| ≤ ½ ρ_w d Cl |v_n|² l, and at
    the first output the phases 2π i/N of the start (cos φ from V against (L1))."""
    path = case("mdc_viv/viv.txt")
    text = path.read_text().replace("23.71      100        -", "23.71      100        pvV").replace(
        "0.001    dtOut", "0.01     dtOut")
    path.write_text(text)
    s = pm.Create(str(path))
    pm.Init(s, [], [])
    pm.Step(s, [], [], 0.0, 0.01)
    pm.Close(s)
    out = path.parent / "viv_Line1.out"
    header = out.read_text().splitlines()[0].split()
    assert header[1 + 6 * 101:1 + 6 * 101 + 3] == ["Node0Vx", "Node0Vy", "Node0Vz"]
    row = np.loadtxt(out, skiprows=2, ndmin=2)[-1]
    x, v, lift = (row[1 + 303 * k:1 + 303 * (k + 1)].reshape(101, 3) for k in range(3))
    assert np.all(lift[[0, -1]] == 0.0) and np.abs(lift[1:-1]).max() > 0.0
    q = x[2:] - x[:-2]
    q /= np.linalg.norm(q, axis=1)[:, None]
    vr = np.array([0.2, 0.0, 0.0]) - v[1:-1]
    vn = vr - np.sum(vr * q, axis=1)[:, None] * q
    across = np.cross(q, vn)
    amplitude = 0.5 * 1000.0 * 0.024 * 0.7 * np.linalg.norm(vn, axis=1) * np.linalg.norm(across, axis=1) * 0.2371
    cos_phase = np.sum(lift[1:-1] * across, axis=1) / np.linalg.norm(across, axis=1) / amplitude
    assert np.allclose(np.cross(lift[1:-1], across), 0.0, atol=1e-9 * np.abs(lift).max())
    i = np.arange(1, 100)
    # over 0.01 s the phase moves by φ̇ Δt ≤ 2π (cF + dF)(|v_n|/d) Δt from 2π i/N
    # (where the flow is across the line: on the seabed v_n ≈ 0 and the printed digits cannot say)
    speed = np.linalg.norm(vn, axis=1)
    bound = 2 * np.pi * 0.26 * speed / 0.024 * 0.01
    moved = np.abs(cos_phase - np.cos(2 * np.pi * i / 100))[speed > 0.05]
    assert np.count_nonzero(speed > 0.05) > 50
    assert np.all(moved <= bound[speed > 0.05] + 1e-6) and moved.max() > 0.1 * bound.max()
