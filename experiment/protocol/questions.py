"""Reader for ``questions``: forced choice, slider, Likert scale and free text."""

from __future__ import annotations

import re
from collections.abc import Mapping
from types import MappingProxyType
from typing import Any

from experiment.files.checks import Checker, describe
from experiment.files.yamlio import Key
from experiment.protocol.fields import Section
from experiment.protocol.kinds import KINDS, QUESTION_TYPES
from experiment.protocol.kinds.choice import SHORTHANDS, shorthand_options
from experiment.protocol.schema import RESPONSE_DEVICES, Agent, Question
from experiment.record import trial_columns

_ID = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
#: trials.csv columns a question id must not shadow (the data contract, docs/data-format.md).
RESERVED_IDS = trial_columns(())
COMMON_KEYS = ("id", "type", "prompt", "response")
#: Each kind's own keys (from the registry, :mod:`experiment.protocol.kinds`).
TYPE_KEYS: Mapping[str, tuple[str, ...]] = MappingProxyType(
    {name: k.keys for name, k in KINDS.items()}
)

__all__ = [
    "COMMON_KEYS",
    "RESERVED_IDS",
    "SHORTHANDS",
    "TYPE_KEYS",
    "read_questions",
    "shorthand_options",
]


def read_questions(ck: Checker, value: Any, used: list[Agent]) -> list[Question]:
    """All questions; ``used`` are the agents of the main blocks (for ``options: profiles``)."""
    if value is None:
        return []
    out: list[Question] = []
    columns: dict[str, int] = {}  # trials.csv column -> index of the question writing it
    for i, item in enumerate(ck.sequence(value, ("questions",)) or []):
        q = _read_question(ck, item, ("questions", i), used)
        if q is None:
            continue
        path = ("questions", i, "id")
        clash = [c for c in (q.id, f"{q.id}_rt") if c in columns]
        if any(out[j].id == q.id for j in range(len(out))):
            first = next(j for j in range(len(out)) if out[j].id == q.id)
            ck.error(path, f"duplicate question id '{q.id}' (also questions[{first}])")
        elif clash:
            ck.error(
                path,
                f"question id '{q.id}' clashes with questions[{columns[clash[0]]}]: "
                f"both would write the trials.csv column '{clash[0]}'",
            )
        for col in (q.id, f"{q.id}_rt"):
            columns.setdefault(col, len(out))
        out.append(q)
    return out


def _read_question(ck: Checker, item: Any, path: Key, used: list[Agent]) -> Question | None:
    kind = item.get("type") if isinstance(item, dict) else None
    extra = TYPE_KEYS.get(kind, ()) if isinstance(kind, str) else ()
    if isinstance(kind, str) and kind in TYPE_KEYS:
        item = _drop_other_type_keys(ck, item, path, kind)
    s = Section.of(ck, item, path, required=("id", "type", "prompt"), optional=("response", *extra))
    if not s.data or not all(k in s.data for k in ("id", "type", "prompt")):
        return None
    qid = _question_id(s)
    name = s.choice("type", "", QUESTION_TYPES)
    kind = KINDS.get(name)
    default = kind.default_response if kind is not None else "stick"
    response = s.choice("response", default, RESPONSE_DEVICES)
    if kind is not None and response not in kind.responses:
        s.error(
            "response",
            f"a {name} question is answered with the "
            f"{' or '.join(kind.responses)}, found '{response}'",
        )
    base = Question(id=qid, type=name, prompt=s.string("prompt", ""), response=response)
    return None if kind is None else kind.read(s, base, used)


def _drop_other_type_keys(ck: Checker, item: dict, path: Key, kind: str) -> dict:
    """Report keys that belong to another question type, and leave them out."""
    own = set(COMMON_KEYS) | set(TYPE_KEYS[kind])
    out = {}
    for key, value in item.items():
        owners = [t for t, keys in TYPE_KEYS.items() if key in keys and key not in own]
        if owners:
            ck.error(
                (*path, key),
                f"'{key}' is not a key of a {kind} question (it is for "
                f"{' and '.join(owners)}); a {kind} question takes: "
                f"{', '.join(TYPE_KEYS[kind])}",
                key=True,
            )
        else:
            out[key] = value
    return out


def _question_id(s: Section) -> str:
    qid = s.string("id", "")
    if qid and not _ID.match(qid):
        s.error(
            "id",
            f"expected a name of letters, digits and _ (it becomes a trials.csv "
            f"column), found {describe(qid)}",
        )
    elif qid in RESERVED_IDS:
        s.error(
            "id", f"'{qid}' is a trials.csv column already; reserved: {', '.join(RESERVED_IDS)}"
        )
    return qid
