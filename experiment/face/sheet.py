"""The contact sheet: neutral, the eight emotions at C = 1 and four blends, labelled."""

from __future__ import annotations

from dataclasses import dataclass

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


def _font(size: int) -> ImageFont.ImageFont:
    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1
        return ImageFont.load_default()


def contact_sheet(
    face: FaceModel,
    *,
    tile: int = 384,
    view: str = "front",
    tiles: list[Tile] | None = None,
    columns: int = 5,
    ctx=None,
    samples: int = 4,
) -> np.ndarray:
    """Render the sheet; (H, W, 3) uint8. Rows: neutral + negative emotions, positive, blends."""
    standard = tiles is None
    tiles = default_tiles() if tiles is None else tiles
    layout: list[Tile | None]
    if standard:
        # neutral | fear distress anger reproach / - | joy relief satisfaction admiration / blends
        layout = [tiles[0], *tiles[1:5], None, *tiles[5:9], *tiles[9:13], None]
    else:
        layout = list(tiles)
    rows = int(np.ceil(len(layout) / columns))
    label_h = max(12, tile // 12)
    font = _font(int(label_h * 0.72))
    sheet = Image.new("RGB", (columns * tile, rows * (tile + label_h)), (40, 41, 44))
    draw = ImageDraw.Draw(sheet)
    with HeadlessRenderer(face, tile, ctx=ctx, samples=samples) as r:
        for k, t in enumerate(layout):
            if t is None:
                continue
            x, y = (k % columns) * tile, (k // columns) * (tile + label_h)
            sheet.paste(Image.fromarray(r.render(t.c, view=view)), (x, y + label_h))
            f = font
            size = int(label_h * 0.72)
            while draw.textlength(t.label, font=f) > tile - 6 and size > 6:
                size -= 1
                f = _font(size)
            draw.text(
                (x + tile // 2, y + label_h // 2),
                t.label,
                fill=(235, 235, 235),
                font=f,
                anchor="mm",
            )
    legend = (f"{face.name}: C = 1 for single emotions; blends at C = 2/3 each "
              f"(PAD edge midpoint); view {view}")
    free = [k for k, t in enumerate(layout) if t is None]
    if free and tile >= 160:
        k = free[0]
        x, y = (k % columns) * tile, (k // columns) * (tile + label_h)
        small = _font(max(10, int(label_h * 0.55)))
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
                (x + 12, y + label_h + 12 + i * int(label_h * 0.8)),
                line,
                fill=(200, 200, 200),
                font=small,
            )
    return np.asarray(sheet)
