"""The session runner: instructions, then per trial centre gate -> exploration -> questions.

:func:`run_session` runs a whole session with injected collaborators
(:class:`~experiment.session.context.SessionIO`,
:class:`~experiment.session.context.SessionSpec`) and returns its status.
Whatever happens, the observers hear about it in order: Escape or Ctrl-C ends
the session as ``aborted``; any other exception as ``crashed``, after the
running trial's row has been written, and is then re-raised.
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from experiment.protocol.plan import PlannedTrial
from experiment.protocol.strings import Strings
from experiment.record import trial_columns
from experiment.session.context import SessionAborted, SessionIO, SessionSpec
from experiment.session.control import Controls
from experiment.session.events import EventLog
from experiment.session.explore import TrialProgress, explore
from experiment.session.frame import Frame
from experiment.session.inputs import InputReader
from experiment.session.interludes import centre_gate, countdown, show_instructions
from experiment.session.loop import ScreenLoop
from experiment.session.questions import ask, hint_for


class Session:
    """The running session: its collaborators and the trial in progress."""

    def __init__(self, spec: SessionSpec, io: SessionIO):
        self.spec = spec
        self.io = io
        self.strings = spec.protocol.strings
        self.events = EventLog(spec.observers, io.clock)
        reader = InputReader(io.source, io.keys, io.pointer, io.clock)
        frame = Frame(io.display, io.screen, reader, self.events, io.clock)
        keys = spec.control_keys.answering(self.strings.escape_yes, self.strings.escape_no)
        controls = Controls(frame, io.source, self.strings, keys)
        self.loop = ScreenLoop(frame, controls, spec.participant)
        self.columns = trial_columns(
            [q.id for q in spec.protocol.questions], spec.protocol.label_names
        )
        self.current: TrialProgress | None = None

    # -- the whole session --------------------------------------------------------------
    def run(self) -> str:
        self._notify("session_started", self.spec.info)
        try:
            self._run_trials()
        except SessionAborted:
            self._close("aborted")
            return "aborted"
        except KeyboardInterrupt as exc:
            self.events.emit("abort", str(exc) or "interrupted (Ctrl-C)")
            self._close("aborted")
            raise
        except BaseException as exc:
            self.events.tolerant = True  # every observer hears the end, whoever fails
            self.events.emit("error", f"{type(exc).__name__}: {exc}")
            self._close("crashed")
            add_note = getattr(exc, "add_note", None)  # Python 3.11+
            for inner in self.events.errors:  # keep the original error, note the others
                if add_note is not None:
                    add_note(f"padlab: while saving after the crash: {inner!r}")
            raise
        self._close("complete")
        return "complete"

    def _run_trials(self) -> None:
        plan, proto = self.spec.plan, self.spec.protocol
        trials = plan.trials[self.spec.first_trial :]
        self._warm_up(trials)
        resumed = self.spec.resumed or self.spec.first_trial > 0
        mode = "resume" if resumed else "session_start"
        self.events.emit(mode, f"first trial {trials[0].index}" if trials else "no trials left")
        if not self.spec.first_trial:
            show_instructions(
                self.loop,
                proto.instructions.start or self.strings.start,
                self.strings.continue_hint,
            )
        previous_block = None if not self.spec.first_trial else trials[0].block
        for trial in trials:
            if trial.block != previous_block:
                self._block_intro(trial.block)
                previous_block = trial.block
            self.run_trial(trial)
            if plan.break_after(trial.index) and trial is not trials[-1]:
                show_instructions(
                    self.loop, proto.instructions.break_text or self.strings.break_text
                )
        show_instructions(self.loop, proto.instructions.end or self.strings.end)

    def _warm_up(self, trials: tuple[PlannedTrial, ...]) -> None:
        """Load every model and renderer now, so no trial's first frames pay for it."""
        m, out = np.zeros(3), np.zeros((3, 8))
        for t in trials:
            model = self.spec.models(t.profile)
            model.step_into(m, 1 / 60, out)
            model.reset()
            self.io.renderers(t.face)

    def _block_intro(self, block: str) -> None:
        text = self.spec.protocol.instructions.block_intro.get(block)
        if text:
            title = self.strings.block_intro.format(block=block)
            show_instructions(self.loop, f"{title}\n\n{text}", self.strings.continue_hint)

    # -- one trial ---------------------------------------------------------------------
    def run_trial(self, trial: PlannedTrial) -> None:
        """Centre gate, exploration, questions, then the trial's row to every observer."""
        settings, strings = self.spec.protocol.trial, self.strings
        title = strings.trial_title.format(trial=trial.index, total=len(self.spec.plan.trials))
        agent = strings.agent_intro.format(agent=trial.agent)
        centre_gate(self.loop, settings.centre_gate, _gate_text(f"{title}\n{agent}", strings))
        countdown(self.loop, settings.countdown, strings.countdown)
        progress = self.current = TrialProgress(trial)
        self.events.trial = trial.index
        model = self.spec.models(trial.profile)
        model.reset()
        renderer = self.io.renderers(trial.face)
        self.events.emit(
            "trial_start",
            json.dumps(
                {
                    "block": trial.block,
                    "practice": int(trial.practice),
                    "agent": trial.agent,
                    "profile": trial.profile,
                    "face": trial.face,
                    **self._labels(trial.agent),
                }
            ),
        )
        self._notify("trial_started", trial, trial.profile)
        hint = strings.end_trial_hint if settings.end != "time" else strings.explore_hint
        life = self.spec.life(trial.index) if self.spec.life is not None else None
        explore(self.loop, settings, hint, self.spec.axis_map, progress, model, renderer, life)
        for q in self.spec.protocol.questions:
            progress.answers[q.id] = ask(self.loop, q, hint_for(q, strings), progress)
        self._send_row(progress, progress.end_reason)

    def trial_row(self, p: TrialProgress, end_reason: str) -> dict[str, Any]:
        """The trials.csv row of ``p`` (answers not given yet are empty)."""
        t = p.trial
        start, end = p.start_time, p.end_time
        row: dict[str, Any] = {
            "trial": t.index,
            "block": t.block,
            "practice": int(t.practice),
            "profile": t.profile,
            "agent": t.agent,
            "face": t.face,
            **self._labels(t.agent),
            "start_time": start,
            "end_time": end,
            "duration": None if start is None or end is None else end - start,
            "n_frames": p.n_frames,
            "dropped_frames": p.dropped,
            "end_reason": end_reason,
        }
        for q in self.spec.protocol.questions:
            value, rt = p.answers.get(q.id, (None, None))
            row[q.id], row[f"{q.id}_rt"] = value, rt
        return row

    def _labels(self, agent: str) -> dict[str, str]:
        found = self.spec.protocol.agents.get(agent)
        return dict(found.labels) if found is not None else {}

    def _send_row(self, p: TrialProgress, end_reason: str) -> None:
        p.row_sent = True
        self.events.emit("trial_end", end_reason)
        self._notify("trial_ended", self.trial_row(p, end_reason))
        self.events.trial = 0
        self.current = None

    # -- endings ------------------------------------------------------------------------
    def _close(self, status: str) -> None:
        """Write the running trial's row (if any) with ``status`` as end reason, then end."""
        p = self.current
        if p is not None and not p.row_sent:
            self._send_row(p, status)
        self.events.emit("session_end", status)
        self._notify("session_ended", status)

    def _notify(self, method: str, *args: Any) -> None:
        self.events.notify(method, *args)


def _gate_text(title: str, strings: Strings) -> str:
    return f"{title}\n\n{strings.centre_gate}" if title else strings.centre_gate


def run_session(spec: SessionSpec, io: SessionIO) -> str:
    """Run a whole session; returns ``complete`` or ``aborted`` (re-raises after a crash)."""
    return Session(spec, io).run()
