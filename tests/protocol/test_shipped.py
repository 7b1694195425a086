"""The protocols shipped in protocols/, checked against the real profiles and faces."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from experiment.cli import main
from experiment.protocol import load_protocol, make_plan, protocol_to_yaml

PROTOCOLS = Path(__file__).resolve().parents[2] / "protocols"
SIX = {"low_expressivity", "high_expressivity", "slow", "fast", "negative", "positive"}


@pytest.fixture(autouse=True)
def _real_tree(monkeypatch):
    monkeypatch.delenv("PADLAB_HOME", raising=False)


def test_validate_accepts_every_shipped_protocol(capsys):
    files = sorted(str(p) for p in PROTOCOLS.glob("*.yaml"))
    assert len(files) >= 3
    assert main(["validate", *files]) == 0, capsys.readouterr().err


@pytest.mark.parametrize("name", ["demo", "courgeon2008", "mouse_pilot"])
def test_resolved_yaml_loads_again(name, tmp_path):
    p = load_protocol(PROTOCOLS / f"{name}.yaml")
    (tmp_path / "protocol.yaml").write_text(protocol_to_yaml(p))
    again = load_protocol(tmp_path / "protocol.yaml")
    assert protocol_to_yaml(again).split("\n", 2)[2] == protocol_to_yaml(p).split("\n", 2)[2]


def test_demo_shows_each_profile_once_in_short_trials():
    p = load_protocol(PROTOCOLS / "demo.yaml")
    plan = make_plan(p, "1")
    assert Counter(t.profile for t in plan.trials) == dict.fromkeys(SIX, 1)
    assert 4 <= p.trial.duration <= 6 and p.trial.end == "time"
    assert [q.type for q in p.questions] == ["choice", "slider"]
    assert {o.id for o in p.questions[0].options} == SIX
    # exploration + centre gate for six trials: about 35 s of the two-minute budget
    assert len(plan.trials) * (p.trial.duration + p.trial.centre_gate.hold) < 60


def test_courgeon2008_is_the_full_replication():
    p = load_protocol(PROTOCOLS / "courgeon2008.yaml")
    practice, main_block = p.blocks
    assert practice.practice and [p.agents[a].profile for a in practice.agents] == ["neutral"]
    assert main_block.order == "balanced_latin_square" and main_block.repetitions == 3
    assert {p.agents[a].profile for a in main_block.agents} == SIX
    assert (p.trial.duration, p.trial.end) == (30.0, "time")
    assert [(q.id, q.type) for q in p.questions] == [
        ("profile_choice", "choice"),
        ("expressivity", "slider"),
        ("speed", "slider"),
        ("valence", "slider"),
    ]
    assert {o.id for o in p.questions[0].options} == SIX


def test_courgeon2008_plan_is_stable_and_balanced():
    p = load_protocol(PROTOCOLS / "courgeon2008.yaml")
    assert make_plan(p, "1") == make_plan(load_protocol(PROTOCOLS / "courgeon2008.yaml"), "1")
    plans = [make_plan(p, str(k)) for k in range(1, 7)]
    assert {plan.n_cells for plan in plans} == {6}
    firsts = [[t.profile for t in plan.trials[1:7]] for plan in plans]
    assert all({row[pos] for row in firsts} == SIX for pos in range(6))
    assert all(len(plan.trials) == 19 for plan in plans)


def test_mouse_pilot_uses_the_mouse():
    p = load_protocol(PROTOCOLS / "mouse_pilot.yaml")
    assert p.input.source == "mouse"
    assert p.question("profile_choice").response == "mouse"
    assert p.display.fullscreen is False
