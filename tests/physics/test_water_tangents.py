"""The tangents of the water's loads against central finite differences of their residual: drag on the
water's velocity, added mass and Froude–Krylov on its acceleration, the wetted part of elements cut by
the free surface (the waterline stiffness), and contact and friction on a sloped, twisted 3-D seabed."""
import numpy as np
import pytest

from pymoorfem.fem.banded import band_to_dense
from pymoorfem.fem.basis import LineBasis
from pymoorfem.fem.mesh import Mesh1D
from pymoorfem.io.water_kinematics import Currents, WaterKinematicsFiles, WaveKin
from pymoorfem.physics.cable import Cable
from pymoorfem.physics.environment import CurrentProfile, Environment
from pymoorfem.physics.materials import MoorDynLinear
from pymoorfem.physics.seafloor import Seafloor
from pymoorfem.physics.section import LineSection
from pymoorfem.physics.water_kinematics import build_water_kinematics

STILL = build_water_kinematics(WaterKinematicsFiles(WaveKin.NONE, Currents.NONE), depth=30.0)


def sloped_seafloor():
    """A bilinear seabed with slopes in x and y and a twist (∂²b/∂x∂y ≠ 0) under the line."""
    x = np.array([-10.0, 5.0, 20.0, 40.0])
    y = np.array([-8.0, 3.0, 12.0])
    z = -26.0 + 0.15 * x[:, None] - 0.1 * y[None, :] + 0.02 * x[:, None] * y[None, :] / 10.0
    z[2, 1] += 0.8
    return Seafloor.from_grid(x, y, z)


def make_cable(order, friction, seafloor, surface=True, field=True, current=True, vertical=False):
    mesh = Mesh1D.uniform(40.0, 6, order)
    curve = lambda r: np.stack([0.6 * r, 0.15 * r, -26.3 + 0.74 * r], axis=1)   # from the seabed up through z = 0
    basis = LineBasis.build(mesh, curve)
    section = LineSection(diameter=0.15, mass_per_length=30.0, material=MoorDynLinear(2.0e6, ba=3.0e4),
                          cd=1.2, cdax=0.3, ca=0.9, caax=0.4)
    current = (CurrentProfile(np.array([-30.0, -10.0, 0.0]),
                              np.array([[0.1, 0.0, 0.0], [0.6, 0.3, 0.05], [0.9, -0.2, 0.0]]))
               if current else CurrentProfile.still())
    env = Environment(depth=26.0, seabed_stiffness=3e5, seabed_damping=3e4, seabed_smoothing=0.05, current=current,
                      seabed_friction=friction, seabed_friction_damping=2.0e3, water=STILL if field else None,
                      free_surface=surface, seafloor=seafloor, vertical_seabed_contact=vertical)
    return Cable(basis, section, env)


def random_state(cable, seed):
    rng = np.random.default_rng(seed)
    X = cable.basis.X_nodes
    x = X * np.array([1.02, 1.02, 1.0]) + 0.3 * rng.normal(size=X.shape)
    x[:2, 2] -= 0.8                                               # the lowest nodes into the seabed
    v = rng.normal(size=X.shape)
    a = rng.normal(size=X.shape)
    nodes = cable.stack.water.nodes
    if nodes is not None:
        nodes.velocity[:] = rng.normal(scale=0.7, size=nodes.velocity.shape)
        nodes.acceleration[:] = rng.normal(scale=0.5, size=nodes.acceleration.shape)
        nodes.elevation[:] = 0.8 * np.sin(0.3 * X[:, 0])
    return x, v, a


def check_tangent(cable, x, v, a, tol=2e-6):
    n, kl = cable.n_dof, cable.bandwidth
    for which, coefficients in {"x": (1, 0, 0), "v": (0, 1, 0), "a": (0, 0, 1)}.items():
        _, ab = cable.assemble(x, v, a, *coefficients)
        jac = band_to_dense(ab, kl, kl)
        fd = np.zeros((n, n))
        idx = "xva".index(which)
        for k in range(n):
            h = {"x": 1e-6, "v": 1e-5, "a": 1e-2}[which] * (1.0 + abs((x, v, a)[idx].flat[k]))
            plus, minus = [x.copy(), v.copy(), a.copy()], [x.copy(), v.copy(), a.copy()]
            plus[idx].flat[k] += h
            minus[idx].flat[k] -= h
            fd[:, k] = (cable.assemble(*plus, want_matrix=False)[0] - cable.assemble(*minus, want_matrix=False)[0]) / (2 * h)
        err = np.abs(jac - fd).max() / np.abs(fd).max()
        assert err < tol, f"d/d{which}: relative error {err:.2e}"


@pytest.mark.parametrize("order", [1, 2, 3])
@pytest.mark.parametrize("friction", [0.0, 0.6])
@pytest.mark.parametrize("vertical", [False, True])
def test_water_and_seabed_tangents(order, friction, vertical):
    cable = make_cable(order, friction, sloped_seafloor(), vertical=vertical)
    x, v, a = random_state(cable, seed=10 + order)
    z = x[:, 2] - cable.stack.water.nodes.elevation
    assert z.min() < -20 and z.max() > 1.5                        # the line pierces the surface
    bed = cable.environment.seafloor.z_at(x[:, 0], x[:, 1])
    assert np.any(x[:, 2] < bed)                                  # and touches the seabed
    check_tangent(cable, x, v, a)


def test_cut_elements_integrate_the_wetted_part():
    """A straight line from z = −26.3 to z = +3.3 in still water (ζ = 0): its buoyancy is ρ g A_d times the
    length below z = 0 exactly, whatever the element the surface cuts (the moment-fitted rule is exact for
    the linear test functions' sum)."""
    for order in (1, 2, 3):
        cable = make_cable(order, 0.0, None, field=False, current=False)
        X = cable.basis.X_nodes
        zero = np.zeros_like(X)
        R_wet, _ = make_cable(order, 0.0, None, surface=False, field=False, current=False).assemble(X, zero, zero, want_matrix=False)
        R, _ = cable.assemble(X, zero, zero, want_matrix=False)
        sec, env = cable.section, cable.environment
        dry_length = 40.0 * 3.3 / (3.3 + 26.3) * np.linalg.norm([0.6, 0.15, 0.74])   # of the reference curve
        lost = env.water_density * env.gravity * sec.displaced_area * dry_length
        np.testing.assert_allclose(R.reshape(-1, 3).sum(axis=0)[2] - R_wet.reshape(-1, 3).sum(axis=0)[2], lost,
                                   rtol=1e-12)
