"""Before any window opens: load and plan, check the session folder, ask who is sitting."""

from __future__ import annotations

from experiment.app.form import Identity, ask_identity
from experiment.app.options import Prepared, RunOptions
from experiment.files.errors import UsageError


def prepare(opts: RunOptions) -> Prepared:
    """Load the protocol, make the plan and check the session folder (no side effects yet)."""
    from experiment.datalog.folder import session_dir
    from experiment.protocol import load_protocol, make_plan

    protocol = load_protocol(opts.protocol)
    who = identity(opts, protocol.participant_info)
    plan = make_plan(protocol, who.participant, who.session)
    root = session_dir(opts.data, protocol.name, who.participant, who.session)
    if opts.resume and not root.exists():
        raise UsageError(f"--resume: no session folder {root}")
    if not opts.resume and root.exists():
        raise UsageError(
            f"{root} already exists; PADlab never overwrites a session: use "
            "--resume to continue it, or another --session number"
        )
    return Prepared(protocol, plan, root, participant_info=who.info)


def identity(opts: RunOptions, fields: tuple = ()) -> Identity:
    """Participant, session and form values from the options, a dialog or the terminal.

    A resumed session keeps the form values it recorded, so nothing is asked but the ID.
    """
    return ask_identity(
        opts.participant, opts.session, dict(opts.info), () if opts.resume else fields
    )
