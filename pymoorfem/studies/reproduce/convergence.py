"""§4.1 of the paper: h-, p- and Δt-convergence of GNL-FEM on the taut vertical line (Figs. 5–7).

* Setup 1 (Fig. 5): the pre-stretched line (ε₀ = 0.01) released from u₀ = [a_p sin(πr/L₀), ε₀ r]
  (a_p = 0.1 m) with both ends held, Δt = 10⁻⁶ s, error after 1000 steps.
* Setup 2 (Fig. 6): the fairlead moved as u_FL = [a_p sin(2π f_p t), ε₀ L₀] (f_p = 0.8 Hz),
  Δt = 1/(500 f_p), error after two cycles. The line starts at rest and the fairlead amplitude grows
  over the first cycle as u⁴(35 − 84u + 70u² − 20u³) (u = t f_p), so that the motion starts with three
  vanishing time derivatives. An abrupt start is not compatible with the line at rest: a start with a
  jump in velocity sends a kink down the line (every rate ≈ 1), and even a start with the velocity of
  the linear lift a_p ω Z/L₀ leaves a jump in the third derivative that caps p = 3 near 3.2.
* Fig. 7: Δt-refinement of setup 2 with 2000 linear elements, T/Δt ∈ {10 … 160}.

Errors are L²(Ω_r) norms of the displacement against a reference solution (N = 320, p = 3 in space;
T/Δt = 320 in time), computed with the reference mesh's quadrature.
"""
from __future__ import annotations

import json
import logging
from pathlib import Path

import numpy as np

from ..cases import TAUT, linear_frequency, taut_line
from ...physics.ends import PrescribedEnd

log = logging.getLogger(__name__)

A_P = 0.1
EPS0 = 0.01
F_P = 0.8


def _exact_newton(line):
    """Newton to the round-off level at every step (a convergence study must not measure its tolerance)."""
    line.problem.step_tolerance = 0.0
    line.integrator.reuse_jacobian = False
    line.integrator.rtol = 1e-10
    return line


def _release(order, n_elements, dt=1e-6, n_steps=1000):
    line = _exact_newton(taut_line(order, n_elements, EPS0, rtol=1e-10))
    X = line.cable.basis.X_nodes
    r = X[:, 2]
    x0 = X.copy()
    x0[:, 0] += A_P * np.sin(np.pi * r / TAUT["length"])
    x0[:, 2] += EPS0 * r
    line.set_state(x0)
    for _ in range(n_steps):
        line.step(dt)
    return line


def _smooth_start(t):
    """s(u) = u⁴(35 − 84u + 70u² − 20u³) over the first period (u = t f_p), and its two derivatives [1/s]."""
    T = 1.0 / F_P
    if t >= T:
        return 1.0, 0.0, 0.0
    u = t / T
    s = u ** 4 * (35 - 84 * u + 70 * u ** 2 - 20 * u ** 3)
    ds = 140 * u ** 3 * (1 - u) ** 3 / T
    dds = 420 * u ** 2 * (1 - u) ** 2 * (1 - 2 * u) / T ** 2
    return s, ds, dds


def fairlead_motion(t):
    """u_FL = [a_p s(t) sin(2π f_p t), ε₀ L₀] with the C³ start s of :func:`_smooth_start`."""
    s, ds, dds = _smooth_start(t)
    w = 2 * np.pi * F_P
    sn, cs = np.sin(w * t), np.cos(w * t)
    top = TAUT["length"] * (1.0 + EPS0)
    pos = np.array([A_P * s * sn, 0.0, top])
    vel = np.array([A_P * (ds * sn + s * w * cs), 0.0, 0.0])
    acc = np.array([A_P * (dds * sn + 2 * ds * w * cs - s * w * w * sn), 0.0, 0.0])
    return pos, vel, acc


def _fairlead(order, n_elements, dt, cycles=2.0):
    line = _exact_newton(taut_line(order, n_elements, EPS0, fairlead=PrescribedEnd(fairlead_motion)))
    X = line.cable.basis.X_nodes
    x0 = X.copy()
    x0[:, 2] *= 1.0 + EPS0
    line.set_state(x0)
    n_steps = int(round(cycles / (F_P * dt)))
    for _ in range(n_steps):
        line.step(dt)
    return line


def l2_error(line, reference) -> float:
    """‖x − x_ref‖ in L²(Ω_r) [m·√m], by the reference mesh's quadrature (same reference curve)."""
    b = reference.cable.basis
    rq = (b.mesh.vertices[:-1, None] + 0.5 * (np.diff(b.mesh.vertices)[:, None])
          * (1.0 + np.polynomial.legendre.leggauss(b.n_quad)[0][None, :])).ravel()
    xa = line.cable.basis.interpolate(line.positions(), rq)
    xb = b.interpolate(reference.positions(), rq)
    return float(np.sqrt(np.sum(np.sum((xa - xb) ** 2, axis=1) * b.weight_r.ravel())))


def fitted_rate(sizes, errors) -> float:
    """Least-squares slope of log(error) against log(size)."""
    return float(np.polyfit(np.log(sizes), np.log(errors), 1)[0])


