"""Whole sessions without a window: fake clock, recording screen, simulated participant."""

from __future__ import annotations

import json

import numpy as np
import pytest
from support import headless_session, tiny_protocol

from experiment.datalog.csvfiles import read_rows
from experiment.datalog.journal import read_journal
from experiment.datalog.resume import prepare_resume
from experiment.datalog.sessionfile import read_session
from experiment.devices.sample import Outages
from experiment.record import FRAME_COLUMNS, trial_columns
from experiment.session.runner import run_session

PERIOD = 1 / 60


def run(tmp_path, **kw):
    spec, io, paths, log = headless_session(tmp_path, **kw)
    status = run_session(spec, io)
    log.close()
    return status, spec, paths


def frames(paths):
    header, rows = read_rows(paths.frames_csv)
    assert header == list(FRAME_COLUMNS)
    return rows


def trial_rows(paths):
    return read_rows(paths.trials_csv)[1]


def kinds(paths, trial=None):
    rows = read_rows(paths.events_csv)[1]
    return [r["kind"] for r in rows if trial is None or int(r["trial"]) == trial]


def test_complete_session_writes_every_trial_and_frame(tmp_path):
    status, spec, paths = run(tmp_path)
    assert status == "complete"
    rows = trial_rows(paths)
    assert [r["profile"] for r in rows] == [t.profile for t in spec.plan.trials]
    assert read_rows(paths.trials_csv)[0] == list(trial_columns(["profile_choice", "expressivity"]))
    f = frames(paths)
    # 1 s of exploration at 60 Hz: frames shown at 0, 1/60, ..., 59/60 s, each for one
    # period (the last one's ends at 1 s) -> 60 frames per trial (docs/session.md)
    assert [int(r["n_frames"]) for r in rows] == [60, 60, 60]
    assert len(f) == 180 == len(read_journal(paths.journal))
    times = np.array([float(r["time"]) for r in f])
    assert np.all(np.diff(times) > 0)
    assert {float(r["dt"]) for r in f} == {float(f"{PERIOD:.10g}")}
    assert all(r["end_reason"] == "time" and r["practice"] == "0" for r in rows)
    info = read_session(paths.session_json)
    assert (info["status"], info["trials_completed"], info["dropped_frames"]) == ("complete", 3, 0)
    assert kinds(paths, 1) == [
        "trial_start",
        "exploration_end",
        "question_onset",
        "answer",
        "question_onset",
        "answer",
        "trial_end",
    ]


def test_same_inputs_give_the_same_session(tmp_path):
    run(tmp_path / "a")
    run(tmp_path / "b")
    for name in ("trials.csv", "frames.csv", "events.csv"):
        a = (tmp_path / "a/tiny/sub-1/ses-1" / name).read_text()
        assert a == (tmp_path / "b/tiny/sub-1/ses-1" / name).read_text()


def start_of(tmp_path, trial):
    _, _, paths = run(tmp_path / "probe")
    return float(trial_rows(paths)[trial - 1]["start_time"])


def test_escape_confirmed_mid_trial_ends_aborted_with_nothing_lost(tmp_path):
    t = start_of(tmp_path, 2) + 0.51
    status, _, paths = run(tmp_path / "s", keys=[(t, "escape"), (t + 0.3, "y")])
    assert status == "aborted"
    rows = trial_rows(paths)
    assert [r["end_reason"] for r in rows] == ["time", "aborted"]
    assert rows[1]["profile_choice"] == ""
    n2 = int(rows[1]["n_frames"])
    # the key is read before the frame after the first flip at or past it (0.5167 s):
    # frames 0..31 were shown
    assert n2 == 32
    assert sum(1 for r in frames(paths) if r["trial"] == "2") == n2
    assert read_session(paths.session_json)["status"] == "aborted"
    assert {"escape", "abort"} <= set(kinds(paths, 2))


def test_escape_cancelled_goes_on_and_the_wait_is_not_exploration(tmp_path):
    t = start_of(tmp_path, 2) + 0.5
    status, _, paths = run(tmp_path / "s", keys=[(t, "escape"), (t + 1.0, "n")])
    assert status == "complete"
    row = trial_rows(paths)[1]
    assert "escape_cancelled" in kinds(paths, 2)
    assert int(row["n_frames"]) == 60
    assert float(row["duration"]) == pytest.approx(2.0, abs=0.05)  # 1 s explored + 1 s asked


