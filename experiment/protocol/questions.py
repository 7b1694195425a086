"""Reader for ``questions``: forced choice, slider, Likert scale and free text."""

from __future__ import annotations

import re
from dataclasses import replace
from typing import Any

from experiment.files.checks import Checker, describe
from experiment.files.errors import suggest
from experiment.files.yamlio import Key
from experiment.protocol.fields import Section, number_list, string_list, text
from experiment.protocol.schema import (
    QUESTION_TYPES,
    RESPONSE_DEVICES,
    Agent,
    Option,
    Question,
    Scale,
)

_ID = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
#: trials.csv columns a question id must not shadow (DESIGN.md, data contract).
RESERVED_IDS = ("trial", "block", "practice", "profile", "agent", "start_time", "end_time",
                "duration", "n_frames", "dropped_frames", "end_reason")
COMMON_KEYS = ("id", "type", "prompt", "response")
TYPE_KEYS: dict[str, tuple[str, ...]] = {
    "choice": ("options",),
    "slider": ("min", "max", "ticks", "labels", "start", "granularity"),
    "likert": ("points", "labels", "start"),
    "text": ("max_length",),
}
SHORTHANDS = ("profiles", "agents")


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
            ck.error(path, f"question id '{q.id}' clashes with questions[{columns[clash[0]]}]: "
                           f"both would write the trials.csv column '{clash[0]}'")
        for col in (q.id, f"{q.id}_rt"):
            columns.setdefault(col, len(out))
        out.append(q)
    return out


def _read_question(ck: Checker, item: Any, path: Key, used: list[Agent]) -> Question | None:
    kind = item.get("type") if isinstance(item, dict) else None
    extra = TYPE_KEYS.get(kind, ()) if isinstance(kind, str) else ()
    if isinstance(kind, str) and kind in TYPE_KEYS:
        item = _drop_other_type_keys(ck, item, path, kind)
    s = Section.of(ck, item, path, required=("id", "type", "prompt"),
                   optional=("response", *extra))
    if not s.data or not all(k in s.data for k in ("id", "type", "prompt")):
        return None
    qid = _question_id(s)
    kind = s.choice("type", "", QUESTION_TYPES)
    default_response = "keyboard" if kind == "text" else "stick"
    response = s.choice("response", default_response, RESPONSE_DEVICES)
    if kind == "text" and response != "keyboard":
        s.error("response", f"a text question is answered with the keyboard, found '{response}'")
    base = Question(id=qid, type=kind, prompt=s.string("prompt", ""), response=response)
    if kind == "choice":
        return _choice(s, base, used)
    if kind in ("slider", "likert"):
        scale = _slider(s) if kind == "slider" else _likert(s)
        return replace(base, scale=scale)
    if kind == "text":
        return replace(base, max_length=s.integer("max_length", 200, low=1, high=100_000))
    return None


def _drop_other_type_keys(ck: Checker, item: dict, path: Key, kind: str) -> dict:
    """Report keys that belong to another question type, and leave them out."""
    own = set(COMMON_KEYS) | set(TYPE_KEYS[kind])
    out = {}
    for key, value in item.items():
        owners = [t for t, keys in TYPE_KEYS.items() if key in keys and key not in own]
        if owners:
            ck.error((*path, key), f"'{key}' is not a key of a {kind} question (it is for "
                                   f"{' and '.join(owners)}); a {kind} question takes: "
                                   f"{', '.join(TYPE_KEYS[kind])}", key=True)
        else:
            out[key] = value
    return out


def _question_id(s: Section) -> str:
    qid = s.string("id", "")
    if qid and not _ID.match(qid):
        s.error("id", f"expected a name of letters, digits and _ (it becomes a trials.csv "
                      f"column), found {describe(qid)}")
    elif qid in RESERVED_IDS:
        s.error("id", f"'{qid}' is a trials.csv column already; "
                      f"reserved: {', '.join(RESERVED_IDS)}")
    return qid


