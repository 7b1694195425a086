"""Geometric checks of a deformed face: folds, tearing, lids cutting into the eyeballs.

Used by the tests over every emotion, every pair at C = 2/3 and every profile's
cube corners; each returns the offending elements so a failure can say where.

* **Folds** (self-intersection of the skin): a head triangle that faces the viewer
  and has a clear area in the front view at rest but is flipped after the
  deformation: the skin has folded over itself there (a ghost brow, lips through
  each other). Counted in the front and in the three-quarter view.
* **Tearing**: an edge of the skin stretched past ``TEAR_STRETCH`` times its rest
  length (the mesh is one closed surface, so a tear shows as an extreme stretch),
  outside the lips and the mouth, which open.
* **Lids in the eyeball**: a lid vertex closer to its eye centre than the eyeball
  radius.
"""

from __future__ import annotations

import numpy as np

from experiment.face import camera

#: An edge longer than this multiple of its rest length counts as torn.
TEAR_STRETCH = 2.5

#: Rest triangles smaller than this (cm^2, in the view plane) are not judged for folds.
MIN_AREA = 1e-4


def _projected(points: np.ndarray, view: str) -> np.ndarray:
    m = camera.projection(1.0) @ camera.view_matrix(view)
    h = np.c_[points, np.ones(len(points))] @ m.T
    return h[:, :2] / h[:, 3:4]


def _signed_areas(xy: np.ndarray, faces: np.ndarray) -> np.ndarray:
    a, b, c = xy[faces[:, 0]], xy[faces[:, 1]], xy[faces[:, 2]]
    return 0.5 * (
        (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
    )


def head_faces(mesh) -> np.ndarray:
    """The skin's triangles (vertex indices)."""
    sl = mesh.part("head")
    f = mesh.faces
    return f[(f[:, 0] >= sl.start) & (f[:, 0] < sl.stop)]


def _judged(mesh, faces: np.ndarray, view: str) -> np.ndarray:
    """Skin triangles that clearly face the camera at rest, outside the lips and mouth.

    Only those can show a fold as a flip in the view: a triangle seen edge-on may
    turn away legitimately, and the lips roll when the mouth opens.
    """
    p = mesh.positions.astype(np.float64)
    n = np.cross(p[faces[:, 1]] - p[faces[:, 0]], p[faces[:, 2]] - p[faces[:, 0]])
    area = 0.5 * np.linalg.norm(n, axis=1)
    towards = np.linalg.inv(camera.view_matrix(view))[:3, 2]  # camera +z in face space
    facing = (n @ towards) / np.maximum(2.0 * area, 1e-12)
    masks = mesh.masks[faces].max(axis=1)  # hair, lip, interior, occlusion
    return (facing > 0.5) & (area > MIN_AREA) & (masks[:, 1] < 0.05) & (masks[:, 2] < 0.05)


def folded(mesh, positions: np.ndarray, view: str = "front") -> np.ndarray:
    """Indices (into ``head_faces``) of the skin triangles the deformation flips in ``view``."""
    faces = head_faces(mesh)
    rest = _signed_areas(_projected(mesh.positions.astype(np.float64), view), faces)
    now = _signed_areas(_projected(np.asarray(positions, np.float64), view), faces)
    return np.flatnonzero(_judged(mesh, faces, view) & (np.sign(rest) != np.sign(now)))


def torn(mesh, positions: np.ndarray) -> np.ndarray:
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


def lids_in_eyeballs(mesh, positions: np.ndarray) -> np.ndarray:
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
