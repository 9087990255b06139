"""A discretised cable and a stack of cables: the weak form of paper Eqs. 45 and 48 in 3-D.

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
cantilevered when a unit tangent is prescribed there (:meth:`CableStack.set_end_tangent`).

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
from .cable_kernel import (SECTION, Bathymetry, CableKernel, DampingCurves, LineMesh, LineSections, ViscoelasticState,
                           Water, WaterSamples, bandwidth_of)
from .environment import Environment
from .materials import SaintVenantKirchhoff
from .section import LineSection
from .syrope import SYROPE_LAW
from .viscoelastic import VISCOELASTIC_LAW

__all__ = ["Cable", "CableStack", "default_bending_penalty"]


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
                _set_tangent(record, end, tangent)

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


def _bending_tables(sections) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The EI tables of ``sections``, concatenated (curvature [1/m], moment [N·m], start), as bending.h reads
    them: empty for a constant EI."""
    tables = [s.bending_curve for s in sections]
    k = [np.zeros(0) if t is None else t.curvature for t in tables]
    m = [np.zeros(0) if t is None else t.moment for t in tables]
    start = np.cumsum([0] + [a.size for a in k]).astype(np.int64)
    return (np.ascontiguousarray(np.concatenate([np.zeros(0)] + k), dtype=float),
            np.ascontiguousarray(np.concatenate([np.zeros(0)] + m), dtype=float), start)


def _water(env: Environment, n_nodes: int) -> Water:
    """The kernels' water of an environment: its current profile, samples at the n nodes when the water
    moves (env.water), the free surface and the 3-D seabed."""
    current = env.current
    seabed = None
    if env.seafloor is not None and not env.seafloor.is_flat:
        sea = env.seafloor
        seabed = Bathymetry(np.ascontiguousarray(sea.tables.x), np.ascontiguousarray(sea.tables.y),
                            np.ascontiguousarray(sea.grid_z))
    return Water(np.ascontiguousarray(current.z, dtype=float), np.ascontiguousarray(current.velocity, dtype=float),
                 WaterSamples.zeros(n_nodes) if env.water is not None else None, bool(env.free_surface), seabed)


@dataclass(frozen=True)
class _BuiltGeometry:
    """A cable's reference geometry as its basis was built (see :meth:`Cable._rescale_reference`)."""

    length: float               # [m]
    vertices: np.ndarray        # element boundaries in r [m]
    weight_r: np.ndarray        # [m]
    dphi_dr: np.ndarray         # [1/m]
    X_nodes: np.ndarray         # [m]
    friction_length: float | None
def _set_tangent(record, end: str, tangent) -> None:
    t = np.asarray(tangent, dtype=float).reshape(3)
    norm = float(np.linalg.norm(t))
    if not (np.isfinite(norm) and norm > 0):
        raise ParameterError(f"end_tangents[{'ab'.index(end)}]", tangent, "a non-zero direction")
    t = t / norm
    record[f"tangent_{end}_x"], record[f"tangent_{end}_y"], record[f"tangent_{end}_z"] = t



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

