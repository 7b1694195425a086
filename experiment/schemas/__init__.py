"""JSON Schemas of the user files (protocol, profile, face), for editors.

Each schema is generated from the validation model of its room (the key
tuples the loaders check, their allowed values and ranges), so editors that
read a ``# yaml-language-server: $schema=...`` line complete keys and flag
errors while a researcher types. ``padlab schema KIND`` prints one; the shipped
copies are ``schemas/KIND.schema.json`` (``tests/protocol/test_schemas.py`` checks they
are up to date). A schema checks the shape of a file; the loaders also check
what a schema cannot (files that must exist, Latin squares, ...).
"""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any

KINDS: tuple[str, ...] = ("protocol", "profile", "face")


def build(kind: str) -> dict[str, Any]:
    """The JSON Schema (draft-07) of ``kind``."""
    return _builder(kind)()


def _builder(kind: str) -> Callable[[], dict[str, Any]]:
    if kind == "protocol":
        from experiment.schemas.protocol import protocol_schema

        return protocol_schema
    if kind == "profile":
        from experiment.schemas.profile import profile_schema

        return profile_schema
    if kind == "face":
        from experiment.schemas.face import face_schema

        return face_schema
    raise KeyError(kind)


def to_text(schema: dict[str, Any]) -> str:
    """The schema as the shipped file holds it (sorted keys keep diffs small)."""
    return json.dumps(schema, indent=2, ensure_ascii=False) + "\n"
