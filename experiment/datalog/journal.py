"""The frame journal: fixed-size binary records appended with ``os.write``.

File layout: a 16-byte header (``b"PADJRNL1"``, then the number of float64
fields per record as little-endian uint32, then 4 reserved bytes) followed by
records of :data:`N_FIELDS` little-endian float64 values in
:data:`~experiment.record.FRAME_COLUMNS` order (integers are stored
exactly as floats). Records are gathered in a small preallocated buffer and
written with one ``os.write`` as soon as :data:`BATCH` records or
:data:`MAX_DELAY` seconds of frames are waiting (whichever comes first); when
no frame comes (exploration ended, a pause, a lost stick, a blocking screen)
the data log flushes on the event and its flusher thread writes whatever waits
longer than :data:`FLUSH_AGE` (wall clock), so when the process dies the kernel
holds every frame but at most the last ``MAX_DELAY`` seconds; a torn record at
the end (power loss) is ignored on reading.

The journal is append-only, also across ``--resume``: a trial that was
restarted appears twice, and :func:`last_attempts` keeps its last attempt.
"""

from __future__ import annotations

import os
import struct
import threading
import time
from pathlib import Path

import numpy as np

from experiment.record import FRAME_COLUMNS, FrameRecord

MAGIC = b"PADJRNL1"
N_FIELDS = len(FRAME_COLUMNS)
RECORD_BYTES = 8 * N_FIELDS
HEADER = MAGIC + struct.pack("<II", N_FIELDS, 0)
_SCALARS = 12  # trial .. dominance
#: At most this many records wait in memory before they are written ...
BATCH = 8
#: ... and at most this many seconds of frames (session clock).
MAX_DELAY = 0.1
#: The flusher thread writes records that waited this long (seconds, wall clock) ...
FLUSH_AGE = 0.05
#: ... looking this often, so a record is written at most FLUSH_AGE + FLUSH_PERIOD after it came.
FLUSH_PERIOD = 0.025
_N, _T, _C, _LIFE = 12, 20, 28, 36


class JournalError(Exception):
    """A journal file that is not a PADlab frame journal."""


class FrameJournal:
    """Appends one record per frame; ``offset`` is the journal's size in bytes once flushed."""

    def __init__(self, path: Path):
        self.path = Path(path)
        self._fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
        size = os.fstat(self._fd).st_size
        if size == 0:
            os.write(self._fd, HEADER)
            size = len(HEADER)
        else:
            _check_header(self.path)
            torn = (size - len(HEADER)) % RECORD_BYTES
            if torn:  # a partial record from a crash: drop it before appending
                size -= torn
                os.truncate(self.path, size)
        self.offset = size
        self._pending = np.zeros((BATCH, N_FIELDS), dtype="<f8")
        self._n = 0
        self._first = 0.0
        self._first_wall = 0.0  # time.monotonic() when the oldest waiting record came
        self._mutex = threading.Lock()  # append/flush from the frame loop and the flusher
        self._rows = list(self._pending)  # a view of each row, made once (row())
        self.in_place = 0  # records appended without a copy (packed into row())

    def append(self, r: FrameRecord) -> None:
        """Add one frame; written when the batch is full or ``MAX_DELAY`` has passed."""
        with self._mutex:
            self._append(r)

    def row(self) -> np.ndarray:
        """The next record's row of the waiting batch, to pack a frame straight into.

        A record built on it (``pack_frame(..., out=row)``) is appended without a
        copy, unless the batch was written in between (the flusher thread: then it
        is copied). The row is reused once the batch is written: only for records
        that no observer keeps (:func:`experiment.record.keeps_frames`).
        """
        return self._rows[self._n]

    def _append(self, r: FrameRecord) -> None:
        if r.packed is self._rows[self._n]:
            self.in_place += 1  # packed in place: nothing to copy
        elif r.packed is not None:
            self._pending[self._n] = r.packed
        else:
            row = self._pending[self._n]
            row[:_SCALARS] = (
                r.trial,
                r.frame,
                r.time,
                r.dt,
                r.input_time,
                r.x,
                r.y,
                r.z,
                r.buttons,
                r.pleasure,
                r.arousal,
                r.dominance,
            )
            row[_N:_T] = r.n
            row[_T:_C] = r.target
            row[_C:_LIFE] = r.c
            row[_LIFE:] = r.life
        if self._n == 0:
            self._first = r.time
            self._first_wall = time.monotonic()
        self._n += 1
        self.offset += RECORD_BYTES
        if self._n == BATCH or r.time - self._first >= MAX_DELAY:
            self._flush()

    def flush(self) -> None:
        """Write the waiting records (one ``os.write``)."""
        with self._mutex:
            self._flush()

    def flush_older(self, age: float) -> bool:
        """Write the waiting records if the oldest came ``age`` seconds ago (wall clock) or more.

        Returns whether anything was written (the data log's flusher thread calls this).
        """
        with self._mutex:
            if self._n and self._fd >= 0 and time.monotonic() - self._first_wall >= age:
                self._flush()
                return True
        return False

    @property
    def waiting(self) -> int:
        """Records appended but not yet written."""
        return self._n

    def _flush(self) -> None:
        if self._n and self._fd >= 0:
            data = memoryview(self._pending[: self._n].data).cast("B")
            while data:
                data = data[os.write(self._fd, data) :]
            self._n = 0

    def read_from(self, offset: int) -> np.ndarray:
        """The records appended since byte ``offset`` as an (n, N_FIELDS) array."""
        self.flush()
        return _records(self.path, offset)

    def sync(self) -> None:
        self.flush()
        os.fsync(self._fd)

    def close(self) -> None:
        with self._mutex:
            if self._fd >= 0:
                self._flush()
                os.fsync(self._fd)
                os.close(self._fd)
                self._fd = -1


