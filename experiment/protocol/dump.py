"""``Protocol.to_yaml``: the resolved protocol, as written into each session folder.

Everything is explicit (defaults filled in, implicit agents listed, ``options:
profiles`` expanded to ``{id, label}`` items, paths absolute), and the text
loads again with :func:`experiment.protocol.load_protocol`.
"""

from __future__ import annotations

from dataclasses import asdict, fields
from pathlib import Path
from typing import Any

import yaml

from experiment.files.paths import profiles_dir
from experiment.protocol.kinds import kind_of
from experiment.protocol.participants import InfoField
from experiment.protocol.references import faces_dir
from experiment.protocol.schema import Agent, Block, Protocol, Question, TrialSettings
from experiment.protocol.triggers import triggers_to_yaml


def protocol_to_yaml(p: Protocol) -> str:
    header = (
        f"# Resolved protocol '{p.name}' (version {p.version}), as run by PADlab.\n"
        f"# Source: {p.source_path}  sha256: {p.sha256}\n"
    )
    return header + yaml.dump(
        protocol_to_data(p), Dumper=_Dumper, sort_keys=False, allow_unicode=True, width=100
    )


class _Dumper(yaml.SafeDumper):
    """Block style, except lists of scalars (``[a, b]``); multi-line text as ``|`` blocks."""


def _list(dumper: yaml.SafeDumper, data: list) -> yaml.Node:
    flow = all(isinstance(x, (str, int, float, bool)) or x is None for x in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)


def _str(dumper: yaml.SafeDumper, data: str) -> yaml.Node:
    style = "|" if "\n" in data else None
    return dumper.represent_scalar("tag:yaml.org,2002:str", data, style=style)


_Dumper.add_representer(list, _list)
_Dumper.add_representer(str, _str)


def protocol_to_data(p: Protocol) -> dict[str, Any]:
    """Plain data (lists, dicts, scalars) for the resolved protocol."""
    display = asdict(p.display)
    display["size"] = list(p.display.size)
    display["background"] = list(p.display.background)
    return {
        "name": p.name,
        "version": p.version,
        "seed": p.seed,
        "description": p.description,
        "display": display,
        "input": _input(p),
        "agents": {label: _agent(a) for label, a in p.agents.items()},
        "blocks": [_block(b) for b in p.blocks],
        "trial": _trial(p.trial),
        "questions": [_question(q) for q in p.questions],
        "instructions": {
            "start": p.instructions.start,
            "blocks": dict(p.instructions.block_intro),
            "break": {"every": p.instructions.break_every, "text": p.instructions.break_text},
            "end": p.instructions.end,
        },
        "strings": {f.name: getattr(p.strings, f.name) for f in fields(p.strings)},
        "streams": {
            "osc": asdict(p.streams.osc) if p.streams.osc else None,
            "lsl": p.streams.lsl,
            "external_face": p.streams.external_face,
            "include_participant": p.streams.include_participant,
        },
        "participant_info": [_info_field(f) for f in p.participant_info],
        "triggers": triggers_to_yaml(p.triggers),
        "life": p.life.to_dict(),  # agent life (issue #10)
    }


def _input(p: Protocol) -> dict[str, Any]:
    i = p.input
    return {
        "source": i.source,
        "axis_map": i.axis_map.to_dict(),
        "calibration": str(i.calibration) if i.calibration else None,
        "end_button": i.end_button,
        "confirm_button": i.confirm_button,
    }


def _reference(name: str, path: Path | None, folder: Path) -> str:
    """The bare name when it resolves to the project folder, else the absolute path."""
    if path is None or path == (folder / f"{name}.yaml").resolve():
        return name
    return str(path)


def _agent(a: Agent) -> dict[str, Any]:
    out: dict[str, Any] = {
        "profile": _reference(a.profile, a.profile_path, profiles_dir()),
        "face": _reference(a.face, a.face_path, faces_dir()),
    }
    if a.labels:
        out["labels"] = dict(a.labels)
    return out


def _block(b: Block) -> dict[str, Any]:
    return {
        "name": b.name,
        "practice": b.practice,
        "trials": list(b.agents),
        "repetitions": b.repetitions,
        "order": b.order,
        "constraints": {"no_immediate_repeat": b.constraints.no_immediate_repeat},
    }


def _trial(t: TrialSettings) -> dict[str, Any]:
    out: dict[str, Any] = {"end": t.end}
    if t.duration is not None:
        out["duration"] = t.duration
    out.update(
        min_duration=t.min_duration, centre_gate=asdict(t.centre_gate), countdown=t.countdown
    )
    return out


def _info_field(f: InfoField) -> dict[str, Any]:
    out: dict[str, Any] = {"id": f.id, "type": f.type, "required": f.required}
    for key in ("label", "description"):
        if getattr(f, key):
            out[key] = getattr(f, key)
    if f.choices:
        out["choices"] = list(f.choices)
    for key in ("min", "max"):
        if getattr(f, key) is not None:
            out[key] = getattr(f, key)
    return out


def _question(q: Question) -> dict[str, Any]:
    out: dict[str, Any] = {"id": q.id, "type": q.type, "prompt": q.prompt, "response": q.response}
    out.update(kind_of(q).to_yaml(q))
    return out
