"""Sessions in a real PsychoPy window (virtual display): the data contract, kill and recover."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from datetime import datetime
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from experiment.cli import main
from experiment.files.paths import profiles_dir
from experiment.protocol import load_protocol, make_plan, protocol_to_yaml
from experiment.record import (
    EVENT_COLUMNS,
    EVENT_KINDS,
    FRAME_COLUMNS,
    LIFE_COLUMNS,
    trial_columns,
)

TINY = Path(__file__).parent / "data" / "tiny.yaml"
ISO = r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z"
RUN = ["run", str(TINY), "--participant", "1", "--renderer", "shape"]


def session_root(data: Path) -> Path:
    return data / "tiny" / "sub-1" / "ses-1"


@pytest.fixture(scope="module")
def finished(virtual_display, tmp_path_factory):
    """One whole fast-forward session of tiny.yaml in a 160x120 window."""
    data = tmp_path_factory.mktemp("data")
    assert main([*RUN, "--data", str(data), "--fast-forward"]) == 0
    return session_root(data)


def test_folder_holds_exactly_the_contract_files(finished):
    assert sorted(p.name for p in finished.iterdir()) == [
        "events.csv",
        "frames.csv",
        "frames.journal",
        "profiles",
        "protocol.yaml",
        "session.json",
        "trials.csv",
    ]
    names = sorted(p.name for p in (finished / "profiles").iterdir())
    assert names == ["fast.yaml", "low_expressivity.yaml", "positive.yaml"]
    for name in names:
        assert (finished / "profiles" / name).read_bytes() == (profiles_dir() / name).read_bytes()


def test_session_json(finished):
    protocol = load_protocol(TINY)
    info = json.loads((finished / "session.json").read_text())
    assert info["status"] == "complete"
    assert (info["participant"], info["session"]) == ("1", 1)
    assert info["protocol"]["name"] == "tiny"
    assert info["protocol"]["sha256"] == protocol.sha256
    assert info["seed"] == make_plan(protocol, "1", 1).seed
    assert re.fullmatch(ISO, info["start"]) and re.fullmatch(ISO, info["end"])
    assert set(info["versions"]) >= {"padlab", "psychopy", "python"}
    assert all(isinstance(v, str) for v in info["versions"].values())
    assert isinstance(info["os"], str)
    assert info["screen"] == [160, 120]
    assert info["refresh_rate"] is None  # fast-forward: nothing measured
    assert info["frame_interval"] == pytest.approx(1 / 60)
    assert info["dropped_frames"] == 0 and info["trials_completed"] == 4
    assert info["input"]["device"] == "simulated"
    assert info["counterbalancing"] == {"cell": None, "n_cells": None}


def test_protocol_yaml_is_the_resolved_protocol(finished):
    assert (finished / "protocol.yaml").read_text() == protocol_to_yaml(load_protocol(TINY))
    again = load_protocol(finished / "protocol.yaml")
    assert [q.id for q in again.questions] == ["agent_choice", "speed"]


def test_trials_csv_columns_rows_and_types(finished):
    protocol = load_protocol(TINY)
    df = pd.read_csv(finished / "trials.csv")
    assert list(df.columns) == list(trial_columns(["agent_choice", "speed"]))
    plan = make_plan(protocol, "1", 1)
    assert df["trial"].tolist() == [t.index for t in plan.trials]
    assert df["profile"].tolist() == [t.profile for t in plan.trials]
    assert df["agent"].tolist() == [t.agent for t in plan.trials]
    assert df["practice"].tolist() == [1, 0, 0, 0]
    for col in ("trial", "practice", "n_frames", "dropped_frames"):
        assert df[col].dtype == np.int64, col
    for col in ("start_time", "end_time", "duration", "agent_choice_rt", "speed", "speed_rt"):
        assert df[col].dtype == np.float64, col
    # 1.5 s at 60 Hz: 90 frames, the last shown at 89/60 s (its period ends at 1.5 s)
    assert df["n_frames"].tolist() == [90] * 4
    assert np.allclose(df["duration"], 1.5 - 1 / 60)
    assert set(df["agent_choice"]) <= {"A", "B", "C"}
    assert df["speed"].between(0, 10).all() and (df["agent_choice_rt"] > 0).all()
    assert (df["end_reason"] == "time").all()


def test_frames_csv_columns_rows_and_types(finished):
    trials = pd.read_csv(finished / "trials.csv")
    df = pd.read_csv(finished / "frames.csv")
    assert list(df.columns) == list(FRAME_COLUMNS)
    assert len(df) == trials["n_frames"].sum()
    for col in ("trial", "frame", "buttons"):
        assert df[col].dtype == np.int64, col
    assert all(
        df[c].dtype == np.float64
        for c in FRAME_COLUMNS
        if c not in ("trial", "frame", "buttons", *LIFE_COLUMNS)
    )
    assert (df[list(LIFE_COLUMNS)] == 0).all().all()  # no life: key, so the static face
    assert df[["x", "y", "z"]].abs().max().max() <= 1.0
    groups = [c for c in FRAME_COLUMNS if c[:2] in ("n_", "ta", "c_")]
    assert df[groups].min().min() >= 0.0 and df[groups].max().max() <= 1.0
    assert (df["input_time"] <= df["time"]).all()
    for trial, g in df.groupby("trial"):
        assert g["frame"].tolist() == list(range(len(g)))
        assert (np.diff(g["time"]) > 0).all()
        row = trials[trials["trial"] == trial].iloc[0]
        assert g["time"].iloc[0] == pytest.approx(row["start_time"])
        assert g["time"].iloc[-1] == pytest.approx(row["end_time"])
    assert df["c_joy"].max() > 0.0  # the face did react


def test_events_csv(finished):
    df = pd.read_csv(finished / "events.csv")
    assert list(df.columns) == list(EVENT_COLUMNS)
    assert set(df["kind"]) <= set(EVENT_KINDS)
    assert df["kind"].iloc[0] == "session_start" and df["kind"].iloc[-1] == "session_end"
    assert (df["kind"] == "trial_start").sum() == 4


def test_the_analysis_package_reads_the_folder(finished):
    analysis = pytest.importorskip("analysis")
    study = analysis.load(finished, progress=False)
    assert len(study.trials) == 3  # practice left out


def test_an_existing_session_folder_is_not_overwritten(finished, capsys):
    before = {p.name: p.read_bytes() for p in finished.iterdir() if p.is_file()}
    code = main([*RUN, "--data", str(finished.parents[2]), "--fast-forward"])
    assert code == 2
    assert "already exists; PADlab never overwrites a session" in capsys.readouterr().err
    assert {p.name: p.read_bytes() for p in finished.iterdir() if p.is_file()} == before


def _wait_for(path: Path, text: str, timeout: float = 40.0) -> None:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if path.exists() and text in path.read_text():
            return
        time.sleep(0.02)
    raise AssertionError(f"{text!r} never appeared in {path}")


def test_sigkill_mid_trial_then_recover_then_resume(virtual_display, tmp_path, capsys):
    root = session_root(tmp_path)
    log = open(tmp_path / "run.log", "w")
    proc = subprocess.Popen(
        [sys.executable, "-m", "experiment", *RUN, "--data", str(tmp_path)],
        stdout=log,
        stderr=subprocess.STDOUT,
        env=dict(os.environ),
    )
    try:
        _wait_for(root / "events.csv", "2,trial_start,")
        time.sleep(0.7)  # well inside trial 2's 1.5 s exploration
        finished_row = (root / "trials.csv").read_text().splitlines()[1]
        killed_at = time.time()
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
        log.close()
    assert json.loads((root / "session.json").read_text())["status"] == "running"

    assert main(["recover", str(root)]) == 0
    out = capsys.readouterr().out
    assert "1 finished trial(s) intact: 1" in out and "trial 2 (fast) was running" in out
    info = json.loads((root / "session.json").read_text())
    assert info["status"] == "crashed"
    lines = (root / "trials.csv").read_text().splitlines()
    assert lines[1] == finished_row  # the finished trial, byte for byte
    trials = pd.read_csv(root / "trials.csv")
    assert trials["end_reason"].tolist() == ["time", "crashed"]
    frames = pd.read_csv(root / "frames.csv")
    assert (frames["trial"] == 1).sum() == trials["n_frames"][0]
    killed = frames[frames["trial"] == 2]
    assert len(killed) == trials["n_frames"][1] > 0
    start = datetime.fromisoformat(info["start"].replace("Z", "+00:00")).timestamp()
    last_frame_at = start + killed["time"].iloc[-1]
    assert killed_at - last_frame_at <= 1.0  # at most the last second is lost

    assert main([*RUN, "--data", str(tmp_path), "--resume", "--fast-forward"]) == 0
    plan = make_plan(load_protocol(TINY), "1", 1)
    trials = pd.read_csv(root / "trials.csv")
    assert trials["trial"].tolist() == [1, 2, 3, 4]
    assert trials["profile"].tolist() == [t.profile for t in plan.trials]
    assert (trials["end_reason"] == "time").all()
    frames = pd.read_csv(root / "frames.csv")
    assert len(frames) == trials["n_frames"].sum()
    assert not frames.duplicated(["trial", "frame"]).any()
    assert json.loads((root / "session.json").read_text())["status"] == "complete"


class KeyPresser:
    """An observer that presses keys through the window's pyglet events at chosen frames."""

    def __init__(self, at: dict[tuple[int, int], str]):
        self.at, self.win = at, None

    def frame(self, record):
        name = self.at.get((record.trial, record.frame))
        if name:
            from pyglet.window import key

            self.win.winHandle.dispatch_event("on_key_press", getattr(key, name), 0)

    def __getattr__(self, name):
        return lambda *a: None


