"""§4.2 of the paper: the static parabolic hanging rope (Fig. 8).

500 quadratic elements give the paper's discrete digits; cubic elements give the converged values of
Fries & Schöllhammer (2020). Eq. (54) is used with its erratum (sin(πr)/7, see the physics notes).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..cases import static_rope
from ...solvers.newton import NewtonOptions

PAPER = {"reference_length": 1.1540019835742, "deformed_length": 1.2755932022498,
         "elongation": 1.1053648264096, "energy": 0.7528302282958}
FRIES = {"elongation": 1.1053648264108, "energy": 0.7528302283000}


def solve(order: int, n_elements: int):
    rope = static_rope(order, n_elements)
    rope.solve_static("reference", options=NewtonOptions(rtol=1e-11))
    return rope


def run(out=None, quick: bool = False) -> dict:
    rope = solve(2, 500)
    L0 = rope.cable.basis.reference_length
    L = rope.deformed_length()
    res = {"reference_length": L0, "deformed_length": L, "elongation": L / L0, "energy": rope.strain_energy(),
           "newton_iterations": rope.static_iterations, "order": 2, "n_elements": 500}
    cubic = solve(3, 500)
    Lc0 = cubic.cable.basis.reference_length
    res["cubic"] = {"elongation": cubic.deformed_length() / Lc0, "energy": cubic.strain_energy()}
    res["paper"] = PAPER
    res["fries_schoellhammer"] = FRIES
    res["digits"] = {k: float(-np.log10(abs(res[k] / PAPER[k] - 1.0) + 1e-17)) for k in PAPER}
    if out is not None:
        _write(Path(out), rope, res)
    return res


def _write(out: Path, rope, res):
    out.mkdir(parents=True, exist_ok=True)
    f = rope.fields()
    pos = f["position"].reshape(-1, 3)
    stress = f["stress"].ravel()
    np.savetxt(out / "fig8_deformed_rope.csv", np.column_stack([pos[:, 0], pos[:, 2], stress]), delimiter=",",
               header="x_m,z_m,principal_stress_Pa", comments="")
    X = rope.cable.basis.X_nodes
    np.savetxt(out / "fig8_reference_rope.csv", np.column_stack([X[:, 0], X[:, 2]]), delimiter=",",
               header="x_m,z_m", comments="")
    with open(out / "static_rope.csv", "w") as fh:
        fh.write("quantity,pymoorfem,paper\n")
        for k, v in PAPER.items():
            fh.write(f"{k},{res[k]:.13f},{v:.13f}\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(X[:, 0], X[:, 2], "k--", label="Γ_X (reference)")
    sc = ax.scatter(pos[:, 0], pos[:, 2], c=stress, s=2, cmap="viridis", label="Γ_x (deformed)")
    fig.colorbar(sc, label="principal stress [Pa]")
    ax.set_xlabel("x [m]"); ax.set_ylabel("z [m]"); ax.set_aspect("equal"); ax.legend()
    ax.set_title(f"Fig. 8: elongation {res['elongation']:.13f}")
    fig.tight_layout()
    fig.savefig(out / "fig8_static_rope.png", dpi=120)
    plt.close(fig)
