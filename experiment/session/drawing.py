"""Drawing everything but the agent: messages, the centre gate, questions, hints.

:class:`PsychoPyScreen` draws with PsychoPy stimuli in ``height`` units (one
stimulus per role, created once, its text changed only when it changes, since
re-laying out text is the expensive part). The exploration's hint, the one
text drawn on every frame of a trial, is drawn from an image of it captured
once before the trial's first frame (``prepare_exploration``): a textured quad
costs the main thread less than the text's glyphs. :class:`RecordingScreen`
draws nothing and remembers what it was asked to show, for tests.
"""

from __future__ import annotations

from typing import Any

from experiment.fonts import FAMILY, text_font
from experiment.protocol.kinds import kind_of
from experiment.protocol.kinds.scale import value_text
from experiment.session.answers import AnswerState
from experiment.session.layout import (
    CONFIRM_POS,
    CONFIRM_SIZE,
    GATE_SCALE,
    HINT_Y,
    PROMPT_Y,
    SCALE_Y,
    Layout,
)

Colour = tuple[float, float, float]
XY = tuple[float, float]

TEXT_COLOUR: Colour = (0.9, 0.9, 0.9)
HIGHLIGHT = (0.2, 0.45, 0.8)
DIM = (-0.4, -0.4, -0.4)
HINT_COLOUR: Colour = (0.6, 0.6, 0.6)


class RecordingScreen:
    """A screen for tests: ``shown`` lists ``(kind, text)`` for each call."""

    def __init__(self, aspect: float = 4 / 3):
        self.layout = Layout(aspect)
        self.shown: list[tuple[str, str]] = []

    def _log(self, kind: str, text: str) -> None:
        if not self.shown or self.shown[-1] != (kind, text):
            self.shown.append((kind, text))

    def message(self, text: str, hint: str | None = None) -> None:
        self._log("message", text)

    def gate(self, text: str, xy: tuple[float, float], radius: float, inside: bool) -> None:
        self._log("gate", text)

    def prepare_exploration(self, hint: str | None) -> None:
        pass

    def exploration(self, hint: str | None) -> None:
        self._log("exploration", hint or "")

    def question(self, state: AnswerState, hint: str | None) -> None:
        self._log("question", state.question.id)