def _choice(s: Section, base: Question, used: list[Agent]) -> Question:
    if "options" not in s.data:
        s.error(None, "missing required key 'options' (a list, or 'profiles' or 'agents')")
        return base
    value = s.data["options"]
    if isinstance(value, str):
        if value not in SHORTHANDS:
            s.error("options", f"expected a list of options or one of {', '.join(SHORTHANDS)}, "
                               f"found {describe(value)}{suggest(value, SHORTHANDS)}")
            return base
        options = shorthand_options(value, used)
        if used and len(options) < 2:
            s.error("options", f"'options: {value}' gives {len(options)} option(s) (the main "
                               f"blocks use {len(options)} {value[:-1]}); a choice needs at "
                               "least 2: list the options")
        return replace(base, options=options, options_from=value)
    items = s.ck.sequence(value, s.at("options"), min_len=2)
    options = [_option(s.ck, x, (*s.at("options"), j)) for j, x in enumerate(items or [])]
    options = [o for o in options if o is not None]
    for attr in ("id", "label"):
        seen: dict[str, int] = {}
        for j, o in enumerate(options):
            key = getattr(o, attr)
            if key in seen:
                s.error("options", f"duplicate option {attr} '{key}' (options[{seen[key]}] "
                                   f"and options[{j}]); each option needs its own {attr}")
            seen.setdefault(key, j)
    return replace(base, options=tuple(options))


def shorthand_options(kind: str, used: list[Agent]) -> tuple[Option, ...]:
    """One option per profile (or agent) of ``used``, in order of first use."""
    if kind == "agents":
        labels = dict.fromkeys(a.label for a in used)
        return tuple(Option(label, label) for label in labels)
    names = dict.fromkeys(a.profile for a in used)
    return tuple(Option(name, name.replace("_", " ")) for name in names)


def _option(ck: Checker, value: Any, path: Key) -> Option | None:
    if isinstance(value, str) and value.strip():
        return Option(value, value)
    if isinstance(value, bool):
        text(ck, value, path)
        return None
    o = Section.of(ck, value, path, required=("id",), optional=("label",))
    if "id" not in o.data:
        return None
    oid = o.data["id"]
    oid = str(oid) if isinstance(oid, (int, float)) and not isinstance(oid, bool) else oid
    oid = text(ck, oid, o.at("id"))
    return Option(oid, o.string("label", oid)) if oid else None


def _slider(s: Section) -> Scale:
    low = s.number("min", 0.0, low=-1e9, high=1e9)
    high = s.number("max", 1.0, low=-1e9, high=1e9)
    if high <= low:
        s.error("max", f"expected more than min ({low:g}), found {high:g}")
        high = low + 1
    ticks = (low, high)
    if s.has("ticks"):
        got = number_list(s.ck, s.data["ticks"], s.at("ticks"), low=low, high=high)
        if got is not None and (len(got) < 2 or got != sorted(set(got))):
            s.error("ticks", f"expected at least 2 increasing values in [{low:g}, {high:g}], "
                             f"found {got}")
        elif got is not None:
            ticks = tuple(got)
    granularity = s.number("granularity", 0.0, low=0, high=high - low)
    labels = _labels(s, len(ticks))
    return Scale(low, high, ticks, labels, _start(s, low, high), granularity)


def _likert(s: Section) -> Scale:
    points = s.integer("points", 7, low=2, high=11)
    ticks = tuple(float(k) for k in range(1, points + 1))
    return Scale(1.0, float(points), ticks, _labels(s, points), _start(s, 1, points), 1.0)


def _labels(s: Section, n_ticks: int) -> tuple[str, ...]:
    if not s.has("labels"):
        return ()
    got = string_list(s.ck, s.data["labels"], s.at("labels"))
    if got is None:
        return ()
    if len(got) not in (0, 2, n_ticks):
        s.error("labels", f"expected 2 end labels or one per tick ({n_ticks}), found {len(got)}")
        return ()
    return tuple(got)


def _start(s: Section, low: float, high: float) -> float | None:
    if s.data.get("start") is None:
        return None
    return s.number("start", None, low=low, high=high)
