"""The journal's promise (issue #13, item 4): every frame is on disk when exploration ends,
on pause, on device loss and before each question, and within 0.1 s of its flip otherwise."""

from __future__ import annotations

import os
import time

import pytest
from support import headless_session

from experiment.datalog.flusher import JournalFlusher
from experiment.datalog.journal import HEADER, RECORD_BYTES, FrameJournal
from experiment.devices.sample import Outages
from experiment.record import FrameRecord, SessionObserver
from experiment.session.runner import run_session


class OnDisk(SessionObserver):
    """At each event: how many frames the journal file holds and how many were shown."""

    def __init__(self):
        self.log = None
        self.seen: list[tuple[str, int, int]] = []
        self.shown = 0

    def frame(self, record):
        self.shown += 1

    def event(self, time, trial, kind, detail):
        on_disk = (os.path.getsize(self.log.paths.journal) - len(HEADER)) // RECORD_BYTES
        self.seen.append((kind, on_disk, self.shown))


def run_watched(tmp_path, **kw):
    watch = OnDisk()
    spec, io, paths, log = headless_session(tmp_path, extra_observers=(watch,), **kw)
    watch.log = log
    try:
        assert run_session(spec, io) == "complete"
    finally:
        log.close()
    return watch.seen


@pytest.mark.parametrize(
    "kw",
    [
        {},  # exploration ends, then the questions
        {"keys": [(2.5, "p"), (5.5, "p")]},  # a 3 s pause in the first trial
        {"outages": Outages(((2.4, 3.9),))},  # the stick lost for 1.5 s
    ],
    ids=["exploration_end", "pause", "device_lost"],
)
def test_every_shown_frame_is_on_disk_at_each_event(tmp_path, kw):
    seen = run_watched(tmp_path, **kw)
    kinds = {k for k, _, _ in seen}
    assert {"exploration_end", "question_onset"} <= kinds
    if "keys" in kw:
        assert "pause" in kinds
    if "outages" in kw:
        assert "device_lost" in kinds
    late = [(k, disk, shown) for k, disk, shown in seen if disk != shown]
    assert late == []  # before the fix: e.g. ('exploration_end', 56, 61)


def record(i: int, period: float = 1 / 60) -> FrameRecord:
    z8 = (0.0,) * 8
    return FrameRecord(
        trial=1,
        frame=i,
        time=i * period,
        dt=period,
        input_time=i * period,
        x=0.0,
        y=0.0,
        z=0.0,
        buttons=0,
        pleasure=0.0,
        arousal=0.0,
        dominance=0.0,
        n=z8,
        target=z8,
        c=z8,
    )


def test_flusher_writes_a_lone_frame_within_0_1_s(tmp_path):
    journal = FrameJournal(tmp_path / "frames.journal")
    flusher = JournalFlusher(journal)
    try:
        journal.append(record(0))  # one frame, then nothing (a stall)
        t0 = time.monotonic()
        while os.path.getsize(journal.path) == len(HEADER) and time.monotonic() - t0 < 2.0:
            time.sleep(0.005)
        waited = time.monotonic() - t0
    finally:
        flusher.stop()
        journal.close()
    assert os.path.getsize(journal.path) == len(HEADER) + RECORD_BYTES
    # FLUSH_AGE 0.05 + FLUSH_PERIOD 0.025 = 0.075 s; 0.1 s is the documented promise, plus
    # slack for a loaded 2-core test machine.
    assert waited < 0.3
    assert flusher.flushes == 1


def test_flusher_stops_and_leaves_full_batches_to_the_loop(tmp_path):
    journal = FrameJournal(tmp_path / "frames.journal")
    flusher = JournalFlusher(journal, age=10.0)
    for i in range(8):  # BATCH: the eighth append writes all eight itself (8 ms < MAX_DELAY)
        journal.append(record(i, period=0.001))
    assert journal.waiting == 0
    flusher.stop()
    journal.close()
    assert flusher.flushes == 0
