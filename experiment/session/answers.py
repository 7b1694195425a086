"""The state of one question being answered, and the value it logs."""

from __future__ import annotations

from dataclasses import dataclass

from experiment.protocol.kinds import kind_of
from experiment.protocol.schema import Question, Scale


@dataclass
class AnswerState:
    """What the participant has selected so far for ``question``.

    ``choice`` is the highlighted option index (choice questions), ``value``
    the marker position on the scale (slider, likert; None = not placed yet)
    and ``text`` the typed answer (text questions).
    """

    question: Question
    choice: int | None = None
    value: float | None = None
    text: str = ""

    def __post_init__(self) -> None:
        scale = self.question.scale
        if scale is not None and self.value is None and scale.start is not None:
            self.value = float(scale.start)

    @property
    def ready(self) -> bool:
        """Whether there is something to confirm (the question kind's rule)."""
        return kind_of(self.question).ready(self)

    @property
    def scale(self) -> Scale:
        """The question's scale (slider and Likert questions only)."""
        s = self.question.scale
        if s is None:
            raise ValueError(f"question '{self.question.id}' has no scale")
        return s

    def set_fraction(self, fraction: float) -> None:
        """Place the scale marker at ``fraction`` (0..1) of the range, snapped."""
        s = self.scale
        self.value = snap(s.min + (s.max - s.min) * min(1.0, max(0.0, fraction)), s)

    def fraction(self) -> float | None:
        """Where the marker is, as a fraction of the scale (None: not placed)."""
        s = self.scale
        if self.value is None or s.max == s.min:
            return None
        return (self.value - s.min) / (s.max - s.min)

    def result(self) -> str | float | int | None:
        """The logged answer: option id, number (int for Likert), or text (the kind's rule)."""
        return kind_of(self.question).result(self)


def snap(value: float, scale: Scale) -> float:
    """Clamp ``value`` to the scale and round it to its granularity (0 = continuous)."""
    value = min(scale.max, max(scale.min, value))
    g = scale.granularity
    if g and g > 0:
        value = scale.min + round((value - scale.min) / g) * g
        value = min(scale.max, max(scale.min, value))
    return float(round(value, 10))
