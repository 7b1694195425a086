"""A HID stick unplugged and plugged back during a whole headless session, through the real
HID reader on the fake transport (issue #13, item 9): the trial waits, nothing is lost."""

from __future__ import annotations

import dataclasses
import os
import threading
import time

from hid_vectors import T16000M, T16000M_INFO, t16000m_report
from support import headless_session, tiny_protocol

from experiment.datalog.csvfiles import read_rows
from experiment.datalog.journal import HEADER, RECORD_BYTES
from experiment.devices.hid_fake import FakeStick, FakeTransport
from experiment.devices.hid_reader import HidSource, ReaderSettings
from experiment.protocol.strings import Strings
from experiment.record import SessionObserver
from experiment.session.drawing import RecordingScreen
from experiment.session.runner import run_session

FAST = ReaderSettings(read_timeout_ms=10, reconnect_interval_s=0.02, presence_check_s=0.2)


def centred(n: int) -> bytes:
    return t16000m_report(8192, 8192, 128)  # the middle of X, Y (0..16383) and Rz (0..255)


class RealTimeDisplay:
    """The headless display, each flip also taking 1 ms of real time (so the reader thread
    notices an unplug within a few frames)."""

    def __init__(self, inner):
        self.inner = inner
        self.period, self.refresh, self.win = inner.period, inner.refresh, None

    def wait_for_frame(self):
        pass

    def flip(self):
        time.sleep(0.001)
        return self.inner.flip()

    def close(self):
        pass


class Unplugger(SessionObserver):
    """Unplugs the stick at frame 10 of trial 2; plugs it back 0.2 s after the loss is seen."""

    def __init__(self, stick: FakeStick, log):
        self.stick, self.log = stick, log
        self.kinds: list[tuple[int, str]] = []
        self.on_disk_at_loss = None
        self.shown = 0
        self.timers: list[threading.Timer] = []
        self.unplug_at: tuple[int, int] | None = (2, 10)

    def frame(self, record):
        self.shown += 1
        if self.unplug_at == (record.trial, record.frame):
            self.stick.unplug()

    def event(self, t, trial, kind, detail):
        self.kinds.append((trial, kind))
        if kind == "device_lost":
            size = os.path.getsize(self.log.paths.journal)
            self.on_disk_at_loss = ((size - len(HEADER)) // RECORD_BYTES, self.shown)
            self.timers.append(threading.Timer(0.2, self.stick.replug))
            self.timers[-1].start()


def hid_session(tmp_path, protocol, screen=None):
    stick = FakeStick(T16000M_INFO, T16000M, centred, rate_hz=250.0)
    spec, io, paths, log = headless_session(tmp_path, protocol=protocol)
    io.source.stop()  # the simulated stick: replaced by the HID reader
    source = HidSource(FakeTransport([stick]), T16000M_INFO, clock=io.clock, settings=FAST)
    source.start()
    unplug = Unplugger(stick, log)
    if screen is not None:
        unplug.unplug_at = None  # the screen unplugs it
    io = dataclasses.replace(
        io,
        source=source,
        display=RealTimeDisplay(io.display),
        **({"screen": screen} if screen else {}),
    )
    spec = dataclasses.replace(spec, observers=(*spec.observers, unplug))
    return spec, io, paths, log, stick, unplug


def test_unplugged_stick_pauses_the_trial_and_the_session_completes(tmp_path):
    spec, io, paths, log, stick, unplug = hid_session(tmp_path, tiny_protocol())
    try:
        assert run_session(spec, io) == "complete"
    finally:
        io.source.stop()
        log.close()
        for t in unplug.timers:
            t.cancel()
    assert [k for k in unplug.kinds if k[1].startswith("device")] == [
        (2, "device_lost"),
        (2, "device_found"),
    ]
    shown, on_disk = unplug.on_disk_at_loss[1], unplug.on_disk_at_loss[0]
    assert on_disk == shown  # every frame shown before the loss was written
    rows = read_rows(paths.trials_csv)[1]
    assert [(r["trial"], r["end_reason"]) for r in rows] == [
        ("1", "time"),
        ("2", "time"),
        ("3", "time"),
    ]
    frames = read_rows(paths.frames_csv)[1]
    for trial in ("1", "2", "3"):
        row = next(r for r in rows if r["trial"] == trial)
        assert sum(1 for f in frames if f["trial"] == trial) == int(row["n_frames"])
    assert stick.opens >= 2  # the reader opened the stick again after the replug


class CountdownScreen(RecordingScreen):
    """A recording screen that unplugs the stick the first time the countdown is shown."""

    def __init__(self, countdown_text: str):
        super().__init__()
        self.countdown_text = countdown_text
        self.stick: FakeStick | None = None

    def message(self, text, hint=None):
        if self.stick is not None and self.stick.plugged and text == self.countdown_text:
            self.stick.unplug()
            self.stick = None  # once
        super().message(text, hint)


def test_stick_lost_during_the_countdown_is_noticed_there(tmp_path):
    protocol = tiny_protocol(countdown=1.0)
    screen = CountdownScreen(Strings().countdown.format(seconds=1))  # 1 s: shows "1"
    spec, io, paths, log, stick, unplug = hid_session(tmp_path, protocol, screen=screen)
    screen.stick = stick
    try:
        assert run_session(spec, io) == "complete"
    finally:
        io.source.stop()
        log.close()
        for t in unplug.timers:
            t.cancel()
    kinds = [k for _, k in unplug.kinds]
    assert "device_lost" in kinds
    # noticed on the countdown, before the first exploration began (today: at frame 0)
    assert kinds.index("device_lost") < kinds.index("trial_start")
