"""Column names of the session files (the data contract, docs/data-format.md)."""

from __future__ import annotations

from experiment.pad import EMOTIONS

FRAME_BASE_COLUMNS: tuple[str, ...] = (
    "trial", "frame", "time", "dt", "input_time", "x", "y", "z", "buttons",
    "pleasure", "arousal", "dominance",
)
#: ``frames.csv`` columns, in order.
FRAME_COLUMNS: tuple[str, ...] = (
    FRAME_BASE_COLUMNS
    + tuple(f"n_{e}" for e in EMOTIONS)
    + tuple(f"target_{e}" for e in EMOTIONS)
    + tuple(f"c_{e}" for e in EMOTIONS)
)
#: ``trials.csv`` columns before the per-question ``<q>, <q>_rt`` pairs.
TRIAL_BASE_COLUMNS: tuple[str, ...] = (
    "trial", "block", "practice", "profile", "agent", "start_time", "end_time",
    "duration", "n_frames", "dropped_frames", "end_reason",
)
EVENT_COLUMNS: tuple[str, ...] = ("time", "trial", "kind", "detail")
