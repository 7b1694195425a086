"""What a session runs with, grouped: the devices (:class:`SessionIO`) and the study
(:class:`SessionSpec`). Tests build these with fakes; ``padlab run`` with the real things.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

from experiment.protocol.plan import Plan
from experiment.protocol.schema import Protocol
from experiment.record import SessionObserver
from experiment.session.interfaces import (
    Clock,
    Display,
    KeySource,
    Life,
    Model,
    Pointer,
    Renderer,
    Screen,
    StickSample,
    StickSource,
)
from experiment.session.participant import Participant


class SessionWarning(UserWarning):
    """Something the experimenter should know before the session starts (printed by run)."""


class SessionAborted(Exception):
    """The experimenter confirmed Escape (or interrupted the process)."""


@dataclass(frozen=True)
class ControlKeys:
    """Experimenter keys: ``abort`` asks to end the session, ``pause`` pauses/resumes."""

    abort: str = "escape"
    pause: str = "p"
    yes: tuple[str, ...] = ("y",)
    no: tuple[str, ...] = ("n", "escape")

    def answering(self, yes: str, no: str) -> ControlKeys:
        """These keys with the protocol's confirm/deny keys (``strings.escape_yes/no``)."""
        return replace(self, yes=(yes,), no=(no, "escape"))


@dataclass(frozen=True)
class SessionIO:
    """The collaborators that touch hardware (or stand in for it).

    Each field is typed with its interface (:mod:`experiment.session.interfaces`):
    ``display.flip() -> float`` shows a frame and returns its time; ``screen``
    draws texts and questions; ``renderers(face_name)`` gives the agent's
    :class:`Renderer`; ``source.latest()`` the stick sample; ``keys.poll()`` /
    ``keys.text()`` the keyboard; ``pointer.state()`` the mouse; ``clock()`` the
    session clock.
    """

    display: Display
    screen: Screen
    renderers: Callable[[str], Renderer]
    source: StickSource
    keys: KeySource
    pointer: Pointer
    clock: Clock


@dataclass(frozen=True)
class SessionSpec:
    """The study side: protocol, plan, who answers, the models and who listens.

    ``models(profile_name)`` returns an ``ExpressiveModel``-like object
    (``reset()``, ``step_into(m, dt, out)``); ``axis_map(sample)`` the PAD point;
    ``info`` is session.json's content at start; ``first_trial`` the position
    in ``plan.trials`` to start at and ``resumed`` whether this continues an
    earlier attempt (``--resume``; logged as ``resume``, not ``session_start``,
    even when no trial had finished).
    ``life(trial_index)``, when given, is that trial's agent life (blinks, gaze,
    breathing; None = the static face).
    """

    protocol: Protocol
    plan: Plan
    participant: Participant
    models: Callable[[str], Model]
    axis_map: Callable[[StickSample], Any]
    observers: tuple[SessionObserver, ...] = ()
    info: dict[str, Any] = field(default_factory=dict)
    first_trial: int = 0
    resumed: bool = False
    control_keys: ControlKeys = field(default_factory=ControlKeys)
    life: Callable[[int], Life] | None = None  # agent life (issue #10); None = life: off
