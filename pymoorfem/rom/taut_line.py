"""GNL-ANA: the reduced-order Galerkin model of the taut vertical line (paper §3.2, Eqs. 49–52).

Displacements (Eqs. 49–50), Z ∈ [0, L0] the reference coordinate along the line:

    u(Z, t) = Σ_m φ_m(t) sin(mπZ/L0) + a(t) Z/L0          (transverse)
    w(Z, t) = Σ_n ψ_n(t) sin(nπZ/L0) + ε0 Z               (axial)

with the fairlead amplitude a(t) = a_p·r(t)·sin ωt (linear ramp r over ``ramp_cycles``).
Projecting Eq. (39) on U_j and W_j gives, per mode,

    (ρ0A L0/2) q̈_j + b_j ä + F_j(q, a) + D_j(q̇, ȧ) = 0,

where F is evaluated exactly from precomputed tensors (:mod:`.modal_tensors`), b_j ä is the
projection of the lift's acceleration and D_j the projection of the quadratic damping.

Damping
-------
The paper adds "a small quadratic damping" (drag with C_d = 0.01).  Used here: a transverse drag
per unit *reference* length ``c_d |u̇| u̇`` with ``c_d = ½ ρ_w C_d d``, d = sqrt(4A/π) (0.1128 m for
Table 1, c_d = 0.578 kg/m²), u̇ the absolute transverse velocity including the lift (still
water).  It is projected on the transverse modes with a Gauss–Legendre rule of ``4M + 8`` points
on [0, L0] at every right-hand-side evaluation.  The axial modes are undamped.

Outputs (per unit reference length)
-----------------------------------
principal strain E1 = w' + ½(u'² + w'²) (Eq. 55) [-], kinetic energy density ½ρ0A(u̇² + ẇ²)
[J/m], strain energy density ½ EA E1² [J/m] (the SVK energy, S = E·E1), and their time rates
[W/m] (Fig. 16).
"""
from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from .integrators import RomSystem, integrate_adaptive, integrate_rk4, lift_history, rhs
from .modal_tensors import ModalTensors, build_modal_tensors
from .parameters import FairleadExcitation, TautLineParameters

__all__ = ["TautLineROM", "TautLineResult"]

logger = logging.getLogger(__name__)


