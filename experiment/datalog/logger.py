"""The data log: a session observer that writes the session folder as the session runs.

- every frame: one journal record (written in small batches, see the journal);
- every event: the waiting frames written first (events mark exploration end,
  pauses, a lost stick and every blocking screen), then one events.csv line;
- in between, a flusher thread writes frames that waited more than 0.05 s;
- every trial end: the trial's frames (read back from the journal) appended
  to frames.csv, its row appended to trials.csv with ``fsync``, then
  session.json replaced atomically;
- session start and end: session.json replaced atomically.
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np

from experiment.datalog.csvfiles import EventWriter, append_frames, append_row
from experiment.datalog.flusher import JournalFlusher
from experiment.datalog.folder import SessionPaths
from experiment.datalog.journal import FrameJournal
from experiment.datalog.lock import SessionLock
from experiment.datalog.sessionfile import utc_now, write_json_atomic
from experiment.record import FRAME_COLUMNS, FrameRecord, SessionObserver, trial_columns

#: end_reason values of a trial that did not finish.
UNFINISHED = ("aborted", "crashed")
_TIME = FRAME_COLUMNS.index("time")


class DataLog(SessionObserver):
    """Writes ``paths`` (an existing session folder made by ``create_session_folder``)."""

    def __init__(self, paths: SessionPaths, question_ids: list[str], labels: tuple[str, ...] = ()):
        self.paths = paths
        self.columns = trial_columns(question_ids, labels)
        # one writer per folder, held until close(); UsageError names the holder
        self.lock = SessionLock.acquire(paths.root, "running this session")
        try:
            self.journal = FrameJournal(paths.journal)
            self.events = EventWriter(paths.events_csv)
            self.flusher = JournalFlusher(self.journal)
        except BaseException:
            self.lock.release()
            raise
        self.info: dict[str, Any] = {}
        self._offset = self.journal.offset
        self._trials_written = 0
        self._rates: list[float] = []  # each trial's median frame rate (frames/s)

    def session_started(self, info: dict[str, Any]) -> None:
        self.info = dict(info)
        self.info["status"] = "running"
        self.info.setdefault("start", utc_now())
        self.info.setdefault("trials_completed", 0)
        self.info.setdefault("dropped_frames", 0)
        self._save()

    def trial_started(self, trial: Any, profile_name: str) -> None:
        self._offset = self.journal.offset

    def frame(self, record: FrameRecord) -> None:
        self.journal.append(record)

    #: the record goes to the journal's buffer at once: nothing of it is kept
    keeps_frames = False

    def frame_row(self) -> np.ndarray:
        """The journal's next row: the frame loop packs the record into it (no copy)."""
        return self.journal.row()

    def event(self, time: float, trial: int, kind: str, detail: str) -> None:
        self.journal.flush()  # before a pause, a question, a lost stick: frames on disk first
        self.events.write(time, trial, kind, detail)

    def question_onset(self, trial: Any, question_id: str) -> None:
        self.journal.flush()

    def trial_ended(self, row: dict[str, Any]) -> None:
        with deferred_signals():  # frames, row and session.json together, or none of them
            self._write_trial(row)

    def _write_trial(self, row: dict[str, Any]) -> None:
        records = self.journal.read_from(self._offset)
        self._offset = self.journal.offset
        append_frames(self.paths.frames_csv, records)
        append_row(self.paths.trials_csv, [row.get(c) for c in self.columns])
        self.events.sync()
        self._trials_written += 1
        if row.get("end_reason") not in UNFINISHED:
            self.info["trials_completed"] = self.info.get("trials_completed", 0) + 1
        self.info["dropped_frames"] = self.info.get("dropped_frames", 0) + int(
            row.get("dropped_frames") or 0
        )
        self._measured_rate(records)
        self._save()

    def _measured_rate(self, records: np.ndarray) -> None:
        """session.json's ``measured_rate``: the median over trials of each one's median."""
        gaps = np.diff(records[:, _TIME]) if len(records) > 1 else np.empty(0)
        if gaps.size and float(np.median(gaps)) > 0:
            self._rates.append(1.0 / float(np.median(gaps)))
            self.info["measured_rate"] = round(float(np.median(self._rates)), 3)

    def session_ended(self, status: str) -> None:
        self.info["status"] = status
        self.info["end"] = utc_now()
        self.journal.sync()
        self.events.sync()
        self._save()

    def close(self) -> str | None:
        try:
            self.flusher.stop()
            self.journal.close()
            self.events.close()
        finally:
            self.lock.release()
        return (
            f"data: {self.paths.root} ({self.info.get('trials_completed', 0)} trials "
            f"completed, status {self.info.get('status', 'unknown')})"
        )

    def _save(self) -> None:
        write_json_atomic(self.paths.session_json, self.info)


#: Signals that end a session (SIGTERM becomes KeyboardInterrupt in ``padlab run``).
DEFERRED = (signal.SIGTERM, signal.SIGINT, signal.SIGHUP)


@contextmanager
def deferred_signals() -> Iterator[None]:
    """Hold SIGTERM, SIGINT and SIGHUP back while the block runs; they act right after.

    A trial end appends frames.csv, then trials.csv, then replaces session.json: a signal
    in between would leave frames without their row. The signals' handlers are swapped for
    a recorder (masking would not do: the kernel hands a process signal to another thread,
    such as the journal flusher) and the recorded signals are raised again afterwards.
    SIGKILL cannot be held: ``padlab recover`` is for that.
    """
    if threading.current_thread() is not threading.main_thread():
        yield  # only the main thread can set handlers; signals act there anyway
        return
    caught: list[int] = []
    previous = {}
    for sig in DEFERRED:
        handler = signal.getsignal(sig)
        if handler is not None:  # None: a handler set outside Python, left alone
            previous[sig] = signal.signal(sig, lambda signum, frame: caught.append(signum))
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
        for signum in caught:
            signal.raise_signal(signum)
