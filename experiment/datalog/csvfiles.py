"""The session's CSV files: frames.csv, trials.csv and events.csv.

All three are append-only. ``frames.csv`` gets a finished trial's frames in
one write; ``trials.csv`` gets the trial's row, then ``fsync``; ``events.csv``
gets one ``os.write`` per event (events happen inside the frame loop, so they
are not fsynced one by one; the next trial end syncs them).
"""

from __future__ import annotations

import csv
import io
import math
import os
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from experiment.record import EVENT_COLUMNS, FRAME_COLUMNS

#: Columns of frames.csv written as integers; the rest as ``%.10g`` floats.
INT_FRAME_COLUMNS = frozenset({"trial", "frame", "buttons"})
_FRAME_FMT = ",".join("%d" if c in INT_FRAME_COLUMNS else "%.10g" for c in FRAME_COLUMNS)


def format_value(value: Any) -> str:
    """One CSV cell: '' for None/NaN, ints as ints, floats as ``%.10g``, bools as 0/1."""
    if value is None:
        return ""
    if isinstance(value, bool | np.bool_):
        return "1" if value else "0"
    if isinstance(value, int | np.integer):
        return str(int(value))
    if isinstance(value, float | np.floating):
        return "" if math.isnan(value) else f"{value:.10g}"
    return str(value)


def csv_line(values: Iterable[Any]) -> str:
    """A CSV line (with ``\\n``) for these values, quoted where needed."""
    out = io.StringIO()
    csv.writer(out, lineterminator="\n").writerow([format_value(v) for v in values])
    return out.getvalue()


def _append(path: Path, text: str, sync: bool) -> None:
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
    try:
        data = text.encode("utf-8")
        while data:
            data = data[os.write(fd, data) :]
        if sync:
            os.fsync(fd)
    finally:
        os.close(fd)


def create_csv(path: Path, columns: Sequence[str]) -> None:
    """Create ``path`` with only its header line (fails if it exists)."""
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
    try:
        os.write(fd, csv_line(columns).encode("utf-8"))
        os.fsync(fd)
    finally:
        os.close(fd)


def frames_text(records: np.ndarray) -> str:
    """frames.csv lines (no header) for journal records (n, len(FRAME_COLUMNS))."""
    if len(records) == 0:
        return ""
    out = io.StringIO()
    np.savetxt(out, records, fmt=_FRAME_FMT, delimiter=",", newline="\n")
    return out.getvalue()


def append_frames(path: Path, records: np.ndarray) -> None:
    """Append a trial's frames to frames.csv and fsync."""
    _append(path, frames_text(records), sync=True)


def append_row(path: Path, values: Sequence[Any]) -> None:
    """Append one row (trials.csv) and fsync."""
    _append(path, csv_line(values), sync=True)


class EventWriter:
    """events.csv, kept open; one ``os.write`` per event."""

    def __init__(self, path: Path):
        if not Path(path).exists():
            create_csv(path, EVENT_COLUMNS)
        self._fd = os.open(path, os.O_WRONLY | os.O_APPEND)

    def write(self, time: float, trial: int, kind: str, detail: str) -> None:
        os.write(self._fd, csv_line((time, trial, kind, detail)).encode("utf-8"))

    def sync(self) -> None:
        os.fsync(self._fd)

    def close(self) -> None:
        if self._fd >= 0:
            os.fsync(self._fd)
            os.close(self._fd)
            self._fd = -1


def read_rows(path: Path) -> tuple[list[str], list[dict[str, str]]]:
    """Header and whole rows of a CSV file; a torn last line (no newline) is dropped."""
    text = Path(path).read_text(encoding="utf-8")
    if text and not text.endswith("\n"):
        text = text[: text.rfind("\n") + 1]
    reader = csv.reader(io.StringIO(text))
    rows = list(reader)
    if not rows:
        return [], []
    header = rows[0]
    return header, [dict(zip(header, r, strict=False)) for r in rows[1:] if len(r) == len(header)]
