"""The lean flip of software-paced windows shows what PsychoPy's flip shows (issue #11)."""

from __future__ import annotations

import numpy as np
import pytest


@pytest.fixture
def win(virtual_display):
    from psychopy import visual

    w = visual.Window(
        size=(240, 180),
        winType="pyglet",
        fullscr=False,
        allowGUI=False,
        checkTiming=False,
        color=(-0.2, -0.2, -0.2),
        units="height",
    )
    yield w
    w.close()


def _frame(win, buffer: str) -> np.ndarray:
    win.getMovieFrame(buffer=buffer)
    return np.asarray(win.movieFrames.pop()).astype(int)


def _draw_face_and_text(win) -> None:
    """A stand-in face (a white disc) and a text line over it."""
    from psychopy import visual

    visual.Circle(win, radius=0.4, units="height", fillColor=(1, 1, 1), lineColor=(1, 1, 1)).draw()
    visual.TextStim(
        win, text="over the face", height=0.06, units="height", color=(1, -1, -1)
    ).draw()


def _disturb_gl_state() -> None:
    """What a renderer of its own (moderngl, an offscreen face) may leave behind."""
    from pyglet import gl

    gl.glViewport(0, 0, 20, 20)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.5, 0.0, 0.0)


@pytest.mark.parametrize("flipper", ["psychopy", "lean"])
def test_text_over_the_face_draws_the_same_after_either_flip(win, flipper):
    # the front buffer cannot be read back on a virtual display, so the test checks
    # what the flip leaves for the next frame: a cleared buffer, and GL state under
    # which the face and the text over it draw exactly as on a fresh window
    from experiment.session.leanflip import LeanFlip

    _draw_face_and_text(win)
    reference = _frame(win, "back")
    win.flip()
    lean = LeanFlip(win)
    flip = win.flip if flipper == "psychopy" else lean.flip
    for _ in range(3):  # a few frames, as in a session
        _draw_face_and_text(win)
        _disturb_gl_state()
        flip()
        assert np.array_equal(np.unique(_frame(win, "back")), [102])  # cleared: background
        _draw_face_and_text(win)
        assert np.array_equal(_frame(win, "back"), reference)
        flip()
    red = (reference[..., 0] > 200) & (reference[..., 1] < 60)  # the text's red glyphs
    white = reference.min(axis=2) > 240  # the face around them
    assert red.sum() > 30 and white.sum() > 1000
    assert lean.lean_flips == (6 if flipper == "lean" else 0)


def test_the_lean_flip_runs_call_on_flip_and_sets_the_flip_time(win):
    from experiment.session.leanflip import LeanFlip

    lean, called = LeanFlip(win), []
    win.callOnFlip(called.append, "trigger")
    before = win._frameTime if hasattr(win, "_frameTime") else None
    lean.flip()
    assert called == ["trigger"] and win._toCall == [] and lean.lean_flips == 1
    assert win._frameTime != before
    lean.flip()
    assert called == ["trigger"]  # once


def test_auto_drawn_stimuli_make_it_use_psychopys_flip(win):
    from psychopy import visual

    from experiment.session.leanflip import LeanFlip, can_flip_lean

    lean = LeanFlip(win)
    assert can_flip_lean(win)
    text = visual.TextStim(win, text="auto", height=0.1, units="height", color=(1, 1, 1))
    text.autoDraw = True
    assert not can_flip_lean(win)
    lean.flip()  # PsychoPy's flip draws the auto-drawn text
    assert lean.lean_flips == 0
    text.autoDraw = False
    assert can_flip_lean(win)


def test_a_stand_in_window_is_never_flipped_lean():
    from experiment.session.leanflip import LeanFlip, can_flip_lean

    class FakeWin:
        flips = 0

        def flip(self):
            self.flips += 1

    fake = FakeWin()
    lean = LeanFlip(fake)
    lean.flip()
    assert (can_flip_lean(fake), fake.flips, lean.lean_flips) == (False, 1, 0)
