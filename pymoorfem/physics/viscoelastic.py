"""MoorDyn's viscoelastic synthetic rope (MoorDyn 2.7 ``ElasticMod`` 2 and 3), a material law with a state.

A spring EA_1 with a dashpot BA (the slow, static branch) in series with a spring EA_D with a dashpot BA_D
(the fast, dynamic branch), per unit reference length and in strains (Hall et al., IOWTC2023-V001T01A029;
MoorDyn's ``Line::getStateDeriv``):

    EA_1 = EA_D EA_s / (EA_D − EA_s)                                 the series stiffness at rest is EA_s
    (BA + BA_D) ε̇₁ = EA_D ε − (EA_D + EA_1) ε₁ + BA_D ε̇              (V1)  ε = Λ − 1, ε₁ = MoorDyn's dl_1/l
    N = EA_1 ε₁ H(ε) + BA ε̇₁                                         (V2)  H: the tension-only switch

``EA = EA_s|EA_D`` (constant dynamic stiffness) or ``EA = EA_s|α|β`` (EA_D = α + β T₁ with the static
branch's tension T₁ = EA_1 ε₁ as the mean load), ``BA = BA_s|BA_D``. The state ε₁ lives at every quadrature
point and is integrated implicitly with the step (backward Euler, V3 in ``kernels/viscoelastic.h``), so
that N and its derivatives dN/dε, dN/dε̇ are closed forms; the state at rest under ε is
ε₁ = EA_s ε / EA_1, where N = EA_s ε.

Closed forms of the law alone (a bar of constant EA_D, :func:`relaxation` and :func:`creep`) are here for
the tests: under a constant strain ε the tension relaxes from EA_D ε (ε₁ = 0) to EA_s ε with the time
constant τ_σ = (BA + BA_D)/(EA_D + EA_1); under a constant tension N₀ applied at t = 0 the strain creeps
from N₀/EA_D to N₀/EA_s with τ_ε = BA/EA_1 when BA_D = 0.
"""
from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..kernels import ffi, lib

__all__ = ["ViscoelasticMode", "ViscoelasticLaw", "VISCOELASTIC_LAW", "relaxation", "creep"]

_NUMPY_OF_C = {"int64_t": np.int64, "double": np.float64}
#: the per-cable record of the C struct ``ViscoelasticLaw`` (viscoelastic.h)
VISCOELASTIC_LAW = np.dtype({"names": [n for n, _ in ffi.typeof("ViscoelasticLaw").fields],
                             "formats": [_NUMPY_OF_C[f.type.cname] for _, f in ffi.typeof("ViscoelasticLaw").fields],
                             "offsets": [f.offset for _, f in ffi.typeof("ViscoelasticLaw").fields],
                             "itemsize": ffi.sizeof("ViscoelasticLaw")})


class ViscoelasticMode(enum.IntEnum):
    """MoorDyn's ElasticMod of a viscoelastic line type."""

    NONE = lib.VISCO_NONE
    CONSTANT = lib.VISCO_CONSTANT
    LOAD_DEPENDENT = lib.VISCO_LOAD_DEPENDENT


