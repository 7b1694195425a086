"""The names every room shares: the eight emotions and the three PAD axes.

This module imports nothing, so the model, the face, the data contract and the
analysis can all use the same names without depending on each other.
"""

from __future__ import annotations

#: The canonical order of every table, column set and array in PADlab.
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
#: Emotions on the negative-pleasure face of the default cube (valence group).
NEGATIVE: tuple[str, ...] = EMOTIONS[:4]
POSITIVE: tuple[str, ...] = EMOTIONS[4:]
#: The PAD axes, in the order of the PAD point M = (P, A, D).
AXES: tuple[str, ...] = ("pleasure", "arousal", "dominance")
