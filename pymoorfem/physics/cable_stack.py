"""Several cables stacked into one problem: the nodal unknowns of a mooring system's lines one after the
other, assembled by one call of the compiled kernel (``pymoorfem/kernels/cable.c``) into one residual and one
block-banded matrix (the weak form of :mod:`pymoorfem.physics.cable`); their internal state (viscoelastic and
Syrope ropes, VIV) and the changes MoorDyn's API makes during a run (unstretched length, EA, internal pressure,
end tangents).
"""
from __future__ import annotations

import dataclasses

import numpy as np

from ..errors import ParameterError
from ..fem.banded import band_zeros
from .cable_kernel import (SECTION, Bathymetry, CableKernel, DampingCurves, LineMesh, LineSections, ViscoelasticState,
                           VivArrays, Water, WaterSamples)
from .environment import Environment
from .materials import SaintVenantKirchhoff
from .syrope import SYROPE_LAW
from .viscoelastic import VISCOELASTIC_LAW
from .viv import RMS_MEMORY, VIV_LAW, active_points, start_phases

__all__ = ["CableStack", "write_end_tangent"]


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


def write_end_tangent(record, end: str, tangent) -> None:
    """The unit tangent ``tangent`` (normalised here) of end ``end`` ("a" or "b") into a section record."""
    t = np.asarray(tangent, dtype=float).reshape(3)
    norm = float(np.linalg.norm(t))
    if not (np.isfinite(norm) and norm > 0):
        raise ParameterError(f"end_tangents[{'ab'.index(end)}]", tangent, "a non-zero direction")
    t = t / norm
    record[f"tangent_{end}_x"], record[f"tangent_{end}_y"], record[f"tangent_{end}_z"] = t



#: the VIV state of a quadrature point, in the order of the internal variables
_VIV_STATE = ("phase", "velocity_square", "acceleration_square")


def _viv_arrays(cables, elements, shape) -> VivArrays | None:
    """The VIV laws of stacked cables and their state at the start of a run; None when none has VIV."""
    if all(c.viv is None for c in cables):
        return None
    laws = np.zeros(len(cables), dtype=VIV_LAW)
    start, active = np.zeros(shape), np.zeros(shape)
    for k, c in enumerate(cables):
        if c.viv is not None:
            laws[k] = c.viv.record(c.section.diameter, c.environment.water_density)
            start[elements[k]:elements[k + 1]] = start_phases(c.basis)
            active[elements[k]:elements[k + 1]] = active_points(c.basis, c.viv.end_length)
    return VivArrays(laws, start.copy(), np.zeros(shape), np.zeros(shape), start, active, RMS_MEMORY)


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
        self.viv = _viv_arrays(cables, elements, wr.shape)
        #: whether a cable has VIV, whose phases are a state too
        self.has_viv = self.viv is not None
        self.has_state = bool(np.any(laws["mode"] != 0)) or self.has_syrope or self.has_viv
        self.damping = DampingCurves(
            np.ascontiguousarray(np.concatenate([m.damping_rate for m in curves]), dtype=float),
            np.ascontiguousarray(np.concatenate([m.damping_force for m in curves]), dtype=float),
            np.cumsum([0] + [m.damping_rate.size for m in curves]).astype(np.int64))
        self.kernel = CableKernel(self.mesh, self.sections, self.water, self.bandwidth, self.n_nodes,
                                  self.viscoelastic, self.damping, self.viv)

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
        self.viscoelastic = self.viv = None
        self.has_state = self.has_syrope = self.has_viv = False
        self.kernel = CableKernel(self.mesh, self.sections, self.water, self.bandwidth, 0)

    @property
    def internal_size(self) -> int:
        """The number of internal variables of the stacked cables' state: ε₁ or s at every quadrature point,
        then T_max at every one when a cable is a Syrope rope, then φ, σ_ẏ², σ_ÿ² at every one when a cable
        has VIV (0 without a state)."""
        if not self.has_state:
            return 0
        n = self.viscoelastic.slow_strain.size
        return n * ((2 if self.has_syrope else 1) + (3 if self.has_viv else 0))

    def internal_vector(self, slow, peak, viv=()) -> np.ndarray:
        """The internal variables of the arrays ``slow`` (ε₁ or s), ``peak`` (T_max) and ``viv`` (φ, σ_ẏ²,
        σ_ÿ²), as one vector."""
        parts = [slow] + ([peak] if self.has_syrope else []) + (list(viv) if self.has_viv else [])
        return np.concatenate([np.ravel(p) for p in parts])

    def set_internal(self, internal) -> None:
        """Give the cables with a state the internal variables ``internal`` (:attr:`internal_size` values:
        ε₁ or s [-], then T_max [N] with Syrope ropes, then φ [rad], σ_ẏ², σ_ÿ² with VIV), here and in each
        cable's own stack (which :meth:`Cable.fields` and the segment forces read). The array given last is
        held, not copied again when it comes back (a step's state, given again at the next step): give a
        new array, never one edited in place."""
        if not self.has_state or internal is getattr(self, "_given", None):
            return
        own = self.viscoelastic
        n = own.slow_strain.size
        given, internal = internal, np.ravel(internal)
        np.copyto(own.slow_strain, np.reshape(internal[:n], own.slow_strain.shape))
        if self.has_syrope:
            np.copyto(own.peak_tension, np.reshape(internal[n:2 * n], own.peak_tension.shape))
        if self.has_viv:
            start = n * (2 if self.has_syrope else 1)
            for k, name in enumerate(_VIV_STATE):
                np.copyto(getattr(self.viv, name), np.reshape(internal[start + k * n:start + (k + 1) * n],
                                                              own.slow_strain.shape))
        first = self.mesh.first_element
        for k, c in enumerate(self.cables):
            alone = c.stack
            if alone is not self and alone.has_state:
                part = slice(first[k], first[k + 1])
                np.copyto(alone.viscoelastic.slow_strain, own.slow_strain[part])
                np.copyto(alone.viscoelastic.peak_tension, own.peak_tension[part])
                if alone.has_viv:
                    for name in _VIV_STATE:
                        np.copyto(getattr(alone.viv, name), getattr(self.viv, name)[part])
        self._given = given

    def commit_internal(self, x, v, a, h: float, extrapolation: float) -> np.ndarray:
        """The internal variables after a step from the committed ones over h at the nodal state (x, v, a)
        (the step's α-level), moved on by ``extrapolation``; at the start of a run under x when h = ∞. Given
        to the kernels and returned."""
        shape = self.viscoelastic.slow_strain.shape
        internal = np.empty(self.internal_size)
        parts = internal.reshape(-1, *shape)   # slow, [peak], [φ, σ_ẏ², σ_ÿ²]: views the kernels write into
        peak = parts[1] if self.has_syrope else np.empty(shape)
        self.kernel.commit_rate_laws(x, v, h, extrapolation, parts[0], peak)
        if self.has_viv:
            self.kernel.commit_viv(x, v, a, h, extrapolation, *parts[-3:])
        self.set_internal(internal)
        return internal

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
            write_end_tangent(record, name, tangent)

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
