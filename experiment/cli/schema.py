"""``padlab schema protocol|profile|face``: print (or write) a file kind's JSON Schema."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    from experiment.schemas import KINDS

    p = sub.add_parser(
        "schema",
        help="the JSON Schema of protocol, profile or face files",
        description="Print the JSON Schema (draft-07) of a file kind, generated "
        "from PADlab's validation model, for editors: reference it with a "
        "'# yaml-language-server: $schema=PATH' first line. The repository "
        "ships them in schemas/.",
    )
    p.add_argument("kind", choices=KINDS, help="which file kind")
    p.add_argument("--out", type=Path, metavar="FILE", help="write it here instead of stdout")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from experiment.schemas import build, to_text

    out = to_text(build(args.kind))
    if args.out:
        args.out.write_text(out, encoding="utf-8")
        print(f"wrote {args.out}")
    else:
        sys.stdout.write(out)
    return 0
