"""Who presses the buttons: the participant interface and the human implementation.

The runner asks its participant, once per frame, three kinds of question:
``continue_screen`` (leave an instruction screen?), ``end_trial`` (end the
exploration with the button?) and ``respond`` (update the answer state of a
question; True once confirmed), announced by ``begin_question``.
:class:`HumanParticipant` reads the stick, its buttons, the keyboard and the
mouse; the simulated participant (``experiment.simulate``) implements the
same methods.
"""

from __future__ import annotations

from typing import Protocol

from experiment.protocol.kinds import kind_of
from experiment.protocol.plan import PlannedTrial
from experiment.session.answers import AnswerState
from experiment.session.inputs import Inputs
from experiment.session.layout import Layout

CONFIRM_KEYS = ("return", "num_enter")
CONTINUE_KEYS = ("space", "return", "num_enter")
TILT_ON, TILT_OFF = 0.5, 0.3  # stick deflection that steps a choice / re-arms it
SCALE_SPEED = 0.5  # fraction of the scale per second at full tilt
DEAD_ZONE = 0.15


class Participant(Protocol):
    def continue_screen(self, inputs: Inputs, elapsed: float) -> bool: ...

    def end_trial(self, inputs: Inputs, explored: float) -> bool: ...

    def begin_question(self, state: AnswerState, trial: PlannedTrial) -> None: ...

    def respond(self, state: AnswerState, inputs: Inputs, elapsed: float) -> bool: ...


class HumanParticipant:
    """A person with the stick (``confirm_button``/``end_button``), keyboard and mouse."""

    def __init__(self, end_button: int = 0, confirm_button: int = 0, layout: Layout | None = None):
        self.layout = layout or Layout()
        self.end_button = end_button
        self.confirm_button = confirm_button
        self._armed = True
        self._last = 0.0

    def continue_screen(self, inputs: Inputs, elapsed: float) -> bool:
        clicked = inputs.pointer is not None and inputs.pointer.clicked
        return (
            inputs.button(self.confirm_button)
            or clicked
            or any(k in CONTINUE_KEYS for k in inputs.keys)
        )

    def end_trial(self, inputs: Inputs, explored: float) -> bool:
        return inputs.button(self.end_button) or "space" in inputs.keys

    def begin_question(self, state: AnswerState, trial: PlannedTrial) -> None:
        self._armed = True
        self._last = 0.0

    def respond(self, state: AnswerState, inputs: Inputs, elapsed: float) -> bool:
        """Keys and mouse clicks always work; the stick (moves and its confirm button)
        only for questions answered with the stick, so that with the mouse as the
        input device a click on an option does not also confirm it."""
        dt, self._last = max(0.0, elapsed - self._last), elapsed
        kind, stick = kind_of(state.question), state.question.response == "stick"
        kind.edit(self, state, inputs, dt, stick)
        if kind.text_entry:  # typed answers: only Enter confirms
            return any(k in CONFIRM_KEYS for k in inputs.keys)
        if not state.ready:
            return False
        if (stick and inputs.button(self.confirm_button)) or any(
            k in CONFIRM_KEYS for k in inputs.keys
        ):
            return True
        p = inputs.pointer
        return p is not None and p.clicked and self.layout.on_confirm(p.pos)

    # -- the input rules of the question widgets (experiment.protocol.kinds.base.Hands) -----------
    def pick_option(self, state: AnswerState, inputs: Inputs, stick: bool) -> None:
        n = len(state.question.options)
        for key in inputs.keys:
            if key == "up":
                state.choice = n - 1 if state.choice is None else max(0, state.choice - 1)
            elif key == "down":
                state.choice = 0 if state.choice is None else min(n - 1, state.choice + 1)
            elif key.isdigit() and 1 <= int(key) <= n:
                state.choice = int(key) - 1
        y = inputs.sample.y if stick and inputs.sample.connected else 0.0
        if self._armed and abs(y) >= TILT_ON:
            self._armed = False
            if state.choice is None:
                state.choice = 0 if y > 0 else n - 1
            else:
                state.choice = max(0, min(n - 1, state.choice + (-1 if y > 0 else 1)))
        elif abs(y) <= TILT_OFF:
            self._armed = True
        p = inputs.pointer
        if p is not None and p.clicked:
            hit = self.layout.option_at(p.pos, n)
            if hit is not None:
                state.choice = hit

    def move_marker(self, state: AnswerState, inputs: Inputs, dt: float, stick: bool) -> None:
        s = state.scale
        step = s.granularity or (s.max - s.min) / 50
        for key in inputs.keys:
            if key in ("left", "right"):
                base = (s.min + s.max) / 2 if state.value is None else state.value
                state.value = base + (step if key == "right" else -step)
                state.set_fraction((state.value - s.min) / ((s.max - s.min) or 1.0))
        x = inputs.sample.x if stick and inputs.sample.connected else 0.0
        if abs(x) > DEAD_ZONE:
            frac = state.fraction()
            frac = 0.5 if frac is None else frac
            state.set_fraction(frac + x * SCALE_SPEED * dt)
        p = inputs.pointer
        if p is not None and p.clicked:
            frac = self.layout.scale_fraction_at(p.pos)
            if frac is not None:
                state.set_fraction(frac)

    def type_text(self, state: AnswerState, inputs: Inputs) -> None:
        typed = "".join(ch for ch in inputs.text if ch.isprintable())
        state.text = (state.text + typed)[: state.question.max_length]
        for key in inputs.keys:
            if key == "backspace":
                state.text = state.text[:-1]
