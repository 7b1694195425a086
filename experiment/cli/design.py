"""``padlab design``: shape a profile (and its expressions) by feel, with the live face."""

from __future__ import annotations

import argparse
from pathlib import Path

INPUTS = ("mouse", "joystick", "hid", "simulated")


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "design",
        help="design a profile by feel: curves, rates and expressions on a live face",
        description="Open the designer: the live face driven through the real model, the PAD "
        "cube, N/T/C bars, each emotion's curve with draggable control points, rate sliders "
        "with times to apex, the step response, a second profile for comparison, undo/redo, "
        "and an expression-table mode. Saves validated profile YAML and expression XML. "
        "See docs/designer.md.",
    )
    p.add_argument(
        "profile",
        nargs="?",
        default="neutral",
        help="profile to start from: a name in profiles/ or a file (default neutral)",
    )
    p.add_argument("--face", default="default", help="face name or file (default: default)")
    p.add_argument(
        "--input",
        default="mouse",
        metavar="INPUT",
        help="mouse (the pointer over the PAD cube, wheel = dominance), joystick, "
        "hid or simulated; also hid:VID:PID, joystick:N (default mouse)",
    )
    p.add_argument(
        "--calibration",
        type=Path,
        metavar="FILE",
        help="stick calibration for hid/joystick (from padlab calibrate)",
    )
    p.add_argument("--compare", metavar="PROFILE", help="show a second profile's face too")
    p.add_argument(
        "--expressions",
        metavar="DIR",
        type=Path,
        help="folder of expression tables (default stimuli/expressions)",
    )
    p.add_argument(
        "--size",
        type=int,
        default=256,
        metavar="PX",
        help="face size in pixels (default 256)",
    )
    p.add_argument(
        "--mesh-mm",
        type=float,
        default=None,
        metavar="MM",
        help="face mesh spacing in mm (default: the face file's on a GPU, 6 on software "
        "OpenGL, where the face's own mesh draws at about 20 frames/s)",
    )
    p.add_argument(
        "--frames",
        type=int,
        default=None,
        metavar="N",
        help="quit after N frames and print the frame rate (for measurements)",
    )
    p.add_argument(
        "--screenshot",
        type=Path,
        metavar="PNG",
        help="save the window as a PNG when quitting after --frames",
    )
    p.add_argument(
        "--surface",
        choices=("window", "widget"),
        default="window",
        help="how the face is embedded: a QOpenGLWindow container (default, "
        "faster) or a QOpenGLWidget (see docs/designer.md)",
    )
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from experiment.designer.app import AppOptions, close_application, run_app
    from experiment.files.errors import UsageError
    from experiment.virtual_display import virtual_display

    if args.input.partition(":")[0] not in INPUTS:
        raise UsageError(
            f"unknown input '{args.input}'; expected one of {', '.join(INPUTS)} "
            "(or hid:VID:PID, joystick:N)"
        )
    if args.size < 32:
        raise UsageError(f"--size: expected at least 32 pixels, found {args.size}")
    opts = AppOptions(
        profile=args.profile,
        face=args.face,
        input=args.input,
        compare=args.compare,
        expressions=args.expressions,
        size=args.size,
        mesh_mm=args.mesh_mm,
        frames=args.frames,
        screenshot=args.screenshot,
        surface=args.surface,
        calibration=args.calibration,
    )
    with virtual_display((1400, 900)) as display:
        code = run_app(opts)
        if display.started:
            close_application()
    return code
