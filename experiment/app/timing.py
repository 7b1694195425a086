"""``padlab timing``: a timing self-test of this machine with a protocol's window.

It opens the protocol's window as ``padlab run`` would (a virtual display
when there is none), then measures, in order:

1. **bare flips** for a quarter of the time: ``win.flip()`` back to back,
   the refresh as the driver delivers it (the jitter of the flip itself);
2. **the frame loop** for the rest: the session's own :class:`WindowDisplay`
   (vsync or software pacing, the adaptive lead) with the protocol's first
   face drawn as a session draws it (:mod:`experiment.app.facedraw`) and C
   moving every frame; per frame the flip interval, refreshes missed, the
   face's draw cost, input-to-flip latency (the time the input is read, as
   the loop reads it, to the flip) and main-thread CPU (``time.thread_time``,
   waits excluded);
3. **the stick**, when the protocol's input is a HID device that is plugged
   in: the interval between its reports over one second.

The results go to ``timing.json`` and ``flip_intervals.png`` with a verdict
against the protocol's frame period (:mod:`experiment.app.timingreport`).
"""

from __future__ import annotations

import math
import platform
import sys
import time
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from experiment.app.timingreport import TimingRun, report, write
from experiment.protocol.schema import Protocol
from experiment.session.context import SessionWarning


@dataclass(frozen=True)
class TimingOptions:
    """What ``padlab timing`` was asked to do."""

    protocol: Path
    out: Path
    seconds: float = 10.0
    windowed: bool = False
    size: tuple[int, int] | None = None


def timing_command(opts: TimingOptions) -> int:
    """Measure, write ``timing.json`` and the figure, print the verdict; 0 when it passes."""
    from experiment.protocol import load_protocol
    from experiment.virtual_display import virtual_display

    protocol = load_protocol(opts.protocol)
    with virtual_display(
        opts.size or protocol.display.size,
        "padlab timing: no display: measuring in a virtual display (Xvfb)",
    ) as vd:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            rep, run = measure(protocol, opts, vd.started)
    for w in caught:
        if issubclass(w.category, SessionWarning):
            print(f"padlab: warning: {w.message}", file=sys.stderr)
    json_path, png = write(rep, run, opts.out)
    for line in rep["verdict"]["lines"]:
        print(f"  {line}")
    print(f"padlab timing: {'PASS' if rep['verdict']['pass'] else 'FAIL'} -> {json_path}, {png}")
    return 0 if rep["verdict"]["pass"] else 1


def measure(
    protocol: Protocol, opts: TimingOptions, virtual: bool
) -> tuple[dict[str, Any], TimingRun]:
    from experiment.app.facedraw import choose
    from experiment.session.clock import SessionClock
    from experiment.session.display import (
        WindowDisplay,
        WindowOptions,
        gl_renderer,
        measure_refresh,
        open_window,
    )

    win = open_window(WindowOptions.from_protocol(protocol.display, opts.windowed, opts.size))
    try:
        renderer_string = gl_renderer()
        refresh = measure_refresh(win)
        drawing = choose(renderer_string, protocol.display)
        run = TimingRun(refresh.period)
        bare_flips(win, opts.seconds / 4, run)
        clock = SessionClock()
        display = WindowDisplay(win, clock, refresh)
        face = _face(win, protocol, drawing)
        frame_loop(display, clock, face, opts.seconds * 3 / 4, run)
        _hid(protocol, clock, win, run)
        setup = {
            "machine": platform.node(),
            "os": platform.platform(),
            "gl_renderer": renderer_string,
            "window": [int(v) for v in win.size],
            "fullscreen": bool(win.fullscr),
            "virtual_display": virtual,
            "measured_refresh_hz": refresh.measured_hz,
            "frame_pacing": "software" if refresh.paced else "vsync",
            "refresh_note": refresh.note or None,
            "protocol": protocol.name,
            "face_drawing": drawing.describe(getattr(face, "square_px", None)),
            "seconds": opts.seconds,
        }
    finally:
        win.close()
    return report(run, setup), run


def _face(win: Any, protocol: Protocol, drawing: Any) -> Any:
    from experiment.app.renderers import FaceStimRenderer

    agent = next(iter(protocol.agents.values()), None)
    face = str(agent.face_path or agent.face) if agent else "default"
    return FaceStimRenderer(win, face, drawing)


def bare_flips(win: Any, seconds: float, run: TimingRun) -> None:
    """``win.flip()`` back to back for ``seconds``: the intervals between their returns."""
    last = None
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        win.flip()
        now = time.perf_counter()
        if last is not None:
            run.bare_intervals.append(now - last)
        last = now


def frame_loop(display: Any, clock: Any, face: Any, seconds: float, run: TimingRun) -> None:
    """The session's frame loop with the face: wait, read, draw, flip, as ``explore`` does.

    CPU per frame is the main thread's ``thread_time`` from the frame's start to
    the flip's return, less what the clock spun while waiting for the slot.
    """
    import numpy as np

    c = np.zeros(8)
    prev = None
    start = clock()
    k = 0
    while clock() - start < seconds:
        display.wait_for_frame()
        run.leads.append(display.lead.lead())
        cpu0, spun0, sampled = time.thread_time(), clock.wait_cpu, clock()
        c[k % 8] = 0.5 + 0.5 * math.sin(k / 15.0)  # the input is read here in a session
        face.draw(c)
        drawn = clock()
        t = display.flip()
        run.cpu.append(time.thread_time() - cpu0 - (clock.wait_cpu - spun0))
        run.draw.append(drawn - sampled)
        run.latency.append(t - sampled)
        if prev is not None:
            run.loop_intervals.append(t - prev)
        prev, k = t, k + 1


def _hid(protocol: Protocol, clock: Any, win: Any, run: TimingRun) -> None:
    """The interval between the stick's reports over one second (HID sources only)."""
    spec = protocol.input.source
    if not spec.startswith("hid"):
        run.hid_note = f"the protocol's input is '{spec}': no HID polling measured"
        return
    from experiment.devices.factory import open_source
    from experiment.files.errors import UsageError

    try:
        source = open_source(spec, clock=clock, window=win)
    except UsageError as exc:
        run.hid_note = f"no HID stick measured ({exc})"
        return
    source.start()
    try:
        times: list[float] = []
        start, first = clock(), getattr(source, "reports", None)
        while clock() < start + 1.0:
            t = source.latest().time
            if not times or t != times[-1]:
                times.append(t)
            time.sleep(0.0002)
        last = getattr(source, "reports", None)
        elapsed = clock() - start
    finally:
        source.stop()
    run.hid_intervals = [b - a for a, b in zip(times[1:], times[2:], strict=False)]
    if first is not None and last is not None and last > first:
        run.hid_note = (
            f"{last - first} reports in {elapsed:.2f} s: one every "
            f"{elapsed / (last - first) * 1000:.2f} ms on average (the reader "
            f"thread's count); hid_polling is the interval between new samples "
            f"as the frame loop's reads see them"
        )
    if not run.hid_intervals:
        run.hid_note = "the stick sent no reports in one second (is it moving?)"
