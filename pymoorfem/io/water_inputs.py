"""The water-kinematics and seabed files that a MoorDyn input file's options call for, read beside it.

Text in, data out (no physics): :func:`read_water_inputs` reads, for the options of one input file,

* MoorDyn-C's ``WaveKin`` / ``Currents`` files (``wave_frequencies.txt``, ``wave_elevation.txt``,
  ``water_grid.txt``, ``current_profile*.txt``: :mod:`pymoorfem.io.water_kinematics`) from the input file's
  folder, by their fixed names;
* MoorDyn-F's ``WaterKin`` option: nothing, ``SEASTATE`` (the host supplies the kinematics) or a WaterKin
  file relative to the input file (:mod:`pymoorfem.io.waterkin_file`);
* the seabed: MoorDyn-C's ``SeafloorFile`` or MoorDyn-F's bathymetry file given as ``WtrDpth``
  (:mod:`pymoorfem.io.bathymetry`).

A file an option needs but that cannot be read is an :class:`~pymoorfem.errors.InputFileError` naming the
input file, the option's line and the option; bad content names the file, line and field it is in.
``WaveKin = 6`` has no file format (refused by :mod:`pymoorfem.system.support`), so nothing is read for it.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from pymoorfem.errors import InputFileError
from pymoorfem.io.bathymetry import (
    Bathymetry, find_seafloor_file, read_moordyn_f_bathymetry, read_seafloor_file,
)
from pymoorfem.io.model import CurrentProfile
from pymoorfem.io.options import Options, is_bathymetry_file_name
from pymoorfem.io.files import resolve_inside
from pymoorfem.io.water_kinematics import (
    Currents, WaterKinematicsFiles, WaveKin, files_needed, read_water_kinematics_files,
)
from pymoorfem.io.waterkin_file import WaterKinFile, WaterKinSource, parse_waterkin_option, read_waterkin_file

__all__ = ["WaterInputs", "read_water_inputs", "steady_current_profile", "WATER_OPTIONS"]

#: the options whose value decides which water and seabed files are read
WATER_OPTIONS = frozenset({"WaveKin", "Currents", "SeafloorFile", "WaterKin", "WtrDpth"})


@dataclass(frozen=True, eq=False)
class WaterInputs:
    """What the options of an input file say about the water and the seabed, with the files read.

    Attributes
    ----------
    files : WaterKinematicsFiles
        MoorDyn-C's modes and their files (``WaveKin``/``Currents`` 0: none).
    waterkin_source : WaterKinSource
        MoorDyn-F's ``WaterKin``: none, SeaState (the host's kinematics) or a file.
    waterkin : WaterKinFile or None
        The MoorDyn-F WaterKin file, when one is named.
    bathymetry : Bathymetry or None
        The 3-D seabed (``SeafloorFile`` or MoorDyn-F's ``WtrDpth`` file), None for a flat seabed.
    bathymetry_from_depth : bool
        The bathymetry is MoorDyn-F's (``WtrDpth``): its nominal depth is the depth at (0, 0).
    """

    files: WaterKinematicsFiles
    waterkin_source: WaterKinSource = WaterKinSource.NONE
    waterkin: WaterKinFile | None = None
    bathymetry: Bathymetry | None = None
    bathymetry_from_depth: bool = False

    @property
    def is_still(self) -> bool:
        """No waves, no currents, no host kinematics."""
        return (self.files.wave_kin is WaveKin.NONE and self.files.currents is Currents.NONE
                and self.waterkin_source is WaterKinSource.NONE)


def _needed(options: Options, name: str, path, reader):
    """``reader()``, with a missing file reported at the option's line."""
    try:
        return reader()
    except InputFileError as exc:
        raise InputFileError(f"{name} = {options.given[name].text} needs a file that cannot be read: {exc}", path,
                             options.line_of(name), name) from None


def _kinematics_files(options: Options, base_dir: Path, path) -> WaterKinematicsFiles:
    wave_kin, currents = WaveKin(int(options["WaveKin"])), Currents(int(options["Currents"]))
    if wave_kin is WaveKin.KINEMATICS_GRID:   # no file format: refused by the support check
        wave_kin = WaveKin.NONE
    name = "WaveKin" if wave_kin is not WaveKin.NONE else "Currents"
    if wave_kin is WaveKin.NONE and currents is Currents.NONE:
        return WaterKinematicsFiles(WaveKin(int(options["WaveKin"])), currents)
    for needed in files_needed(wave_kin, currents):   # inside the input's folder tree (symbolic links too)
        resolve_inside(base_dir, needed, f"{name} = {options[name]}: the water file", path, options.line_of(name),
                       name)
    files = _needed(options, name, path, lambda: read_water_kinematics_files(base_dir, wave_kin, currents))
    return WaterKinematicsFiles(WaveKin(int(options["WaveKin"])), currents, files.grid, files.elevation,
                                files.frequencies, files.steady_current, files.dynamic_current, files.current_4d)


def _bathymetry(options: Options, path) -> tuple[Bathymetry | None, bool]:
    if options.is_set("SeafloorFile") and options["SeafloorFile"]:
        text = options["SeafloorFile"].strip().strip('"')
        return _needed(options, "SeafloorFile", path,
                       lambda: read_seafloor_file(find_seafloor_file(text, path))), False
    if options.is_set("WtrDpth") and is_bathymetry_file_name(options.given["WtrDpth"].text):
        text = options.given["WtrDpth"].text.strip().strip('"')
        return _needed(options, "WtrDpth", path,
                       lambda: read_moordyn_f_bathymetry(find_seafloor_file(text, path))), True
    return None, False


def read_water_inputs(options: Options, base_dir, path) -> WaterInputs:
    """The water and seabed files the ``options`` of input file ``path`` (in folder ``base_dir``) call for."""
    base_dir = Path(base_dir)
    files = _kinematics_files(options, base_dir, path)
    source, waterkin = WaterKinSource.NONE, None
    if options.is_set("WaterKin") and options["WaterKin"]:
        source, name = parse_waterkin_option(options["WaterKin"], path, options.line_of("WaterKin"))
        if source is WaterKinSource.FILE:
            waterkin = _needed(options, "WaterKin", path, lambda: read_waterkin_file(base_dir / name))
    bathymetry, from_depth = _bathymetry(options, path)
    return WaterInputs(files, source, waterkin, bathymetry, from_depth)


def steady_current_profile(inputs: WaterInputs) -> CurrentProfile | None:
    """The steady current profile of ``Currents`` 1 or 3 (``current_profile.txt``) as the model keeps it."""
    profile = inputs.files.steady_current
    if profile is None or inputs.files.currents not in (Currents.STEADY_GRID, Currents.STEADY_NODE):
        return None
    u = profile.velocity
    return CurrentProfile(profile.z, u[:, 0], u[:, 1], u[:, 2], str(Path(profile.path).resolve()))
