"""The ``padlab`` command: one sub-module per command, each with ``register``.

A command module defines ``register(subparsers)``, which adds its parser and
sets ``handler`` (a function taking the parsed arguments and returning an exit
code). Heavy libraries (psychopy, moderngl) are imported inside handlers so
that ``padlab --version`` and ``padlab validate`` start quickly.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence

from experiment import __version__
from experiment.files.errors import InputError, UsageError

#: Command modules under ``experiment.cli``, in the order ``padlab --help`` lists them.
COMMANDS: tuple[str, ...] = (
    "validate",
    "schema",
    "profiles",
    "simulate",
    "devices",
    "hid",
    "calibrate",
    "plan",
    "run",
    "triggers",
    "demo",
    "timing",
    "recover",
    "replay",
    "render",
    "design",
    "analyse",
)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="padlab",
        description="Perception studies with expressive virtual agents in the PAD cube.",
    )
    parser.add_argument("--version", action="version", version=f"padlab {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"experiment.cli.{name}").register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``padlab`` with ``argv``; returns the exit code (2 for bad input)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "handler", None):
        parser.print_help()
        return 2
    try:
        return int(args.handler(args) or 0)
    except InputError as exc:
        for problem in exc.problems:
            print(problem, file=sys.stderr)
        return 2
    except UsageError as exc:
        print(f"padlab: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("padlab: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # The reader went away (``padlab plan ... | head``): stop quietly, and keep
        # Python from complaining again when it flushes stdout at exit.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
