"""Time integration of the GNL-ANA equations of motion (paper §3.2: fourth-order Runge–Kutta).

The first-order system integrated is, with y = (q, q̇) and the prescribed lift a(t),

    m_j q̈_j = -F_j(q, a) - b_j ä(t) - D_j(q̇, ȧ),

where F is the exact generalised internal force (:func:`.modal_tensors.series_force`), b_j ä the
Galerkin projection of ρ0A·Z/L0·ä (the lift's acceleration, a(t) of
:func:`pymoorfem.physics.ends.harmonic_kinematics` with the linear ramp), and D_j the projection of the
quadratic drag
c_d |u̇| u̇ on U_j.  The drag is the only term that is not a polynomial of the state; it is
integrated with a fixed Gauss–Legendre rule whose nodes and mode values are set up once.

Two integrators share the same compiled right-hand side :func:`rhs`:

* :func:`integrate_rk4`, classic RK4 with a fixed step (compiled loop, numba);
* :func:`integrate_adaptive`, :func:`scipy.integrate.solve_ivp` (DOP853 by default).
"""
from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
from numba import njit
from scipy.integrate import solve_ivp

from ..errors import NaNError, ParameterError
from ..physics.ends import Ramp, harmonic_kinematics
from .modal_tensors import ModalTensors, series_force_work

__all__ = ["RomSystem", "lift_motion", "lift_history", "rhs", "integrate_rk4", "integrate_adaptive"]

logger = logging.getLogger(__name__)

#: the plain-Python :func:`harmonic_kinematics`, compiled for the ROM's compiled loops
_harmonic_kinematics = njit(cache=True)(harmonic_kinematics)


@njit(cache=True)
def lift_motion(t, amplitude, omega, ramp_time, left=False):  # pragma: no cover
    """Fairlead amplitude a(t) = a_p r(t) sin ωt and its first two time derivatives [m, m/s, m/s²]:
    :func:`pymoorfem.physics.ends.harmonic_kinematics` with the paper's linear ramp
    (r = clip(t / ramp_time, 0, 1); ramp_time <= 0: no ramp; ``left``: the left-hand limits of ä
    at its jumps t = 0 and t = ramp_time)."""
    s, ds, dds = _harmonic_kinematics(t, omega, ramp_time, Ramp.LINEAR, left)
    return amplitude * s, amplitude * ds, amplitude * dds


@njit(cache=True)
def lift_history(t, amplitude, omega, ramp_time):  # pragma: no cover
    """:func:`lift_motion` (right-hand limits) at the times ``t`` (nt,): an array (nt, 3)."""
    out = np.empty((t.shape[0], 3))
    for i in range(t.shape[0]):
        out[i, 0], out[i, 1], out[i, 2] = lift_motion(t[i], amplitude, omega, ramp_time, False)
    return out


@dataclass(frozen=True)
class RomSystem:
    """Everything the compiled right-hand side needs, as plain arrays and floats.

    Attributes
    ----------
    tensors : ModalTensors
        Mass, lift inertia and stiffness tensors.
    drag_factor : float
        c_d = ½ ρ_w C_d d [kg/m²].
    gauss_modes : ndarray (n_gauss, M)
        U_m at the Gauss nodes.
    gauss_lift : ndarray (n_gauss,)
        Z/L0 at the Gauss nodes.
    gauss_weights : ndarray (n_gauss,)
        Gauss weights on [0, L0] [m].
    amplitude, omega, ramp_time : float
        a_p [m], ω [rad/s], T_ramp [s] of the fairlead motion.
    """

    tensors: ModalTensors
    drag_factor: float
    gauss_modes: np.ndarray
    gauss_lift: np.ndarray
    gauss_weights: np.ndarray
    amplitude: float
    omega: float
    ramp_time: float

    def args(self) -> tuple:
        """The positional arguments of :func:`rhs` after (t, y)."""
        tt = self.tensors
        return (tt.mass, tt.lift_inertia, tt.series_parameters(), self.drag_factor, self.gauss_modes,
                self.gauss_lift, self.gauss_weights, self.amplitude, self.omega, self.ramp_time)


