"""``padlab run PROTOCOL --participant ID``: run a session in PsychoPy."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from experiment.cli.args import (
    check_input_spec,
    check_output,
    data_folder,
    number_type,
    window_size,
)
from experiment.files.errors import UsageError

if TYPE_CHECKING:
    from experiment.app.options import RunOptions


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "run",
        help="run a session (PsychoPy window, stick, questions, data logging)",
        description="Run a session of PROTOCOL. Data go to DATA/<protocol>/sub-<ID>/ses-<N>/; "
        "an existing session folder is never overwritten (--resume continues it). "
        "Keys: Escape asks to end the session, P pauses and resumes.",
    )
    p.add_argument("protocol", metavar="PROTOCOL", help="protocol file (or name in protocols/)")
    p.add_argument("--participant", metavar="ID", help="participant ID (dialog if omitted)")
    p.add_argument("--session", metavar="N", type=int, help="session number (default 1)")
    p.add_argument(
        "--info",
        metavar="ID=VALUE",
        action="append",
        default=[],
        type=_info,
        help="a participant_info value of the protocol's form (repeatable), e.g. "
        "--info age=27 --info handedness=right",
    )
    p.add_argument(
        "--input",
        metavar="SOURCE",
        help="hid[:VID:PID] | joystick[:N] | mouse | scripted:FILE | simulated "
        "(default: the protocol's input.source)",
    )
    p.add_argument(
        "--calibration",
        metavar="FILE",
        type=Path,
        help="a stick calibration file from padlab calibrate (default: the "
        "protocol's input.calibration)",
    )
    p.add_argument(
        "--answers",
        metavar="simulated|FILE",
        help="who answers the questions and continues the screens: 'simulated' "
        "(the simulated participant, e.g. with --input scripted:F) or a scripted "
        "answers CSV (trial,question,value[,rt])",
    )
    p.add_argument(
        "--data",
        metavar="DIR",
        type=data_folder,
        default=Path("data"),
        help="data folder (default: ./data)",
    )
    p.add_argument("--windowed", action="store_true", help="a window instead of full screen")
    p.add_argument("--size", metavar="WxH", type=window_size, help="window size, e.g. 800x600")
    p.add_argument(
        "--resume",
        action="store_true",
        help="continue an interrupted session at its first unfinished trial",
    )
    p.add_argument(
        "--fast-forward",
        action="store_true",
        help="simulated time at a fixed 1/60 s per frame (pilots with --input simulated, tests)",
    )
    p.add_argument(
        "--noise",
        type=NOISE,
        metavar="X",
        help="decision noise of the simulated participant (default 0.5)",
    )
    p.add_argument(
        "--renderer",
        choices=("auto", "face", "shape", "none"),
        default="auto",
        help="how the agent is drawn (default: the face when installed)",
    )
    p.add_argument("--osc", metavar="HOST:PORT", help="stream frames over OSC/UDP")
    p.add_argument("--lsl", action="store_true", help="open LSL marker and frame outlets")
    p.add_argument(
        "--console",
        choices=("auto", "on", "off"),
        default="auto",
        help="the experimenter's live status line on stderr (auto: when it is a terminal)",
    )
    p.add_argument(
        "--status",
        metavar="FILE",
        type=Path,
        help="keep the live status in this JSON file too (for a second screen)",
    )
    p.add_argument(
        "--blind",
        action="store_true",
        help="hide the agent and profile from the status line and file",
    )
    p.add_argument(
        "--screenshot", metavar="PNG", type=Path, help="save one frame of the first trial as a PNG"
    )
    p.set_defaults(handler=run)


#: ``--noise``: the simulated participant's decision noise (0 = always the best guess).
NOISE = number_type("--noise", 0.0, 100.0)


def _info(text: str) -> tuple[str, str]:
    key, sep, value = text.partition("=")
    if not sep or not key.strip():
        raise argparse.ArgumentTypeError(f"expected ID=VALUE like age=27, found {text!r}")
    return key.strip(), value


def options(args: argparse.Namespace) -> RunOptions:
    from experiment.app.options import RunOptions
    from experiment.datalog.folder import check_label

    if args.session is not None and not 1 <= args.session <= 9999:
        raise UsageError(f"--session must be in 1..9999, found {args.session}")
    if args.participant is not None:
        check_label(args.participant, "participant")
    if args.input is not None:
        check_input_spec(args.input)
    if args.screenshot is not None:
        check_output(args.screenshot, "--screenshot")
    return RunOptions(
        protocol=_protocol_path(args.protocol),
        participant=args.participant,
        session=args.session,
        input=args.input,
        data=args.data,
        windowed=args.windowed,
        resume=args.resume,
        size=args.size,
        fast_forward=args.fast_forward,
        noise=args.noise,
        renderer=args.renderer,
        osc=args.osc,
        lsl=args.lsl,
        screenshot=args.screenshot,
        info=tuple(args.info),
        calibration=_calibration(args.calibration),
        answers=args.answers,
        console=args.console,
        status=args.status,
        blind=args.blind,
    )


def _calibration(path: Path | None) -> Path | None:
    if path is None:
        return None
    from experiment.devices.calibration import load_calibration

    load_calibration(path)  # FILE:LINE:COL problems, exit 2, before anything opens
    return path.resolve()


def _protocol_path(name: str) -> Path:
    from experiment.files.paths import protocols_dir, resolve_named

    return resolve_named(name, protocols_dir(), ".yaml", "protocol")


def run(args: argparse.Namespace) -> int:
    from experiment.app.run import run_command

    return run_command(options(args))
