"""The main output file's rows kept in memory for Python users, bounded (a ring), only when asked."""
from __future__ import annotations

from typing import Sequence

import numpy as np

from pymoorfem.io.model import OutputChannel
from pymoorfem.io.outputs import _Throttle, units_of
from pymoorfem.limits import MAX_RECORDED_ROWS

__all__ = ["OutputRecorder"]


class OutputRecorder:
    """In-memory twin of :class:`MainOutputWriter` for Python users: same rows, as numpy arrays, at most
    ``max_rows`` of them (a ring: once full, each new row replaces the oldest; :attr:`dropped` counts the
    rows so lost), so that its memory is bounded whatever the number of steps.

    Parameters
    ----------
    channels : sequence of OutputChannel
    dt_out : float
        ``dtOut`` [s] (default 0: keep every call), with the same throttle as the file.
    max_rows : int
        The most rows kept, 1 … :data:`pymoorfem.limits.MAX_RECORDED_ROWS` (default 10 000).
    """

    def __init__(self, channels: Sequence[OutputChannel], dt_out: float = 0.0, max_rows: int = 10_000):
        self.channels = tuple(channels)
        self.names = tuple(c.name_as_typed for c in self.channels)
        self.units = tuple(units_of(c.quantity) for c in self.channels)
        self._throttle = _Throttle(dt_out)
        if not (isinstance(max_rows, int) and 1 <= max_rows <= MAX_RECORDED_ROWS):
            raise ValueError(f"max_rows must be an integer in 1 … {MAX_RECORDED_ROWS}, got {max_rows!r}")
        self.max_rows = max_rows
        self._data = np.empty((min(max_rows, 256), 1 + len(self.channels)))   # time, values
        self._appended = 0

    def __len__(self) -> int:
        return min(self._appended, self.max_rows)

    @property
    def dropped(self) -> int:
        """Rows recorded and then replaced by newer ones (the ring was full)."""
        return self._appended - len(self)

    def append(self, t: float, values: Sequence[float], dt: float | None = None) -> bool:
        """Record a row if the throttle lets it through (see :meth:`MainOutputWriter.write`)."""
        values = np.asarray(values, dtype=float).reshape(-1)
        if values.size != len(self.channels):
            raise ValueError(f"{values.size} values given for {len(self.channels)} channels "
                             f"{list(self.names)}")
        if not self._throttle.due(t, dt):
            return False
        k = self._appended
        if k >= self._data.shape[0] and self._data.shape[0] < self.max_rows:
            grown = np.empty((min(2 * self._data.shape[0], self.max_rows), self._data.shape[1]))
            grown[:k] = self._data
            self._data = grown
        row = self._data[k % self.max_rows]
        row[0] = float(t)
        row[1:] = values
        self._appended += 1
        return True

    def _rows(self) -> np.ndarray:
        """The kept rows, oldest first (a copy)."""
        n = len(self)
        if self._appended <= self.max_rows:
            return self._data[:n].copy()
        start = self._appended % self.max_rows
        return np.concatenate([self._data[start:n], self._data[:start]])

    @property
    def time(self) -> np.ndarray:
        """Recorded times [s], shape (n,)."""
        return self._rows()[:, 0]

    @property
    def values(self) -> np.ndarray:
        """Recorded values, shape (n, n_channels)."""
        return self._rows()[:, 1:]

    def as_arrays(self) -> dict[str, np.ndarray]:
        """``{"Time": t, <name as typed>: column, ...}``; a repeated name gets ``#2``, ``#3``… ."""
        out = {"Time": self.time}
        vals = self.values
        for k, name in enumerate(self.names):
            key, i = name, 1
            while key in out:
                i += 1
                key = f"{name}#{i}"
            out[key] = vals[:, k].copy()
        return out
