"""``padlab timing --out DIR``: the timing self-test of this machine with a protocol's window."""

from __future__ import annotations

import argparse
from pathlib import Path

from experiment.cli.args import window_size
from experiment.files.errors import UsageError


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "timing",
        help="timing self-test: refresh, flip jitter, dropped frames, face draw cost, "
        "input-to-flip latency, stick polling",
        description="Open the protocol's window (a virtual display when there is none) and "
        "measure the refresh rate and flip-interval jitter, dropped frames, the draw cost of "
        "the face at the protocol's size, input-to-flip latency as the frame loop sees it and "
        "the HID stick's polling interval (when the protocol's stick is plugged in). Writes "
        "DIR/timing.json and DIR/flip_intervals.png and prints a verdict against the frame "
        "period; exit 0 when it passes, 1 when not. Run it once per lab setup and cite it.",
    )
    p.add_argument(
        "--protocol",
        metavar="P",
        default="demo",
        help="protocol file or name in protocols/ (default: demo)",
    )
    p.add_argument(
        "--seconds",
        metavar="S",
        type=float,
        default=10.0,
        help="how long to measure (default 10; a quarter bare flips, the rest the frame loop)",
    )
    p.add_argument(
        "--out",
        metavar="DIR",
        type=Path,
        required=True,
        help="folder for timing.json and flip_intervals.png",
    )
    p.add_argument("--windowed", action="store_true", help="a window instead of full screen")
    p.add_argument("--size", metavar="WxH", type=window_size, help="window size, e.g. 800x600")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from experiment.app.timing import TimingOptions, timing_command
    from experiment.cli.run import _protocol_path

    if not 1.0 <= args.seconds <= 3600.0:
        raise UsageError(f"--seconds must be in [1, 3600], found {args.seconds:g}")
    size = args.size
    return timing_command(
        TimingOptions(
            protocol=_protocol_path(args.protocol),
            out=args.out,
            seconds=args.seconds,
            windowed=args.windowed,
            size=size,
        )
    )
