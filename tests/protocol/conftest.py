"""Fixtures for the protocol tests: a private PADlab home and a protocol writer.

``home`` points ``PADLAB_HOME`` at a temporary folder holding a copy of the
shipped profiles and two minimal face files (``default`` and ``round``), so
that reference checks do not depend on what else is in the checkout.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
PROFILES = (
    "fast",
    "high_expressivity",
    "low_expressivity",
    "negative",
    "neutral",
    "positive",
    "slow",
)
FACE = "face:\n  name: {name}\n"


@pytest.fixture
def home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    root = tmp_path / "home"
    (root / "profiles").mkdir(parents=True)
    for name in PROFILES:
        shutil.copy(REPO / "profiles" / f"{name}.yaml", root / "profiles")
    faces = root / "stimuli" / "faces"
    faces.mkdir(parents=True)
    for name in ("default", "round"):
        (faces / f"{name}.yaml").write_text(FACE.format(name=name))
    monkeypatch.setenv("PADLAB_HOME", str(root))
    return root


@pytest.fixture
def write(tmp_path: Path, home: Path):
    """``write(text, name='p.yaml') -> Path``: a protocol file in a temporary folder."""
    folder = tmp_path / "protocols"
    folder.mkdir()

    def _write(text: str, name: str = "p.yaml") -> Path:
        path = folder / name
        path.write_text(text, encoding="utf-8")
        return path

    return _write
