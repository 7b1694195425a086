"""Checks of command-line arguments shared by the commands (each failure: a message, exit 2).

The ``argparse`` types here raise :class:`argparse.ArgumentTypeError` (argparse
prints ``padlab CMD: error: argument --x: ...`` and exits 2); the ``check_*``
functions raise :class:`~experiment.files.errors.UsageError` (``padlab: error:``, exit 2).
"""

from __future__ import annotations

import argparse
import math
import os
from collections.abc import Callable
from pathlib import Path
from types import MappingProxyType

from experiment.files.errors import UsageError, abbreviate, suggest

#: Folders of the kernel's pseudo file systems: never a place for data or output.
PSEUDO_ROOTS = ("/proc", "/sys", "/dev")
#: Largest window (pixels per side) PADlab opens; larger is a typo, not a display.
MAX_WINDOW = 16384
#: Input kinds and the argument each takes (None: no argument).
INPUT_KINDS = MappingProxyType(
    {"hid": "VID:PID", "joystick": "N", "mouse": None, "scripted": "FILE.csv", "simulated": None}
)
INPUT_FORMS = ("hid[:VID:PID]", "joystick[:N]", "mouse", "scripted:FILE.csv", "simulated")


def number_type(
    name: str, low: float, high: float, *, low_open: bool = False, integer: bool = False
) -> Callable[[str], float]:
    """An argparse type: a finite number in [low, high] (``(low, high]`` with ``low_open``)."""

    def parse(text: str) -> float:
        try:
            value = int(text) if integer else float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"expected {'an integer' if integer else 'a number'}, found {abbreviate(text)!r}"
            ) from None
        too_low = value <= low if low_open else value < low
        if not math.isfinite(value) or too_low or value > high:
            left = "(" if low_open else "["
            raise argparse.ArgumentTypeError(
                f"{name} must be a number in {left}{low:g}, {high:g}], found {abbreviate(text)!r}"
            )
        return value

    parse.__name__ = name  # argparse names the type in some messages
    return parse


def window_size(text: str) -> tuple[int, int]:
    """``WIDTHxHEIGHT`` with each side in [16, MAX_WINDOW]."""
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected WIDTHxHEIGHT like 800x600, found {abbreviate(text)!r}"
        ) from None
    if w < 16 or h < 16:
        raise argparse.ArgumentTypeError(f"window size too small: {text!r}")
    if w > MAX_WINDOW or h > MAX_WINDOW:
        raise argparse.ArgumentTypeError(
            f"window size too large: {abbreviate(text)!r} (at most {MAX_WINDOW} per side)"
        )
    return w, h


def _pseudo(path: Path) -> bool:
    resolved = str(Path(os.path.abspath(path)).resolve())
    return any(resolved == r or resolved.startswith(r + "/") for r in PSEUDO_ROOTS)


def data_folder(text: str) -> Path:
    """An argparse type for ``--data``: a folder that is, or can become, a data folder."""
    if not text.strip():
        raise argparse.ArgumentTypeError(
            "expected a folder, found an empty string (use --data . for the current folder)"
        )
    path = Path(text)
    if _pseudo(path):
        raise argparse.ArgumentTypeError(
            f"{text!r} is on a system pseudo file system "
            f"({', '.join(PSEUDO_ROOTS)}); choose a data folder"
        )
    if path.exists() and not path.is_dir():
        raise argparse.ArgumentTypeError(f"{text!r} exists and is not a folder")
    if path.is_dir() and not os.access(path, os.W_OK | os.X_OK):
        raise argparse.ArgumentTypeError(f"{text!r}: no permission to write there")
    return path


def check_output(path: Path, option: str, *, folder_ok: bool = False) -> Path:
    """An output's folder must exist (nothing is created outside where ``--out`` says).

    ``folder_ok``: the output may itself be a folder (``replay --out DIR/``, ``analyse``).
    """
    path = Path(path)
    if not str(path).strip():
        raise UsageError(f"{option}: expected a file name, found an empty string")
    if _pseudo(path):
        raise UsageError(f"{option} {path}: on a system pseudo file system; choose another place")
    parent = path.parent
    if not parent.is_dir():
        raise UsageError(f"{option} {path}: the folder {parent} does not exist; create it first")
    if path.is_dir() and not folder_ok:
        raise UsageError(f"{option} {path}: is a folder, expected a file name")
    return path


def check_input_spec(spec: str) -> str:
    """The syntax of an input spec (``hid:VID:PID``, ``joystick:N``, ...), before opening it."""
    from experiment.devices.calibration import parse_vid_pid

    kind, sep, arg = spec.partition(":")
    if kind not in INPUT_KINDS:
        raise UsageError(
            f"unknown input {abbreviate(spec)!r}{suggest(kind, INPUT_KINDS)}; "
            f"expected one of {', '.join(INPUT_FORMS)}"
        )
    takes = INPUT_KINDS[kind]
    if takes is None and sep:
        raise UsageError(f"input '{kind}' takes no argument, found {abbreviate(spec)!r}")
    if kind == "hid" and arg:
        parse_vid_pid(arg)  # UsageError: expected VID:PID in hexadecimal ...
    if kind == "joystick" and arg and not (arg.isdigit() and int(arg) < 64):
        raise UsageError(f"expected joystick:N with N a number from 0, found {abbreviate(spec)!r}")
    if kind == "scripted" and not arg:
        raise UsageError("expected scripted:FILE.csv (columns time,x,y,z[,buttons])")
    return spec
