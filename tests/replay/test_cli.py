"""``padlab replay`` on bad input: a clear message and exit code 2, no traceback."""

from __future__ import annotations

import pytest

from experiment.cli import main


def _run(capsys, *argv) -> tuple[int, str]:
    code = main(["replay", *map(str, argv)])
    return code, capsys.readouterr().err


def test_not_a_session_folder(tmp_path, capsys):
    code, err = _run(capsys, tmp_path, "--trial", 1, "--out", tmp_path / "x.mp4")
    assert code == 2
    assert err == (
        f"padlab: error: {tmp_path} is not a PADlab session folder "
        "(no session.json or frames.csv)\n"
    )


def test_missing_folder(tmp_path, capsys):
    code, err = _run(capsys, tmp_path / "nope", "--trial", 1, "--out", tmp_path / "x.mp4")
    assert (code, err) == (2, f"padlab: error: {tmp_path / 'nope'}: no such session folder\n")


def test_unknown_trial_lists_the_trials(session, tmp_path, capsys):
    code, err = _run(capsys, session, "--trial", 9, "--out", tmp_path / "x.gif")
    assert code == 2
    assert err.endswith("has no frames for trial 9; trials with frames: 1, 2\n")


def test_bad_output_name(session, tmp_path, capsys):
    code, err = _run(capsys, session, "--trial", 1, "--out", tmp_path / "x.webm")
    assert code == 2
    assert "--out: expected FILE.mp4, FILE.gif or DIR/" in err


def test_trial_is_required(session, capsys):
    with pytest.raises(SystemExit, match="2"):
        main(["replay", str(session), "--out", "x.mp4"])
    assert "the following arguments are required: --trial" in capsys.readouterr().err


def test_a_participant_folder_names_its_sessions(session, capsys):
    code, err = _run(capsys, session.parent, "--trial", 1, "--out", session.parent / "x.mp4")
    assert code == 2
    assert err.endswith("(no session.json or frames.csv); session folders in it: ses-1\n")
