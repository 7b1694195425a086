"""Forced choice: one of a list of options (or one per profile or agent of the study)."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from experiment.files.checks import Checker, describe
from experiment.files.errors import suggest
from experiment.files.yamlio import Key
from experiment.protocol.fields import Section, text
from experiment.protocol.kinds.base import Answer, Canvas, Hands, QuestionKind, Responder
from experiment.protocol.schema import Agent, Option, Question
from experiment.protocol.strings import Strings

#: ``options:`` shorthands: one option per profile, or per agent, of the main blocks.
SHORTHANDS = ("profiles", "agents")


class ChoiceKind(QuestionKind):
    """``type: choice``: logs the chosen option's id."""

    name = "choice"
    keys = ("options",)
    reading = "categorical"

    def read(self, s: Section, base: Question, used: list[Agent]) -> Question:
        if "options" not in s.data:
            s.error(None, "missing required key 'options' (a list, or 'profiles' or 'agents')")
            return base
        value = s.data["options"]
        if isinstance(value, str):
            return _shorthand(s, base, value, used)
        items = s.ck.sequence(value, s.at("options"), min_len=2)
        read = [_option(s.ck, x, (*s.at("options"), j)) for j, x in enumerate(items or [])]
        found = [o for o in read if o is not None]
        for attr in ("id", "label"):
            seen: dict[str, int] = {}
            for j, o in enumerate(found):
                key = getattr(o, attr)
                if key in seen:
                    s.error(
                        "options",
                        f"duplicate option {attr} '{key}' (options[{seen[key]}] "
                        f"and options[{j}]); each option needs its own {attr}",
                    )
                seen.setdefault(key, j)
        return replace(base, options=tuple(found))

    def to_yaml(self, q: Question) -> dict[str, Any]:
        return {"options": [{"id": o.id, "label": o.label} for o in q.options]}

    def ready(self, state: Answer) -> bool:
        return state.choice is not None

    def result(self, state: Answer) -> str | None:
        return None if state.choice is None else state.question.options[state.choice].id

    def hint(self, q: Question, strings: Strings) -> str:
        return str(getattr(strings, f"choice_hint_{q.response}"))

    def draw(self, canvas: Canvas, state: Answer) -> None:
        canvas.option_list(state)

    def edit(self, hands: Hands, state: Answer, inputs: Any, dt: float, stick: bool) -> None:
        hands.pick_option(state, inputs, stick)

    def simulate(
        self, responder: Responder, q: Question, judgement: Any, rng: np.random.Generator
    ) -> int:
        return responder.choose(q, judgement, rng)

    def enter(self, state: Answer, planned: Any) -> None:
        state.choice = planned

    def scripted(self, q: Question, text: str) -> int:
        ids = [o.id for o in q.options]
        if text not in ids:
            raise ValueError(
                f"expected an option id of '{q.id}' ({', '.join(ids)}), found {text!r}"
            )
        return ids.index(text)


def _shorthand(s: Section, base: Question, value: str, used: list[Agent]) -> Question:
    if value not in SHORTHANDS:
        s.error(
            "options",
            f"expected a list of options or one of {', '.join(SHORTHANDS)}, "
            f"found {describe(value)}{suggest(value, SHORTHANDS)}",
        )
        return base
    options = shorthand_options(value, used)
    if used and len(options) < 2:
        s.error(
            "options",
            f"'options: {value}' gives {len(options)} option(s) (the main "
            f"blocks use {len(options)} {value[:-1]}); a choice needs at "
            "least 2: list the options",
        )
    return replace(base, options=options, options_from=value)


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


CHOICE = ChoiceKind()
