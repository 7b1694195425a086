"""``padlab triggers test PROTOCOL``: send the protocol's trigger code table to check the wiring."""

from __future__ import annotations

import argparse
import time
from dataclasses import replace

from experiment.files.errors import UsageError


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "triggers",
        help="hardware triggers: check a protocol's trigger output",
        description="Trigger outputs (docs/triggers.md).",
    )
    actions = p.add_subparsers(dest="action", metavar="ACTION", required=True)
    t = actions.add_parser(
        "test",
        help="send every code of the protocol's table, one by one",
        description="Open the protocol's trigger output and send each code "
        "of its table with GAP seconds between them, printing each, so the "
        "recording side (EEG amplifier, TTL box, LSL recorder) can be "
        "checked before a session.",
    )
    t.add_argument("protocol", metavar="PROTOCOL", help="protocol file (or name in protocols/)")
    t.add_argument(
        "--gap",
        type=float,
        default=0.5,
        metavar="S",
        help="seconds between two codes (default 0.5)",
    )
    t.add_argument(
        "--backend",
        choices=("parallel", "serial", "lsl", "fake"),
        help="another backend than the protocol's (e.g. fake for a dry run)",
    )
    t.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from experiment.cli.run import _protocol_path
    from experiment.protocol import load_protocol
    from experiment.triggers import open_output
    from experiment.triggers.observer import describe_table

    if args.gap < 0:
        raise UsageError(f"--gap must be >= 0, found {args.gap}")
    protocol = load_protocol(_protocol_path(args.protocol))
    settings = protocol.triggers
    if settings is None:
        raise UsageError(
            f"{protocol.source_path}: the protocol has no triggers: section (see docs/triggers.md)"
        )
    if args.backend:
        settings = replace(settings, backend=args.backend)
    output = open_output(settings)
    print(f"triggers: {len(settings.codes)} code(s) through {output.name}")
    try:
        for line, code in zip(describe_table(settings.codes), settings.codes.values(), strict=True):
            output.send(code)
            print(f"  sent {line}", flush=True)
            time.sleep(args.gap)
    finally:
        output.close()
    return 0
