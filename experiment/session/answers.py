"""The state of one question being answered, and the value it logs."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass
class AnswerState:
    """What the participant has selected so far for ``question``.

    ``choice`` is the highlighted option index (choice questions), ``value``
    the marker position on the scale (slider, likert; None = not placed yet)
    and ``text`` the typed answer (text questions).
    """

    question: Any  # experiment.protocol.Question
    choice: int | None = None
    value: float | None = None
    text: str = ""

    def __post_init__(self) -> None:
        scale = self.question.scale
        if scale is not None and self.value is None and scale.start is not None:
            self.value = float(scale.start)

    @property
    def ready(self) -> bool:
        """Whether there is something to confirm."""
        kind = self.question.type
        if kind == "choice":
            return self.choice is not None
        if kind in ("slider", "likert"):
            return self.value is not None
        return True

    def set_fraction(self, fraction: float) -> None:
        """Place the scale marker at ``fraction`` (0..1) of the range, snapped."""
        s = self.question.scale
        self.value = snap(s.min + (s.max - s.min) * min(1.0, max(0.0, fraction)), s)

    def fraction(self) -> float | None:
        s = self.question.scale
        if self.value is None or s.max == s.min:
            return None
        return (self.value - s.min) / (s.max - s.min)

    def result(self) -> str | float | int | None:
        """The logged answer: option id, number (int for Likert), or text."""
        kind = self.question.type
        if kind == "choice":
            return None if self.choice is None else self.question.options[self.choice].id
        if kind == "likert":
            return None if self.value is None else int(round(self.value))
        if kind == "slider":
            return self.value
        return self.text


def snap(value: float, scale: Any) -> float:
    """Clamp ``value`` to the scale and round it to its granularity (0 = continuous)."""
    value = min(scale.max, max(scale.min, value))
    g = scale.granularity
    if g and g > 0:
        value = scale.min + round((value - scale.min) / g) * g
        value = min(scale.max, max(scale.min, value))
    return float(round(value, 10))
