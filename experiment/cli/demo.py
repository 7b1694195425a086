"""``padlab demo``: the whole main job in one command.

Runs ``protocols/demo.yaml`` with the simulated participant in a real
PsychoPy window (starting a virtual display when the machine has none), then
prints the recognition table of the session it just recorded.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from experiment.cli.args import check_output, data_folder, window_size
from experiment.cli.run import NOISE

PARTICIPANT = "demo"
VIRTUAL_SIZE = (640, 480)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "demo",
        help="run the demo protocol with a simulated participant and show the results",
        description="Run protocols/demo.yaml with the simulated participant in a PsychoPy "
        "window (a virtual display is started when there is no screen), then print the "
        "recognition table. Each run records a new session (participant 'demo').",
    )
    p.add_argument(
        "--data",
        metavar="DIR",
        type=data_folder,
        default=Path("data"),
        help="data folder (default: ./data)",
    )
    p.add_argument(
        "--size",
        metavar="WxH",
        default=None,
        type=window_size,
        help="window size (default: the protocol's; 640x480 in a virtual display, "
        "where OpenGL runs in software)",
    )
    p.add_argument(
        "--renderer",
        choices=("auto", "face", "shape"),
        default="auto",
        help="how the agent is drawn (default: the face when installed)",
    )
    p.add_argument(
        "--noise",
        type=NOISE,
        default=None,
        metavar="X",
        help="decision noise of the simulated participant (default 0.5)",
    )
    p.add_argument(
        "--fast-forward",
        action="store_true",
        help="simulated time instead of real time (finishes in seconds)",
    )
    p.add_argument(
        "--screenshot", metavar="PNG", type=Path, help="save one frame of the first trial as a PNG"
    )
    p.set_defaults(handler=run)


def next_session(data: Path, protocol: str, participant: str) -> int:
    """The first session number without a folder."""
    base = Path(data) / protocol / f"sub-{participant}"
    n = 1
    while (base / f"ses-{n}").exists():
        n += 1
    return n


def run(args: argparse.Namespace) -> int:
    from experiment.app.options import RunOptions
    from experiment.app.run import run_command
    from experiment.files.paths import protocols_dir
    from experiment.protocol import load_protocol
    from experiment.virtual_display import virtual_display

    if args.screenshot is not None:
        check_output(args.screenshot, "--screenshot")
    path = protocols_dir() / "demo.yaml"
    protocol = load_protocol(path)
    session = next_session(args.data, protocol.name, PARTICIPANT)
    t0 = time.perf_counter()
    print(
        f"padlab demo: {len(protocol.blocks[0].agents)} profiles, simulated participant, "
        f"session {session}",
        flush=True,
    )
    with virtual_display(protocol.display.size) as vd:
        size = args.size or (VIRTUAL_SIZE if vd.started else None)
        opts = RunOptions(
            protocol=path,
            participant=PARTICIPANT,
            session=session,
            input="simulated",
            data=args.data,
            windowed=True,
            size=size,
            fast_forward=args.fast_forward,
            noise=args.noise,
            renderer=args.renderer,
            screenshot=args.screenshot,
            virtual_display=vd.started,
        )
        code = run_command(opts)
    folder = Path(args.data) / protocol.name / f"sub-{PARTICIPANT}" / f"ses-{session}"
    print(f"ran in {time.perf_counter() - t0:.0f} s")
    if folder.exists():
        print(frame_rate_line(folder) + "\n")
        if code == 0:
            print(recognition_table(folder))
        else:
            print(
                f"padlab demo: no recognition table: the session did not complete "
                f"(see {folder / 'events.csv'})",
                file=sys.stderr,
            )
    return code


def frame_rate_line(folder: Path) -> str:
    """How fast the frames came: median rate and dropped refreshes (from the data)."""
    import numpy as np

    from experiment.datalog.csvfiles import read_rows

    _, rows = read_rows(folder / "frames.csv")
    _, trials = read_rows(folder / "trials.csv")
    t = np.array([float(r["time"]) for r in rows])
    k = np.array([int(r["trial"]) for r in rows])
    gaps = np.diff(t)[np.diff(k) == 0]
    dropped = sum(int(r["dropped_frames"]) for r in trials)
    if not len(gaps):
        return f"{len(rows)} frames"
    line = (
        f"{len(rows)} frames at a median {1 / np.median(gaps):.0f} frames/s, "
        f"{dropped} refreshes missed"
    )
    if np.median(gaps) > 0.05:
        line += (
            " (the face draws slowly in software OpenGL; try --renderer shape or a smaller --size)"
        )
    return line


def recognition_table(folder: Path) -> str:
    """The analysis package's recognition table of the session in ``folder``."""
    import analysis

    return analysis.recognition_text(analysis.analyse(analysis.load(folder, progress=False)))
