"""The face inside a real PsychoPy window (virtual display): text before and after still shows."""

from __future__ import annotations

import ctypes

import numpy as np
import pytest
from face_helpers import c_of

W = 160


def _release_egl() -> None:
    """Make no EGL context current in this thread.

    The session's headless EGL context (``gl_ctx``) stays current after the tests
    that use it; with libglvnd, GLX calls for a window made after it would still
    reach the EGL context. The window test lets go of it first and makes it
    current again at the end.
    """
    egl = ctypes.CDLL("libEGL.so.1")
    egl.eglGetCurrentDisplay.restype = ctypes.c_void_p
    egl.eglMakeCurrent.argtypes = [ctypes.c_void_p] * 4
    dpy = egl.eglGetCurrentDisplay()
    if dpy:
        egl.eglMakeCurrent(dpy, None, None, None)


@pytest.fixture(scope="module")
def window(virtual_display, _gl_session_ctx):
    from psychopy import visual

    _release_egl()
    win = visual.Window(
        size=(W, W),
        units="pix",
        winType="pyglet",
        fullscr=False,
        allowGUI=False,
        checkTiming=False,
        color=(-1, -1, -1),
        colorSpace="rgb",
    )
    yield win
    win.close()
    _gl_session_ctx.__enter__()  # the headless context is current again for later tests


def _gl_int(name: str) -> int:
    from pyglet import gl

    buf = (gl.GLint * 1)()
    gl.glGetIntegerv(getattr(gl, name), buf)
    return buf[0]


def _frame(win, stim, c, texts):
    texts[0].draw()
    stim.draw(c)
    texts[1].draw()
    img = np.asarray(win.getMovieFrame(buffer="back")).astype(int)
    win.movieFrames.clear()
    win.flip()
    return img


@pytest.mark.parametrize("mode", ["direct", "offscreen"])
def test_face_and_text_share_the_window(window, coarse_face, mode):
    from psychopy import visual
    from pyglet import gl

    from experiment.face.psychopy_stim import FaceStim

    stim = FaceStim(window, coarse_face, size=90, pos=(0, 0), mode=mode)
    assert stim.mode == mode
    texts = [
        visual.TextStim(window, text="TOP", pos=(0, 62), height=22, color=(1, 1, 1)),
        visual.TextStim(window, text="END", pos=(0, -62), height=22, color=(1, 1, 1)),
    ]
    try:
        for frame in range(3):  # several frames: state must survive from one to the next
            img = _frame(window, stim, c_of(joy=0.5 * frame), texts)
            top, bottom, middle = img[:30], img[-30:], img[40:120, 40:120]
            assert (top.min(axis=2) > 200).sum() > 20, f"text before the face is drawn ({frame})"
            assert (bottom.min(axis=2) > 200).sum() > 20, f"text after the face is drawn ({frame})"
            skin = (middle[..., 0] > middle[..., 2] + 20) & (middle[..., 0] > 90)
            assert skin.sum() > 1000, f"the face is drawn ({frame})"
            # outside the face's square the background is untouched
            assert img[80, 5].max() == 0 and img[80, -5].max() == 0
        if mode == "direct":
            assert _gl_int("GL_CURRENT_PROGRAM") == 0
            assert _gl_int("GL_VERTEX_ARRAY_BINDING") == 0
            assert not gl.glIsEnabled(gl.GL_DEPTH_TEST)
            vp = (gl.GLint * 4)()
            gl.glGetIntegerv(gl.GL_VIEWPORT, vp)
            assert list(vp) == [0, 0, W, W]
    finally:
        stim.release()


def test_face_stim_accepts_a_pose(window, coarse_face):
    from experiment.face.psychopy_stim import FaceStim

    stim = FaceStim(window, coarse_face, size=90)
    try:
        stim.draw(np.zeros(8), pose=(0.0, 0.3, 0.0))
        window.flip()
        with pytest.raises(ValueError, match="shape"):
            stim.draw(np.zeros(3))
    finally:
        stim.release()


@pytest.mark.parametrize("mode", ["direct", "offscreen"])
def test_neck_fades_into_the_background(window, coarse_face, mode):
    from experiment.face.psychopy_stim import FaceStim

    # The square is 90 px tall, centred in the 160 px window: image rows 35..124.
    bottom, above = 124, 124 - 20  # the square's last row; a row above the 15 % band (14 px)
    rows = {}
    for fade in (0.0, 0.15):
        stim = FaceStim(window, coarse_face, size=90, pos=(0, 0), mode=mode, fade=fade)
        try:
            stim.draw(np.zeros(8))
            img = np.asarray(window.getMovieFrame(buffer="back")).astype(int)
            window.movieFrames.clear()
            window.flip()
        finally:
            stim.release()
        rows[fade] = (img[bottom, 70:90], img[above, 70:90])
    # Without the fade the neck reaches the square's edge; with it the edge row is
    # the window's background (black here) and the rows above the band are unchanged.
    assert rows[0.0][0].max() > 60
    assert rows[0.15][0].max() <= 3
    assert np.array_equal(rows[0.15][1], rows[0.0][1])
    with pytest.raises(ValueError, match="fade must be in"):
        FaceStim(window, coarse_face, size=90, fade=0.9)
