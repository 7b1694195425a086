"""Bounded, mergeable summaries of many frames: what streaming keeps instead of the frames.

* :class:`RowSample` — an evenly spaced sample of rows, at most ``limit`` rows whatever
  is merged into it: each part may arrive already thinned (every ``stride``-th row, its
  weight), and when the total passes ``limit`` every other kept row is dropped. Each row
  carries its weight (how many rows of the data it stands for).
* :class:`TopSet` — the largest values of one column, with the rows they came from,
  at most ``limit`` of them, and a ``floor``: every row of the data with a value above
  ``floor`` is in the set (so a count or median above the floor is exact).

Both keep the order in which parts were added, so a sample taken from sessions one at a
time equals the sample taken from all sessions at once when nothing had to be thinned.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class RowSample:
    """An evenly spaced sample of rows (a dict of equally long arrays), at most ``limit``.

    Rows are numbered in the order they are offered; row ``g`` is kept while ``g % step``
    is 0, ``step`` doubling whenever more than ``limit`` rows are kept.
    """

    limit: int
    parts: list[dict[str, np.ndarray]] = field(default_factory=list)
    step: int = 1
    offered: int = 0

    def add(self, part: dict[str, np.ndarray], weight: float) -> None:
        """Add rows that each stand for ``weight`` rows of the data."""
        size = len(next(iter(part.values()), ()))
        index = np.arange(self.offered, self.offered + size)
        self.offered += size
        keep = index % self.step == 0
        if not keep.any():
            return
        thinned = {k: v[keep] for k, v in part.items()}
        thinned["_index"] = index[keep]
        thinned["_weight"] = np.full(int(keep.sum()), float(weight))
        self.parts.append(thinned)
        while self.size() > self.limit:
            self.step *= 2
            self.parts = [
                {k: v[p["_index"] % self.step == 0] for k, v in p.items()} for p in self.parts
            ]

    def size(self) -> int:
        """How many rows are kept."""
        return sum(len(p["_index"]) for p in self.parts)

    def column(self, name: str) -> np.ndarray:
        """One column over every part, in the order the parts were added; ``"weight"``:
        how many rows of the data each kept row stands for."""
        if name == "weight":
            return self.column("_weight") * self.step
        if not self.parts:
            return np.zeros(0)
        return np.concatenate([p[name] for p in self.parts])


@dataclass
class TopSet:
    """The ``limit`` largest ``value`` s with their rows; complete above ``floor``.

    Parts are collected and cut down to ``limit`` (by :func:`top_of`) only when they hold
    four times as many, so merging many small parts costs linear time.
    """

    limit: int
    floor: float = -np.inf
    _values: list[np.ndarray] = field(default_factory=list)
    _rows: list[dict[str, np.ndarray]] = field(default_factory=list)
    _pending: int = 0

    def add(self, value: np.ndarray, rows: dict[str, np.ndarray], floor: float = -np.inf) -> None:
        """Merge values (complete above ``floor``) and their rows."""
        self._values.append(value)
        self._rows.append(rows)
        self._pending += len(value)
        self.floor = max(self.floor, floor)
        if self._pending > 4 * self.limit:
            self._compact()

    def _compact(self) -> None:
        if len(self._values) <= 1 and self._pending <= self.limit:
            return
        value = np.concatenate(self._values) if self._values else np.zeros(0)
        names = self._rows[0].keys() if self._rows else ()
        rows = {k: np.concatenate([r[k] for r in self._rows]) for k in names}
        value, rows, floor = top_of(value, rows, self.limit)
        self.floor = max(self.floor, floor)
        self._values, self._rows, self._pending = [value], [rows], len(value)

    @property
    def value(self) -> np.ndarray:
        """The values kept."""
        self._compact()
        return self._values[0] if self._values else np.zeros(0)

    @property
    def rows(self) -> dict[str, np.ndarray]:
        """The rows of the values kept, by column."""
        self._compact()
        return self._rows[0] if self._rows else {}

    def complete_above(self, threshold: float) -> bool:
        """Whether every row of the data with a value >= ``threshold`` is in the set."""
        self._compact()
        return threshold > self.floor

    @property
    def top(self) -> float:
        """The largest value (-inf when empty)."""
        value = self.value
        return float(value.max()) if len(value) else -np.inf


def top_of(
    value: np.ndarray, rows: dict[str, np.ndarray], limit: int
) -> tuple[np.ndarray, dict[str, np.ndarray], float]:
    """The ``limit`` largest entries of ``value`` (in their original order), their rows,
    and the floor above which the selection is complete (the largest value left out)."""
    if len(value) <= limit:
        return value, rows, -np.inf
    part = np.argpartition(-value, limit)
    floor = float(value[part[limit:]].max())
    keep = np.sort(part[:limit])
    return value[keep], {k: v[keep] for k, v in rows.items()}, floor
