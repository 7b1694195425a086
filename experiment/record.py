"""The data contract of a running session: what it tells its observers, and the columns.

This module sits below every room that produces or consumes session data
(the session runner, the data log, the streams, the simulated participant,
the replay): it imports only :mod:`experiment.vocabulary` and numpy.

- :class:`FrameRecord` (built by :func:`pack_frame`) is what the frame loop
  hands to every observer once per displayed frame; its fields are exactly the
  ``frames.csv`` columns (:data:`FRAME_COLUMNS`), with the three
  eight-emotion groups kept as arrays (canonical ``EMOTIONS`` order).
- :class:`SessionObserver` is the interface of everyone who listens.
- :data:`EVENT_KINDS` are the ``kind`` values of ``events.csv``.

Rules for observers:

- ``frame`` is called once per displayed frame, right after the flip, inside
  the frame loop: it must return in microseconds (no blocking I/O, no
  allocation-heavy work). Queue and send elsewhere if needed. An observer that
  keeps nothing of the record after ``frame`` returns says so
  (``keeps_frames = False``, :func:`keeps_frames`).
- ``trial`` arguments are the plan's ``PlannedTrial`` (fields ``index``,
  ``block``, ``block_index``, ``practice``, ``agent``, ``profile``, ``face``).
- Times are seconds on the session clock (the same clock as ``frames.csv``).
- An observer that raises stops the session as ``crashed`` (after the data
  is saved), so observers that talk to the network should catch their own
  transport errors.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from experiment.vocabulary import AXES, EMOTIONS

__all__ = [
    "AGENT_COLUMNS",
    "EVENT_COLUMNS",
    "EVENT_KINDS",
    "FRAME_COLUMNS",
    "LIFE_COLUMNS",
    "TRIAL_COLUMNS",
    "FrameRecord",
    "SessionObserver",
    "keeps_frames",
    "pack_frame",
    "trial_columns",
]

#: ``frames.csv`` columns, in contract order.
FRAME_COLUMNS: tuple[str, ...] = (
    ("trial", "frame", "time", "dt", "input_time", "x", "y", "z", "buttons")
    + AXES
    + tuple(f"n_{e}" for e in EMOTIONS)
    + tuple(f"target_{e}" for e in EMOTIONS)
    + tuple(f"c_{e}" for e in EMOTIONS)
    + ("blink", "gaze_yaw", "gaze_pitch", "head_pitch")  # -- agent life (issue #10) --
)

#: The agent-life columns, the last four of :data:`FRAME_COLUMNS` (all 0 with
#: ``life: off``): blink amount in [0, 1], gaze yaw and pitch in degrees (+ = the
#: face's left, + = down), breathing head pitch in degrees (+ = down).
LIFE_COLUMNS: tuple[str, ...] = FRAME_COLUMNS[-4:]
#: Where each group of :data:`FRAME_COLUMNS` starts in a packed record.
_N, _T, _C, _LIFE = 12, 20, 28, 36
_NO_LIFE = np.zeros(4)
_NO_LIFE.setflags(write=False)

#: The fixed ``trials.csv`` columns (every file has them; the analysis requires them).
#: :func:`trial_columns` inserts the agent's attributes after ``agent`` and adds the
#: per-question ``<q>, <q>_rt`` pairs at the end.
TRIAL_COLUMNS: tuple[str, ...] = (
    "trial",
    "block",
    "practice",
    "profile",
    "agent",
    "start_time",
    "end_time",
    "duration",
    "n_frames",
    "dropped_frames",
    "end_reason",
)

#: ``events.csv`` columns.
EVENT_COLUMNS: tuple[str, ...] = ("time", "trial", "kind", "detail")

#: Event kinds written to ``events.csv`` (``detail`` in brackets): by the runner,
#: except ``recover``, which ``padlab recover`` appends to a rebuilt session.
EVENT_KINDS: tuple[str, ...] = (
    "session_start",  # [mode, first trial]
    "resume",  # [first trial run now]
    "trial_start",  # [JSON: block, practice, agent, profile, face]
    "exploration_end",  # [end reason]
    "question_onset",  # [question id]
    "answer",  # [JSON: question, value, rt]
    "trial_end",  # [end reason]
    "key",  # [key name]
    "pause",
    "resume_pause",  # [experimenter key]
    "device_lost",
    "device_found",  # [device description]
    "escape",
    "escape_cancelled",
    "abort",  # [abort: why]
    "error",  # [exception]
    "session_end",  # [status]
    "recover",  # [what was rebuilt]
    "trigger",  # [code and event kind, e.g. "10 trial_start"], at the flip it was sent on
)


#: Agent attributes every ``trials.csv`` has after ``agent`` (before the protocol's labels).
AGENT_COLUMNS: tuple[str, ...] = ("face",)


def trial_columns(
    question_ids: tuple[str, ...] | list[str], labels: tuple[str, ...] | list[str] = ()
) -> tuple[str, ...]:
    """All ``trials.csv`` columns for a protocol with these question ids and agent labels.

    Order: the :data:`TRIAL_COLUMNS` up to ``agent``, then ``face`` and each agent
    label (the protocol's ``agents: {X: {labels: ...}}`` names), then the rest of
    :data:`TRIAL_COLUMNS`, then ``<q>, <q>_rt`` per question.
    """
    cut = TRIAL_COLUMNS.index("agent") + 1
    extra: list[str] = []
    for q in question_ids:
        extra += [q, f"{q}_rt"]
    return TRIAL_COLUMNS[:cut] + AGENT_COLUMNS + tuple(labels) + TRIAL_COLUMNS[cut:] + tuple(extra)


class StickReading(Protocol):
    """The part of a device sample a frame record keeps."""

    @property
    def x(self) -> float: ...
    @property
    def y(self) -> float: ...
    @property
    def z(self) -> float: ...
    @property
    def buttons(self) -> int: ...


def pack_frame(
    trial: int,
    frame: int,
    time: float,
    dt: float,
    input_time: float,
    sample: StickReading,
    m: np.ndarray,
    ntc: np.ndarray,
    life: np.ndarray = _NO_LIFE,
    out: np.ndarray | None = None,
) -> FrameRecord:
    """A :class:`FrameRecord` built on one packed array (the frame loop's fast path).

    ``sample`` has ``x, y, z, buttons``; ``m`` is the PAD point (3,), ``ntc``
    the (3, 8) rows N, T, C and ``life`` the (4,) :data:`LIFE_COLUMNS` values shown.
    ``out``: a (40,) float64 row to pack into instead of a new array (the frame
    journal's next row, :meth:`experiment.session.events.EventLog.frame_row`).
    """
    packed = np.empty(len(FRAME_COLUMNS)) if out is None else out
    packed[:12] = (
        trial,
        frame,
        time,
        dt,
        input_time,
        sample.x,
        sample.y,
        sample.z,
        sample.buttons,
        m[0],
        m[1],
        m[2],
    )
    packed[_N:_LIFE] = ntc.reshape(24)
    packed[_LIFE:] = life
    return FrameRecord(
        trial,
        frame,
        time,
        dt,
        input_time,
        sample.x,
        sample.y,
        sample.z,
        int(sample.buttons),
        float(m[0]),
        float(m[1]),
        float(m[2]),
        packed[_N:_T],
        packed[_T:_C],
        packed[_C:_LIFE],
        packed,
        packed[_LIFE:],
    )


@dataclass(frozen=True, slots=True)
class FrameRecord:
    """One displayed frame, as logged (the ``frames.csv`` row).

    ``time`` is the flip time and ``input_time`` the time the input sample
    was taken, both in seconds on the session clock; ``dt`` is the frame
    interval the model was stepped with; ``x, y, z`` are the calibrated stick
    axes in [-1, 1] before the axis map; ``buttons`` is a bit mask (bit i =
    button i pressed, buttons counted from 0); ``pleasure, arousal, dominance``
    is the PAD point after the axis map; ``n``, ``target`` and ``c`` are (8,)
    float64 arrays (Act, profile targets and displayed values) in EMOTIONS
    order. The arrays belong to the record: observers may keep them (and must
    not change them).

    ``packed``, when given, is the whole record as one (40,) float64 array in
    :data:`FRAME_COLUMNS` order (``n``, ``target``, ``c`` and ``life`` are then
    views into it): the frame journal writes it as it is, without copying.
    ``life`` is the (4,) agent-life values shown (:data:`LIFE_COLUMNS`; zeros
    with ``life: off``).
    """

    trial: int
    frame: int
    time: float
    dt: float
    input_time: float
    x: float
    y: float
    z: float
    buttons: int
    pleasure: float
    arousal: float
    dominance: float
    n: np.ndarray
    target: np.ndarray
    c: np.ndarray
    packed: np.ndarray | None = None
    life: np.ndarray = field(default_factory=lambda: _NO_LIFE)

    def as_row(self) -> tuple:
        """The values in :data:`FRAME_COLUMNS` order."""
        return (
            self.trial,
            self.frame,
            self.time,
            self.dt,
            self.input_time,
            self.x,
            self.y,
            self.z,
            self.buttons,
            self.pleasure,
            self.arousal,
            self.dominance,
            *self.n.tolist(),
            *self.target.tolist(),
            *self.c.tolist(),
            *self.life.tolist(),
        )


def keeps_frames(observer: object) -> bool:
    """Whether ``observer`` may keep a frame record (or its arrays) after ``frame`` returns.

    An observer says so with a ``keeps_frames`` attribute; one without it keeps
    them if it has a ``frame`` hook of its own (the base class's keeps nothing).
    When no observer keeps them, the frame loop packs each record straight into
    the frame journal's next row, whose arrays are reused a few frames later.
    """
    declared = getattr(observer, "keeps_frames", None)
    if declared is not None:
        return bool(declared)
    return getattr(type(observer), "frame", None) is not SessionObserver.frame


class SessionObserver:
    """Base class of everyone who listens to a session: every hook is a no-op.

    Subclass and override what you need (the rules are in the module's docstring).
    An observer whose ``frame`` hook keeps nothing of the record once it returns
    sets ``keeps_frames = False`` (:func:`keeps_frames`).
    """

    def session_started(self, info: dict[str, Any]) -> None:
        """The session begins; ``info`` is the content of session.json at start."""

    def trial_started(self, trial: Any, profile_name: str) -> None:
        """A trial's exploration begins (after the centre gate)."""

    def frame(self, record: FrameRecord) -> None:
        """One frame was displayed (called right after the flip)."""

    def event(self, time: float, trial: int, kind: str, detail: str) -> None:
        """A discrete event (an ``events.csv`` row); ``trial`` is 0 outside trials."""

    def question_onset(self, trial: Any, question_id: str) -> None:
        """A question appears on screen."""

    def answer(self, trial: Any, question_id: str, value: Any, rt: float) -> None:
        """The participant answered ``question_id`` with ``value`` after ``rt`` seconds."""

    def trial_ended(self, row: dict[str, Any]) -> None:
        """A trial is finished; ``row`` is its ``trials.csv`` row (column → value)."""

    def session_ended(self, status: str) -> None:
        """The session ends: ``complete``, ``aborted`` or ``crashed``."""

    def close(self) -> str | None:
        """Release resources; return a one-line summary to print, or None."""
        return None