def h_refinement(setup: str, orders=(1, 2, 3), n_elements=None, reference=(320, 3),
                 steps_per_period: int = 500) -> dict:
    """Errors and fitted rates of setup ``'release'`` or ``'fairlead'`` under h-refinement per order p.

    ``steps_per_period`` sets the fairlead setup's Δt = T/steps (the paper: 500). At the paper's Δt the
    time-integration error (~1e-6 m, not the same on every mesh because each resolves other modes)
    reaches the cubic elements' spatial error near N = 40 and flattens their curve.
    """
    if setup == "release":
        run = lambda p, n: _release(p, n)
        n_elements = n_elements or {1: [2, 4, 8, 16, 32, 64], 2: [2, 4, 8, 16, 32], 3: [2, 4, 8, 16]}
    elif setup == "fairlead":
        run = lambda p, n: _fairlead(p, n, 1.0 / (steps_per_period * F_P))
        n_elements = n_elements or {p: [10, 20, 40, 80, 160] for p in orders}
    else:
        raise ValueError(setup)
    ref = run(reference[1], reference[0])
    out = {"setup": setup, "orders": {}}
    for p in orders:
        Ns = list(n_elements[p])
        errs = [l2_error(run(p, n), ref) for n in Ns]
        h = [TAUT["length"] / n for n in Ns]
        out["orders"][p] = {"n_elements": Ns, "error": errs, "rate": fitted_rate(h, errs)}
        log.info("%s p=%d rate %.2f", setup, p, out["orders"][p]["rate"])
    return out


def dt_refinement(n_elements=2000, order=1, steps_per_period=(10, 20, 40, 80, 160), reference=320) -> dict:
    """Errors and the fitted rate under Δt-refinement (Fig. 7)."""
    T = 1.0 / F_P
    ref = _fairlead(order, n_elements, T / reference)
    errs = [l2_error(_fairlead(order, n_elements, T / k), ref) for k in steps_per_period]
    dts = [T / k for k in steps_per_period]
    return {"steps_per_period": list(steps_per_period), "error": errs, "rate": fitted_rate(dts, errs)}


def first_frequency(order=2, n_elements=100) -> dict:
    """First transverse natural frequency of the pre-stretched line against Eq. (53)."""
    out = {"eq53": linear_frequency(1, EPS0)}
    for law in ("svk", "moordyn"):
        line = taut_line(order, n_elements, EPS0, law=law)
        line.solve_static("straight")
        f, _ = line.natural_frequencies(2)
        out[law] = float(f[0])
    return out


def run(out=None, quick: bool = False) -> dict:
    """All of §4.1; ``quick`` uses coarser reference solutions and fewer meshes."""
    if quick:
        res = {
            "release": h_refinement("release", n_elements={1: [4, 8, 16], 2: [4, 8, 16], 3: [4, 8]}, reference=(96, 3)),
            "fairlead": h_refinement("fairlead", n_elements={1: [10, 20, 40], 2: [8, 16, 32], 3: [6, 12, 24]},
                                     reference=(120, 3), steps_per_period=2000),
            "dt": dt_refinement(n_elements=200, steps_per_period=(40, 80, 160), reference=640),
        }
    else:
        # the paper's meshes; Δt = T/2000 rather than T/500 for the moving fairlead (see h_refinement)
        res = {"release": h_refinement("release"), "fairlead": h_refinement("fairlead", steps_per_period=2000),
               "dt": dt_refinement()}
    res["frequency"] = first_frequency()
    res["rates"] = {
        "release": {p: v["rate"] for p, v in res["release"]["orders"].items()},
        "fairlead": {p: v["rate"] for p, v in res["fairlead"]["orders"].items()},
        "dt": res["dt"]["rate"],
    }
    if out is not None:
        _write(Path(out), res)
    return res


def _write(out: Path, res: dict):
    out.mkdir(parents=True, exist_ok=True)
    for setup, fig in (("release", "fig5"), ("fairlead", "fig6")):
        with open(out / f"{fig}_{setup}_h_convergence.csv", "w") as f:
            f.write("p,n_elements,h_m,l2_error\n")
            for p, v in res[setup]["orders"].items():
                for n, e in zip(v["n_elements"], v["error"]):
                    f.write(f"{p},{n},{TAUT['length'] / n:.6g},{e:.10e}\n")
    with open(out / "fig7_dt_convergence.csv", "w") as f:
        f.write("steps_per_period,dt_s,l2_error\n")
        for k, e in zip(res["dt"]["steps_per_period"], res["dt"]["error"]):
            f.write(f"{k},{1.0 / (F_P * k):.6g},{e:.10e}\n")
    (out / "convergence.json").write_text(json.dumps(res["rates"], indent=2))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for ax, setup, title in ((axes[0], "release", "Fig. 5: released line"), (axes[1], "fairlead", "Fig. 6: moving fairlead")):
        for p, v in res[setup]["orders"].items():
            h = TAUT["length"] / np.array(v["n_elements"])
            ax.loglog(h, v["error"], "o-", label=f"p={p} (rate {v['rate']:.2f})")
        ax.set_xlabel("h [m]"); ax.set_ylabel("L² error"); ax.set_title(title); ax.legend(); ax.grid(True, which="both")
    dts = 1.0 / (F_P * np.array(res["dt"]["steps_per_period"]))
    axes[2].loglog(dts, res["dt"]["error"], "s-", label=f"rate {res['dt']['rate']:.2f}")
    axes[2].set_xlabel("Δt [s]"); axes[2].set_title("Fig. 7: time step"); axes[2].legend(); axes[2].grid(True, which="both")
    fig.tight_layout()
    fig.savefig(out / "convergence.png", dpi=120)
    plt.close(fig)
