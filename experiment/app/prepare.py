"""Before any window opens: load and plan, check the session folder, ask who is sitting."""

from __future__ import annotations

import sys
from typing import Any

from experiment.app.options import Prepared, RunOptions
from experiment.files.errors import UsageError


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
        raise UsageError(
            f"{root} already exists; PADlab never overwrites a session: use "
            "--resume to continue it, or another --session number"
        )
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
            f"--participant is required (the dialog is not available: {exc})"
        ) from None
    info: dict[str, Any] = {"participant": "", "session": session or 1}
    dlg = gui.DlgFromDict(info, title="PADlab session", sortKeys=False)
    if not dlg.OK:
        raise UsageError("cancelled in the dialog")
    return (str(info["participant"]).strip() or None), int(info["session"])
