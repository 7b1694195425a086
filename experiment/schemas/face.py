"""The face parameter file's JSON Schema, from the face model's sections and ranges."""

from __future__ import annotations

import typing
from dataclasses import fields
from typing import Any

from experiment.face import params
from experiment.schemas.common import number, numbers, obj, text, top


def _section(cls: type, ranges: dict[str, tuple[float, float]]) -> dict[str, Any]:
    hints = typing.get_type_hints(cls)
    props: dict[str, Any] = {}
    for f in fields(cls):
        if hints[f.name] == params.Colour:
            props[f.name] = {**numbers(3, 0, 1), "description": "sRGB in [0, 1]"}
        else:
            low, high = ranges.get(f.name, (None, None))
            props[f.name] = number(low, high)
    return obj(props)


def face_schema() -> dict[str, Any]:
    """The schema of a face parameter file (see docs/face.md)."""
    sections = {name: _section(cls, params._RANGES[name]) for name, cls in params._SECTIONS.items()}
    face = obj({"name": text(), "description": {"type": "string"}, **sections}, required=("name",))
    return top("face", "PADlab face parameters", obj({"face": face}, required=("face",)))