class Exploding:
    def __init__(self, after):
        self.after = after
        self.calls = 0

    def draw(self, c):
        self.calls += 1
        if self.calls > self.after:
            raise RuntimeError("renderer failed")


def test_an_exception_saves_everything_and_marks_crashed(tmp_path):
    spec, io, paths, log = headless_session(tmp_path)
    boom = Exploding(after=60 + 10)  # 10 frames into trial 2
    io = type(io)(**{**io.__dict__, "renderers": lambda face: boom})
    with pytest.raises(RuntimeError, match="renderer failed"):
        run_session(spec, io)
    log.close()
    rows = trial_rows(paths)
    assert [r["end_reason"] for r in rows] == ["time", "crashed"]
    assert int(rows[1]["n_frames"]) == 10
    assert sum(1 for r in frames(paths) if r["trial"] == "2") == 10
    info = read_session(paths.session_json)
    assert info["status"] == "crashed" and info["end"]
    ev = read_rows(paths.events_csv)[1]
    assert any(e["kind"] == "error" and "renderer failed" in e["detail"] for e in ev)


def test_pause_key_pauses_and_resumes(tmp_path):
    t = start_of(tmp_path, 1) + 0.3
    status, _, paths = run(tmp_path / "s", keys=[(t, "p"), (t + 2.0, "p")])
    assert status == "complete"
    row = trial_rows(paths)[0]
    assert ["pause", "resume_pause"] == [k for k in kinds(paths, 1) if "pause" in k]
    assert int(row["n_frames"]) == 60
    assert float(row["duration"]) == pytest.approx(3.0, abs=0.05)


def test_unplugged_stick_pauses_the_trial_until_it_is_back(tmp_path):
    t = start_of(tmp_path, 2) + 0.4
    status, _, paths = run(tmp_path / "s", outages=Outages(((t, t + 1.5),)))
    assert status == "complete"
    ev = [k for k in kinds(paths, 2) if k.startswith("device")]
    assert ev == ["device_lost", "device_found"]
    row = trial_rows(paths)[1]
    assert int(row["n_frames"]) == 60 and row["end_reason"] == "time"
    times = np.array([float(r["time"]) for r in frames(paths) if r["trial"] == "2"])
    assert np.diff(times).max() == pytest.approx(1.5, abs=0.05)
    ev_rows = read_rows(paths.events_csv)[1]
    lost = next(float(e["time"]) for e in ev_rows if e["kind"] == "device_lost")
    found = next(float(e["time"]) for e in ev_rows if e["kind"] == "device_found")
    assert found - lost == pytest.approx(1.5, abs=0.05)


class JumpyDisplay:
    """Every 20th flip takes three refresh periods (two missed refreshes)."""

    win = None

    def __init__(self, clock):
        from experiment.session.display import Refresh

        self.clock, self.period, self.flips = clock, PERIOD, 0
        self.refresh = Refresh(60.0, PERIOD, False)

    def wait_for_frame(self):
        pass

    def flip(self):
        self.flips += 1
        self.clock.advance(PERIOD * (3 if self.flips % 20 == 0 else 1))
        return self.clock()

    def close(self):
        pass


def test_dropped_frames_are_counted_per_trial(tmp_path):
    spec, io, paths, log = headless_session(tmp_path)
    display = JumpyDisplay(io.clock)
    io = type(io)(**{**io.__dict__, "display": display})
    assert run_session(spec, io) == "complete"
    log.close()
    for row in trial_rows(paths):
        t = np.array([float(r["time"]) for r in frames(paths) if r["trial"] == row["trial"]])
        late = int((np.diff(t) > 2.5 * PERIOD).sum())
        assert int(row["dropped_frames"]) == 2 * late
    total = sum(int(r["dropped_frames"]) for r in trial_rows(paths))
    assert total > 0 and read_session(paths.session_json)["dropped_frames"] == total


