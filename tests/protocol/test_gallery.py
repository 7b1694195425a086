"""A gallery of bad protocol files (tests/protocol/gallery/), each with its exact messages.

Every message is ``LINE:COL: key.path: what was expected, what was found``; the
file name in front is checked by ``test_messages_name_the_file``. ``{gallery}``
and ``{home}`` stand for the gallery folder and the test's PADlab home.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from experiment.cli import main
from experiment.files.errors import InputError
from experiment.protocol import load_protocol
from experiment.protocol.strings import string_keys

GALLERY = Path(__file__).parent / "gallery"

EXPECTED: dict[str, list[str]] = {
    "agent_specs": [
        "3:6: agents.A: expected a profile name or a mapping with profile (and face), "
        "found number 3",
        "4:22: agents.B.colour: unknown key 'colour'; allowed keys: profile, face, labels",
    ],
    "axis_used_twice": [
        "3:36: input.axis_map.arousal: stick axis x already drives pleasure; each of x, "
        "y, z must drive exactly one PAD axis",
    ],
    "bad_name": [
        "1:7: name: expected letters, digits, '_', '-' or '.' (it names the data "
        "folder), found string 'my study'",
    ],
    "bad_hid_ids": [
        "3:11: input.source: hid:VID:PID: expected VID:PID in hexadecimal like 044F:B10A, "
        "found '044G:1'",
    ],
    "bad_source": [
        "3:11: input.source: expected one of hid, hid:VID:PID (hexadecimal), joystick, "
        "joystick:N, mouse, scripted:FILE, simulated; found string 'joystik' "
        "(did you mean 'joystick'?)",
    ],
    "choice_one_option": [
        "8:14: questions[0].options: expected at least 2 item(s), found 1",
    ],
    "display_values": [
        "3:9: display.size: expected a list of 2 numbers, found a list of 1 item(s)",
        "4:15: display.background: expected '#rrggbb' or [r, g, b] in [-1, 1], found string 'grey'",
        "5:10: display.units: expected one of height, norm, pix, deg, cm; found string "
        "'pixels' (did you mean 'pix'?)",
        "6:23: display.monitor.width_cm: expected a number in (0, 10000], found 0",
    ],
    "duplicate_block_names": [
        "4:12: blocks[1].name: duplicate block name 'main' (also blocks[0])",
    ],
    "duplicate_options": [
        "9:7: questions[0].options: duplicate option id 'a' (options[0] and options[1]); "
        "each option needs its own id",
        "9:7: questions[0].options: duplicate option label 'First' (options[0] and "
        "options[2]); each option needs its own label",
    ],
    "duplicate_question_ids": [
        "6:10: questions[1].id: duplicate question id 'rating' (also questions[0])",
    ],
    "duration_with_button_end": [
        "5:13: trial.duration: has no effect with end: button (no time limit); use end: "
        "either for a button with a time limit",
    ],
    "external_face_without_osc": [
        "5:18: streams.external_face: needs streams.osc (the external face is driven over OSC)",
    ],
    "fixed_order_repeats": [
        "5:18: blocks[0].constraints: the fixed order repeats an agent at trials 2 and 3 "
        "of the block, against no_immediate_repeat",
    ],
    "impossible_no_repeat": [
        "6:18: blocks[0].constraints: no_immediate_repeat is impossible: one agent has 3 "
        "of the 4 trials; without immediate repetition it could have at most 2",
    ],
    "instructions_unknown_block": [
        "6:5: instructions.blocks.mian: no block 'mian' (did you mean 'main'?); blocks: main",
    ],
    "key_for_other_type": [
        "5:43: questions[0].points: 'points' is not a key of a slider question (it is "
        "for likert); a slider question takes: min, max, ticks, labels, start, "
        "granularity, show_value, measures",
    ],
    "latin_with_duplicates": [
        "4:13: blocks[0].trials: a latin_square needs each agent once (use repetitions "
        "to repeat); listed more than once: slow",
    ],
    "likert_points": [
        "5:51: questions[0].points: expected an integer in [2, 11], found 20",
    ],
    "min_duration_too_long": [
        "6:17: trial.min_duration: expected at most duration (10 s), found 12",
    ],
    "min_duration_with_time_end": [
        "6:17: trial.min_duration: has no effect with end: time (the button cannot end "
        "the trial); use end: either or end: button",
    ],
    "missing_calibration": [
        "3:16: input.calibration: the calibration file {gallery}/files/nowhere.yaml does not exist",
    ],
    "missing_script": [
        "3:11: input.source: the scripted input file {gallery}/files/nothing.csv does not exist",
    ],
    "negative_duration": [
        "5:13: trial.duration: expected a number in (0, 3600], found -5",
    ],
    "no_trials": [
        "2:9: blocks: expected at least 1 item(s), found 0",
    ],
    "options_shorthand_typo": [
        "5:57: questions[0].options: expected a list of options or one of profiles, "
        "agents, found string 'profile' (did you mean 'profiles'?)",
    ],
    "order_typo": [
        "5:12: blocks[0].order: expected one of fixed, random, latin_square, "
        "balanced_latin_square; found string 'rand' (did you mean 'random'?)",
    ],
    "profile_of_two_agents": [
        "6:29: blocks[0].profiles[0]: profile 'slow' is shown by several agents (A, B); "
        "list the agents you mean under 'trials' instead",
    ],
    "profile_under_trials": [
        "6:30: blocks[0].trials[1]: no agent 'slow'; agents: A, B; 'slow' is the profile of A: "
        "list agent labels under trials, or profile names under profiles",
    ],
    "profile_without_agent": [
        "5:35: blocks[0].profiles[1]: no agent shows profile 'fast'; agents: A (slow)",
    ],
    "question_ids": [
        "5:10: questions[0].id: 'duration' is a trials.csv column already; reserved: "
        "trial, block, practice, profile, agent, face, start_time, end_time, duration, "
        "n_frames, dropped_frames, end_reason",
        "6:10: questions[1].id: expected a name of letters, digits and _ (it becomes a "
        "trials.csv column), found string 'my answer'",
    ],
    "question_rt_collision": [
        "6:10: questions[1].id: question id 'speed_rt' clashes with questions[0]: both "
        "would write the trials.csv column 'speed_rt'",
    ],
    "question_type_typo": [
        "5:19: questions[0].type: expected one of choice, slider, likert, text; found "
        "string 'slidr' (did you mean 'slider'?)",
    ],
    "repetitions_zero": [
        "3:47: blocks[0].repetitions: expected an integer in [1, 1000], found 0",
    ],
    "seed_and_version": [
        "2:7: seed: expected an integer in [0, inf), found -1",
        "3:10: version: expected a version like 1 or '1.2', found a list of 2 item(s)",
    ],
    "single_option_shorthand": [
        "5:59: questions[0].options: 'options: profiles' gives 1 option(s) (the main blocks "
        "use 1 profile); a choice needs at least 2: list the options",
    ],
    "single_agent_no_repeat": [
        "7:18: blocks[0].constraints: no_immediate_repeat is impossible: one agent has 3 "
        "of the 3 trials; without immediate repetition it could have at most 2",
    ],
    "slider_labels": [
        "5:71: questions[0].labels: expected 2 end labels or one per tick (3), found 4",
    ],
    "slider_range": [
        "5:56: questions[0].max: expected more than min (1), found 1",
    ],
    "strings": [
        "5:3: strings.confrim: unknown key 'confrim' (did you mean 'confirm'?); allowed "
        f"keys: {', '.join(string_keys())}",
        "6:16: strings.trial_title: unknown placeholder {totl} (did you mean 'total'?); "
        "allowed: {total}, {trial}",
        "7:10: strings.pause: unknown placeholder {now}; this text takes no placeholders "
        "(write {{ and }} for literal braces)",
    ],
    "text_with_stick": [
        "5:59: questions[0].response: a text question is answered with the keyboard, found 'stick'",
    ],
    "trials_and_profiles": [
        "3:5: blocks[0]: expected exactly one of 'trials' (a list of agents) or "
        "'profiles' (profiles x repetitions), found both",
    ],
    "unknown_agent": [
        "6:33: blocks[0].trials[1]: no agent 'Berta' (did you mean 'Bert'?); agents: Anna, Bert",
    ],
    "unknown_face": [
        "3:28: agents.A.face: no face 'roundd' (did you mean 'round'?); known faces in "
        "{home}/stimuli/faces: default, round",
    ],
    "unknown_profile": [
        "3:16: agents.A.profile: no profile 'slwo' (did you mean 'slow'?); known "
        "profiles in {home}/profiles: fast, high_expressivity, low_expressivity, "
        "negative, neutral, positive, slow",
    ],
    "unknown_top_key": [
        "1:1: (top level): missing required key 'blocks'",
        "2:1: blokcs: unknown key 'blokcs' (did you mean 'blocks'?); allowed keys: name, "
        "blocks, version, seed, description, display, input, agents, trial, questions, "
        "instructions, strings, streams, participant_info, triggers, life",
    ],
    "yaml_booleans": [
        "9:14: questions[0].labels[0]: expected a string, found boolean False; YAML reads "
        "unquoted yes, no, on, off, true and false as booleans: put the text in quotes",
    ],
    "yaml_duplicate_key": [
        "3:1: duplicate key 'seed'",
    ],
    "yaml_syntax": [
        "4:1: invalid YAML: expected ',' or '}', but got '<stream end>'",
    ],
}


def _messages(path: Path, home: Path) -> list[str]:
    with pytest.raises(InputError) as info:
        load_protocol(path)
    out = []
    for problem in info.value.problems:
        text = str(problem)
        if text.startswith(f"{path}:"):
            text = text[len(f"{path}:") :]
        out.append(text.replace(str(GALLERY.resolve()), "{gallery}").replace(str(home), "{home}"))
    return out


def test_every_gallery_file_has_expectations():
    assert sorted(p.stem for p in GALLERY.glob("*.yaml")) == sorted(
        [*EXPECTED, "invalid_profile_file", "invalid_calibration", "invalid_script"]
    )


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_gallery_messages(name: str, home: Path):
    assert _messages(GALLERY / f"{name}.yaml", home) == EXPECTED[name]


def test_invalid_profile_file_reports_the_reference_and_the_profile_problems(home: Path):
    got = _messages(GALLERY / "invalid_profile_file.yaml", home)
    assert (
        "3:16: agents.A.profile: the profile file {gallery}/files/broken_profile.yaml is "
        "invalid (problems listed under its name)"
    ) in got
    assert (
        "{gallery}/files/broken_profile.yaml:3:8: defaults.inc: "
        "expected a number in (0, 1], found 2"
    ) in got


def test_invalid_calibration_file_is_checked_by_the_devices_loader(home: Path):
    got = _messages(GALLERY / "invalid_calibration.yaml", home)
    assert (
        "3:16: input.calibration: the calibration file {gallery}/files/broken_calibration.yaml"
        " is invalid (problems listed under its name)"
    ) in got
    assert any(
        m.startswith("{gallery}/files/broken_calibration.yaml:3:28: axes.x.dead_zone") for m in got
    )


def test_invalid_scripted_input_is_checked_by_the_devices_loader(home: Path):
    assert _messages(GALLERY / "invalid_script.yaml", home) == [
        "{gallery}/files/bad_moves.csv:3:5: x: expected a number in [-1, 1], found '2'",
        "3:11: input.source: the scripted input file {gallery}/files/bad_moves.csv is invalid "
        "(problems listed under its name)",
    ]


def test_messages_name_the_file(home: Path):
    path = GALLERY / "order_typo.yaml"
    with pytest.raises(InputError) as info:
        load_protocol(path)
    assert [p.file for p in info.value.problems] == [str(path)]


def test_validate_command_exits_2_with_every_message(home: Path, capsys):
    path = GALLERY / "display_values.yaml"
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.splitlines()
    assert err[:4] == [f"{path}:{m}" for m in EXPECTED["display_values"]]
    assert err[4] == "1 of 1 file(s) invalid"


def test_validate_detects_a_protocol_with_a_misspelt_blocks_key(home: Path, capsys):
    assert main(["validate", str(GALLERY / "unknown_top_key.yaml")]) == 2
    assert "did you mean 'blocks'?" in capsys.readouterr().err
