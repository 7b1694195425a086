"""Crash-safe session data: frame journal, CSV files, session.json, recovery."""

from experiment.record import (
    EVENT_COLUMNS,
    FRAME_COLUMNS,
    TRIAL_COLUMNS,
    FrameRecord,
    trial_columns,
)

__all__ = ["EVENT_COLUMNS", "FRAME_COLUMNS", "TRIAL_COLUMNS", "FrameRecord", "trial_columns"]
