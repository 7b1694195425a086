"""Problems found in user input, reported as ``FILE:LINE:COL: message``.

Every boundary that reads a user file (profiles, protocols, expression tables,
calibration, face parameters) collects :class:`Problem` objects and raises one
:class:`InputError` holding all of them; the CLI prints them and exits 2.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Sequence
from dataclasses import dataclass


@dataclass(frozen=True)
class Problem:
    """One problem in one file, 1-based line and column (0 when unknown)."""

    file: str
    line: int
    col: int
    message: str

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.col}: {self.message}"


#: Longest text quoted from a user's file in a message; longer values are cut (see abbreviate).
MAX_QUOTE = 60


def abbreviate(text: str, limit: int = MAX_QUOTE) -> str:
    """``text`` itself if short, else its start and how long it was (messages stay one line)."""
    text = str(text)
    if len(text) <= limit:
        return text
    return f"{text[: limit - 20]}... ({len(text)} characters)"


class InputError(Exception):
    """Bad user input: one or more problems, each with its location."""

    def __init__(self, problems: Sequence[Problem]):
        self.problems = tuple(problems)
        super().__init__("\n".join(str(p) for p in self.problems))


class UsageError(Exception):
    """A bad command-line argument (printed as ``padlab: error: ...``, exit 2)."""


def suggest(word: str, choices: Iterable[str]) -> str:
    """Return ``" (did you mean 'x'?)"`` for the closest choice, or ``""``."""
    if len(str(word)) > 2 * MAX_QUOTE:  # a pasted blob is no typo
        return ""
    matches = difflib.get_close_matches(str(word), [str(c) for c in choices], n=1, cutoff=0.6)
    return f" (did you mean '{matches[0]}'?)" if matches else ""


def format_path(path: Sequence[str | int]) -> str:
    """Render a key path like ``emotions.joy.curve[2]``."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + abbreviate(str(part))
    return out or "(top level)"
