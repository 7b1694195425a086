"""Free text, typed on the keyboard (at most ``max_length`` characters)."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from experiment.protocol.fields import Section
from experiment.protocol.kinds.base import Answer, Canvas, Hands, QuestionKind, Responder
from experiment.protocol.schema import Agent, Question
from experiment.protocol.strings import Strings


class TextKind(QuestionKind):
    """``type: text``: logs the typed text."""

    name = "text"
    keys = ("max_length",)
    reading = "text"
    default_response = "keyboard"
    responses = ("keyboard",)
    text_entry = True

    def read(self, s: Section, base: Question, used: list[Agent]) -> Question:
        return replace(base, max_length=s.integer("max_length", 200, low=1, high=100_000))

    def to_yaml(self, q: Question) -> dict[str, Any]:
        return {"max_length": q.max_length}

    def result(self, state: Answer) -> str:
        return state.text

    def hint(self, q: Question, strings: Strings) -> str:
        return strings.text_hint

    def draw(self, canvas: Canvas, state: Answer) -> None:
        canvas.text_field(state)

    def confirm_box(self, q: Question) -> bool:
        return False

    def edit(self, hands: Hands, state: Answer, inputs: Any, dt: float, stick: bool) -> None:
        hands.type_text(state, inputs)

    def simulate(
        self, responder: Responder, q: Question, judgement: Any, rng: np.random.Generator
    ) -> str:
        return responder.describe(q, judgement)

    def enter(self, state: Answer, planned: Any) -> None:
        state.text = planned

    def scripted(self, q: Question, text: str) -> str:
        if len(text) > q.max_length:
            raise ValueError(
                f"expected at most {q.max_length} characters for '{q.id}', found {len(text)}"
            )
        return text


TEXT = TextKind()
