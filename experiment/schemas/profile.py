"""The profile file's JSON Schema, from the profile loader's keys (experiment.model.profiles)."""

from __future__ import annotations

from typing import Any

from experiment.model.pad import EMOTIONS
from experiment.model.profiles import CURVE_NAMES, FIELDS, GROUPS
from experiment.schemas.common import enum, number, obj, text, top


def _settings() -> dict[str, Any]:
    point = {"type": "array", "items": number(), "minItems": 2, "maxItems": 2}
    curve = {
        "anyOf": [enum(CURVE_NAMES), {"type": "array", "minItems": 2, "items": point}],
        "description": "a curve name or Bézier control points [[x, y], ...]",
    }
    rate = number(0, 1, low_open=True, description="fraction of the way per frame at 60 Hz")
    schemas = {"inc": rate, "dec": rate, "curve": curve}
    return obj({k: schemas[k] for k in FIELDS})


def profile_schema() -> dict[str, Any]:
    """The schema of an expressive profile file (see docs/profiles.md)."""
    settings = _settings()
    body = obj(
        {
            "name": text("the file name without .yaml"),
            "description": text(),
            "defaults": settings,
            "groups": obj({g: settings for g in GROUPS}),
            "emotions": obj({e: settings for e in EMOTIONS}),
        },
        required=("name", "description"),
    )
    return top("profile", "PADlab expressive profile", body)
