"""The session-folder data contract (docs/data-format.md) as constants.

Kept free of any ``experiment`` import so that the analysis runs on any folder
that follows the contract; ``tests/analysis`` checks that these names agree
with ``experiment.record``.
"""

from __future__ import annotations

from types import MappingProxyType

#: The eight corner emotions in canonical order.
EMOTIONS: tuple[str, ...] = (
    "fear",
    "distress",
    "anger",
    "reproach",
    "joy",
    "relief",
    "satisfaction",
    "admiration",
)
#: Signs (P, A, D) of each corner in the default corner table, EMOTIONS order.
CORNER_SIGNS: tuple[tuple[int, int, int], ...] = (
    (-1, 1, -1),
    (-1, -1, -1),
    (-1, 1, 1),
    (-1, -1, 1),
    (1, 1, 1),
    (1, -1, 1),
    (1, -1, -1),
    (1, 1, -1),
)
AXES: tuple[str, ...] = ("pleasure", "arousal", "dominance")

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
FRAME_COLUMNS: tuple[str, ...] = (
    ("trial", "frame", "time", "dt", "input_time", "x", "y", "z", "buttons")
    + AXES
    + tuple(f"n_{e}" for e in EMOTIONS)
    + tuple(f"target_{e}" for e in EMOTIONS)
    + tuple(f"c_{e}" for e in EMOTIONS)
)
#: Agent-life columns (issue #10) that a session writes after FRAME_COLUMNS (older
#: sessions have none); the analysis reads neither but accepts both headers.
LIFE_COLUMNS: tuple[str, ...] = ("blink", "gaze_yaw", "gaze_pitch", "head_pitch")
EVENT_COLUMNS: tuple[str, ...] = ("time", "trial", "kind", "detail")
STATUSES: tuple[str, ...] = ("running", "complete", "aborted", "crashed")
QUESTION_TYPES: tuple[str, ...] = ("choice", "slider", "likert", "text")

#: The paper's dimensions: (pole_a, pole_b). d' treats pole_b as the signal.
DIMENSIONS = MappingProxyType(
    {
        "expressivity": ("low_expressivity", "high_expressivity"),
        "speed": ("slow", "fast"),
        "valence": ("negative", "positive"),
    }
)
#: The order in which the paper's profiles are listed when present.
PAPER_ORDER: tuple[str, ...] = (
    "low_expressivity",
    "high_expressivity",
    "slow",
    "fast",
    "negative",
    "positive",
)
PRACTICE_PROFILE = "neutral"
