"""Output files as MoorDyn-C names and opens them: ``<base>.out``, ``<base>_Line<n>.out`` … beside the input
(:func:`output_base`, :func:`output_paths`; the rules are in :mod:`pymoorfem.io.outputs`), each opened for
writing by one writer only, never through a symbolic link (:class:`FileWriter`).
"""
from __future__ import annotations

import errno
import os
from pathlib import Path
from typing import IO, Sequence

try:  # POSIX advisory locks; elsewhere outputs are still never opened twice by one process
    import fcntl
except ImportError:  # pragma: no cover - not POSIX
    fcntl = None

from pymoorfem.errors import OutputFileError

__all__ = ["FileWriter", "output_base", "output_paths"]


def _open_exclusive(path: Path) -> IO[str]:
    """``path`` opened for writing (truncated), never through a symbolic link, and locked against every
    other writer (another system of this process or another process: ``flock``).

    Raises
    ------
    OutputFileError
        The folder is missing or read-only, ``path`` is a symbolic link or a folder, or another writer
        holds it.
    """
    flags = os.O_WRONLY | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_CLOEXEC", 0)
    try:
        fd = os.open(path, flags, 0o666)
    except OSError as exc:
        why = ("it is a symbolic link, which outputs never follow" if exc.errno == errno.ELOOP
               else exc.strerror or str(exc))
        raise OutputFileError(f"cannot write output file: {why}", path) from None
    try:
        if fcntl is not None:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                raise OutputFileError("cannot write output file: another system or process is writing it "
                                      "(close that system first, or set disableOutput 1)", path) from None
        os.ftruncate(fd, 0)
        # newline="" so that "\n" is written as is on every platform, as MoorDyn's std::endl.
        return os.fdopen(fd, "w", encoding="ascii", newline="")
    except BaseException:
        os.close(fd)
        raise


class FileWriter:
    """Common open/close/context-manager plumbing."""

    _fh: IO[str] | None

    def __init__(self, path):
        self.path = Path(path)
        self._fh = None
        self._fh = _open_exclusive(self.path)

    @property
    def closed(self) -> bool:
        return self._fh is None

    def _emit(self, text: str) -> None:
        if self._fh is None:
            raise ValueError(f"write to closed output file {self.path}")
        self._fh.write(text)

    def flush(self) -> None:
        if self._fh is not None:
            self._fh.flush()

    def close(self) -> None:
        if self._fh is not None:
            self._fh.close()
            self._fh = None

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self):  # pragma: no cover - best effort
        try:
            self.close()
        except Exception:
            pass


def output_base(input_path) -> tuple[Path, str]:
    """(directory, basename) MoorDyn-C derives from its input file path.

    basename is the file name up to its last dot (``".hidden"`` → ``""``, ``"noext"`` → ``"noext"``).
    """
    p = Path(os.fspath(input_path))
    name = p.name
    dot = name.rfind(".")
    return p.parent, (name[:dot] if dot >= 0 else name)


def output_paths(input_path, line_ids: Sequence[int] = (), body_ids: Sequence[int] = (),
                 rod_ids: Sequence[int] = (), suffix: str = "") -> dict:
    """MoorDyn-C's output file names for an input file.

    Returns ``{"main": <dir>/<base>.out, "line": {n: <dir>/<base>_Line<n>.out},
    "body": {n: ..._Body<n>.out}, "rod": {n: ..._Rod<n>.out}, "log": <dir>/<base>.log}`` for the
    given ids. Which lines get a file is the caller's call (:func:`line_file_wanted`); MoorDyn writes
    a body file for every body.  ``suffix`` is appended to the base (``lines.2.out``: a second system of
    the same input, see :class:`pymoorfem.system.recording.OutputFiles`).
    """
    d, base = output_base(input_path)
    base += suffix
    return {
        "main": d / f"{base}.out",
        "line": {int(n): d / f"{base}_Line{int(n)}.out" for n in line_ids},
        "body": {int(n): d / f"{base}_Body{int(n)}.out" for n in body_ids},
        "rod": {int(n): d / f"{base}_Rod{int(n)}.out" for n in rod_ids},
        "log": d / f"{base}.log",
    }
