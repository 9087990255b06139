"""§4.3.3 (frequency sweep, executors) and §4.3.4 (energy rates)."""
import numpy as np
import pytest

from pymoorfem.studies.reproduce import energy, frequency_sweep
from pymoorfem.studies.batch import run_batch


def test_quick_sweep_finds_first_peak(tmp_path):
    """The paper: the first GNL-FEM peak of ε0 = 0.01, a_p = 0.1 m is at f_p/f1 = 1.01."""
    res = frequency_sweep.run(quick=True, cache_dir=tmp_path / "cache", progress=False)
    for model in ("fem", "ana"):
        peak = res["peaks"][model]["0.01"]["0.1"][0]
        assert peak["ratio"] == pytest.approx(1.01, rel=0.03), model
        # hardening: the peak lies above the linear frequency of Eq. (53) (SVK: ×√(1 + ε0/2))
        assert peak["ratio"] > 1.0
    fem = res["curves"]["fem"]["0.01"]["0.1"]
    ana = res["curves"]["ana"]["0.01"]["0.1"]
    assert fem["ratio"] == ana["ratio"]
    # below the peak (f_p/f1 = 0.8, 0.9) the two models agree within 5 %
    for x in (0.8, 0.9):
        i = fem["ratio"].index(x)
        assert ana["e1_2fp"][i] == pytest.approx(fem["e1_2fp"][i], rel=0.05)


def test_energy_rates_integrate_to_energy_change():
    r = energy.energy_point(1.0, cycles=12, ramp_cycles=4, last_cycles=1, n_z=21)
    for name in ("kinetic", "strain"):
        c = r["check"][name]
        assert c["max_mismatch_over_max_change"] < 1e-4
        assert c["line_integral_of_rate_J"] == pytest.approx(c["line_energy_change_J"], rel=1e-4, abs=1e-6)
    assert len(r["z_over_L0"]) == 21 and 0.0 <= min(r["H"]) <= max(r["H"]) <= 1.0


def test_hotspot_intervals():
    z = np.linspace(0, 1, 101)
    t = np.linspace(0, 1, 50)[:, None]
    k = np.sin(2 * np.pi * t) * np.exp(-((z - 0.3) / 0.1) ** 2)
    p = np.sin(2 * np.pi * t) * np.exp(-((z - 0.4) / 0.1) ** 2)
    h, iv = energy.hotspots(z, k, p, threshold=0.5)
    assert len(iv) == 1
    a, b = iv[0]
    # min of the two Gaussians ≥ 0.5 where both are: |z − 0.3| and |z − 0.4| ≤ 0.1 √ln2 ≈ 0.083
    assert a == pytest.approx(0.4 - 0.083, abs=0.011) and b == pytest.approx(0.3 + 0.083, abs=0.011)


def test_dask_local_cluster_gives_serial_numbers():
    distributed = pytest.importorskip("dask.distributed")
    params = [{"ratio": x, "amplitude": 0.2, "prestretch": 0.01, "cycles": 12, "window_cycles": 2,
               "ramp_cycles": 4} for x in (0.7, 1.3)]
    serial = {f.__name__: run_batch(f, params, executor="serial", progress=False)
              for f in (frequency_sweep.fem_point, frequency_sweep.ana_point)}
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        dask = {f.__name__: run_batch(f, params, scheduler=cluster.scheduler_address, progress=False)
                for f in (frequency_sweep.fem_point, frequency_sweep.ana_point)}
    for name in serial:
        assert [r["e1_2fp"] for r in dask[name]] == [r["e1_2fp"] for r in serial[name]]
        assert all(np.isfinite(r["e1_2fp"]) and r["e1_2fp"] > 0 for r in serial[name])
