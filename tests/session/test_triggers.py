"""Hardware triggers (#14 item 4): the code table, sent on the flip, logged in events.csv."""

from __future__ import annotations

import time
from dataclasses import replace
from pathlib import Path

import pytest
from support import headless_session

from experiment.cli import main
from experiment.datalog.csvfiles import read_rows
from experiment.protocol.triggers import DEFAULT_CODES, TriggerSettings
from experiment.session.display import HeadlessDisplay
from experiment.session.runner import run_session
from experiment.triggers import FakeOutput, ParallelOutput, SerialOutput, TriggerObserver

TINY = Path(__file__).parent / "data" / "tiny.yaml"


class FlipHooks(HeadlessDisplay):
    """A headless display that runs ``call_on_flip`` callbacks right after each flip."""

    def __init__(self, clock):
        super().__init__(clock)
        self.pending: list = []

    def call_on_flip(self, fn) -> None:
        self.pending.append(fn)

    def flip(self) -> float:
        t = super().flip()
        pending, self.pending = self.pending, []
        for fn in pending:
            fn()
        return t


def test_codes_go_out_on_the_flip_that_shows_the_event(tmp_path):
    spec, io, paths, log = headless_session(tmp_path)
    display = FlipHooks(io.clock)
    output = FakeOutput()
    trigger = TriggerObserver(output, DEFAULT_CODES, display.call_on_flip, io.clock, log.event)
    io = replace(io, display=display)
    spec = replace(spec, observers=(*spec.observers, trigger))
    assert run_session(spec, io) == "complete"
    assert trigger.close() == "triggers: 23 code(s) sent (fake)"  # counted below
    log.close()
    events = read_rows(paths.events_csv)[1]
    sent = [
        (float(e["time"]), int(e["trial"]), e["detail"]) for e in events if e["kind"] == "trigger"
    ]
    first_frames = {
        int(r["trial"]): float(r["time"])
        for r in read_rows(paths.frames_csv)[1]
        if r["frame"] == "0"
    }
    starts = [(t, trial) for t, trial, d in sent if d == "10 trial_start"]
    # the trial_start code goes out on the flip of the trial's first exploration frame
    assert [(t, trial) for t, trial in starts] == [(first_frames[k], k) for k in (1, 2, 3)]
    codes = [d.split()[0] for _, _, d in sent]
    assert [c for _, c in output.sent] == [int(c) for c in codes]
    # session start + 3 x (trial start, exploration end, 2 x (onset, answer), trial end)
    # + session end
    assert codes[0] == "1" and codes[-1] == "2"
    assert len(codes) == 1 + 3 * (1 + 1 + 2 * 2 + 1) + 1 == 23


def test_events_without_a_code_send_nothing_and_session_end_goes_at_once():
    output, queued = FakeOutput(), []
    obs = TriggerObserver(output, {"trial_start": 7, "session_end": 9}, queued.append, lambda: 1.5)
    obs.event(1.0, 1, "key", "space")
    obs.event(1.0, 1, "trial_start", "{}")
    assert output.sent == [] and len(queued) == 1
    queued[0]()
    obs.event(2.0, 0, "session_end", "complete")
    assert [c for _, c in output.sent] == [7, 9]


class FakePort:
    def __init__(self):
        self.data: list[tuple[float, int]] = []

    def setData(self, value: int) -> None:  # noqa: N802 - psychopy.parallel's name
        self.data.append((time.perf_counter(), value))


def test_a_parallel_code_stays_on_the_pins_for_the_pulse():
    port = FakePort()
    out = ParallelOutput(0x378, pulse_ms=20, port=port)
    out.send(10)
    time.sleep(0.1)
    (t_on, on), (t_off, off) = port.data
    assert (on, off) == (10, 0)
    assert 0.015 <= t_off - t_on <= 0.09  # 20 ms pulse; a timer thread on a busy machine
    out.close()


def test_a_serial_code_is_one_byte():
    class Link:
        written = b""

        def write(self, data: bytes) -> None:
            Link.written += data

        def close(self) -> None:
            pass

    out = SerialOutput("/dev/null", 115200, link=Link())
    out.send(10)
    out.send(255)
    assert Link.written == b"\x0a\xff"


@pytest.mark.parametrize(
    ("section", "message"),
    [
        ("{backend: serial}", "triggers: a serial backend needs port"),
        (
            "{backend: fake, codes: {trial_strat: 3}}",
            "no event 'trial_strat' sends a trigger (did you mean 'trial_start'?)",
        ),
        ("{backend: fake, codes: {trial_start: 300}}", "triggers.codes.trial_start: expected"),
        ("{backend: usb}", "triggers.backend: expected one of parallel, serial, lsl, fake"),
    ],
)
def test_bad_trigger_sections_are_reported(tmp_path, capsys, section, message):
    path = tmp_path / "p.yaml"
    path.write_text(
        f"name: p\nblocks:\n  - {{name: main, profiles: [fast]}}\ntriggers: {section}\n"
    )
    assert main(["validate", str(path)]) == 2
    assert message in capsys.readouterr().err


def test_padlab_triggers_test_sends_the_table(tmp_path, capsys):
    path = tmp_path / "p.yaml"
    path.write_text(
        "name: p\nblocks:\n  - {name: main, profiles: [fast]}\n"
        "triggers: {backend: parallel, codes: {trial_start: 10, answer: 21}}\n"
    )
    assert main(["triggers", "test", str(path), "--backend", "fake", "--gap", "0"]) == 0
    assert capsys.readouterr().out == (
        "triggers: 2 code(s) through fake\n  sent  10  trial_start\n  sent  21  answer\n"
    )
    bare = tmp_path / "q.yaml"
    bare.write_text("name: q\nblocks:\n  - {name: main, profiles: [fast]}\n")
    assert main(["triggers", "test", str(bare)]) == 2
    assert "the protocol has no triggers: section" in capsys.readouterr().err


def test_padlab_run_logs_the_triggers_with_their_flip_times(virtual_display, tmp_path):
    protocol = tmp_path / "tiny.yaml"
    protocol.write_text(TINY.read_text() + "triggers: {backend: fake}\n")
    (tmp_path / "testface.yaml").write_text((TINY.parent / "testface.yaml").read_text())
    data = tmp_path / "data"
    assert (
        main(
            [
                "run",
                str(protocol),
                "--participant",
                "2",
                "--renderer",
                "none",
                "--fast-forward",
                "--data",
                str(data),
            ]
        )
        == 0
    )
    root = data / "tiny" / "sub-2" / "ses-1"
    events = read_rows(root / "events.csv")[1]
    starts = [float(e["time"]) for e in events if e["detail"] == "10 trial_start"]
    first = [float(r["time"]) for r in read_rows(root / "frames.csv")[1] if r["frame"] == "0"]
    assert len(starts) == 4
    # sent right after the first frame's flip: within a millisecond of its logged time
    assert all(0 <= s - f < 1e-3 for s, f in zip(starts, first, strict=True))
    assert TriggerSettings().codes == DEFAULT_CODES
