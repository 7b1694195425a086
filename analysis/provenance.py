"""How each session was run, read from its session.json: input, renderer, protocol, simulated.

A session counts as *simulated* when its input device is the simulated participant
(``input.device`` or ``input.description.kind`` is ``simulated``) or session.json
says ``"simulated": true``. Pilots run that way look exactly like real data
downstream, so the loader leaves them out of a folder that also holds real
sessions (unless asked), and says so.
"""

from __future__ import annotations

import pandas as pd

SIMULATED = "simulated"


def input_kind(meta: dict) -> str:
    """``description.kind`` of the input (hid, mouse, scripted, simulated, ...), else the spec."""
    raw_inp = meta.get("input")
    inp = raw_inp if isinstance(raw_inp, dict) else {}
    raw_desc = inp.get("description")
    desc = raw_desc if isinstance(raw_desc, dict) else {}
    kind = desc.get("kind") or inp.get("device") or "not recorded"
    return str(kind).split(":", 1)[0]


def renderer(meta: dict) -> str:
    """The renderer session.json names (``renderer``), else what its refresh note says."""
    value = meta.get("renderer")
    if isinstance(value, dict):
        value = value.get("name") or value.get("kind")
    if value:
        return str(value)
    note = str(meta.get("refresh_note") or "")
    return "software OpenGL" if "software OpenGL" in note else "not recorded"


def is_simulated(meta: dict) -> bool:
    """True for a session run by the simulated participant."""
    return bool(meta.get("simulated")) or input_kind(meta) == SIMULATED


def provenance(meta: dict) -> dict:
    """The provenance columns of one session's row."""
    return {
        "input_kind": input_kind(meta),
        "renderer": renderer(meta),
        "clock": str(meta.get("clock") or "not recorded"),
        "simulated": is_simulated(meta),
    }


def choose(metas: list[dict], include_simulated: bool) -> tuple[list[bool], list[str]]:
    """Which sessions to load, and the notes saying what was left out or how to read it."""
    sim = [is_simulated(m) for m in metas]
    if all(sim):
        return [True] * len(metas), [
            "SIMULATED DATA: every session was run by the simulated participant (a demo or "
            "pilot); these numbers are not from people"
        ]
    if any(sim) and not include_simulated:
        return [not s for s in sim], [
            f"{sum(sim)} simulated session(s) left out (the folder also holds real ones); "
            "--include-simulated keeps them"
        ]
    notes = [f"{sum(sim)} simulated session(s) included with the real ones"] if any(sim) else []
    return [True] * len(metas), notes


def protocol_notes(sessions: pd.DataFrame) -> list[str]:
    """A note for each protocol name that comes with more than one sha256."""
    notes = []
    for name, group in sessions.groupby("protocol", sort=True):
        hashes = sorted(h for h in set(group["protocol_sha256"]) if h)
        if len(hashes) > 1:
            counts = ", ".join(
                f"{h[:12]}… ({int((group['protocol_sha256'] == h).sum())})" for h in hashes
            )
            notes.append(
                f"protocol {name!r} comes in {len(hashes)} versions (sha256 {counts}): "
                "sessions of different protocol files are pooled"
            )
    return notes
