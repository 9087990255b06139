"""A discretised cable: the weak form of paper Eqs. 45 and 48 in 3-D.

With nodal positions x_a (x = X + u, so the unknowns are displacements shifted by the fixed reference
positions), the discrete residual at node a is

    R_a = ∫ φ_a (ρ₀A + added mass) ü |J| dr                      inertia
        + ∫ ψ_a N t dr                                            internal: (∇_r w·Qᵀ) : K |J| dr
        − ∫ φ_a (B + b_bed + b_drag) |J| dr                       external (Eqs. 19–26)

where N = N(Λ) + BA·Λ̇ is the axial force of the material law (K = F·S has magnitude N per unit
reference area·A). With Q = J/|J|² and K = (N/A)(j/|j|) ⊗ T, the contraction (ψ_a ⊗ Q) : K |J|
reduces to ψ_a N t, which is the term coded (in C: ``pymoorfem/kernels/cable.c``, reached through
:mod:`pymoorfem.physics.cable_kernel`). The Jacobian is
returned combined as c_K ∂R/∂x + c_C ∂R/∂v + c_M ∂R/∂a in banded storage, which is what Newton needs for
a static solve (c_K = 1) and for a generalised-α step.

A section with bending stiffness EI > 0, or a moment–curvature table (MoorDyn's EI curve, the material law of
the same energy), adds the energy of a torsion-free Kirchhoff rod with interior-penalty
jumps of the tangent at element boundaries (``pymoorfem/kernels/bending.h``); its ends are pinned, or
cantilevered when a unit tangent is prescribed there (:meth:`pymoorfem.physics.cable_stack.CableStack.set_end_tangent`).

Symbols: φ_a, ψ_a = dφ_a/dr shape functions; j = x' deformed tangent; Λ = |j|/|J| stretch; t = j/|j|.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..fem.banded import band_zeros
from ..fem.basis import LineBasis
from .bending import vertex_bending
from .cable_kernel import SECTION, bandwidth_of
from .cable_stack import CableStack, write_end_tangent
from .environment import Environment
from .section import LineSection
from .viv import VivLaw

__all__ = ["Cable", "default_bending_penalty"]


def default_bending_penalty(order: int) -> float:
    """σ of the interior-penalty bending terms for elements of order p: 1 for p = 1 (the discrete elastic rod's
    hinge, where the consistency term vanishes), else p² (coercive: the threshold below which a straight
    beam's bending tangent has a negative eigenvalue is close to p(p − 1)/2, measured for p = 2 … 6 in
    ``tests/physics/test_bending.py``)."""
    return 1.0 if order == 1 else float(order * order)


@dataclass(frozen=True, eq=False)
class Cable:
    """A discretised cable: basis (mesh, element, reference curve) + section + environment + loads.

    It knows nothing of its ends or of a solver: it maps nodal positions, velocities and accelerations
    to the residual "inertia + internal − external" and its Jacobian.

    Parameters
    ----------
    basis : LineBasis
    section : LineSection
    environment : Environment
    body_force : array (3,) or None
        Force per unit reference length [N/m]; by default the submerged weight −(m − ρ_w A_d) g ẑ.
    drag_on_stretched_length : bool
        Drag per unit stretched length (MoorDyn, default) or per unit reference length (the paper).
    friction_length : float or None
        The length [m] over which MoorDyn's seabed-friction damping μ·FricDamp (a force per node
        and m/s) is spread: MoorDyn's segment length L/N; by default the element length.
    friction_static_scale : float
        MoorDyn's StatDynFricScale [-]: the damping holds up to this multiple of the kinetic friction
        μ|f_z|, beyond which the friction is the kinetic one (1: F = min(a|v|, μ|f_z|)).
    bending_penalty : float or None
        σ of the interior-penalty bending terms [-] (only read when ``section.ei > 0``); by default
        :func:`default_bending_penalty` of the element order.
    end_tangents : tuple of (array (3,) or None)
        The prescribed unit tangents (pointing from A to B) of cantilevered ends A and B; None: a pinned
        end. Only read when ``section.ei > 0``.
    viv : VivLaw or None
        MoorDyn's cross-flow VIV lift (physics/viv.py); None: none.
    """

    basis: LineBasis
    section: LineSection
    environment: Environment
    body_force: np.ndarray | None = None
    drag_on_stretched_length: bool = True
    friction_length: float | None = None
    friction_static_scale: float = 1.0
    bending_penalty: float | None = None
    end_tangents: tuple = (None, None)
    viv: VivLaw | None = None

    def __post_init__(self):
        sec, env = self.section, self.environment
        record = np.zeros(1, dtype=SECTION)[0]
        record["law"] = int(sec.material.law)
        record["ea"] = sec.material.ea
        record["ba"] = sec.material.ba
        record["mass"] = sec.mass_per_length
        Ad = sec.displaced_area
        record["added_mass_normal"] = env.water_density * Ad * sec.ca
        record["added_mass_axial"] = env.water_density * Ad * sec.caax
        record["drag_normal"] = 0.5 * env.water_density * sec.cd * sec.diameter
        record["drag_axial"] = 0.5 * env.water_density * sec.cdax * np.pi * sec.diameter
        record["displaced_mass"] = env.water_density * Ad
        record["buoyancy"] = env.water_density * env.gravity * Ad
        record["wet_radius"] = 0.5 * sec.diameter
        record["drag_on_stretched"] = 1 if self.drag_on_stretched_length else 0
        record["seabed_z"] = env.seabed_z if np.isfinite(env.depth) else -np.inf
        record["seabed_stiffness"] = env.seabed_stiffness * sec.diameter
        record["seabed_damping"] = env.seabed_damping * sec.diameter
        record["seabed_smoothing"] = env.seabed_smoothing
        record["seabed_vertical"] = 1 if env.vertical_seabed_contact else 0
        if self.body_force is None:
            fb = np.array([0.0, 0.0, -sec.submerged_weight(env.gravity, env.water_density)])
        else:
            fb = np.asarray(self.body_force, dtype=float).reshape(3)
        record["body_force_x"], record["body_force_y"], record["body_force_z"] = fb
        if env.has_seabed_friction:
            length = self.friction_length
            if length is None:
                length = float(np.sum(self.basis.weight_r * self.basis.J_norm)) / self.basis.mesh.n_elements
            _friction_record(record, env, length)
        if not (np.isfinite(self.friction_static_scale) and self.friction_static_scale > 0):
            raise ParameterError("StatDynFricScale", self.friction_static_scale, "a positive ratio of static to "
                                 "kinetic friction")
        record["friction_static_scale"] = self.friction_static_scale
        self._bending_record(record)
        object.__setattr__(self, "properties", record)
        object.__setattr__(self, "bandwidth", bandwidth_of(self.basis.mesh.order, sec.ei > 0))
        object.__setattr__(self, "_stack", None)
        b = self.basis
        # the reference geometry as built: a change of the reference length rescales these (no drift)
        object.__setattr__(self, "_built", _BuiltGeometry(b.reference_length, b.mesh.vertices.copy(),
                                                          b.weight_r.copy(), b.dphi_dr.copy(), b.X_nodes.copy(),
                                                          self.friction_length))

    def _bending_record(self, record):
        """EI, σ and the end conditions of the bending terms into the section record."""
        order = self.basis.mesh.order
        sigma = default_bending_penalty(order) if self.bending_penalty is None else float(self.bending_penalty)
        if not (np.isfinite(sigma) and sigma > 0):
            raise ParameterError("bending_penalty", self.bending_penalty, "a positive penalty factor σ [-]")
        record["ei"] = self.section.ei
        record["bending_penalty"] = sigma
        for end, tangent in zip("ab", self.end_tangents):
            record[f"clamped_{end}"] = 0 if tangent is None else 1
            if tangent is not None:
                write_end_tangent(record, end, tangent)

    @property
    def has_bending(self) -> bool:
        return self.section.ei > 0

    # ------------------------------------------------------------------ sizes
    @property
    def n_nodes(self) -> int:
        return self.basis.n_nodes

    @property
    def n_dof(self) -> int:
        return 3 * self.basis.n_nodes

    @property
    def body_force_per_length(self) -> np.ndarray:
        """Constant force per unit reference length [N/m]."""
        r = self.properties
        return np.array([r["body_force_x"], r["body_force_y"], r["body_force_z"]])

    @property
    def stack(self) -> "CableStack":
        """This cable alone as a :class:`CableStack` (built once)."""
        if self._stack is None:
            object.__setattr__(self, "_stack", CableStack([self]))
        return self._stack

    def new_matrix(self) -> np.ndarray:
        """Zeroed band storage for the Jacobian."""
        return band_zeros(self.n_dof, self.bandwidth, self.bandwidth)

    def with_material(self, material) -> "Cable":
        """This cable with another axial law (the same basis, environment and loads)."""
        return dataclasses.replace(self, section=dataclasses.replace(self.section, material=material))

    # ------------------------------------------------------------------ run-time changes (CableStack's)
    def _rescale_reference(self, length: float) -> None:
        """Stretch the reference parameter r uniformly so that the reference length is ``length`` [m], in
        place: r, the quadrature weights dr and the reference curve X scale by f = length/L_built, the
        shape derivatives d/dr by 1/f (|J| = |dX/dr| is unchanged), exactly as a basis built for the new
        length; the friction damping per unit length follows its length scale."""
        built = self._built
        f = float(length) / built.length
        b = self.basis
        b.mesh.vertices[:] = built.vertices[0] + f * (built.vertices - built.vertices[0])
        b.weight_r[...] = f * built.weight_r
        b.dphi_dr[...] = built.dphi_dr / f
        b.X_nodes[...] = built.X_nodes[0] + f * (built.X_nodes - built.X_nodes[0])
        r = self.properties
        if self.environment.has_seabed_friction:
            friction = None if built.friction_length is None else f * built.friction_length
            object.__setattr__(self, "friction_length", friction)
            if friction is None:
                friction = float(np.sum(b.weight_r * b.J_norm)) / b.mesh.n_elements
            _friction_record(r, self.environment, friction)
        if self._stack is not None:
            self._stack._load_cable(0)

    def _set_axial_stiffness(self, ea: float) -> None:
        """EA [N] of the axial law, in place (its other data unchanged)."""
        material = dataclasses.replace(self.section.material, ea=float(ea))
        object.__setattr__(self, "section", dataclasses.replace(self.section, material=material))
        self.properties["ea"] = float(ea)
        if self._stack is not None:
            self._stack._load_cable(0)

    # ------------------------------------------------------------------ weak form
    def assemble(self, x, v, a, cK=1.0, cC=0.0, cM=0.0, R=None, ab=None, want_matrix=True):
        """Residual and combined Jacobian c_K ∂R/∂x + c_C ∂R/∂v + c_M ∂R/∂a at nodal (x, v, a).

        Parameters
        ----------
        x, v, a : ndarray (n_nodes, 3)
            Nodal positions [m], velocities [m/s], accelerations [m/s²].

        Returns
        -------
        R : ndarray (3·n_nodes,) [N]
        ab : ndarray, band storage (see :mod:`pymoorfem.fem.banded`), or None
        """
        return self.stack.assemble(x, v, a, cK, cC, cM, R=R, ab=ab, want_matrix=want_matrix)

    # ------------------------------------------------------------------ post-processing
    def fields(self, x, v=None) -> dict:
        """Fields at the quadrature points: stretch, axial force, energies, positions.

        Returns a dict of arrays of shape (n_elements, n_quad): ``stretch`` Λ [-], ``green_strain`` e [-],
        ``engineering_strain`` ε [-], ``axial_force`` N [N] (material + damping), ``stress`` N/A [Pa],
        ``strain_energy_density`` [J/m], ``kinetic_energy_density`` [J/m] (per unit reference length),
        and ``position`` (…, 3) [m], plus ``weight`` (quadrature measure |J| dr [m]).
        """
        b = self.basis
        v = np.zeros_like(x) if v is None else v
        out = np.empty(b.weight_r.shape + (7,))
        self.stack.kernel.fields(0, x, v, out)
        lam = out[..., 0]
        return {
            "stretch": lam,
            "green_strain": 0.5 * (lam * lam - 1.0),
            "engineering_strain": lam - 1.0,
            "axial_force": out[..., 1],
            "stress": out[..., 1] / self.section.structural_area,
            "strain_energy_density": out[..., 2],
            "kinetic_energy_density": out[..., 3],
            "position": out[..., 4:7],
            "weight": b.weight_r * b.J_norm,
        }

    def segment_axial_forces(self, x, v, elements_per_segment: int) -> np.ndarray:
        """The mean axial force vector N t over each group of ``elements_per_segment`` elements [N],
        (n_elements / k, 3): MoorDyn's segment tensions."""
        k = int(elements_per_segment)
        out = np.empty((self.basis.mesh.n_elements // k, 3))
        self.stack.kernel.segment_axial_forces(0, x, v, k, out)
        return out

    def strain_energy(self, x) -> float:
        """∫ W(Λ) |J| dr [J], with the quadrature of the axial term (the reduced rule with bending)."""
        if self.has_bending:
            return self.stack.kernel.strain_energy(0, np.ascontiguousarray(x, dtype=float))
        f = self.fields(x)
        return float(np.sum(f["strain_energy_density"] * f["weight"]))

    def kinetic_energy(self, x, v) -> float:
        """½ ∫ ρ₀A |u̇|² |J| dr [J] (structural mass only)."""
        f = self.fields(x, v)
        return float(np.sum(f["kinetic_energy_density"] * f["weight"]))

    def bending_energy(self, x) -> float:
        """Π_b, the bending energy with its interior-penalty terms (``kernels/bending.h``) [J]; 0 for a cable."""
        return self.stack.kernel.bending_energy(0, np.ascontiguousarray(x, dtype=float)) if self.has_bending else 0.0

    def vertex_bending(self, x):
        """Curvature and bending moment at the element vertices (:func:`pymoorfem.physics.bending.vertex_bending`)."""
        return vertex_bending(self.stack, 0, x)

    def potential_energy(self, x) -> float:
        """Strain energy + bending energy + potential of the constant body force + the buoyancy the dry part above
        the free surface does not have (with ``environment.free_surface``) + seabed spring energy [J]."""
        f = self.fields(x)
        w = f["weight"]
        pos = f["position"]
        r = self.properties
        if self.has_bending:
            e = self.strain_energy(x) + self.bending_energy(x)
        else:
            e = np.sum(f["strain_energy_density"] * w)
        e -= np.sum((pos @ self.body_force_per_length) * w)
        if self.environment.free_surface:  # the buoyancy the dry part does not have
            e += self.stack.kernel.dry_potential(0, np.ascontiguousarray(x, dtype=float))
        if np.isfinite(r["seabed_z"]):
            pen = r["seabed_z"] - pos[..., 2]
            h = 0.5 * r["seabed_smoothing"]
            k = r["seabed_stiffness"]
            if h > 0:  # the energy of the C¹-blended spring of loads.seabed_normal
                blend = np.where(pen > -h, k * np.clip(pen + h, 0.0, 2 * h) ** 3 / (12.0 * h), 0.0)
                deep = np.where(pen > h, 0.5 * k * (pen * pen - h * h) + 2.0 * k * h * h / 3.0, 0.0)
                e += np.sum(np.where(pen > h, deep, blend) * w)
            else:
                pen = np.where(pen > 0, pen, 0.0)
                e += 0.5 * k * np.sum(pen * pen * w)
        return float(e)

    def deformed_length(self, x) -> float:
        """∫ |j| dr = ∫ Λ |J| dr [m]."""
        f = self.fields(x)
        return float(np.sum(f["stretch"] * f["weight"]))


@dataclass(frozen=True)
class _BuiltGeometry:
    """A cable's reference geometry as its basis was built (see :meth:`Cable._rescale_reference`)."""

    length: float               # [m]
    vertices: np.ndarray        # element boundaries in r [m]
    weight_r: np.ndarray        # [m]
    dphi_dr: np.ndarray         # [1/m]
    X_nodes: np.ndarray         # [m]
    friction_length: float | None
def _friction_record(record, env: Environment, length: float) -> None:
    """The seabed friction of ``env`` into a section record, its damping spread over MoorDyn's node length
    ``length`` [m]: MoorDyn-C's μ on the whole velocity along the seabed, or MoorDyn-F's MU_KT on its
    transverse and MU_KA on its axial part (kernels/loads.h, Friction)."""
    record["friction_coefficient"] = env.seabed_friction
    record["friction_damping"] = env.seabed_friction * env.seabed_friction_damping / length
    if env.seabed_friction_axial is not None:
        record["friction_split"] = 1
        record["friction_axial_coefficient"] = env.seabed_friction_axial
        record["friction_axial_damping"] = env.seabed_friction_axial * env.seabed_friction_damping / length
