"""Asking the protocol's questions after a trial, one screen per question (on the screen loop)."""

from __future__ import annotations

import json
from typing import Any

from experiment.protocol.kinds import kind_of
from experiment.protocol.schema import Question
from experiment.protocol.strings import Strings
from experiment.session.answers import AnswerState
from experiment.session.explore import TrialProgress
from experiment.session.loop import ScreenLoop


def hint_for(question: Question, strings: Strings) -> str:
    """The instruction line under a question, for its kind and response device."""
    return kind_of(question).hint(question, strings)


def ask(
    loop: ScreenLoop, question: Question, hint: str, progress: TrialProgress
) -> tuple[Any, float]:
    """Show ``question`` until it is confirmed; returns (answer, reaction time in s).

    The reaction time runs from the question's first flip to the flip after
    the confirming input (time spent on experimenter screens left out).
    """
    state = AnswerState(question)
    text_entry = kind_of(question).text_entry
    loop.participant.begin_question(state, progress.trial)
    loop.reader.hold_buttons()
    loop.screen.question(state, hint)
    onset = loop.flip()
    loop.events.emit("question_onset", question.id, time=onset)
    loop.events.notify("question_onset", progress.trial, question.id)
    while True:
        step = loop.read(text_entry=text_entry)
        onset += step.spent
        done = loop.participant.respond(state, step.inputs, step.inputs.now - onset)
        loop.screen.question(state, hint)
        t = loop.flip()
        if done:
            value, rt = state.result(), t - onset
            detail = json.dumps({"question": question.id, "value": value, "rt": round(rt, 6)})
            loop.events.emit("answer", detail, time=t)
            loop.events.notify("answer", progress.trial, question.id, value, rt)
            return value, rt
