"""``padlab devices [--watch]``: list game controllers, or show one's live values."""

from __future__ import annotations

import argparse
import sys
import time
from typing import Any

from experiment.files.errors import UsageError


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "devices",
        help="list joysticks and game controllers (or watch one live)",
        description="List HID game controllers (joystick, gamepad, multi-axis) and "
        "PsychoPy/pyglet joysticks with VID:PID, name and decoded axes. With --watch, "
        "show an input's calibrated values live (Ctrl-C stops).",
    )
    p.add_argument("--watch", action="store_true", help="show live calibrated values")
    p.add_argument(
        "--input",
        default="hid",
        metavar="SPEC",
        help="with --watch: hid, hid:VID:PID, joystick, scripted:FILE.csv or "
        "simulated (default: hid, the first controller)",
    )
    p.add_argument("--calibration", metavar="FILE", help="with --watch: a calibration file")
    p.add_argument("--seconds", type=float, metavar="S", help="with --watch: stop after S s")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    if args.watch:
        return watch(args.input, args.calibration, args.seconds)
    return list_devices()


# -- listing ---------------------------------------------------------------------------


def hid_lines(transport: Any) -> list[str]:
    """One or two lines per HID game controller."""
    from experiment.devices.hid_transport import controllers

    lines = []
    for info in controllers(transport):
        lines.append(
            f"hid:{info.vid_pid}  {info.kind:10s} "
            f"{' '.join(s for s in (info.manufacturer, info.name) if s) or '(no name)'}"
        )
        lines.append(f"    {info.path.decode('utf-8', 'replace')}: {_hid_axes(transport, info)}")
    return lines


def _hid_axes(transport: Any, info: Any) -> str:
    from experiment.devices.hid_descriptor import parse_descriptor
    from experiment.devices.hid_report import ReportDecoder
    from experiment.devices.hid_transport import DOCS, DeviceGone, PermissionDenied

    dev = transport.device(info)
    try:
        dev.open()
    except PermissionDenied:
        return f"cannot open it: permission denied (install the udev rule, see {DOCS})"
    except DeviceGone as exc:
        return f"cannot open it: {exc}"
    try:
        decoder = ReportDecoder(parse_descriptor(dev.get_report_descriptor()))
    except (DeviceGone, UsageError) as exc:
        return f"cannot read its report descriptor: {exc}"
    finally:
        dev.close()
    axes = ", ".join(f"{k} {lo}..{hi}" for k, (lo, hi) in decoder.ranges().items())
    n_buttons = sum(
        len(r)
        for f in decoder.descriptor.inputs()
        if not f.constant
        for r in f.usages
        if r.page == 0x09
    )
    return f"{axes or 'no axes'}; {n_buttons} button(s)"


def pyglet_lines() -> list[str]:
    from experiment.devices.pyglet_joystick import joystick_axes, joystick_name, pyglet_joysticks

    lines = []
    for i, j in enumerate(pyglet_joysticks()):
        n = len(getattr(j, "buttons", []))
        lines.append(
            f"joystick:{i}  {joystick_name(j)}  axes: {', '.join(joystick_axes(j))}; {n} button(s)"
        )
    return lines


def list_devices(transport: Any = None) -> int:
    try:
        if transport is None:
            from experiment.devices.factory import default_transport

            transport = default_transport()
        hid = hid_lines(transport)
    except ImportError as exc:
        hid = []
        print(f"HID: unavailable ({exc})")
    joy = pyglet_lines()
    if hid:
        print("HID game controllers (hidapi):")
        print("\n".join("  " + line for line in hid))
    if joy:
        print("PsychoPy/pyglet joysticks:")
        print("\n".join("  " + line for line in joy))
    if not hid and not joy:
        print(
            "no controllers found (no HID joystick, gamepad or multi-axis controller, and "
            "no PsychoPy/pyglet joystick)."
        )
        print(
            "Plug a stick in (on Linux, install the udev rule: see docs/devices.md), or "
            "pilot with the 'mouse' or 'simulated' input."
        )
    return 0


# -- watching --------------------------------------------------------------------------


def _line(sample: Any, raw: dict | None) -> str:
    from experiment.devices.hid_report import pressed

    buttons = ",".join(str(b) for b in pressed(sample.buttons)) or "-"
    text = (
        f"t {sample.time:8.3f}  x {sample.x:+.3f}  y {sample.y:+.3f}  z {sample.z:+.3f}  "
        f"buttons {buttons:8s} {'connected' if sample.connected else 'DISCONNECTED'}"
    )
    if raw:
        text += "  raw " + " ".join(f"{k}={v}" for k, v in raw.items() if k != "buttons")
    return text


def watch(
    spec: str,
    calibration_path: str | None,
    seconds: float | None,
    transport: Any = None,
    rate_hz: float = 20.0,
) -> int:
    from experiment.cli.args import check_input_spec
    from experiment.devices import load_calibration, open_source

    check_input_spec(spec)
    if spec.partition(":")[0] == "mouse":
        raise UsageError(
            "the mouse input needs a PsychoPy window; --watch reads hid, "
            "hid:VID:PID, joystick, scripted:FILE.csv or simulated"
        )
    cal = load_calibration(calibration_path) if calibration_path else None
    t0 = time.perf_counter()
    source = open_source(
        spec, clock=lambda: time.perf_counter() - t0, calibration=cal, transport=transport
    )
    tty = sys.stdout.isatty()
    with source:
        print(f"watching {source.describe()['name']} ({spec}); Ctrl-C stops", flush=True)
        end = None if seconds is None else time.perf_counter() + seconds
        try:
            while end is None or time.perf_counter() < end:
                pump = getattr(source, "pump", None)
                if pump:
                    pump()
                raw = source.latest_raw() if hasattr(source, "latest_raw") else None
                line = _line(source.latest(), raw)
                print(
                    ("\r" + line + "\x1b[K") if tty else line, end="" if tty else "\n", flush=True
                )
                time.sleep(1 / rate_hz)
        except KeyboardInterrupt:
            pass
    if tty:
        print()
    return 0
