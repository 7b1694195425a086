"""From ``padlab run`` options to a running session: the real collaborators.

:func:`run_command` is the whole command: load and plan, prepare the folder
(new, or ``--resume``), open the window and the input, run, close, report.
Every failure before the first trial leaves no folder behind (or an untouched
one); every failure after it is saved by the data log.
"""

from __future__ import annotations

import platform
import signal
import sys
import traceback
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from experiment.files.errors import UsageError
from experiment.session.context import SessionWarning


@dataclass(frozen=True)
class RunOptions:
    """What ``padlab run`` was asked to do."""

    protocol: Path
    participant: str | None = None
    session: int | None = None
    input: str | None = None
    data: Path = Path("data")
    windowed: bool = False
    resume: bool = False
    size: tuple[int, int] | None = None
    fast_forward: bool = False
    noise: float | None = None
    renderer: str = "auto"  # auto | face | shape | none
    osc: str | None = None
    lsl: bool = False
    screenshot: Path | None = None  # save one exploration frame here (docs, demo)
    extra_observers: tuple = field(default=())


@dataclass
class Prepared:
    """What is known before the window opens."""

    protocol: Any
    plan: Any
    root: Path
    resume: Any = None  # ResumePoint


def prepare(opts: RunOptions) -> Prepared:
    """Load the protocol, make the plan and check the session folder (no side effects yet)."""
    from experiment.datalog.folder import session_dir
    from experiment.protocol import load_protocol, make_plan

    protocol = load_protocol(opts.protocol)
    participant, session = ask_identity(opts)
    plan = make_plan(protocol, participant, session)
    root = session_dir(opts.data, protocol.name, participant, session)
    if opts.resume and not root.exists():
        raise UsageError(f"--resume: no session folder {root}")
    if not opts.resume and root.exists():
        raise UsageError(f"{root} already exists; PADlab never overwrites a session: use "
                         "--resume to continue it, or another --session number")
    return Prepared(protocol, plan, root)


def ask_identity(opts: RunOptions) -> tuple[str, int]:
    """Participant and session from the options, or from a dialog when interactive."""
    participant, session = opts.participant, opts.session
    if participant is None and sys.stdin.isatty() and sys.stdout.isatty():
        participant, session = _dialog(session)
    if participant is None:
        raise UsageError("--participant is required (no dialog: not an interactive terminal)")
    return str(participant), int(session or 1)


def _dialog(session: int | None) -> tuple[str | None, int | None]:
    try:
        from psychopy import gui
    except Exception as exc:  # noqa: BLE001 - no GUI toolkit: ask on the command line instead
        raise UsageError(
            f"--participant is required (the dialog is not available: {exc})") from None
    info = {"participant": "", "session": session or 1}
    dlg = gui.DlgFromDict(info, title="PADlab session", sortKeys=False)
    if not dlg.OK:
        raise UsageError("cancelled in the dialog")
    return (str(info["participant"]).strip() or None), int(info["session"])


def run_command(opts: RunOptions) -> int:
    """``padlab run``: exit 0 when complete, 1 when aborted or crashed."""
    prep = prepare(opts)
    _need_display()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        built = _build(opts, prep)
    for w in caught:
        if issubclass(w.category, SessionWarning):
            print(f"padlab: warning: {w.message}", file=sys.stderr)
    return _run_built(built)


def _need_display() -> None:
    import os

    if sys.platform.startswith("linux") and not os.environ.get("DISPLAY") \
            and not os.environ.get("WAYLAND_DISPLAY"):
        raise UsageError("no display (DISPLAY is not set): run on a machine with a screen, "
                         "or try 'padlab demo', which starts a virtual one")


@dataclass
class Built:
    spec: Any
    io: Any
    root: Path
    win: Any
    observers: tuple


def _build(opts: RunOptions, prep: Prepared) -> Built:
    from experiment.session import wiring

    return wiring.build(opts, prep)


def _run_built(b: Built) -> int:
    from experiment.session.runner import run_session

    plan, keys = b.spec.plan, b.spec.control_keys
    left = len(plan.trials) - b.spec.first_trial
    print(f"padlab run: {plan.protocol}, participant {plan.participant}, session "
          f"{plan.session}: {left} trial(s) -> {b.root}\n"
          f"  keys: {keys.abort.capitalize()} ends the session (confirm with "
          f"{keys.yes[0].upper()}), {keys.pause.upper()} pauses and resumes", flush=True)
    old = signal.signal(signal.SIGTERM, _sigterm)
    status = "crashed"
    try:
        status = run_session(b.spec, b.io)
    except KeyboardInterrupt:
        status = "aborted"
        print("padlab: interrupted; the session was saved as aborted", file=sys.stderr)
    except Exception:  # noqa: BLE001 - saved by the runner; now show the error
        traceback.print_exc()
        print(f"padlab: the session crashed; everything recorded is saved in {b.root} "
              "(status crashed)", file=sys.stderr)
    finally:
        signal.signal(signal.SIGTERM, old)
        _close(b)
    if status == "complete":
        print(f"session complete: {b.root}")
    elif status == "aborted":
        print(f"session aborted: {b.root} (padlab run --resume continues it)")
    return 0 if status == "complete" else 1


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


def _sigterm(signum, frame) -> None:
    raise KeyboardInterrupt("terminated (SIGTERM)")


def versions() -> dict[str, str | None]:
    """Software versions for session.json."""
    from experiment import __version__

    try:
        import psychopy

        pp = psychopy.__version__
    except Exception:  # noqa: BLE001
        pp = None
    import numpy

    return {"padlab": __version__, "psychopy": pp, "python": platform.python_version(),
            "numpy": numpy.__version__}
