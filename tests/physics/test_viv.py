"""MoorDyn's cross-flow VIV lift (pymoorfem.physics.viv, kernels/viv.c): the lift of (L1) against its closed
form, the synchronisation model (L3–L4) against its closed form, the bracket of the lift's frequency, and the
assembled tangent of a cable with VIV against finite differences of its residual (the VIV part on its own:
the difference of a cable with and without the lift)."""
import numpy as np
import pytest

from pymoorfem.fem.banded import band_to_dense
from pymoorfem.physics.cable import Cable
from pymoorfem.physics.materials import MoorDynLinear
from pymoorfem.physics.viv import VIV_LAW, VivLaw, active_points, node_lift, phase_after, start_phases

from test_tangents import make_cable, random_state

RHO, D = 1025.0, 0.12


def _record(cl=0.9, df=0.08, cf=0.18):
    return VivLaw(cl, df, cf).record(D, RHO)


def test_lift_is_half_rho_d_cl_vn_squared_across_flow_and_line():
    """A horizontal line along x in a current (0.3, 0, 0.4): v_n = (0, 0, 0.4) relative to a line at rest,
    t × v_n = (0, −0.4, 0), so f_L = −½ ρ d Cl 0.4² cos φ ŷ per length, times the segment length."""
    x = np.array([[0.0, 0, 0], [1.0, 0, 0], [2.0, 0, 0]])
    U = np.tile([0.3, 0.0, 0.4], (3, 1))
    f = node_lift(_record(), x, np.zeros((3, 3)), U, np.array([0.0, 0.7, 0.0]), 0.5)
    expected = 0.5 * RHO * D * 0.9 * 0.4 ** 2 * np.cos(0.7) * 0.5
    assert f[1] == pytest.approx([0.0, -expected, 0.0], rel=1e-13)
    assert np.all(f[0] == 0.0) and np.all(f[2] == 0.0)      # not at the end nodes (MoorDyn)


@pytest.mark.parametrize("theta", [0.3, 1.4, 2.9, -2.0])
@pytest.mark.parametrize("phase0", [0.0, 1.0, 4.0])
def test_phase_follows_the_synchronisation_model(theta, phase0):
    """A line along x moving across the flow (U = 0.5 ẑ, cross-flow ŷ) as ẏ = A cos θ, ÿ = −A ω sin θ with
    running RMS in the ratio ω: φ_ẏ = θ, and the backward-Euler phase of (L4) is the root of
    φ = φ⁰ + h 2π (|v_n|/d)(cF + dF sin(θ − φ)) (its closed form to O(h²) checked by the residual)."""
    rec = _record()
    w, A, U, h = 5.0, 0.02, 0.5, 1e-3
    t = np.array([[1.0, 0.0, 0.0]])
    v = np.array([[0.0, A * np.cos(theta), 0.0]])
    a = np.array([[0.0, -A * w * np.sin(theta), 0.0]])
    water = np.array([[0.0, 0.0, U]])
    phi = phase_after(rec, t, water, v, a, [phase0], [0.5 * A ** 2], [0.5 * (A * w) ** 2], h)[0]
    vn = np.hypot(U, A * np.cos(theta))                    # the relative velocity includes the line's ẏ
    # ŷ = t × v_n/|v_n| tilts with the line's own motion: the phase of ẏ in that frame
    yhat = np.cross([1.0, 0.0, 0.0], [0.0, -A * np.cos(theta), U]) / vn
    yd, ydd = v[0] @ yhat, a[0] @ yhat
    phase_y = np.arctan2(-ydd / w, yd)
    residual = phi - phase0 - h * 2 * np.pi * vn / D * (0.18 + 0.08 * np.sin(phase_y - phi))
    assert abs(residual) < 1e-13
    rate = (phi - phase0) / h * D / (2 * np.pi * vn)        # f̂ within the synchronisation range
    assert 0.10 - 1e-12 <= rate <= 0.26 + 1e-12


def test_large_steps_keep_the_phase_in_its_bracket():
    """Over a step so long that (L4) is not monotone (h 2π |v_n| dF/d > 1), the safeguarded Newton still
    returns a root within φ⁰ + h 2π(|v_n|/d)(cF ∓ dF)."""
    rec = _record()
    h, U = 2.0, 1.5
    t, water = np.array([[1.0, 0.0, 0.0]]), np.array([[0.0, 0.0, U]])
    v, a = np.array([[0.0, 0.1, 0.0]]), np.array([[0.0, 0.3, 0.0]])
    phi = phase_after(rec, t, water, v, a, [0.0], [0.01], [0.1], h)[0]
    w = 2 * np.pi * np.hypot(U, 0.1) / D
    assert h * w * 0.10 - 1e-9 <= phi <= h * w * 0.26 + 1e-9


