"""The narrow interfaces the session runs with: what it calls on each collaborator.

The runner never imports a concrete window, device, model or renderer; it
calls these methods only. ``padlab run`` passes PsychoPy- and device-backed
objects (``experiment.app.wiring``), tests pass fakes (``tests/session/support.py``).
Every interface is a :class:`typing.Protocol`: anything with the methods fits.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from experiment.record import StickReading

if TYPE_CHECKING:
    from experiment.session.answers import AnswerState


@dataclass(frozen=True)
class KeyPress:
    """One key press: its name (pyglet's, as PsychoPy reports it) and session-clock time."""

    key: str
    time: float


class Clock(Protocol):
    """The session clock: ``clock()`` is seconds since the session's zero."""

    def __call__(self) -> float: ...


class PacedClock(Clock, Protocol):
    """A clock that can also wait (``SessionClock``, ``FakeClock``)."""

    def sleep_until(self, t: float) -> None: ...


class Display(Protocol):
    """The window's frames: ``flip()`` shows one and returns its time on the session clock."""

    @property
    def period(self) -> float:
        """The nominal frame interval (s)."""
        ...

    def wait_for_frame(self) -> None:
        """Called before the input is read for a frame (a real-time window waits here
        until the lead before its predicted flip)."""

    def flip(self) -> float: ...

    def close(self) -> object:
        """Close the window (what it returns is not used)."""


class Screen(Protocol):
    """Everything drawn around the agent: texts, the centre gate, questions, hints."""

    def message(self, text: str, hint: str | None = None) -> None: ...

    def gate(self, text: str, xy: tuple[float, float], radius: float, inside: bool) -> None: ...

    def prepare_exploration(self, hint: str | None) -> None:
        """Called before an exploration's first frame, nothing drawn yet: a screen may
        cache what ``exploration(hint)`` will draw each frame (the hint as an image)."""
        ...

    def exploration(self, hint: str | None) -> None: ...

    def question(self, state: AnswerState, hint: str | None) -> None: ...


class KeySource(Protocol):
    """Key presses since the last ``poll()``, characters typed since the last ``text()``."""

    def poll(self) -> Sequence[KeyPress]: ...

    def text(self) -> str: ...


@dataclass(frozen=True, slots=True)
class PointerState:
    """Mouse position in ``height`` units and whether the left button was just clicked."""

    pos: tuple[float, float]
    clicked: bool


class Pointer(Protocol):
    """The mouse (``None`` when there is none)."""

    def state(self) -> PointerState | None: ...


class Renderer(Protocol):
    """Draws the agent from its eight displayed values C.

    ``life`` (only passed when the protocol's life is on) is the (4,) agent-life
    state: blink, gaze yaw, gaze pitch, breathing head pitch (``record.LIFE_COLUMNS``).
    """

    def draw(self, c: np.ndarray, life: np.ndarray | None = None) -> None: ...


class Life(Protocol):
    """One trial's agent life (``experiment.life.AgentLife``, wired by the app)."""

    def at_into(self, t: float, out: np.ndarray) -> None:
        """Fill ``out`` (4,) with the life state ``t`` seconds after the trial's first frame."""
        ...


class StickSample(StickReading, Protocol):
    """One stick reading (``experiment.devices.sample.Sample`` is one): the axes and
    buttons a frame record keeps, with the sample's time and whether the stick is there."""

    @property
    def time(self) -> float: ...
    @property
    def connected(self) -> bool: ...


class StickSource(Protocol):
    """The stick: the latest sample, never blocking (``experiment.devices.AxisSource`` is one)."""

    def latest(self) -> StickSample: ...

    def describe(self) -> dict[str, Any]: ...

    def stop(self) -> None: ...


class Model(Protocol):
    """The expressive model of one profile (``experiment.model.step.ExpressiveModel``)."""

    def reset(self) -> None: ...

    def step_into(self, m: np.ndarray, dt: float, out: np.ndarray) -> None: ...
