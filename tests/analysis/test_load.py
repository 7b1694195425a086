"""The loader on good, truncated and malformed session folders."""

from __future__ import annotations

import json
import shutil

import pytest

import analysis
from analysis.contract import FRAME_COLUMNS, TRIAL_COLUMNS
from analysis.errors import DataError

HEADER = ",".join(TRIAL_COLUMNS) + ",q,q_rt\n"


def _row(trial: int, profile: str, answer: str, practice: str = "0") -> str:
    return f"{trial},main,{practice},{profile},ag,0,1,1,60,0,time,{answer},1.5\n"


def _session(
    folder, rows: str, status: str = "complete", participant: str = "01", header: str = HEADER
):
    folder.mkdir(parents=True)
    (folder / "session.json").write_text(
        json.dumps(
            {
                "status": status,
                "participant": participant,
                "session": "1",
                "protocol": {"name": "t", "sha256": "0"},
            }
        )
    )
    (folder / "trials.csv").write_text(header + rows)
    return folder


def test_loads_types_and_drops_practice(tmp_path):
    rows = (
        _row(1, "neutral", "slow", "true")
        + _row(2, "slow", "slow", "false")
        + _row(3, "fast", "slow", "0")
    )
    _session(tmp_path / "sub-01" / "ses-1", rows)
    study = analysis.load(tmp_path)
    assert study.trials["trial"].tolist() == [2, 3]
    assert study.trials["participant"].tolist() == ["01", "01"]  # kept as text, not 1
    assert str(study.trials["practice"].dtype) == "bool"
    assert study.frames is None
    with_practice = analysis.load(tmp_path, practice=True)
    assert with_practice.trials["practice"].tolist() == [True, False, False]


def test_fallback_question_without_protocol_is_named(tmp_path):
    _session(tmp_path / "s", _row(1, "slow", "slow") + _row(2, "fast", "slow"))
    study = analysis.load(tmp_path)
    choice = analysis.resolve_choice(study)
    assert (choice.id, choice.options) == ("q", ("slow", "fast"))
    assert "the trials.csv column whose values are all profile names" in choice.how
    assert any("no protocol.yaml" in n for n in study.notes)


def test_truncated_last_line_is_dropped_with_a_note(tmp_path):
    folder = _session(tmp_path / "s", _row(1, "slow", "slow") + "2,main,0,fa", status="crashed")
    study = analysis.load(tmp_path)
    assert study.trials["trial"].tolist() == [1]
    assert any("dropped a truncated last line" in n for n in study.notes)
    assert any("session crashed" in n for n in study.notes)
    assert study.sessions["flagged"].tolist() == [True]
    assert str(folder) in study.sessions["path"].iloc[0]


def test_last_line_without_newline_but_complete_is_kept(tmp_path):
    _session(tmp_path / "s", _row(1, "slow", "slow") + _row(2, "fast", "fast").rstrip("\n"))
    assert analysis.load(tmp_path).trials["trial"].tolist() == [1, 2]


def test_truncated_frames_line_is_dropped(tmp_path):
    folder = _session(tmp_path / "s", _row(1, "slow", "slow"))

    def line(frame: int) -> str:  # trial, frame, time, dt, input_time, x, y, z, buttons, ...
        return ",".join(
            ["1", str(frame), "0.1", "0.0167", "0.09", "0", "0", "0", "0"]
            + ["0.5"] * (len(FRAME_COLUMNS) - 9)
        )

    (folder / "frames.csv").write_text(
        ",".join(FRAME_COLUMNS) + "\n" + line(0) + "\n" + line(1) + "\n1,2,0.5,0."
    )
    study = analysis.load(tmp_path)
    assert study.frames["frame"].tolist() == [0, 1]
    assert any("frames.csv: dropped a truncated last line" in n for n in study.notes)


def test_wrong_field_count_names_file_and_line(tmp_path):
    folder = _session(
        tmp_path / "s", _row(1, "slow", "slow") + "2,main,0,fast,ag,0,1\n" + _row(3, "slow", "slow")
    )
    with pytest.raises(DataError, match=r"trials\.csv:3: expected 13 fields, found 7"):
        analysis.load(folder)


