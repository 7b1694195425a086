"""Render docs/img/life_blink.png: a blink and a gaze shift of the demo's agent life.

Run from the repository root: ``python scripts/life_blink_strip.py``.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from PIL import Image

from experiment.face import load_face, render_image
from experiment.life import AgentLife, LifeSettings

SIZE = 512
CROP = (96, 140, 416, 300)  # the eyes and brows at 512 px
OUT = Path("docs/img/life_blink.png")


def main() -> None:
    face = load_face("default")
    life = AgentLife(LifeSettings(enabled=True), 20080512, 1)  # the demo's seed, trial 1
    onsets, durations = life.blinks(10.0)
    t0, d = float(onsets[0]), float(durations[0])
    times = [t0 - 0.05, t0 + 0.2 * d, t0 + 0.4 * d, t0 + 0.55 * d, t0 + 0.75 * d]
    c, state, tiles = np.zeros(8), np.zeros(4), []
    for t in times:
        life.at_into(t, state)
        tiles.append(
            render_image(
                face,
                c,
                size=SIZE,
                blink=float(state[0]),
                gaze=(float(state[1]), float(state[2])),
                pose=(math.radians(float(state[3])), 0.0, 0.0),
            )
        )
    tiles.append(render_image(face, c, size=SIZE, gaze=(3.0, 1.8)))  # a 3 deg gaze shift
    crops = [Image.fromarray(t[..., :3]).crop(CROP) for t in tiles]
    w, h = crops[0].size
    sheet = Image.new("RGB", (w * len(crops), h))
    for i, im in enumerate(crops):
        sheet.paste(im, (i * w, 0))
    sheet = sheet.resize((sheet.width * 3 // 4, sheet.height * 3 // 4), Image.LANCZOS)
    sheet.save(OUT, optimize=True)
    print(f"wrote {OUT} ({sheet.width} x {sheet.height})")


if __name__ == "__main__":
    main()
