"""ScaledFaceStim: the face drawn small offscreen and scaled into a real PsychoPy window."""

from __future__ import annotations

import numpy as np
import pytest
from face_helpers import c_of
from test_psychopy import _frame, _gl_int, window  # noqa: F401 - the module's window fixture


def _draw(window, stim, c):  # noqa: F811 - window is the fixture
    from psychopy import visual

    texts = [
        visual.TextStim(window, text="TOP", pos=(0, 62), height=22, color=(1, 1, 1)),
        visual.TextStim(window, text="END", pos=(0, -62), height=22, color=(1, 1, 1)),
    ]
    return _frame(window, stim, c, texts)


def test_at_the_square_s_own_size_it_matches_the_direct_draw(window, coarse_face):  # noqa: F811
    from experiment.face.offscreen import ScaledFaceStim
    from experiment.face.psychopy_stim import FaceStim

    images = []
    for make in (
        lambda: FaceStim(window, coarse_face, size=90, pos=(0, 0), mode="direct"),
        lambda: ScaledFaceStim(window, coarse_face, 90, size=90, pos=(0, 0)),
    ):
        stim = make()
        try:
            images.append(_draw(window, stim, c_of(joy=0.6)))
        finally:
            stim.release()
    # the same renderer into the same square: equal but for a few pixels at depth edges
    # (eyelids, lips: the two depth buffers differ; measured 36 of the 8100 in the square)
    d = np.abs(images[0] - images[1]).max(axis=2)
    assert (d > 2).sum() <= 0.02 * 90 * 90


def test_reduced_it_fills_the_square_and_restores_the_window_state(window, coarse_face):  # noqa: F811
    from pyglet import gl

    from experiment.face.offscreen import ScaledFaceStim

    stim = ScaledFaceStim(window, coarse_face, 32, size=90, pos=(0, 0))
    assert stim.render_size == (32, 32) and stim.rect[2:] == (90, 90)
    try:
        for frame in range(3):
            img = _draw(window, stim, c_of(joy=0.5 * frame))
            top, bottom, middle = img[:30], img[-30:], img[40:120, 40:120]
            assert (top.min(axis=2) > 200).sum() > 20, f"text before the face ({frame})"
            assert (bottom.min(axis=2) > 200).sum() > 20, f"text after the face ({frame})"
            skin = (middle[..., 0] > middle[..., 2] + 20) & (middle[..., 0] > 90)
            assert skin.sum() > 1000, f"the face is drawn ({frame})"
            assert img[80, 5].max() == 0 and img[80, -5].max() == 0  # outside: untouched
            assert img[37, 37].max() <= 3  # the square's corner: the window's background
        assert _gl_int("GL_CURRENT_PROGRAM") == 0
        assert _gl_int("GL_VERTEX_ARRAY_BINDING") == 0
        assert _gl_int("GL_DRAW_FRAMEBUFFER_BINDING") == 0
        assert not gl.glIsEnabled(gl.GL_DEPTH_TEST)
    finally:
        stim.release()
    with pytest.raises(ValueError, match=r"render_px must be in \[16, 4096\], found 8"):
        ScaledFaceStim(window, coarse_face, 8, size=90)


def _draw_with(window, stim, c, **life):  # noqa: F811 - window is the fixture
    stim.draw(c, **life)
    img = np.asarray(window.getMovieFrame(buffer="back")).astype(int)
    window.movieFrames.clear()
    window.flip()
    return img


def test_blink_gaze_and_pose_reach_the_scaled_face(window, coarse_face):  # noqa: F811
    """The session's agent life draws through ScaledFaceStim on software OpenGL (the demo)."""
    from experiment.face.offscreen import ScaledFaceStim
    from experiment.face.psychopy_stim import FaceStim

    life = {"blink": 1.0, "gaze": (6.0, 0.0), "pose": (0.05, 0.0, 0.0)}
    images = []
    for make in (
        lambda: FaceStim(window, coarse_face, size=90, pos=(0, 0), mode="direct"),
        lambda: ScaledFaceStim(window, coarse_face, 90, size=90, pos=(0, 0)),
    ):
        stim = make()
        try:
            images.append(_draw_with(window, stim, c_of(), **life))
            if isinstance(stim, ScaledFaceStim):
                images.append(_draw_with(window, stim, c_of()))
        finally:
            stim.release()
    direct, scaled, still = images
    # same tolerance as the plain draw above: a few depth-edge pixels differ
    assert (np.abs(direct - scaled).max(axis=2) > 2).sum() <= 0.02 * 90 * 90
    # and the blink, gaze and breathing pose change the face (measured: hundreds of pixels)
    assert (np.abs(scaled - still).max(axis=2) > 10).sum() > 100


