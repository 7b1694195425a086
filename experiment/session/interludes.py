"""The screens between explorations: instructions, the centre gate, the countdown.

Each runs on the screen loop (:class:`~experiment.session.loop.ScreenLoop`).
"""

from __future__ import annotations

import math
import re

from experiment.protocol.schema import CentreGate
from experiment.session.loop import ScreenLoop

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


def show_instructions(loop: ScreenLoop, text: str, hint: str | None = None) -> None:
    """Show ``text`` (reflowed) until the participant continues."""
    text = reflow(text)
    loop.reader.hold_buttons()
    t0 = loop.clock()
    while True:
        inputs = loop.read().inputs
        elapsed = inputs.now - t0
        if elapsed >= MIN_READ and loop.participant.continue_screen(inputs, elapsed):
            return
        loop.screen.message(text, hint)
        loop.flip()


def centre_gate(loop: ScreenLoop, gate: CentreGate, text: str) -> None:
    """Wait until the stick has stayed within the gate radius of the centre for ``hold`` s."""
    if not gate.enabled:
        return
    inside_since: float | None = None
    while True:
        step = loop.read()
        if step.spent:  # a pause, Escape or a lost stick: hold again from the start
            inside_since = None
        sample, now = step.inputs.sample, step.inputs.now
        inside = math.sqrt(sample.x**2 + sample.y**2 + sample.z**2) <= gate.radius
        if inside:
            inside_since = now if inside_since is None else inside_since
            if now - inside_since >= gate.hold:
                return
        else:
            inside_since = None
        loop.screen.gate(text, (sample.x, sample.y), gate.radius, inside)
        loop.flip()


def countdown(loop: ScreenLoop, seconds: float, label: str) -> None:
    """Show the seconds left (``label`` formats ``{seconds}``) before the exploration starts."""
    if seconds <= 0:
        return
    end = loop.clock() + seconds
    while True:
        step = loop.read()
        end += step.spent
        left = end - step.inputs.now
        if left <= 0:
            return
        loop.screen.message(label.format(seconds=math.ceil(left)))
        loop.flip()
