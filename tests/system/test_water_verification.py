"""Whole lines in moving water and on a sloped seabed against closed forms (issue 14, item 5).

* A neutrally buoyant line held at both ends across a uniform current, with normal drag only: the drag
  per unit length is q₀ sin²ψ along the normal (q₀ = ½ρC_d d U², ψ the angle between the line and the
  current), so the tension T is uniform and T dψ/ds = q₀ sin²ψ. Integrating, x = a(cosh(b/a) − cosh(y/a))
  with a = T/q₀: a catenary whose parameter the length fixes, 2a sinh(b/a) = L.
* A taut vertical neutrally buoyant line in a linear wave (WaveKin 7, one component), no drag: the
  lateral displacement w(s, t) obeys (m + ρA C_a) w_tt − T w_ss = ρA(1 + C_a) u̇(z, t), solved from rest
  by its sine modes (the string's own), each q_n = f_n (sin ωt − (ω/ω_n) sin ω_n t)/(m_eff (ω_n² − ω²)).
* A chain stretched along the fall line of a plane seabed of slope tan α (SeafloorFile), no friction:
  with the contact along the seabed's normal the tension grows by w sin α per unit length and the chain
  sinks w cos α/(k_bot d) into the seabed; with MoorDyn-C's vertical contact the tension is uniform and
  the chain sinks w/(k_bot d) vertically. Both tensions follow from the stretch, ∫(1 + T/EA) ds₀ = D.
"""
import math

import numpy as np
import pytest
from scipy.optimize import brentq

import pymoorfem.moordyn as pm
from pymoorfem.physics.waves import wave_number

RHO, G = 1025.0, 9.80665

DECK = """--------------------- MoorDyn Input File ------------------------------------
{title}
---------------------- LINE TYPES -----------------------------------
TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx
(name) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)
line {d} {m} {ea} -0.5 0 {cd} {ca} 0.0 0.0
---------------------- POINTS ---------------------------------------
ID Attachment X Y Z Mass Volume CdA Ca
(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)
1 Fixed {a[0]} {a[1]} {a[2]} 0 0 0 0
2 Fixed {b[0]} {b[1]} {b[2]} 0 0 0 0
---------------------- LINES ----------------------------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name) (#) (#) (m) (-) (-)
1 line 1 2 {length!r} {n} -
---------------------- OPTIONS --------------------------------------
{depth} WtrDpth
3.0e6 kBot
3.0e5 cBot
{options}
---------------------- OUTPUTS --------------------------------------
END
---------------------- need this line -------------------------------
"""


def neutral_mass(d):
    """Mass per unit length [kg/m] of a line as heavy as the water it displaces."""
    return RHO * math.pi / 4.0 * d * d


def line_state(path):
    """Node positions [m] and node tension magnitudes [N] after Init (the static equilibrium)."""
    s = pm.Create(str(path))
    assert pm.Init(s, [], []) == 0
    line = pm.GetLine(s, 1)
    n = pm.GetLineN(line)
    x = np.array([pm.GetLineNodePos(line, i) for i in range(n + 1)])
    t = np.array([np.linalg.norm(pm.GetLineNodeTen(line, i)) for i in range(n + 1)])
    pm.Close(s)
    return x, t


def test_line_across_a_uniform_current_is_the_drag_catenary(tmp_path):
    d, cd, u, b, length, n = 0.1, 1.2, 0.5, 40.0, 100.0, 40
    (tmp_path / "current_profile.txt").write_text(
        "header\nheader\nz ux uy uz\n" + "".join(f"{z:g} {u} 0 0\n" for z in (-100.0, -50.0, 0.0)))
    path = tmp_path / "current.dat"
    path.write_text(DECK.format(title="a neutral line across a uniform current", d=d, m=neutral_mass(d),
                                ea=1e10, cd=cd, ca=1.0, a=(0, -b, -20), b=(0, b, -20), length=length, n=n,
                                depth=100.0, options="1 Currents\n300 TmaxIC"))
    x, tension = line_state(path)
    q0 = 0.5 * RHO * cd * d * u * u
    a = brentq(lambda a: 2.0 * a * math.sinh(b / a) - length, 1.0, 1e4)
    assert x[:, 0].max() > 0.2 * b                                        # a deep bow downstream
    np.testing.assert_allclose(x[:, 0], a * (math.cosh(b / a) - np.cosh(x[:, 1] / a)), atol=2e-4 * length)
    np.testing.assert_allclose(x[:, 2], -20.0, atol=1e-6)
    np.testing.assert_allclose(tension, q0 * a, rtol=2e-3)                 # uniform, T = q₀ a