# rhs, _rk4_step and _rk4_loop take more than the house's ~12 parameters on purpose: numba's nopython mode
# compiles flat arrays and scalars (RomSystem.args() packs them once), not a dataclass of them
@njit(cache=True)
def rhs(t, y, mass, lift_inertia, series, drag_factor, gauss_modes, gauss_lift, gauss_weights,
        amplitude, omega, ramp_time, r, force, dydt, left=False):  # pragma: no cover
    """dy/dt of y = (q, q̇) into ``dydt``; ``r`` (≥ 5n + 5) and ``force`` (n) are work arrays.

    ``series`` holds the parameters (M, N, L0, EA, ε0) of :func:`.modal_tensors.series_force`;
    ``left`` selects the left-hand limit of the lift acceleration at its jumps (t = 0, T_ramp).
    """
    n = mass.shape[0]
    n_t = gauss_modes.shape[1]
    a, ad, add = lift_motion(t, amplitude, omega, ramp_time, left)
    for i in range(n):
        r[i] = y[i]
    r[n] = a
    n_tr, n_ax = int(series[0]), int(series[1])
    series_force_work(r, n_tr, n_ax, series[2], series[3], series[4], force, r[n + 1:])
    for i in range(n):
        force[i] += lift_inertia[i] * add
    if drag_factor > 0.0:
        for g in range(gauss_weights.shape[0]):
            ud = ad * gauss_lift[g]
            for m in range(n_t):
                ud += gauss_modes[g, m] * y[n + m]
            fg = gauss_weights[g] * drag_factor * abs(ud) * ud
            for m in range(n_t):
                force[m] += gauss_modes[g, m] * fg
    for i in range(n):
        dydt[i] = y[n + i]
        dydt[n + i] = -force[i] / mass[i]


@njit(cache=True)
def _rk4_step(t, h, y, mass, lift_inertia, series, drag_factor, gauss_modes, gauss_lift,
              gauss_weights, amplitude, omega, ramp_time, r, f, k1, k2, k3, k4, yt):  # pragma: no cover
    """One classic RK4 step of size h from t, in place on y.

    The last stage takes the left-hand limit of the forcing at t + h, the first the right-hand
    limit at t, so a step that ends or starts on a jump of ä integrates a smooth function.
    """
    n_y = y.shape[0]
    rhs(t, y, mass, lift_inertia, series, drag_factor, gauss_modes, gauss_lift, gauss_weights,
        amplitude, omega, ramp_time, r, f, k1, False)
    for i in range(n_y):
        yt[i] = y[i] + 0.5 * h * k1[i]
    rhs(t + 0.5 * h, yt, mass, lift_inertia, series, drag_factor, gauss_modes, gauss_lift,
        gauss_weights, amplitude, omega, ramp_time, r, f, k2, False)
    for i in range(n_y):
        yt[i] = y[i] + 0.5 * h * k2[i]
    rhs(t + 0.5 * h, yt, mass, lift_inertia, series, drag_factor, gauss_modes, gauss_lift,
        gauss_weights, amplitude, omega, ramp_time, r, f, k3, False)
    for i in range(n_y):
        yt[i] = y[i] + h * k3[i]
    rhs(t + h, yt, mass, lift_inertia, series, drag_factor, gauss_modes, gauss_lift,
        gauss_weights, amplitude, omega, ramp_time, r, f, k4, True)
    for i in range(n_y):
        y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])