def test_resume_continues_at_the_first_unfinished_trial_with_the_same_plan(tmp_path):
    t = start_of(tmp_path, 2) + 0.51
    spec, io, paths, log = headless_session(tmp_path / "s", keys=[(t, "escape"), (t + 0.2, "y")])
    assert run_session(spec, io) == "aborted"
    log.close()
    point = prepare_resume(paths.root, spec.protocol, spec.plan)
    assert (point.first_trial, point.restarted) == (1, (2,))
    assert [r["trial"] for r in trial_rows(paths)] == ["1"]  # the partial attempt is set aside
    spec2, io2, _, log2 = headless_session(
        tmp_path / "s", create=False, first_trial=1, start=point.last_time + 1
    )
    spec2 = type(spec2)(**{**spec2.__dict__, "info": point.info})
    assert run_session(spec2, io2) == "complete"
    log2.close()
    rows = trial_rows(paths)
    assert [r["trial"] for r in rows] == ["1", "2", "3"]
    assert [r["profile"] for r in rows] == [tr.profile for tr in spec.plan.trials]
    f = frames(paths)
    assert len(f) == 3 * 60 and len({(r["trial"], r["frame"]) for r in f}) == 3 * 60
    info = read_session(paths.session_json)
    assert info["status"] == "complete" and info["trials_completed"] == 3
    assert info["resumed"][0]["restarted"] == [2]
    assert "resume" in kinds(paths)
    # the set-aside attempt stays in the journal
    assert len(read_journal(paths.journal)) == 3 * 60 + 32


def test_resume_refuses_a_complete_session(tmp_path):
    from experiment.files.errors import UsageError

    status, spec, paths = run(tmp_path)
    with pytest.raises(UsageError, match="the session is complete; there is nothing to resume"):
        prepare_resume(paths.root, spec.protocol, spec.plan)


def test_resume_refuses_another_plan(tmp_path):
    from experiment.files.errors import UsageError
    from experiment.protocol import make_plan

    t = start_of(tmp_path, 2) + 0.5
    spec, io, paths, log = headless_session(tmp_path / "s", keys=[(t, "escape"), (t + 0.2, "y")])
    run_session(spec, io)
    log.close()
    other = make_plan(spec.protocol, "2", 1)
    with pytest.raises(UsageError, match="the plan's seed is"):
        prepare_resume(paths.root, spec.protocol, other)


def test_trial_start_events_carry_the_trial_metadata(tmp_path):
    _, spec, paths = run(tmp_path, protocol=tiny_protocol(profiles=("fast",)))
    ev = [e for e in read_rows(paths.events_csv)[1] if e["kind"] == "trial_start"]
    assert json.loads(ev[0]["detail"]) == {
        "block": "main",
        "practice": 0,
        "agent": "fast",
        "profile": "fast",
        "face": "default",
    }


def test_a_noiseless_simulated_participant_recognises_every_profile(tmp_path):
    _, _, paths = run(
        tmp_path,
        protocol=tiny_protocol(
            profiles=(
                "low_expressivity",
                "high_expressivity",
                "slow",
                "fast",
                "negative",
                "positive",
            ),
            duration=4.0,
        ),
        noise=0.0,
    )
    rows = trial_rows(paths)
    assert [r["profile_choice"] for r in rows] == [r["profile"] for r in rows]


class FailingStream:
    """An observer that fails on its 100th frame and again when told the session ended."""

    def __init__(self):
        self.frames = 0

    def frame(self, record):
        self.frames += 1
        if self.frames == 100:
            raise ConnectionError("stream gone")

    def session_ended(self, status):
        raise ConnectionError("still gone")

    def __getattr__(self, name):
        return lambda *a: None


def test_a_failing_observer_crashes_the_session_but_the_data_are_saved(tmp_path):
    spec, io, paths, log = headless_session(tmp_path, extra_observers=(FailingStream(),))
    with pytest.raises(ConnectionError, match="stream gone") as caught:
        run_session(spec, io)
    log.close()
    assert any("still gone" in note for note in caught.value.__notes__)
    rows = trial_rows(paths)
    assert [r["end_reason"] for r in rows] == ["time", "crashed"]
    n = sum(1 for r in frames(paths) if r["trial"] == "2")
    assert int(rows[1]["n_frames"]) == n == 100 - 60  # the 100th frame was logged first
    assert read_session(paths.session_json)["status"] == "crashed"