class TautLineROM:
    """GNL-ANA of the taut vertical line with M transverse and N axial sine modes.

    Parameters
    ----------
    params : TautLineParameters
        Line properties (Table 1 by default).
    n_transverse, n_axial : int
        M and N (paper: M = N ∈ {1, 2, 3, 5}).
    n_gauss : int, optional
        Gauss points of the drag projection; default 4M + 8.
    """

    def __init__(self, params: TautLineParameters | None = None, n_transverse: int = 5,
                 n_axial: int = 5, *, n_gauss: int | None = None):
        self.params = TautLineParameters() if params is None else params
        p = self.params
        self.tensors: ModalTensors = build_modal_tensors(
            n_transverse, n_axial, mass_per_length=p.mass_per_length,
            axial_stiffness=p.axial_stiffness, length=p.length, prestretch=p.prestretch)
        ng = 4 * n_transverse + 8 if n_gauss is None else n_gauss
        if not (isinstance(ng, (int, np.integer)) and ng >= 1):
            raise ParameterError("n_gauss", n_gauss, "an integer >= 1")
        x, w = np.polynomial.legendre.leggauss(int(ng))
        z = 0.5 * p.length * (x + 1.0)
        m = np.arange(1, n_transverse + 1)
        self._gauss_modes = np.ascontiguousarray(np.sin(np.outer(z, m) * np.pi / p.length))
        self._gauss_lift = z / p.length
        self._gauss_weights = 0.5 * p.length * w

    @property
    def n_transverse(self) -> int:
        """M."""
        return self.tensors.n_transverse

    @property
    def n_axial(self) -> int:
        """N."""
        return self.tensors.n_axial

    @property
    def n_modes(self) -> int:
        """M + N."""
        return self.tensors.n_modes

    def system(self, excitation: FairleadExcitation) -> RomSystem:
        """The compiled-kernel view of this model under ``excitation``."""
        return RomSystem(tensors=self.tensors, drag_factor=self.params.drag_factor,
                         gauss_modes=self._gauss_modes, gauss_lift=self._gauss_lift,
                         gauss_weights=self._gauss_weights, amplitude=float(excitation.amplitude),
                         omega=float(excitation.omega),
                         ramp_time=float(excitation.ramp_time) if excitation.ramp_cycles > 0 else 0.0)

    def linear_frequencies(self) -> tuple[np.ndarray, np.ndarray]:
        """Natural frequencies [Hz] of the linearisation about the pre-stretched line.

        Returns
        -------
        transverse : ndarray (M,)
            Equal to n/(2L0)·sqrt(EA e0/ρ0A) with e0 = ε0 + ε0²/2, i.e. Eq. (53) times
            sqrt(1 + ε0/2): the SVK tension EA e0 (1+ε0) divided by the stretch (1+ε0).
        axial : ndarray (N,)
            n/(2L0)·sqrt(EA (1 + 3ε0 + 3ε0²/2)/ρ0A).
        """
        tt = self.tensors
        # K and the mass are diagonal: each mode is its own oscillator
        freq = np.sqrt(tt.linear_stiffness / tt.mass) / (2.0 * math.pi)
        return freq[:tt.n_transverse], freq[tt.n_transverse:]

    def simulate(self, excitation: FairleadExcitation, t_end: float, *, dt: float = 1e-3,
                 method: str = "rk4", save_every: int = 1, y0=None, rtol: float = 1e-10,
                 atol: float = 1e-12) -> "TautLineResult":
        """Integrate from rest on the pre-stretched line (or from ``y0``) up to ``t_end``.

        Parameters
        ----------
        excitation : FairleadExcitation
        t_end : float
            End time [s].
        dt : float
            RK4 step [s] (paper: 1e-3 s); for adaptive methods, the output interval is
            ``dt * save_every``.
        method : str
            "rk4" (fixed step, compiled) or a :func:`scipy.integrate.solve_ivp` method such as
            "DOP853".
        save_every : int
            Keep every ``save_every``-th step.
        y0 : array_like (2(M+N),), optional
            Initial (q, q̇) [m, m/s]; default zeros (E1 = e0 everywhere).
        rtol, atol : float
            Tolerances of the adaptive methods.
        """
        system = self.system(excitation)
        n = self.n_modes
        y0 = np.zeros(2 * n) if y0 is None else np.asarray(y0, dtype=float)
        if y0.shape != (2 * n,):
            raise ParameterError("y0", y0.shape, f"shape ({2 * n},)")
        if method.lower() == "rk4":
            t, y = integrate_rk4(system, y0, t_end, dt, save_every)
        else:
            t_eval = np.arange(0, int(round(t_end / (dt * save_every))) + 1) * dt * save_every
            max_step = system.ramp_time / 4.0 if system.ramp_time > 0.0 else np.inf
            t, y = integrate_adaptive(system, y0, t_eval, method=method, rtol=rtol, atol=atol,
                                      max_step=max_step)
        lift = lift_history(np.ascontiguousarray(t, dtype=float), system.amplitude, system.omega,
                            system.ramp_time)
        return TautLineResult(model=self, excitation=excitation, t=t, q=y[:, :n], qdot=y[:, n:],
                              lift=lift)

    def accelerations(self, excitation: FairleadExcitation, t, q, qdot) -> np.ndarray:
        """q̈ [m/s²] from the equations of motion at the states (t_i, q_i, q̇_i)."""
        args = self.system(excitation).args()
        n = self.n_modes
        r, f, dydt = np.empty(5 * n + 5), np.empty(n), np.empty(2 * n)
        out = np.empty_like(np.asarray(q, dtype=float))
        for i, ti in enumerate(np.asarray(t, dtype=float)):
            rhs(float(ti), np.concatenate([q[i], qdot[i]]), *args, r, f, dydt)
            out[i] = dydt[n:]
        return out


