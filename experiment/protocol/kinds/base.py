"""What every question kind provides, and the interfaces it works through.

A :class:`QuestionKind` is one object per question type (``choice``,
``slider``, ``likert``, ``text``) that holds everything about that type:

- **schema and validation**: its YAML keys and :meth:`~QuestionKind.read`
  (from a protocol's question section to a :class:`Question`), and
  :meth:`~QuestionKind.to_yaml` (back);
- **answer rules**: when an answer is ready to confirm and the value it logs;
- **drawer**: which widget of the screen shows it (:class:`Canvas`);
- **the participant's hands**: which input rule edits it (:class:`Hands`);
- **simulated responder**: what the simulated participant answers (:class:`Responder`);
- **the analysis' reading** of its ``trials.csv`` column (:attr:`~QuestionKind.reading`).

The kinds know no window, device or runner: the screen, the participant
and the simulated participant pass themselves in through the small
interfaces below.
"""

from __future__ import annotations

from typing import Any, ClassVar, Protocol

import numpy as np

from experiment.protocol.fields import Section
from experiment.protocol.schema import RESPONSE_DEVICES, Agent, Question
from experiment.protocol.strings import Strings

#: How the analysis reads a kind's answer column.
READINGS: tuple[str, ...] = ("categorical", "numeric", "text")


class Answer(Protocol):
    """The state of one question being answered (``experiment.session.answers.AnswerState``)."""

    question: Question
    choice: int | None
    value: float | None
    text: str

    def set_fraction(self, fraction: float) -> None: ...

    def fraction(self) -> float | None: ...


class Canvas(Protocol):
    """The question widgets a screen draws (``state`` is the screen's answer state)."""

    def option_list(self, state: Any) -> None: ...

    def scale_bar(self, state: Any) -> None: ...

    def text_field(self, state: Any) -> None: ...


class Hands(Protocol):
    """The participant's input rules, one per widget (``HumanParticipant``)."""

    def pick_option(self, state: Any, inputs: Any, stick: bool) -> None: ...

    def move_marker(self, state: Any, inputs: Any, dt: float, stick: bool) -> None: ...

    def type_text(self, state: Any, inputs: Any) -> None: ...


class Responder(Protocol):
    """The simulated participant's answers, one per kind of decision."""

    def choose(self, question: Question, judgement: Any, rng: np.random.Generator) -> int: ...

    def rate(self, question: Question, judgement: Any, rng: np.random.Generator) -> float: ...

    def describe(self, question: Question, judgement: Any) -> str: ...


class QuestionKind:
    """Base of the question kinds: the defaults every kind shares."""

    name: ClassVar[str]
    #: YAML keys of this kind, besides ``id``, ``type``, ``prompt`` and ``response``.
    keys: ClassVar[tuple[str, ...]]
    #: ``categorical`` (option ids), ``numeric`` (numbers) or ``text`` (free text).
    reading: ClassVar[str]
    default_response: ClassVar[str] = "stick"
    responses: ClassVar[tuple[str, ...]] = RESPONSE_DEVICES
    #: Typed answers: the pause key is a letter, only the keyboard confirms.
    text_entry: ClassVar[bool] = False

    def read(self, s: Section, base: Question, used: list[Agent]) -> Question:
        """The question of this kind from its section (problems go to ``s``)."""
        raise NotImplementedError

    def to_yaml(self, q: Question) -> dict[str, Any]:
        """This kind's keys of ``q`` as YAML data (loadable again by :meth:`read`)."""
        raise NotImplementedError

    def ready(self, state: Answer) -> bool:
        """Whether there is something to confirm."""
        return True

    def result(self, state: Answer) -> str | float | int | None:
        """The logged answer."""
        raise NotImplementedError

    def hint(self, q: Question, strings: Strings) -> str:
        """The instruction line under the question."""
        raise NotImplementedError

    def draw(self, canvas: Canvas, state: Answer) -> None:
        """Draw the answer widget (the prompt, confirm box and hint are the screen's)."""
        raise NotImplementedError

    def confirm_box(self, q: Question) -> bool:
        """Whether a *Confirm* box is drawn (answers given with the mouse)."""
        return q.response == "mouse"

    def edit(self, hands: Hands, state: Answer, inputs: Any, dt: float, stick: bool) -> None:
        """Apply this frame's inputs to the answer."""
        raise NotImplementedError

    def simulate(
        self, responder: Responder, q: Question, judgement: Any, rng: np.random.Generator
    ) -> Any:
        """What the simulated participant will answer."""
        raise NotImplementedError

    def enter(self, state: Answer, planned: Any) -> None:
        """Put the simulated participant's planned answer into the answer state."""
        raise NotImplementedError

    def scripted(self, q: Question, text: str) -> Any:
        """The planned answer (as :meth:`enter` takes it) of an answer written as logged.

        ``text`` is what ``trials.csv`` would hold (option id, number, text);
        raises ValueError saying what was expected.
        """
        raise NotImplementedError