def test_escape_pressed_in_the_window_then_y_ends_aborted(
    virtual_display, tmp_path, capsys, monkeypatch
):
    from experiment.app.options import RunOptions
    from experiment.app.run import run_command

    presser = KeyPresser({(2, 10): "ESCAPE"})

    class Confirm:  # presses Y once the confirm screen is up (events: escape)
        def event(self, time, trial, kind, detail):
            if kind == "escape":
                from pyglet.window import key

                presser.win.winHandle.dispatch_event("on_key_press", key.Y, 0)

        def __getattr__(self, name):
            return lambda *a: None

    opts = RunOptions(
        protocol=TINY,
        participant="1",
        data=tmp_path,
        fast_forward=True,
        renderer="shape",
        extra_observers=(presser, Confirm()),
    )
    import experiment.app.wiring as wiring

    real_build = wiring.build

    def build(o, prep):
        built = real_build(o, prep)
        presser.win = built.win
        return built

    monkeypatch.setattr(wiring, "build", build)
    assert run_command(opts) == 1
    root = session_root(tmp_path)
    info = json.loads((root / "session.json").read_text())
    assert info["status"] == "aborted"
    trials = pd.read_csv(root / "trials.csv")
    assert trials["end_reason"].tolist() == ["time", "aborted"]
    frames = pd.read_csv(root / "frames.csv")
    # pyglet queues the event until the window dispatches its events (at the flip of frame
    # 11), so the poll before frame 12 sees it: frames 0..11 were shown
    assert (frames["trial"] == 2).sum() == trials["n_frames"][1] == 12
    events = pd.read_csv(root / "events.csv")
    keys = events[events["kind"] == "key"]["detail"].tolist()
    assert keys == ["escape", "y"]
    assert "session aborted" in capsys.readouterr().out


