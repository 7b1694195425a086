"""Loading valid protocols: defaults, shorthands, resolved references and the resolved YAML."""

from __future__ import annotations

import dataclasses
import hashlib

import pytest
import yaml

from experiment.protocol import Option, load_protocol, protocol_to_yaml
from experiment.protocol.strings import DEFAULT_END, DEFAULT_START, Strings

MINIMAL = """\
name: tiny
blocks:
  - {name: main, trials: [slow, fast]}
"""

FULL = """\
name: full
version: 2.1
seed: 99
description: Every section.
display:
  fullscreen: false
  size: [800, 600]
  screen: 1
  background: "#ff0000"
  units: deg
  monitor: {width_cm: 40, distance_cm: 57}
input:
  source: hid:044F:B10A
  axis_map: {pleasure: -y, arousal: x}
  end_button: 2
  confirm_button: 1
agents:
  Ann: slow
  Bob: {profile: fast, face: round}
  Cy: {profile: neutral}
blocks:
  - {name: warmup, practice: true, trials: [Cy]}
  - name: main
    profiles: [fast, slow]
    repetitions: 2
    order: random
    constraints: {no_immediate_repeat: true}
trial:
  duration: 20
  min_duration: 4
  end: either
  centre_gate: false
  countdown: 3
questions:
  - {id: which, type: choice, prompt: "Which?", options: profiles}
  - {id: who, type: choice, prompt: "Who?", options: agents, response: keyboard}
  - {id: mood, type: choice, prompt: "Mood?", options: [happy, {id: sad, label: Not happy}]}
  - {id: speed, type: slider, prompt: "Speed?", min: -1, max: 1, ticks: [-1, 0, 1],
     labels: [slow, medium, fast], start: 0, granularity: 0.5}
  - {id: like, type: likert, prompt: "Like?", points: 5, labels: ["no", "yes"]}
  - {id: note, type: text, prompt: "Notes?", max_length: 50}
instructions:
  start: Hello
  blocks: {main: Main part}
  break: {every: 2, text: Rest}
  end: Goodbye
strings:
  confirm: Valider
  trial_title: "Essai {trial} / {total}"
streams:
  osc: {port: 9100}
  lsl: true
  external_face: true
"""


def test_minimal_protocol_gets_the_documented_defaults(write):
    p = load_protocol(write(MINIMAL))
    assert (p.name, p.version, p.seed) == ("tiny", "1", 0)
    assert list(p.agents) == ["slow", "fast"]
    assert p.agents["fast"].profile == "fast" and p.agents["fast"].face == "default"
    assert p.blocks[0].agents == ("slow", "fast")
    assert (p.blocks[0].order, p.blocks[0].repetitions, p.blocks[0].practice) == ("fixed", 1, False)
    assert p.display.fullscreen is True and p.display.units == "height"
    assert p.input.source == "hid" and p.input.axis_map.to_dict() == {
        "pleasure": "x",
        "arousal": "y",
        "dominance": "z",
    }
    assert (p.trial.duration, p.trial.min_duration, p.trial.end) == (30.0, 0.0, "time")
    assert p.trial.centre_gate.enabled and p.trial.countdown == 0.0
    assert p.questions == ()
    assert (p.instructions.start, p.instructions.end) == (DEFAULT_START, DEFAULT_END)
    assert p.strings == Strings()
    assert p.streams.osc is None and not p.streams.lsl and not p.streams.external_face


def test_full_protocol_values(write, home):
    p = load_protocol(write(FULL))
    assert p.version == "2.1" and p.seed == 99
    assert p.display.size == (800, 600) and p.display.screen == 1
    assert p.display.background == (1.0, -1.0, -1.0)
    assert p.display.monitor.width_cm == 40 and p.display.monitor.distance_cm == 57
    assert p.input.source == "hid:044F:B10A"
    assert p.input.axis_map.to_dict() == {"pleasure": "-y", "arousal": "x", "dominance": "z"}
    assert (p.input.end_button, p.input.confirm_button) == (2, 1)
    assert p.agents["Bob"].face == "round"
    assert p.agents["Bob"].face_path == (home / "stimuli" / "faces" / "round.yaml").resolve()
    assert p.blocks[1].agents == ("Bob", "Ann") and p.blocks[1].repetitions == 2
    assert p.blocks[1].constraints.no_immediate_repeat
    assert (p.trial.duration, p.trial.min_duration, p.trial.end) == (20.0, 4.0, "either")
    assert not p.trial.centre_gate.enabled and p.trial.countdown == 3.0
    assert p.instructions.block_intro == {"main": "Main part"}
    assert (p.instructions.break_every, p.instructions.break_text) == (2, "Rest")
    assert p.instructions.end == "Goodbye"
    assert p.strings.confirm == "Valider" and p.strings.pause == Strings().pause
    assert p.streams.osc.host == "127.0.0.1" and p.streams.osc.port == 9100


