"""The protocol file's JSON Schema, from the loader's keys and allowed values."""

from __future__ import annotations

from typing import Any

from experiment.life import RANGES as LIFE_RANGES
from experiment.protocol.blocks import AGENT_KEYS, BLOCK_KEYS, CONSTRAINT_KEYS
from experiment.protocol.kinds import KINDS, QUESTION_TYPES
from experiment.protocol.kinds.scale import MEASURES
from experiment.protocol.life import KEYS as LIFE_KEYS
from experiment.protocol.load import BREAK_KEYS, INSTRUCTION_KEYS, TOP_KEYS
from experiment.protocol.participants import INFO_KEYS, INFO_TYPES, RESERVED_INFO
from experiment.protocol.questions import COMMON_KEYS, RESERVED_IDS, TYPE_KEYS
from experiment.protocol.schema import (
    AXIS_NAMES,
    ORDERS,
    RESPONSE_DEVICES,
    TRIAL_ENDS,
    UNITS,
)
from experiment.protocol.settings import (
    AXIS_MAP_KEYS,
    DISPLAY_KEYS,
    FACE_MESH_RANGE,
    FACE_RESOLUTION_RANGE,
    FACE_SMOOTHINGS,
    GATE_KEYS,
    INPUT_KEYS,
    MAX_BUTTON,
    MAX_CM,
    MAX_SCREEN,
    MAX_TRIAL_S,
    MAX_WAIT_S,
    MAX_WINDOW,
    MONITOR_KEYS,
    OSC_KEYS,
    SOURCE_FORMS,
    STREAM_KEYS,
    TRIAL_KEYS,
)
from experiment.protocol.strings import KEY_STRINGS, string_keys
from experiment.protocol.triggers import BACKENDS, DEFAULT_CODES, TRIGGER_KEYS
from experiment.schemas.common import enum, nullable, number, numbers, obj, text, top

NAME = r"^[A-Za-z0-9][A-Za-z0-9_.-]*$"
LABEL_NAME = r"^[A-Za-z][A-Za-z0-9_]*$"


def _keys(keys: tuple[str, ...], schemas: dict[str, Any]) -> dict[str, Any]:
    """The schema of each key in ``keys`` (KeyError: a key the schema does not know yet)."""
    return {k: schemas[k] for k in keys}


def _display() -> dict[str, Any]:
    colour = {
        "anyOf": [{"type": "string", "pattern": "^#[0-9a-fA-F]{6}$"}, numbers(3, -1, 1)],
        "description": "PsychoPy rgb in [-1, 1] or #rrggbb",
    }
    monitor = obj(
        _keys(
            MONITOR_KEYS,
            {
                "width_cm": number(0, MAX_CM, low_open=True),
                "distance_cm": number(0, MAX_CM, low_open=True),
            },
        )
    )
    size = {
        "type": "array",
        "items": number(16, MAX_WINDOW, integer=True),
        "minItems": 2,
        "maxItems": 2,
    }
    return obj(
        _keys(
            DISPLAY_KEYS,
            {
                "fullscreen": _bool(),
                "size": size,
                "screen": number(0, MAX_SCREEN, integer=True),
                "background": colour,
                "units": enum(UNITS),
                "monitor": monitor,
                "face_resolution": {
                    "anyOf": [enum(("auto", "full")), number(*FACE_RESOLUTION_RANGE, integer=True)]
                },
                "face_mesh": {"anyOf": [enum(("auto", "full")), number(*FACE_MESH_RANGE)]},
                "face_smoothing": enum(FACE_SMOOTHINGS),
            },
        )
    )


def _input() -> dict[str, Any]:
    axis_map = obj(_keys(AXIS_MAP_KEYS, {k: enum(AXIS_NAMES) for k in AXIS_MAP_KEYS}))
    return obj(
        _keys(
            INPUT_KEYS,
            {
                "source": text(f"one of {SOURCE_FORMS}"),
                "axis_map": axis_map,
                "calibration": nullable(text("a calibration file (padlab calibrate)")),
                "end_button": number(0, MAX_BUTTON, integer=True),
                "confirm_button": number(0, MAX_BUTTON, integer=True),
            },
        )
    )


