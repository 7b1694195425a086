"""Recovery from the states a killed process can leave behind (built from a real session)."""

from __future__ import annotations

import json

from support import headless_session

from experiment.datalog.csvfiles import read_rows
from experiment.datalog.recover import recover
from experiment.session.runner import run_session


def finished_session(tmp_path):
    spec, io, paths, log = headless_session(tmp_path)
    assert run_session(spec, io) == "complete"
    log.close()
    return paths


def as_killed(paths, keep_rows: int, frames_cut: int) -> tuple[str, str]:
    """Make the folder look killed: status running, rows after ``keep_rows`` gone,
    frames.csv torn ``frames_cut`` bytes before its end. Returns the original CSVs."""
    trials, frames = paths.trials_csv.read_text(), paths.frames_csv.read_text()
    lines = trials.splitlines(keepends=True)
    paths.trials_csv.write_text("".join(lines[: 1 + keep_rows]))
    paths.frames_csv.write_text(frames[: len(frames) - frames_cut])
    info = json.loads(paths.session_json.read_text())
    info["status"], info["end"] = "running", None
    paths.session_json.write_text(json.dumps(info))
    return trials, frames


def test_killed_after_the_answers_before_the_row(tmp_path):
    paths = finished_session(tmp_path)
    trials, frames = as_killed(paths, keep_rows=2, frames_cut=500)
    report = recover(paths.root)
    assert report.previous_status == "running" and report.status == "crashed"
    assert report.finished == (1, 2)
    assert [p.trial for p in report.partial] == [3]
    assert report.partial[0].answers == ("expressivity", "profile_choice")
    assert paths.frames_csv.read_text() == frames  # every frame back, from the journal
    rows = read_rows(paths.trials_csv)[1]
    original = read_rows_text(trials)
    assert rows[:2] == original[:2]
    assert rows[2]["end_reason"] == "crashed"
    for col in ("trial", "block", "profile", "agent", "n_frames", "profile_choice"):
        assert rows[2][col] == original[2][col], col
    assert float(rows[2]["expressivity"]) == float(original[2]["expressivity"])
    info = json.loads(paths.session_json.read_text())
    assert info["status"] == "crashed" and info["trials_completed"] == 2 and info["end"]
    assert read_rows(paths.events_csv)[1][-1]["kind"] == "recover"


def test_recover_twice_changes_nothing_more(tmp_path):
    paths = finished_session(tmp_path)
    as_killed(paths, keep_rows=1, frames_cut=0)
    recover(paths.root)
    after = (paths.trials_csv.read_text(), paths.frames_csv.read_text())
    report = recover(paths.root)
    assert report.partial == () and report.status == "crashed"
    assert (paths.trials_csv.read_text(), paths.frames_csv.read_text()) == after


def read_rows_text(text: str) -> list[dict]:
    import csv
    import io

    reader = csv.DictReader(io.StringIO(text))
    return list(reader)
