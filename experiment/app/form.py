"""The participant form: ID, session and the protocol's ``participant_info`` fields.

Values come from the command line first (``--participant``, ``--session``,
``--info id=value``); what is still missing is asked in a PsychoPy dialog
when the ID is missing, or else on the terminal, when both ends of it are
interactive. Without a terminal a required field that was not given is an
error (exit 2), never a silent empty value.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from experiment.files.errors import UsageError
from experiment.protocol.participants import InfoField, check_given, parse_value

#: Tries on the terminal before giving up on a field.
TERMINAL_TRIES = 3


@dataclass(frozen=True)
class Identity:
    """Who sits in front of the screen: ID (without ``sub-``), session and form values."""

    participant: str
    session: int
    info: dict[str, Any]


def normalise_id(participant: str) -> str:
    """The participant ID as PADlab keeps it: ``sub-07`` and ``07`` are the same person."""
    text = str(participant).strip()
    return text[4:] if text.startswith("sub-") else text


def interactive() -> bool:
    return sys.stdin.isatty() and sys.stdout.isatty()


def ask_identity(
    participant: str | None,
    session: int | None,
    given: dict[str, str],
    fields: tuple[InfoField, ...],
    *,
    tty: bool | None = None,
) -> Identity:
    """The participant's identity and form values (see the module's docstring)."""
    tty = interactive() if tty is None else tty
    values = check_given(fields, given)
    if participant is None and tty:
        participant, session, typed = _dialog(session, [f for f in fields if f.id not in values])
        values.update(typed)
    if participant is None or not normalise_id(participant):
        raise UsageError("--participant is required (no dialog: not an interactive terminal)")
    missing = [f for f in fields if f.id not in values]
    if missing and tty:
        values.update(ask_on_terminal(missing, input))
    for f in fields:
        if f.id not in values:
            values[f.id] = parse_value(f, "")  # UsageError when required
    return Identity(normalise_id(participant), int(session or 1), values)


def ask_on_terminal(fields: list[InfoField], read: Callable[[str], str]) -> dict[str, Any]:
    """Ask each field with ``read(prompt)``; a wrong value is asked again, up to 3 times."""
    out: dict[str, Any] = {}
    for f in fields:
        for attempt in range(TERMINAL_TRIES):
            try:
                out[f.id] = parse_value(f, read(_prompt(f)))
                break
            except UsageError as exc:
                if attempt == TERMINAL_TRIES - 1:
                    raise
                print(f"  {exc}", file=sys.stderr)
    return out


def _prompt(f: InfoField) -> str:
    hint = f" [{'/'.join(f.choices)}]" if f.choices else ""
    return f"{f.shown}{hint}{' (required)' if f.required else ''}: "


def _dialog(
    session: int | None, fields: list[InfoField]
) -> tuple[str | None, int | None, dict[str, Any]]:
    try:
        from psychopy import gui
    except Exception as exc:  # noqa: BLE001 - no GUI toolkit: ask on the command line instead
        raise UsageError(
            f"--participant is required (the dialog is not available: {exc})"
        ) from None
    info: dict[str, Any] = {"participant": "", "session": session or 1}
    for f in fields:
        info[f.shown] = ["", *f.choices] if f.choices else ""
    dlg = gui.DlgFromDict(info, title="PADlab session", sortKeys=False)
    if not dlg.OK:
        raise UsageError("cancelled in the dialog")
    values = {f.id: parse_value(f, str(info[f.shown])) for f in fields}
    return (str(info["participant"]).strip() or None), int(info["session"]), values
