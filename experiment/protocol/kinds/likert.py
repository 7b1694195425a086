"""Likert scale: ``points`` integer steps from 1."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from experiment.protocol.fields import Section
from experiment.protocol.kinds.base import Answer
from experiment.protocol.kinds.scale import (
    SHARED_KEYS,
    ScaleKind,
    labels,
    read_shared,
    shared_yaml,
    start,
)
from experiment.protocol.schema import Agent, Question, Scale


class LikertKind(ScaleKind):
    """``type: likert``: logs the chosen point (an int, 1..points)."""

    name = "likert"
    keys = ("points", "labels", "start", *SHARED_KEYS)

    def read(self, s: Section, base: Question, used: list[Agent]) -> Question:
        points = s.integer("points", 7, low=2, high=11)
        ticks = tuple(float(k) for k in range(1, points + 1))
        scale = Scale(1.0, float(points), ticks, labels(s, points), start(s, 1, points), 1.0)
        return read_shared(s, replace(base, scale=scale))

    def to_yaml(self, q: Question) -> dict[str, Any]:
        s = q.scale
        if s is None:
            return {}
        return {"points": int(s.max), "labels": list(s.labels), "start": s.start, **shared_yaml(q)}

    def result(self, state: Answer) -> int | None:
        return None if state.value is None else int(round(state.value))

    def scripted(self, q: Question, text: str) -> float:
        if not text.strip().lstrip("-").isdigit():
            raise ValueError(
                f"expected a whole number from 1 to {q.scale.max if q.scale else 0:g}"
                f" for '{q.id}', found {text!r}"
            )
        return super().scripted(q, text)


LIKERT = LikertKind()