@dataclass(frozen=True)
class TautLineResult:
    """Time history of a GNL-ANA run and its post-processing along the line.

    Attributes
    ----------
    model : TautLineROM
    excitation : FairleadExcitation
    t : ndarray (nt,)
        Times [s].
    q, qdot : ndarray (nt, M+N)
        Modal amplitudes (φ, ψ) [m] and their rates [m/s].
    lift : ndarray (nt, 3)
        a, ȧ, ä of the fairlead motion [m, m/s, m/s²].
    """

    model: TautLineROM
    excitation: FairleadExcitation
    t: np.ndarray
    q: np.ndarray
    qdot: np.ndarray
    lift: np.ndarray

    # -- shape functions ------------------------------------------------------------------------
    def _modes(self, z):
        p = self.model.params
        z = np.atleast_1d(np.asarray(z, dtype=float))
        m = np.arange(1, self.model.n_transverse + 1)
        n = np.arange(1, self.model.n_axial + 1)
        km, kn = m * np.pi / p.length, n * np.pi / p.length
        return (z, np.sin(np.outer(z, km)), km * np.cos(np.outer(z, km)),
                np.sin(np.outer(z, kn)), kn * np.cos(np.outer(z, kn)))

    def _fields(self, z, q, a):
        """u, w, u', w' at z for states q (nt, M+N) and lift a (nt,)."""
        p = self.model.params
        mt = self.model.n_transverse
        z, um, dum, wn, dwn = self._modes(z)
        u = q[:, :mt] @ um.T + np.outer(a, z / p.length)
        w = q[:, mt:] @ wn.T + p.prestretch * z
        du = q[:, :mt] @ dum.T + a[:, None] / p.length
        dw = q[:, mt:] @ dwn.T + p.prestretch
        return u, w, du, dw

    # -- kinematics -----------------------------------------------------------------------------
    def displacement(self, z) -> tuple[np.ndarray, np.ndarray]:
        """u(Z, t) and w(Z, t) [m], arrays (nt, nz)."""
        u, w, _, _ = self._fields(z, self.q, self.lift[:, 0])
        return u, w

    def principal_strain(self, z) -> np.ndarray:
        """E1 = w' + ½(u'² + w'²) (Eq. 55) [-], array (nt, nz); the fairlead is Z = L0."""
        _, _, du, dw = self._fields(z, self.q, self.lift[:, 0])
        return dw + 0.5 * (du ** 2 + dw ** 2)

    def velocity(self, z) -> tuple[np.ndarray, np.ndarray]:
        """u̇ and ẇ [m/s], arrays (nt, nz)."""
        u, w, _, _ = self._fields(z, self.qdot, self.lift[:, 1])
        p = self.model.params
        z = np.atleast_1d(np.asarray(z, dtype=float))
        return u, w - p.prestretch * z

    # -- energies -------------------------------------------------------------------------------
    def energy_densities(self, z) -> tuple[np.ndarray, np.ndarray]:
        """Kinetic ½ρ0A(u̇² + ẇ²) and strain ½EA E1² energy per reference length [J/m]."""
        p = self.model.params
        ud, wd = self.velocity(z)
        e1 = self.principal_strain(z)
        return 0.5 * p.mass_per_length * (ud ** 2 + wd ** 2), 0.5 * p.axial_stiffness * e1 ** 2

    def energy_rates(self, z) -> tuple[np.ndarray, np.ndarray]:
        """Time rates of the kinetic and strain energy densities [W/m] (Fig. 16).

        ρ0A(u̇ ü + ẇ ẅ) and EA E1 Ė1 with Ė1 = (1 + w') ẇ' + u' u̇'.
        """
        p = self.model.params
        qdd = self.model.accelerations(self.excitation, self.t, self.q, self.qdot)
        _, _, du, dw = self._fields(z, self.q, self.lift[:, 0])
        ud, wd, dud, dwd = self._fields(z, self.qdot, self.lift[:, 1])
        udd, wdd, _, _ = self._fields(z, qdd, self.lift[:, 2])
        z = np.atleast_1d(np.asarray(z, dtype=float))
        wd = wd - p.prestretch * z
        wdd = wdd - p.prestretch * z
        dwd = dwd - p.prestretch
        e1 = dw + 0.5 * (du ** 2 + dw ** 2)
        e1_rate = (1.0 + dw) * dwd + du * dud
        return (p.mass_per_length * (ud * udd + wd * wdd), p.axial_stiffness * e1 * e1_rate)

    def energies(self, n_gauss: int = 128) -> tuple[np.ndarray, np.ndarray]:
        """Total kinetic and strain energy of the line [J], arrays (nt,)."""
        p = self.model.params
        x, w = np.polynomial.legendre.leggauss(n_gauss)
        z = 0.5 * p.length * (x + 1.0)
        w = 0.5 * p.length * w
        kin, pot = self.energy_densities(z)
        return kin @ w, pot @ w
