"""``padlab replay SESSION_DIR --trial N --out FILE.mp4|FILE.gif|DIR/``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from experiment.cli.args import check_output, number_type


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "replay",
        help="re-render a recorded trial to a video, a GIF or PNG frames",
        description="Re-render one trial of a session folder headless, from frames.csv, with "
        "the face the trial used, at the recorded flip times. Works on recovered sessions.",
    )
    p.add_argument("session_dir", metavar="SESSION_DIR", help="a session folder (ses-*)")
    p.add_argument("--trial", type=int, required=True, metavar="N", help="the trial number")
    p.add_argument(
        "--out",
        required=True,
        metavar="FILE.mp4|FILE.gif|DIR/",
        help="output: an MP4, a GIF, or a folder for PNG frames (end it with /)",
    )
    p.add_argument(
        "--fps",
        type=number_type("--fps", 0.0, 1000.0, low_open=True),
        metavar="HZ",
        help="video rate (default: the recorded display rate; 25 for GIF)",
    )
    p.add_argument(
        "--size",
        type=number_type("--size", 16, 4096, integer=True),
        default=360,
        metavar="PX",
        help="face image height and width in pixels, even (default 360)",
    )
    p.add_argument(
        "--panel",
        action="store_true",
        help="add a side panel with the PAD point and the eight C bars",
    )
    p.add_argument("--face", metavar="NAME", help="replay with this face instead")
    p.add_argument(
        "--no-antialias",
        action="store_true",
        help="no multisampling: rougher edges, about twice as fast without a GPU",
    )
    p.add_argument(
        "--quality",
        choices=("auto", "full", "reduced"),
        default="auto",
        help="reduced: the face rendered at half the size without multisampling "
        "and with a coarser mesh, then scaled up (5-10x faster in software "
        "OpenGL); auto (default): reduced when OpenGL runs in software",
    )
    p.add_argument("--overwrite", action="store_true", help="replace existing output")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from experiment.replay import ReplayOptions, replay_trial

    check_output(Path(args.out), "--out", folder_ok=True)
    options = ReplayOptions(
        fps=args.fps,
        size=args.size,
        panel=args.panel,
        overwrite=args.overwrite,
        progress=not args.no_progress,
        face=args.face,
    )
    make, quality = _factory(args)
    result = replay_trial(args.session_dir, args.trial, args.out, make, options)
    if result.note:
        print(f"padlab: note: {result.note}", file=sys.stderr)
    if quality:
        print(f"padlab: note: {quality}", file=sys.stderr)
    print(
        f"trial {args.trial} → {result.out}: {result.frames} frames at {result.fps:g} fps "
        f"({result.duration:.2f} s), face '{result.face}'"
    )
    return 0


def _factory(args: argparse.Namespace) -> tuple[Any, str]:
    """The replay's renderer factory, and a note when the face is rendered reduced."""
    from experiment.replay.render import (
        SOFTWARE_MESH_MM,
        SOFTWARE_SCALE,
        face_renderer_factory,
        software_gl,
    )

    reduced = args.quality == "reduced" or (args.quality == "auto" and software_gl())
    if not reduced:
        return face_renderer_factory(samples=0 if args.no_antialias else 4), ""
    px = max(16, int(args.size * SOFTWARE_SCALE) // 2 * 2)
    note = (
        f"face rendered at {px} px (mesh {SOFTWARE_MESH_MM:g} mm, no multisampling) "
        f"and scaled to {args.size} px; --quality full for the full rendering"
    )
    return face_renderer_factory(samples=0, resolution_mm=SOFTWARE_MESH_MM, render_px=px), note
