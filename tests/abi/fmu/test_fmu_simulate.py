"""fmpy.simulate_fmu with a harmonic surge input gives the same series as driving the backend
directly the same way (MoorDyn coupling: x, xd at the start of each interval, then Step).

``CASES`` holds the (input file, backend) pairs; the real one (OC4 semi, pymoorfem.moordyn) runs as
soon as pymoorfem.moordyn is importable.
"""
from __future__ import annotations

import importlib
import importlib.util

import fmpy
import numpy as np
import pytest

from fmu_helpers import FAKE_BACKEND, OC4, communication_points, drive_backend, surge_signal
from pymoorfem.abi.embedding import load_backend
from pymoorfem.abi.fmu_build import build_fmu

HAVE_REAL = importlib.util.find_spec("pymoorfem.moordyn") is not None

CASES = [
    pytest.param("fake", str(FAKE_BACKEND), 1.0, 0.05, id="fake"),
    pytest.param(str(OC4), "pymoorfem.moordyn", 2.0, 0.1, id="oc4-real",
                 marks=pytest.mark.skipif(not HAVE_REAL, reason="pymoorfem.moordyn is not importable")),
]


def _run(fmu_path, stop, h, monkeypatch, backend, start_values=None):
    monkeypatch.setenv("PYMOORFEM_FMU_BACKEND", backend)
    md = fmpy.read_model_description(str(fmu_path))
    inputs = {v.name: float(v.start) for v in md.modelVariables if v.causality == "input"}
    surge_names = [n for n in inputs if n.endswith("_x")]
    times = communication_points(0.0, stop, h)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    res = fmpy.simulate_fmu(str(fmu_path), start_time=0.0, stop_time=stop, step_size=h, output_interval=h,
                            input=surge_signal(inputs, surge_names, times), output=outputs,
                            start_values=start_values or {})
    return md, inputs, surge_names, times, res


@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("case, backend, stop, h", CASES)
def test_simulate_matches_direct_backend(case, backend, stop, h, version, fake_input, tmp_path, monkeypatch):
    input_path = fake_input if case == "fake" else case
    fmu_path = build_fmu(input_path, tmp_path / f"m{version}.fmu", version)
    md, inputs, surge_names, times, res = _run(fmu_path, stop, h, monkeypatch, backend)
    names = list(inputs)[: len(inputs) // 2]
    nlines = len([v for v in md.modelVariables if v.name.endswith("_fairlead_tension")])
    t, fair, anch, loads = drive_backend(load_backend(backend), input_path, names, [inputs[n] for n in names],
                                         surge_names, times, nlines)
    np.testing.assert_allclose(res["time"], t, rtol=0, atol=1e-12)
    for k in range(nlines):
        np.testing.assert_allclose(res[f"line{k + 1}_fairlead_tension"], fair[:, k], rtol=1e-9, atol=0)
        np.testing.assert_allclose(res[f"line{k + 1}_anchor_tension"], anch[:, k], rtol=1e-9, atol=0)
    forces = [v.name for v in md.modelVariables if v.causality == "output" and "tension" not in v.name]
    got = np.column_stack([res[n] for n in forces])
    np.testing.assert_allclose(got, loads, rtol=1e-9, atol=1e-9 * np.abs(loads).max())
    assert np.ptp(fair[:, 0]) > 0          # the surge really moved the fairlead


@pytest.mark.parametrize("version", [2, 3])
def test_fake_physics_exact(fmus, version, monkeypatch):
    """The loads of the fake backend are known in closed form: check one by hand."""
    from fmu_helpers import surge

    md, inputs, surge_names, times, res = _run(fmus[version], 0.5, 0.1, monkeypatch, str(FAKE_BACKEND))
    # point6_x: r = x0 + a(t_k) + h b(t_k), z accumulates h (r - r0); f = -k (r - r0) - c v - ki z
    z = 0.0
    expected = [-10.0 * surge(0.0)[1]]
    for t0 in times[:-1]:
        a, b = surge(t0)
        dr = a + b * 0.1
        z += 0.1 * dr
        expected.append(-1000.0 * dr - 10.0 * b - 100.0 * z)
    np.testing.assert_allclose(res["point6_fx"], expected, rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize("version", [2, 3])
def test_parameters_reach_the_backend(fmus, version, monkeypatch):
    base = _run(fmus[version], 0.3, 0.1, monkeypatch, str(FAKE_BACKEND))[-1]
    stiff = _run(fmus[version], 0.3, 0.1, monkeypatch, str(FAKE_BACKEND), {"pmf_rho_inf": 0.5})[-1]
    # k = 1000 (1 + rho_inf): the spring part of the load scales by 1.5 (damping and memory not)
    assert not np.allclose(base["point6_fx"][1:], stiff["point6_fx"][1:])
    assert stiff["point6_fx"][0] == base["point6_fx"][0]      # at t=0: r = r0, only damping
