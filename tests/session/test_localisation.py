"""Localisation (#14 item 6): confirm keys and texts from the strings, shown values, fonts."""

from __future__ import annotations

from dataclasses import replace

import pytest
from support import headless_session, tiny_protocol

from experiment.datalog.csvfiles import read_rows
from experiment.fonts import font_note, text_font
from experiment.protocol import Question, Scale, Strings
from experiment.protocol.kinds.scale import value_text
from experiment.session.answers import AnswerState
from experiment.session.runner import run_session

FRENCH = Strings(
    escape_confirm="Arrêter la séance ? {yes} pour arrêter, {no} pour continuer.",
    escape_yes="o",
    escape_no="n",
)


def run_with_keys(tmp_path, keys):
    protocol = replace(tiny_protocol(), strings=FRENCH)
    spec, io, paths, log = headless_session(tmp_path, protocol=protocol, keys=keys)
    status = run_session(spec, io)
    log.close()
    return status, io, paths


def test_the_protocols_confirm_key_ends_the_session_and_y_does_not(tmp_path):
    status, io, paths = run_with_keys(tmp_path / "a", [(2.0, "escape"), (2.3, "y"), (2.6, "o")])
    assert status == "aborted"
    shown = [text for kind, text in io.screen.shown if kind == "message"]
    assert "Arrêter la séance ? O pour arrêter, N pour continuer." in shown
    events = read_rows(paths.events_csv)[1]
    assert [e["detail"] for e in events if e["kind"] == "key"] == ["escape", "y", "o"]
    assert [e["detail"] for e in events if e["kind"] == "abort"] == [
        "confirmed by the experimenter"
    ]


def test_the_deny_key_goes_on(tmp_path):
    status, _, paths = run_with_keys(tmp_path / "b", [(2.0, "escape"), (2.3, "n")])
    assert status == "complete"
    assert "escape_cancelled" in [e["kind"] for e in read_rows(paths.events_csv)[1]]


def slider(lo=0.0, hi=1.0, step=0.0, show=True):
    return Question(
        "s", "slider", "?", scale=Scale(lo, hi, (lo, hi), (), None, step), show_value=show
    )


@pytest.mark.parametrize(
    ("question", "value", "shown"),
    [
        (slider(step=0.05), 0.325134, "0.35"),  # 6.50268 steps -> 7 x 0.05
        (slider(), 0.325134, "0.33"),  # continuous: 1/100 of the range
        (slider(0, 10), 3.25134, "3.3"),
        (slider(-50, 50, 5), 12.4, "10"),
        (Question("l", "likert", "?", scale=Scale(1.0, 7.0, (), (), None, 1.0)), 4.0, "4"),
    ],
)
def test_a_shown_value_is_rounded_to_the_scales_step(question, value, shown):
    assert value_text(question, value) == shown


def test_the_value_is_drawn_only_when_the_protocol_asks(virtual_display):
    from psychopy import visual

    from experiment.session.drawing import PsychoPyScreen

    win = visual.Window(
        size=(160, 120), winType="pyglet", fullscr=False, allowGUI=False, checkTiming=False
    )
    try:
        for show in (False, True):
            screen = PsychoPyScreen(win)
            state = AnswerState(slider(step=0.05, show=show), value=0.35)
            screen.scale_bar(state)
            stim = screen._stims.get("marker_value")
            assert (stim.text if stim else None) == ("0.35" if show else None)
            if show:
                assert stim.font == "DejaVu Sans"
    finally:
        win.close()


def test_dejavu_is_found_or_named(monkeypatch, tmp_path):
    found = text_font()
    assert found is not None and found.name == "DejaVuSans.ttf" and font_note() is None
    monkeypatch.setenv("PADLAB_FONT", str(tmp_path / "missing.ttf"))
    assert text_font() is None
    assert (
        font_note() == f"PADLAB_FONT={tmp_path / 'missing.ttf'} is not a font file; texts "
        "use the default font"
    )


def test_the_replay_panel_draws_accented_names_with_dejavu():
    from PIL import ImageFont

    from experiment.replay.panel import _font

    font = _font(20)
    assert isinstance(font, ImageFont.FreeTypeFont) and font.path.endswith("DejaVuSans.ttf")
    # é is a glyph of its own in DejaVu, not the font's missing-glyph box
    assert font.getmask("é").getbbox() != font.getmask("\ufffe").getbbox()