def test_start_phase_and_the_ends_it_leaves_out():
    """The phase starts at 2π s/L (MoorDyn's 2π i/N at node i); the lift leaves out the end half segments."""
    cable = make_cable(MoorDynLinear(1e7), 2)
    s = start_phases(cable.basis) / (2 * np.pi) * 30.0
    assert np.all((s > 0) & (s < 30.0)) and np.all(np.diff(s.ravel()) > 0)
    active = active_points(cable.basis, 3.0)
    assert np.all(active[(s > 3.0) & (s < 27.0)] == 1.0) and np.all(active[(s < 3.0) | (s > 27.0)] == 0.0)


def _with_viv(cable, law):
    return Cable(cable.basis, cable.section, cable.environment, drag_on_stretched_length=True, viv=law)


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("h", [0.0, 0.02])
@pytest.mark.parametrize("measured", [True, False], ids=["rms", "first-step"])
def test_cable_tangent_with_viv(order, h, measured):
    """The assembled tangent of the VIV lift within a step (h = 0.02 s; h = 0: the committed phase) at a
    random committed state against central differences of its residual: the lift's part alone, the
    difference of the cable with and without it."""
    base = make_cable(MoorDynLinear(2.0e6), order)
    law = VivLaw(3.0, 0.08, 0.18, end_length=2.0)
    cable = _with_viv(base, law)
    stack = cable.stack
    assert stack.has_viv and stack.internal_size == 4 * stack.viscoelastic.slow_strain.size
    rng = np.random.default_rng(order)
    shape = stack.viv.phase.shape
    squares = [rng.uniform(0.05, 0.5, shape), rng.uniform(1.0, 5.0, shape)] if measured else [np.zeros(shape)] * 2
    stack.set_internal(stack.internal_vector(np.zeros(shape), None, [rng.uniform(0, 6, shape)] + squares))
    for c in (stack, base.stack):
        c.kernel.relaxation_step = h
    x, v, a = random_state(cable, seed=order)
    a *= 3.0
    n = cable.n_dof
    for which, (cK, cC, cM) in {"x": (1, 0, 0), "v": (0, 1, 0), "a": (0, 0, 1)}.items():
        without = band_to_dense(base.assemble(x, v, a, cK, cC, cM)[1], base.bandwidth, base.bandwidth)
        jac = band_to_dense(cable.assemble(x, v, a, cK, cC, cM)[1], cable.bandwidth, cable.bandwidth) - without
        fd = np.zeros((n, n))
        for k in range(n):
            step = 1e-6 * (1.0 + abs({"x": x, "v": v, "a": a}[which].flat[k]))
            plus, minus = [x.copy(), v.copy(), a.copy()], [x.copy(), v.copy(), a.copy()]
            plus["xva".index(which)].flat[k] += step
            minus["xva".index(which)].flat[k] -= step
            lift = [c.assemble(*plus, want_matrix=False)[0] - c.assemble(*minus, want_matrix=False)[0]
                    for c in (cable, base)]
            fd[:, k] = (lift[0] - lift[1]) / (2 * step)
        scale = np.abs(fd).max()
        if which == "a" and h == 0.0:
            # the committed phase: no acceleration in the lift (the differences are round-off of the inertia)
            assert np.abs(jac).max() == 0.0 and scale < 1e-6 * np.abs(without).max()
            continue
        assert scale > 0.0
        err = np.abs(jac - fd).max() / scale
        assert err < 2e-6, f"d/d{which}: relative error {err:.2e}"


def test_statics_has_no_lift():
    """h = ∞ (the static solve): MoorDyn has no VIV while it finds its initial conditions; neither has this."""
    base = make_cable(MoorDynLinear(2.0e6), 2)
    cable = _with_viv(base, VivLaw(3.0))
    x, v, a = random_state(cable, seed=3)
    cable.stack.kernel.relaxation_step = base.stack.kernel.relaxation_step = np.inf
    assert np.array_equal(cable.assemble(x, v, a)[0], base.assemble(x, v, a)[0])


def test_record_layout():
    r = _record(cl=0.7)
    assert r.dtype == VIV_LAW and r["lift"] == pytest.approx(0.5 * RHO * D * 0.7) and r["diameter"] == D


def test_bad_parameters():
    from pymoorfem.errors import ParameterError
    with pytest.raises(ParameterError):
        VivLaw(0.7, spread=0.2, centre=0.18)
    with pytest.raises(ParameterError):
        VivLaw(-1.0)
