"""Slider: a continuous (or stepped) scale between ``min`` and ``max``."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from experiment.protocol.fields import Section, number_list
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


class SliderKind(ScaleKind):
    """``type: slider``: logs the marker's value (a float)."""

    name = "slider"
    keys = ("min", "max", "ticks", "labels", "start", "granularity", *SHARED_KEYS)

    def read(self, s: Section, base: Question, used: list[Agent]) -> Question:
        low = s.number("min", 0.0, low=-1e9, high=1e9)
        high = s.number("max", 1.0, low=-1e9, high=1e9)
        if high <= low:
            s.error("max", f"expected more than min ({low:g}), found {high:g}")
            high = low + 1
        ticks: tuple[float, ...] = (low, high)
        if s.has("ticks"):
            got = number_list(s.ck, s.data["ticks"], s.at("ticks"), low=low, high=high)
            if got is not None and (len(got) < 2 or got != sorted(set(got))):
                s.error(
                    "ticks",
                    f"expected at least 2 increasing values in [{low:g}, {high:g}], found {got}",
                )
            elif got is not None:
                ticks = tuple(got)
        granularity = s.number("granularity", 0.0, low=0, high=high - low)
        scale = Scale(low, high, ticks, labels(s, len(ticks)), start(s, low, high), granularity)
        return read_shared(s, replace(base, scale=scale))

    def to_yaml(self, q: Question) -> dict[str, Any]:
        s = q.scale
        if s is None:
            return {}
        return {
            "min": s.min,
            "max": s.max,
            "ticks": list(s.ticks),
            "labels": list(s.labels),
            "start": s.start,
            "granularity": s.granularity,
            **shared_yaml(q),
        }

    def result(self, state: Answer) -> float | None:
        return state.value


SLIDER = SliderKind()
