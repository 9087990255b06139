"""The data of the compiled weak form of cables (paper Eqs. 45 and 48) and its Python face.

The kernels are C (``pymoorfem/kernels/cable.c``, with ``loads.c`` for the external and inertial loads of
Eqs. 19–26 and ``materials.c`` for the axial force N(Λ)); they read the numpy arrays grouped here:

``LineMesh``      the stacked discretisation: elements of each line, connectivity, shape values and
                  derivatives, quadrature weights, |J| (:class:`pymoorfem.fem.basis.LineBasis`);
``LineSections``  one record of :data:`SECTION` per line (material, mass, hydrodynamic and seabed
                  coefficients) and the tabulated-EA curves;
``Water``         what the water does: a steady current profile U(z), the water's motion sampled at the
                  nodes (waves, currents, the host's kinematics), the free surface and the seabed;
``WetRule``       the reference element and its quadrature, for the wetted part of elements cut by the
                  free surface (``surface.h``);
``ViscoelasticState``  the viscoelastic cables' laws (one :data:`~pymoorfem.physics.viscoelastic.VISCOELASTIC_LAW`
                  record per cable) and the static-branch strain ε₁ of every quadrature point.

:class:`CableKernel` builds the C struct ``Lines`` that points into those arrays ONCE: code that edits
them in place (a line's unstretched length changed at run time) is seen by the next call, while
replacing an array by another one is not.

Symbols: φ_a, ψ_a = dφ_a/dr shape functions; j = x' deformed tangent; Λ = |j|/|J| stretch; t = j/|j|.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..kernels import ffi, fill, lib
from .syrope import SYROPE_LAW
from .viscoelastic import VISCOELASTIC_LAW
from .viv import VIV_LAW

__all__ = ["SECTION", "LineMesh", "LineSections", "Water", "WaterSamples", "Bathymetry", "WetRule",
           "ViscoelasticState", "DampingCurves", "CableKernel", "MAX_NODES_PER_ELEMENT", "bandwidth_of"]

#: the element buffers of cable.c hold elements of up to this many nodes (order 15)
MAX_NODES_PER_ELEMENT = 16
#: the Gauss points of each sub-interval of an element near the free surface (surface.h): the sine-mapped
#: rule integrates the band's disc fraction to round-off
BAND_POINTS = 24



def bandwidth_of(order: int, bending: bool) -> int:
    """kl = ku of the band matrix of lines of element order p: 3 (p + 1) − 1, the unknowns an element couples;
    3 (2p + 1) − 1 with bending stiffness, whose vertex terms couple the 2p + 1 nodes of two elements."""
    return 3 * (2 * order + 1) - 1 if bending else 3 * (order + 1) - 1


_NUMPY_OF_C = {"int64_t": np.int64, "double": np.float64}
#: the per-cable record of the C struct ``Section`` (cable.h), field for field
SECTION = np.dtype({"names": [name for name, _ in ffi.typeof("Section").fields],
                    "formats": [_NUMPY_OF_C[f.type.cname] for _, f in ffi.typeof("Section").fields],
                    "offsets": [f.offset for _, f in ffi.typeof("Section").fields],
                    "itemsize": ffi.sizeof("Section")})


class LineMesh(NamedTuple):
    """The discretisation of stacked cables: cable k owns elements ``first_element[k]:first_element[k+1]``."""

    first_element: np.ndarray   # (n_cables + 1,) int64
    connectivity: np.ndarray    # (n_elements, p + 1) global node numbers
    phi: np.ndarray             # (n_quad, p + 1) φ_a at the quadrature points
    dphi_dr: np.ndarray         # (n_elements, n_quad, p + 1) ψ_a [1/m]
    weight_r: np.ndarray        # (n_elements, n_quad) quadrature weight × dr/dξ [m]
    J_norm: np.ndarray          # (n_elements, n_quad) |J| [-]
    d2phi_dr2: np.ndarray       # (n_elements, n_quad, p + 1) χ_a [1/m²]  (the bending terms)
    dphi_dr_ends: np.ndarray    # (n_elements, 2, p + 1) ψ_a at ξ = −1, +1 [1/m]
    d2phi_dr2_ends: np.ndarray  # (n_elements, 2, p + 1) χ_a at ξ = −1, +1 [1/m²]
    J_ends: np.ndarray          # (n_elements, 2) |J| at ξ = −1, +1 [-]
    element_length: np.ndarray  # (n_elements,) reference length [m]
    dphi_dr_reduced: np.ndarray   # (n_elements, p, p + 1) ψ_a at the reduced rule [1/m]  (axial term with bending)
    weight_r_reduced: np.ndarray  # (n_elements, p) [m]
    J_norm_reduced: np.ndarray    # (n_elements, p) |J| [-]


class LineSections(NamedTuple):
    """Per-cable section records and the tabulated-EA and EI curves of all cables, concatenated (an empty EI
    table: a constant EI)."""

    properties: np.ndarray      # (n_cables,) records of SECTION
    curve_strain: np.ndarray    # engineering strain [-]
    curve_tension: np.ndarray   # tension [N]
    curve_start: np.ndarray     # (n_cables + 1,) int64: cable k's curve is [curve_start[k]:curve_start[k+1]]
    vertex_pressure_force: np.ndarray  # (n_elements + n_cables,) P A of the conveyed fluid at each vertex [N]
    bending_curvature: np.ndarray  # the EI tables, concatenated: curvature [1/m]
    bending_moment: np.ndarray     # bending moment [N·m]
    bending_start: np.ndarray      # (n_cables + 1,) int64: cable k's table is [bending_start[k]:bending_start[k+1]]


class WaterSamples(NamedTuple):
    """The water's motion sampled at n points (the lines' nodes, or the rigid objects' sample points), written
    in place at each step by :class:`pymoorfem.system.water_sampling.WaterSampler`."""

    velocity: np.ndarray       # (n, 3) U [m/s]
    acceleration: np.ndarray   # (n, 3) dU/dt [m/s²]
    elevation: np.ndarray      # (n,) ζ of the free surface above each point [m]

    @classmethod
    def zeros(cls, n: int) -> "WaterSamples":
        return cls(np.zeros((n, 3)), np.zeros((n, 3)), np.zeros(n))


class Bathymetry(NamedTuple):
    """A seabed elevation b(x, y) [m] on a rectilinear grid (``Bathymetry`` of loads.h)."""

    x: np.ndarray   # (nx,) [m]
    y: np.ndarray   # (ny,) [m]
    z: np.ndarray   # (nx, ny) [m]


class Water(NamedTuple):
    """What the water does around the lines: a steady current profile U(z), linear between rows,
    evaluated at each quadrature point; the water's motion sampled at the lines' nodes (None: still, or
    the profile only); whether it ends at a free surface; the seabed grid (None: each cable's plane)."""

    current_z: np.ndarray         # (n,) strictly increasing z [m]
    current_velocity: np.ndarray  # (n, 3) [m/s]
    nodes: WaterSamples | None = None
    surface: bool = False
    seabed: Bathymetry | None = None


class WetRule(NamedTuple):
    """The reference Lagrange element (equispaced nodes) and its Gauss rule as ``surface.h`` reads them:
    the moment-fitting matrix M = V⁻¹ of the Legendre Vandermonde V_mq = P_m(ξ_q), and the Lebesgue
    constant Λ of the element's interpolation (with a 1 % margin: it bounds g between the nodes)."""

    xi_nodes: np.ndarray   # (p + 1,)
    xi_quad: np.ndarray    # (n_quad,)
    w_quad: np.ndarray     # (n_quad,)
    moments: np.ndarray    # (n_quad, n_quad)
    lebesgue: float
    xi_band: np.ndarray    # (n_band,) the Gauss rule of the element's sub-intervals (surface.h)
    w_band: np.ndarray     # (n_band,)

    @classmethod
    def of(cls, order: int, n_quad: int) -> "WetRule":
        from ..fem.lagrange import LagrangeElement
        from ..fem.quadrature import gauss_legendre
        if order + 1 > lib.WET_MAX or n_quad > lib.WET_MAX:
            raise ValueError(f"the wetted part handles elements of at most {lib.WET_MAX} nodes and rules of at "
                             f"most {lib.WET_MAX} points, got {order + 1} and {n_quad}")
        element = LagrangeElement(order)
        xi, w = gauss_legendre(n_quad)
        V = np.polynomial.legendre.legvander(xi, n_quad - 1).T       # V[m, q] = P_m(ξ_q)
        phi, _ = element.values(np.linspace(-1.0, 1.0, 4001))
        lebesgue = 1.01 * float(np.max(np.sum(np.abs(phi), axis=1)))
        xi_band, w_band = gauss_legendre(BAND_POINTS)
        return cls(np.ascontiguousarray(element.nodes), xi, w, np.ascontiguousarray(np.linalg.inv(V)), lebesgue,
                   np.ascontiguousarray(xi_band), np.ascontiguousarray(w_band))


class DampingCurves(NamedTuple):
    """MoorDyn's BA curves of stacked cables, concatenated (kernels/viscoelastic.h)."""

    rate: np.ndarray    # strain rate ε̇ [1/s]
    force: np.ndarray   # damping force N_d [N]
    start: np.ndarray   # (n_cables + 1,) int64: cable k's curve is [start[k]:start[k+1]] (empty: BA ε̇)


class VivArrays(NamedTuple):
    """The VIV lift of stacked cables and its state (kernels/viv.h)."""

    laws: np.ndarray                 # (n_cables,) records of VIV_LAW (lift 0: no VIV)
    phase: np.ndarray                # (n_elements, n_quad) the committed φ [rad]
    velocity_square: np.ndarray      # (n_elements, n_quad) σ_ẏ² [m²/s²]
    acceleration_square: np.ndarray  # (n_elements, n_quad) σ_ÿ² [m²/s⁴]
    start_phase: np.ndarray          # (n_elements, n_quad) φ at the start of a run [rad]
    active: np.ndarray               # (n_elements, n_quad) 1.0 where the lift acts
    memory: float                    # τ of the mean squares [s]


class ViscoelasticState(NamedTuple):
    """The rate laws of stacked cables with a state, and their state (kernels/viscoelastic.h, syrope.h):
    viscoelastic and Syrope ropes."""

    laws: np.ndarray          # (n_cables,) records of VISCOELASTIC_LAW (mode 0: not viscoelastic)
    slow_strain: np.ndarray   # (n_elements, n_quad) the committed ε₁ (viscoelastic) or s (Syrope) [-]
    syrope: np.ndarray | None = None         # (n_cables,) records of SYROPE_LAW (shape 0: not Syrope)
    peak_tension: np.ndarray | None = None   # (n_elements, n_quad) the committed T_max of Syrope ropes [N]


def _check(name, array, dtype, shape):
    if not (isinstance(array, np.ndarray) and array.dtype == dtype and array.shape == shape
            and array.flags.c_contiguous):
        raise ValueError(f"{name}: expected a C-contiguous {np.dtype(dtype).name} array of shape {shape}, got "
                         f"{getattr(array, 'dtype', type(array).__name__)} {getattr(array, 'shape', '')}")


def _check_samples(name: str, samples: WaterSamples, n: int):
    for part, array, shape in (("velocity", samples.velocity, (n, 3)), ("acceleration", samples.acceleration, (n, 3)),
                               ("elevation", samples.elevation, (n,))):
        _check(f"{name} {part}", array, np.float64, shape)


def _check_layout(mesh: LineMesh, sections: LineSections, water: Water, bandwidth: int, n_nodes: int):
    """Raise ValueError unless the arrays have the dtypes, shapes and index ranges the C kernels read
    (they trust them: a wrong size would be read or written past its end)."""
    n_cables = mesh.first_element.size - 1
    n_el, npe = mesh.connectivity.shape
    n_quad = mesh.phi.shape[0]
    needed = bandwidth_of(npe - 1, bool(np.any(sections.properties["ei"] != 0.0)))
    if npe > MAX_NODES_PER_ELEMENT or bandwidth < needed:
        raise ValueError(f"elements of at most {MAX_NODES_PER_ELEMENT} nodes and a bandwidth of at least "
                         f"{needed} (3 (p + 1) - 1, or 3 (2p + 1) - 1 with bending), got {npe} nodes and {bandwidth}")
    for name, array, dtype, shape in (
            ("first_element", mesh.first_element, np.int64, (n_cables + 1,)),
            ("connectivity", mesh.connectivity, np.int64, (n_el, npe)),
            ("phi", mesh.phi, np.float64, (n_quad, npe)),
            ("dphi_dr", mesh.dphi_dr, np.float64, (n_el, n_quad, npe)),
            ("weight_r", mesh.weight_r, np.float64, (n_el, n_quad)),
            ("J_norm", mesh.J_norm, np.float64, (n_el, n_quad)),
            ("d2phi_dr2", mesh.d2phi_dr2, np.float64, (n_el, n_quad, npe)),
            ("dphi_dr_ends", mesh.dphi_dr_ends, np.float64, (n_el, 2, npe)),
            ("d2phi_dr2_ends", mesh.d2phi_dr2_ends, np.float64, (n_el, 2, npe)),
            ("J_ends", mesh.J_ends, np.float64, (n_el, 2)),
            ("element_length", mesh.element_length, np.float64, (n_el,)),
            ("dphi_dr_reduced", mesh.dphi_dr_reduced, np.float64, (n_el, npe - 1, npe)),
            ("weight_r_reduced", mesh.weight_r_reduced, np.float64, (n_el, npe - 1)),
            ("J_norm_reduced", mesh.J_norm_reduced, np.float64, (n_el, npe - 1)),
            ("properties", sections.properties, SECTION, (n_cables,)),
            ("curve_start", sections.curve_start, np.int64, (n_cables + 1,)),
            ("vertex_pressure_force", sections.vertex_pressure_force, np.float64, (n_el + n_cables,)),
            ("curve_strain", sections.curve_strain, np.float64, sections.curve_strain.shape[:1]),
            ("curve_tension", sections.curve_tension, np.float64, sections.curve_strain.shape[:1]),
            ("bending_start", sections.bending_start, np.int64, (n_cables + 1,)),
            ("bending_curvature", sections.bending_curvature, np.float64, sections.bending_curvature.shape[:1]),
            ("bending_moment", sections.bending_moment, np.float64, sections.bending_curvature.shape[:1]),
            ("current_z", water.current_z, np.float64, water.current_z.shape[:1]),
            ("current_velocity", water.current_velocity, np.float64, (water.current_z.size, 3))):
        _check(name, array, dtype, shape)
    if water.nodes is not None:
        _check_samples("nodes", water.nodes, n_nodes)
    if water.seabed is not None:
        bed = water.seabed
        for name, array, shape in (("seabed x", bed.x, bed.x.shape[:1]), ("seabed y", bed.y, bed.y.shape[:1]),
                                   ("seabed z", bed.z, (bed.x.size, bed.y.size))):
            _check(name, array, np.float64, shape)
        if bed.x.size < 1 or bed.y.size < 1 or np.any(np.diff(bed.x) <= 0) or np.any(np.diff(bed.y) <= 0):
            raise ValueError("the seabed grid needs strictly increasing axes")
    # an element's nodes are consecutive unknowns, and every cable has elements (a stack may have no cable)
    conn, first = mesh.connectivity, mesh.first_element
    if not (np.array_equal(conn, conn[:, :1] + np.arange(npe)) and (n_el > 0 or n_cables == 0)
            and (n_el == 0 or (conn.min() >= 0 and conn.max() < n_nodes))
            and first[0] == 0 and first[-1] == n_el and np.all(np.diff(first) >= 1)):
        raise ValueError("the mesh's connectivity and element ranges do not match its nodes")
    points = np.diff(sections.curve_start)
    tabulated = ~np.isin(sections.properties["law"], (lib.LAW_SVK, lib.LAW_MOORDYN_LINEAR, lib.LAW_VISCOELASTIC,
                                                      lib.LAW_SYROPE))  # as materials.c reads them
    if not (sections.curve_start[0] == 0 and np.all(points >= 0) and np.all(points[tabulated] >= 2)
            and sections.curve_start[-1] <= sections.curve_strain.size and water.current_z.size >= 1):
        raise ValueError("the sections' curves or the current profile do not match their ranges")
    table = np.diff(sections.bending_start)
    if not (sections.bending_start[0] == 0 and np.all((table == 0) | (table >= 2))
            and sections.bending_start[-1] <= sections.bending_curvature.size):
        raise ValueError("the EI tables do not match their ranges")


def _rate_law_state(mesh: LineMesh, viscoelastic: ViscoelasticState | None) -> ViscoelasticState:
    """The rate laws' state, with no viscoelastic or Syrope cable where none is given, checked."""
    n_cables = mesh.first_element.size - 1
    if viscoelastic is None:
        viscoelastic = ViscoelasticState(np.zeros(n_cables, dtype=VISCOELASTIC_LAW), np.zeros(mesh.weight_r.shape))
    if viscoelastic.syrope is None:
        viscoelastic = viscoelastic._replace(syrope=np.zeros(n_cables, dtype=SYROPE_LAW),
                                             peak_tension=np.zeros(mesh.weight_r.shape))
    _check("Syrope laws", viscoelastic.syrope, SYROPE_LAW, (n_cables,))
    _check("peak_tension", viscoelastic.peak_tension, np.float64, mesh.weight_r.shape)
    _check("viscoelastic laws", viscoelastic.laws, VISCOELASTIC_LAW, (n_cables,))
    _check("slow_strain", viscoelastic.slow_strain, np.float64, mesh.weight_r.shape)
    return viscoelastic


def _damping_curves(n_cables: int, damping: DampingCurves | None) -> DampingCurves:
    """The BA curves (none where none are given), checked against their ranges."""
    if damping is None:
        damping = DampingCurves(np.zeros(0), np.zeros(0), np.zeros(n_cables + 1, dtype=np.int64))
    _check("damping start", damping.start, np.int64, (n_cables + 1,))
    _check("damping rate", damping.rate, np.float64, damping.rate.shape[:1])
    _check("damping force", damping.force, np.float64, damping.rate.shape[:1])
    points = np.diff(damping.start)
    if not (damping.start[0] == 0 and np.all((points == 0) | (points >= 2))
            and damping.start[-1] <= damping.rate.size):
        raise ValueError("the BA curves do not match their ranges")
    return damping


class CableKernel:
    """The C struct ``Lines`` over the arrays of stacked cables, and the kernels that read it.

    Parameters
    ----------
    mesh : LineMesh
    sections : LineSections
    water : Water
    bandwidth : int
        kl = ku of the band matrix, 3 (p + 1) − 1.
    n_nodes : int
    """

    def __init__(self, mesh: LineMesh, sections: LineSections, water: Water, bandwidth: int, n_nodes: int,
                 viscoelastic: ViscoelasticState | None = None, damping: DampingCurves | None = None,
                 viv: VivArrays | None = None):
        _check_layout(mesh, sections, water, bandwidth, n_nodes)
        viscoelastic = _rate_law_state(mesh, viscoelastic)
        n_cables = mesh.first_element.size - 1
        damping = _damping_curves(n_cables, damping)
        npe, n_quad = mesh.connectivity.shape[1], mesh.phi.shape[0]
        self.n_nodes = int(n_nodes)
        self.n_dof = 3 * self.n_nodes
        self.n_cables = n_cables
        self.bandwidth = int(bandwidth)
        self.lines = ffi.new("Lines *")
        self._keep = [mesh, sections, water]
        self._fill_mesh(mesh)
        self._fill_sections(sections)
        self._fill_water(water)
        self.wet = WetRule.of(npe - 1, n_quad)
        fill(self.lines.wet, self._keep, n_nodes=npe, n_quad=n_quad, xi_nodes=self.wet.xi_nodes,
             xi_quad=self.wet.xi_quad, w_quad=self.wet.w_quad, moments=self.wet.moments,
             lebesgue=self.wet.lebesgue, n_band=self.wet.xi_band.size, xi_band=self.wet.xi_band,
             w_band=self.wet.w_band)
        self.lines.bandwidth = self.bandwidth
        self._fill_rate_laws(viscoelastic, damping)
        self.viscoelastic = viscoelastic
        self.viv = viv
        if viv is not None:
            self._fill_viv(viv, mesh)
        self._state = ffi.new("NodalState *")

    def _fill_mesh(self, mesh: LineMesh) -> None:
        """``Lines.mesh``: the stacked discretisation."""
        npe = mesh.connectivity.shape[1]
        fill(self.lines.mesh, self._keep, n_cables=self.n_cables, n_nodes=self.n_nodes, nodes_per_element=npe,
             n_quad=mesh.phi.shape[0], first_element=mesh.first_element, connectivity=mesh.connectivity,
             phi=mesh.phi, dphi_dr=mesh.dphi_dr, weight_r=mesh.weight_r, J_norm=mesh.J_norm,
             d2phi_dr2=mesh.d2phi_dr2, dphi_dr_ends=mesh.dphi_dr_ends, d2phi_dr2_ends=mesh.d2phi_dr2_ends,
             J_ends=mesh.J_ends, element_length=mesh.element_length, n_quad_reduced=npe - 1,
             dphi_dr_reduced=mesh.dphi_dr_reduced, weight_r_reduced=mesh.weight_r_reduced,
             J_norm_reduced=mesh.J_norm_reduced)

    def _fill_sections(self, sections: LineSections) -> None:
        """``Lines.sections``: the section records and the EA and EI tables."""
        properties = ffi.from_buffer("Section[]", sections.properties)
        self._keep.append(properties)
        fill(self.lines.sections, self._keep, curve_strain=sections.curve_strain,
             curve_tension=sections.curve_tension, curve_start=sections.curve_start,
             vertex_pressure_force=sections.vertex_pressure_force, bending_curvature=sections.bending_curvature,
             bending_moment=sections.bending_moment, bending_start=sections.bending_start)
        self.lines.sections.properties = properties

    def _fill_water(self, water: Water) -> None:
        """``Lines.water``: the current profile, the water sampled at the nodes, the seabed grid."""
        fill(self.lines.water, self._keep, n=water.current_z.size, z=water.current_z, velocity=water.current_velocity,
             surface=int(bool(water.surface)))
        if water.nodes is not None:
            fill(self.lines.water, self._keep, node_velocity=water.nodes.velocity,
                 node_acceleration=water.nodes.acceleration, node_elevation=water.nodes.elevation)
        if water.seabed is not None:
            fill(self.lines.water.seabed, self._keep, nx=water.seabed.x.size, ny=water.seabed.y.size,
                 x=water.seabed.x, y=water.seabed.y, z=water.seabed.z)

    def _fill_rate_laws(self, viscoelastic: ViscoelasticState, damping: DampingCurves) -> None:
        """``Lines.rate_laws``: the viscoelastic and Syrope laws and their state, the BA curves."""
        laws = ffi.from_buffer("ViscoelasticLaw[]", viscoelastic.laws)
        self._keep += [viscoelastic, laws]
        self.lines.rate_laws.laws = laws
        syrope = ffi.from_buffer("SyropeLaw[]", viscoelastic.syrope)
        self._keep.append(syrope)
        self.lines.rate_laws.syrope = syrope
        fill(self.lines.rate_laws, self._keep, slow_strain=viscoelastic.slow_strain,
             peak_tension=viscoelastic.peak_tension, damping_rate=damping.rate,
             damping_force=damping.force, damping_start=damping.start)
        self.lines.rate_laws.relaxation_step = float("inf")

    def _fill_viv(self, viv: VivArrays, mesh: LineMesh) -> None:
        """``Lines.viv``: the VIV laws and their state (checked first)."""
        _check("VIV laws", viv.laws, VIV_LAW, (self.n_cables,))
        for name in ("phase", "velocity_square", "acceleration_square", "start_phase", "active"):
            _check(f"VIV {name}", getattr(viv, name), np.float64, mesh.weight_r.shape)
        viv_laws = ffi.from_buffer("VivLaw[]", viv.laws)
        self._keep += [viv, viv_laws]
        self.lines.viv.laws = viv_laws
        fill(self.lines.viv, self._keep, phase=viv.phase, velocity_square=viv.velocity_square,
             acceleration_square=viv.acceleration_square, start_phase=viv.start_phase, active=viv.active)
        self.lines.viv.memory = float(viv.memory)

    def _nodal(self, x, v, a):
        """The NodalState struct over (n_nodes, 3) float64 arrays (kept alive until the next call)."""
        arrays = []
        for name, arr in (("x", x), ("v", v), ("a", a)):
            arr = np.ascontiguousarray(arr, dtype=np.float64)
            if arr.size != self.n_dof:
                raise ValueError(f"{name}: expected {self.n_nodes} nodes × 3, got shape {arr.shape}")
            arrays.append(ffi.from_buffer("double[]", arr))
        self._state.x, self._state.v, self._state.a = arrays
        self._nodal_buffers = arrays
        return self._state

    def _out(self, name, array, size):
        if not (isinstance(array, np.ndarray) and array.dtype == np.float64 and array.flags.c_contiguous
                and array.size >= size):
            raise ValueError(f"{name}: expected a C-contiguous float64 array of at least {size} values")
        return ffi.from_buffer("double[]", array)

    def assemble(self, x, v, a, coefficients, R, ab):
        """R (3 n_nodes,) [N] and, when ``coefficients`` = (c_K, c_C, c_M) are not all zero, the band ``ab``
        (3 kl + 1, 3 n_nodes) column-major of c_K ∂R/∂x + c_C ∂R/∂v + c_M ∂R/∂a."""
        cK, cC, cM = (float(c) for c in coefficients)
        want = cK != 0.0 or cC != 0.0 or cM != 0.0
        band = ffi.NULL
        if want:
            if not (isinstance(ab, np.ndarray) and ab.dtype == np.float64 and ab.flags.f_contiguous
                    and ab.shape == (3 * self.bandwidth + 1, self.n_dof)):
                raise ValueError(f"ab: expected column-major float64 band storage of shape "
                                 f"{(3 * self.bandwidth + 1, self.n_dof)}")
            band = ffi.from_buffer("double[]", ab.T)
        lib.assemble_cables(self.lines, self._nodal(x, v, a), cK, cC, cM, self._out("R", R, self.n_dof), band)

    def end_residual(self, x, v, a, R):
        """R at every cable's end nodes from its end elements only (other entries are partial sums) [N]."""
        lib.cable_end_residual(self.lines, self._nodal(x, v, a), self._out("R", R, self.n_dof))

    def fields(self, cable: int, x, v, out):
        """out[e, q] = (Λ, N, W, kinetic energy density, x, y, z) of cable ``cable``'s quadrature points."""
        n = int(np.diff(self._keep[0].first_element)[cable]) * self._keep[0].phi.shape[0] * 7
        lib.cable_fields(self.lines, int(cable), self._nodal(x, v, v), self._out("out", out, n))

    def segment_axial_forces(self, cable: int, x, v, elements_per_segment: int, out):
        """out[s] = the mean axial force vector N t over elements s·k … s·k + k − 1 of cable ``cable`` [N]."""
        k = int(elements_per_segment)
        n_el = int(np.diff(self._keep[0].first_element)[cable])
        if k < 1:
            raise ValueError(f"elements_per_segment: expected a positive integer, got {k}")
        lib.segment_axial_forces(self.lines, int(cable), self._nodal(x, v, v), k,
                                 self._out("out", out, 3 * (n_el // k)))

    def bending_vertex_fields(self, cable: int, x, out):
        """out[i] = (κ (3), Λ, t (3), M (3)) at vertex i of cable ``cable`` (bending.h) [1/m, -, -, N·m]."""
        n = (int(np.diff(self._keep[0].first_element)[cable]) + 1) * lib.BENDING_VERTEX_FIELDS
        lib.bending_vertex_fields(self.lines, int(cable), self._nodal(x, x, x), self._out("out", out, n))

    def strain_energy(self, cable: int, x) -> float:
        """∫ W(Λ) |J| dr of cable ``cable`` with the quadrature of its axial term [J] (cable.h)."""
        return float(lib.cable_strain_energy(self.lines, int(cable), self._nodal(x, x, x)))

    def dry_potential(self, cable: int, x) -> float:
        """The potential of the buoyancy the dry part of cable ``cable`` does not have [J] (cable.h)."""
        return float(lib.cable_dry_potential(self.lines, int(cable), self._nodal(x, x, x)))

    def bending_energy(self, cable: int, x) -> float:
        """The bending energy Π_b of cable ``cable`` [J] (bending.h)."""
        return float(lib.bending_energy(self.lines, int(cable), self._nodal(x, x, x)))

    def bending_clamp(self, cable: int, x, end: int, cK: float = 1.0):
        """The clamp of cantilevered end ``end`` (0: A, 1: B) of cable ``cable`` as a function of its tangent t₀
        (bending.h): g = ∂Π_b/∂t₀ [N·m] (3,), cK ∂g/∂t₀ (3, 3), cK ∂g/∂x over the end element's nodes
        (p + 1, 3, 3) [N] (row: component of g) and the stack number of its first node; None for a pinned end."""
        out = np.zeros(lib.BENDING_CLAMP_FIELDS)
        node = ffi.new("int64_t *")
        if lib.bending_clamp(self.lines, int(cable), self._nodal(x, x, x), int(end), float(cK),
                             ffi.from_buffer("double[]", out), node):
            return None
        npe = int(self.lines.mesh.nodes_per_element)
        cross = out[12:12 + 9 * npe].reshape(npe, 3, 3).copy()
        return out[:3].copy(), out[3:12].reshape(3, 3).copy(), cross, int(node[0])

    # ------------------------------------------------------------------ the viscoelastic state
    @property
    def relaxation_step(self) -> float:
        """h [s] over which the viscoelastic state relaxes in the residual: ∞ = statics, 0 = the committed
        state, (1 − αf)Δt within a generalised-α step."""
        return float(self.lines.rate_laws.relaxation_step)

    @relaxation_step.setter
    def relaxation_step(self, h: float) -> None:
        self.lines.rate_laws.relaxation_step = float(h)

    def commit_viv(self, x, v, a, h: float, extrapolation: float, phase_out, velocity_square_out,
                   acceleration_square_out):
        """The VIV state after a step (n_elements, n_quad) from the committed one over h at the nodal state
        (x, v, a), moved on by ``extrapolation``; the state at the start of a run when h = ∞ (cable.h:
        viv_commit)."""
        n = self.viv.phase.size
        lib.viv_commit(self.lines, self._nodal(x, v, a), float(h), float(extrapolation),
                       self._out("phase_out", phase_out, n), self._out("velocity_square_out", velocity_square_out, n),
                       self._out("acceleration_square_out", acceleration_square_out, n))

    def commit_rate_laws(self, x, v, h: float, extrapolation: float, slow_out, peak_out):
        """slow_out, peak_out (n_elements, n_quad) = the state of the rate laws after a step: ε₁ or s from
        the committed state over h at the nodal state (x, v), moved on by ``extrapolation``, and the Syrope
        ropes' T_max [N]; the state at the start under x when h = ∞ (cable.h: rate_laws_commit)."""
        n = self.viscoelastic.slow_strain.size
        lib.rate_laws_commit(self.lines, self._nodal(x, v, v), float(h), float(extrapolation),
                             self._out("slow_out", slow_out, n), self._out("peak_out", peak_out, n))
