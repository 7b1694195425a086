"""The confirm/deny keys of the Escape screen come from the protocol's strings (#14)."""

from __future__ import annotations

import re

import pytest

from experiment.files.errors import InputError
from experiment.protocol import load_protocol


def test_french_keys_are_read(write):
    text = "name: p\nblocks:\n  - {name: main, profiles: [fast]}\nstrings: {escape_yes: o}\n"
    p = load_protocol(write(text))
    assert (p.strings.escape_yes, p.strings.escape_no) == ("o", "n")


@pytest.mark.parametrize(
    ("strings", "message"),
    [
        ("{escape_yes: Oui}", "strings.escape_yes: expected a key name like y, o or return"),
        ("{escape_yes: escape}", "strings.escape_yes: expected a key name"),
        ("{escape_yes: n}", "strings.escape_no: expected another key than escape_yes ('n')"),
        ("{escape_confirm: 'Press {oui}'}", "unknown placeholder {oui}"),
    ],
)
def test_bad_confirm_keys_are_reported(write, strings, message):
    text = f"name: p\nblocks:\n  - {{name: main, profiles: [fast]}}\nstrings: {strings}\n"
    with pytest.raises(InputError, match=re.escape(message)):
        load_protocol(write(text))
