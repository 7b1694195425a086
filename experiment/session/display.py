"""The window and its flip: real refresh, software pacing, or fast-forward.

A display's ``flip()`` shows the frame and returns the flip time on the
session clock; ``wait_for_frame()`` is called by the exploration loop before
it reads the input: a real-time window waits there until the adaptive lead
before the predicted flip (:mod:`experiment.session.lead`), so the input a
frame shows is as fresh as the frame's cost allows. Three kinds:

- :class:`WindowDisplay` - a PsychoPy window synchronised to the screen's
  refresh; when the refresh could not be measured or is implausible (a virtual
  display without vsync runs at hundreds of Hz), frames are paced in software
  at ``pace_hz`` instead, so logged data keep a sane frame rate.
- :class:`FastForwardDisplay` - a PsychoPy window drawn as fast as it goes,
  with a :class:`~experiment.session.clock.FakeClock` advanced by a fixed
  frame interval per flip (tests, fast simulated pilots).
- :class:`HeadlessDisplay` - no window at all, fake clock (unit tests).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import Any

from experiment.protocol.schema import DisplaySettings
from experiment.session.clock import FakeClock
from experiment.session.context import SessionWarning
from experiment.session.interfaces import PacedClock
from experiment.session.lead import AdaptiveLead, Lead
from experiment.session.leanflip import LeanFlip

#: Measured rates above this are taken as "no vsync" (virtual display).
MAX_PLAUSIBLE_HZ = 300.0


@dataclass(frozen=True)
class WindowOptions:
    """How to open the PsychoPy window (from the protocol's display section and the CLI)."""

    size: tuple[int, int] = (1280, 1024)
    fullscreen: bool = True
    screen: int = 0
    background: tuple[float, float, float] = (-0.2, -0.2, -0.2)
    units: str = "height"
    monitor_width_cm: float = 53.0
    monitor_distance_cm: float = 60.0

    @classmethod
    def from_protocol(
        cls, display: DisplaySettings, windowed: bool = False, size: tuple[int, int] | None = None
    ) -> WindowOptions:
        w, h = size or display.size
        r, g, b = display.background
        return cls(
            size=(w, h),
            fullscreen=display.fullscreen and not windowed,
            screen=display.screen,
            background=(r, g, b),
            units=display.units,
            monitor_width_cm=display.monitor.width_cm,
            monitor_distance_cm=display.monitor.distance_cm,
        )


@dataclass(frozen=True)
class Refresh:
    """The measured refresh (None when not measurable) and the frame period used."""

    measured_hz: float | None
    period: float
    paced: bool  # frames paced in software (no usable vsync)
    note: str = ""


def open_window(opts: WindowOptions, wait_blanking: bool = True) -> Any:
    """A PsychoPy window for the session (PsychoPy's own log kept to errors)."""
    from psychopy import logging, monitors, visual

    logging.console.setLevel(logging.ERROR)
    mon = monitors.Monitor("padlab", width=opts.monitor_width_cm, distance=opts.monitor_distance_cm)
    mon.setSizePix(list(opts.size))
    return visual.Window(
        size=list(opts.size),
        fullscr=opts.fullscreen,
        screen=opts.screen,
        color=list(opts.background),
        colorSpace="rgb",
        units=opts.units,
        monitor=mon,
        allowGUI=not opts.fullscreen,
        waitBlanking=wait_blanking,
        checkTiming=False,
    )


#: OpenGL renderers that draw in software, without a display's vsync.
SOFTWARE_GL = ("llvmpipe", "softpipe", "swrast", "software rasterizer")


def is_software(renderer: str) -> bool:
    """Whether an OpenGL renderer string names a software rasteriser."""
    low = renderer.lower()
    return any(name in low for name in SOFTWARE_GL)


def gl_renderer() -> str:
    """The OpenGL renderer string of the current context ('' if unknown)."""
    try:
        from pyglet.gl import gl_info

        return str(gl_info.get_renderer())
    except Exception:  # noqa: BLE001 - only informative
        return ""


def measure_refresh(win: Any, pace_hz: float = 60.0) -> Refresh:
    """Measure the refresh rate; fall back to software pacing (with a warning) if unusable."""
    rate = win.getActualFrameRate(nIdentical=20, nMaxFrames=120, nWarmUpFrames=10, threshold=1)
    renderer = gl_renderer()
    if is_software(renderer):
        shown = "unmeasurable" if rate is None else f"{rate:.0f} Hz"
        note = (
            f"software OpenGL ({renderer.split('(')[0].strip()}), {shown}: no vsync; "
            f"pacing frames at {pace_hz:g} Hz in software"
        )
        warnings.warn(note, SessionWarning, stacklevel=2)
        return Refresh(None if rate is None else float(rate), 1.0 / pace_hz, True, note)
    if rate is None:
        note = f"refresh rate could not be measured; pacing frames at {pace_hz:g} Hz in software"
        warnings.warn(note, SessionWarning, stacklevel=2)
        return Refresh(None, 1.0 / pace_hz, True, note)
    if rate > MAX_PLAUSIBLE_HZ:
        note = (
            f"measured {rate:.0f} Hz: no vsync (virtual display?); "
            f"pacing frames at {pace_hz:g} Hz in software"
        )
        warnings.warn(note, SessionWarning, stacklevel=2)
        return Refresh(float(rate), 1.0 / pace_hz, True, note)
    return Refresh(float(rate), 1.0 / rate, False)


#: Under vsync, how far a flip returning after the predicted refresh moves the grid ...
GRID_TRACKING = 0.05
#: ... but by at most this much per frame (s): enough to follow a display up to 0.3 %
#: slower than measured (60 Hz measured, 59.94 Hz real: 16.7 us a frame), while a
#: return that is late because the thread was woken late (milliseconds) cannot move
#: the next frame's predicted refresh past the real one by more than this.
GRID_STEP = 0.00005


class WindowDisplay:
    """A real-time PsychoPy window; ``flip()`` returns the session-clock time after the flip.

    Each frame starts (``wait_for_frame``) as late as the lead allows before the
    predicted flip: the next refresh under vsync, the next slot of a fixed grid
    of ``period`` with software pacing (a frame that misses its slot waits for
    the next one, as under vsync). The lead is an
    :class:`~experiment.session.lead.AdaptiveLead` unless another is given: the
    recent 95th percentile of a frame's cost plus a margin (0.25 ms); the cost is
    read, step and draw up to the flip's call; under vsync a frame that called
    its flip in time and still missed the refresh raises the lead's allowance
    (:mod:`experiment.session.lead`). Under vsync the predicted flips are a
    grid of the measured period, anchored on the earliest flip returns.
    """

    def __init__(self, win: Any, clock: PacedClock, refresh: Refresh, lead: Lead | None = None):
        self.win = win
        self.clock = clock
        self.refresh = refresh
        self.period = refresh.period
        self.lead = lead if lead is not None else AdaptiveLead(refresh.period)
        # paced (no vsync): PsychoPy's flip minus what only vsync needs (leanflip)
        self._lean = LeanFlip(win)
        self._due = clock() + self.period  # paced: the next slot of the grid
        self._next: float | None = None  # the predicted time of the next flip
        self._started: float | None = None  # when the current frame started

    def wait_for_frame(self) -> None:
        """Wait until the lead before the predicted flip (no wait before the first flip)."""
        if self._next is not None:  # (the first frame has no prediction, hence no cost)
            wake, now = self._next - self.lead.lead(), self.clock()
            self.clock.sleep_until(wake)
            # a late wake-up counts in the frame's cost; a frame that starts late because
            # the one before ran over starts now
            self._started = max(now, min(wake, self.clock()))

    def flip(self) -> float:
        called = self.clock()
        if self.refresh.paced:  # the slot is the call of the window's flip
            self.clock.sleep_until(self._due)
            self._lean.flip()
        else:
            self.win.flip()
        now = self.clock()
        if self._started is not None:
            self.lead.add(max(0.0, called - self._started), self._hidden_miss(called, now))
            self._started = None
        if self.refresh.paced:
            self._due += self.period
            if self._due <= now:  # missed one or more slots: the next free one
                self._due += self.period * (1 + int((now - self._due) / self.period))
            self._next = self._due
        else:
            self._next = self._refresh_after(now) + self.period
        return now

    def _refresh_after(self, now: float) -> float:
        """Vsync: the refresh a flip that returned at ``now`` was shown at.

        The grid point of the predicted refreshes nearest ``now`` (a flip returns a
        little after its refresh, later when the thread is woken late); a flip that
        returns before the grid point moves the grid there, so the grid follows the
        earliest returns, the closest to the refresh itself. A later return moves
        it by :data:`GRID_TRACKING` of the difference (at most :data:`GRID_STEP`),
        so a display whose refresh is a little slower than measured is followed too.
        """
        if self._next is None:
            return now
        k = round((now - self._next) / self.period)
        grid = self._next + k * self.period
        return now if now < grid else grid + min(GRID_TRACKING * (now - grid), GRID_STEP)

    def _hidden_miss(self, called: float, now: float) -> bool:
        """Vsync: the flip was called before the predicted refresh and still missed it
        (work after the call, hidden from the CPU: the lead's allowance covers it)."""
        if self.refresh.paced or self._next is None:
            return False
        return called < self._next and now >= self._next + self.period / 2

    def close(self) -> None:
        self.win.close()


class FastForwardDisplay:
    """A PsychoPy window flipped without waiting; the fake clock moves ``period`` per flip."""

    def __init__(self, win: Any, clock: FakeClock, period: float):
        self.win = win
        self.clock = clock
        self.period = period
        self.refresh = Refresh(None, period, False, f"fast-forward at {period * 1000:g} ms/frame")

    def wait_for_frame(self) -> None:
        pass

    def flip(self) -> float:
        self.win.flip()
        self.clock.advance(self.period)
        return self.clock()

    def close(self) -> None:
        self.win.close()


class HeadlessDisplay:
    """No window: each flip advances the fake clock by ``period`` (unit tests)."""

    win = None

    def __init__(self, clock: FakeClock, period: float = 1 / 60):
        self.clock = clock
        self.period = period
        self.refresh = Refresh(None, period, False, "headless")
        self.flips = 0

    def wait_for_frame(self) -> None:
        pass

    def flip(self) -> float:
        self.flips += 1
        self.clock.advance(self.period)
        return self.clock()

    def close(self) -> None:
        pass
