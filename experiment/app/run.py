"""From ``padlab run`` options to a finished session: the whole command.

:func:`run_command` loads and plans, prepares the folder (new, or
``--resume``), opens the window and the input, runs, closes and reports.
Every failure before the first trial leaves no folder behind (or an untouched
one); every failure after it is saved by the data log.
"""

from __future__ import annotations

import signal
import sys
import traceback
import warnings
from dataclasses import replace
from types import FrameType

from experiment.app import wiring
from experiment.app.options import Built, Prepared, RunOptions
from experiment.app.prepare import prepare
from experiment.session.context import SessionWarning
from experiment.virtual_display import virtual_display


def run_command(opts: RunOptions) -> int:
    """``padlab run``: exit 0 when complete, 1 when aborted or crashed."""
    prep = prepare(opts)
    with virtual_display(opts.size or prep.protocol.display.size, VIRTUAL_NOTE) as vd:
        if vd.started:
            opts = replace(opts, virtual_display=True)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            built = wiring.build(opts, prep)
        if not opts.resume:
            _record_participant(opts, prep)
        for w in caught:
            if issubclass(w.category, SessionWarning):
                print(f"padlab: warning: {w.message}", file=sys.stderr)
        return _run_built(built)


def _record_participant(opts: RunOptions, prep: Prepared) -> None:
    """The participant's row of participants.tsv at the protocol's data root."""
    from experiment.datalog.participants import record_participant

    record_participant(
        prep.root.parent.parent,
        prep.plan.participant,
        prep.participant_info,
        prep.protocol.participant_info,
    )


#: Printed when ``padlab run`` starts a virtual display.
VIRTUAL_NOTE = (
    "padlab: no display (DISPLAY is not set): running in a virtual display "
    "(Xvfb), OpenGL in software, frames paced without vsync; recorded in "
    "session.json as virtual_display"
)


def _run_built(b: Built) -> int:
    from experiment.session.runner import run_session

    _announce(b)
    old = signal.signal(signal.SIGTERM, _sigterm)
    status = "crashed"
    try:
        status = run_session(b.spec, b.io)
    except KeyboardInterrupt as exc:
        status = "aborted"
        print(
            f"padlab: {exc or 'interrupted (Ctrl-C)'}; the session was saved as aborted",
            file=sys.stderr,
        )
    except Exception:  # noqa: BLE001 - saved by the runner; now show the error
        traceback.print_exc()
        print(
            f"padlab: the session crashed; everything recorded is saved in {b.root} "
            "(status crashed)",
            file=sys.stderr,
        )
    finally:
        signal.signal(signal.SIGTERM, old)
        _close(b)
    if status == "complete":
        print(f"session complete: {b.root}")
    elif status == "aborted":
        print(f"session aborted: {b.root} (padlab run --resume continues it)")
    return 0 if status == "complete" else 1


def _announce(b: Built) -> None:
    plan, strings = b.spec.plan, b.spec.protocol.strings
    keys = b.spec.control_keys.answering(strings.escape_yes, strings.escape_no)
    left = len(plan.trials) - b.spec.first_trial
    print(
        f"padlab run: {plan.protocol}, participant {plan.participant}, session "
        f"{plan.session}: {left} trial(s) -> {b.root}\n"
        f"  keys: {keys.abort.capitalize()} ends the session (confirm with "
        f"{keys.yes[0].upper()}), {keys.pause.upper()} pauses and resumes",
        flush=True,
    )


def _close(b: Built) -> None:
    display = getattr(b.io.display, "display", b.io.display)  # unwrap a Screenshot
    for closer in (b.io.source.stop, display.close):
        try:
            closer()
        except Exception as exc:  # noqa: BLE001 - closing must not hide the session's end
            print(f"padlab: warning: while closing: {exc}", file=sys.stderr)
    for obs in b.observers:
        line = obs.close()
        if line:
            print(line)


def _sigterm(signum: int, frame: FrameType | None) -> None:
    raise KeyboardInterrupt("terminated (SIGTERM)")
