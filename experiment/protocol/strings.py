"""Every string PADlab shows on screen, with English defaults.

A protocol overrides any of them under ``strings:`` (for another language, or
other wording). ``start``, ``break_text`` and ``end`` are the default
instruction texts: a protocol's ``instructions`` section, when it gives them,
wins. ``block_intro`` is the title above a block's instruction text. Some
strings contain ``{placeholders}``, filled in by the session; an override may
use only the placeholders listed in :data:`PLACEHOLDERS`.
"""

from __future__ import annotations

import string
from collections.abc import Mapping
from dataclasses import dataclass, fields
from types import MappingProxyType

#: Instruction texts used when a protocol's ``instructions`` section omits them.
DEFAULT_START = "Welcome, and thank you for taking part.\n\nPress the button to begin."
DEFAULT_BREAK = "Take a short break. Press the button when you are ready to go on."
DEFAULT_END = "This is the end of the session. Thank you!"


@dataclass(frozen=True)
class Strings:
    """On-screen texts (attribute names are the keys under ``strings:``)."""

    continue_hint: str = "Press the button to continue."
    continue_hint_keyboard: str = "Press the space bar to continue."
    centre_gate: str = "Please let go of the stick so that it returns to the centre."
    countdown: str = "{seconds}"
    trial_title: str = "Trial {trial} of {total}"
    agent_intro: str = "{agent}"
    explore_hint: str = "Move the stick and watch how the face reacts."
    end_trial_hint: str = "Press the button when you are done."
    choice_hint_stick: str = "Tilt the stick to choose, press the button to confirm."
    choice_hint_keyboard: str = "Use the arrow keys to choose, Enter to confirm."
    choice_hint_mouse: str = "Click your answer, then click Confirm."
    scale_hint_stick: str = "Tilt the stick left or right, press the button to confirm."
    scale_hint_keyboard: str = "Use the left and right arrow keys, Enter to confirm."
    scale_hint_mouse: str = "Click on the scale, then click Confirm."
    text_hint: str = "Type your answer and press Enter."
    confirm: str = "Confirm"
    pause: str = "Paused. The experimenter will resume the session."
    device_lost: str = "The stick is disconnected. Please ask the experimenter."
    escape_confirm: str = "End the session now? Press {yes} to end it, {no} to go on."
    escape_yes: str = "y"  # the key that confirms ending the session (French: "o")
    escape_no: str = "n"  # the key that goes on (Escape also goes on)
    block_intro: str = "Block {block}"
    start: str = DEFAULT_START
    break_text: str = DEFAULT_BREAK
    end: str = DEFAULT_END


#: Placeholders each string may contain (strings not listed take none).
PLACEHOLDERS: Mapping[str, frozenset[str]] = MappingProxyType(
    {
        "countdown": frozenset({"seconds"}),
        "trial_title": frozenset({"trial", "total"}),
        "agent_intro": frozenset({"agent"}),
        "block_intro": frozenset({"block"}),
        "escape_confirm": frozenset({"yes", "no"}),
    }
)

#: Strings that name a key (lower-case PsychoPy key names), not texts.
KEY_STRINGS: tuple[str, ...] = ("escape_yes", "escape_no")


def string_keys() -> tuple[str, ...]:
    """The keys allowed under ``strings:``, in declaration order."""
    return tuple(f.name for f in fields(Strings))


def placeholders_in(text: str) -> set[str]:
    """The ``{names}`` used in ``text``; raises ValueError for a malformed format string."""
    names = set()
    for _, name, _, _ in string.Formatter().parse(text):
        if name is not None:
            names.add(name)
    return names
