"""§4.3 with both models: Table 2 (GNL-FEM) against the paper, GNL-ANA against GNL-FEM."""
import numpy as np
import pytest

from pymoorfem.studies.cases import linear_frequency
from pymoorfem.studies.reproduce import taut_ana, taut_fem
from pymoorfem.studies.batch import run_batch

# the paper's Table 2, GNL-FEM column: amplitude of E1 at 2 f_p at the fairlead
PAPER_FEM = {0.2: 2.94e-7, 0.4: 3.66e-5, 0.6: 2.75e-6, 0.8: 4.09e-5}


@pytest.fixture(scope="module")
def table2_fem():
    """The paper's setting exactly: 200 cycles (10 of ramp), last 100 analysed, Δt = 1/(100 f_p)."""
    points = [{"frequency": f, "probes": [1.0], "series_cycles": 0} for f in PAPER_FEM]
    runs = run_batch(taut_fem.strain_point, points, executor="process", progress=False, max_workers=2)
    return {f: r for f, r in zip(PAPER_FEM, runs)}


@pytest.mark.parametrize("f_p", sorted(PAPER_FEM))
def test_table2_gnl_fem_within_10_percent_of_paper(table2_fem, f_p):
    assert table2_fem[f_p]["e1_2fp"][0] == pytest.approx(PAPER_FEM[f_p], rel=0.10)


def test_static_strain_is_svk_prestrain(table2_fem):
    # "The signal starts with the principal strain E1 = 0.01005" (§4.3.1): e0 = ε0 + ε0²/2
    assert table2_fem[0.2]["e1_static"] == pytest.approx(0.01 + 0.5 * 0.01 ** 2, rel=1e-9)


def test_gnl_ana_agrees_with_gnl_fem_below_first_frequency():
    """f_p = 0.2 Hz = 0.48 f1, a_p = 0.1 m: nearly quasi-static, the two models must agree closely."""
    kw = dict(amplitude=0.1, prestretch=0.01, cycles=40, window_cycles=20, ramp_cycles=10,
              probes=(1.0, 0.5), series_cycles=1)
    fem = taut_fem.strain_point(0.2, **kw)
    ana = taut_ana.strain_point(0.2, n_modes=5, **kw)
    # E1 at 2 f_p at the fairlead (quasi-static value (a_p/L0)²/4 = 2.5e-7 plus the dynamic part)
    assert ana["e1_2fp"][0] == pytest.approx(fem["e1_2fp"][0], rel=0.03)
    assert fem["e1_2fp"][0] > 2.5e-7
    # transverse displacement at mid-line over the last cycle
    t_f, u_f = np.asarray(fem["series"]["t"]), np.asarray(fem["series"]["u@0.5"])
    u_a = np.interp(t_f, ana["series"]["t"], ana["series"]["u@0.5"])
    assert np.max(np.abs(u_a - u_f)) < 0.02 * np.max(np.abs(u_f))
    # the linear string driven at one end: u(Z) = a_p sin(kZ)/sin(kL0), kL0 = π f_p/f1' with the SVK
    # f1' = f1 √(1 + ε0/2) (f1 of Eq. 53); at Z = L0/2: 0.068 m (the quasi-static chord gives 0.05 m)
    kl = np.pi * 0.2 / (linear_frequency(1, 0.01) * np.sqrt(1.005))
    assert np.max(np.abs(u_f)) == pytest.approx(0.1 * np.sin(kl / 2) / np.sin(kl), rel=0.02)
