"""``padlab profiles`` and ``padlab profiles show NAME|PATH [--plot FILE.png]``."""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from experiment.model.profiles import Profile


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "profiles",
        help="list expressive profiles, or show one",
        description="List the profiles in profiles/, or show one as a table.",
    )
    actions = p.add_subparsers(dest="action", metavar="ACTION")
    show = actions.add_parser("show", help="print a profile as a table (and plot it)")
    show.add_argument("profile", metavar="NAME|PATH")
    show.add_argument(
        "--plot", metavar="FILE.png", help="draw each emotion's curve and step response"
    )
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from experiment.model.profiles import available_profiles, load_profile

    if args.action != "show":
        paths = available_profiles()
        width = max((len(p.stem) for p in paths), default=0)
        for path in paths:
            prof = load_profile(path)
            print(f"{path.stem:<{width}}  {prof.description}")
        return 0
    profile = load_profile(args.profile)
    print(format_table(profile))
    if args.plot:
        from experiment.model.plots import plot_profile

        print(f"wrote {plot_profile(profile, args.plot)}")
    return 0


def format_table(profile: Profile) -> str:
    """The profile as a text table: one row per emotion."""
    from experiment.model.dynamics import frames_to_apex
    from experiment.model.pad import EMOTIONS

    lines = [
        f"{profile.name}: {profile.description}",
        f"  ({profile.source})",
        "",
        f"{'emotion':<13}{'inc':>6}{'dec':>6}{'rise s':>8}{'fall s':>8}  "
        f"{'B(.25)':>6}{'B(.5)':>6}{'B(1)':>6}  control points",
    ]
    for e in EMOTIONS:
        s = profile.emotions[e]
        pts = " ".join(f"({x:g},{y:g})" for x, y in s.curve.points)
        lines.append(
            f"{e:<13}{s.inc:>6.3g}{s.dec:>6.3g}{frames_to_apex(s.inc) / 60:>8.2f}"
            f"{frames_to_apex(s.dec) / 60:>8.2f}  {s.curve(0.25):>6.2f}{s.curve(0.5):>6.2f}"
            f"{s.curve(1.0):>6.2f}  {pts}"
        )
    lines.append("")
    lines.append(
        "rise/fall s: seconds from 0 to 1 (and back) at full step: 10/rate frames at 60 Hz"
    )
    return "\n".join(lines)
