"""The exploration loop: one iteration per displayed frame.

Per frame, on the screen loop: keys (Escape / pause) first, then the latest
stick sample - taken as late as possible before drawing - the model step with
the measured frame interval, the agent drawn, the flip, and the frame record
sent to every observer through the event log's one path (the data log writes
it to the journal). The model is stepped with
``dt`` = the interval between the two previous flips (the nominal frame
period for the first frame and after a pause); that ``dt`` is what is logged.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from experiment.protocol.plan import PlannedTrial
from experiment.protocol.schema import TrialSettings
from experiment.record import pack_frame
from experiment.session.inputs import Inputs
from experiment.session.interfaces import Life, Model, Renderer, StickSample
from experiment.session.loop import ScreenLoop
from experiment.session.participant import Participant


@dataclass
class TrialProgress:
    """What is known about the running trial (enough to write its row at any moment)."""

    trial: PlannedTrial
    start_time: float | None = None
    end_time: float | None = None
    n_frames: int = 0
    dropped: int = 0
    end_reason: str = ""
    answers: dict[str, tuple[Any, float]] = field(default_factory=dict)
    row_sent: bool = False


def missed_refreshes(interval: float, period: float) -> int:
    """Refreshes missed between two flips ``interval`` apart (0 when on time)."""
    return max(0, int(round(interval / period)) - 1)


def explore(
    loop: ScreenLoop,
    settings: TrialSettings,
    hint: str,
    axis_map: Callable[[StickSample], Any],
    progress: TrialProgress,
    model: Model,
    renderer: Renderer,
    life: Life | None = None,
) -> None:
    """Run the exploration of ``progress.trial`` until its end condition; fills ``progress``.

    With a ``life``, each frame's life state is taken at the coming flip (0 for the
    first frame, then the last flip + one period, on the trial's own time), drawn
    and logged with the frame.
    """
    period = loop.display.period
    trial_no = progress.trial.index
    m = np.zeros(3)
    ntc = np.zeros((3, 8))
    lv = np.zeros(4)
    step_dt, prev_flip, excluded, frame = period, None, 0.0, 0
    loop.reader.hold_buttons()
    loop.screen.prepare_exploration(hint)  # the back buffer is empty: the last flip cleared it
    while True:
        loop.display.wait_for_frame()
        step = loop.read()
        if step.spent:
            excluded += step.spent
            step_dt, prev_flip = period, None
        sample = step.inputs.sample
        m[:] = axis_map(sample)
        model.step_into(m, step_dt, ntc)
        if life is None:
            renderer.draw(ntc[2])
        else:
            life.at_into(_life_time(progress, period), lv)
            renderer.draw(ntc[2], lv)
        loop.screen.exploration(hint)
        t = loop.flip()
        row = loop.events.frame_row()  # the journal's next row when no observer keeps records
        record = pack_frame(trial_no, frame, t, step_dt, sample.time, sample, m, ntc, lv, row)
        if prev_flip is not None:
            step_dt = t - prev_flip
            progress.dropped += missed_refreshes(step_dt, period)
        if progress.start_time is None:
            progress.start_time = t
        prev_flip = t
        frame += 1
        progress.n_frames, progress.end_time = frame, t  # before the observers: if one
        loop.events.notify("frame", record)  # fails, the row still counts this logged frame
        i = step.inputs
        inputs = Inputs(t, sample, i.pressed, i.keys, i.text, i.pointer)
        reason = _end_reason(
            loop.participant, settings, t - progress.start_time - excluded, inputs, period
        )
        if reason:
            progress.end_reason = reason
            loop.events.emit("exploration_end", reason, time=t)
            return


def _life_time(progress: TrialProgress, period: float) -> float:
    """The coming flip's time since the trial's first frame (predicted one period on)."""
    if progress.start_time is None or progress.end_time is None:
        return 0.0
    return progress.end_time + period - progress.start_time


def _end_reason(
    participant: Participant,
    settings: TrialSettings,
    explored: float,
    inputs: Inputs,
    period: float,
) -> str:
    """Why the exploration ends after the frame just shown ('' = it goes on).

    A timed trial shows the frames whose display interval starts before
    ``duration``: it ends after the frame whose interval (``period``) reaches
    it, so a 20 s trial at 60 Hz shows exactly 1,200 frames (``explored`` is the
    time since the first frame's flip, pauses excluded).
    """
    if (
        settings.end in ("time", "either")
        and settings.duration is not None
        and explored + period >= settings.duration - 1e-9
    ):
        return "time"
    if settings.end in ("button", "either") and explored >= settings.min_duration:
        if participant.end_trial(inputs, explored):
            return "button"
    return ""
