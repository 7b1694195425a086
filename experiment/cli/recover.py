"""``padlab recover SESSION_DIR``: rebuild a crashed session's CSV files from its journal."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "recover",
        help="rebuild a crashed session's data from its frame journal",
        description="Turn the frame journal of a session that was killed or crashed into "
        "frames.csv and trials.csv rows, mark it crashed and report what was recovered. "
        "Complete and aborted sessions are left alone unless --force.",
    )
    p.add_argument("folder", metavar="SESSION_DIR", type=Path)
    p.add_argument(
        "--force", action="store_true", help="rebuild even a session marked complete or aborted"
    )
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from experiment.datalog.journal import JournalError
    from experiment.datalog.recover import recover
    from experiment.files.errors import UsageError

    try:
        report = recover(args.folder, force=args.force)
    except JournalError as exc:
        raise UsageError(str(exc)) from None
    for line in report.lines():
        print(line)
    return 0
