"""The question-kind registry: one object per type, each holding all of its type's rules."""

from __future__ import annotations

import pytest

from experiment.protocol import Option, Question, Scale
from experiment.protocol.kinds import KINDS, QUESTION_TYPES, READING, kind_of
from experiment.protocol.kinds.base import QuestionKind
from experiment.protocol.strings import Strings
from experiment.session.answers import AnswerState

CHOICE = Question("c", "choice", "Which?", options=(Option("a", "A"), Option("b", "B")))
SLIDER = Question("s", "slider", "How much?", scale=Scale(0.0, 10.0, (0.0, 10.0), ()))
LIKERT = Question("l", "likert", "Agree?", scale=Scale(1.0, 5.0, (1.0, 2.0, 3.0, 4.0, 5.0), ()))
TEXT = Question("t", "text", "Say", response="keyboard", max_length=5)


def test_the_four_kinds_in_the_order_errors_list_them():
    assert QUESTION_TYPES == ("choice", "slider", "likert", "text")
    assert all(isinstance(k, QuestionKind) and k.name == name for name, k in KINDS.items())


def test_how_the_analysis_reads_each_answer_column():
    assert dict(READING) == {
        "choice": "categorical",
        "slider": "numeric",
        "likert": "numeric",
        "text": "text",
    }


@pytest.mark.parametrize(
    ("question", "keys"),
    [
        (CHOICE, {"options": [{"id": "a", "label": "A"}, {"id": "b", "label": "B"}]}),
        (
            SLIDER,
            {
                "min": 0.0,
                "max": 10.0,
                "ticks": [0.0, 10.0],
                "labels": [],
                "start": None,
                "granularity": 0.0,
                "show_value": False,
                "measures": None,
            },
        ),
        (LIKERT, {"points": 5, "labels": [], "start": None, "show_value": False, "measures": None}),
        (TEXT, {"max_length": 5}),
    ],
)
def test_each_kind_writes_its_own_keys(question, keys):
    kind = kind_of(question)
    assert kind.to_yaml(question) == keys
    assert set(keys) <= set(kind.keys)


@pytest.mark.parametrize(
    ("question", "set_to", "ready", "logged"),
    [
        (CHOICE, {"choice": 1}, True, "b"),
        (CHOICE, {}, False, None),
        (SLIDER, {"value": 2.5}, True, 2.5),
        (LIKERT, {"value": 3.4}, True, 3),  # Likert logs the nearest point, an int
        (LIKERT, {}, False, None),
        (TEXT, {"text": "hi"}, True, "hi"),
    ],
)
def test_answer_rules(question, set_to, ready, logged):
    state = AnswerState(question)
    for name, value in set_to.items():
        setattr(state, name, value)
    assert (state.ready, state.result()) == (ready, logged)


def test_hints_follow_the_kind_and_the_response_device():
    s = Strings()
    assert kind_of(CHOICE).hint(CHOICE, s) == s.choice_hint_stick
    mouse = Question("s", "slider", "?", response="mouse", scale=SLIDER.scale)
    assert kind_of(mouse).hint(mouse, s) == s.scale_hint_mouse
    assert kind_of(TEXT).hint(TEXT, s) == s.text_hint


def test_only_text_is_typed_and_has_no_confirm_box():
    mouse_text = Question("t", "text", "?", response="mouse")
    assert [k.text_entry for k in KINDS.values()] == [False, False, False, True]
    assert not kind_of(mouse_text).confirm_box(mouse_text)
    mouse_choice = Question("c", "choice", "?", response="mouse", options=CHOICE.options)
    assert kind_of(mouse_choice).confirm_box(mouse_choice)


class Recorder:
    """Canvas, hands and responder at once: records which widget rule each kind uses."""

    def __init__(self):
        self.calls: list[str] = []

    def __getattr__(self, name):
        def record(*args):
            self.calls.append(name)
            return {"choose": 1, "rate": 0.25, "describe": "calm"}.get(name)

        return record


@pytest.mark.parametrize(
    ("question", "widget", "hand", "decision", "entered"),
    [
        (CHOICE, "option_list", "pick_option", "choose", ("choice", 1)),
        (SLIDER, "scale_bar", "move_marker", "rate", ("value", 2.5)),
        (LIKERT, "scale_bar", "move_marker", "rate", ("value", 2.0)),
        (TEXT, "text_field", "type_text", "describe", ("text", "calm")),
    ],
)
def test_each_kind_picks_its_widget_hand_rule_and_simulated_decision(
    question, widget, hand, decision, entered
):
    kind, r, state = kind_of(question), Recorder(), AnswerState(question)
    kind.draw(r, state)
    kind.edit(r, state, None, 0.0, True)
    planned = kind.simulate(r, question, None, None)
    kind.enter(state, planned)
    assert r.calls == [widget, hand, decision]
    assert getattr(state, entered[0]) == entered[1]  # slider 0.25 of 0..10; likert 1 + 0.25 * 4
