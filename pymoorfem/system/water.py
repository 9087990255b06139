"""The water and seabed of a MoorDyn model: its options and files (:class:`~pymoorfem.io.water_inputs.WaterInputs`)
become the current profile, the water's motion and the seabed of the system's
:class:`~pymoorfem.physics.environment.Environment`.

How each input reaches the loads
--------------------------------
* A steady current (``Currents`` 1 or 3, MoorDyn-F's ``CurrentMod 1``) that is not merged into a wave grid
  is the environment's current profile U(z): evaluated at each quadrature point, with its z-derivative in
  the tangent.
* Everything else that moves the water (every ``WaveKin`` mode but 0, 1 and 6; ``Currents`` 2, 4 and 5;
  a steady current merged into a wave grid by ``UnifyCurrentGrid 1``) is a
  :class:`~pymoorfem.physics.water_kinematics.WaterKinematics` (MoorDyn's stretching and interpolation
  rules), sampled at the lines' nodes and the rigid objects (points' lumps, bodies' reference points, rods'
  nodes) once per step (:mod:`pymoorfem.system.water_sampling`).
* The host's kinematics (``WaveKin 1``, MoorDyn-F's ``WaterKin SEASTATE``) are set through
  ``ExternalWaveKinSet`` at MoorDyn's node list and added to those samples.
* A 3-D seabed (``SeafloorFile``, MoorDyn-F's ``WtrDpth`` file) is the seabed of contact and friction and the
  mean depth of the waves; MoorDyn-F's nominal depth is then the depth at (0, 0).
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..io.water_inputs import WaterInputs
from ..io.water_kinematics import Currents, WaveKin
from ..io.waterkin_file import WaterKinSource
from ..physics.environment import CurrentProfile

if TYPE_CHECKING:  # numba compiles these modules' kernels: imported where a file's water needs them
    from ..physics.seafloor import Seafloor
    from ..physics.water_kinematics import WaterKinematics

__all__ = ["WaterSetup", "water_setup", "nominal_depth", "host_sets_kinematics", "host_node_count"]

_STEADY = (Currents.STEADY_GRID, Currents.STEADY_NODE)
_GRID_WAVES = (WaveKin.FFT_GRID, WaveKin.ELEVATION_GRID)


@dataclass(frozen=True, eq=False)
class WaterSetup:
    """The water of a system.

    Attributes
    ----------
    current : CurrentProfile           the steady current evaluated at each point
    kinematics : WaterKinematics or None
                                       the water's motion sampled at the nodes (None: only the profile)
    host : bool                        the host sets kinematics at MoorDyn's node list (WaveKin 1, SEASTATE)
    seafloor : Seafloor or None        the 3-D seabed (None: flat at −depth)
    depth : float                      the nominal depth h [m]
    """

    current: CurrentProfile
    kinematics: WaterKinematics | None
    host: bool
    seafloor: Seafloor | None
    depth: float


def host_sets_kinematics(inputs: WaterInputs | None) -> bool:
    """The host sets the water's kinematics at MoorDyn's node list (``WaveKin 1``, ``WaterKin SEASTATE``)."""
    return inputs is not None and (inputs.files.wave_kin is WaveKin.EXTERNAL
                                   or inputs.waterkin_source is WaterKinSource.SEASTATE)


def host_node_count(model) -> int:
    """The length of MoorDyn's node list of the host's kinematics for ``model`` (a parsed
    :class:`~pymoorfem.io.model.Model`): every line's nodes 0…N, every point, the ground body, every body
    (:mod:`pymoorfem.system.water_sampling`); 0 unless the model takes the host's kinematics."""
    if not host_sets_kinematics(model.water):
        return 0
    return sum(line.n_segments + 1 for line in model.lines) + len(model.points) + 1 + len(model.bodies)


def _seafloor_of(bathymetry) -> Seafloor:
    # imported here: physics.seafloor imports numba (~0.5 s), which ``import pymoorfem.moordyn`` must not pay
    # for; only a file with a 3-D seabed needs it
    from ..physics.seafloor import Seafloor
    return Seafloor.from_bathymetry(bathymetry)


def nominal_depth(inputs: WaterInputs | None, depth: float) -> float:
    """WtrDpth [m], or the depth at (0, 0) of MoorDyn-F's bathymetry file given as WtrDpth."""
    if inputs is not None and inputs.bathymetry is not None and inputs.bathymetry_from_depth:
        return -float(_seafloor_of(inputs.bathymetry).z_at(0.0, 0.0))
    return depth


def _profile(z, velocity) -> CurrentProfile:
    return CurrentProfile(np.asarray(z, dtype=float), np.asarray(velocity, dtype=float).reshape(-1, 3))


def water_setup(inputs: WaterInputs | None, options, depth: float) -> WaterSetup:
    """The current profile, water kinematics and seabed of a model's water ``inputs`` and ``options``
    (g, rho, dtWave, UnifyCurrentGrid); ``depth`` is the flat seabed's depth [m] (WtrDpth)."""
    if inputs is None:
        return WaterSetup(CurrentProfile.still(), None, False, None, depth)
    seafloor = _seafloor_of(inputs.bathymetry) if inputs.bathymetry is not None else None
    files = inputs.files
    host = host_sets_kinematics(inputs)
    unify = bool(int(options["UnifyCurrentGrid"])) and files.wave_kin in _GRID_WAVES
    current = CurrentProfile.still()
    if files.currents in _STEADY and not unify:
        profile = files.steady_current
        current = _profile(profile.z, profile.velocity)
        files = dataclasses.replace(files, currents=Currents.NONE, steady_current=None)
    if inputs.waterkin is not None and inputs.waterkin.current_mode == 1:
        profile = inputs.waterkin.current
        current = _profile(profile.z, profile.velocity)
    moving = files.wave_kin not in (WaveKin.NONE, WaveKin.EXTERNAL) or files.currents is not Currents.NONE
    kinematics = None
    if moving or host:
        from ..physics.water_kinematics import build_water_kinematics  # numba: imported when a file needs it
        kinematics = build_water_kinematics(files, depth=depth, gravity=float(options["g"]),
                                            water_density=float(options["rho"]), dt_wave=float(options["dtWave"]),
                                            unify_current_grid=bool(int(options["UnifyCurrentGrid"])),
                                            seafloor=seafloor)
    return WaterSetup(current, kinematics, host, seafloor, depth)
