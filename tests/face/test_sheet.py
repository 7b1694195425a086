"""The contact sheet against its reference image (RMS), regenerated only on request.

Regenerate after an intended change of the face's look with
``PADLAB_REGEN_REFERENCE=1 pytest tests/face/test_sheet.py`` and look at the
new image before committing it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

from experiment.face.sheet import contact_sheet, default_tiles

REFERENCE = Path(__file__).parent / "reference" / "sheet_coarse_64.png"
#: RMS difference (0-255 scale) tolerated: Mesa/LLVM versions round a few edge pixels differently.
TOLERANCE = 4.0


def test_sheet_layout():
    tiles = default_tiles()
    labels = [t.label for t in tiles]
    assert labels[0] == "neutral" and len(tiles) == 13
    assert labels[9:] == [
        "joy + admiration",
        "fear + anger",
        "distress + reproach",
        "relief + satisfaction",
    ]
    for t in tiles[1:9]:
        assert sorted(t.c) == [0] * 7 + [1.0], "single emotions at C = 1"
    for t in tiles[9:]:
        assert np.isclose(t.c.sum(), 4 / 3) and np.count_nonzero(t.c) == 2


def test_contact_sheet_matches_the_reference(gl_ctx, coarse_face, regen_reference):
    sheet = contact_sheet(coarse_face, tile=64, ctx=gl_ctx, samples=0)
    assert sheet.shape[1] == 5 * 64 and sheet.shape[2] == 3
    if regen_reference:
        REFERENCE.parent.mkdir(parents=True, exist_ok=True)
        Image.fromarray(sheet).save(REFERENCE)
    assert REFERENCE.exists(), (
        f"{REFERENCE} is missing: run PADLAB_REGEN_REFERENCE=1 "
        "pytest tests/face/test_sheet.py and look at the image"
    )
    ref = np.asarray(Image.open(REFERENCE).convert("RGB")).astype(float)
    assert ref.shape == sheet.shape
    rms = float(np.sqrt(np.mean((ref - sheet.astype(float)) ** 2)))
    assert rms < TOLERANCE, f"contact sheet differs from the reference: RMS {rms:.2f}"
