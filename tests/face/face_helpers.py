"""Small helpers shared by the face tests."""

from __future__ import annotations

import dataclasses

import numpy as np

from experiment.face import camera
from experiment.model.pad import EMOTIONS

#: Mesh spacing of the test face (mm): ~20k vertices, built in about a second.
COARSE_MM = 4.0


def c_of(**weights: float) -> np.ndarray:
    c = np.zeros(len(EMOTIONS))
    for name, w in weights.items():
        c[EMOTIONS.index(name)] = w
    return c


def project(points: np.ndarray, size: int, view: str = "front") -> np.ndarray:
    """Pixel (column, row from the top) of model-space points in a size x size render."""
    m = camera.projection(1.0) @ camera.view_matrix(view)
    h = np.c_[points, np.ones(len(points))] @ m.T
    ndc = h[:, :2] / h[:, 3:4]
    col = (ndc[:, 0] * 0.5 + 0.5) * size
    row = (1.0 - (ndc[:, 1] * 0.5 + 0.5)) * size
    return np.stack([col, row], -1)


def front_index(mesh, x: float, y: float) -> int:
    """Index (into the head part) of the head vertex nearest (x, y) on the front of the head."""
    head = mesh.positions[mesh.part("head")]
    return int(np.argmin(((head - np.array([x, y, 20.0])) * (1, 1, 0.02)) ** 2 @ np.ones(3)))


def front_point(mesh, x: float, y: float) -> np.ndarray:
    """The head vertex nearest (x, y) on the front of the head (model space)."""
    return mesh.positions[mesh.part("head")][front_index(mesh, x, y)]


def front_pixel(mesh, x: float, y: float, size: int) -> np.ndarray:
    """Pixel (column, row) of :func:`front_point` in a size x size front render."""
    return project(front_point(mesh, x, y)[None], size)[0]


def patch(img: np.ndarray, centre, radius: int = 2) -> np.ndarray:
    """The pixels of a square patch around ``centre`` (column, row) as (n, 3) floats."""
    c, r = (int(round(v)) for v in centre)
    return (
        img[r - radius : r + radius + 1, c - radius : c + radius + 1].reshape(-1, 3).astype(float)
    )


def margin_elevation(face, positions, part: str, max_az: float = 30.0) -> np.ndarray:
    """Elevation (deg) about the eye centre of a lid's margin, per azimuth (|az| < max_az).

    The margin is the lid's rows with surface distance 0 (the ends of the inner and outer
    surfaces and the half-round between them); per azimuth, the row that reaches furthest
    towards the other lid (lowest for an upper lid, highest for a lower one).
    """
    mesh = face.mesh
    sl = mesh.part(part)
    aux = mesh.aux[sl]
    centre = mesh.landmarks.eye_left if part.endswith("_l") else mesh.landmarks.eye_right
    sel = (np.abs(aux[:, 0]) < 1e-6) & (np.abs(aux[:, 1]) < max_az)
    d = positions[sl][sel].astype(np.float64) - centre
    el = np.degrees(np.arcsin(d[:, 1] / np.linalg.norm(d, axis=1)))
    az = np.round(aux[sel, 1], 3)
    pick = np.min if "upper" in part else np.max
    return np.array([pick(el[az == a]) for a in np.unique(az)])


def with_skin(face, **changes):
    """The face with some of its skin gains changed (``blush``, ``pallor``, ...)."""
    params = dataclasses.replace(face.params, skin=dataclasses.replace(face.params.skin, **changes))
    return dataclasses.replace(face, params=params)


def cheek_pixels(face, img: np.ndarray, size: int) -> np.ndarray:
    """Pixels (n, 3) around the centre of both cheeks (where the blush mask peaks)."""
    m = face.mesh
    lm = m.landmarks
    out = []
    for side in (1.0, -1.0):
        at = front_pixel(m, side * (lm.eye_left[0] + 0.4), lm.eye_left[1] - 2.6, size)
        out.append(patch(img, at, radius=2))
    return np.concatenate(out)
