"""How an input reaches the files it names: bounded reads, inside its own folder tree, and the list of
them (to copy a case or pack an FMU).

* :func:`read_limited`: the bytes of a regular file of at most :data:`pymoorfem.limits.MAX_INPUT_FILE_BYTES`;
  anything else (``/dev/zero``, a FIFO, a folder, a larger file) raises :class:`OSError` before it is read
  past the limit, so every reader's ``except OSError`` reports it with the file named.
* :func:`resolve_inside`: the path of a file an input file names (absolute, or relative to the input's
  folder), refused with :class:`~pymoorfem.errors.InputFileError` when it lies outside the input's folder
  tree once symbolic links are resolved, unless the environment variable
  :data:`pymoorfem.limits.INPUT_ROOT_ENV` names a folder holding it.  The refused file is never opened, so
  no error message can echo its content.
* :func:`referenced_files` and :func:`copy_case`: the files a model was read from, relative to its
  folder, and a copy of exactly those (subfolders kept; nothing else, hidden files included, is copied).
"""
from __future__ import annotations

import errno
import os
import shutil
import stat
from pathlib import Path

from pymoorfem.errors import InputFileError
from pymoorfem.io.model import Model
from pymoorfem.limits import INPUT_ROOT_ENV, MAX_INPUT_FILE_BYTES

__all__ = ["read_limited", "allowed_root", "resolve_inside", "referenced_files", "copy_case"]


def read_limited(path, limit: int = MAX_INPUT_FILE_BYTES) -> bytes:
    """The content of the regular file ``path``, of at most ``limit`` bytes.

    Raises
    ------
    OSError
        The file is missing or unreadable, is not a regular file, or is larger than ``limit``
        (``strerror`` says which).
    """
    path = Path(path)
    st = os.stat(path)
    if not stat.S_ISREG(st.st_mode):
        kind = "a folder" if stat.S_ISDIR(st.st_mode) else "not a regular file"
        raise OSError(errno.EINVAL, f"{kind}; an input must be a regular file", str(path))
    if st.st_size > limit:
        raise OSError(errno.EFBIG, f"{st.st_size} bytes, above the limit of {limit} bytes "
                                   f"(pymoorfem.limits.MAX_INPUT_FILE_BYTES)", str(path))
    with open(path, "rb") as f:
        data = f.read(limit + 1)
    if len(data) > limit:  # it grew while being read
        raise OSError(errno.EFBIG, f"more than the limit of {limit} bytes", str(path))
    return data


def allowed_root(base_dir) -> Path:
    """The folder whose tree the files named by an input in ``base_dir`` must lie in: ``base_dir``
    itself, or the folder named by the environment variable ``PYMOORFEM_INPUT_ROOT``."""
    wider = os.environ.get(INPUT_ROOT_ENV)
    return Path(wider).resolve() if wider else Path(base_dir).resolve()


def resolve_inside(base_dir, name: str, what: str, path=None, line: int | None = None,
                   field: str | None = None) -> Path:
    """The file ``name`` (absolute, or relative to ``base_dir``) if it lies in :func:`allowed_root`'s
    tree after symbolic links are resolved; else :class:`InputFileError` naming ``path:line`` and
    ``field`` of the input that names it (``what`` says what the file is for)."""
    p = Path(name)
    full = p if p.is_absolute() else Path(base_dir) / p
    root = allowed_root(base_dir)
    real = full.resolve()
    if real != root and root not in real.parents:
        raise InputFileError(f"{what} {name!r} lies outside the input file's folder {root}; an input may "
                             f"only read files in its own folder tree (set {INPUT_ROOT_ENV} to a folder "
                             f"holding it to allow more)", path, line, field)
    return full


def referenced_files(model: Model) -> list[Path]:
    """Every file the input file refers to, relative to its folder, in a stable order.

    Curve files (EA, BA, EI) and Syrope files of the line types, ``current_profile.txt`` (when the
    Currents mode reads it), the water and seabed files of the WaveKin, Currents, WaterKin, SeafloorFile
    and WtrDpth options, and the files named by the ``fileIC`` and ``SeafloorFile`` options when
    they exist.  Raises :class:`~pymoorfem.errors.InputFileError` for a file outside the input file's
    folder (it could not be found again from a copy of the folder).
    """
    base = Path(model.path).parent.resolve()
    found: list[Path] = []

    def add(name, what):
        if not name:
            return
        p = Path(name)
        full = (p if p.is_absolute() else base / p).resolve()
        try:
            rel = full.relative_to(base)
        except ValueError:
            raise InputFileError(f"{what} {name!r} lies outside the input file's folder {base}; move it "
                                 f"next to the input file", model.path) from None
        if rel not in found:
            found.append(rel)

    for lt in model.line_types:
        for part in (lt.ea, lt.ba, lt.ei):
            if part.curve is not None:
                add(part.curve.path, f"curve file of line type {lt.name}")
        if lt.ea.syrope_file:
            add(lt.ea.syrope_file, f"Syrope file of line type {lt.name}")
    if model.current_profile is not None:
        add(model.current_profile.path, "current profile")
    water = model.water
    if water is not None:   # the water kinematics, WaterKin and bathymetry files the options call for
        kin = water.files
        for data in (kin.grid, kin.elevation, kin.frequencies, kin.steady_current, kin.dynamic_current,
                     kin.current_4d, water.waterkin, water.bathymetry):
            if data is not None and data.path:
                add(data.path, "water file")
    for option in ("fileIC", "SeafloorFile"):
        name = model.options[option] if model.options.is_set(option) else ""
        if name and (base / name).is_file():
            add(name, f"option {option}")
    return found


def copy_case(model: Model, dest) -> Path:
    """Copy the input file of ``model`` and the files it refers to (:func:`referenced_files`, their
    subfolders kept) into the folder ``dest``; returns the copied input.  ``dest`` must not be the
    input's own folder (:class:`InputFileError`)."""
    src = Path(model.path)
    dest = Path(dest)
    if dest.exists() and dest.resolve() == src.parent.resolve():
        raise InputFileError(f"the destination {dest} is the input file's own folder", model.path)
    files = referenced_files(model)
    dest.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(src, dest / src.name)
    for rel in files:
        (dest / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(src.parent / rel, dest / rel)
    return dest / src.name
