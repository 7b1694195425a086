"""Readers for ``agents`` and ``blocks``, and the rules that tie them together.

Without an ``agents`` section every profile named in a block is its own agent,
labelled with the profile's name and shown with the default face.
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Mapping
from pathlib import Path
from types import MappingProxyType
from typing import Any

from experiment.files.checks import Checker, describe
from experiment.files.errors import suggest
from experiment.files.yamlio import Key
from experiment.protocol.fields import Section
from experiment.protocol.references import check_face, check_profile
from experiment.protocol.schema import ORDERS, Agent, Block, Constraints
from experiment.record import AGENT_COLUMNS, TRIAL_COLUMNS

DEFAULT_FACE = "default"
AGENT_KEYS = ("profile", "face", "labels")
CONSTRAINT_KEYS = ("no_immediate_repeat",)
BLOCK_KEYS = ("name", "practice", "trials", "profiles", "repetitions", "order", "constraints")
LATIN = ("latin_square", "balanced_latin_square")
_LABEL_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
#: Column names an agent label cannot take.
RESERVED_COLUMNS = frozenset(TRIAL_COLUMNS + AGENT_COLUMNS)


def read_agents(ck: Checker, value: Any, base: Path, seen: dict) -> dict[str, Agent]:
    """``label: {profile, face}`` or ``label: PROFILE`` for each agent."""
    agents: dict[str, Agent] = {}
    top = ck.mapping(value, ("agents",))
    if top is None:
        return agents
    if not top:
        ck.error(("agents",), "expected at least one agent")
    for label, spec in top.items():
        path: Key = ("agents", label)
        if isinstance(spec, str):
            spec = {"profile": spec}
        elif not isinstance(spec, dict):
            ck.error(
                path,
                f"expected a profile name or a mapping with profile (and face), "
                f"found {describe(spec)}",
            )
            continue
        s = Section.of(ck, spec, path, required=("profile",), optional=AGENT_KEYS[1:])
        if "profile" not in s.data:
            continue
        profile, profile_path = check_profile(ck, s.data["profile"], s.at("profile"), base, seen)
        face, face_path = check_face(ck, s.data.get("face", DEFAULT_FACE), s.at("face"), base, seen)
        agents[str(label)] = Agent(
            str(label), profile, face, profile_path, face_path, read_labels(s)
        )
    _check_same_labels(ck, agents)
    return agents


def read_labels(s: Section) -> Mapping[str, str]:
    """An agent's ``labels:``: name -> a short text (numbers and booleans are written as text)."""
    out: dict[str, str] = {}
    lab = s.sub("labels", optional=None)
    for name, value in lab.data.items():
        key = str(name)
        if not _LABEL_NAME.match(key):
            lab.error(
                name,
                f"expected a label name of letters, digits and '_' (it is a "
                f"trials.csv column), found {describe(name)}",
                key_pos=True,
            )
        elif key in RESERVED_COLUMNS or key.endswith("_rt"):
            lab.error(
                name,
                f"'{key}' is already a trials.csv column (or looks like a response "
                "time column); choose another label name",
                key_pos=True,
            )
        elif isinstance(value, bool):
            out[key] = "1" if value else "0"
        elif isinstance(value, str | int | float) and str(value).strip():
            out[key] = str(value)
        else:
            lab.error(name, f"expected a short text or number, found {describe(value)}")
    return MappingProxyType(out)


def _check_same_labels(ck: Checker, agents: dict[str, Agent]) -> None:
    """Every agent gives the same label names (a column empty for one agent is a typo)."""
    names: dict[str, str] = {}  # label name -> first agent that has it
    for a in agents.values():
        for name in a.labels:
            names.setdefault(name, a.label)
    for a in agents.values():
        for name, first in names.items():
            if name not in a.labels:
                ck.error(
                    ("agents", a.label, "labels"),
                    f"agent '{a.label}' has no label '{name}' (agent '{first}' has it)"
                    f"{suggest(name, list(a.labels))}; give every agent the same labels",
                )


def implicit_agents(ck: Checker, blocks: Any, base: Path, seen: dict) -> dict[str, Agent]:
    """One agent per profile named in the blocks (used when there is no ``agents`` section)."""
    agents: dict[str, Agent] = {}
    if not blocks:
        return agents
    # the default face of the agents made from profile names, reported at `blocks`
    face, face_path = check_face(ck, DEFAULT_FACE, ("blocks",), base, seen)
    for i, block in enumerate(blocks if isinstance(blocks, list) else []):
        if not isinstance(block, dict):
            continue
        for key in ("trials", "profiles"):
            names = block.get(key)
            for j, name in enumerate(names if isinstance(names, list) else []):
                if isinstance(name, str) and name not in agents:
                    path = ("blocks", i, key, j)
                    profile, profile_path = check_profile(ck, name, path, base, seen)
                    if profile_path is not None:
                        agents[name] = Agent(name, profile, face, profile_path, face_path)
    return agents


