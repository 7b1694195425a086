"""``padlab analyse PATH --out DIR [--question ID]``: a thin wrapper over :mod:`analysis`."""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "analyse",
        help="recognition statistics, figures and an HTML report from session folders",
        description="Analyse every session folder under PATH: write tables (CSV), "
        "summary.json, figures (PNG) and report.html to DIR and print the recognition "
        "table. Exit 0 on success, 2 on unusable input.",
    )
    p.add_argument("path", metavar="PATH", help="a session folder or a folder of them")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder")
    p.add_argument(
        "--question",
        metavar="ID",
        help="the choice question to analyse (default: the one whose options are the profiles)",
    )
    p.add_argument(
        "--alternative",
        choices=("two-sided", "greater"),
        default="two-sided",
        help="alternative hypothesis of the tests against chance (default: two-sided)",
    )
    p.add_argument("--practice", action="store_true", help="include practice trials")
    p.add_argument(
        "--no-fit",
        dest="fit",
        action="store_false",
        help="skip fitting the profiles from frames.csv",
    )
    p.add_argument(
        "--include-simulated",
        action="store_true",
        help="keep sessions of the simulated participant when the folder also "
        "holds real ones (left out by default)",
    )
    p.add_argument(
        "--by",
        action="append",
        default=[],
        metavar="ATTRIBUTE",
        help="recognition tables per level of an agent attribute (face, or a "
        "label the protocol gives its agents); repeatable",
    )
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from pathlib import Path

    from analysis.cli import run as analyse
    from experiment.cli.args import check_output

    check_output(Path(args.out), "--out", folder_ok=True)
    return analyse(
        args.path,
        args.out,
        question=args.question,
        alternative=args.alternative,
        practice=args.practice,
        fit=args.fit,
        include_simulated=args.include_simulated,
        by=tuple(args.by),
    )
