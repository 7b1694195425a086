"""The participant form, participants.tsv / participants.json and the ``sub-`` prefix (#14)."""

from __future__ import annotations

import json
import threading
from pathlib import Path

import pytest

from experiment.app.form import ask_identity, ask_on_terminal
from experiment.cli import main
from experiment.datalog.folder import session_dir
from experiment.datalog.participants import read_table, record_participant
from experiment.files.errors import UsageError
from experiment.protocol.participants import InfoField

FIELDS = (
    InfoField("age", "integer", "Age", required=True, min=18, max=99),
    InfoField("handedness", "choice", "Handedness", ("left", "right", "ambidextrous")),
    InfoField("notes", "text"),
)
TINY = Path(__file__).parent / "data" / "tiny.yaml"


def test_values_given_on_the_command_line_are_checked_and_typed():
    who = ask_identity("sub-07", 2, {"age": "27", "handedness": "left"}, FIELDS, tty=False)
    assert (who.participant, who.session) == ("07", 2)
    assert who.info == {"age": 27, "handedness": "left", "notes": None}


@pytest.mark.parametrize(
    ("given", "message"),
    [
        ({}, "participant_info 'age' is required"),
        ({"age": "12"}, "participant_info 'age': expected at least 18, found 12"),
        ({"age": "x"}, "participant_info 'age': expected a whole number, found 'x'"),
        ({"age": "30", "handedness": "rigth"}, "did you mean 'right'"),
        ({"age": "30", "agge": "1"}, "--info agge: no participant_info field 'agge'"),
    ],
)
def test_a_missing_or_wrong_value_is_a_usage_error(given, message):
    with pytest.raises(UsageError, match=message):
        ask_identity("1", 1, given, FIELDS, tty=False)


def test_the_terminal_asks_again_after_a_wrong_value(capsys):
    answers = iter(["seventeen", "40", "", "wrote slowly"])
    prompts: list[str] = []

    def read(prompt: str) -> str:
        prompts.append(prompt)
        return next(answers)

    assert ask_on_terminal(list(FIELDS), read) == {
        "age": 40,
        "handedness": None,
        "notes": "wrote slowly",
    }
    assert prompts == [
        "Age (required): ",
        "Age (required): ",
        "Handedness [left/right/ambidextrous]: ",
        "notes: ",
    ]
    assert "expected a whole number" in capsys.readouterr().err


def test_an_id_given_with_sub_is_not_prefixed_again(tmp_path):
    assert session_dir(tmp_path, "p", "sub-07", 1) == tmp_path / "p" / "sub-07" / "ses-1"
    assert session_dir(tmp_path, "p", "07", 1) == tmp_path / "p" / "sub-07" / "ses-1"


def test_participants_tsv_keeps_every_row_and_updates_one(tmp_path):
    record_participant(tmp_path, "01", {"age": 21, "handedness": "left"}, FIELDS)
    record_participant(tmp_path, "02", {"age": 35}, FIELDS)
    record_participant(tmp_path, "01", {"notes": "second session"}, FIELDS)
    header, rows = read_table(tmp_path / "participants.tsv")
    assert header == ["participant_id", "age", "handedness", "notes"]
    assert rows == [
        {"participant_id": "sub-01", "age": "21", "handedness": "left", "notes": "second session"},
        {"participant_id": "sub-02", "age": "35", "handedness": "n/a", "notes": "n/a"},
    ]
    sidecar = json.loads((tmp_path / "participants.json").read_text())
    assert sidecar["handedness"]["Levels"] == {
        "left": "left",
        "right": "right",
        "ambidextrous": "ambidextrous",
    }
    assert sidecar["age"] == {"Description": "Age", "Type": "integer", "Range": [18, 99]}


def test_a_column_of_an_earlier_protocol_version_is_kept(tmp_path):
    record_participant(tmp_path, "01", {"age": 21}, FIELDS)
    record_participant(tmp_path, "02", {"language": "fr"}, (InfoField("language"),))
    header, rows = read_table(tmp_path / "participants.tsv")
    assert header == ["participant_id", "age", "handedness", "notes", "language"]
    assert [r["age"] for r in rows] == ["21", "n/a"]


def test_sessions_starting_at_once_lose_no_row(tmp_path):
    threads = [
        threading.Thread(
            target=record_participant, args=(tmp_path, f"{i:02d}", {"age": 20 + i}, FIELDS)
        )
        for i in range(16)
    ]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    _, rows = read_table(tmp_path / "participants.tsv")
    assert sorted(r["participant_id"] for r in rows) == [f"sub-{i:02d}" for i in range(16)]


def test_a_run_writes_the_form_to_session_json_and_participants_tsv(virtual_display, tmp_path):
    text = TINY.read_text() + (
        "participant_info:\n"
        "  - {id: age, type: integer, required: true}\n"
        "  - {id: language, type: choice, choices: [fr, en]}\n"
    )
    protocol = tmp_path / "tiny.yaml"
    protocol.write_text(text)
    (tmp_path / "testface.yaml").write_text((TINY.parent / "testface.yaml").read_text())
    data = tmp_path / "data"
    assert (
        main(
            [
                "run",
                str(protocol),
                "--participant",
                "sub-3",
                "--renderer",
                "none",
                "--fast-forward",
                "--data",
                str(data),
                "--info",
                "age=30",
                "--info",
                "language=fr",
            ]
        )
        == 0
    )
    info = json.loads((data / "tiny" / "sub-3" / "ses-1" / "session.json").read_text())
    assert (info["participant"], info["participant_info"]) == ("3", {"age": 30, "language": "fr"})
    assert (
        data / "tiny" / "participants.tsv"
    ).read_text() == "participant_id\tage\tlanguage\nsub-3\t30\tfr\n"