def test_breaks_block_intros_and_countdown_are_shown(tmp_path):
    from dataclasses import replace

    from experiment.protocol import Instructions

    proto = replace(
        tiny_protocol(countdown=2.0),
        instructions=Instructions(
            start="Hello",
            block_intro={"main": "Three trials."},
            break_every=1,
            break_text="Break!",
            end="Bye",
        ),
    )
    spec, io, paths, log = headless_session(tmp_path, protocol=proto)
    assert run_session(spec, io) == "complete"
    log.close()
    messages = [text for kind, text in io.screen.shown if kind == "message"]
    assert messages[:2] == ["Hello", "Block main\n\nThree trials."]
    assert messages.count("Break!") == 2  # after trials 1 and 2, not after the last
    assert messages[-1] == "Bye"
    assert messages.count("2") == 3 and messages.count("1") == 3  # one countdown per trial


def test_button_ended_trials(tmp_path):
    proto = tiny_protocol(end="button", duration=None, min_duration=0.5)
    _, _, paths = run(tmp_path, protocol=proto)
    rows = trial_rows(paths)
    assert {r["end_reason"] for r in rows} == {"button"}
    # the simulated participant presses 3 s after min_duration
    assert [float(r["duration"]) for r in rows] == pytest.approx([3.5] * 3, abs=0.02)


def test_escape_on_the_welcome_screen(tmp_path):
    status, _, paths = run(tmp_path, keys=[(0.1, "escape"), (0.2, "y")])
    assert status == "aborted"
    assert trial_rows(paths) == [] and frames(paths) == []
    assert read_session(paths.session_json)["status"] == "aborted"
    assert kinds(paths) == ["session_start", "key", "escape", "key", "abort", "session_end"]


def test_a_stick_lost_during_the_countdown_pauses_the_countdown(tmp_path):
    proto = tiny_protocol(countdown=2.0)
    start = start_of_protocol(tmp_path / "probe", proto, trial=1)
    t = start - 1.0  # one second into the two-second countdown of trial 1
    spec, io, paths, log = headless_session(
        tmp_path / "s", protocol=proto, outages=Outages(((t, t + 1.5),))
    )
    assert run_session(spec, io) == "complete"
    log.close()
    rows = read_rows(paths.events_csv)[1]
    names = [r["kind"] for r in rows]
    # lost and found before trial 1's exploration starts (trial 0: outside the trial)
    assert names.index("device_lost") < names.index("device_found") < names.index("trial_start")
    assert [int(r["trial"]) for r in rows if r["kind"].startswith("device")] == [0, 0]
    messages = [text for kind, text in io.screen.shown if kind == "message"]
    assert proto.strings.device_lost in messages
    # the countdown keeps its two seconds: the exploration starts 1.5 s (the outage) later
    later = float(trial_rows(paths)[0]["start_time"])
    assert later - start == pytest.approx(1.5, abs=2 * PERIOD)


def start_of_protocol(tmp_path, protocol, trial):
    spec, io, paths, log = headless_session(tmp_path, protocol=protocol)
    assert run_session(spec, io) == "complete"
    log.close()
    return float(trial_rows(paths)[trial - 1]["start_time"])


def test_a_stick_lost_on_a_question_screen_is_left_out_of_the_reaction_time(tmp_path):
    # the same session twice; the second loses the stick for 0.5 s on the first question
    _, _, probe = run(tmp_path / "probe")
    ev = read_rows(probe.events_csv)[1]
    onset = next(float(e["time"]) for e in ev if e["kind"] == "question_onset")
    rt = json.loads(next(e["detail"] for e in ev if e["kind"] == "answer"))["rt"]
    status, _, paths = run(tmp_path / "s", outages=Outages(((onset + 0.1, onset + 0.6),)))
    assert status == "complete"
    ev = read_rows(paths.events_csv)[1]
    names = [e["kind"] for e in ev]
    assert names.index("question_onset") < names.index("device_lost") < names.index("answer")
    answer = json.loads(next(e["detail"] for e in ev if e["kind"] == "answer"))
    # the simulated participant needs the same time to answer; the outage is not counted
    assert answer["rt"] == pytest.approx(rt, abs=2 * PERIOD)
