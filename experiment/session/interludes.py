"""The screens around the exploration: instructions, the centre gate, the countdown."""

from __future__ import annotations

import math
import re
from typing import Any

#: An instruction screen cannot be left before this (a held button does not skip it).
MIN_READ = 0.3


_LIST_ITEM = re.compile(r"^\s*([-*\u2022]|\d+[.)])\s")


def reflow(text: str) -> str:
    """Join the lines of each paragraph (blank lines separate paragraphs; list items stay)."""
    paragraphs = []
    for para in re.split(r"\n\s*\n", text.strip()):
        lines = [ln.strip() for ln in para.splitlines()]
        out = lines[:1]
        for ln in lines[1:]:
            if _LIST_ITEM.match(ln):
                out.append(ln)
            else:
                out[-1] = f"{out[-1]} {ln}"
        paragraphs.append("\n".join(out))
    return "\n\n".join(paragraphs)


def show_instructions(s: Any, text: str, hint: str | None = None) -> None:
    """Show ``text`` (reflowed) until the participant continues."""
    text = reflow(text)
    s.reader.hold_buttons()
    t0 = s.io.clock()
    while True:
        inputs = s.reader.read()
        s.controls.check(inputs.keys)
        if not inputs.sample.connected:
            s.controls.wait_for_device()
            continue
        elapsed = inputs.now - t0
        if elapsed >= MIN_READ and s.spec.participant.continue_screen(inputs, elapsed):
            return
        s.io.screen.message(text, hint)
        s.io.display.flip()


def centre_gate(s: Any, title: str) -> None:
    """Wait until the stick has stayed within the gate radius of the centre for ``hold`` s."""
    gate = s.spec.protocol.trial.centre_gate
    if not gate.enabled:
        return
    text = f"{title}\n\n{s.strings.centre_gate}" if title else s.strings.centre_gate
    inside_since = None
    while True:
        keys, _ = s.reader.poll_keys()
        if s.controls.check(keys):
            inside_since = None
        sample, _ = s.reader.sample()
        if not sample.connected:
            s.controls.wait_for_device()
            inside_since = None
            continue
        now = s.io.clock()
        inside = math.sqrt(sample.x**2 + sample.y**2 + sample.z**2) <= gate.radius
        if inside:
            inside_since = now if inside_since is None else inside_since
            if now - inside_since >= gate.hold:
                return
        else:
            inside_since = None
        s.io.screen.gate(text, (sample.x, sample.y), gate.radius, inside)
        s.io.display.flip()


def countdown(s: Any) -> None:
    """Show the seconds left before the exploration starts (protocol ``trial.countdown``)."""
    seconds = s.spec.protocol.trial.countdown
    if seconds <= 0:
        return
    end = s.io.clock() + seconds
    while True:
        keys, _ = s.reader.poll_keys()
        end += s.controls.check(keys)
        left = end - s.io.clock()
        if left <= 0:
            return
        s.io.screen.message(s.strings.countdown.format(seconds=math.ceil(left)))
        s.io.display.flip()