def string_in_a_wave(s, t, *, span, bottom, tension, m_eff, load, omega, k, depth, modes=200):
    """Lateral displacement [m] of a taut string from rest under ρA(1+C_a) u̇ of a linear wave at x = 0,
    u̇ = −aω² cosh k(z+h)/sinh kh sin ωt; ``load`` = ρA(1+C_a) a ω² [N/m]."""
    fine = np.linspace(0.0, span, 4001)
    shape = -load * np.cosh(k * (bottom + fine + depth)) / math.sinh(k * depth)
    w = np.zeros((t.size, s.size))
    for j in range(1, modes + 1):
        mode = np.sin(j * math.pi * fine / span)
        f = 2.0 / span * np.trapezoid(shape * mode, fine)
        wn = j * math.pi / span * math.sqrt(tension / m_eff)
        q = f / (m_eff * (wn ** 2 - omega ** 2)) * (np.sin(omega * t) - omega / wn * np.sin(wn * t))
        w += np.outer(q, np.sin(j * math.pi * s / span))
    return w


def test_vertical_neutral_line_in_a_wave_follows_linear_theory(tmp_path):
    d, ca, ea, tension, depth, bottom, top, n = 0.1, 1.0, 1e7, 6000.0, 50.0, -45.0, -5.0, 40
    a, period = 0.1, 8.0
    omega = 2.0 * math.pi / period
    (tmp_path / "wave_frequencies.txt").write_text(f"0.0 0.0 0.0\n{omega!r} 0.0 {a}\n")   # ζ = a cos(kx − ωt)
    span = top - bottom
    path = tmp_path / "wave.dat"
    path.write_text(DECK.format(title="a taut vertical neutral line in a wave", d=d, m=neutral_mass(d), ea=ea,
                                cd=0.0, ca=ca, a=(0, 0, bottom), b=(0, 0, top), length=span / (1 + tension / ea),
                                n=n, depth=depth, options="7 WaveKin\n10 TmaxIC"))
    sim = pm.Create(str(path))
    assert pm.Init(sim, [], []) == 0
    line = pm.GetLine(sim, 1)
    dt, steps = 0.02, 800
    probes = [n // 4, n // 2, 3 * n // 4]
    got = np.zeros((steps, len(probes)))
    t = 0.0
    for step in range(steps):
        pm.Step(sim, [], [], t, dt)
        t += dt
        got[step] = [pm.GetLineNodePos(line, i)[0] for i in probes]
    pm.Close(sim)
    k = wave_number(omega, G, depth)
    area = math.pi / 4.0 * d * d
    times = dt * np.arange(1, steps + 1)
    want = string_in_a_wave(np.array(probes) * span / n, times, span=span, bottom=bottom, tension=tension,
                            m_eff=RHO * area * (1.0 + ca), load=RHO * area * (1.0 + ca) * a * omega ** 2,
                            omega=omega, k=k, depth=depth)
    scale = np.abs(want).max()
    assert scale > 0.01                                                    # centimetres of sway
    assert np.abs(got - want).max() < 0.015 * scale                       # 0.9 % measured


SLOPE, BED_AT_0 = 0.1, -50.0


def sloped_deck(tmp_path, contact):
    """A chain from (0, 0, −50) to (100, 0, −40) along the fall line of z = −50 + 0.1 x."""
    xs, ys = (-20.0, 120.0), (-10.0, 10.0)
    rows = "".join(f"{x} {y} {BED_AT_0 + SLOPE * x}\n" for x in xs for y in ys)
    bed = tmp_path / "slope.txt"
    bed.write_text(f"2 2\n{xs[0]} {xs[1]}\n{ys[0]} {ys[1]}\n" + rows)
    span = math.hypot(100.0, 100.0 * SLOPE)
    path = tmp_path / f"slope_{contact}.dat"
    opts = f"{bed} SeafloorFile\n0.0 FrictionCoefficient\n{contact} pmf_seabed_contact\n10 TmaxIC"
    path.write_text(DECK.format(title="a chain on a slope", d=0.1, m=100.0, ea=1e8, cd=0.0, ca=0.0,
                                a=(0, 0, BED_AT_0), b=(100, 0, BED_AT_0 + 10), length=span - 0.03, n=40,
                                depth=60.0, options=opts))
    return path, span - 0.03, span


@pytest.mark.parametrize("contact", ["normal", "vertical"])
def test_chain_on_a_slope_in_equilibrium(tmp_path, contact):
    path, length, span = sloped_deck(tmp_path, contact)
    x, tension = line_state(path)
    ea, kd = 1e8, 3.0e6 * 0.1
    w = (100.0 - neutral_mass(0.1)) * G
    sin_a, cos_a = SLOPE / math.hypot(1.0, SLOPE), 1.0 / math.hypot(1.0, SLOPE)
    s0 = np.linspace(0.0, length, x.shape[0])
    height = BED_AT_0 + SLOPE * x[:, 0] - x[:, 2]                         # below the seabed, vertically [m]
    inner = slice(3, -3)
    if contact == "normal":
        t_a = ea * (span - length) / length - w * sin_a * length / 2.0
        want = t_a + w * sin_a * s0
        np.testing.assert_allclose(height[inner] * cos_a, w * cos_a / kd, rtol=2e-3)
    else:
        want = np.full_like(s0, ea * (span - length) / length)
        np.testing.assert_allclose(height[inner], w / kd, rtol=2e-3)
    assert want.min() > 1e4
    np.testing.assert_allclose(tension[1:-1], want[1:-1], rtol=2e-3)
    np.testing.assert_allclose(x[:, 1], 0.0, atol=1e-9)
