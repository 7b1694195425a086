"""Numeric ranges at validation (issue #13, item 3): what validates also runs."""

from __future__ import annotations

import pytest

from experiment.files.errors import InputError
from experiment.protocol import load_protocol

BASE = "name: r\nblocks:\n  - name: main\n    trials: [slow, fast]\n"


def first_problem(tmp_path, extra: str) -> str:
    path = tmp_path / "r.yaml"
    path.write_text(BASE + extra)
    with pytest.raises(InputError) as info:
        load_protocol(path)
    return str(info.value.problems[0])


@pytest.mark.parametrize(
    ("extra", "where", "words"),
    [
        (
            "display: {size: [99999999999999999999, 768]}\n",
            ":5:18:",
            "display.size[0]: expected an integer in [16, 16384], found number 9999999999999",
        ),
        ("display: {size: [8, 768]}\n", ":5:18:", "expected an integer in [16, 16384]"),
        ("display: {monitor: {width_cm: 1.0e+300}}\n", ":5:31:", "expected a number in (0, 10000]"),
        (
            "trial: {duration: 1.0e+12}\n",
            ":5:19:",
            "trial.duration: expected a number in (0, 3600]",
        ),
        (
            "trial: {countdown: 1000000}\n",
            ":5:20:",
            "trial.countdown: expected a number in [0, 60]",
        ),
        ("trial: {centre_gate: {hold: 1.0e+9}}\n", ":5:29:", "expected a number in [0, 60]"),
        ("input: {end_button: 100000}\n", ":5:21:", "expected an integer in [0, 63]"),
        (
            "seed: 99999999999999999999999\n",
            ":5:7:",
            "seed: expected an integer in [0, inf), found number 99999",
        ),
    ],
)
def test_out_of_range_values_are_located(tmp_path, extra, where, words):
    msg = first_problem(tmp_path, extra)
    assert where in msg and words in msg, msg


def test_repetitions_are_bounded(tmp_path):
    path = tmp_path / "r.yaml"
    path.write_text(
        "name: r\nblocks:\n  - name: main\n    trials: [slow]\n    repetitions: 100000000\n"
    )
    with pytest.raises(
        InputError,
        match=r"r\.yaml:5:18: blocks\[0\]\.repetitions: expected an "
        r"integer in \[1, 1000\]",
    ):
        load_protocol(path)


def test_in_range_values_still_load(tmp_path):
    path = tmp_path / "r.yaml"
    path.write_text(BASE + "display: {size: [1024, 768]}\ntrial: {duration: 3600}\n")
    protocol = load_protocol(path)
    assert protocol.display.size == (1024, 768) and protocol.trial.duration == 3600.0
