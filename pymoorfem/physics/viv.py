"""MoorDyn 2.7's cross-flow VIV lift on lines (line type ``Cl`` > 0, with ``dF`` and ``cF``), a load with a
state: the phase of the lift at every quadrature point (kernels/viv.h has the equations L1–L4).

    f_L = ½ ρ_w d Cl |v_n| cos φ (t × v_n)                 per unit length, across the flow and the line  (L1)
    φ̇ = 2π (|v_n|/d) (cF + dF sin(φ_ẏ − φ))                the synchronisation model                      (L3)

with v_n the water's velocity relative to the line normal to it, and φ_ẏ the phase of the line's cross-flow
velocity ẏ (L2: from ẏ and ÿ, each over its running RMS). A line locks in when the lift's frequency
f = φ̇/2π, which the model keeps within f̂ U/d for f̂ in [cF − dF, cF + dF] (Strouhal numbers 0.10 … 0.26
with MoorDyn's defaults), meets a natural frequency of the line.

What MoorDyn 2.7.2 does, measured from its ``V`` output on its own VIV deck (r-test-cases/mdc_viv, every
step of 1e-4 s written): the lift is (L1) at every node but the two end nodes, with MoorDyn's node tangent
and its segment length (to 1e-4); the phase of node i starts at 2π i/N; the phase rate fitted by (L3) with
φ_ẏ from RMS-normalised ẏ and ÿ gives cF = 0.180, dF = 0.079–0.082 (the file's 0.18, 0.08) with a residual of
3–4 % of dF when the RMS are running means with a memory of 0.05–0.07 s (15–17 % with 0.01 or 0.2 s,
33 % with no normalisation). MoorDyn's window ``n_m`` cannot be read from its output; here the mean squares relax
with the memory :data:`RMS_MEMORY`. Where this differs from MoorDyn: the lift is a distributed load of the
weak form (at the quadrature points, not lumped at nodes) and acts where MoorDyn's does, not on the half
segments at the two ends; ÿ is the step's own acceleration (MoorDyn takes the previous step's); the phase
is integrated implicitly with the step (backward Euler at the α-level), MoorDyn's explicitly.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..fem.quadrature import gauss_legendre
from ..kernels import ffi, lib

__all__ = ["VivLaw", "VIV_LAW", "viv_law", "RMS_MEMORY", "start_phases", "active_points", "vertex_phases", "node_lift",
           "phase_after"]

#: the memory τ [s] of the running mean squares σ_ẏ², σ_ÿ² of (L2) (fitted to MoorDyn 2.7.2, see above)
RMS_MEMORY = 0.06

_NUMPY_OF_C = {"double": np.float64}
#: the per-cable record of the C struct ``VivLaw`` (viv.h)
VIV_LAW = np.dtype({"names": [n for n, _ in ffi.typeof("VivLaw").fields],
                    "formats": [_NUMPY_OF_C[f.type.cname] for _, f in ffi.typeof("VivLaw").fields],
                    "offsets": [f.offset for _, f in ffi.typeof("VivLaw").fields],
                    "itemsize": ffi.sizeof("VivLaw")})


@dataclass(frozen=True)
class VivLaw:
    """The VIV lift of one line type.

    Attributes
    ----------
    lift_coefficient : float   Cl [-], > 0
    spread : float             dF [-]: the half-width of the synchronisation range, 0 ≤ dF < cF
    centre : float             cF [-]: its centre, > 0
    end_length : float         the length at each end where the lift does not act [m] (MoorDyn: half a segment)
    """

    lift_coefficient: float
    spread: float = 0.08
    centre: float = 0.18
    end_length: float = 0.0

    def __post_init__(self):
        if not (np.isfinite(self.lift_coefficient) and self.lift_coefficient > 0):
            raise ParameterError("Cl", self.lift_coefficient, "a positive lift coefficient")
        if not (np.isfinite(self.centre) and self.centre > 0):
            raise ParameterError("cF", self.centre, "a positive centre of the synchronisation range")
        if not (np.isfinite(self.spread) and 0 <= self.spread < self.centre):
            raise ParameterError("dF", self.spread, f"0 <= dF < cF = {self.centre:g} (the lift's frequency stays "
                                 "positive)")
        if not (np.isfinite(self.end_length) and self.end_length >= 0):
            raise ParameterError("end_length", self.end_length, "a non-negative length [m]")

    def record(self, diameter: float, water_density: float) -> np.ndarray:
        """This law as a record of :data:`VIV_LAW` for a line of diameter d [m] in water of density ρ_w [kg/m³]."""
        r = np.zeros(1, dtype=VIV_LAW)[0]
        r["lift"] = 0.5 * water_density * diameter * self.lift_coefficient
        r["diameter"], r["centre"], r["spread"] = diameter, self.centre, self.spread
        return r


def viv_law(cl: float, df: float, cf: float, segment_length: float) -> VivLaw | None:
    """The lift of a MoorDyn line type (``Cl``, ``dF``, ``cF``) on a line of segments ``segment_length`` [m]
    long, whose end half segments it leaves out as MoorDyn does; None when Cl = 0."""
    if cl == 0.0:
        return None
    return VivLaw(cl, df, cf, 0.5 * segment_length)


def _quadrature_coordinates(basis) -> np.ndarray:
    """The reference coordinate r of every quadrature point of ``basis`` [m], (n_elements, n_quad)."""
    xi, _ = gauss_legendre(basis.n_quad)
    v = basis.mesh.vertices
    return v[:-1, None] + 0.5 * (1.0 + xi[None, :]) * np.diff(v)[:, None]


def start_phases(basis) -> np.ndarray:
    """φ at the start of a run [rad], (n_elements, n_quad): MoorDyn's 2π i/N of node i, i.e. 2π s/L."""
    r = _quadrature_coordinates(basis)
    return 2.0 * np.pi * (r - basis.mesh.vertices[0]) / (basis.mesh.vertices[-1] - basis.mesh.vertices[0])


