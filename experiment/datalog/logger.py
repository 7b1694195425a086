"""The data log: a session observer that writes the session folder as the session runs.

- every frame: one journal record (``os.write``, nothing else);
- every event: one events.csv line (``os.write``);
- every trial end: the trial's frames (read back from the journal) appended
  to frames.csv, its row appended to trials.csv with ``fsync``, then
  session.json replaced atomically;
- session start and end: session.json replaced atomically.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from experiment.datalog.csvfiles import EventWriter, append_frames, append_row
from experiment.datalog.folder import SessionPaths
from experiment.datalog.journal import FrameJournal
from experiment.datalog.sessionfile import utc_now, write_json_atomic
from experiment.record import FRAME_COLUMNS, FrameRecord, SessionObserver, trial_columns

#: end_reason values of a trial that did not finish.
UNFINISHED = ("aborted", "crashed")
_TIME = FRAME_COLUMNS.index("time")


class DataLog(SessionObserver):
    """Writes ``paths`` (an existing session folder made by ``create_session_folder``)."""

    def __init__(self, paths: SessionPaths, question_ids: list[str]):
        self.paths = paths
        self.columns = trial_columns(question_ids)
        self.journal = FrameJournal(paths.journal)
        self.events = EventWriter(paths.events_csv)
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

    def event(self, time: float, trial: int, kind: str, detail: str) -> None:
        self.events.write(time, trial, kind, detail)

    def trial_ended(self, row: dict[str, Any]) -> None:
        records = self.journal.read_from(self._offset)
        self._offset = self.journal.offset
        append_frames(self.paths.frames_csv, records)
        append_row(self.paths.trials_csv, [row.get(c) for c in self.columns])
        self.events.sync()
        self._trials_written += 1
        if row.get("end_reason") not in UNFINISHED:
            self.info["trials_completed"] = self.info.get("trials_completed", 0) + 1
        self.info["dropped_frames"] = self.info.get("dropped_frames", 0) + int(
            row.get("dropped_frames") or 0)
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
        self.journal.close()
        self.events.close()
        return (f"data: {self.paths.root} ({self.info.get('trials_completed', 0)} trials "
                f"completed, status {self.info.get('status', 'unknown')})")

    def _save(self) -> None:
        write_json_atomic(self.paths.session_json, self.info)
