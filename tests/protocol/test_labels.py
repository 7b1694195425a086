"""Agent labels (``agents: {X: {labels: ...}}``): trials.csv columns after ``face``."""

from __future__ import annotations

import pytest

from experiment.files.errors import InputError
from experiment.protocol import load_protocol, protocol_to_yaml
from experiment.record import trial_columns

FACTORIAL = """\
name: factorial
agents:
  A: {profile: fast, face: default, labels: {condition: congruent, gender: female}}
  B: {profile: slow, face: round, labels: {condition: incongruent, gender: male}}
blocks:
  - name: main
    trials: [A, B]
questions:
  - {id: q, type: likert, prompt: "How much", points: 5}
"""


def test_labels_are_read_in_order_of_first_appearance(write):
    p = load_protocol(write(FACTORIAL))
    assert p.label_names == ("condition", "gender")
    assert dict(p.agents["B"].labels) == {"condition": "incongruent", "gender": "male"}
    assert (p.agents["A"].face, p.agents["B"].face) == ("default", "round")


def test_trial_columns_put_face_and_labels_right_after_agent():
    cols = trial_columns(["q"], ("condition", "gender"))
    assert cols[:8] == (
        "trial",
        "block",
        "practice",
        "profile",
        "agent",
        "face",
        "condition",
        "gender",
    )
    assert cols[8:] == (
        "start_time",
        "end_time",
        "duration",
        "n_frames",
        "dropped_frames",
        "end_reason",
        "q",
        "q_rt",
    )


def test_labels_survive_the_resolved_protocol(write, tmp_path):
    p = load_protocol(write(FACTORIAL))
    again = load_protocol(write(protocol_to_yaml(p), "again.yaml"))
    assert again.agents["A"].labels == p.agents["A"].labels
    assert again.label_names == p.label_names


def test_a_missing_label_is_reported_with_the_agent_that_has_it(write):
    text = FACTORIAL.replace(
        "labels: {condition: incongruent, gender: male}",
        "labels: {condition: incongruent, gendre: male}",
    )
    with pytest.raises(InputError) as err:
        load_protocol(write(text))
    messages = [p.message for p in err.value.problems]
    assert (
        "agents.B.labels: agent 'B' has no label 'gender' (agent 'A' has it) (did you mean "
        "'gendre'?); give every agent the same labels" in messages
    )


@pytest.mark.parametrize(
    ("name", "why"),
    [
        ("profile", "'profile' is already a trials.csv column"),
        ("face", "'face' is already a trials.csv column"),
        ("q_rt", "'q_rt' is already a trials.csv column"),
        ("2x", "expected a label name of letters, digits and '_'"),
        ("q", "label 'q' has the name of a question"),
    ],
)
def test_label_names_that_would_clash_in_trials_csv_are_refused(write, name, why):
    text = FACTORIAL.replace("condition: congruent", f"{name}: congruent").replace(
        "condition: incongruent", f"{name}: incongruent"
    )
    with pytest.raises(InputError, match=why):
        load_protocol(write(text))
