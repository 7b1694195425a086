"""``load_protocol``: the one boundary from a protocol YAML file to a :class:`Protocol`.

Every problem in the file (and in the profile and calibration files it names)
is collected and raised as one :class:`~experiment.files.errors.InputError`.
"""

from __future__ import annotations

import difflib
import hashlib
import re
from dataclasses import replace
from pathlib import Path
from types import MappingProxyType
from typing import Any

from experiment.files.checks import Checker, describe
from experiment.files.errors import suggest
from experiment.files.yamlio import decode_utf8, parse_located, read_bytes
from experiment.protocol.blocks import implicit_agents, read_agents, read_blocks
from experiment.protocol.fields import Section
from experiment.protocol.life import read_life
from experiment.protocol.participants import read_info_fields
from experiment.protocol.questions import read_questions
from experiment.protocol.schema import Block, Instructions, Protocol
from experiment.protocol.settings import (
    read_display,
    read_input,
    read_streams,
    read_strings,
    read_trial,
)
from experiment.protocol.strings import Strings
from experiment.protocol.triggers import read_triggers

TOP_KEYS = (
    "name",
    "version",
    "seed",
    "description",
    "display",
    "input",
    "agents",
    "blocks",
    "trial",
    "questions",
    "instructions",
    "strings",
    "streams",
    "participant_info",
    "triggers",
    "life",
)  # life: agent life (issue #10)
INSTRUCTION_KEYS = ("start", "blocks", "break", "end")
BREAK_KEYS = ("every", "text")
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


#: Keys only a protocol has: a file with one of them (but no ``blocks``) is a broken protocol.
PROTOCOL_ONLY = (
    "blocks",
    "agents",
    "trial",
    "questions",
    "instructions",
    "display",
    "input",
    "streams",
    "strings",
    "participant_info",
    "triggers",
)


def looks_like(path: Path, data: Any) -> bool:
    """Validator detection: a YAML mapping with a top-level ``blocks`` (or other protocol) key."""
    if not isinstance(data, dict):
        return False
    keys = [str(k) for k in data]
    return any(
        k in PROTOCOL_ONLY or difflib.get_close_matches(k, ["blocks"], cutoff=0.8) for k in keys
    )


def validate_file(path: Path) -> None:
    load_protocol(path)


def load_protocol(path: str | Path) -> Protocol:
    """Read, validate and resolve a protocol file; raises InputError listing every problem."""
    path = Path(path)
    raw = read_bytes(path)
    data, loc = parse_located(decode_utf8(raw, str(path)), str(path))
    ck = Checker(loc)
    protocol = build_protocol(ck, data, path.resolve().parent)
    ck.done()
    assert protocol is not None  # done() raised otherwise
    return replace(protocol, source_path=path.resolve(), sha256=hashlib.sha256(raw).hexdigest())


def build_protocol(ck: Checker, data: Any, base: Path) -> Protocol | None:
    """The protocol from parsed data (relative paths from ``base``); problems go to ``ck``."""
    required = ("name", "blocks")
    top = Section.of(
        ck, data, (), required=required, optional=[k for k in TOP_KEYS if k not in required]
    )
    if not top.data:
        return None
    seen: dict = {}
    explicit = "agents" in top.data
    if explicit:
        agents = read_agents(ck, top.data["agents"], base, seen)
    else:
        agents = implicit_agents(ck, top.data.get("blocks"), base, seen)
    blocks = read_blocks(ck, top.data.get("blocks"), agents, explicit)
    main = [b for b in blocks if not b.practice] or blocks
    used = [agents[label] for b in main for label in b.agents]
    strings = read_strings(ck, top.data.get("strings"))
    questions = tuple(read_questions(ck, top.data.get("questions"), used))
    _check_label_columns(ck, agents, questions)
    return Protocol(
        name=_name(top),
        version=_version(top),
        seed=top.integer("seed", 0, low=0),
        description=top.text("description", "") or "",
        blocks=tuple(blocks),
        agents=MappingProxyType(agents),
        display=read_display(ck, top.data.get("display")),
        input=read_input(ck, top.data.get("input"), base),
        trial=read_trial(ck, top.data.get("trial")),
        questions=questions,
        instructions=read_instructions(ck, top.data.get("instructions"), blocks, strings),
        strings=strings,
        streams=read_streams(ck, top.data.get("streams")),
        participant_info=read_info_fields(ck, top.data.get("participant_info")),
        triggers=read_triggers(ck, top.data.get("triggers")),
        life=read_life(ck, top.data.get("life")),  # agent life (issue #10)
    )


def _check_label_columns(ck: Checker, agents: dict, questions: tuple) -> None:
    """An agent label and a question cannot share a trials.csv column."""
    ids = {q.id for q in questions}
    for a in agents.values():
        for name in a.labels:
            if name in ids:
                ck.error(
                    ("agents", a.label, "labels", name),
                    f"label '{name}' has the name of a question (both would be the "
                    "trials.csv column); rename one of them",
                    key=True,
                )


def _name(top: Section) -> str:
    name = top.string("name", "protocol")
    if not _NAME.match(name):
        top.error(
            "name",
            "expected letters, digits, '_', '-' or '.' (it names the data "
            f"folder), found {describe(name)}",
        )
    return name


def _version(top: Section) -> str:
    value = top.data.get("version", "1")
    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        top.error("version", f"expected a version like 1 or '1.2', found {describe(value)}")
        return "1"
    return str(value)


def read_instructions(
    ck: Checker, value: Any, blocks: list[Block], strings: Strings
) -> Instructions:
    """The instruction texts; those not given come from ``strings``."""
    s = Section.of(ck, value, ("instructions",), optional=INSTRUCTION_KEYS)
    names = [b.name for b in blocks]
    intro = s.sub("blocks", optional=None)
    texts = {}
    for name in intro.data:
        if name not in names:
            intro.error(
                name,
                f"no block '{name}'{suggest(str(name), names)}; blocks: {', '.join(names)}",
                key_pos=True,
            )
        else:
            texts[name] = intro.string(name, "")
    every, break_text = 0, strings.break_text
    if s.data.get("break") is not None:
        b = s.sub("break", required=("every",), optional=("text",))  # BREAK_KEYS
        every = b.integer("every", 0, low=0, high=10_000)
        break_text = b.string("text", strings.break_text)
    return Instructions(
        start=s.string("start", strings.start),
        block_intro=MappingProxyType(texts),
        break_every=every,
        break_text=break_text,
        end=s.string("end", strings.end),
    )
