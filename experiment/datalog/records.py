"""The per-frame record and the column names of the data contract (DESIGN.md §4).

:class:`FrameRecord` is what the frame loop hands to every observer once per
displayed frame; its fields are exactly the ``frames.csv`` columns, with the
three eight-emotion groups kept as arrays (canonical :data:`EMOTIONS` order).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from experiment.model.pad import AXES, EMOTIONS

#: ``frames.csv`` columns, in contract order.
FRAME_COLUMNS: tuple[str, ...] = (
    ("trial", "frame", "time", "dt", "input_time", "x", "y", "z", "buttons")
    + AXES
    + tuple(f"n_{e}" for e in EMOTIONS)
    + tuple(f"target_{e}" for e in EMOTIONS)
    + tuple(f"c_{e}" for e in EMOTIONS)
)

#: ``trials.csv`` columns before the per-question ``<q>, <q>_rt`` pairs.
TRIAL_COLUMNS: tuple[str, ...] = (
    "trial", "block", "practice", "profile", "agent", "start_time", "end_time",
    "duration", "n_frames", "dropped_frames", "end_reason",
)

#: ``events.csv`` columns.
EVENT_COLUMNS: tuple[str, ...] = ("time", "trial", "kind", "detail")


def trial_columns(question_ids: tuple[str, ...] | list[str]) -> tuple[str, ...]:
    """All ``trials.csv`` columns for a protocol with these question ids."""
    extra: list[str] = []
    for q in question_ids:
        extra += [q, f"{q}_rt"]
    return TRIAL_COLUMNS + tuple(extra)


def pack_frame(trial: int, frame: int, time: float, dt: float, input_time: float,
               sample: object, m: np.ndarray, ntc: np.ndarray) -> FrameRecord:
    """A :class:`FrameRecord` built on one packed array (the frame loop's fast path).

    ``sample`` has ``x, y, z, buttons``; ``m`` is the PAD point (3,) and ``ntc``
    the (3, 8) rows N, T, C.
    """
    packed = np.empty(len(FRAME_COLUMNS))
    packed[:12] = (trial, frame, time, dt, input_time, sample.x, sample.y, sample.z,
                   sample.buttons, m[0], m[1], m[2])
    packed[12:] = ntc.reshape(24)
    return FrameRecord(trial, frame, time, dt, input_time, sample.x, sample.y, sample.z,
                       int(sample.buttons), float(m[0]), float(m[1]), float(m[2]),
                       packed[12:20], packed[20:28], packed[28:36], packed)


@dataclass(frozen=True, slots=True)
class FrameRecord:
    """One displayed frame, as logged (the ``frames.csv`` row).

    ``time`` is the flip time and ``input_time`` the time the input sample
    was taken, both in seconds on the session clock; ``dt`` is the frame
    interval the model was stepped with; ``x, y, z`` are the calibrated stick
    axes in [-1, 1] before the axis map; ``buttons`` is a bit mask (bit i =
    button i pressed); ``pleasure, arousal, dominance`` is the PAD point after
    the axis map; ``n``, ``target`` and ``c`` are (8,) float64 arrays (Act,
    profile targets and displayed values) in EMOTIONS order. The arrays belong
    to the record: observers may keep them (and must not change them).

    ``packed``, when given, is the whole record as one (36,) float64 array in
    :data:`FRAME_COLUMNS` order (``n``, ``target`` and ``c`` are then views
    into it): the frame journal writes it as it is, without copying.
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

    def as_row(self) -> tuple:
        """The values in :data:`FRAME_COLUMNS` order."""
        return (
            self.trial, self.frame, self.time, self.dt, self.input_time,
            self.x, self.y, self.z, self.buttons,
            self.pleasure, self.arousal, self.dominance,
            *self.n.tolist(), *self.target.tolist(), *self.c.tolist(),
        )
