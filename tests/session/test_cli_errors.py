"""Bad input to run/recover/demo: a clear message and exit code 2, nothing written."""

from __future__ import annotations

from pathlib import Path

import pytest

from experiment.cli import main

TINY = str(Path(__file__).parent / "data" / "tiny.yaml")


def run_cli(capsys, *argv):
    code = main(list(argv))
    return code, capsys.readouterr().err


def test_unknown_protocol_name(capsys):
    code, err = run_cli(capsys, "run", "demoo", "--participant", "1")
    assert code == 2 and "no protocol 'demoo' (did you mean 'demo'?)" in err


def test_bad_protocol_file_gives_file_line_col(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nblocks:\n  - name: main\n    trials: [nobody]\n")
    code, err = run_cli(capsys, "run", str(bad), "--participant", "1", "--data", str(tmp_path))
    assert code == 2 and err.startswith(f"{bad}:4:")
    assert not (tmp_path / "bad").exists()


def test_participant_label_must_fit_a_folder_name(tmp_path, capsys):
    code, err = run_cli(capsys, "run", TINY, "--participant", "../x", "--data", str(tmp_path))
    assert code == 2 and "cannot be used in a folder name" in err


def test_resume_needs_an_existing_folder(tmp_path, capsys):
    code, err = run_cli(
        capsys, "run", TINY, "--participant", "1", "--data", str(tmp_path), "--resume"
    )
    assert code == 2 and "--resume: no session folder" in err


@pytest.mark.parametrize(
    "size, message",
    [
        ("10x10", "window size too small"),
        ("big", "expected WIDTHxHEIGHT like 800x600"),
    ],
)
def test_bad_window_size(capsys, size, message):
    with pytest.raises(SystemExit, match="2"):
        main(["run", TINY, "--participant", "1", "--size", size])
    assert message in capsys.readouterr().err


@pytest.mark.parametrize("noise", ["-1", "nan", "inf", "1e400"])
def test_bad_noise(capsys, noise):
    with pytest.raises(SystemExit, match="2"):
        main(["run", TINY, "--participant", "1", "--noise", noise])
    assert f"--noise must be a number in [0, 100], found '{noise}'" in capsys.readouterr().err


def test_recover_refuses_a_folder_that_is_not_a_session(tmp_path, capsys):
    code, err = run_cli(capsys, "recover", str(tmp_path))
    assert code == 2 and "is not a PADlab session folder (no session.json)" in err


def test_recover_leaves_a_complete_session_alone(tmp_path, capsys):
    import json

    from experiment.datalog.csvfiles import create_csv
    from experiment.record import EVENT_COLUMNS, FRAME_COLUMNS, TRIAL_COLUMNS

    (tmp_path / "session.json").write_text(json.dumps({"status": "complete"}))
    for name, columns in (
        ("trials", TRIAL_COLUMNS),
        ("frames", FRAME_COLUMNS),
        ("events", EVENT_COLUMNS),
    ):
        create_csv(tmp_path / f"{name}.csv", columns)
    assert main(["recover", str(tmp_path)]) == 0
    assert "status complete, nothing to recover" in capsys.readouterr().out
    assert json.loads((tmp_path / "session.json").read_text()) == {"status": "complete"}