class PsychoPyScreen:
    """Messages, gate and questions in a PsychoPy window."""

    def __init__(self, win: Any, confirm_label: str = "Confirm"):
        from psychopy import visual

        self._visual = visual
        self.win = win
        w, h = win.size
        self.layout = Layout(w / h)
        self._stims: dict[str, Any] = {}
        self._hint_images: dict[str, Any] = {}  # hint text -> its captured image
        self.confirm_label = confirm_label
        found = text_font()  # DejaVu Sans: accented letters of localised protocols
        self._font = {"font": FAMILY, "fontFiles": [str(found)]} if found else {}

    # -- stimuli ----------------------------------------------------------------------
    def _text(
        self,
        role: str,
        text: str,
        pos: tuple[float, float],
        height: float,
        colour: Colour = TEXT_COLOUR,
        wrap: float | None = None,
    ) -> None:
        self._text_stim(role, text, pos, height, colour, wrap).draw()

    def _text_stim(
        self,
        role: str,
        text: str,
        pos: tuple[float, float],
        height: float,
        colour: Colour = TEXT_COLOUR,
        wrap: float | None = None,
    ) -> Any:
        stim = self._stims.get(role)
        if stim is None:
            stim = self._visual.TextStim(
                self.win,
                text=text,
                pos=pos,
                height=height,
                units="height",
                color=colour,
                wrapWidth=wrap or self.layout.aspect * 0.85,
                alignText="center",
                **self._font,
            )
            self._stims[role] = stim
        else:
            if stim.text != text:
                stim.text = text
            if tuple(stim.pos) != tuple(pos):
                stim.pos = pos
            if tuple(stim.color) != tuple(colour):
                stim.color = colour
        return stim

    def _rect(self, role: str, pos: XY, size: XY, fill: Colour, line: Colour | None = None) -> None:
        stim = self._stims.get(role)
        if stim is None:
            stim = self._visual.Rect(
                self.win,
                width=size[0],
                height=size[1],
                pos=pos,
                units="height",
                fillColor=fill,
                lineColor=line or fill,
            )
            self._stims[role] = stim
        else:
            stim.pos, stim.width, stim.height = pos, size[0], size[1]
            stim.fillColor, stim.lineColor = fill, line or fill
        stim.draw()

    def _circle(
        self,
        role: str,
        pos: XY,
        radius: float,
        fill: Colour | None = None,
        line: Colour = TEXT_COLOUR,
    ) -> None:
        stim = self._stims.get(role)
        if stim is None:
            stim = self._visual.Circle(
                self.win,
                radius=radius,
                pos=pos,
                units="height",
                fillColor=fill,
                lineColor=line,
                edges=48,
            )
            self._stims[role] = stim
        else:
            stim.pos, stim.radius, stim.fillColor = pos, radius, fill
        stim.draw()

    def _hint(self, hint: str | None) -> None:
        if hint:
            self._text("hint", hint, (0.0, HINT_Y), 0.028, colour=HINT_COLOUR)

    def _capture_hint(self, hint: str) -> Any:
        """The hint drawn once, read back and kept as an image of its box (pixel-aligned).

        Clears the back buffer before and after: called only while nothing of the
        coming frame is drawn.
        """
        stim = self._text_stim("hint", hint, (0.0, HINT_Y), 0.028, colour=HINT_COLOUR)
        fw, fh = (int(v) for v in self.win.size)
        w, h = stim.boundingBox  # pixels
        # a 4 px margin; the box's size has the window's parity, so that centred on the
        # window its edges fall on pixel edges and each texel is one pixel
        bw, bh = min(fw, _parity(int(w) + 8, fw)), min(fh, _parity(int(h) + 8, fh))
        cy = int(round(HINT_Y * fh))  # the text's centre, pixels from the window's centre
        self.win.clearBuffer()
        stim.draw()
        frame = self.win.getMovieFrame(buffer="back")
        self.win.movieFrames.remove(frame)
        self.win.clearBuffer()
        left, top = (fw - bw) // 2, (fh - bh) // 2 - cy  # image rows run top down
        box = frame.crop((left, top, left + bw, top + bh))
        return self._visual.ImageStim(
            self.win, image=box, units="pix", pos=(0, cy), size=(bw, bh), interpolate=False
        )

    # -- screens ------------------------------------------------------------------------
    def message(self, text: str, hint: str | None = None) -> None:
        self._text("message", text, (0.0, 0.05), 0.045)
        self._hint(hint)

    def gate(self, text: str, xy: tuple[float, float], radius: float, inside: bool) -> None:
        self._text("gate_text", text, (0.0, PROMPT_Y), 0.04)
        self._circle(
            "gate_zone",
            (0.0, 0.0),
            max(radius * GATE_SCALE, 0.01),
            fill=(-0.1, 0.3, -0.1) if inside else None,
        )
        self._circle("gate_frame", (0.0, 0.0), GATE_SCALE, line=DIM)
        dot = (xy[0] * GATE_SCALE, xy[1] * GATE_SCALE)
        self._circle("gate_dot", dot, 0.012, fill=TEXT_COLOUR)

    def prepare_exploration(self, hint: str | None) -> None:
        if hint and hint not in self._hint_images:
            self._hint_images[hint] = self._capture_hint(hint)

    def exploration(self, hint: str | None) -> None:
        image = self._hint_images.get(hint) if hint else None
        if image is None:
            self._hint(hint)
        else:
            image.draw()

    def question(self, state: AnswerState, hint: str | None) -> None:
        q = state.question
        kind = kind_of(q)
        self._text("prompt", q.prompt, (0.0, PROMPT_Y), 0.04)
        kind.draw(self, state)
        if kind.confirm_box(q):
            fill = HIGHLIGHT if state.ready else DIM
            self._rect("confirm_box", CONFIRM_POS, CONFIRM_SIZE, fill)
            self._text("confirm_label", self.confirm_label, CONFIRM_POS, 0.03)
        self._hint(hint)

    # -- the question widgets (experiment.protocol.kinds.base.Canvas) ----------------------------
    def text_field(self, state: AnswerState) -> None:
        self._text("typed", state.text + "|", (0.0, 0.0), 0.04)

    def option_list(self, state: AnswerState) -> None:
        opts = state.question.options
        size = self.layout.option_size(len(opts))
        for i, (opt, pos) in enumerate(
            zip(opts, self.layout.option_positions(len(opts)), strict=True)
        ):
            if i == state.choice:
                self._rect("option_box", pos, size, HIGHLIGHT)
            self._text(f"option{i}", opt.label, pos, min(0.035, size[1] * 0.6))

    def scale_bar(self, state: AnswerState) -> None:
        s = state.scale
        lay = self.layout
        w = lay.scale_half_width
        self._rect("scale_line", (0.0, SCALE_Y), (2 * w, 0.006), TEXT_COLOUR)
        span = (s.max - s.min) or 1.0
        for k, tick in enumerate(s.ticks):
            x = lay.scale_x((tick - s.min) / span)
            self._rect(f"tick{k}", (x, SCALE_Y), (0.004, 0.03), TEXT_COLOUR)
        if s.labels:
            n = len(s.labels)
            for k, label in enumerate(s.labels):
                frac = 0.5 if n == 1 else k / (n - 1)
                self._text(
                    f"scale_label{k}", label, (lay.scale_x(frac), SCALE_Y - 0.06), 0.028, wrap=0.3
                )
        marker = state.fraction()
        if marker is not None:
            self._circle(
                "marker", (lay.scale_x(marker), SCALE_Y), 0.018, fill=HIGHLIGHT, line=HIGHLIGHT
            )
            if state.question.show_value and state.value is not None:
                label = value_text(state.question, state.value)
                self._text("marker_value", label, (lay.scale_x(marker), SCALE_Y + 0.05), 0.028)


def _parity(n: int, like: int) -> int:
    """``n``, or ``n + 1``, whichever is even or odd as ``like`` is."""
    return n + (n - like) % 2
