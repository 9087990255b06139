"""The ``moordyn`` module's water and seabed functions (MoorDyn's ``Waves.h``, ``Seafloor.h`` and the host's
wave kinematics of ``MoorDyn2.h``) over a :class:`~pymoorfem.system.system.System`.

* ``GetWaves(system)`` is a waves handle for every system (as MoorDyn's); ``GetWavesKin(waves, x, y, z,
  seafloor=None)`` returns ``(U, Ud, zeta, PDyn)`` of the file's modes plus the steady current at the point
  (zeros in still water). The host's kinematics are not included (MoorDyn keeps them per node). The
  stretching uses the system's own seabed whatever ``seafloor`` is given.
* ``GetSeafloor(system)`` is None unless the model has a 3-D seabed (``SeafloorFile`` or MoorDyn-F's
  ``WtrDpth`` file), as MoorDyn's; ``GetDepthAt(seafloor, x, y)`` is the seabed elevation b(x, y) [m]
  (negative), ``GetAverageDepth`` the mean of the grid values, ``GetMinDepth`` the highest grid value.
* ``ExternalWaveKinInit(system)`` and ``ExternalWaveKinGetN(system)`` return the number of nodes of the
  host's kinematics (0 unless the model takes them, ``WaveKin 1`` or ``WaterKin SEASTATE``; the ``moordyn``
  package returns its status 0 from both); ``ExternalWaveKinGetCoordinates(system)`` their current positions
  as n lists [x, y, z]; ``ExternalWaveKinSet(system, U, Ud, t)`` takes n × 3 values each (nested or flat).
  ``GetWaveKinCoordinates`` and ``SetWaveKin`` are the legacy names.
"""
from __future__ import annotations

import numpy as np

from .core import ERRCODE_INVALID_VALUE, ERRCODE_SUCCESS, _fail, _guard, _instance

__all__ = ["GetWaves", "GetSeafloor", "GetWavesKin", "GetDepthAt", "GetAverageDepth", "GetMinDepth",
           "ExternalWaveKinInit", "ExternalWaveKinGetN", "ExternalWaveKinGetCoordinates", "GetWaveKinCoordinates",
           "ExternalWaveKinSet", "SetWaveKin"]


class _Waves:
    """The waves handle of a system."""

    def __init__(self, inst):
        self.inst = inst


class _Seafloor:
    """The 3-D seabed handle of a system."""

    def __init__(self, inst, seafloor):
        self.inst = inst
        self.seafloor = seafloor


def GetWaves(instance):
    """The waves handle of the system (never None, as MoorDyn's)."""
    inst = _instance(instance)
    inst.check()
    return _Waves(inst)


def GetSeafloor(instance):
    """The 3-D seabed handle, or None when the seabed is flat."""
    inst = _instance(instance)
    seafloor = inst.check().environment.seafloor
    return None if seafloor is None or seafloor.is_flat else _Seafloor(inst, seafloor)


def GetWavesKin(instance, x, y, z, seafloor=None):
    """(U (3,), dU/dt (3,), ζ, p_dyn) of the water at (x, y, z) [m] at the system's time."""
    if not isinstance(instance, _Waves):
        _fail("not a waves instance", ERRCODE_INVALID_VALUE)
    if seafloor is not None and not isinstance(seafloor, _Seafloor):
        _fail("not a seafloor instance", ERRCODE_INVALID_VALUE)
    s = instance.inst.check()
    point = np.array([[float(x), float(y), float(z)]])
    u = s.environment.current.at(point[:, 2])[0]
    ud, zeta, pdyn = np.zeros(3), 0.0, 0.0
    if s.environment.water is not None:
        k = _guard(lambda: s.environment.water.kinematics_at(point, s.time), "MoorDyn_GetWavesKin")
        u, ud, zeta, pdyn = u + k.velocity[0], k.acceleration[0], float(k.elevation[0]), float(k.dynamic_pressure[0])
    return tuple(map(float, u)), tuple(map(float, ud)), float(zeta), float(pdyn)


def _seafloor(instance):
    if not isinstance(instance, _Seafloor):
        _fail("not a seafloor instance", ERRCODE_INVALID_VALUE)
    instance.inst.check()
    return instance.seafloor


def GetDepthAt(instance, x, y):
    """The seabed elevation b(x, y) [m] (negative below the surface), as MoorDyn's."""
    return float(_seafloor(instance).z_at(float(x), float(y)))


def GetAverageDepth(instance):
    """The mean of the grid's seabed elevations [m]."""
    return _seafloor(instance).mean_z


def GetMinDepth(instance):
    """The highest grid elevation [m] (the shallowest point)."""
    return _seafloor(instance).highest_z


def ExternalWaveKinInit(instance):
    """The number of nodes of the host's kinematics (0 unless the model takes them)."""
    return int(_instance(instance).check().external_wave_kin_init())


def ExternalWaveKinGetN(instance):
    """The number of nodes of the host's kinematics."""
    return ExternalWaveKinInit(instance)


def ExternalWaveKinGetCoordinates(instance):
    """The current positions of the nodes of the host's kinematics, n lists [x, y, z] [m]."""
    return _instance(instance).check().external_wave_kin_coordinates().tolist()


def GetWaveKinCoordinates(instance):
    """The legacy name of :func:`ExternalWaveKinGetCoordinates`."""
    return ExternalWaveKinGetCoordinates(instance)


def ExternalWaveKinSet(instance, u, a, t):
    """Set the host's U [m/s] and dU/dt [m/s²] at the nodes (n × 3 each) for time t [s]; returns 0."""
    s = _instance(instance).check()
    _guard(lambda: s.external_wave_kin_set(np.asarray(u, dtype=float), np.asarray(a, dtype=float), float(t)),
           "MoorDyn_ExternalWaveKinSet")
    return ERRCODE_SUCCESS


def SetWaveKin(instance, u, a, t):
    """The legacy name of :func:`ExternalWaveKinSet`."""
    return ExternalWaveKinSet(instance, u, a, t)