def test_missing_columns_are_listed(tmp_path):
    header = HEADER.replace("agent,", "")
    _session(tmp_path / "s", "1,main,0,slow,0,1,1,60,0,time,slow,1\n", header=header)
    with pytest.raises(
        DataError,
        match=r"trials\.csv:1: expected the trials\.csv columns .*"
        r"missing: agent",
    ):
        analysis.load(tmp_path)


def test_frames_csv_given_as_trials_csv_is_recognised(tmp_path):
    _session(tmp_path / "s", "", header=",".join(FRAME_COLUMNS) + "\n")
    with pytest.raises(DataError, match=r"this looks like frames\.csv"):
        analysis.load(tmp_path)


def test_bad_practice_value_names_line(tmp_path):
    _session(tmp_path / "s", _row(1, "slow", "slow") + _row(2, "slow", "slow", "maybe"))
    with pytest.raises(
        DataError,
        match=r"trials\.csv:3: column 'practice': expected 0/1 or "
        r"true/false, found 'maybe'",
    ):
        analysis.load(tmp_path)


def test_frames_with_a_bad_value_names_the_column(tmp_path):
    folder = _session(tmp_path / "s", _row(1, "slow", "slow"))
    line = ",".join(
        ["1", "0", "0.1", "0.0167", "0.09", "0", "0", "0", "0.5"]
        + ["0.5"] * (len(FRAME_COLUMNS) - 9)
    )
    (folder / "frames.csv").write_text(",".join(FRAME_COLUMNS) + "\n" + line + "\n")
    with pytest.raises(
        DataError,
        match=r"frames\.csv: expected 36 numeric fields per line.*"
        r"column 'buttons'.*invalid value '0\.5'",
    ):
        analysis.load(tmp_path)


def test_frames_with_wrong_columns(tmp_path):
    folder = _session(tmp_path / "s", _row(1, "slow", "slow"))
    (folder / "frames.csv").write_text("trial,frame,time\n1,0,0.1\n")
    with pytest.raises(
        DataError,
        match=r"frames\.csv:1: expected the 36 frames\.csv columns.*"
        r"missing: dt",
    ):
        analysis.load(tmp_path)


def test_not_a_session_folder(tmp_path):
    (tmp_path / "trials.csv").write_text(HEADER)
    with pytest.raises(DataError, match=r"found none \(it has trials\.csv but no session\.json\)"):
        analysis.load(tmp_path)
    with pytest.raises(DataError, match="found nothing at this path"):
        analysis.load(tmp_path / "nope")


def test_bad_session_json(tmp_path):
    folder = _session(tmp_path / "s", _row(1, "slow", "slow"))
    (folder / "session.json").write_text('{"status": "complete",\n "participant": }')
    with pytest.raises(DataError, match=r"session\.json:2: expected JSON"):
        analysis.load(tmp_path)
    (folder / "session.json").write_text('{"status": "paused", "participant": 1, "session": 1}')
    with pytest.raises(
        DataError,
        match=r"expected status one of running, complete, aborted, "
        r"crashed, found 'paused'",
    ):
        analysis.load(tmp_path)


def test_missing_trials_csv(tmp_path):
    folder = _session(tmp_path / "s", "")
    (folder / "trials.csv").unlink()
    with pytest.raises(DataError, match=r"trials\.csv: expected trials\.csv in every session"):
        analysis.load(tmp_path)


def test_duplicate_participant_session(tmp_path):
    _session(tmp_path / "a", _row(1, "slow", "slow"))
    _session(tmp_path / "b", _row(1, "slow", "slow"))
    with pytest.raises(DataError, match="participant 01 session 1 was already loaded"):
        analysis.load(tmp_path)


def test_protocol_question_without_column(tmp_path):
    folder = _session(tmp_path / "s", _row(1, "slow", "slow"))
    (folder / "protocol.yaml").write_text(
        "questions:\n- {id: other, type: slider, min: 0, max: 1}\n"
    )
    with pytest.raises(DataError, match="declares question 'other'; expected a column 'other'"):
        analysis.load(tmp_path)
    (folder / "protocol.yaml").write_text("questions:\n- {id: q, type: ranking}\n")
    with pytest.raises(DataError, match=r"questions\[0\]\.type: expected one of choice, slider"):
        analysis.load(tmp_path)