def active_points(basis, end_length: float) -> np.ndarray:
    """1.0 at the quadrature points where the lift acts, 0.0 within ``end_length`` [m] of either end."""
    r = _quadrature_coordinates(basis)
    v = basis.mesh.vertices
    return ((r - v[0] > end_length) & (v[-1] - r > end_length)).astype(float)


def vertex_phases(phase, elements_per_vertex: int) -> np.ndarray:
    """The phase at MoorDyn's nodes [rad], (N+1,), from the phases at a line's quadrature points (n_elements,
    n_quad): at node i, between elements i k − 1 and i k (k = ``elements_per_vertex``), the mean of the two
    quadrature points next to it (linear interpolation on a uniform mesh); the ends take their nearest."""
    phase = np.asarray(phase, dtype=float)
    k = int(elements_per_vertex)
    before, after = phase[k - 1::k, -1], phase[::k, 0]
    return np.concatenate([[after[0]], 0.5 * (before[:-1] + after[1:]), [before[-1]]])


def node_lift(record, positions, velocities, water_velocities, phases, segment_length: float) -> np.ndarray:
    """MoorDyn's ``V`` output: the lift on its nodes [N], (N+1, 3), (L1) with the node tangent
    (r_{i+1} − r_{i−1})/|…| and the segment length l [m]; 0 at the two end nodes.

    Parameters
    ----------
    record : a record of :data:`VIV_LAW`
    positions, velocities, water_velocities : (N+1, 3) [m], [m/s], [m/s]
    phases : (N+1,) the phase φ at the nodes [rad]
    """
    x = np.asarray(positions, dtype=float)
    out = np.zeros_like(x)
    if x.shape[0] < 3:
        return out
    t = x[2:] - x[:-2]
    t = np.ascontiguousarray(t / np.linalg.norm(t, axis=1)[:, None])
    vr = np.ascontiguousarray(np.asarray(water_velocities, float)[1:-1] - np.asarray(velocities, float)[1:-1])
    ph = np.ascontiguousarray(np.asarray(phases, dtype=float)[1:-1])
    inner = np.empty_like(t)
    law = np.array([record], dtype=VIV_LAW)
    lib.viv_lift_at(ffi.from_buffer("VivLaw[]", law), ffi.from_buffer("double[]", t), ffi.from_buffer("double[]", vr),
                    ffi.from_buffer("double[]", ph), t.shape[0], ffi.from_buffer("double[]", inner))
    out[1:-1] = inner * segment_length
    return out


def phase_after(record, tangents, water, velocities, accelerations, phases, velocity_squares, acceleration_squares,
                h: float) -> np.ndarray:
    """φ of (L4) over a step h [s] from ``phases`` [rad] at n points (the C law of the kernels): unit
    tangents, water velocities [m/s], line velocities [m/s] and accelerations [m/s²] (n, 3), the running mean
    squares σ_ẏ² [m²/s²], σ_ÿ² [m²/s⁴] (n,)."""
    arrays = [np.ascontiguousarray(np.asarray(a, dtype=float)) for a in
              (tangents, water, velocities, accelerations, phases, velocity_squares, acceleration_squares)]
    out = np.empty(arrays[4].size)
    law = np.array([record], dtype=VIV_LAW)
    lib.viv_phase_at(ffi.from_buffer("VivLaw[]", law), *(ffi.from_buffer("double[]", a) for a in arrays),
                     out.size, float(h), ffi.from_buffer("double[]", out))
    return out
