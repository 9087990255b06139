"""The paper's test cases, built once for the tests, the reproduction commands and the benchmarks.

* :func:`static_rope`: §4.2, the parabolic hanging rope (Eq. 54 with the erratum of the physics
  notes: X(r) = [r, ½(1 − r) − sin(πr)/7], B = [0, −2000] N/m³, A = 0.01 m², E = 10⁴ Pa, ν = 0);
* :func:`taut_line`: §2.6 / §4.1 / §4.3 and Table 1, the pre-stretched vertical line;
* :func:`paper_catenary`: §4.4 and Table 3, the DeepCwind chain.

All are set in 3-D: the paper's 2-D plane is the x–z plane (z up).
"""
from __future__ import annotations

import numpy as np

from ..physics.ends import FixedEnd, HarmonicMotion, PrescribedEnd
from ..fem.basis import LineBasis
from ..fem.mesh import Mesh1D
from ..system.line import LineSolver
from ..physics.cable import Cable
from ..physics.environment import Environment
from ..physics.materials import MoorDynLinear, SaintVenantKirchhoff
from ..physics.reference_curves import parametric, straight
from ..physics.section import LineSection

__all__ = ["static_rope", "taut_line", "paper_catenary", "TAUT", "CATENARY"]


def rope_curve(r):
    """Eq. (54), corrected: the printed 1/π gives L₀ = 1.29174…, 1/7 gives the stated L₀ = 1.15400…"""
    r = np.asarray(r, dtype=float)
    return np.stack([r, 0.5 * (1.0 - r) - np.sin(np.pi * r) / 7.0], axis=1)


def static_rope(order: int = 2, n_elements: int = 500, n_quad: int | None = None) -> LineSolver:
    """§4.2: the rope between (0, 0.5) and (1, 0) under B = [0, −2000] N/m³ (Saint Venant–Kirchhoff)."""
    curve = parametric(rope_curve)
    basis = LineBasis.build(Mesh1D.uniform(1.0, n_elements, order), curve, n_quad=n_quad)
    area, young = 0.01, 1.0e4
    section = LineSection(diameter=np.sqrt(4 * area / np.pi), mass_per_length=1.0,
                          material=SaintVenantKirchhoff(young * area), area=area)
    cable = Cable(basis, section, Environment(), body_force=[0.0, 0.0, -2000.0 * area])
    ends = curve(np.array([0.0, 1.0]))
    return LineSolver(cable, FixedEnd(ends[0]), FixedEnd(ends[1]))


# Table 1
TAUT = dict(length=100.0, ea=10.0e6, mass_per_length=14.145, area=0.01)


def taut_line(order: int = 2, n_elements: int = 100, eps0: float = 0.01, fairlead=None, cd: float = 0.0,
              law: str = "svk", rho_inf: float = 0.0, rtol: float = 1e-8) -> LineSolver:
    """The vertical taut line of Table 1, anchor at the origin, reference X = [0, 0, r], r ∈ [0, L₀].

    ``fairlead`` is the end condition at r = L₀ (default: held at the pre-stretched (0, 0, L₀(1 + ε₀)));
    body forces are neglected (§4.3). ``cd`` adds the small drag of §4.3.1 (on d = √(4A/π), still water).
    """
    L0 = TAUT["length"]
    basis = LineBasis.build(Mesh1D.uniform(L0, n_elements, order), straight([0, 0, 0], [0, 0, 1], L0))
    material = SaintVenantKirchhoff(TAUT["ea"]) if law == "svk" else MoorDynLinear(TAUT["ea"])
    section = LineSection(diameter=np.sqrt(4 * TAUT["area"] / np.pi), mass_per_length=TAUT["mass_per_length"],
                          material=material, cd=cd, area=TAUT["area"])
    cable = Cable(basis, section, Environment(), body_force=[0.0, 0.0, 0.0])
    if fairlead is None:
        fairlead = FixedEnd([0.0, 0.0, L0 * (1.0 + eps0)])
    return LineSolver(cable, FixedEnd([0.0, 0.0, 0.0]), fairlead, rho_inf=rho_inf, rtol=rtol)


def taut_fairlead_motion(a_p: float, f_p: float, eps0: float = 0.01, ramp_cycles: float = 0.0) -> PrescribedEnd:
    """u_FL = [a_p sin(2π f_p t), ε₀ L₀] (Eq. 34b), optionally ramped."""
    L0 = TAUT["length"]
    return PrescribedEnd(HarmonicMotion((0.0, 0.0, L0 * (1.0 + eps0)), (a_p, 0.0, 0.0), f_p, ramp_cycles))


