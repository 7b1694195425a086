"""Contact sheets: neutral, the eight emotions at C = 1 and four blends, or any tiles given.

The corner sheet of a profile (C computed by the model) is built in
:mod:`experiment.offline.corners`, which passes its tiles here.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import moderngl
import numpy as np
from PIL import Image, ImageDraw, ImageFont

from experiment.face.headless import HeadlessRenderer
from experiment.face.model import FaceModel
from experiment.vocabulary import EMOTIONS

#: The activation a PAD point halfway between two adjacent corners gives each of them
#: (M = A_i + A_j over 2 has M.A_i / |A_i|^2 = 2/3 for corners differing in one sign).
EDGE = 2.0 / 3.0


@dataclass(frozen=True)
class Tile:
    label: str
    c: np.ndarray


def c_of(**weights: float) -> np.ndarray:
    c = np.zeros(len(EMOTIONS))
    for name, w in weights.items():
        c[EMOTIONS.index(name)] = w
    return c


def default_tiles() -> list[Tile]:
    tiles = [Tile("neutral", c_of())]
    tiles += [Tile(e, c_of(**{e: 1.0})) for e in EMOTIONS]
    for a, b in (
        ("joy", "admiration"),
        ("fear", "anger"),
        ("distress", "reproach"),
        ("relief", "satisfaction"),
    ):
        tiles.append(Tile(f"{a} + {b}", c_of(**{a: EDGE, b: EDGE})))
    return tiles


def _font(size: int) -> ImageFont.ImageFont | ImageFont.FreeTypeFont:
    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1
        return ImageFont.load_default()


def contact_sheet(
    face: FaceModel,
    *,
    tile: int = 384,
    view: str = "front",
    tiles: list[Tile | None] | None = None,
    columns: int = 5,
    ctx: moderngl.Context | None = None,
    samples: int = 4,
    legend: str | None = None,
) -> np.ndarray:
    """Render the sheet; (H, W, 3) uint8. Rows: neutral + negative emotions, positive, blends.

    ``tiles`` replaces the standard layout (``None`` entries leave a cell free; the first
    free cell holds the legend). A label may have two lines (``\n``).
    """
    standard = tiles is None
    chosen: Sequence[Tile | None] = default_tiles() if tiles is None else tiles
    layout: list[Tile | None]
    if standard:
        # neutral | fear distress anger reproach / - | joy relief satisfaction admiration / blends
        layout = [chosen[0], *chosen[1:5], None, *chosen[5:9], *chosen[9:13], None]
    else:
        layout = list(chosen)
    rows = int(np.ceil(len(layout) / columns))
    lines_per_label = max((t.label.count("\n") + 1 for t in layout if t is not None), default=1)
    line_h = max(12, tile // 12)
    label_h = line_h * lines_per_label
    font = _font(int(line_h * 0.72))
    sheet = Image.new("RGB", (columns * tile, rows * (tile + label_h)), (40, 41, 44))
    draw = ImageDraw.Draw(sheet)
    with HeadlessRenderer(face, tile, ctx=ctx, samples=samples) as r:
        for k, t in enumerate(layout):
            if t is None:
                continue
            x, y = (k % columns) * tile, (k // columns) * (tile + label_h)
            sheet.paste(Image.fromarray(r.render(t.c, view=view)), (x, y + label_h))
            for row, text in enumerate(t.label.split("\n")):
                f = font if row == 0 else _font(int(line_h * 0.55))
                size = int(line_h * (0.72 if row == 0 else 0.55))
                while draw.textlength(text, font=f) > tile - 6 and size > 6:
                    size -= 1
                    f = _font(size)
                draw.text(
                    (x + tile // 2, y + row * line_h + line_h // 2),
                    text,
                    fill=(235, 235, 235) if row == 0 else (200, 200, 200),
                    font=f,
                    anchor="mm",
                )
    if legend is None:
        legend = (
            f"{face.name}: C = 1 for single emotions; blends at C = 2/3 each "
            f"(PAD edge midpoint); blend rule {face.blend_rule}; view {view}"
        )
    free = [k for k, t in enumerate(layout) if t is None]
    if free and tile >= 160:
        k = free[0]
        x, y = (k % columns) * tile, (k // columns) * (tile + label_h)
        small = _font(max(10, int(line_h * 0.55)))
        words = legend.split()
        lines, cur = [], ""
        for w in words:
            trial = (cur + " " + w).strip()
            if draw.textlength(trial, font=small) > tile - 24:
                lines.append(cur)
                cur = w
            else:
                cur = trial
        lines.append(cur)
        for i, line in enumerate(lines):
            draw.text(
                (x + 12, y + label_h + 12 + i * int(line_h * 0.8)),
                line,
                fill=(200, 200, 200),
                font=small,
            )
    return np.asarray(sheet)
