"""Baking: each emotion's FAP table becomes one displacement field per vertex.

Because the deformation is a sum of per-FAP fields, ``FAP = sum_i C_i table_i``
moves the mesh by ``sum_i C_i E_i`` with ``E_i`` the displacement of table i
alone: the GPU only needs the eight numbers C per frame. Normals get the same
treatment (``dN_i``, renormalised in the shader), and so do the skin signals:
the wrinkle channels and the blush/pallor gains are linear in C before they
are clamped to [0, 1] on the GPU.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from experiment.face.expressions import ExpressionTable
from experiment.face.rig import Rig
from experiment.face.surface import vertex_normals
from experiment.vocabulary import EMOTIONS

#: Wrinkle channels, in the order of the shader's two vec4 uniforms.
WRINKLES: tuple[str, ...] = (
    "forehead_l",
    "forehead_r",
    "frown",
    "crow_l",
    "crow_r",
    "naso_l",
    "naso_r",
    "chin",
)


def _pos(values: dict[int, float], *ids: int) -> float:
    return sum(max(values.get(i, 0.0), 0.0) for i in ids)


def _neg(values: dict[int, float], *ids: int) -> float:
    return sum(max(-values.get(i, 0.0), 0.0) for i in ids)


def wrinkle_channels(values: dict[int, float]) -> np.ndarray:
    """The 8 wrinkle drives of one table (before clamping): FAP magnitudes over a full-depth value.

    Forehead lines follow the brow raise (FAPs 31-36, full at 700), frown lines the
    brow squeeze (37/38, full at 120) and the lowering of the inner brows (-31/-32,
    full at 240: AU4 at E gives both halves), crow's feet the cheek lift (41/42, full
    at 200), nasolabial folds the lip-corner raise (12/13 inner, 59/60 outer, 380),
    the chin the chin raiser (18, 150: AU17 as shipped stays light, no dimpling).
    """
    return np.array(
        [
            _pos(values, 31, 33, 35) / 700.0,
            _pos(values, 32, 34, 36) / 700.0,
            _pos(values, 37, 38) / 120.0 + _neg(values, 31, 32) / 240.0,
            _pos(values, 41) / 200.0,
            _pos(values, 42) / 200.0,
            (_pos(values, 12) + _pos(values, 59)) / 380.0,
            (_pos(values, 13) + _pos(values, 60)) / 380.0,
            _pos(values, 18) / 150.0,
        ]
    )


@dataclass(frozen=True)
class Baked:
    displacements: np.ndarray  # (8, n, 3) float32
    normal_deltas: np.ndarray  # (8, n, 3) float32
    wrinkles: np.ndarray  # (8, 8) float32: emotion x channel
    blush: np.ndarray  # (8,) float32
    pallor: np.ndarray  # (8,) float32


def bake(rig: Rig, tables: dict[str, ExpressionTable]) -> Baked:
    mesh = rig.mesh
    p0 = mesh.positions.astype(np.float64)
    faces = mesh.faces.astype(np.int64)
    n0 = mesh.normals.astype(np.float64)
    nf0 = vertex_normals(p0, faces)
    # orient the face-based normals like the smooth ones (thin parts may wind either way)
    flip = np.where(np.einsum("ij,ij->i", nf0, n0) < 0, -1.0, 1.0)[:, None]
    nf0 = nf0 * flip
    n = len(p0)
    disp = np.zeros((len(EMOTIONS), n, 3), np.float32)
    dnrm = np.zeros((len(EMOTIONS), n, 3), np.float32)
    wr = np.zeros((len(EMOTIONS), len(WRINKLES)), np.float32)
    blush = np.zeros(len(EMOTIONS), np.float32)
    pallor = np.zeros(len(EMOTIONS), np.float32)
    for i, emotion in enumerate(EMOTIONS):
        table = tables[emotion]
        p1 = rig.deform(table.values)
        e = (p1 - p0).astype(np.float32)
        disp[i] = e
        moved = np.flatnonzero(np.abs(e).max(axis=1) > 0)
        if len(moved):
            nf1 = vertex_normals(p0 + e.astype(np.float64), faces) * flip
            n1 = n0 + (nf1 - nf0)
            n1 /= np.maximum(np.linalg.norm(n1, axis=1, keepdims=True), 1e-12)
            d = (n1 - n0).astype(np.float32)
            # vertices that did not move keep their normal exactly
            still = np.ones(n, bool)
            still[moved] = False
            d[still] = 0.0
            dnrm[i] = d
        wr[i] = wrinkle_channels(table.values)
        blush[i] = table.blush
        pallor[i] = table.pallor
    for a in (disp, dnrm, wr, blush, pallor):
        a.setflags(write=False)
    return Baked(disp, dnrm, wr, blush, pallor)
