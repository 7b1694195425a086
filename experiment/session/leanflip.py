"""A lighter ``win.flip()`` for software-paced windows (issue #11, honest frame CPU).

PsychoPy's ``Window.flip`` does, per frame, work PADlab's session never needs
on a software-paced window (no vsync: Mesa llvmpipe, a virtual display): it
draws a dummy GL point and waits with ``glFinish`` so that the return follows
the display's vertical blank, and walks its lists of auto-drawn stimuli,
editable text boxes, splash screen, piloting indicator and background image.
:class:`LeanFlip` does only what a PADlab frame needs: the full-window
viewport and scissor and (legacy GL) the identity matrices, as PsychoPy sets
them for the next frame; pyglet's event dispatch (keyboard, mouse, pyglet
joysticks); the buffer swap; the clear; PsychoPy's flip time, the
``callOnFlip`` queue (the hardware triggers) and the ``logOnFlip`` messages.
Whenever the window uses anything the lean path does not handle (see
:func:`can_flip_lean`), it calls ``win.flip()`` itself, so the result on screen
is the same.

Under a real vsync PsychoPy's own flip is always used (its ``glFinish`` ties
the flip time to the refresh).
"""

from __future__ import annotations

from typing import Any


def can_flip_lean(win: Any) -> bool:
    """Whether ``win``'s flip this frame has nothing beyond what :class:`LeanFlip` does."""
    if not type(win).__module__.startswith("psychopy.visual"):
        return False  # a test's stand-in window
    return bool(
        getattr(win, "winType", "") == "pyglet"
        and not win.useFBO
        and not win._toDraw
        and not getattr(win, "_editableChildren", None)
        and not getattr(win, "_showSplash", False)
        and not getattr(win, "_showPilotingIndicator", False)
        and not hasattr(win.backgroundImage, "draw")
        and not win.recordFrameIntervals
        and win.bits is None
        and win.viewScale is None
        and win.viewPos is None
        and not win.viewOri
        and type(win)._startOfFlip is _window_class()._startOfFlip
        and type(win)._endOfFlip is _window_class()._endOfFlip
    )


def _window_class() -> Any:
    from psychopy import visual

    return visual.Window


class LeanFlip:
    """``flip()`` of a pyglet PsychoPy window; falls back to ``win.flip()`` (module doc)."""

    def __init__(self, win: Any):
        self.win = win
        self.lean_flips = 0  # how many flips took the lean path (tests, benchmarks)

    def flip(self) -> None:
        win = self.win
        if not can_flip_lean(win):
            win.flip()
            return
        from psychopy import logging, platform_specific
        from pyglet import gl

        win.backend.setCurrent()
        w, h = win.frameBufferSize
        win.viewport = win.scissor = (0, 0, w, h)
        if not win.scissorTest:
            win.scissorTest = True
        if win.USE_LEGACY_GL:
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            gl.glOrtho(-1, 1, -1, 1, -1, 1)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glLoadIdentity()
        win.useLights = False
        for dispatcher in win._eventDispatchers:
            dispatcher.dispatch_events()
        handle = win.winHandle
        handle.dispatch_events()
        handle.flip()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        win._frameTime = now = logging.defaultClock.getTime()
        win._frameTimes.append(now)
        calls = win._toCall
        n = len(calls)
        for call in calls[:n]:
            call["function"](*call["args"], **call["kwargs"])
        del calls[:n]
        for entry in win._toLog:  # logOnFlip messages (PsychoPy's stimuli's own log)
            logging.log(msg=entry["msg"], level=entry["level"], t=now, obj=entry["obj"])
        del win._toLog[:]
        platform_specific.sendStayAwake()
        self.lean_flips += 1