@dataclass(frozen=True)
class ViscoelasticLaw:
    """The dynamic branch of a viscoelastic rope (the static EA_s and BA are the material's ea and ba).

    Attributes
    ----------
    mode : ViscoelasticMode
    ea_dynamic : float
        EA_D [N] (CONSTANT, > EA_s), or α = EA_Dc [N] (LOAD_DEPENDENT, > EA_s).
    load_slope : float
        β = EA_D_Lm [-], the growth of EA_D with the mean load (LOAD_DEPENDENT), ≥ 0.
    ba_dynamic : float
        BA_D [N·s], ≥ 0.
    """

    mode: ViscoelasticMode
    ea_dynamic: float
    load_slope: float = 0.0
    ba_dynamic: float = 0.0

    def check(self, ea_static: float, ba_static: float) -> None:
        """Raise ParameterError unless the law is well posed with the static EA_s [N] and BA [N·s]."""
        if not (np.isfinite(self.ea_dynamic) and self.ea_dynamic > ea_static):
            raise ParameterError("EA (dynamic)", self.ea_dynamic,
                                 f"a dynamic stiffness greater than the static EA = {ea_static:g} N")
        if not (np.isfinite(self.load_slope) and self.load_slope >= 0):
            raise ParameterError("EA (load slope)", self.load_slope, "a non-negative slope of EA_D on the mean load")
        if not (np.isfinite(self.ba_dynamic) and self.ba_dynamic >= 0):
            raise ParameterError("BA (dynamic)", self.ba_dynamic, "a non-negative damping coefficient [N·s]")
        if not ba_static + self.ba_dynamic > 0:
            raise ParameterError("BA", (ba_static, self.ba_dynamic),
                                 "BA + BA_D > 0 (without a dashpot the static branch has no rate)")

    def record(self) -> np.ndarray:
        """This law as a record of :data:`VISCOELASTIC_LAW`."""
        r = np.zeros(1, dtype=VISCOELASTIC_LAW)[0]
        r["mode"], r["ea_dynamic"] = int(self.mode), self.ea_dynamic
        r["load_slope"], r["ba_dynamic"] = self.load_slope, self.ba_dynamic
        return r

    def response(self, ea_static, ba_static, strain, strain_rate, slow_strain, h):
        """(N [N], dN/dε [N], dN/dε̇ [N·s], the new ε₁ [-]) of (V1–V3) over a step h [s] from the committed
        ε₁ⁿ = ``slow_strain``, for arrays of ε [-] and ε̇ [1/s] (the C law of the kernels)."""
        e, ed, s1 = (np.ascontiguousarray(np.broadcast_to(np.asarray(x, dtype=float), np.broadcast(
            strain, strain_rate, slow_strain).shape)).ravel() for x in (strain, strain_rate, slow_strain))
        out = np.empty((e.size, 4))
        rec = np.array([self.record()], dtype=VISCOELASTIC_LAW)
        lib.viscoelastic_response_at(ffi.from_buffer("ViscoelasticLaw[]", rec), float(ea_static), float(ba_static),
                                     ffi.from_buffer("double[]", e), ffi.from_buffer("double[]", ed),
                                     ffi.from_buffer("double[]", s1), e.size, float(h),
                                     ffi.from_buffer("double[]", out))
        return out[:, 0], out[:, 1], out[:, 2], out[:, 3]


def _series(ea_static, ea_dynamic):
    return ea_dynamic * ea_static / (ea_dynamic - ea_static)


def relaxation(t, strain, ea_static, ea_dynamic, ba_static, ba_dynamic):
    """The tension N(t) [N] of a bar held at the strain ``strain`` from t = 0 with ε₁(0) = 0 (constant EA_D):
    ε₁ = ε₁∞ (1 − e^(−t/τ)), ε₁∞ = EA_D ε/(EA_D + EA_1), τ = (BA + BA_D)/(EA_D + EA_1), N from (V2)."""
    t = np.asarray(t, dtype=float)
    ea1 = _series(ea_static, ea_dynamic)
    b = ba_static + ba_dynamic
    tau = b / (ea_dynamic + ea1)
    slow_inf = ea_dynamic * strain / (ea_dynamic + ea1)
    slow = slow_inf * (1.0 - np.exp(-t / tau))
    slow_rate = slow_inf / tau * np.exp(-t / tau)
    return ea1 * slow + ba_static * slow_rate


def creep(t, tension, ea_static, ea_dynamic, ba_static):
    """The strain ε(t) [-] of a bar under the tension ``tension`` [N] applied at t = 0 (BA_D = 0, constant
    EA_D): the fast spring takes N₀/EA_D at once and the static branch creeps as a Kelvin–Voigt unit,
    ε₁ = (N₀/EA_1)(1 − e^(−t EA_1/BA)), so ε = N₀/EA_D + ε₁ → N₀/EA_s."""
    t = np.asarray(t, dtype=float)
    ea1 = _series(ea_static, ea_dynamic)
    return tension / ea_dynamic + tension / ea1 * (1.0 - np.exp(-t * ea1 / ba_static))
