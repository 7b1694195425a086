"""The exploration loop: one iteration per displayed frame.

Per frame: keys (Escape / pause) first, then the latest stick sample - taken
as late as possible before drawing - the model step with the measured frame
interval, the agent drawn, the flip, and the frame record sent to every
observer (the data log writes it to the journal). The model is stepped with
``dt`` = the interval between the two previous flips (the nominal frame
period for the first frame and after a pause); that ``dt`` is what is logged.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from experiment.record import pack_frame
from experiment.session.inputs import Inputs


@dataclass
class TrialProgress:
    """What is known about the running trial (enough to write its row at any moment)."""

    trial: Any  # PlannedTrial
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


def explore(s: Any, progress: TrialProgress, model: Any, renderer: Any) -> None:
    """Run the exploration of ``progress.trial`` until its end condition; fills ``progress``."""
    settings = s.spec.protocol.trial
    period = s.io.display.period
    hint = s.strings.end_trial_hint if settings.end != "time" else s.strings.explore_hint
    trial_no = progress.trial.index
    m = np.zeros(3)
    ntc = np.zeros((3, 8))
    step_dt, prev_flip, excluded, frame = period, None, 0.0, 0
    s.reader.hold_buttons()
    while True:
        s.io.display.wait_for_frame()
        keys, _ = s.reader.poll_keys()
        spent = s.controls.check(keys)
        sample, pressed = s.reader.sample()
        if not sample.connected:
            spent += s.controls.wait_for_device()
            sample, pressed = s.reader.sample()
        if spent:
            excluded += spent
            step_dt, prev_flip = period, None
        m[:] = s.spec.axis_map(sample)
        model.step_into(m, step_dt, ntc)
        renderer.draw(ntc[2])
        s.io.screen.exploration(hint)
        t = s.io.display.flip()
        record = pack_frame(trial_no, frame, t, step_dt, sample.time, sample, m, ntc)
        if prev_flip is not None:
            step_dt = t - prev_flip
            progress.dropped += missed_refreshes(step_dt, period)
        if progress.start_time is None:
            progress.start_time = t
        prev_flip = t
        frame += 1
        progress.n_frames, progress.end_time = frame, t  # before the observers: if one
        for obs in s.spec.observers:  # fails, the row still counts this logged frame
            obs.frame(record)
        inputs = Inputs(t, sample, pressed, keys, "", None)
        reason = _end_reason(s, settings, t - progress.start_time - excluded, inputs)
        if reason:
            progress.end_reason = reason
            s.events.emit("exploration_end", reason, time=t)
            return


def _end_reason(s: Any, settings: Any, explored: float, inputs: Inputs) -> str:
    if settings.end in ("time", "either") and settings.duration is not None \
            and explored >= settings.duration - 1e-9:
        return "time"
    if settings.end in ("button", "either") and explored >= settings.min_duration:
        if s.spec.participant.end_trial(inputs, explored):
            return "button"
    return ""
