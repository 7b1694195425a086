"""The participant form: ``participant_info:`` fields and the checking of their values.

A protocol lists what the experimenter records about each participant (age,
sex, handedness, language, notes, ...). Each field has an ``id`` (the column of
``participants.tsv``), a ``type`` (``text``, ``integer``, ``number`` or
``choice``), an optional ``label`` (shown in the form), ``choices`` (choice
only), ``min``/``max`` (numbers only) and ``required``. :func:`read_info_fields`
reads the section; :func:`parse_value` checks one value typed in the dialog, on
the terminal or given with ``padlab run --info id=value``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from experiment.files.checks import Checker, describe
from experiment.files.errors import UsageError, suggest
from experiment.protocol.fields import Section, string_list

INFO_TYPES: tuple[str, ...] = ("text", "integer", "number", "choice")
INFO_KEYS: tuple[str, ...] = (
    "id",
    "type",
    "label",
    "choices",
    "required",
    "min",
    "max",
    "description",
)
_ID = re.compile(r"^[a-z][a-z0-9_]*$")
#: participants.tsv columns a field cannot take.
RESERVED_INFO = frozenset({"participant_id", "participant", "session"})


@dataclass(frozen=True)
class InfoField:
    """One question of the participant form."""

    id: str
    type: str = "text"
    label: str = ""
    choices: tuple[str, ...] = ()
    required: bool = False
    min: float | None = None
    max: float | None = None
    description: str = ""

    @property
    def shown(self) -> str:
        """The label shown in the form (the id when none is given)."""
        return self.label or self.id


def read_info_fields(ck: Checker, value: Any) -> tuple[InfoField, ...]:
    """The ``participant_info`` list; problems go to ``ck``."""
    if value is None:
        return ()
    out: list[InfoField] = []
    for i, item in enumerate(ck.sequence(value, ("participant_info",)) or []):
        s = Section.of(ck, item, ("participant_info", i), required=("id",), optional=INFO_KEYS[1:])
        if not s.data:
            continue
        f = _read_field(s)
        if f is None:
            continue
        if any(o.id == f.id for o in out):
            s.error("id", f"duplicate participant_info id '{f.id}'")
            continue
        out.append(f)
    return tuple(out)


def _read_field(s: Section) -> InfoField | None:
    fid = s.string("id", "")
    if not _ID.match(fid) or fid in RESERVED_INFO:
        s.error(
            "id",
            "expected a lower-case name of letters, digits and '_' (a participants"
            f".tsv column, not {', '.join(sorted(RESERVED_INFO))}), found "
            f"{describe(fid)}",
        )
        return None
    kind = s.choice("type", "text", INFO_TYPES)
    choices: tuple[str, ...] = ()
    if kind == "choice":
        if not s.has("choices"):
            s.error(None, "a choice field needs choices: a list of at least two texts")
            return None
        got = string_list(s.ck, s.data["choices"], s.at("choices"))
        if got is not None and len(got) < 2:
            s.error("choices", f"expected at least two choices, found {describe(got)}")
        if got is None or len(got) < 2:
            return None
        choices = tuple(got)
    elif s.has("choices"):
        s.error("choices", f"only a choice field has choices (this one is {kind})")
    numeric = kind in ("integer", "number")
    for key in ("min", "max"):
        if s.has(key) and not numeric:
            s.error(key, f"only integer and number fields have {key}")
    low = s.number("min", None) if numeric else None
    high = s.number("max", None) if numeric else None
    if low is not None and high is not None and low > high:
        s.error("max", f"expected at least min ({low:g}), found {high:g}")
    return InfoField(
        fid,
        kind,
        s.string("label", ""),
        choices,
        s.boolean("required", False),
        low,
        high,
        s.string("description", ""),
    )


def parse_value(field: InfoField, text: str) -> str | int | float | None:
    """The value of ``field`` typed as ``text`` (None when empty); UsageError when wrong."""
    text = str(text).strip()
    if not text:
        if field.required:
            raise UsageError(f"participant_info '{field.id}' is required")
        return None
    if field.type == "choice":
        if text not in field.choices:
            raise UsageError(
                f"participant_info '{field.id}': expected one of "
                f"{', '.join(field.choices)}, found {text!r}"
                f"{suggest(text, field.choices)}"
            )
        return text
    if field.type == "text":
        if "\t" in text or "\n" in text:
            raise UsageError(
                f"participant_info '{field.id}': tabs and line breaks cannot be "
                "stored in participants.tsv"
            )
        return text
    return _number(field, text)


def _number(field: InfoField, text: str) -> int | float:
    try:
        value: int | float = int(text) if field.type == "integer" else float(text)
    except ValueError:
        want = "a whole number" if field.type == "integer" else "a number"
        raise UsageError(
            f"participant_info '{field.id}': expected {want}, found {text!r}"
        ) from None
    if field.min is not None and value < field.min:
        raise UsageError(
            f"participant_info '{field.id}': expected at least {field.min:g}, found {text}"
        )
    if field.max is not None and value > field.max:
        raise UsageError(
            f"participant_info '{field.id}': expected at most {field.max:g}, found {text}"
        )
    return value


def check_given(fields: tuple[InfoField, ...], given: dict[str, str]) -> dict[str, Any]:
    """Values of ``--info id=value`` options, checked; unknown ids are refused."""
    known = {f.id: f for f in fields}
    out: dict[str, Any] = {}
    for key, text in given.items():
        f = known.get(key)
        if f is None:
            hint = (
                f"; the protocol's fields: {', '.join(known)}"
                if known
                else "; the protocol has no participant_info section"
            )
            raise UsageError(
                f"--info {key}: no participant_info field '{key}'{suggest(key, list(known))}{hint}"
            )
        out[key] = parse_value(f, text)
    return out
