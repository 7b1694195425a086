"""``padlab plan``: the trial list as a table, without running anything."""

from __future__ import annotations

import hashlib

from experiment.cli import main
from experiment.protocol.plan import derive_seed

TINY = """\
name: tiny
seed: 1
agents:
  Ann: {profile: slow}
  Bob: {profile: fast, face: round}
blocks:
  - {name: warm, practice: true, trials: [Bob]}
  - {name: main, trials: [Ann, Bob], repetitions: 2}
instructions:
  break: {every: 2}
"""


def test_plan_prints_the_table(write, capsys):
    path = write(TINY)
    assert main(["plan", str(path), "--participant", "5"]) == 0
    sha = hashlib.sha256(path.read_bytes()).hexdigest()[:12]
    assert capsys.readouterr().out.splitlines() == [
        f"protocol:         tiny (sha256 {sha})",
        f"participant:      5, session 1, seed {derive_seed(1, '5', 1)}",
        "counterbalancing: none (no Latin-square block)",
        "block 1:          'warm' (practice), 1 trial, fixed order",
        "block 2:          'main', 4 trials, fixed order",
        "",
        "#  block  practice  agent  profile  face     rep",
        "1  warm   yes       Bob    fast     round    1",
        "2  main   no        Ann    slow     default  1",
        "3  main   no        Bob    fast     round    1",
        "   -- break --",
        "4  main   no        Ann    slow     default  2",
        "5  main   no        Bob    fast     round    2",
    ]


def test_plan_shows_the_latin_row(write, capsys):
    text = TINY.replace("repetitions: 2}", "order: balanced_latin_square}")
    assert main(["plan", str(write(text)), "--participant", "P02", "--session", "3"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[1] == f"participant:      P02, session 3, seed {derive_seed(1, 'P02', 3)}"
    assert out[2] == "counterbalancing: cell 2 of 2"
    assert out[4] == "block 2:          'main', 2 trials, balanced_latin_square, row 2 of 2"
    assert [line.split()[3] for line in out[7:]] == ["Bob", "Bob", "Ann"]


def test_plan_by_name_from_the_protocols_folder(home, capsys):
    (home / "protocols").mkdir()
    (home / "protocols" / "tiny.yaml").write_text(TINY)
    assert main(["plan", "tiny", "--participant", "1"]) == 0
    assert capsys.readouterr().out.startswith("protocol:         tiny")


def test_plan_unknown_protocol_is_a_usage_error(home, capsys):
    (home / "protocols").mkdir()
    (home / "protocols" / "tiny.yaml").write_text(TINY)
    assert main(["plan", "tin", "--participant", "1"]) == 2
    assert "padlab: error: no protocol 'tin' (did you mean 'tiny'?)" in capsys.readouterr().err


def test_plan_participant_without_number_for_a_square(write, capsys):
    text = TINY.replace("repetitions: 2}", "order: latin_square}")
    assert main(["plan", str(write(text)), "--participant", "anna"]) == 2
    assert "participant ID 'anna' has no digits" in capsys.readouterr().err


def test_plan_invalid_protocol_exits_2_with_positions(write, capsys):
    path = write(TINY.replace("fixed", "").replace("[Ann, Bob]", "[Ann, Bobby]"))
    assert main(["plan", str(path), "--participant", "1"]) == 2
    assert capsys.readouterr().err.splitlines() == [
        f"{path}:8:32: blocks[1].trials[1]: no agent 'Bobby' (did you mean 'Bob'?); "
        "agents: Ann, Bob",
    ]
