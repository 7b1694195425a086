"""The screen loop every screen of a session runs on.

Each frame of every screen (instructions, centre gate, countdown, exploration,
questions) does the same five things in the same order, here in one place:

1. **poll** the keys (and the text typed);
2. **controls**: log the keys, act on Escape and the pause key;
3. **sample** the stick (as late as possible before drawing) and the mouse;
4. **device loss**: when the stick is gone, wait on the lost-device screen until
   it is back, then sample again;
5. **draw** the screen's stimuli (on :attr:`ScreenLoop.screen`, or the agent's
   renderer) and **flip** (:meth:`ScreenLoop.flip`).

Steps 1-4 are :meth:`ScreenLoop.read`; it returns the :class:`Inputs` and the
seconds spent on experimenter screens, which each screen leaves out of its own
timing. The experimenter screens themselves live in :mod:`experiment.session.control`.
"""

from __future__ import annotations

from dataclasses import dataclass

from experiment.session.control import Controls
from experiment.session.events import EventLog
from experiment.session.frame import Frame
from experiment.session.inputs import InputReader, Inputs
from experiment.session.interfaces import Clock, Display, Screen
from experiment.session.participant import Participant


@dataclass(frozen=True, slots=True)
class Step:
    """One read: the inputs, and the seconds spent on Escape, pause or a lost stick."""

    inputs: Inputs
    spent: float


class ScreenLoop:
    """What every screen runs with: the frame, the controls and the participant."""

    def __init__(self, frame: Frame, controls: Controls, participant: Participant):
        self.frame = frame
        self.controls = controls
        self.participant = participant

    @property
    def display(self) -> Display:
        return self.frame.display

    @property
    def screen(self) -> Screen:
        return self.frame.screen

    @property
    def reader(self) -> InputReader:
        return self.frame.reader

    @property
    def events(self) -> EventLog:
        return self.frame.events

    @property
    def clock(self) -> Clock:
        return self.frame.clock

    def read(self, text_entry: bool = False) -> Step:
        """Poll, controls, sample, device loss (``text_entry``: the pause key is text)."""
        reader = self.frame.reader
        keys, text = reader.poll_keys()
        spent = self.controls.check(keys, text_entry=text_entry)
        sample, pressed = reader.sample()
        if not sample.connected:
            spent += self.controls.wait_for_device()
            sample, pressed = reader.sample()
        inputs = Inputs(self.frame.clock(), sample, pressed, keys, text, reader.pointer.state())
        return Step(inputs, spent)

    def flip(self) -> float:
        """Show this frame's stimuli (drawn since the last flip); returns the flip time."""
        return self.frame.flip()