@njit(cache=True)
def _rk4_loop(y0, t0, dt, n_steps, save_every, mass, lift_inertia, series, drag_factor,
              gauss_modes, gauss_lift, gauss_weights, amplitude, omega, ramp_time):  # pragma: no cover
    n = mass.shape[0]
    n_y = y0.shape[0]
    n_out = n_steps // save_every + 1
    ys = np.empty((n_out, n_y))
    ts = np.empty(n_out)
    r = np.empty(5 * n + 5)   # (q, a) and the series kernel's work array
    f = np.empty(n)
    k1 = np.empty(n_y)
    k2 = np.empty(n_y)
    k3 = np.empty(n_y)
    k4 = np.empty(n_y)
    yt = np.empty(n_y)
    y = y0.copy()
    ys[0] = y
    ts[0] = t0
    j = 1
    tol = 1e-9 * dt
    for step in range(n_steps):
        t = t0 + step * dt
        if ramp_time > 0.0 and t + tol < ramp_time < t + dt - tol:
            # the ramp ends inside this step: split it there so each part is smooth
            h1 = ramp_time - t
            _rk4_step(t, h1, y, mass, lift_inertia, series, drag_factor, gauss_modes,
                      gauss_lift, gauss_weights, amplitude, omega, ramp_time, r, f, k1, k2, k3,
                      k4, yt)
            _rk4_step(ramp_time, dt - h1, y, mass, lift_inertia, series, drag_factor,
                      gauss_modes, gauss_lift, gauss_weights, amplitude, omega, ramp_time, r, f,
                      k1, k2, k3, k4, yt)
        else:
            _rk4_step(t, dt, y, mass, lift_inertia, series, drag_factor, gauss_modes,
                      gauss_lift, gauss_weights, amplitude, omega, ramp_time, r, f, k1, k2, k3,
                      k4, yt)
        if (step + 1) % save_every == 0:
            if not np.all(np.isfinite(y)):
                return ts[:j], ys[:j], False
            ys[j] = y
            ts[j] = t0 + (step + 1) * dt
            j += 1
    return ts[:j], ys[:j], True


def integrate_rk4(system: RomSystem, y0, t_end: float, dt: float, save_every: int = 1,
                  t0: float = 0.0):
    """Classic fourth-order Runge–Kutta with a fixed step.

    Parameters
    ----------
    system : RomSystem
    y0 : array_like (2n,)
        Initial (q, q̇) [m, m/s].
    t_end : float
        End time [s]; the number of steps is round((t_end - t0)/dt).
    dt : float
        Time step [s] (paper: 1e-3 s).
    save_every : int
        Store every ``save_every``-th step.
    t0 : float
        Start time [s].

    Returns
    -------
    t : ndarray (n_out,)
    y : ndarray (n_out, 2n)
    """
    if not dt > 0.0:
        raise ParameterError("dt", dt, "a time step > 0 [s]")
    if not (isinstance(save_every, (int, np.integer)) and save_every >= 1):
        raise ParameterError("save_every", save_every, "an integer >= 1")
    n_steps = int(round((t_end - t0) / dt))
    if n_steps < 0:
        raise ParameterError("t_end", t_end, f"an end time >= t0 = {t0}")
    y0 = np.ascontiguousarray(y0, dtype=float)
    t, y, ok = _rk4_loop(y0, float(t0), float(dt), n_steps, int(save_every), *system.args())
    if not ok:
        raise NaNError("GNL-ANA state became non-finite (RK4 unstable? reduce dt)", time=t[-1])
    return t, y


def integrate_adaptive(system: RomSystem, y0, t_eval, *, method: str = "DOP853",
                       rtol: float = 1e-10, atol: float = 1e-12, max_step: float = np.inf):
    """Adaptive integration with :func:`scipy.integrate.solve_ivp` over the compiled :func:`rhs`.

    Parameters
    ----------
    system : RomSystem
    y0 : array_like (2n,)
        Initial (q, q̇) [m, m/s] at t_eval[0].
    t_eval : array_like
        Output times [s], increasing.
    method : str
        A solve_ivp method name ("DOP853", "RK45", "Radau", ...).
    rtol, atol : float
        Tolerances passed to solve_ivp.  Keep ``max_step`` below the ramp time so the ramp's
        acceleration jump is not stepped over blindly.

    Returns
    -------
    t : ndarray (n_out,)
    y : ndarray (n_out, 2n)
    """
    t_eval = np.asarray(t_eval, dtype=float)
    n = system.tensors.n_modes
    r, f = np.empty(5 * n + 5), np.empty(n)
    args = system.args()

    def fun(t, y):
        dydt = np.empty_like(y)
        rhs(t, y, *args, r, f, dydt)
        return dydt

    sol = solve_ivp(fun, (t_eval[0], t_eval[-1]), np.asarray(y0, dtype=float), method=method,
                    t_eval=t_eval, rtol=rtol, atol=atol, max_step=max_step)
    if not sol.success:
        raise NaNError(f"solve_ivp ({method}) failed: {sol.message}", time=float(sol.t[-1]))
    logger.debug("solve_ivp %s: %d right-hand side evaluations", method, sol.nfev)
    return sol.t, sol.y.T
