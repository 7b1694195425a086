"""``padlab validate FILE...``."""

from __future__ import annotations

import argparse
import sys

from experiment.files.errors import InputError


def register(sub: argparse._SubParsersAction) -> None:
    from experiment.files.validate import kind_names

    p = sub.add_parser(
        "validate",
        help="check profile, protocol, expression-table and other files",
        description="Validate PADlab files. Exit 0 when all are valid; 2 otherwise, "
        "with one FILE:LINE:COL: line per problem.",
    )
    p.add_argument("files", nargs="+", metavar="FILE")
    p.add_argument("--kind", choices=kind_names(), help="the file kind (default: detect)")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from experiment.files.validate import validate_path

    failed = 0
    for name in args.files:
        try:
            kind = validate_path(name, args.kind)
        except InputError as exc:
            failed += 1
            for problem in exc.problems:
                print(problem, file=sys.stderr)
        else:
            print(f"{name}: ok ({kind})")
    if failed:
        print(f"{failed} of {len(args.files)} file(s) invalid", file=sys.stderr)
    return 2 if failed else 0
