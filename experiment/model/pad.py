"""The PAD cube: the eight corner emotions and their activations (Act).

``N_i = clamp(max(0, M . A_i) / |A_i|^2, 0, 1)`` for a point ``M`` in
``[-1, 1]^3`` (clamped first) and the corner vector ``A_i``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from experiment.files.checks import Checker
from experiment.files.paths import stimuli_dir
from experiment.files.yamlio import load_located
from experiment.vocabulary import AXES, EMOTIONS, NEGATIVE, POSITIVE

__all__ = [
    "AXES",
    "EMOTIONS",
    "NEGATIVE",
    "POSITIVE",
    "Corners",
    "activation",
    "default_corners_path",
    "load_corners",
    "looks_like",
    "validate_file",
]


@dataclass(frozen=True)
class Corners:
    """Corner vectors, one row per emotion in :data:`EMOTIONS` order (read-only)."""

    vectors: np.ndarray  # (8, 3) float64
    source: str = "built-in"

    def __post_init__(self) -> None:
        v = np.array(self.vectors, dtype=np.float64).reshape(8, 3)
        v.setflags(write=False)
        object.__setattr__(self, "vectors", v)

    @property
    def norms2(self) -> np.ndarray:
        """``|A_i|^2`` per emotion (8,)."""
        return (self.vectors**2).sum(axis=1)

    def valence(self, emotion: str) -> str:
        """``'positive'`` or ``'negative'`` by the sign of the corner's pleasure."""
        return "positive" if self.vectors[EMOTIONS.index(emotion), 0] > 0 else "negative"


def activation(m: np.ndarray, corners: Corners) -> np.ndarray:
    """Act for one point (3,) or many points (n, 3): values in [0, 1], shape (..., 8)."""
    m = np.clip(np.asarray(m, dtype=np.float64), -1.0, 1.0)
    # Dot product first, then divide: the sign of M.A is then exact for the
    # +-1 corners, so N is exactly 0 on the opposite half-space.
    return np.clip((m @ corners.vectors.T) / corners.norms2, 0.0, 1.0)


# -- the corner file -----------------------------------------------------------


def default_corners_path() -> Path:
    return stimuli_dir() / "pad_corners.yaml"


def looks_like(path: Path, data: Any) -> bool:
    """Validator detection: a YAML mapping whose ``emotions`` values are all 3-lists."""
    if not isinstance(data, dict) or set(data) != {"emotions"}:
        return False
    emo = data["emotions"]
    return isinstance(emo, dict) and all(isinstance(v, list) for v in emo.values())


def load_corners(path: str | Path | None = None) -> Corners:
    """Read and validate a corner table (default: ``stimuli/pad_corners.yaml``)."""
    path = Path(path) if path is not None else default_corners_path()
    data, loc = load_located(path)
    ck = Checker(loc)
    top = ck.mapping(data, ())
    vectors = np.zeros((8, 3))
    if top is not None:
        ck.keys(top, (), required=("emotions",))
        emo = ck.mapping(top.get("emotions", {}), ("emotions",)) or {}
        ck.keys(emo, ("emotions",), required=EMOTIONS)
        for name in EMOTIONS:
            vec = emo.get(name)
            if vec is None:
                continue
            items = ck.sequence(vec, ("emotions", name), min_len=3)
            if items is None:
                continue
            if len(items) != 3:
                ck.error(("emotions", name), f"expected 3 numbers (P, A, D), found {len(items)}")
                continue
            vals = [
                ck.number(x, ("emotions", name, i), low=-1, high=1) for i, x in enumerate(items)
            ]
            if None in vals:
                continue
            if not any(vals):
                ck.error(("emotions", name), "expected a non-zero vector, found [0, 0, 0]")
            vectors[EMOTIONS.index(name)] = vals
    ck.done()
    return Corners(vectors, source=str(path))


def validate_file(path: Path) -> None:
    load_corners(path)