def test_numeric_option_ids_stay_text(tmp_path):
    folder = _session(tmp_path / "s", _row(1, "1", "1") + _row(2, "2", "1"))
    (folder / "protocol.yaml").write_text(
        "questions:\n- id: q\n  type: choice\n  options: [{id: '1', label: one},"
        " {id: '2', label: two}]\n"
    )
    study = analysis.load(tmp_path)
    assert study.trials["q"].tolist() == ["1", "1"]
    choice = analysis.resolve_choice(study)
    assert choice.options == ("1", "2")


def test_loads_a_synthetic_study_with_frames(frames_study, tmp_path):
    study = analysis.load(frames_study)
    # 6 participants x 12 trials (practice dropped), 3 s at 60 Hz = 180 frames each.
    assert len(study.trials) == 72
    assert len(study.frames) == 72 * 180
    assert list(study.frames.columns) == ["participant", "session", *FRAME_COLUMNS]
    assert str(study.frames["c_joy"].dtype) == "float32"
    assert str(study.frames["time"].dtype) == "float64"
    assert [q.id for q in study.questions] == ["perceived", "intensity", "naturalness"]
    # a copy without frames.csv still analyses recognition
    copy = tmp_path / "copy"
    shutil.copytree(frames_study, copy)
    for f in copy.rglob("frames.csv"):
        f.unlink()
    assert analysis.load(copy).frames is None


def test_frame_column_subset(frames_study):
    study = analysis.load(frames_study, frame_columns=("time", "c_joy"))
    assert list(study.frames.columns) == [
        "participant",
        "session",
        "trial",
        "frame",
        "time",
        "c_joy",
    ]
    with pytest.raises(ValueError, match="not frames.csv columns: c_happiness"):
        analysis.load(frames_study, frame_columns=("c_happiness",))


def test_aborted_session_contributes_finished_trials(tmp_path):
    _session(tmp_path / "a", _row(1, "slow", "slow") + _row(2, "fast", "fast"))
    _session(tmp_path / "b", _row(1, "slow", "fast"), status="aborted", participant="02")
    study = analysis.load(tmp_path)
    assert study.trials.groupby("participant").size().to_dict() == {"01": 2, "02": 1}
    assert study.sessions.set_index("participant")["flagged"].to_dict() == {"01": False, "02": True}
    res = analysis.analyse(study)
    assert res.summary["flagged_sessions"] == [
        {"participant": "02", "session": "1", "status": "aborted"}
    ]
    assert "no frame data" in " ".join(res.notes)


def test_progress_bar_on_request(tmp_path, capsys):
    _session(tmp_path / "a", _row(1, "slow", "slow"))
    _session(tmp_path / "b", _row(1, "slow", "fast"), participant="02")
    analysis.load(tmp_path, progress=True)
    assert "loading sessions: 100%" in capsys.readouterr().err
    analysis.load(tmp_path)  # stderr is not a terminal here: no bar by default
    assert capsys.readouterr().err == ""


def test_frames_of_unfinished_trials_are_left_out(tmp_path):
    # A crash after trial 2 started: frames.csv has trials 1 and 2, trials.csv only 1.
    folder = _session(tmp_path / "s", _row(1, "slow", "slow"), status="crashed")

    def line(trial: int, frame: int) -> str:
        return ",".join(
            [str(trial), str(frame), "0.1", "0.0167", "0.09", "0", "0", "0", "0"]
            + ["0.5"] * (len(FRAME_COLUMNS) - 9)
        )

    (folder / "frames.csv").write_text(
        ",".join(FRAME_COLUMNS)
        + "\n"
        + "\n".join(line(t, f) for t in (1, 2) for f in range(3))
        + "\n"
    )
    study = analysis.load(tmp_path)
    assert study.frames["trial"].tolist() == [1, 1, 1]
    assert any("frames of trial(s) 2 left out: not in trials.csv" in n for n in study.notes)
