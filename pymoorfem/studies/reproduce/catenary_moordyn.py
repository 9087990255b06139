"""§4.4 of the paper: the Table 3 catenary chain against MoorDyn (Table 4, Figs. 17–20).

Both models read the same MoorDyn file (``cases.paper_catenary_moordyn_input``: 100 segments / 100
quadratic elements, MoorDyn's tension-only law on both sides, segment damping BA = −1 on both sides —
MoorDyn needs it to be stable; added mass off as in the paper). The fairlead surges harmonically,
ramped over 5 cycles, Δt = 1/(100 f_p), 20 cycles; P_d is computed over the last 10 cycles on the
end-node force magnitudes of both models (MoorDyn's end-node |Fnet|, pymoorfem's support reactions).

MoorDyn's internal step: 3e-3 s where it is stable (its largest stable step on this case), 1e-3 s for the
swell case (3e-3 s diverges once the line goes slack) and the 5 Hz case.
"""
from __future__ import annotations

import json
import tempfile
import time
from pathlib import Path

import numpy as np

from ... import moordyn as pm
from ..cases import CATENARY, paper_catenary_moordyn_input
from ..compare import difference_measure, stdout_to_stderr
from ..driver import run_driver
from ...physics.ends import HarmonicMotion

# f_p [Hz], a_p [m], MoorDyn dtM [s], paper's P_d (anchor, fairlead)
CASES = [
    (1 / 7.5, 0.5, 3e-3, (0.0035, 0.0043)),
    (1 / 12.1, 3.0, 3e-3, (0.0054, 0.0247)),
    (1 / 20.0, 10.0, 1e-3, (0.0353, 0.0589)),
    (1 / 0.2, 0.5, 1e-3, (0.4764, 0.8731)),
]
CYCLES = 20
RAMP = 5


class _Motion:
    """The fairlead surge as the driver expects it: x(t), ẋ(t) of the one coupled point."""

    def __init__(self, f_p, a_p):
        self.h = HarmonicMotion(CATENARY["fairlead"], (a_p, 0.0, 0.0), f_p, RAMP)

    def __call__(self, t):
        p, v, _ = self.h(t)
        return np.asarray(p), np.asarray(v)


def run_case(f_p, a_p, dtm, cycles=CYCLES, snapshots=False, workdir=None) -> dict:
    """One excitation case in both models; returns the series and P_d."""
    import moordyn as md
    dt = 1.0 / (100.0 * f_p)
    t_end = cycles / f_p
    tmp = tempfile.TemporaryDirectory() if workdir is None else None
    base = Path(tmp.name if tmp else workdir)
    path = base / "catenary.dat"
    # MoorDyn steps at dtM, pymoorfem once per coupling step dt (the paper's comparison)
    path.write_text(paper_catenary_moordyn_input(100, ba=-1.0, dtm=dtm,
                                                 extra_options="1 disableOutput\n0 pmf_dt\n"))
    motion = _Motion(f_p, a_p)
    with stdout_to_stderr():
        ref = run_driver(md, path, motion, t_end, dt)
    ours, snaps = _run_ours(path, motion, t_end, dt, f_p, snapshots)
    if tmp is not None:
        tmp.cleanup()
    k = ours.time >= (cycles - 10) / f_p
    return {"f_p": f_p, "a_p": a_p, "dt": dt, "moordyn_dtM": dtm, "time": ours.time,
            "pymoorfem": {"fairlead": ours.fairlead[:, 0], "anchor": ours.anchor[:, 0], "wall_s": ours.wall_s},
            "moordyn": {"fairlead": ref.fairlead[:, 0], "anchor": ref.anchor[:, 0], "wall_s": ref.wall_s},
            "Pd_fairlead": difference_measure(ours.fairlead[k, 0], ref.fairlead[k, 0]),
            "Pd_anchor": difference_measure(ours.anchor[k, 0], ref.anchor[k, 0]),
            "snapshots": snaps}


def _run_ours(path, motion, t_end, dt, f_p, snapshots):
    """pymoorfem through its moordyn module, with line snapshots over cycle 14 when asked (Figs. 19–20)."""
    from ..driver import DriverResult, end_forces
    s = pm.Create(str(path))
    x, xd = motion(0.0)
    pm.Init(s, list(x), list(xd))
    system = pm.GetSystem(s)
    line = pm.GetLine(s, 1)
    n = int(round(t_end / dt))
    fair = np.zeros((n + 1, 1))
    anch = np.zeros((n + 1, 1))
    fair[0], anch[0] = end_forces(pm, s, [line])
    snaps = []
    want = {int(round((13.75 + 0.05 * j) / f_p / dt)) for j in range(21)} if snapshots else set()
    t = 0.0
    t0 = time.perf_counter()
    for k in range(n):
        x, xd = motion(t)
        pm.Step(s, list(x), list(xd), t, dt)
        t += dt
        fair[k + 1], anch[k + 1] = end_forces(pm, s, [line])
        if k + 1 in want:
            f = system.lines[0].cable.fields(system.state.q[:system.lines[0].n_dof].reshape(-1, 3))
            snaps.append({"t": t, "phase": t * f_p, "position": f["position"].reshape(-1, 3),
                          "axial_force": f["axial_force"].ravel()})
    wall = time.perf_counter() - t0
    pm.Close(s)
    return DriverResult(np.arange(n + 1) * dt, fair, anch, np.zeros((n + 1, 0)), wall, 0.0), snaps


