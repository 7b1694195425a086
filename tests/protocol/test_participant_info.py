"""``participant_info:``: the participant form's fields, read and checked at load time."""

from __future__ import annotations

import re

import pytest

from experiment.files.errors import InputError
from experiment.protocol import load_protocol, protocol_to_yaml
from experiment.protocol.participants import InfoField

BASE = """\
name: form
blocks:
  - {name: main, profiles: [fast]}
participant_info:
"""


def test_fields_are_read_with_their_types(write):
    p = load_protocol(
        write(
            BASE
            + """\
  - {id: age, type: integer, label: Âge, required: true, min: 18, max: 99}
  - {id: sex, type: choice, choices: [f, m, autre]}
  - {id: notes}
"""
        )
    )
    assert p.participant_info == (
        InfoField("age", "integer", "Âge", (), True, 18.0, 99.0),
        InfoField("sex", "choice", "", ("f", "m", "autre")),
        InfoField("notes", "text"),
    )
    again = load_protocol(write(protocol_to_yaml(p), "again.yaml"))
    assert again.participant_info == p.participant_info


@pytest.mark.parametrize(
    ("field", "message"),
    [
        ("{id: Age}", "participant_info[0].id: expected a lower-case name"),
        ("{id: participant_id}", "participant_info[0].id: expected a lower-case name"),
        ("{id: sex, type: choice}", "participant_info[0]: a choice field needs choices"),
        ("{id: sex, type: choice, choices: [f]}", "participant_info[0].choices: expected at least"),
        ("{id: age, type: text, min: 3}", "participant_info[0].min: only integer and number"),
        (
            "{id: age, type: integer, min: 30, max: 20}",
            "participant_info[0].max: expected at least",
        ),
        ("{id: age, type: date}", "participant_info[0].type: "),
    ],
)
def test_bad_fields_are_reported_at_their_key(write, field, message):
    with pytest.raises(InputError, match=re.escape(message)):
        load_protocol(write(BASE + f"  - {field}\n"))
