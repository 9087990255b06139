"""Line and rod types of a MoorDyn input file (LINE TYPES / ROD TYPES, v1 LINE DICTIONARY): frozen
dataclasses in SI units, no physics. Tabulated curves (EA, BA, EI tables) hold read-only numpy arrays."""
from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

__all__ = ["Curve", "SyropeConfig", "StiffnessKind", "DampingKind", "AxialStiffness", "AxialDamping", "BendingStiffness",
           "LineType",
           "RodType", "frozen_array"]


def frozen_array(values) -> np.ndarray:
    arr = np.array(values, dtype=float)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class Curve:
    """A tabulated curve read from a file (MoorDyn interpolates linearly and clamps outside the table).

    Attributes
    ----------
    x, y : numpy.ndarray
        Abscissae (strictly increasing) and ordinates, read-only. Units depend on use: EA curve = strain [-]
        → tension [N]; BA curve = strain rate [1/s] → damping force [N]; EI curve = curvature [1/m] →
        bending moment [N·m].
    path : str
        Absolute path of the curve file.
    rows : tuple of int
        The file's line of each point (empty when not read from a file).
    """

    x: np.ndarray
    y: np.ndarray
    path: str
    rows: tuple[int, ...] = ()

    @classmethod
    def from_points(cls, x, y, path: str, rows=()) -> "Curve":
        return cls(frozen_array(x), frozen_array(y), str(path), tuple(int(r) for r in rows))

    @property
    def secant_last(self) -> float:
        """y_last / x_last: the constant MoorDyn uses for initialisation and CFL [units of y / x]."""
        return float(self.y[-1] / self.x[-1]) if self.x[-1] != 0 else 0.0


@dataclass(frozen=True, eq=False)
class SyropeConfig:
    """A Syrope configuration file (``EA = SYROPE:<file>|α|β``): the rope's original working curve and
    its working-curve formula.

    Attributes
    ----------
    owc : Curve
        The original working curve: strain [-] → tension [N], as MoorDyn reads it.
    shape : str
        ``WCType``: ``LINEAR``, ``QUADRATIC`` or ``EXP``.
    k1, k2 : float
        The formula's parameters [-] (LINEAR with k1 ≥ 1: k1 in N).
    path : str
        Absolute path of the configuration file.
    lines : Mapping[str, int]
        The line of each key (OWC, WCType, k1, k2) in that file.
    """

    owc: Curve
    shape: str
    k1: float
    k2: float
    path: str
    lines: dict


class StiffnessKind(enum.Enum):
    """How the axial stiffness EA of a line type is given."""

    CONSTANT = "constant"          # a number [N]
    CURVE = "curve"                # a file: strain [-] → tension [N]
    VISCOELASTIC = "viscoelastic"  # EA_s|EA_d or EA_s|EA_Dc|EA_D_Lm
    SYROPE = "syrope"              # SYROPE:<cfg>|EA_Dc|EA_D_Lm


class DampingKind(enum.Enum):
    """How the internal axial damping BA of a line type is given."""

    CONSTANT = "constant"                   # a number ≥ 0 [N·s]
    CRITICAL_FRACTION = "critical_fraction"  # a negative number −ζ
    CURVE = "curve"                         # a file: strain rate [1/s] → force [N]
    VISCOELASTIC = "viscoelastic"           # BA_s|BA_d


@dataclass(frozen=True)
class AxialStiffness:
    """EA of a line type.

    Attributes
    ----------
    kind : StiffnessKind
    value : float
        Static stiffness [N]: the number (CONSTANT), the first ``|`` part (VISCOELASTIC, SYROPE: 0),
        or the last secant y/x of the curve (CURVE), as MoorDyn uses for initialisation.
    text : str
        The field as written.
    curve : Curve or None
        The strain–tension table (CURVE only).
    dynamic : tuple of float
        The ``|`` parts after the first (VISCOELASTIC, SYROPE).
    syrope_file : str or None
        Absolute path of the Syrope configuration file (SYROPE only).
    syrope : SyropeConfig or None
        Its content (SYROPE only).
    """

    kind: StiffnessKind
    value: float
    text: str
    curve: Curve | None = None
    dynamic: tuple[float, ...] = ()
    syrope_file: str | None = None
    syrope: SyropeConfig | None = None


@dataclass(frozen=True)
class AxialDamping:
    """BA of a line type.

    Attributes
    ----------
    kind : DampingKind
    value : float
        BA [N·s] (CONSTANT, VISCOELASTIC first part), or ζ ≥ 0, the fraction of critical damping
        (CRITICAL_FRACTION: the file holds −ζ). 0 for CURVE.
    text : str
    curve : Curve or None
    dynamic : tuple of float
    """

    kind: DampingKind
    value: float
    text: str
    curve: Curve | None = None
    dynamic: tuple[float, ...] = ()

    @property
    def zeta(self) -> float | None:
        """Fraction of critical damping when given as −ζ, else None."""
        return self.value if self.kind is DampingKind.CRITICAL_FRACTION else None


@dataclass(frozen=True)
class BendingStiffness:
    """EI of a line type: a constant [N·m²] or a curvature [1/m] → moment [N·m] table."""

    value: float
    text: str
    curve: Curve | None = None

    @property
    def is_zero(self) -> bool:
        return self.curve is None and self.value == 0.0


@dataclass(frozen=True)
class LineType:
    """One row of LINE TYPES (v2) or LINE DICTIONARY (v1).

    Attributes
    ----------
    name : str
        Case-sensitive type name.
    diameter : float
        Volume-equivalent diameter [m].
    mass_per_length : float
        Mass per unit unstretched length in air [kg/m].
    ea : AxialStiffness
    ba : AxialDamping
    ei : BendingStiffness
        0 for v1 files (no EI column).
    cd, ca : float
        Normal drag (on d·l) and added-mass coefficients [-].
    cdax, caax : float
        Tangential drag (on π·d·l) and added-mass coefficients [-].
    cl, df, cf : float
        VIV lift coefficient (0: no VIV) and its frequency parameters (defaults 0.08, 0.18).
    line : int
    """

    name: str
    diameter: float
    mass_per_length: float
    ea: AxialStiffness
    ba: AxialDamping
    ei: BendingStiffness
    cd: float
    ca: float
    cdax: float
    caax: float
    cl: float
    df: float
    cf: float
    line: int


@dataclass(frozen=True)
class RodType:
    """One row of ROD TYPES: diameter [m], mass/length [kg/m], Cd, Ca, CdEnd, CaEnd [-]."""

    name: str
    diameter: float
    mass_per_length: float
    cd: float
    ca: float
    cd_end: float
    ca_end: float
    line: int