def test_an_unchanged_face_is_copied_again_not_rendered_again(window, coarse_face):  # noqa: F811
    """Issue #11: the same C, pose, blink and gaze as the last draw render nothing new."""
    from experiment.face.offscreen import ScaledFaceStim

    stim = ScaledFaceStim(window, coarse_face, 32, size=90, pos=(0, 0))
    life = {"blink": 0.5, "gaze": (4.0, 0.0), "pose": (0.05, 0.0, 0.0)}
    try:
        first = _draw_with(window, stim, c_of(joy=0.6), **life)
        again = _draw_with(window, stim, c_of(joy=0.6), **life)
        assert stim.renders == 1
        assert np.array_equal(first, again)  # the kept square, pixel for pixel
        changed = {
            "c": (c_of(joy=0.7), life),
            "blink": (c_of(joy=0.7), {**life, "blink": 0.0}),
            "gaze": (c_of(joy=0.7), {**life, "blink": 0.0, "gaze": (0.0, 0.0)}),
            "pose": (c_of(joy=0.7), {"blink": 0.0, "gaze": (0.0, 0.0), "pose": None}),
        }
        for n, (what, (c, args)) in enumerate(changed.items(), start=2):
            _draw_with(window, stim, c, **args)
            assert stim.renders == n, what
    finally:
        stim.release()


def test_the_scaled_face_s_neck_fades_into_the_background(window, coarse_face):  # noqa: F811
    from experiment.face.offscreen import ScaledFaceStim

    # as test_psychopy's fade test: the 90 px square spans image rows 35..124
    bottom = 124
    rows = {}
    for fade in (0.0, 0.15):
        stim = ScaledFaceStim(window, coarse_face, 90, size=90, pos=(0, 0), fade=fade)
        try:
            rows[fade] = _draw_with(window, stim, c_of())[bottom, 70:90]
        finally:
            stim.release()
    assert rows[0.0].max() > 60  # the neck reaches the square's edge
    assert rows[0.15].max() <= 3  # the window's background (black)


def test_a_multisampled_square_smooths_the_edges_only(window, coarse_face):  # noqa: F811
    """``samples`` > 0: the same face, its silhouette and part edges antialiased."""
    from experiment.face.offscreen import ScaledFaceStim

    images = {}
    for samples in (0, 4):
        stim = ScaledFaceStim(window, coarse_face, 90, size=90, pos=(0, 0), samples=samples)
        assert stim.samples == samples
        try:
            images[samples] = _draw_with(window, stim, c_of(joy=0.6))[35:125, 35:125]
        finally:
            stim.release()
    # measured (llvmpipe, 2026-12-18): 666 of the 8100 pixels differ by > 2 levels
    # (the silhouette, lids, lips), the square's mean by 0.02 levels
    d = np.abs(images[0] - images[4]).max(axis=2)
    assert 100 < (d > 2).sum() <= 0.2 * 90 * 90
    assert abs(images[0].mean() - images[4].mean()) < 0.5


def test_fxaa_smooths_the_square_s_edges_and_keeps_the_face(window, coarse_face):  # noqa: F811
    """``fxaa``: pixels blended across edges (less total variation), flat areas kept."""
    from experiment.face.offscreen import ScaledFaceStim

    images = {}
    for fxaa in (False, True):
        stim = ScaledFaceStim(window, coarse_face, 90, size=90, pos=(0, 0), fxaa=fxaa)
        try:
            _draw_with(window, stim, c_of())  # a first render, then a second one
            images[fxaa] = _draw_with(window, stim, c_of(joy=0.6))[35:125, 35:125]
            assert stim.renders == 2
        finally:
            stim.release()

    def variation(img):
        return np.abs(np.diff(img, axis=0)).sum() + np.abs(np.diff(img, axis=1)).sum()

    # measured (llvmpipe, 2026-12-18): 1,519 of the 8100 pixels differ by > 2 levels,
    # total variation 0.81x the plain square's, the mean 0.12 levels apart
    d = np.abs(images[False] - images[True]).max(axis=2)
    assert 100 < (d > 2).sum() <= 0.5 * 90 * 90
    assert variation(images[True]) < 0.9 * variation(images[False])
    assert abs(images[False].mean() - images[True].mean()) < 0.5
