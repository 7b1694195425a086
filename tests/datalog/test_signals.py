"""A SIGTERM between the frames.csv and trials.csv appends of a trial end (issue #13, item 9):
the signal waits until the trial's frames, row and session.json are all written."""

from __future__ import annotations

import os
import signal

import pytest
from support import headless_session

from experiment.datalog import logger
from experiment.datalog.csvfiles import read_rows
from experiment.session.runner import run_session


def _sigterm(signum, frame):  # what `padlab run` installs (experiment.app.run)
    raise KeyboardInterrupt("terminated (SIGTERM)")


def test_sigterm_between_the_appends_leaves_no_frames_without_a_row(tmp_path, monkeypatch):
    original = logger.append_frames
    calls = []

    def append_then_terminated(path, records):
        original(path, records)
        calls.append(len(records))
        if len(calls) == 2:  # trial 2: frames appended, its row not yet
            os.kill(os.getpid(), signal.SIGTERM)

    monkeypatch.setattr(logger, "append_frames", append_then_terminated)
    old = signal.signal(signal.SIGTERM, _sigterm)
    spec, io, paths, log = headless_session(tmp_path)
    try:
        with pytest.raises(KeyboardInterrupt, match="SIGTERM"):
            run_session(spec, io)
    finally:
        signal.signal(signal.SIGTERM, old)
        log.close()
    rows = read_rows(paths.trials_csv)[1]
    framed = {r["trial"] for r in read_rows(paths.frames_csv)[1]}
    assert [r["trial"] for r in rows] == ["1", "2"]  # before the fix: only "1"
    assert framed == {"1", "2"}


def test_signals_are_delivered_after_the_block():
    seen = []
    old = signal.signal(signal.SIGHUP, lambda *a: seen.append("hup"))
    try:
        with logger.deferred_signals():
            os.kill(os.getpid(), signal.SIGHUP)
            inside = list(seen)
        assert inside == [] and seen == ["hup"]
    finally:
        signal.signal(signal.SIGHUP, old)
