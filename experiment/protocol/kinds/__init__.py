"""Question kinds as a registry: one object per question type (see :mod:`.base`).

Adding a kind: one module here with its :class:`~.base.QuestionKind` subclass
and instance, one line in :data:`KINDS`, and its tests. Everything else (the
protocol loader and writer, the screen, the participant, the simulated
participant, the analysis' reading) asks the registry.
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

from experiment.protocol.kinds.base import QuestionKind
from experiment.protocol.kinds.choice import CHOICE
from experiment.protocol.kinds.likert import LIKERT
from experiment.protocol.kinds.slider import SLIDER
from experiment.protocol.kinds.text import TEXT
from experiment.protocol.schema import Question

#: Every question kind by its ``type`` name, in the order the docs list them.
KINDS: Mapping[str, QuestionKind] = MappingProxyType(
    {k.name: k for k in (CHOICE, SLIDER, LIKERT, TEXT)}
)
#: The ``type`` values a protocol may use.
QUESTION_TYPES: tuple[str, ...] = tuple(KINDS)
#: How the analysis reads each kind's ``trials.csv`` column: ``categorical``,
#: ``numeric`` or ``text``.
READING: Mapping[str, str] = MappingProxyType({k.name: k.reading for k in KINDS.values()})


def kind_of(question: Question) -> QuestionKind:
    """The kind of ``question`` (KeyError for a type no kind has: a loader bug)."""
    return KINDS[question.type]


__all__ = ["KINDS", "QUESTION_TYPES", "READING", "QuestionKind", "kind_of"]
