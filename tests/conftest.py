"""Shared fixtures: a virtual X display and one headless OpenGL context.

``gl_ctx`` is session-wide (like moderngl's own tests): a standalone EGL
context on Mesa's software renderer; every test that uses it fails if it
leaves a GL error pending. ``virtual_display`` starts Xvfb once when the
machine has no display, for PsychoPy windows.
"""

from __future__ import annotations

import os

import pytest


@pytest.fixture(scope="session")
def virtual_display():
    """A usable X display for PsychoPy (Xvfb via pyvirtualdisplay when needed)."""
    if os.environ.get("DISPLAY"):
        yield os.environ["DISPLAY"]
        return
    from pyvirtualdisplay import Display

    display = Display(visible=False, size=(1280, 1024), color_depth=24)
    display.start()
    try:
        yield os.environ["DISPLAY"]
    finally:
        display.stop()


@pytest.fixture(scope="session")
def _gl_session_ctx():
    import moderngl

    ctx = moderngl.create_standalone_context(backend="egl", require=330)
    yield ctx
    ctx.release()


@pytest.fixture
def gl_ctx(_gl_session_ctx):
    """The session's headless moderngl context; fails the test on a pending GL error."""
    ctx = _gl_session_ctx
    assert ctx.error == "GL_NO_ERROR", f"GL error pending before the test: {ctx.error}"
    yield ctx
    err = ctx.error
    assert err == "GL_NO_ERROR", f"the test left a GL error pending: {err}"
