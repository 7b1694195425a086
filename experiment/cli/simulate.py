"""``padlab simulate``: run the model offline and write frames.csv columns."""

from __future__ import annotations

import argparse

from experiment.cli.args import check_output, number_type
from experiment.files.errors import UsageError

#: Longest simulated run (seconds) and most frames one run may hold in memory (about 300 MB).
MAX_DURATION = 86_400.0
MAX_FRAMES = 1_000_000


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "simulate",
        help="run a profile on a scripted gesture, without a display",
        description="Run the expressive model offline and write the frames.csv columns of "
        "the data contract (trial = 1).",
    )
    p.add_argument("--profile", required=True, metavar="NAME|PATH")
    p.add_argument(
        "--gesture",
        required=True,
        metavar="SPEC",
        help="corner:<emotion>, center, sweep, or a CSV file with time,x,y,z",
    )
    p.add_argument(
        "--duration",
        required=True,
        metavar="SECONDS",
        type=number_type("--duration", 0.0, MAX_DURATION, low_open=True),
    )
    p.add_argument(
        "--rate",
        default=60.0,
        metavar="HZ",
        help="frame rate (60)",
        type=number_type("--rate", 1.0, 1000.0),
    )
    p.add_argument("--out", required=True, metavar="FILE.csv")
    p.add_argument("--force", action="store_true", help="overwrite an existing output file")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from pathlib import Path

    from experiment.model.profiles import load_profile
    from experiment.model.step import ExpressiveModel
    from experiment.offline.gestures import parse_gesture
    from experiment.offline.simulate import simulate, write_frames_csv

    if args.duration * args.rate > MAX_FRAMES:
        raise UsageError(
            f"--duration {args.duration:g} s at --rate {args.rate:g} Hz is "
            f"{args.duration * args.rate:.0f} frames; at most {MAX_FRAMES} "
            "(shorten the duration or lower the rate)"
        )
    out = check_output(Path(args.out), "--out")
    if out.exists() and not args.force:
        raise UsageError(f"{out} exists; choose another --out or add --force to overwrite it")
    profile = load_profile(args.profile)
    gesture = parse_gesture(args.gesture, args.duration)
    rows = simulate(ExpressiveModel(profile), gesture, args.duration, args.rate)
    if args.force:
        out.unlink(missing_ok=True)
    write_frames_csv(rows, out)
    print(
        f"wrote {len(rows)} frames ({args.duration:g} s at {args.rate:g} Hz, profile "
        f"'{profile.name}', gesture {args.gesture}) to {out}"
    )
    return 0
