"""What the two scale kinds (slider, Likert) share: a marker on a numeric scale."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np

from experiment.protocol.fields import Section, string_list
from experiment.protocol.kinds.base import Answer, Canvas, Hands, QuestionKind, Responder
from experiment.protocol.schema import Question
from experiment.protocol.strings import Strings

#: What a scale may say it rates (``measures:``), in any language of the prompt: the
#: simulated participant answers it from the face it saw; other scales get the middle.
MEASURES: tuple[str, ...] = ("expressivity", "speed", "valence")
#: Keys both scale kinds have besides their own.
SHARED_KEYS: tuple[str, ...] = ("show_value", "measures")


def read_shared(s: Section, q: Question) -> Question:
    """``show_value`` and ``measures`` of a scale question."""
    measures = None if s.data.get("measures") is None else s.choice("measures", "", MEASURES)
    return replace(q, show_value=s.boolean("show_value", False), measures=measures or None)


def shared_yaml(q: Question) -> dict[str, Any]:
    return {"show_value": q.show_value, "measures": q.measures}


def value_text(q: Question, value: float) -> str:
    """The marker's value as shown: rounded to the scale's step (granularity, else 1/100)."""
    s = q.scale
    assert s is not None
    step = s.granularity or (s.max - s.min) / 100
    decimals = max(0, -math.floor(math.log10(step) + 1e-9)) if step > 0 else 2
    shown = round(round(value / step) * step, decimals) if step > 0 else value
    return f"{shown:.{decimals}f}"


class ScaleKind(QuestionKind):
    """A marker on a scale: ready once placed; the simulated participant gives a fraction."""

    reading = "numeric"

    def ready(self, state: Answer) -> bool:
        return state.value is not None

    def hint(self, q: Question, strings: Strings) -> str:
        return str(getattr(strings, f"scale_hint_{q.response}"))

    def draw(self, canvas: Canvas, state: Answer) -> None:
        canvas.scale_bar(state)

    def edit(self, hands: Hands, state: Answer, inputs: Any, dt: float, stick: bool) -> None:
        hands.move_marker(state, inputs, dt, stick)

    def simulate(
        self, responder: Responder, q: Question, judgement: Any, rng: np.random.Generator
    ) -> float:
        return responder.rate(q, judgement, rng)

    def enter(self, state: Answer, planned: Any) -> None:
        state.set_fraction(planned)

    def scripted(self, q: Question, text: str) -> float:
        """A number on the scale, as a fraction of it (snapped when entered)."""
        s = q.scale
        assert s is not None
        try:
            value = float(text)
        except ValueError:
            value = float("nan")
        if not s.min <= value <= s.max:
            raise ValueError(
                f"expected a number in [{s.min:g}, {s.max:g}] for '{q.id}', found {text!r}"
            )
        return (value - s.min) / ((s.max - s.min) or 1.0)


def labels(s: Section, n_ticks: int) -> tuple[str, ...]:
    """``labels``: none, the two ends, or one per tick."""
    if not s.has("labels"):
        return ()
    got = string_list(s.ck, s.data["labels"], s.at("labels"))
    if got is None:
        return ()
    if len(got) not in (0, 2, n_ticks):
        s.error("labels", f"expected 2 end labels or one per tick ({n_ticks}), found {len(got)}")
        return ()
    return tuple(got)


def start(s: Section, low: float, high: float) -> float | None:
    """``start``: where the marker starts (None: no marker until it is moved)."""
    if s.data.get("start") is None:
        return None
    return s.number("start", None, low=low, high=high)
