"""What ``padlab run`` was asked to do, and what is made on the way to running it."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from experiment.protocol.plan import Plan
from experiment.protocol.schema import Protocol
from experiment.record import SessionObserver
from experiment.session.context import SessionIO, SessionSpec


@dataclass(frozen=True)
class RunOptions:
    """What ``padlab run`` was asked to do."""

    protocol: Path
    participant: str | None = None
    session: int | None = None
    input: str | None = None
    data: Path = Path("data")
    windowed: bool = False
    resume: bool = False
    size: tuple[int, int] | None = None
    fast_forward: bool = False
    noise: float | None = None
    renderer: str = "auto"  # auto | face | shape | none
    osc: str | None = None
    lsl: bool = False
    screenshot: Path | None = None  # save one exploration frame here (docs, demo)
    info: tuple[tuple[str, str], ...] = ()  # --info id=value, in the order given
    calibration: Path | None = None  # --calibration: replaces the protocol's input.calibration
    answers: str | None = None  # --answers simulated | FILE (scripted answers)
    console: str = "auto"  # the experimenter's status line: auto (on a terminal) | on | off
    status: Path | None = None  # --status FILE: the same status as JSON, for a second screen
    blind: bool = False  # hide agent and profile from the console
    extra_observers: tuple[Any, ...] = field(default=())
    virtual_display: bool = False  # a virtual display (Xvfb) was started for this run


@dataclass
class Prepared:
    """What is known before the window opens."""

    protocol: Protocol
    plan: Plan
    root: Path
    resume: Any = None  # ResumePoint
    participant_info: dict[str, Any] = field(default_factory=dict)  # the form's values


@dataclass
class Built:
    """Everything a session runs with, opened (``win`` and the observers are closed after)."""

    spec: SessionSpec
    io: SessionIO
    root: Path
    win: Any
    observers: tuple[SessionObserver, ...]
