"""Seabed friction (MoorDyn-C's saturated damping) on a chain dragged along the seabed, against the
analytic totals and the real MoorDyn.

The chain (100 m, 20 segments, no drag) lies on the seabed between two coupled points that move
together at 0.5 m/s. Below saturation a node's friction is μ·FricDamp·|v| (MoorDyn), spread here
over its segment length, so the line's total is μ·FricDamp·v·N; saturated, it is μ times the seabed
reaction, μ w L. MoorDyn leaves out the two end nodes (their lumps go to the points without friction),
a difference of 1/N.
"""
import numpy as np
import pytest

import pymoorfem.moordyn as pm
from pymoorfem.studies.compare import stdout_to_stderr

md = pytest.importorskip("moordyn")

TEMPLATE = """--------------------- MoorDyn Input File ------------------------------------
A chain lying on the seabed, dragged along it by its two ends
---------------------- LINE TYPES -----------------------------------
TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx
(name) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)
chain 0.1 100.0 1.0e9 -1.0 0 0.0 0.0 0.0 0.0
---------------------- POINTS ---------------------------------------
ID Attachment X Y Z Mass Volume CdA Ca
(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)
1 Coupled 0.0 0.0 -50.0 0 0 0 0
2 Coupled 100.0 0.0 -50.0 0 0 0 0
---------------------- LINES ----------------------------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name) (#) (#) (m) (-) (-)
1 chain 1 2 100.0 20 -
---------------------- OPTIONS --------------------------------------
0.0005 dtM
50.0 WtrDpth
0.5 FrictionCoefficient
{fric_damp} FricDamp
{scale} StatDynFricScale
0 TmaxIC
---------------------- OUTPUTS --------------------------------------
END
---------------------- need this line -------------------------------
"""
MU, V, N, L = 0.5, 0.5, 20, 100.0


def _dragged_force(module, path):
    """Sum of the x-forces on the two points after 6 s, the speed ramped up over the first 2 s."""
    s = module.Create(str(path))
    x0 = np.array([0.0, 0.0, -50.0, L, 0.0, -50.0])
    module.Init(s, list(x0), [0.0] * 6)
    t, dt = 0.0, 0.05
    for _ in range(120):
        shift = V * (t * t / 4.0 if t < 2.0 else t - 1.0)
        x, xd = x0.copy(), np.zeros(6)
        x[[0, 3]] += shift
        xd[[0, 3]] = V * min(t / 2.0, 1.0)
        f = module.Step(s, list(x), list(xd), t, dt)
        t += dt
    module.Close(s)
    return f[0] + f[3]


@pytest.mark.parametrize("fric_damp", [200.0, 2.0e5])
def test_dragged_chain(fric_damp, tmp_path):
    path = tmp_path / "dragged.dat"
    path.write_text(TEMPLATE.format(fric_damp=fric_damp, scale=1.0))
    with stdout_to_stderr():
        ours = _dragged_force(pm, path)
        ref = _dragged_force(md, path)
    w = (100.0 - 1025.0 * np.pi / 4 * 0.1 ** 2) * 9.80665     # submerged weight [N/m]
    linear = MU * fric_damp * V * N
    saturated = MU * w * L
    assert ours < 0 and ref < 0          # friction holds the chain back
    if linear < saturated:
        assert -ours == pytest.approx(linear, rel=1e-4)
    else:
        assert -ours == pytest.approx(saturated, rel=0.02)
    # MoorDyn: the N - 1 interior nodes only
    assert -ref == pytest.approx(-ours * (N - 1) / N, rel=0.02)


@pytest.mark.parametrize("scale", [1.5, 0.8])
def test_static_over_kinetic_friction(scale, tmp_path):
    """StatDynFricScale s: the damping a|v| holds up to s·μ|f_z|, the kinetic μ|f_z| beyond. With
    FricDamp = 10800 a node's damping force is 1.2 times its kinetic friction: s = 1.5 keeps the damping
    (above the kinetic level, where s = 1 would saturate), s = 0.8 has slipped to the kinetic level."""
    fric_damp = 10800.0
    path = tmp_path / "dragged.dat"
    path.write_text(TEMPLATE.format(fric_damp=fric_damp, scale=scale))
    with stdout_to_stderr():
        ours = _dragged_force(pm, path)
        ref = _dragged_force(md, path)
    w = (100.0 - 1025.0 * np.pi / 4 * 0.1 ** 2) * 9.80665
    linear, saturated = MU * fric_damp * V * N, MU * w * L
    assert 1.15 < linear / saturated < 1.25
    expected = linear if scale > 1.2 else saturated
    assert -ours == pytest.approx(expected, rel=0.02)
    assert -ref == pytest.approx(-ours * (N - 1) / N, rel=0.02)
