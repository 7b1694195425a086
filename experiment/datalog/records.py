"""The data-contract names, re-exported from :mod:`experiment.record` (their home).

Kept only so that code written against the old location keeps importing (the
analysis' tests); new code imports :mod:`experiment.record`.
"""

from experiment.record import (
    EVENT_COLUMNS,
    FRAME_COLUMNS,
    TRIAL_COLUMNS,
    FrameRecord,
    pack_frame,
    trial_columns,
)

__all__ = ["EVENT_COLUMNS", "FRAME_COLUMNS", "TRIAL_COLUMNS", "FrameRecord", "pack_frame",
           "trial_columns"]
