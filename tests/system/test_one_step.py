"""The one generalised-α step of a system: its converged states do not depend on Newton's path, and its
Newton matrix (lines, free points and the Schur complement that condenses them) is the derivative of its
residual.

Newton's path: exact Newton (factors refreshed at every iteration, the same-acceleration predictor) and
the default simplified Newton (factors kept across steps of the same Δt, the extrapolated predictor) must
reach the same states to the Newton tolerance, with free points and without.
"""
import numpy as np
import pytest

from pymoorfem.io.model import PointKind
from pymoorfem.io.moordyn_input import read
from pymoorfem.io.motion import parse_harmonic
from pymoorfem.studies.driver import PrescribedMotion
from pymoorfem.system import System
from pymoorfem.system.build import with_option

OC4 = "OC4Semi_WSt_WavesWN/NRELOffshrBsline5MW_OC4DeepCwindSemi_MoorDyn.dat"
RM3 = "wecsim_RM3_v2/lines.txt"


def _run(path, harmonics, n_steps, dt, exact):
    model = with_option(read(path), "pmf_dt", 0.0)    # one step per coupling step of dt, whatever dtM says
    motion = PrescribedMotion(model, [parse_harmonic(h, ramp_cycles=1) for h in harmonics])
    s = System.from_model(model)
    if exact:
        s.integrator.reuse_jacobian = False
    s.step_control.report_fixed = False   # no error probe: count the run's own factorisations only
    s.init(*motion(0.0))
    forces, iterations = [], []
    for k in range(n_steps):
        forces.append(s.step(*motion(k * dt), dt))
        iterations.append(s.newton_iterations)
    free = [p.position.copy() for p in s.points if p.kind is PointKind.FREE]
    return s, np.array(forces), iterations, np.array(free)


def test_kept_factors_and_extrapolation_change_the_path_not_the_states(case):
    path = case(OC4)
    harmonics = ["point4_x:2:10", "point5_x:2:10", "point6_x:2:10"]
    exact, f_exact, it_exact, _ = _run(path, harmonics, 120, 0.0125, exact=True)
    simple, f_simple, it_simple, _ = _run(path, harmonics, 120, 0.0125, exact=False)
    scale = np.max(np.abs(f_exact))
    assert scale > 1e5 and np.ptp(f_exact[:, 0]) > 1e3   # MN of fairlead load, changed by the motion
    np.testing.assert_allclose(f_simple, f_exact, rtol=0, atol=1e-6 * scale)
    np.testing.assert_allclose(simple.state.q, exact.state.q, rtol=0, atol=1e-6)
    assert exact.problem.counts[0] > 100 * simple.problem.counts[0] / 10   # exact Newton factorises far more


def test_free_points_reach_the_same_states_by_either_path(case):
    """RM3: a coupled body (surge and pitch) holding six lines, three of them through free buoys."""
    path = case(RM3)
    harmonics = ["body1_x:2:8", "body1_pitch:3:8"]
    exact, f_exact, _, b_exact = _run(path, harmonics, 80, 0.05, exact=True)
    simple, f_simple, _, b_simple = _run(path, harmonics, 80, 0.05, exact=False)
    scale = np.max(np.abs(f_exact))
    np.testing.assert_allclose(f_simple, f_exact, rtol=0, atol=1e-6 * scale)
    np.testing.assert_allclose(b_simple, b_exact, rtol=0, atol=1e-5)
    s0 = System.from_file(path)
    start = np.array([p.position for p in s0.points if p.kind is PointKind.FREE])
    assert np.max(np.abs(b_exact - start)) > 0.05   # the buoys moved with the body


def _free_rows(s):
    return s.problem.free_index


@pytest.mark.parametrize("name", ["md_cable/moordyn.dat", RM3])
@pytest.mark.parametrize("coefficients", [(1.0, 0.0, 1.0e3), (1.0, 37.0, 2.9e3)])
def test_condensed_newton_matrix_is_the_derivative_of_the_residual(case, name, coefficients):
    """With free points (md_cable: a line whose both ends are free points; RM3: buoys between lines) the
    step solves J dq = rhs by a banded LU of the lines and the border's Schur complement. The directional
    derivative of the residual along dq (line ends slaved to a point move with it) must give rhs back.
    (A step's matrix always has its mass part: without it a slack line's static tangent is singular.)"""
    s = System.from_file(case(name))
    x0 = s.file_coupled_state()
    s.init(x0, np.zeros_like(x0))
    p = s.problem
    rng = np.random.default_rng(3)
    q = s.state.q.copy()
    v = rng.normal(scale=0.05, size=q.size)
    a = rng.normal(scale=0.02, size=q.size)
    for arr in (v, a):            # held unknowns stay put; slaved ends move with their points
        arr[p.prescribed] = 0.0
        for dof, obj in zip(p.border.slaved_dof, p.border.slaved_object):
            u = p.border.object_dof[obj]
            arr[dof:dof + 3] = arr[u:u + 3]
    free = _free_rows(s)
    rhs = np.zeros(q.size)
    rhs[free] = 1e3 * rng.normal(size=free.size)   # [N]
    p.residual(q, v, a, coefficients)
    dq = p.solve(rhs)
    assert np.all(dq[p.prescribed] == 0.0)
    cK, cC, cM = coefficients
    h = 1e-5 / np.max(np.abs(dq))                   # a largest perturbation of 10 µm
    Rp = p.residual(q + cK * h * dq, v + cC * h * dq, a + cM * h * dq, (0.0, 0.0, 0.0))
    Rm = p.residual(q - cK * h * dq, v - cC * h * dq, a - cM * h * dq, (0.0, 0.0, 0.0))
    directional = (Rp - Rm) / (2 * h)
    err = np.max(np.abs(directional[free] - rhs[free])) / np.max(np.abs(rhs[free]))
    assert err < 1e-4, err