def test_instruction_texts_default_to_the_strings(write):
    p = load_protocol(write(MINIMAL + "strings: {start: Bonjour, end: Au revoir}\n"))
    assert (p.instructions.start, p.instructions.end) == ("Bonjour", "Au revoir")
    assert p.instructions.break_text == Strings().break_text


def test_question_shorthands_and_scales(write):
    p = load_protocol(write(FULL))
    # options: profiles -> the profiles of the main (non-practice) blocks, in order of use.
    assert p.question("which").options == (Option("fast", "fast"), Option("slow", "slow"))
    assert p.question("which").options_from == "profiles"
    assert p.question("who").options == (Option("Bob", "Bob"), Option("Ann", "Ann"))
    assert p.question("mood").options == (Option("happy", "happy"), Option("sad", "Not happy"))
    speed = p.question("speed").scale
    assert (speed.min, speed.max, speed.ticks, speed.start, speed.granularity) == (
        -1.0,
        1.0,
        (-1.0, 0.0, 1.0),
        0.0,
        0.5,
    )
    like = p.question("like").scale
    assert (like.min, like.max, like.ticks, like.labels) == (
        1.0,
        5.0,
        (1.0, 2.0, 3.0, 4.0, 5.0),
        ("no", "yes"),
    )
    assert p.question("note").response == "keyboard" and p.question("note").max_length == 50


def test_profile_labels_use_spaces(write):
    question = "questions:\n  - {id: q, type: choice, prompt: P, options: profiles}\n"
    p = load_protocol(write(MINIMAL.replace("[slow, fast]", "[low_expressivity, slow]") + question))
    assert p.question("q").options == (
        Option("low_expressivity", "low expressivity"),
        Option("slow", "slow"),
    )


def test_numeric_agent_labels(write):
    p = load_protocol(
        write("name: n\nagents: {1: slow, 2: fast}\nblocks:\n  - {name: b, trials: [2, 1]}\n")
    )
    assert list(p.agents) == ["1", "2"] and p.blocks[0].agents == ("2", "1")


def test_protocol_is_frozen(write):
    p = load_protocol(write(MINIMAL))
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.seed = 3
    with pytest.raises(TypeError):
        p.agents["x"] = p.agents["slow"]


def test_source_path_and_sha256_of_the_bytes(write):
    path = write(MINIMAL)
    p = load_protocol(path)
    assert p.source_path == path.resolve()
    assert p.sha256 == hashlib.sha256(path.read_bytes()).hexdigest()


def test_relative_paths_are_resolved_from_the_protocol_folder(write):
    path = write(MINIMAL + "input:\n  source: scripted:moves.csv\n")
    (path.parent / "moves.csv").write_text("time,x,y,z\n0,0,0,0\n1,0.5,0,0\n")
    p = load_protocol(path)
    assert p.input.source == f"scripted:{(path.parent / 'moves.csv').resolve()}"


@pytest.mark.parametrize("text", [MINIMAL, FULL])
def test_to_yaml_loads_again_to_the_same_protocol(write, text):
    p = load_protocol(write(text))
    again = load_protocol(write(protocol_to_yaml(p), "resolved.yaml"))
    strip = {"source_path": None, "sha256": ""}
    # shorthand options come back as explicit lists: only options_from differs
    questions = tuple(dataclasses.replace(q, options_from=None) for q in p.questions)
    assert dataclasses.replace(again, **strip) == dataclasses.replace(
        p, questions=questions, **strip
    )


@pytest.mark.parametrize("order", ["random", "balanced_latin_square"])
def test_resolved_protocol_gives_the_same_plan(write, order):
    from experiment.protocol import make_plan

    p = load_protocol(write(FULL.replace("order: random", f"order: {order}")))
    again = load_protocol(write(protocol_to_yaml(p), "resolved.yaml"))
    for participant in ("1", "2", "P03"):
        assert make_plan(again, participant, 2).trials == make_plan(p, participant, 2).trials


def test_resolved_questions_list_ids_types_and_expanded_options(write):
    data = yaml.safe_load(protocol_to_yaml(load_protocol(write(FULL))))
    which = data["questions"][0]
    assert (which["id"], which["type"]) == ("which", "choice")
    assert which["options"] == [{"id": "fast", "label": "fast"}, {"id": "slow", "label": "slow"}]
    assert [q["id"] for q in data["questions"]] == ["which", "who", "mood", "speed", "like", "note"]
    assert data["agents"]["Bob"] == {"profile": "fast", "face": "round"}