def read_blocks(ck: Checker, value: Any, agents: dict[str, Agent], explicit: bool) -> list[Block]:
    blocks: list[Block] = []
    if value is None:
        return blocks  # missing: already reported as a missing required key
    items = ck.sequence(value, ("blocks",), min_len=1)
    names: dict[str, int] = {}
    for i, item in enumerate(items or []):
        s = Section.of(ck, item, ("blocks", i), required=("name",), optional=BLOCK_KEYS[1:])
        name = s.string("name", f"block {i + 1}")
        if name in names:
            s.error("name", f"duplicate block name '{name}' (also blocks[{names[name]}])")
        names.setdefault(name, i)
        block = _read_block(s, name, agents, explicit)
        if block is not None:
            blocks.append(block)
    return blocks


def _read_block(s: Section, name: str, agents: dict[str, Agent], explicit: bool) -> Block | None:
    has_trials, has_profiles = s.has("trials"), s.has("profiles")
    if has_trials == has_profiles:
        s.error(
            None,
            "expected exactly one of 'trials' (a list of agents) or 'profiles' "
            f"(profiles x repetitions), found {'both' if has_trials else 'neither'}",
        )
        return None
    if has_trials:
        labels = _trial_labels(s, agents, explicit)
    else:
        labels = _profile_labels(s, agents, explicit)
    order = s.choice("order", "fixed", ORDERS)
    c = s.sub("constraints", optional=CONSTRAINT_KEYS)
    block = Block(
        name=name,
        agents=tuple(labels or ()),
        repetitions=s.integer("repetitions", 1, low=1, high=1000),
        order=order,
        practice=s.boolean("practice", False),
        constraints=Constraints(no_immediate_repeat=c.boolean("no_immediate_repeat", False)),
    )
    if labels:
        _check_order(s, block)
    return block if labels else None


def _trial_labels(s: Section, agents: dict[str, Agent], explicit: bool) -> list[str] | None:
    items = s.ck.sequence(s.data["trials"], s.at("trials"), min_len=1)
    if items is None:
        return None
    what = "agent" if explicit else "profile"
    out = []
    for j, label in enumerate(items):
        path = (*s.at("trials"), j)
        if explicit and isinstance(label, int) and not isinstance(label, bool):
            label = str(label)  # agents labelled 1, 2, 3 (YAML keys read as numbers)
        if not isinstance(label, str) or not label.strip():
            s.ck.error(
                path,
                f"expected an {what} {'label' if explicit else 'name'}, found {describe(label)}",
            )
        elif label in agents:
            out.append(label)
        elif explicit:
            shown_by = [a.label for a in agents.values() if a.profile == label]
            hint = (
                (
                    f"; '{label}' is the profile of {', '.join(shown_by)}: list agent labels "
                    "under trials, or profile names under profiles"
                )
                if shown_by
                else ""
            )
            s.ck.error(
                path,
                f"no agent '{label}'{suggest(label, agents)}; "
                f"agents: {', '.join(agents) or 'none'}{hint}",
            )
    return out if len(out) == len(items) else None


def _profile_labels(s: Section, agents: dict[str, Agent], explicit: bool) -> list[str] | None:
    value = s.data["profiles"]
    if value == "all":
        if not explicit:
            s.error("profiles", "'all' needs an agents section (all of its agents)")
            return None
        return list(agents)
    items = s.ck.sequence(value, s.at("profiles"), min_len=1)
    if items is None:
        return None
    by_profile: dict[str, list[str]] = {}
    for agent in agents.values():
        by_profile.setdefault(agent.profile, []).append(agent.label)
    out = []
    for j, name in enumerate(items):
        path = (*s.at("profiles"), j)
        if not isinstance(name, str) or not name.strip():
            s.ck.error(path, f"expected a profile name, found {describe(name)}")
            continue
        labels = by_profile.get(name, [])
        if len(labels) == 1:
            out.append(labels[0])
        elif len(labels) > 1:
            s.ck.error(
                path,
                f"profile '{name}' is shown by several agents ({', '.join(labels)}); "
                "list the agents you mean under 'trials' instead",
            )
        elif explicit:
            given = ", ".join(f"{a.label} ({a.profile})" for a in agents.values())
            s.ck.error(
                path, f"no agent shows profile '{name}'{suggest(name, by_profile)}; agents: {given}"
            )
    return out if len(out) == len(items) else None


def _check_order(s: Section, block: Block) -> None:
    counts = Counter(block.agents)
    field = "trials" if s.has("trials") else "profiles"
    if block.order in LATIN:
        twice = sorted(label for label, n in counts.items() if n > 1)
        if twice:
            s.error(
                field,
                f"a {block.order} needs each agent once (use repetitions to repeat); "
                f"listed more than once: {', '.join(twice)}",
            )
            return
    if not block.constraints.no_immediate_repeat:
        return
    total = block.n_trials
    most = max(counts.values()) * block.repetitions
    sequence = block.agents * block.repetitions
    if block.order == "fixed":
        bad = [k + 1 for k in range(total - 1) if sequence[k] == sequence[k + 1]]
        if bad:
            s.error(
                "constraints",
                f"the fixed order repeats an agent at trials {bad[0]} and "
                f"{bad[0] + 1} of the block, against no_immediate_repeat",
            )
    elif most > (total + 1) // 2:
        s.error(
            "constraints",
            f"no_immediate_repeat is impossible: one agent has {most} of "
            f"the {total} trials; without immediate repetition it could have "
            f"at most {(total + 1) // 2}",
        )