def linear_frequency(n: int, eps0: float = 0.01) -> float:
    """Eq. (53): f_n = n/(2L₀) √(EA ε₀ / ρ₀A) [Hz]."""
    return n / (2 * TAUT["length"]) * np.sqrt(TAUT["ea"] * eps0 / TAUT["mass_per_length"])


# Table 3 (depth 200 m: the fairlead at (796.7, 186.0) above the anchor is at z = −14 m)
CATENARY = dict(diameter=0.0766, mass_per_length=113.35, ea=753.6e6, length=835.35, cd=2.0, cdax=0.4,
                kb=3.0e6, cb=3.0e5, depth=200.0, anchor=(0.0, 0.0, -200.0), fairlead=(796.7, 0.0, -14.0))


def paper_catenary(order: int = 2, n_elements: int = 100, law: str = "moordyn", fairlead=None,
                   rho_inf: float = 0.0, rtol: float = 1e-8, ca: float = 0.0, caax: float = 0.0,
                   ba: float = 0.0) -> LineSolver:
    """The Table 3 chain (no added mass, as in the paper, unless ``ca``/``caax`` are given)."""
    c = CATENARY
    A, B = np.array(c["anchor"]), np.array(c["fairlead"])
    basis = LineBasis.build(Mesh1D.uniform(c["length"], n_elements, order), straight(A, B, c["length"]))
    material = MoorDynLinear(c["ea"], ba) if law == "moordyn" else SaintVenantKirchhoff(c["ea"], ba)
    section = LineSection(c["diameter"], c["mass_per_length"], material, cd=c["cd"], cdax=c["cdax"],
                          ca=ca, caax=caax)
    env = Environment(depth=c["depth"], seabed_stiffness=c["kb"], seabed_damping=c["cb"])
    cable = Cable(basis, section, env)
    return LineSolver(cable, FixedEnd(A), FixedEnd(B) if fairlead is None else fairlead,
                      rho_inf=rho_inf, rtol=rtol)


def catenary_surge(a_p: float, f_p: float, ramp_cycles: float = 5.0) -> PrescribedEnd:
    """Harmonic surge of the Table 3 fairlead, ramped over ``ramp_cycles`` periods (§4.4)."""
    return PrescribedEnd(HarmonicMotion(CATENARY["fairlead"], (a_p, 0.0, 0.0), f_p, ramp_cycles))


def paper_catenary_moordyn_input(n_segments: int = 100, ba: float = -1.0, dtm: float = 3.0e-3,
                                 ca: float = 0.0, caax: float = 0.0, extra_options: str = "") -> str:
    """The Table 3 line as a MoorDyn v2 input file: fixed anchor (point 1), coupled fairlead (point 2).

    MoorDyn needs internal damping to be stable at a useful step: BA = −1 (critical damping of each
    segment) lets its RK2 run at dtM = 3e-3 s on this case, while BA = 0 gives garbage at that step.
    """
    c = CATENARY
    ax, ay, az = c["anchor"]
    fx, fy, fz = c["fairlead"]
    return f"""--------------------- MoorDyn Input File ---------------------------
Paper catenary case (Agarwal et al., Table 3): DeepCwind chain, 200 m depth
---------------------- LINE TYPES -----------------------------------
TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx
(name) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)
chain {c['diameter']} {c['mass_per_length']} {c['ea']:.6e} {ba} 0 {c['cd']} {ca} {c['cdax']} {caax}
---------------------- POINTS ---------------------------------------
ID Attachment X Y Z Mass Volume CdA Ca
(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)
1 Fixed {ax} {ay} {az} 0 0 0 0
2 Coupled {fx} {fy} {fz} 0 0 0 0
---------------------- LINES ----------------------------------------
ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs
(#) (name) (#) (#) (m) (-) (-)
1 chain 1 2 {c['length']} {n_segments} -
---------------------- OPTIONS --------------------------------------
{dtm} dtM
{c['depth']} WtrDpth
{c['kb']} kBot
{c['cb']} cBot
1 disableOutTime
{extra_options}---------------------- OUTPUTS --------------------------------------
FairTen1
AnchTen1
---------------------- need this line -------------------------------
"""
