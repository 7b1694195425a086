"""Sticks that hidapi cannot open (e.g. XInput pads), through PsychoPy's pyglet backend.

pyglet normalises every axis to [-1, 1] (y positive = pulled back, as in HID),
so the calibration is resolved against that range. The values are updated by
the window's event dispatch (``win.flip()`` steps pyglet's event loop through
the dispatcher PsychoPy's joystick module registers); :meth:`JoystickSource.latest`
only reads them and stamps them with the session clock.
"""

from __future__ import annotations

from typing import Any

from experiment.devices.calibration import Calibration
from experiment.devices.sample import AxisSource, Clock, Sample

PYGLET_AXES = ("x", "y", "z", "rx", "ry", "rz")


def pyglet_joysticks() -> list[Any]:
    """pyglet's joysticks, or [] where there are none or no input devices (no /dev/input)."""
    try:
        import pyglet.input

        return list(pyglet.input.get_joysticks())
    except Exception:  # FileNotFoundError without /dev/input, no display, no backend...
        return []


def joystick_name(joystick: Any) -> str:
    device = getattr(joystick, "device", None)
    return str(getattr(device, "name", "") or "joystick")


def joystick_axes(joystick: Any) -> tuple[str, ...]:
    """The absolute axes the stick has (all six when pyglet cannot tell)."""
    try:
        names = {c.name for c in joystick.device.get_controls()}
    except Exception:
        return PYGLET_AXES
    return tuple(a for a in PYGLET_AXES if a in names) or PYGLET_AXES


class JoystickSource(AxisSource):
    """A pyglet joystick; ``window`` (PsychoPy) makes ``win.flip()`` update it."""

    def __init__(
        self,
        joystick: Any,
        *,
        clock: Clock,
        window: Any = None,
        calibration: Calibration | None = None,
    ):
        self.joystick = joystick
        self.clock = clock
        self.window = window
        ranges = {a: (-1.0, 1.0) for a in joystick_axes(joystick)}
        self.calibration = (calibration or Calibration()).for_ranges(ranges)
        self._open = False

    def start(self) -> None:
        if self._open:
            return
        self.joystick.open()
        self._open = True
        if self.window is not None and hasattr(self.window, "_eventDispatchers"):
            from psychopy.hardware.joystick.backend_pyglet import pyglet_dispatcher

            if pyglet_dispatcher not in self.window._eventDispatchers:
                self.window._eventDispatchers.append(pyglet_dispatcher)

    def stop(self) -> None:
        if self._open:
            self._open = False
            self.joystick.close()

    def pump(self) -> None:
        """Step pyglet's event loop (for use without a window, e.g. ``padlab devices``)."""
        import pyglet.app

        pyglet.app.platform_event_loop.step(timeout=0.0)

    def latest(self) -> Sample:
        j = self.joystick
        raw = {a: float(getattr(j, a, 0.0)) for a in PYGLET_AXES}
        x, y, z = self.calibration.apply(raw)
        buttons = sum(1 << i for i, b in enumerate(j.buttons) if b)
        return Sample(self.clock(), x, y, z, buttons, True)

    def describe(self) -> dict[str, Any]:
        return {
            "kind": "joystick",
            "name": joystick_name(self.joystick),
            "vid_pid": None,
            "backend": "pyglet",
            "calibration": self.calibration.to_dict(),
        }
