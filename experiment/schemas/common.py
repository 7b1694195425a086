"""Small builders shared by the schemas."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

DRAFT = "http://json-schema.org/draft-07/schema#"
BASE_ID = "https://padlab.invalid/schemas/"


def obj(
    props: Mapping[str, Any],
    required: Iterable[str] = (),
    *,
    extra: bool = False,
    description: str = "",
) -> dict[str, Any]:
    """An object with exactly these keys (``extra`` allows others)."""
    out: dict[str, Any] = {
        "type": "object",
        "properties": dict(props),
        "additionalProperties": extra,
    }
    req = list(required)
    if req:
        out["required"] = req
    if description:
        out["description"] = description
    return out


def number(
    low: float | None = None,
    high: float | None = None,
    *,
    low_open: bool = False,
    integer: bool = False,
    description: str = "",
) -> dict[str, Any]:
    out: dict[str, Any] = {"type": "integer" if integer else "number"}
    if low is not None:
        out["exclusiveMinimum" if low_open else "minimum"] = low
    if high is not None:
        out["maximum"] = high
    if description:
        out["description"] = description
    return out


def enum(values: Iterable[str], description: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {"enum": list(values)}
    if description:
        out["description"] = description
    return out


def text(description: str = "", nonempty: bool = True) -> dict[str, Any]:
    out: dict[str, Any] = {"type": "string"}
    if nonempty:
        out["minLength"] = 1
    if description:
        out["description"] = description
    return out


def numbers(n: int, low: float | None = None, high: float | None = None) -> dict[str, Any]:
    return {"type": "array", "items": number(low, high), "minItems": n, "maxItems": n}


def nullable(schema: dict[str, Any]) -> dict[str, Any]:
    return {"anyOf": [schema, {"type": "null"}]}


def top(kind: str, title: str, body: dict[str, Any]) -> dict[str, Any]:
    return {"$schema": DRAFT, "$id": f"{BASE_ID}{kind}.schema.json", "title": title, **body}
