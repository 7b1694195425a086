"""``padlab recover`` / ``--resume`` on damaged folders (issue #13, item 5): each case a clear
message and exit 2, or a recovery; never a traceback, never ``complete`` for a partial session."""

from __future__ import annotations

import json

import numpy as np
import pytest
from support import headless_session

from experiment.cli import main
from experiment.datalog.csvfiles import read_rows
from experiment.datalog.journal import HEADER, N_FIELDS
from experiment.datalog.recover import recover
from experiment.datalog.sessionfile import read_session
from experiment.session.runner import run_session


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    spec, io, paths, log = headless_session(tmp_path_factory.mktemp("done"))
    assert run_session(spec, io) == "complete"
    log.close()
    return paths


@pytest.fixture
def killed(finished, tmp_path):
    """A copy of the finished session made to look killed during trial 3."""
    import shutil

    root = tmp_path / "ses-1"
    shutil.copytree(finished.root, root)
    info = json.loads((root / "session.json").read_text())
    info["status"], info["end"] = "running", None
    (root / "session.json").write_text(json.dumps(info))
    lines = (root / "trials.csv").read_text().splitlines(keepends=True)
    (root / "trials.csv").write_text("".join(lines[:3]))
    return root


def recover_cli(root, capsys) -> tuple[int, str]:
    code = main(["recover", str(root)])
    return code, capsys.readouterr().err


@pytest.mark.parametrize(
    ("content", "words"),
    [
        (b"{not json", "session.json is damaged"),
        (b"", "session.json is damaged"),
        (b"[1, 2]", "session.json is damaged: expected a JSON object"),
        (b"\xff\xfe", "session.json is damaged"),
    ],
)
def test_damaged_session_json(killed, capsys, content, words):
    (killed / "session.json").write_bytes(content)
    code, err = recover_cli(killed, capsys)
    assert code == 2 and words in err


def test_non_string_start(killed, capsys):
    info = json.loads((killed / "session.json").read_text())
    info["start"] = 12345
    (killed / "session.json").write_text(json.dumps(info))
    code, _ = recover_cli(killed, capsys)
    assert code == 0 and read_session(killed / "session.json")["status"] == "crashed"


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf, 2.5])
def test_non_integer_trial_numbers_in_the_journal_are_skipped(killed, capsys, bad):
    junk = np.zeros((2, N_FIELDS))
    junk[:, 0] = bad
    with open(killed / "frames.journal", "ab") as fh:
        fh.write(junk.astype("<f8").tobytes())
    code, out = main(["recover", str(killed)]), capsys.readouterr().out
    assert code == 0 and "frames.csv rebuilt" in out
    rows = read_rows(killed / "frames.csv")[1]
    assert {r["trial"] for r in rows} == {"1", "2", "3"}


def test_trial_that_is_not_a_number_in_trials_csv(killed, capsys):
    text = (killed / "trials.csv").read_text()
    (killed / "trials.csv").write_text(text.replace("\n1,", "\nx,", 1))
    code, err = recover_cli(killed, capsys)
    assert code == 2 and "trials.csv line 2: trial 'x' is not a trial number" in err


def test_bad_journal_header_is_exit_2(killed, capsys):
    (killed / "frames.journal").write_bytes(b"NOTAJRNL" + bytes(8))
    code, err = recover_cli(killed, capsys)
    assert code == 2 and "not a PADlab frame journal" in err


def test_half_written_folder_gets_headers_and_is_not_complete(tmp_path, capsys):
    root = tmp_path / "ses-1"
    root.mkdir()
    (root / "session.json").write_text(json.dumps({"status": "running", "n_trials": 3}))
    assert main(["recover", str(root)]) == 0
    assert read_rows(root / "trials.csv")[0][:2] == ["trial", "block"]
    assert read_rows(root / "events.csv")[0] == ["time", "trial", "kind", "detail"]
    assert read_rows(root / "frames.csv")[0][:2] == ["trial", "frame"]
    assert read_session(root / "session.json")["status"] == "crashed"


def test_complete_claim_with_missing_trials_needs_force_and_becomes_crashed(killed, capsys):
    info = json.loads((killed / "session.json").read_text())
    info["status"] = "complete"  # says complete, but trial 3 has no row
    (killed / "session.json").write_text(json.dumps(info))
    code, err = recover_cli(killed, capsys)
    assert code == 2 and "says complete but trial(s) 3 started but have no trials.csv row" in err
    assert main(["recover", "--force", str(killed)]) == 0
    assert read_session(killed / "session.json")["status"] == "crashed"


def test_complete_claim_on_a_half_written_folder(tmp_path, capsys):
    (tmp_path / "session.json").write_text(json.dumps({"status": "complete"}))
    code, err = recover_cli(tmp_path, capsys)
    assert code == 2 and "says complete but trials.csv, frames.csv, events.csv missing" in err
    assert json.loads((tmp_path / "session.json").read_text()) == {"status": "complete"}
    assert main(["recover", "--force", str(tmp_path)]) == 0
    assert read_session(tmp_path / "session.json")["status"] == "crashed"


def test_forced_recovery_of_a_complete_session_stays_complete(finished, tmp_path):
    import shutil

    root = tmp_path / "copy"
    shutil.copytree(finished.root, root)
    report = recover(root, force=True)
    assert report.status == "complete"


def test_not_a_folder(tmp_path, capsys):
    (tmp_path / "f").write_text("x")
    code, err = recover_cli(tmp_path / "f", capsys)
    assert code == 2 and "not a PADlab session folder" in err
    assert len(HEADER) == 16
