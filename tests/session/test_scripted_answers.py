"""Scripted sessions that never wait (#14 item 5): answers files, per-trial trajectories."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest
from support import headless_session, tiny_protocol

from experiment.cli import main
from experiment.datalog.csvfiles import read_rows
from experiment.devices.scripted import ScriptedSource, load_trajectory
from experiment.files.errors import InputError
from experiment.protocol import Question, Scale, make_plan
from experiment.session.runner import run_session
from experiment.simulate.answers import DEFAULT_RT, ScriptedParticipant, load_answers

TINY = Path(__file__).parent / "data" / "tiny.yaml"


def every_kind():
    """tiny_protocol's choice and slider, plus a mouse Likert and a text question."""
    p = tiny_protocol()
    extra = (
        Question(
            "liking",
            "likert",
            "Liking",
            response="mouse",
            scale=Scale(1.0, 5.0, (1.0, 2.0, 3.0, 4.0, 5.0), (), None, 1.0),
        ),
        Question("comment", "text", "Comment", response="keyboard", max_length=40),
    )
    return replace(p, questions=p.questions + extra)


ANSWERS = """trial,question,value,rt
*,profile_choice,slow,0.4
2,profile_choice,high_expressivity,
*,expressivity,0.25,1.5
*,liking,4,0.7
*,comment,"très vif, un peu lent",2
"""


def test_an_answers_file_answers_every_kind_and_never_waits(tmp_path):
    protocol = every_kind()
    (tmp_path / "a.csv").write_text(ANSWERS, encoding="utf-8")
    plan = make_plan(protocol, "1", 1)
    answers = load_answers(tmp_path / "a.csv", protocol, plan)
    spec, io, paths, log = headless_session(tmp_path / "s", protocol=protocol)
    spec = replace(spec, participant=ScriptedParticipant(answers, 0.0))
    assert run_session(spec, io) == "complete"
    log.close()
    rows = read_rows(paths.trials_csv)[1]
    assert [r["profile_choice"] for r in rows] == ["slow", "high_expressivity", "slow"]
    assert [r["expressivity"] for r in rows] == ["0.25"] * 3
    assert [r["liking"] for r in rows] == ["4"] * 3
    assert [r["comment"] for r in rows] == ["très vif, un peu lent"] * 3
    # rt: confirmed on a frame at or just after the scripted rt: within two 1/60 s frames
    assert float(rows[1]["profile_choice_rt"]) == pytest.approx(DEFAULT_RT, abs=2 / 60)
    assert float(rows[0]["expressivity_rt"]) == pytest.approx(1.5, abs=2 / 60)


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ("1,profile_choice,quick,", "3:18: value: expected an option id of 'profile_choice'"),
        ("9,profile_choice,slow,", "3:1: trial: expected a trial number from 1 to 3 or *"),
        ("1,expressivity,2,", "3:16: value: expected a number in [0, 1] for 'expressivity'"),
        ("1,mood,2,", "3:3: question: expected a question id (profile_choice, expressivity)"),
        ("1,expressivity,0.5,-1", "3:20: rt: expected seconds > 0"),
    ],
)
def test_a_bad_row_is_reported_at_its_cell(tmp_path, line, message):
    protocol = tiny_protocol()
    path = tmp_path / "a.csv"
    path.write_text(
        f"trial,question,value,rt\n*,profile_choice,slow,\n{line}\n*,expressivity,0.5,\n"
    )
    with pytest.raises(InputError) as err:
        load_answers(path, protocol, make_plan(protocol, "1", 1))
    assert any(
        str(p) == f"{path}:{message}" or str(p).startswith(f"{path}:{message}")
        for p in err.value.problems
    ), [str(p) for p in err.value.problems]


def test_an_unanswered_question_is_named_with_its_trial(tmp_path):
    protocol = tiny_protocol()
    path = tmp_path / "a.csv"
    path.write_text("trial,question,value\n*,profile_choice,slow\n1,expressivity,0.5\n")
    with pytest.raises(InputError, match="no answer for question 'expressivity' of trial 2"):
        load_answers(path, protocol, make_plan(protocol, "1", 1))


def test_a_trajectory_with_a_trial_column_is_timed_from_each_trial_start(tmp_path):
    path = tmp_path / "traj.csv"
    path.write_text(
        "trial,time,x,y,z\n1,0,0.5,0,0\n1,2,0.5,0,0\n3,0,-0.25,0.1,0\n3,2,-0.25,0.1,0\n"
    )
    spec, io, paths, log = headless_session(tmp_path / "s")
    source = ScriptedSource(load_trajectory(path), clock=io.clock)
    source.start()
    io = replace(io, source=source)
    spec = replace(spec, observers=(*spec.observers, source))
    assert run_session(spec, io) == "complete"
    log.close()
    frames = read_rows(paths.frames_csv)[1]
    by_trial = {t: {float(r["x"]) for r in frames if r["trial"] == str(t)} for t in (1, 2, 3)}
    # trial 2 is not in the file: the stick rests at the centre
    assert by_trial == {1: {0.5}, 2: {0.0}, 3: {-0.25}}


def test_trial_rows_must_follow_each_other(tmp_path):
    path = tmp_path / "traj.csv"
    path.write_text("trial,time,x,y,z\n1,0,0,0,0\n2,0,0,0,0\n1,1,0,0,0\n")
    with pytest.raises(InputError, match="4:1: trial: the rows of trial 1 must follow each other"):
        load_trajectory(path)


def test_run_with_a_scripted_stick_and_simulated_answers(virtual_display, tmp_path):
    traj = tmp_path / "traj.csv"
    traj.write_text("trial,time,x,y,z\n2,0,0,0.8,0\n2,1,0.4,0.8,0\n")
    data = tmp_path / "data"
    assert (
        main(
            [
                "run",
                str(TINY),
                "--participant",
                "5",
                "--renderer",
                "none",
                "--fast-forward",
                "--data",
                str(data),
                "--input",
                f"scripted:{traj}",
                "--answers",
                "simulated",
            ]
        )
        == 0
    )
    root = data / "tiny" / "sub-5" / "ses-1"
    rows = read_rows(root / "trials.csv")[1]
    assert len(rows) == 4 and all(r["agent_choice"] in ("A", "B", "C") for r in rows)
    ys = {float(r["y"]) for r in read_rows(root / "frames.csv")[1] if r["trial"] == "2"}
    assert ys == {0.8}