def _agents() -> dict[str, Any]:
    label_value = {"type": ["string", "number", "boolean"]}
    labels = {
        "type": "object",
        "propertyNames": {"pattern": LABEL_NAME},
        "additionalProperties": label_value,
        "description": "the agent's attributes: each a trials.csv column",
    }
    spec = obj(
        _keys(
            AGENT_KEYS,
            {
                "profile": text("a profile name or file"),
                "face": text("a face name or file"),
                "labels": labels,
            },
        ),
        required=("profile",),
    )
    return {
        "type": "object",
        "minProperties": 1,
        "additionalProperties": {"anyOf": [text("profile only"), spec]},
    }


def _blocks() -> dict[str, Any]:
    labels = {"type": "array", "minItems": 1, "items": {"type": ["string", "integer"]}}
    block = obj(
        _keys(
            BLOCK_KEYS,
            {
                "name": text(),
                "practice": _bool(),
                "trials": labels,
                "profiles": {
                    "anyOf": [{"const": "all"}, {"type": "array", "minItems": 1, "items": text()}]
                },
                "repetitions": number(1, 1000, integer=True),
                "order": enum(ORDERS),
                "constraints": obj(_keys(CONSTRAINT_KEYS, {"no_immediate_repeat": _bool()})),
            },
        ),
        required=("name",),
    )
    block["oneOf"] = [{"required": ["trials"]}, {"required": ["profiles"]}]
    return {"type": "array", "minItems": 1, "items": block}


def _trial() -> dict[str, Any]:
    gate = {
        "anyOf": [
            _bool(),
            obj(
                _keys(
                    GATE_KEYS,
                    {
                        "enabled": _bool(),
                        "radius": number(0, 1, low_open=True),
                        "hold": number(0, MAX_WAIT_S),
                    },
                )
            ),
        ]
    }
    return obj(
        _keys(
            TRIAL_KEYS,
            {
                "duration": number(0, MAX_TRIAL_S, low_open=True),
                "min_duration": number(0, MAX_TRIAL_S),
                "end": enum(TRIAL_ENDS),
                "centre_gate": gate,
                "countdown": number(0, MAX_WAIT_S),
            },
        )
    )


def _bool() -> dict[str, Any]:
    return {"type": "boolean"}


def _question_keys() -> dict[str, Any]:
    """The schema of every kind-specific question key (the kinds' ``keys``)."""
    return {
        "options": {
            "anyOf": [
                enum(("profiles", "agents")),
                {
                    "type": "array",
                    "minItems": 2,
                    "items": {
                        "anyOf": [
                            {"type": ["string", "number"]},
                            obj(
                                {"id": {"type": ["string", "number"]}, "label": text()},
                                required=("id",),
                            ),
                        ]
                    },
                },
            ]
        },
        "min": number(-1e9, 1e9),
        "max": number(-1e9, 1e9),
        "ticks": {"type": "array", "items": number()},
        "labels": {"type": "array", "items": text()},
        "start": nullable(number()),
        "granularity": number(0),
        "points": number(2, 11, integer=True),
        "max_length": number(1, 100_000, integer=True),
        "show_value": _bool(),
        "measures": nullable(enum(MEASURES)),
    }


def _questions() -> dict[str, Any]:
    common = {
        "id": {
            "type": "string",
            "pattern": r"^[A-Za-z_][A-Za-z0-9_]*$",
            "not": {"enum": list(RESERVED_IDS)},
        },
        "type": enum(QUESTION_TYPES),
        "prompt": text(),
        "response": enum(RESPONSE_DEVICES),
    }
    assert tuple(common) == COMMON_KEYS
    per_kind = _question_keys()
    cases = [
        {
            "if": {"properties": {"type": {"const": kind}}, "required": ["type"]},
            "then": obj(
                {
                    **common,
                    "response": enum(KINDS[kind].responses),
                    **_keys(TYPE_KEYS[kind], per_kind),
                },
                required=("id", "type", "prompt"),
            ),
        }
        for kind in QUESTION_TYPES
    ]
    item = {
        "type": "object",
        "required": ["id", "type", "prompt"],
        "properties": common,
        "allOf": cases,
    }
    return {"type": "array", "items": item}