def run(out=None, quick: bool = False) -> dict:
    """Table 4 (and the 5 Hz case); ``quick`` runs 12 cycles (P_d over the last 6) of the first two."""
    cases = CASES[:2] if quick else CASES
    cycles = 12 if quick else CYCLES
    results = []
    for f_p, a_p, dtm, paper in cases:
        r = run_case(f_p, a_p, dtm, cycles=cycles, snapshots=(not quick and abs(f_p - 1 / 20) < 1e-9))
        r["paper"] = {"Pd_anchor": paper[0], "Pd_fairlead": paper[1]}
        results.append(r)
    table = [{"f_p_Hz": r["f_p"], "a_p_m": r["a_p"], "Pd_anchor": r["Pd_anchor"], "Pd_fairlead": r["Pd_fairlead"],
              "paper_Pd_anchor": r["paper"]["Pd_anchor"], "paper_Pd_fairlead": r["paper"]["Pd_fairlead"],
              "moordyn_dtM_s": r["moordyn_dtM"], "wall_s_pymoorfem": r["pymoorfem"]["wall_s"],
              "wall_s_moordyn": r["moordyn"]["wall_s"]} for r in results]
    if out is not None:
        _write(Path(out), results, table)
    return {"table4": table}


def _write(out: Path, results, table):
    out.mkdir(parents=True, exist_ok=True)
    (out / "table4.json").write_text(json.dumps(table, indent=2))
    with open(out / "table4.csv", "w") as f:
        f.write("f_p_Hz,a_p_m,Pd_anchor,Pd_fairlead,paper_Pd_anchor,paper_Pd_fairlead\n")
        for row in table:
            f.write(f"{row['f_p_Hz']:.6g},{row['a_p_m']},{row['Pd_anchor']:.4e},{row['Pd_fairlead']:.4e},"
                    f"{row['paper_Pd_anchor']},{row['paper_Pd_fairlead']}\n")
    for r in results:
        tag = f"fp{1 / r['f_p']:.1f}s_ap{r['a_p']:g}m"
        np.savetxt(out / f"fig18_{tag}.csv", np.column_stack([r["time"], r["pymoorfem"]["fairlead"],
                                                               r["moordyn"]["fairlead"], r["pymoorfem"]["anchor"],
                                                               r["moordyn"]["anchor"]]), delimiter=",",
                   header="time_s,pymoorfem_fairlead_N,moordyn_fairlead_N,pymoorfem_anchor_N,moordyn_anchor_N",
                   comments="")
        if r["snapshots"]:
            with open(out / "fig20_tension_along_line.csv", "w") as f:
                f.write("t_s,phase,x_m,z_m,axial_force_N\n")
                for sn in r["snapshots"]:
                    for p, n in zip(sn["position"], sn["axial_force"]):
                        f.write(f"{sn['t']:.4f},{sn['phase']:.3f},{p[0]:.4f},{p[2]:.4f},{n:.2f}\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, axes = plt.subplots(len(results), 2, figsize=(12, 2.6 * len(results)), squeeze=False)
    for i, r in enumerate(results):
        tp = r["time"] * r["f_p"]
        for j, where in enumerate(("fairlead", "anchor")):
            ax = axes[i, j]
            ax.plot(tp, r["moordyn"][where] / 1e3, "k-", lw=1, label="MoorDyn")
            ax.plot(tp, r["pymoorfem"][where] / 1e3, "r--", lw=1, label="pymoorfem (GNL-FEM)")
            ax.set_title(f"f_p = 1/{1 / r['f_p']:.1f} Hz, a_p = {r['a_p']} m, {where}: P_d = {r[f'Pd_{where}']:.2e}")
            ax.set_xlabel("t f_p [-]"); ax.set_ylabel("T [kN]"); ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout(); fig.savefig(out / "fig17_18_tensions.png", dpi=110); plt.close(fig)
    snaps = [r for r in results if r["snapshots"]]
    if snaps:
        r = snaps[0]
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(13, 4))
        for sn in r["snapshots"][::2]:
            p = sn["position"]
            a1.plot(p[:, 0], p[:, 2], lw=1, label=f"t f_p = {sn['phase']:.2f}")
            s = np.linspace(0, CATENARY["length"], sn["axial_force"].size)
            a2.plot(s, sn["axial_force"] / 1e3, lw=1)
        a1.set_xlabel("x [m]"); a1.set_ylabel("z [m]"); a1.set_title("Fig. 19: line shapes over cycle 14")
        a1.legend(fontsize=6)
        a2.set_xlabel("s [m]"); a2.set_ylabel("axial force [kN]"); a2.set_title("Fig. 20a: tension along the line")
        fig.tight_layout(); fig.savefig(out / "fig19_20_snapshots.png", dpi=110); plt.close(fig)
