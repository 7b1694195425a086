"""Sampling a distance field on a grid and meshing it (marching cubes + smoothing)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import numpy.typing as npt
from scipy import sparse
from skimage.measure import marching_cubes

Field = Callable[[np.ndarray], np.ndarray]


def sample_grid(
    field: Field,
    lo: npt.ArrayLike,
    hi: npt.ArrayLike,
    spacing: float,
    *,
    align_y: float | None = None,
    block: int = 8,
) -> tuple[np.ndarray, np.ndarray]:
    """Sample ``field`` on a regular grid covering [lo, hi]; returns (values, origin).

    ``align_y`` puts a sample plane exactly at that height (the mouth line, so the
    thin mouth slit always separates the lips). Blocks whose centre is farther from
    the surface than their half-diagonal (with margin) are filled without evaluating
    every sample, which is exact for the sign and keeps generation fast.
    """
    lo = np.asarray(lo, dtype=np.float64)
    hi = np.asarray(hi, dtype=np.float64)
    if align_y is not None:
        k = np.ceil((align_y - lo[1]) / spacing)
        lo[1] = align_y - k * spacing
    shape = np.ceil((hi - lo) / spacing).astype(int) + 1
    values = np.empty(tuple(shape), dtype=np.float32)
    nb = [int(np.ceil(n / block)) for n in shape]
    # coarse pass: one value per block centre decides which blocks need every sample
    bc = [
        lo[a] + spacing * (np.arange(nb[a]) * block + 0.5 * (min(block, shape[a]) - 1))
        for a in range(3)
    ]
    centres = np.stack(np.meshgrid(*bc, indexing="ij"), -1).reshape(-1, 3).astype(np.float32)
    dc = field(centres).reshape(nb)
    half_diag = 0.5 * np.sqrt(3.0) * block * spacing
    active = np.abs(dc) <= 1.5 * half_diag + 0.3
    # far blocks take their centre's value (its sign is right, its size irrelevant)
    values[...] = np.repeat(np.repeat(np.repeat(dc, block, 0), block, 1), block, 2)[
        : shape[0], : shape[1], : shape[2]
    ]
    blocks = np.argwhere(active)
    offs = np.stack(np.meshgrid(*(np.arange(block),) * 3, indexing="ij"), -1).reshape(-1, 3)
    idx = (blocks[:, None, :] * block + offs[None, :, :]).reshape(-1, 3)
    idx = idx[(idx < shape).all(axis=1)]
    pts = lo + spacing * idx
    out = np.empty(len(pts), dtype=np.float32)
    chunk = 400_000
    for s0 in range(0, len(pts), chunk):
        out[s0 : s0 + chunk] = field(pts[s0 : s0 + chunk].astype(np.float32))
    values[idx[:, 0], idx[:, 1], idx[:, 2]] = out
    return values, lo


def mesh_grid(
    values: np.ndarray, origin: np.ndarray, spacing: float
) -> tuple[np.ndarray, np.ndarray]:
    """Marching cubes at level 0; returns (vertices (n, 3) float64, faces (m, 3) int32)."""
    verts, faces, _, _ = marching_cubes(
        values, level=0.0, spacing=(spacing,) * 3, allow_degenerate=False, method="lewiner"
    )
    verts = verts.astype(np.float64) + origin
    # skimage winds the triangles counter-clockwise seen from the side of higher
    # values, i.e. from outside a field that is negative inside: OpenGL's front faces
    return verts, faces.astype(np.int32)


def largest_component(verts: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Drop floating fragments: keep the connected component with most faces."""
    n = len(verts)
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]]])
    adj = sparse.coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(n, n))
    ncomp, labels = sparse.csgraph.connected_components(adj, directed=False)
    if ncomp == 1:
        return verts, faces
    counts = np.bincount(labels[faces[:, 0]], minlength=ncomp)
    keep = labels == np.argmax(counts)
    remap = -np.ones(n, dtype=np.int64)
    remap[keep] = np.arange(int(keep.sum()))
    faces = remap[faces]
    faces = faces[(faces >= 0).all(axis=1)].astype(np.int32)
    return verts[keep], faces


def laplacian(n: int, faces: np.ndarray) -> sparse.csr_matrix:
    """Uniform (umbrella) averaging operator: row i averages i's neighbours."""
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    e = np.concatenate([e, e[:, ::-1]])
    a = sparse.coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(n, n)).tocsr()
    a.data[:] = 1.0
    deg = np.asarray(a.sum(axis=1)).ravel()
    return sparse.diags(1.0 / np.maximum(deg, 1.0)) @ a


def taubin(
    verts: np.ndarray, faces: np.ndarray, iterations: int = 6, lam: float = 0.5, mu: float = -0.53
) -> np.ndarray:
    """Taubin smoothing (shrink-free): removes marching-cubes terracing."""
    avg = laplacian(len(verts), faces)
    v = verts.copy()
    for _ in range(iterations):
        v = v + lam * (avg @ v - v)
        v = v + mu * (avg @ v - v)
    return v


def project_to_surface(
    field: Field, verts: np.ndarray, steps: int = 2, h: float = 1e-3
) -> np.ndarray:
    """Move vertices onto the zero level set along the field gradient (Newton steps)."""
    v = verts.copy()
    for _ in range(steps):
        d = field(v.astype(np.float32)).astype(np.float64)
        g = gradient(field, v, h)
        v = v - d[:, None] * g
    return v


def gradient(field: Field, p: np.ndarray, h: float = 1e-3) -> np.ndarray:
    """Unit gradient of the field by central differences."""
    g = np.empty_like(p)
    for a in range(3):
        dp = np.zeros(3)
        dp[a] = h
        g[:, a] = (
            field((p + dp).astype(np.float32)).astype(np.float64)
            - field((p - dp).astype(np.float32)).astype(np.float64)
        ) / (2 * h)
    norm = np.linalg.norm(g, axis=1, keepdims=True)
    return g / np.maximum(norm, 1e-12)


def vertex_normals(verts: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Area-weighted vertex normals of a triangle mesh (unit length)."""
    tri = verts[faces]
    fn = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    n = np.zeros_like(verts)
    for k in range(3):
        np.add.at(n, faces[:, k], fn)
    norm = np.linalg.norm(n, axis=1, keepdims=True)
    return n / np.maximum(norm, 1e-12)