FACE_PROTOCOL = """name: faceone
seed: 1
display: {fullscreen: false, size: [400, 300], background: [-0.3, -0.3, -0.3]}
input: {source: simulated}
agents:
  A: {profile: fast, face: default}
blocks:
  - name: main
    trials: [A]
trial: {duration: 0.3, end: time, centre_gate: {enabled: false}}
"""


def test_text_drawn_over_the_face_still_shows(virtual_display, tmp_path):
    import imageio.v3 as iio

    path = tmp_path / "faceone.yaml"
    path.write_text(FACE_PROTOCOL)
    shot = tmp_path / "shot.png"
    assert (
        main(
            [
                "run",
                str(path),
                "--participant",
                "1",
                "--data",
                str(tmp_path / "d"),
                "--fast-forward",
                "--renderer",
                "face",
                "--screenshot",
                str(shot),
            ]
        )
        == 0
    )
    img = iio.imread(shot)[..., :3].astype(int)
    assert img.shape == (300, 400, 3)
    background = img[5, 5]
    # the hint line (height units y = -0.45 -> 285 px from the top) has light text pixels
    hint = img[278:293, 100:300]
    assert (hint.min(axis=2) > background.max() + 60).sum() > 100
    # the face is drawn: skin (red > green > blue) in the middle of the window
    centre = img[140:170, 185:215].reshape(-1, 3)
    assert ((centre[:, 0] > centre[:, 1]) & (centre[:, 1] > centre[:, 2])).mean() > 0.8