#: Records of journals written before the agent-life columns (PADlab 0.1): the same
#: fields without the last four. They are read (life = 0, the static face they showed)
#: but not appended to.
LEGACY_FIELDS = N_FIELDS - 4


def _check_header(path: Path, legacy: bool = False) -> int:
    """The journal's fields per record (``legacy`` accepts :data:`LEGACY_FIELDS` too)."""
    with open(path, "rb") as fh:
        head = fh.read(len(HEADER))
    if head[:8] != MAGIC:
        raise JournalError(f"{path}: not a PADlab frame journal (bad magic)")
    (n_fields,) = struct.unpack("<I", head[8:12])
    if n_fields == N_FIELDS or (legacy and n_fields == LEGACY_FIELDS):
        return n_fields
    raise JournalError(
        f"{path}: journal has {n_fields} fields per record, expected {N_FIELDS}"
        + (
            " (a journal of PADlab 0.1 can be recovered, not resumed)"
            if n_fields == LEGACY_FIELDS
            else ""
        )
    )


def _records(path: Path, offset: int, n_fields: int = N_FIELDS) -> np.ndarray:
    offset = max(offset, len(HEADER))
    with open(path, "rb") as fh:
        fh.seek(offset)
        data = fh.read()
    size = 8 * n_fields
    whole = len(data) - len(data) % size
    records = np.frombuffer(data[:whole], dtype="<f8").reshape(-1, n_fields)
    if n_fields == N_FIELDS:
        return records.copy()
    out = np.zeros((len(records), N_FIELDS))
    out[:, :n_fields] = records
    return out


def read_journal(path: Path) -> np.ndarray:
    """Every whole record of a journal file as an (n, N_FIELDS) float64 array.

    A journal of PADlab 0.1 (no agent-life fields) reads with those fields at 0.
    """
    n_fields = _check_header(Path(path), legacy=True)
    return _records(Path(path), len(HEADER), n_fields)


def last_attempts(records: np.ndarray) -> dict[int, np.ndarray]:
    """Split records into attempts (a new one starts at ``frame == 0``); keep each trial's last."""
    out: dict[int, np.ndarray] = {}
    if len(records) == 0:
        return out
    starts = np.flatnonzero(
        (records[:, 1] == 0) | (np.r_[np.nan, records[:-1, 0]] != records[:, 0])
    )
    bounds = np.r_[starts, len(records)]
    for a, b in zip(bounds[:-1], bounds[1:], strict=True):
        out[int(records[a, 0])] = records[a:b]
    return out
