"""The human participant's answers from stick, keys and mouse; answer states."""

from __future__ import annotations

import pytest

from experiment.devices.sample import Sample
from experiment.protocol import Option, Question, Scale
from experiment.session.answers import AnswerState, snap
from experiment.session.inputs import Inputs, PointerState
from experiment.session.layout import Layout
from experiment.session.participant import HumanParticipant

CHOICE = Question("q", "choice", "Which?", options=tuple(Option(k, k.upper()) for k in "abcd"))
SLIDER = Question("s", "slider", "How much?", scale=Scale(0.0, 10.0, (0, 5, 10), ("lo", "hi")))
LIKERT = Question(
    "l",
    "likert",
    "Agree?",
    scale=Scale(1.0, 7.0, tuple(range(1, 8)), ("no", "yes"), granularity=1.0),
)
TEXT = Question("t", "text", "Describe it", max_length=5)


def inputs(keys=(), x=0.0, y=0.0, pressed=0, text="", pointer=None, now=0.0):
    return Inputs(now, Sample(now, x, y, 0.0, pressed, True), pressed, tuple(keys), text, pointer)


def test_choice_with_arrow_keys_and_enter():
    p, state = HumanParticipant(), AnswerState(CHOICE)
    p.begin_question(state, None)
    assert p.respond(state, inputs(["return"]), 0.1) is False  # nothing chosen yet
    assert p.respond(state, inputs(["down", "down"]), 0.2) is False
    assert state.choice == 1
    assert p.respond(state, inputs(["return"]), 0.3) is True
    assert state.result() == "b"


def test_choice_with_digit_keys():
    p, state = HumanParticipant(), AnswerState(CHOICE)
    p.begin_question(state, None)
    p.respond(state, inputs(["3"]), 0.1)
    assert state.result() == "c"


def test_choice_with_stick_tilts_and_the_confirm_button():
    p, state = HumanParticipant(confirm_button=2), AnswerState(CHOICE)
    p.begin_question(state, None)
    p.respond(state, inputs(y=0.9), 0.1)  # first tilt forward: the top option
    p.respond(state, inputs(y=0.9), 0.2)  # held: no repeat
    assert state.choice == 0
    p.respond(state, inputs(y=0.0), 0.3)  # back to rest re-arms
    p.respond(state, inputs(y=-0.8), 0.4)  # back: one step down
    assert state.choice == 1
    assert p.respond(state, inputs(pressed=0b001), 0.5) is False  # another button
    assert p.respond(state, inputs(pressed=0b100), 0.6) is True


def test_choice_with_the_mouse():
    layout = Layout(4 / 3)
    question = Question("q", "choice", "Which?", response="mouse", options=CHOICE.options)
    p, state = HumanParticipant(layout=layout), AnswerState(question)
    p.begin_question(state, None)
    where = layout.option_positions(4)[2]
    # the mouse is also the input device: its button is pressed with the click
    assert p.respond(state, inputs(pointer=PointerState(where, True), pressed=1), 0.1) is False
    assert state.choice == 2
    assert p.respond(state, inputs(pointer=PointerState((0.0, 0.45), True)), 0.2) is False
    from experiment.session.layout import CONFIRM_POS

    assert p.respond(state, inputs(pointer=PointerState(CONFIRM_POS, True)), 0.3) is True


def test_slider_with_the_stick_moves_at_a_rate():
    p, state = HumanParticipant(), AnswerState(SLIDER)
    p.begin_question(state, None)
    assert state.value is None
    p.respond(state, inputs(x=1.0), 0.0)
    p.respond(state, inputs(x=1.0), 0.5)  # 0.5 s at full tilt: +0.25 of the range from 0.5
    assert state.value == pytest.approx(7.5)
    p.respond(state, inputs(x=0.1), 1.0)  # inside the dead zone: no change
    assert state.value == pytest.approx(7.5)


def test_likert_with_keys_snaps_to_points():
    p, state = HumanParticipant(), AnswerState(LIKERT)
    p.begin_question(state, None)
    p.respond(state, inputs(["right"]), 0.1)
    p.respond(state, inputs(["right"]), 0.2)
    assert state.result() == 6  # from the middle (4) two steps right
    assert isinstance(state.result(), int)


def test_slider_with_the_mouse():
    layout = Layout(4 / 3)
    question = Question("s", "slider", "?", response="mouse", scale=SLIDER.scale)
    p, state = HumanParticipant(layout=layout), AnswerState(question)
    p.begin_question(state, None)
    x = layout.scale_x(0.2)
    p.respond(state, inputs(pointer=PointerState((x, 0.0), True), x=0.9), 0.1)
    assert state.value == pytest.approx(2.0)  # the device's x does not move the marker


def test_text_typing_backspace_and_limit():
    p, state = HumanParticipant(), AnswerState(TEXT)
    p.begin_question(state, None)
    p.respond(state, inputs(text="abc"), 0.1)
    p.respond(state, inputs(["backspace"]), 0.2)
    p.respond(state, inputs(text="defgh"), 0.3)
    assert state.text == "abdef"  # max_length 5
    assert p.respond(state, inputs(["return"]), 0.4) is True


def test_end_trial_on_the_end_button_or_space():
    p = HumanParticipant(end_button=1)
    assert p.end_trial(inputs(pressed=0b10), 3.0) is True
    assert p.end_trial(inputs(pressed=0b01), 3.0) is False
    assert p.end_trial(inputs(["space"]), 3.0) is True


@pytest.mark.parametrize("value, expected", [(3.26, 3.25), (-1.0, 0.0), (11.0, 10.0)])
def test_snap_to_granularity_and_range(value, expected):
    scale = Scale(0.0, 10.0, (), (), granularity=0.25)
    assert snap(value, scale) == expected


def test_scale_start_places_the_marker():
    q = Question("s", "slider", "?", scale=Scale(0.0, 1.0, (), (), start=0.3))
    assert AnswerState(q).value == 0.3


def test_instruction_text_is_reflowed_into_paragraphs():
    from experiment.session.interludes import reflow

    text = "Welcome.\n\nMove the stick\nand watch.\nSteps:\n- tilt\n2) press\n"
    assert reflow(text) == "Welcome.\n\nMove the stick and watch. Steps:\n- tilt\n2) press"


@pytest.mark.parametrize(
    "symbol, name",
    [
        ("ESCAPE", "escape"),
        ("_1", "1"),
        ("ENTER", "return"),
        ("RETURN", "return"),
        ("NUM_ENTER", "num_enter"),
        ("P", "p"),
        ("UP", "up"),
    ],
)
def test_key_names_follow_psychopy(symbol, name):
    from experiment.session.keys import key_name

    assert key_name(symbol) == name
