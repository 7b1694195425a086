"""The exploration hint drawn from its captured image looks as the text does (issue #11)."""

from __future__ import annotations

import numpy as np
import pytest


def _back_buffer(win) -> np.ndarray:
    """The back buffer's pixels (RGB, uint8), read without flipping."""
    win.getMovieFrame(buffer="back")
    return np.asarray(win.movieFrames.pop()).astype(int)


@pytest.mark.parametrize("size", [(320, 240), (641, 481)])
def test_the_cached_hint_draws_the_texts_pixels_and_keeps_the_face(virtual_display, size):
    from psychopy import visual

    from experiment.session.drawing import PsychoPyScreen

    win = visual.Window(
        size=size,
        winType="pyglet",
        fullscr=False,
        allowGUI=False,
        checkTiming=False,
        color=(-0.2, -0.2, -0.2),
        units="height",
    )
    hint = "Move the stick; the trial ends by itself"
    try:
        text_screen, image_screen = PsychoPyScreen(win), PsychoPyScreen(win)
        image_screen.prepare_exploration(hint)
        win.flip()
        text_screen.exploration(hint)  # no image prepared: the text itself
        as_text = _back_buffer(win)
        win.flip()
        image_screen.exploration(hint)
        as_image = _back_buffer(win)
        win.flip()
        assert image_screen._hint_images[hint] is not None and not text_screen._hint_images
        lit = as_text.max(axis=2) > 150  # the glyphs (grey 0.6 = 204 on the background -0.2 = 102)
        assert lit.sum() > 100
        assert np.abs(as_image - as_text).max() <= 8  # same pixels (a rounding of alpha)
        # over a "face" (a white square up to the hint line): everything but the hint's
        # own small box still shows the face, and the glyphs show on top
        face = visual.Rect(
            win,
            width=0.9,
            height=0.9,
            pos=(0, 0),
            units="height",
            fillColor=(1, 1, 1),
            lineColor=(1, 1, 1),
        )
        face.draw()
        image_screen.exploration(hint)
        over = _back_buffer(win)
        win.flip()
        face.draw()
        plain = _back_buffer(win)
        win.flip()
        image = image_screen._hint_images[hint]
        top = round(size[1] / 2 - (image.pos[1] + image.size[1] / 2))  # the box's top row
        glyphs = np.nonzero(lit.any(axis=1))[0]
        assert 0 < top < glyphs.min() and image.size[1] < 40  # a small box around the text
        assert np.array_equal(over[:top], plain[:top])
        assert np.abs(over[lit] - as_text[lit]).max() <= 8  # the glyphs show over the face
    finally:
        win.close()


def test_a_hint_not_prepared_is_drawn_as_text():
    from experiment.session.drawing import RecordingScreen

    screen = RecordingScreen()
    screen.prepare_exploration("hint")
    screen.exploration("hint")
    assert screen.shown == [("exploration", "hint")]
