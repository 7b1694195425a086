"""Asking the protocol's questions after a trial, one screen per question."""

from __future__ import annotations

import json
from typing import Any

from experiment.session.answers import AnswerState


def hint_for(question: Any, strings: Any) -> str:
    """The instruction line under a question, for its type and response device."""
    if question.type == "text":
        return strings.text_hint
    kind = "choice" if question.type == "choice" else "scale"
    return getattr(strings, f"{kind}_hint_{question.response}")


def ask(s: Any, progress: Any, question: Any) -> tuple[Any, float]:
    """Show ``question`` until it is confirmed; returns (answer, reaction time in s).

    The reaction time runs from the question's first flip to the flip after
    the confirming input.
    """
    state = AnswerState(question)
    hint = hint_for(question, s.strings)
    text_entry = question.type == "text"
    s.spec.participant.begin_question(state, progress.trial)
    s.reader.hold_buttons()
    s.io.screen.question(state, hint)
    onset = s.io.display.flip()
    s.events.emit("question_onset", question.id, time=onset)
    for obs in s.spec.observers:
        obs.question_onset(progress.trial, question.id)
    while True:
        inputs = s.reader.read()
        spent = s.controls.check(inputs.keys, text_entry=text_entry)
        if not inputs.sample.connected:
            spent += s.controls.wait_for_device()
        onset += spent
        done = s.spec.participant.respond(state, inputs, inputs.now - onset)
        s.io.screen.question(state, hint)
        t = s.io.display.flip()
        if done:
            value, rt = state.result(), t - onset
            detail = json.dumps({"question": question.id, "value": value, "rt": round(rt, 6)})
            s.events.emit("answer", detail, time=t)
            for obs in s.spec.observers:
                obs.answer(progress.trial, question.id, value, rt)
            return value, rt
