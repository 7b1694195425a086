"""``padlab plan PROTOCOL --participant ID [--session N]``: print the trial list."""

from __future__ import annotations

import argparse
import os
import sys


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "plan",
        help="print the trial list of a protocol for one participant and session",
        description="Print the ordered trials that `padlab run` would present, without "
        "running anything. The list depends only on the protocol, the participant ID "
        "and the session number.",
    )
    p.add_argument(
        "protocol", metavar="PROTOCOL", help="a protocol file, or the name of one in protocols/"
    )
    p.add_argument(
        "--participant",
        required=True,
        metavar="ID",
        help="participant ID; Latin squares use the number in it (007 -> 7)",
    )
    p.add_argument(
        "--session", type=int, default=1, metavar="N", help="session number (default: 1)"
    )
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from experiment.datalog.folder import check_label
    from experiment.files.errors import UsageError
    from experiment.files.paths import protocols_dir, resolve_named
    from experiment.protocol import load_protocol, make_plan
    from experiment.protocol.table import format_plan

    check_label(args.participant, "participant")  # the same IDs `padlab run` accepts
    if not 1 <= args.session <= 9999:
        raise UsageError(f"--session must be in 1..9999, found {args.session}")
    path = resolve_named(args.protocol, protocols_dir(), ".yaml", "protocol")
    plan = make_plan(load_protocol(path), args.participant, args.session)
    try:
        print(format_plan(plan), flush=True)
    except BrokenPipeError:  # `padlab plan ... | head`: the reader has seen enough
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return 0
