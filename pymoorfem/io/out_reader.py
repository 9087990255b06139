"""Reading MoorDyn's ``.out`` files (main, line, rod or body files, as MoorDyn and pymoorfem write them)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from pymoorfem.errors import InputError
from pymoorfem.io.outputs import BODY_COLUMNS, BODY_UNITS, COLUMN_WIDTH, TIME_WIDTH

__all__ = ["read_out_file"]


def _is_number(tok: str) -> bool:
    try:
        float(tok)
    except ValueError:
        return False
    return True


def _split_fixed(line: str) -> list[str]:
    cells = [line[:TIME_WIDTH].strip()]
    rest = line[TIME_WIDTH:]
    cells += [rest[i:i + COLUMN_WIDTH].strip() for i in range(0, len(rest), COLUMN_WIDTH)]
    return cells


def read_out_file(path) -> tuple[tuple[str, ...], tuple[str, ...] | None, np.ndarray]:
    """Read a MoorDyn ``.out`` file (main, line, rod or body).

    Returns ``(names, units, data)``: column names including ``Time``; units (None when the file has
    no units row, i.e. WriteUnits = 0); data of shape (n_rows, n_columns). Headerless body files get
    :data:`BODY_COLUMNS` / :data:`BODY_UNITS`. Cells are split on whitespace; a header whose names
    touch (a name of 20+ characters) is split on MoorDyn's fixed 10/20-column grid instead.
    """
    path = Path(path)
    lines = path.read_text(encoding="ascii", errors="replace").splitlines()
    while lines and not lines[-1].strip():
        lines.pop()
    if not lines:
        raise InputError("empty output file", path=path)
    first = lines[0].split()
    if first and _is_number(first[0]):  # body file: no header
        names, units, body = BODY_COLUMNS, BODY_UNITS, lines
    else:
        names = tuple(first)
        body = lines[1:]
        units = None
        if body and body[0].split()[:1] == ["(s)"]:
            units = tuple(body[0].split())
            body = body[1:]
    rows = []
    for k, line in enumerate(body):
        toks = line.split()
        try:
            rows.append([float(x) for x in toks])
        except ValueError:
            raise InputError(f"non-numeric value in row {line.strip()[:60]!r}", path=path,
                             line=len(lines) - len(body) + k + 1) from None
    ncol = len(rows[0]) if rows else len(names)
    if len(names) != ncol and lines[0].startswith("      Time"):
        names = tuple(_split_fixed(lines[0]))
        if units is not None:
            units = tuple(_split_fixed(lines[1]))
    for k, r in enumerate(rows):
        if len(r) != len(names):
            raise InputError(f"{len(r)} values for {len(names)} columns", path=path,
                             line=len(lines) - len(body) + k + 1)
    data = np.array(rows, dtype=float).reshape(len(rows), len(names))
    return names, units, data
