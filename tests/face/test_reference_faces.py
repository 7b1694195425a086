"""Reference images per face and view: the contact sheet of every shipped appearance,
front and three-quarter, against its stored image (RMS), regenerated only on request.

Regenerate after an intended change of the look with
``PADLAB_REGEN_REFERENCE=1 pytest tests/face/test_reference_faces.py`` (or ``pytest
tests/face --regen-reference``) and look at the new images before committing them.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from face_helpers import COARSE_MM
from PIL import Image

from experiment.face.sheet import contact_sheet

REFERENCE = Path(__file__).parent / "reference"
#: RMS difference (0-255 scale) tolerated: Mesa/LLVM versions round a few edge pixels
#: differently (the same tolerance as test_sheet.py).
TOLERANCE = 4.0
TILE = 48


@pytest.fixture(scope="module")
def faces() -> dict:
    return {}  # filled lazily: one coarse face per appearance


@pytest.mark.parametrize("view", ["front", "three-quarter"])
@pytest.mark.parametrize("name", ["default", "ben", "chloe", "dara"])
def test_face_sheet_matches_its_reference(gl_ctx, faces, regen_reference, name, view):
    from experiment.face import load_face

    if name not in faces:
        faces[name] = load_face(name, resolution_mm=COARSE_MM)
    sheet = contact_sheet(faces[name], tile=TILE, view=view, ctx=gl_ctx, samples=0)
    path = REFERENCE / f"sheet_{name}_{view}_{TILE}.png"
    if regen_reference:
        path.parent.mkdir(parents=True, exist_ok=True)
        Image.fromarray(sheet).save(path)
    assert path.exists(), (
        f"{path} is missing: run PADLAB_REGEN_REFERENCE=1 "
        "pytest tests/face/test_reference_faces.py and look at the images"
    )
    ref = np.asarray(Image.open(path).convert("RGB")).astype(float)
    assert ref.shape == sheet.shape
    rms = float(np.sqrt(np.mean((ref - sheet.astype(float)) ** 2)))
    assert rms < TOLERANCE, f"{name} {view} differs from its reference: RMS {rms:.2f}"
