"""``padlab calibrate [--device VID:PID] --out FILE``: measure a stick's centre and range.

The experimenter is walked through four steps on the terminal (let go; move to
every extreme; twist both ways; let go again) while a recorder thread watches
the raw values. The centre is the median at rest, the range the extremes
seen, and the dead zone covers the jitter at rest (at least ``--dead-zone``).
"""

from __future__ import annotations

import argparse
import statistics
import threading
import time
from collections.abc import Callable
from dataclasses import replace
from typing import Any

from experiment.files.errors import UsageError

STEPS = (
    ("rest", "Let go of the stick so that it rests at its centre, then press Enter."),
    (
        "extremes",
        "Move the stick slowly to all its extremes (full circles, all the way "
        "forward, back, left and right). Press Enter when done.",
    ),
    ("twist", "Twist the stick fully to the left and to the right. Press Enter when done."),
    ("rest2", "Let go of the stick again, then press Enter."),
)
MIN_TRAVEL = 0.3  # an axis must have moved over this fraction of its logical range
REST_S = 1.0  # seconds of samples taken at rest (twice)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "calibrate",
        help="measure a joystick's centre, range and dead zone",
        description="Walk through a joystick calibration on the terminal and "
        "save it as a YAML file (use it with --calibration).",
    )
    p.add_argument("--device", metavar="VID:PID", help="the controller (default: the first)")
    p.add_argument(
        "--input",
        metavar="SOURCE",
        default="hid",
        help="hid (the stick, default) | simulated (a stick that makes every move "
        "by itself) | scripted:FILE.csv (a trajectory time,x,y,z: its first and "
        "last second at rest); the last two answer the prompts by themselves",
    )
    p.add_argument("--out", required=True, metavar="FILE", help="calibration file to write")
    p.add_argument("--force", action="store_true", help="replace FILE if it exists")
    p.add_argument(
        "--dead-zone",
        type=float,
        default=0.05,
        metavar="F",
        help="smallest dead zone, as a fraction of each half-range (default 0.05)",
    )
    p.set_defaults(handler=run)


class Recorder:
    """Polls ``source.latest_raw()`` on a thread; keeps extremes and the samples at rest."""

    def __init__(self, source: Any, period_s: float = 0.005):
        self.source = source
        self.period_s = period_s
        self.low: dict[str, float] = {}
        self.high: dict[str, float] = {}
        self.samples: list[dict[str, Any]] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True, name="calibrate")

    def _run(self) -> None:
        while not self._stop.wait(self.period_s):
            raw = self.source.latest_raw()
            for k, v in raw.items():
                if v is None or k in ("buttons", "hat"):
                    continue
                self.low[k] = min(self.low.get(k, v), v)
                self.high[k] = max(self.high.get(k, v), v)
            self.samples.append(raw)

    def __enter__(self) -> Recorder:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join()


def _rest(source: Any, seconds: float) -> list[dict[str, Any]]:
    with Recorder(source) as rec:
        time.sleep(seconds)
    return rec.samples


def calibrate(
    source: Any,
    ask: Callable[[str], Any],
    *,
    min_dead_zone: float = 0.05,
    rest_s: float = 1.0,
    say: Callable[[str], Any] = print,
) -> Any:
    """Run the four steps against a started HID source; returns the Calibration."""
    base = source.describe()
    cal = source.active_calibration  # resolved against the device's logical ranges
    ranges = source.decoder_ranges()
    ask(STEPS[0][1])
    rest = _rest(source, rest_s)
    with Recorder(source) as rec:
        ask(STEPS[1][1])
        ask(STEPS[2][1])
    ask(STEPS[3][1])
    rest += _rest(source, rest_s)
    axes = []
    for stick, axis in zip("xyz", cal.axes(), strict=True):
        u = axis.usage
        values = [s[u] for s in rest if s.get(u) is not None]
        lo_l, hi_l = ranges[u]
        if not values:
            raise UsageError(f"no values were read for {stick} ({u}); is the stick connected?")
        centre = statistics.median(values)
        lo, hi = min(rec.low.get(u, centre), *values), max(rec.high.get(u, centre), *values)
        if (hi - lo) < MIN_TRAVEL * (hi_l - lo_l) or not lo < centre < hi:
            raise UsageError(
                f"{stick} ({u}) moved only over {lo}..{hi} of {lo_l}..{hi_l}; "
                f"run the calibration again and move the stick to its extremes"
            )
        jitter = max(abs(v - centre) for v in values)
        half = min(centre - lo, hi - centre)
        dz = round(max(min_dead_zone, 1.5 * jitter / half), 3)
        axes.append(
            replace(
                axis,
                centre=float(centre),
                minimum=float(lo),
                maximum=float(hi),
                dead_zone=min(dz, 0.5),
            )
        )
        say(
            f"  {stick} <- {u}: centre {centre:g}, range {lo:g}..{hi:g} (logical "
            f"{lo_l}..{hi_l}), dead zone {axes[-1].dead_zone:g}"
        )
    return replace(cal, x=axes[0], y=axes[1], z=axes[2], device=base["vid_pid"], explicit=True)


def run(args: argparse.Namespace, transport: Any = None, ask: Callable[[str], Any] = input) -> int:
    from pathlib import Path

    from experiment.cli.args import check_input_spec, check_output
    from experiment.devices import open_source, save_calibration

    out = check_output(Path(args.out), "--out")
    if out.exists() and not args.force:
        raise UsageError(f"{out} already exists; choose another --out or pass --force")
    if not 0.0 <= args.dead_zone < 1.0:
        raise UsageError(f"--dead-zone: expected a number in [0, 1), found {args.dead_zone}")
    wanted = getattr(args, "input", "hid")  # callers building their own Namespace: the stick
    if wanted != "hid":
        source, ask = _without_hardware(wanted)
    else:
        spec = check_input_spec(f"hid:{args.device}" if args.device else "hid")
        source = open_source(spec, clock=time.perf_counter, transport=transport)
    with source:
        d = source.describe()
        print(f"Calibrating {d['name']}" + (f" ({d['vid_pid']})." if d["vid_pid"] else "."))
        cal = calibrate(
            source, lambda text: ask(text + " "), min_dead_zone=args.dead_zone, rest_s=REST_S
        )
    save_calibration(cal, out, overwrite=args.force)
    print(f"saved {out}; use it with --calibration {out}")
    return 0


def _without_hardware(spec: str) -> tuple[Any, Callable[[str], Any]]:
    """A simulated or scripted stick and the prompt answerer that goes with it."""
    from experiment.devices import raw_stick

    kind, _, arg = spec.partition(":")
    if kind == "simulated" and not arg:
        stick = raw_stick.RawStick("simulated", "simulated stick", raw_stick.SimulatedMovement())
        return stick, raw_stick.AutoSteps(stick)
    if kind == "scripted" and arg:
        from experiment.devices.scripted import load_trajectory

        trajectory = load_trajectory(arg)
        duration = float(trajectory.times[-1] - trajectory.times[0])
        least = 2 * raw_stick.REST_S + 0.5
        if duration < least:
            raise UsageError(
                f"{arg}: a calibration trajectory needs at least {least:g} s "
                f"(rest, movement, rest); it lasts {duration:g} s"
            )
        stick = raw_stick.RawStick("scripted", str(arg), raw_stick.scripted_movement(trajectory))
        return stick, raw_stick.AutoSteps(stick, duration)
    raise UsageError(f"--input: expected hid, simulated or scripted:FILE.csv, found {spec!r}")
