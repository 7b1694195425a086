"""Geometric checks of a deformed face: folds, tearing, lids cutting into the eyeballs.

Used by the tests over every emotion, every pair at C = 2/3 and every profile's
cube corners; each returns the offending elements so a failure can say where.

* **Folds** (self-intersection of the skin): a skin triangle turned inside out by
  the deformation (its normal more than 90 degrees from the rest normal): the skin
  has folded over itself there (a ghost brow, lips through each other).
* **Tearing**: an edge of the skin stretched past ``TEAR_STRETCH`` times its rest
  length (the mesh is one closed surface, so a tear shows as an extreme stretch),
  outside the lips and the mouth, which open.
* **Lids in the eyeball**: a lid vertex closer to its eye centre than the eyeball
  radius.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from experiment.face.mesh import FaceMesh

#: An edge longer than this multiple of its rest length counts as torn.
TEAR_STRETCH = 2.5

#: Rest triangles smaller than this (cm^2, in the view plane) are not judged for folds.
MIN_AREA = 1e-4


def head_faces(mesh: FaceMesh) -> np.ndarray:
    """The skin's triangles (vertex indices)."""
    sl = mesh.part("head")
    f = mesh.faces
    return f[(f[:, 0] >= sl.start) & (f[:, 0] < sl.stop)]


def folded(mesh: FaceMesh, positions: np.ndarray) -> np.ndarray:
    """Indices (into ``head_faces``) of the skin triangles the deformation turns over.

    A fold (the skin passing through itself, a ghost brow, a lip through the other)
    turns the triangles in it inside out: their normal ends up more than 90 degrees
    from the rest normal. The lips and the mouth interior are left out (they roll
    and open), and so are slivers under ``MIN_AREA``.
    """
    faces = head_faces(mesh)
    p0 = mesh.positions.astype(np.float64)
    p1 = np.asarray(positions, np.float64)
    n0 = np.cross(p0[faces[:, 1]] - p0[faces[:, 0]], p0[faces[:, 2]] - p0[faces[:, 0]])
    n1 = np.cross(p1[faces[:, 1]] - p1[faces[:, 0]], p1[faces[:, 2]] - p1[faces[:, 0]])
    masks = mesh.masks[faces].max(axis=1)  # hair, lip, interior, occlusion
    judged = (
        (0.5 * np.linalg.norm(n0, axis=1) > MIN_AREA) & (masks[:, 1] < 0.05) & (masks[:, 2] < 0.05)
    )
    return np.flatnonzero(judged & (np.einsum("ij,ij->i", n0, n1) < 0.0))


def torn(mesh: FaceMesh, positions: np.ndarray) -> np.ndarray:
    """Skin edges (pairs of vertex indices) stretched past ``TEAR_STRETCH`` x rest length.

    The lips, the mouth interior and the commissures (within 0.4 cm of the mouth line up
    to 0.4 cm past the corners) are left out: the mouth opens there.
    """
    faces = head_faces(mesh)
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    lm = mesh.landmarks
    p = mesh.positions
    mouth = (np.abs(p[:, 1] - lm.mouth_y) < 0.4) & (np.abs(p[:, 0]) < lm.mouth_half_width + 0.4)
    skip = mouth | (mesh.masks[:, 1] > 0.05) | (mesh.masks[:, 2] > 0.05)
    e = e[~(skip[e[:, 0]] | skip[e[:, 1]])]
    p0 = mesh.positions.astype(np.float64)
    p1 = np.asarray(positions, np.float64)
    l0 = np.linalg.norm(p0[e[:, 0]] - p0[e[:, 1]], axis=1)
    l1 = np.linalg.norm(p1[e[:, 0]] - p1[e[:, 1]], axis=1)
    return e[l1 > TEAR_STRETCH * np.maximum(l0, 1e-6)]


def lids_in_eyeballs(mesh: FaceMesh, positions: np.ndarray) -> np.ndarray:
    """Lid vertices (indices) inside their eyeball sphere."""
    lm = mesh.landmarks
    out = []
    p = np.asarray(positions, np.float64)
    for side, centre in (("l", lm.eye_left), ("r", lm.eye_right)):
        for lid in ("upper", "lower"):
            sl = mesh.part(f"lid_{lid}_{side}")
            r = np.linalg.norm(p[sl] - centre, axis=1)
            out.append(np.arange(sl.start, sl.stop)[r < lm.eye_radius])
    return np.concatenate(out)
