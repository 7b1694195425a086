"""The complete example of docs/protocols.md is a valid protocol with the documented values."""

from __future__ import annotations

import re
from pathlib import Path

from experiment.protocol import load_protocol, make_plan

DOC = Path(__file__).resolve().parents[2] / "docs" / "protocols.md"


def _example() -> str:
    blocks = re.findall(r"```yaml\n(.*?)```", DOC.read_text(encoding="utf-8"), re.S)
    return next(b for b in blocks if b.startswith("name: my_study"))


def test_the_complete_example_loads(write):
    p = load_protocol(write(_example()))
    assert [b.name for b in p.blocks] == ["practice", "main"]
    assert [q.id for q in p.questions] == [
        "profile_choice",
        "mood",
        "expressivity",
        "liking",
        "comment",
    ]
    assert p.question("comment").response == "keyboard"
    assert p.strings.confirm == "Valider"
    assert (p.strings.escape_yes, p.strings.escape_no) == ("o", "n")
    assert p.instructions.break_every == 6
    assert p.label_names == ("condition",)
    assert [f.id for f in p.participant_info] == ["age", "handedness", "notes"]
    assert p.triggers is not None and p.triggers.codes["trial_start"] == 10
    assert p.question("expressivity").measures == "expressivity"


def test_the_complete_example_can_be_planned(write):
    plan = make_plan(load_protocol(write(_example())), "7")
    assert len(plan.trials) == 1 + 2 * 3
    assert plan.n_cells == 2
