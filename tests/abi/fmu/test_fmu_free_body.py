"""A free body's state as FMU outputs (issue 12): ``body<i>_x … _vyaw`` equal MoorDyn's GetBodyState of the
same system driven directly, step by step, while a coupled point surges the line the body hangs on."""
from __future__ import annotations

import fmpy
import numpy as np
import pytest

from fmu_helpers import communication_points, surge, surge_signal
from pymoorfem.abi.fmu_build import build_fmu
from pymoorfem.abi.fmu_variables import variables
from pymoorfem.io.moordyn_input import read

pm = pytest.importorskip("pymoorfem.moordyn")

FREE_BODY = """\
--------------------- MoorDyn Input File ---------------------------
a free body hanging from a coupled point by one line
---------------------- LINE TYPES -----------------------------------
TypeName Diam Mass/m EA  BA/-zeta EI Cd  Ca  CdAx CaAx
(name)   (m)  (kg/m) (N) (N-s/-)  (-) (-) (-) (-) (-)
rope     0.05 5.0    1e7 -1.0     0  1.2 1.0 0.2  0.0
----------------------- BODIES --------------------------------------
ID Attachment X0 Y0 Z0  r0 p0 y0 Mass CG* I*   Volume CdA* Ca*
(#) (-)       (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)
1  Free       0  0  -30  0  0  0  2000 0  500  0.5    2.0  1.0
---------------------- POINTS ---------------------------------------
ID Attachment X Y Z Mass Volume CdA Ca
(#) (-)       (m) (m) (m) (kg) (m^3) (m^2) (-)
1  Coupled    0 0 -5  0 0 0 0
2  Body1      0.5 0 0.5 0 0 0 0
---------------------- LINES ----------------------------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name)  (#)     (#)     (m)      (-)     (-)
1  rope     1       2       24.0     8       -
---------------------- OPTIONS --------------------------------------
100.0  WtrDpth
1      disableOutput
---------------------- need this line -------------------------------
"""

STATE = ("x", "y", "z", "roll", "pitch", "yaw", "vx", "vy", "vz", "vroll", "vpitch", "vyaw")


def test_free_body_state_outputs_follow_get_body_state(tmp_path, monkeypatch):
    path = tmp_path / "free_body.dat"
    path.write_text(FREE_BODY)
    names = [v.name for v in variables(read(path)) if v.causality.value == "output"]
    assert names[-12:] == [f"body1_{c}" for c in STATE]
    fmu = build_fmu(path, tmp_path / "free_body.fmu", 2)
    monkeypatch.setenv("PYMOORFEM_FMU_BACKEND", "pymoorfem.moordyn")
    h, stop = 0.1, 1.0
    times = communication_points(0.0, stop, h)
    inputs = {"point1_x": 0.0, "point1_y": 0.0, "point1_z": -5.0, "point1_vx": 0.0, "point1_vy": 0.0,
              "point1_vz": 0.0}
    res = fmpy.simulate_fmu(str(fmu), start_time=0.0, stop_time=stop, step_size=h, output_interval=h,
                            input=surge_signal(inputs, ["point1_x"], times), output=[f"body1_{c}" for c in STATE])
    # the same system driven directly
    s = pm.Create(str(path))
    a, b = surge(times[0])
    pm.Init(s, [a, 0.0, -5.0], [b, 0.0, 0.0])
    pm.Step(s, [a, 0.0, -5.0], [b, 0.0, 0.0], times[0], 0.0)     # as the FMU does after Init
    body = pm.GetBody(s, 1)
    expected = []
    for k, t in enumerate(times):
        if k:
            a, b = surge(times[k - 1])
            pm.Step(s, [a, 0.0, -5.0], [b, 0.0, 0.0], times[k - 1], t - times[k - 1])
        r, v = pm.GetBodyState(body)
        expected.append(list(r) + list(v))
    pm.Close(s)
    got = np.column_stack([res[f"body1_{c}"] for c in STATE])
    expected = np.array(expected)
    assert np.ptp(expected[:, 0]) > 1e-3          # the surge swings the body
    np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-9)


