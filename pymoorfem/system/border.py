"""The free objects of a system (today: free points) as the border of its Newton matrix.

The unknowns are the lines' nodal positions (one banded block per line, ends held) followed by 3 per
free point. The residual of a line end slaved to a point is moved onto the point's rows, where the point
adds its own inertia, constant load and drag. The Newton matrix is factorised once per refresh: the
banded LU of the lines with their ends held, then the border's Schur complement
A = blockdiag(object terms) + Σ K_bb' + K_bI Z over the slaved line-end unknowns b, with
Z = −W⁻¹ K_Ib; a solve substitutes through both. The algebra is C (``pymoorfem/kernels/border.c``);
this module holds its data and builds the C structs over it.

Symbols: W the lines' matrix with held ends; K_bI, K_Ib its rows and columns of the slaved end unknowns;
M = m + ρVCa a point's mass and added mass [kg]; f₀ its constant load [N]; ½ρCdA its drag factor [kg/m].
"""
from typing import NamedTuple

import numpy as np

from ..kernels import ffi, fill

__all__ = ["Border", "Workspace", "border_struct", "workspace_struct"]


class Border(NamedTuple):
    """The free objects (today: free points) whose unknowns follow the lines' in the state vector.

    ``slaved_dof[k]`` is the first line unknown of the k-th line end that moves with object
    ``slaved_object[k]``; object p owns the unknowns ``object_dof[p]…+3``. A point's own terms are its
    mass plus added mass M [kg], its constant load f₀ (weight, buoyancy, the file's force) [N] and its
    drag factor ½ρ CdA [kg/m].
    """

    slaved_dof: np.ndarray      # (k,) int64
    slaved_object: np.ndarray   # (k,) int64
    object_dof: np.ndarray      # (n_objects,) int64
    mass: np.ndarray            # (n_objects,) [kg]
    load: np.ndarray            # (n_objects, 3) [N]
    drag: np.ndarray            # (n_objects,) [kg/m]


class Workspace(NamedTuple):
    """Arrays a step writes into (allocated once per problem)."""

    matrix: np.ndarray      # band Jacobian of the lines
    factors: np.ndarray     # its LU factors, held rows and columns replaced by the identity
    ipiv: np.ndarray
    held: np.ndarray        # (n_line_dof,) bool: prescribed or slaved line unknowns
    qa: np.ndarray          # α-level state and work vectors (n,)
    va: np.ndarray
    aa: np.ndarray
    R: np.ndarray
    dq: np.ndarray
    history: np.ndarray     # residual norm per iteration
    counts: np.ndarray      # [factorisations, residual evaluations]
    object_jac: np.ndarray  # (n_objects, 3, 3) the objects' own Newton blocks
    Z: np.ndarray           # (3k, n_line_dof) −W⁻¹ K[:, b] per slaved line-end unknown b
    A: np.ndarray           # (3n_objects, 3n_objects) condensed border matrix (LU)
    A_piv: np.ndarray
    b: np.ndarray           # (3n_objects,) border right-hand side
    R_end: np.ndarray       # residual at the lines' end nodes of the last converged state


def _as(array, dtype, shape, name):
    """``array`` as a C-contiguous array of ``dtype`` and ``shape`` (the same array when it already is one)."""
    a = np.ascontiguousarray(array, dtype=dtype)
    if a.size == 0:
        a = a.reshape(shape)
    if a.shape != shape:
        raise ValueError(f"{name}: expected shape {shape}, got {a.shape}")
    return a


def border_struct(border: Border, n_line_dof: int, n: int, keep: list):
    """The C struct ``Border`` over ``border``'s arrays, checked against the problem's line unknowns and
    all its n unknowns; the arrays it points into are appended to ``keep``."""
    k = np.size(border.slaved_dof)
    m = np.size(border.object_dof)
    slaved = _as(border.slaved_dof, np.int64, (k,), "slaved_dof")
    objects = _as(border.object_dof, np.int64, (m,), "object_dof")
    owner = _as(border.slaved_object, np.int64, (k,), "slaved_object")
    if k and (slaved.min() < 0 or slaved.max() + 3 > n_line_dof or owner.min() < 0 or owner.max() >= m):
        raise ValueError("border: a slaved line end outside the unknowns or of no object")
    if m and (objects.min() < n_line_dof or objects.max() + 3 > n):
        raise ValueError("border: an object's unknowns outside the problem")
    c = ffi.new("Border *")
    fill(c, keep, n_slaved=k, slaved_dof=slaved, slaved_object=owner, n_objects=m, object_dof=objects,
         mass=_as(border.mass, np.float64, (m,), "mass"), load=_as(border.load, np.float64, (m, 3), "load"),
         drag=_as(border.drag, np.float64, (m,), "drag"))
    return c


def workspace_struct(work: Workspace, keep: list):
    """The C struct ``Workspace`` over ``work``'s arrays (appended to ``keep``)."""
    c = ffi.new("Workspace *")
    band = {name: getattr(work, name).T for name in ("matrix", "factors")}   # column-major band storage
    fill(c, keep, n=work.R.size, n_line_dof=work.matrix.shape[1], ipiv=work.ipiv, held=work.held, qa=work.qa,
         va=work.va, aa=work.aa, R=work.R, dq=work.dq, history=work.history, history_size=work.history.size,
         counts=work.counts, object_jac=work.object_jac, Z=work.Z, A=work.A, A_piv=work.A_piv, b=work.b,
         R_end=work.R_end, **band)
    return c
