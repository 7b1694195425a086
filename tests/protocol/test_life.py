"""The protocol's ``life:`` section (issue #10, deliverable 5): forms, ranges, located errors."""

from __future__ import annotations

from pathlib import Path

import pytest

from experiment.files.errors import InputError
from experiment.life import LIFE_OFF, LifeSettings
from experiment.protocol import load_protocol, protocol_to_yaml

BASE = "name: r\nblocks:\n  - name: main\n    trials: [slow, fast]\n"
SHIPPED = Path(__file__).resolve().parents[2] / "protocols"


def load(tmp_path, extra: str):
    path = tmp_path / "r.yaml"
    path.write_text(BASE + extra)
    return load_protocol(path)


def problems(tmp_path, extra: str) -> list[str]:
    with pytest.raises(InputError) as info:
        load(tmp_path, extra)
    return [str(p) for p in info.value.problems]


@pytest.mark.parametrize(
    ("extra", "enabled"),
    [
        ("", False),
        ("life: off\n", False),
        ("life: on\n", True),
        ("life: false\n", False),
        ("life: {}\n", True),
        ("life: {enabled: false}\n", False),
        ("life: {gaze: false}\n", True),
    ],
)
def test_the_forms_of_the_key(tmp_path, extra, enabled):
    assert load(tmp_path, extra).life.enabled is enabled


def test_a_mapping_sets_each_part(tmp_path):
    life = load(
        tmp_path,
        "life:\n  blink_interval: [3, 5]\n  blink_duration: 0.2\n"
        "  gaze: false\n  breathing_rate: 0.3\n",
    ).life
    assert life == LifeSettings(
        enabled=True, blink_interval=(3.0, 5.0), blink_duration=0.2, gaze=False, breathing_rate=0.3
    )


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (
            "life: {blink_interval: [6, 2]}\n",
            "r.yaml:5:24: life.blink_interval: expected [shortest, longest] with shortest <= "
            "longest, found [6, 2]",
        ),
        (
            "life: {blink_interval: [0.1, 2]}\n",
            "r.yaml:5:25: life.blink_interval[0]: expected a number in [0.5, 60], found 0.1",
        ),
        (
            "life: {blink_duration: 2}\n",
            "r.yaml:5:24: life.blink_duration: expected a number in [0.05, 0.5], found 2",
        ),
        (
            "life: {blink_interval: [0.6, 1], blink_duration: 0.4}\n",
            "r.yaml:5:50: life.blink_duration: expected at most half the shortest blink interval "
            "(0.3 s), found 0.4",
        ),
        (
            "life: {gaze_amplitude: 30}\n",
            "r.yaml:5:24: life.gaze_amplitude: expected a number in [0, 10], found 30",
        ),
        (
            "life: {fixation: [1]}\n",
            "r.yaml:5:18: life.fixation: expected a list of 2 numbers, found a list of 1 item",
        ),
        ("life: {breathing: maybe}\n", "r.yaml:5:19: life.breathing: expected true or false"),
        (
            "life: {blinks: true}\n",
            "r.yaml:5:8: life.blinks: unknown key 'blinks' (did you mean 'blink'?)",
        ),
        ("life: sometimes\n", "r.yaml:5:7: life: expected on, off or a mapping of enabled,"),
    ],
)
def test_problems_are_located(tmp_path, extra, message):
    found = problems(tmp_path, extra)
    assert len(found) == 1 and message in found[0], found  # FILE:LINE:COL: key path: ...


def test_life_goes_through_protocol_to_yaml(tmp_path):
    proto = load(tmp_path, "life: {blink_interval: [3, 5], breathing: false}\n")
    again = tmp_path / "again.yaml"
    again.write_text(protocol_to_yaml(proto))
    assert load_protocol(again).life == proto.life


def test_the_shipped_demo_lives_and_the_replication_is_static():
    assert load_protocol(SHIPPED / "demo.yaml").life == LifeSettings(enabled=True)
    assert load_protocol(SHIPPED / "courgeon2008.yaml").life == LIFE_OFF
