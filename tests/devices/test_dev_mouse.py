"""The mouse and keyboard source in a small PsychoPy window on the virtual display."""

from __future__ import annotations

import pytest


class FakeClock:
    def __init__(self, t: float = 0.0):
        self.t = t

    def __call__(self) -> float:
        return self.t


@pytest.fixture(scope="module")
def window(virtual_display):
    from psychopy import visual

    win = visual.Window(
        size=(64, 48),
        units="pix",
        winType="pyglet",
        fullscr=False,
        allowGUI=False,
        checkTiming=False,
    )
    yield win
    win.close()


def test_mouse_xy_and_keys_and_wheel_drive_z(window):
    from pyglet.window import key

    from experiment.devices import open_source

    clock = FakeClock(1.0)
    source = open_source("mouse", clock=clock, window=window)
    with source:
        source._mouse.setPos((16, -12))  # window 64 x 48: half-sizes 32 and 24
        s = source.latest()
        assert (s.time, s.x, s.y, s.z, s.connected) == (1.0, 0.5, -0.5, 0.0, True)
        handle = window.winHandle
        handle.dispatch_event("on_key_press", key.PAGEUP, 0)  # queued until the flip
        window.flip()
        clock.t = 1.25  # held for 0.25 s at 1.0 per second
        assert source.latest().z == pytest.approx(0.25)
        handle.dispatch_event("on_key_release", key.PAGEUP, 0)
        handle.dispatch_event("on_mouse_scroll", 0, 0, 0, -3)  # three notches of 0.1 down
        window.flip()
        clock.t = 2.0
        assert source.latest().z == pytest.approx(-0.05)
        source._mouse.setPos((100, 100))  # outside the window: clipped to the edge
        s = source.latest()
        assert (s.x, s.y) == (1.0, 1.0)
    assert source.describe()["kind"] == "mouse"
