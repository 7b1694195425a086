"""padlab timing: the report's arithmetic and verdict, and one short run in a window."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from experiment.app.timingreport import TimingRun, dropped, report, summary
from experiment.cli import main

TINY = Path(__file__).parent / "data" / "tiny.yaml"
P = 1 / 60


def test_summary_in_milliseconds():
    s = summary([0.001, 0.002, 0.003])
    assert (s["n"], s["median_ms"], s["min_ms"], s["max_ms"]) == (3, 2.0, 1.0, 3.0)
    assert summary([]) == {"n": 0, "median_ms": None}


def test_dropped_counts_the_refreshes_between_flips():
    # on time, one missed (2 periods), two missed (3 periods), 1.4 periods rounds to on time
    assert dropped([P, 2 * P, 3 * P, 1.4 * P], P) == 3


def _run(loop: list[float], latency: float) -> TimingRun:
    n = len(loop) + 1
    return TimingRun(
        P,
        bare_intervals=[P] * 10,
        loop_intervals=loop,
        draw=[0.002] * n,
        latency=[latency] * n,
        cpu=[0.0005] * n,
        leads=[0.003] * n,
        hid_note="no stick",
    )


def test_verdict_passes_a_steady_loop_and_fails_a_dropping_one():
    good = report(_run([P] * 200, 0.004), {"machine": "m"})
    assert good["verdict"]["pass"] is True
    assert good["dropped_frames"] == {
        "refreshes_missed": 0,
        "frames": 200,
        "frames_late": 0,
        "fraction": 0.0,
    }
    assert good["verdict"]["lines"][-1] == "info: no stick"
    bad = report(_run([P] * 190 + [2 * P] * 5 + [3 * P] * 5, 0.004), {})
    assert bad["verdict"]["pass"] is False  # 10 of 200 frames late: 5 % > 1 %
    assert bad["verdict"]["lines"][0] == (
        "FAIL: 10 of 200 frames late (5.0%; at most 1%), 15 refreshes missed"
    )
    slow = report(_run([P] * 200, 0.020), {})  # input -> flip over a frame period
    assert slow["verdict"]["pass"] is False


def test_timing_command_writes_json_and_figure(virtual_display, tmp_path, capsys):
    code = main(
        [
            "timing",
            "--protocol",
            str(TINY),
            "--seconds",
            "1.5",
            "--out",
            str(tmp_path),
            "--windowed",
            "--size",
            "160x120",
        ]
    )
    out = capsys.readouterr().out
    assert code in (0, 1)  # the verdict depends on the machine; the files do not
    assert "padlab timing: PASS" in out or "padlab timing: FAIL" in out
    rep = json.loads((tmp_path / "timing.json").read_text())
    assert rep["window"] == [160, 120] and rep["protocol"] == "tiny"
    # counts depend on the machine's speed (a loaded 2-core box draws a few faces in 1.5 s)
    assert rep["flip_intervals_loop"]["n"] > 5 and rep["face_draw_cost"]["n"] >= 1
    assert rep["hid_note"] == "the protocol's input is 'simulated': no HID polling measured"
    assert (tmp_path / "flip_intervals.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_timing_seconds_are_checked(capsys):
    assert main(["timing", "--seconds", "0", "--out", "x"]) == 2
    assert "--seconds must be in [1, 3600], found 0" in capsys.readouterr().err


@pytest.mark.parametrize("size", ["10x10", "big"])
def test_timing_size_is_checked(capsys, size):
    with pytest.raises(SystemExit, match="2"):  # argparse's usage error: exit 2
        main(["timing", "--size", size, "--out", "x"])
    assert "--size" in capsys.readouterr().err


class FakeStick:
    """Reports a new sample every 4 ms of the clock it is given."""

    def __init__(self, clock):
        self.clock = clock

    def start(self):
        pass

    def stop(self):
        pass

    def latest(self):
        from types import SimpleNamespace

        return SimpleNamespace(time=int(self.clock() / 0.004) * 0.004)


def test_hid_polling_interval_from_the_stick_s_reports(monkeypatch):
    from dataclasses import replace

    from experiment.app import timing
    from experiment.devices import factory
    from experiment.protocol import load_protocol
    from experiment.session.clock import SessionClock

    protocol = load_protocol(TINY)
    protocol = replace(protocol, input=replace(protocol.input, source="hid"))
    monkeypatch.setattr(factory, "open_source", lambda spec, clock, window: FakeStick(clock))
    run = TimingRun(P)
    timing._hid(protocol, SessionClock(), None, run)
    assert run.hid_intervals and len(run.hid_intervals) > 50  # ~250 reports in 1 s
    # the intervals are whole multiples of the 4 ms the fake stick reports at (a busy
    # machine's polling loop may miss some), most of them one
    steps = [v / 0.004 for v in run.hid_intervals]
    assert max(abs(s - round(s)) for s in steps) < 1e-6
    assert sorted(steps)[len(steps) // 2] == pytest.approx(1.0, abs=1e-6)