def _instructions() -> dict[str, Any]:
    brk = obj(
        _keys(BREAK_KEYS, {"every": number(0, 10_000, integer=True), "text": text()}),
        required=("every",),
    )
    return obj(
        _keys(
            INSTRUCTION_KEYS,
            {
                "start": text(),
                "blocks": {"type": "object", "additionalProperties": text()},
                "break": nullable(brk),
                "end": text(),
            },
        )
    )


def _strings() -> dict[str, Any]:
    key = {
        "type": "string",
        "pattern": "^(?!escape$)[a-z0-9_]+$",
        "description": "a key name (lower case)",
    }
    return obj({k: key if k in KEY_STRINGS else {"type": "string"} for k in string_keys()})


def _streams() -> dict[str, Any]:
    osc = obj(_keys(OSC_KEYS, {"host": text(), "port": number(1, 65535, integer=True)}))
    return obj(
        _keys(
            STREAM_KEYS,
            {
                "osc": {"anyOf": [{"type": "null"}, {"const": False}, osc]},
                "lsl": _bool(),
                "external_face": _bool(),
                "include_participant": _bool(),
            },
        )
    )


def _life() -> dict[str, Any]:
    bounds = {name: (low, high) for name, low, high in LIFE_RANGES}

    def pair(name: str) -> dict[str, Any]:
        return numbers(2, *bounds[name])

    settings = {
        "enabled": _bool(),
        "blink": _bool(),
        "gaze": _bool(),
        "breathing": _bool(),
        "blink_interval": pair("blink_interval"),
        "fixation": pair("fixation"),
        "blink_duration": number(*bounds["blink_duration"]),
        "gaze_amplitude": number(*bounds["gaze_amplitude"]),
        "breathing_rate": number(*bounds["breathing_rate"]),
        "breathing_amplitude": number(*bounds["breathing_amplitude"]),
    }
    return {
        "anyOf": [_bool(), enum(("on", "off")), obj(_keys(LIFE_KEYS, settings))],
        "description": "the agent's blinks, gaze shifts and breathing (docs/protocols.md)",
    }


def _participant_info() -> dict[str, Any]:
    field = obj(
        _keys(
            INFO_KEYS,
            {
                "id": {
                    "type": "string",
                    "pattern": "^[a-z][a-z0-9_]*$",
                    "not": {"enum": sorted(RESERVED_INFO)},
                },
                "type": enum(INFO_TYPES),
                "label": text(),
                "required": _bool(),
                "choices": {"type": "array", "minItems": 2, "items": text()},
                "min": number(),
                "max": number(),
                "description": text(),
            },
        ),
        required=("id",),
    )
    return {"type": "array", "items": field}


def _triggers() -> dict[str, Any]:
    code = nullable(number(1, 255, integer=True))
    return obj(
        _keys(
            TRIGGER_KEYS,
            {
                "backend": enum(BACKENDS),
                "address": number(0, 0xFFFF, integer=True),
                "port": text(),
                "baudrate": number(1, integer=True),
                "pulse_ms": number(0, 1000, low_open=True),
                "codes": obj({k: code for k in DEFAULT_CODES}),
            },
        ),
        required=("backend",),
    )


def protocol_schema() -> dict[str, Any]:
    """The schema of a protocol file (see docs/protocols.md)."""
    sections = {
        "name": {"type": "string", "pattern": NAME},
        "version": {"type": ["string", "number"]},
        "seed": number(0, integer=True),
        "description": {"type": "string"},
        "display": _display(),
        "input": _input(),
        "agents": _agents(),
        "blocks": _blocks(),
        "trial": _trial(),
        "questions": _questions(),
        "instructions": _instructions(),
        "strings": _strings(),
        "streams": _streams(),
        "participant_info": _participant_info(),
        "triggers": _triggers(),
        "life": _life(),
    }
    return top(
        "protocol", "PADlab protocol", obj(_keys(TOP_KEYS, sections), required=("name", "blocks"))
    )