COUPLED_RODS = """\
--------------------- MoorDyn Input File ---------------------------
a coupled rod and a coupled pinned rod, each on one line to the seabed
---------------------- LINE TYPES -----------------------------------
TypeName Diam Mass/m EA  BA/-zeta EI Cd  Ca  CdAx CaAx
(name)   (m)  (kg/m) (N) (N-s/-)  (-) (-) (-) (-) (-)
rope     0.05 5.0    1e7 -1.0     0  1.2 1.0 0.2  0.0
---------------------- ROD TYPES ------------------------------------
TypeName Diam Mass/m Cd Ca CdEnd CaEnd
(name) (m) (kg/m) (-) (-) (-) (-)
pole 0.5 50 1.0 1.0 0.5 0.5
---------------------- RODS -----------------------------------------
ID RodType Attachment Xa Ya Za Xb Yb Zb NumSegs RodOutputs
(#) (name) (#/key) (m) (m) (m) (m) (m) (m) (-) (-)
1 pole Coupled 0 0 -5 0 0 -15 4 -
2 pole CoupledPinned 20 0 -5 22 0 -15 4 -
---------------------- POINTS ---------------------------------------
ID Attachment X Y Z Mass Volume CdA Ca
(#) (-)       (m) (m) (m) (kg) (m^3) (m^2) (-)
1  Fixed      40 0 -100 0 0 0 0
2  Fixed      -20 0 -100 0 0 0 0
---------------------- LINES ----------------------------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name)  (#)     (#)     (m)      (-)     (-)
1  rope     1       R2B     95.0     8       -
2  rope     2       R1B     95.0     8       -
---------------------- OPTIONS --------------------------------------
100.0  WtrDpth
1      disableOutput
---------------------- need this line -------------------------------
"""


def test_coupled_rods_are_inputs_and_their_loads_outputs(tmp_path, monkeypatch):
    """Coupled rods (6 DOFs) and CoupledPinned rods (3: end A) are FMU inputs in MoorDyn's order (bodies, rods,
    points); their loads equal what the backend returns when driven directly."""
    path = tmp_path / "rods.dat"
    path.write_text(COUPLED_RODS)
    vs = variables(read(path))
    inputs = [v.name for v in vs if v.causality.value == "input"]
    assert inputs[:9] == [f"rod1_{c}" for c in ("x", "y", "z", "roll", "pitch", "yaw")] + ["rod2_x", "rod2_y",
                                                                                           "rod2_z"]
    fmu = build_fmu(path, tmp_path / "rods.fmu", 3)
    monkeypatch.setenv("PYMOORFEM_FMU_BACKEND", "pymoorfem.moordyn")
    h, stop = 0.1, 0.5
    times = communication_points(0.0, stop, h)
    start = {v.name: float(v.start) for v in vs if v.causality.value == "input"}
    loads = [v.name for v in vs if v.causality.value == "output" and "tension" not in v.name]
    res = fmpy.simulate_fmu(str(fmu), start_time=0.0, stop_time=stop, step_size=h, output_interval=h,
                            input=surge_signal(start, ["rod1_x", "rod2_x"], times), output=loads)
    s = pm.Create(str(path))
    x0 = np.array(list(start.values())[:9])

    def host(t):
        a, b = surge(t)
        x, xd = x0.copy(), np.zeros(9)
        x[[0, 6]] += a
        xd[[0, 6]] = b
        return list(x), list(xd)

    pm.Init(s, *host(times[0]))
    expected = [pm.Step(s, *host(times[0]), times[0], 0.0)]
    for t0, t1 in zip(times[:-1], times[1:]):
        expected.append(pm.Step(s, *host(t0), t0, t1 - t0))
    pm.Close(s)
    expected = np.array(expected)
    got = np.column_stack([res[n] for n in loads])
    assert np.ptp(expected[:, 0]) > 1.0           # the surge changes the loads
    np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max())