class CableStack:
    """Several cables whose nodal unknowns are stacked one after the other (a mooring system's lines),
    assembled by one call of the compiled kernel into one residual and one block-banded matrix.

    All cables must share the element order and the quadrature and the environment's water; the band is
    the widest any of them needs (kl = ku = 3 (2p + 1) − 1 when one has bending stiffness, else
    3 (p + 1) − 1). :attr:`mesh`, :attr:`sections` and :attr:`water` are the kernel's data, read by
    the C kernels through :attr:`kernel` (:class:`~pymoorfem.physics.cable_kernel.CableKernel`), which
    points into these arrays: edit them in place, never replace them.
    """

    def __init__(self, cables, current=None):
        cables = list(cables)
        if not cables:
            self._empty(current)
            return
        first = cables[0]
        for c in cables:
            if c.basis.mesh.order != first.basis.mesh.order or c.basis.n_quad != first.basis.n_quad:
                raise ValueError("the cables of a stack need the same element order and quadrature")
        self.cables = cables
        self.bandwidth = max(c.bandwidth for c in cables)
        node_offsets = np.cumsum([0] + [c.n_nodes for c in cables])
        self.node_offsets = node_offsets
        self.n_nodes = int(node_offsets[-1])
        self.n_dof = 3 * self.n_nodes
        elements = np.cumsum([0] + [c.basis.mesh.n_elements for c in cables]).astype(np.int64)
        conn = np.concatenate([c.basis.connectivity + off for c, off in zip(cables, node_offsets)]).astype(np.int64)
        dphi = np.concatenate([c.basis.dphi_dr for c in cables])
        wr = np.concatenate([c.basis.weight_r for c in cables])
        Jn = np.concatenate([c.basis.J_norm for c in cables])
        phi = np.ascontiguousarray(first.basis.phi)
        bending = [np.concatenate([getattr(c.basis, name) for c in cables])
                   for name in ("d2phi_dr2", "dphi_dr_ends", "d2phi_dr2_ends", "J_ends", "element_length",
                                "dphi_dr_reduced", "weight_r_reduced", "J_norm_reduced")]
        self.mesh = LineMesh(elements, conn, phi, dphi, wr, Jn, *bending)
        curves = [c.section.material for c in cables]
        self.sections = LineSections(
            np.array([c.properties for c in cables], dtype=SECTION),
            np.ascontiguousarray(np.concatenate([m.curve_strain for m in curves]), dtype=float),
            np.ascontiguousarray(np.concatenate([m.curve_tension for m in curves]), dtype=float),
            np.cumsum([0] + [m.curve_strain.size for m in curves]).astype(np.int64),
            np.zeros(int(elements[-1]) + len(cables)), *_bending_tables([c.section for c in cables]))
        self.water = _water(first.environment, self.n_nodes)
        laws = np.zeros(len(cables), dtype=VISCOELASTIC_LAW)
        syrope = np.zeros(len(cables), dtype=SYROPE_LAW)
        peak = np.zeros(wr.shape)
        for k, m in enumerate(curves):
            if m.viscoelastic is not None:
                laws[k] = m.viscoelastic.record()
            if m.syrope is not None:
                syrope[k] = m.syrope.record()[0]
                peak[elements[k]:elements[k + 1]] = m.syrope.tmax0
        self.viscoelastic = ViscoelasticState(laws, np.zeros(wr.shape), syrope, peak)
        #: whether a cable has a state of its own (a viscoelastic or Syrope rope), and a Syrope rope's T_max
        self.has_syrope = bool(np.any(syrope["shape"] != 0))
        self.has_state = bool(np.any(laws["mode"] != 0)) or self.has_syrope
        self.damping = DampingCurves(
            np.ascontiguousarray(np.concatenate([m.damping_rate for m in curves]), dtype=float),
            np.ascontiguousarray(np.concatenate([m.damping_force for m in curves]), dtype=float),
            np.cumsum([0] + [m.damping_rate.size for m in curves]).astype(np.int64))
        self.kernel = CableKernel(self.mesh, self.sections, self.water, self.bandwidth, self.n_nodes,
                                  self.viscoelastic, self.damping)

    @classmethod
    def empty(cls, order: int, current) -> "CableStack":
        """A stack of no cable (a system of bodies, rods and points only), for elements of ``order`` and
        the water's current profile ``current``: every array has no element."""
        stack = cls.__new__(cls)
        stack._empty(current, order)
        return stack

    def _empty(self, current, order: int = 1) -> None:
        """Fill this stack as one of no cable (see :meth:`empty`)."""
        if current is None:
            raise ValueError("a CableStack without cables needs the current profile")
        p, nq = int(order), int(order) + 1
        self.cables = []
        self.bandwidth = 3 * (p + 1) - 1
        self.node_offsets = np.zeros(1, dtype=np.int64)
        self.n_nodes, self.n_dof = 0, 0
        self.mesh = LineMesh(np.zeros(1, np.int64), np.zeros((0, p + 1), np.int64), np.zeros((nq, p + 1)),
                             np.zeros((0, nq, p + 1)), np.zeros((0, nq)), np.zeros((0, nq)),
                             np.zeros((0, nq, p + 1)), np.zeros((0, 2, p + 1)), np.zeros((0, 2, p + 1)),
                             np.zeros((0, 2)), np.zeros(0), np.zeros((0, p, p + 1)), np.zeros((0, p)),
                             np.zeros((0, p)))
        self.sections = LineSections(np.zeros(0, dtype=SECTION), np.zeros(0), np.zeros(0), np.zeros(1, np.int64),
                                     np.zeros(0), *_bending_tables([]))
        self.water = Water(np.ascontiguousarray(current.z, dtype=float),
                           np.ascontiguousarray(current.velocity, dtype=float))
        self.viscoelastic = None
        self.has_state = self.has_syrope = False
        self.kernel = CableKernel(self.mesh, self.sections, self.water, self.bandwidth, 0)

    @property
    def internal_size(self) -> int:
        """The number of internal variables of the stacked cables' state: ε₁ or s at every quadrature point,
        then T_max at every one when a cable is a Syrope rope (0 without a state)."""
        if not self.has_state:
            return 0
        return self.viscoelastic.slow_strain.size * (2 if self.has_syrope else 1)

    def internal_vector(self, slow, peak) -> np.ndarray:
        """The internal variables of the arrays ``slow`` (ε₁ or s) and ``peak`` (T_max), as one vector."""
        if not self.has_syrope:
            return np.ravel(slow).copy()
        return np.concatenate([np.ravel(slow), np.ravel(peak)])

    def set_internal(self, internal) -> None:
        """Give the cables with a state the internal variables ``internal`` (:attr:`internal_size` values:
        ε₁ or s [-], then T_max [N] with Syrope ropes), here and in each cable's own stack (which
        :meth:`Cable.fields` and the segment forces read)."""
        if not self.has_state:
            return
        own = self.viscoelastic
        n = own.slow_strain.size
        internal = np.ravel(internal)
        np.copyto(own.slow_strain, np.reshape(internal[:n], own.slow_strain.shape))
        if self.has_syrope:
            np.copyto(own.peak_tension, np.reshape(internal[n:2 * n], own.peak_tension.shape))
        first = self.mesh.first_element
        for k, c in enumerate(self.cables):
            alone = c.stack
            if alone is not self and alone.has_state:
                np.copyto(alone.viscoelastic.slow_strain, own.slow_strain[first[k]:first[k + 1]])
                np.copyto(alone.viscoelastic.peak_tension, own.peak_tension[first[k]:first[k + 1]])

    def new_matrix(self) -> np.ndarray:
        return band_zeros(self.n_dof, self.bandwidth, self.bandwidth)

    # ------------------------------------------------------------------ run-time line properties
    def set_reference_length(self, k: int, length: float) -> None:
        """Give cable k the reference (unstretched) length ``length`` [m], in place in the kernels' data.

        The reference parameter is stretched uniformly (every element's reference length, mass and weight
        scale with the length, as MoorDyn's segments l = L/N do); the nodes stay where they are, so the
        stretch, and with it the tension, changes at once. Factors kept by a solver must be forgotten.
        """
        length = float(length)
        if not (np.isfinite(length) and length > 0):
            raise ParameterError("unstretched length", length, "a positive, finite length [m]")
        self.cables[k]._rescale_reference(length)
        self._load_cable(k)

    def set_axial_stiffness(self, k: int, ea: float) -> None:
        """Give cable k the axial stiffness EA [N], in place (a tabulated law keeps its curve: EA then
        only sets scales, as MoorDyn's constant EA does for a nonlinear line)."""
        ea = float(ea)
        if not (np.isfinite(ea) and ea > 0):
            raise ParameterError("EA", ea, "a positive, finite axial stiffness [N]")
        self.cables[k]._set_axial_stiffness(ea)
        self._load_cable(k)

    def compression_resisting(self, lengths=None) -> "CableStack":
        """The same cables with the Saint Venant–Kirchhoff law of their EA and BA, which resists
        compression, on copies of their bases (so that they can be changed independently): the problem of
        a static warm start (:func:`pymoorfem.solvers.static.solve_static`). ``lengths`` maps cable
        indices to other reference lengths [m] for those cables."""
        if not self.cables:
            return self
        cables = []
        for c in self.cables:
            b = c.basis
            basis = dataclasses.replace(b, mesh=dataclasses.replace(b.mesh, vertices=b.mesh.vertices.copy()),
                                        dphi_dr=b.dphi_dr.copy(), weight_r=b.weight_r.copy(),
                                        X_nodes=b.X_nodes.copy(), J_norm=b.J_norm.copy())
            m = c.section.material
            cables.append(dataclasses.replace(c.with_material(SaintVenantKirchhoff(m.ea, m.ba)), basis=basis))
        stack = CableStack(cables)
        for k, length in (lengths or {}).items():
            stack.set_reference_length(k, length)
        return stack

    def _load_cable(self, k: int) -> None:
        """Copy cable k's basis and section record into the stacked arrays, in place."""
        c = self.cables[k]
        e0, e1 = int(self.mesh.first_element[k]), int(self.mesh.first_element[k + 1])
        self.mesh.dphi_dr[e0:e1] = c.basis.dphi_dr
        self.mesh.weight_r[e0:e1] = c.basis.weight_r
        self.mesh.J_norm[e0:e1] = c.basis.J_norm
        self.sections.properties[k] = c.properties
    def set_internal_pressure(self, cable: int, pressure, bending: bool = True) -> None:
        """The pressure P [Pa] of the fluid cable ``cable`` conveys, at each of its vertices (n_elements + 1
        values) or one for all, and whether its bending load −P A dt/dS (A = π d²/4) acts (MoorDyn's
        SetLinePressInt and SetLinePressBend). Read by the next assembly."""
        k = int(cable)
        first = int(self.mesh.first_element[k]) + k
        n_vertices = int(self.mesh.first_element[k + 1] - self.mesh.first_element[k]) + 1
        p = np.broadcast_to(np.asarray(pressure, dtype=float), (n_vertices,))
        if not np.all(np.isfinite(p)):
            raise ParameterError("pressure", pressure, f"{n_vertices} finite pressures [Pa]")
        self.sections.vertex_pressure_force[first:first + n_vertices] = p * self.cables[k].section.displaced_area
        self.sections.properties[k]["pressure_bending"] = 1 if bending else 0

    def set_end_tangent(self, cable: int, end: int, tangent) -> None:
        """Prescribe the unit tangent (from A to B) of end ``end`` (0: A, 1: B) of cable ``cable``, which makes
        that end cantilevered (None: pinned). Read by the next assembly (the kernels point into the records)."""
        record = self.sections.properties[int(cable)]
        name = "ab"[int(end)]
        record[f"clamped_{name}"] = 0 if tangent is None else 1
        if tangent is not None:
            _set_tangent(record, name, tangent)

    def assemble(self, x, v, a, cK=1.0, cC=0.0, cM=0.0, R=None, ab=None, want_matrix=True):
        """As :meth:`Cable.assemble` for the stacked nodal arrays (n_nodes, 3)."""
        if R is None:
            R = np.empty(self.n_dof)
        coefficients = (cK, cC, cM) if want_matrix else (0.0, 0.0, 0.0)
        if ab is None and want_matrix:
            ab = self.new_matrix()
        self.kernel.assemble(x, v, a, coefficients, R, ab)
        return R, (ab if want_matrix else None)

    def end_residual(self, x, v, a, R=None):
        """The residual at every cable's end nodes [N] (entries of other nodes are partial sums): the
        kernel over the end elements only, for the end reactions without a full assembly."""
        if R is None:
            R = np.empty(self.n_dof)
        self.kernel.end_residual(x, v, a, R)
        return R
