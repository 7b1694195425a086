"""The face mesh: the head surface plus eyes, lids, teeth and tongue, cached on disk.

Generation is deterministic: the same geometry parameters give the same arrays
(bit for bit) on the same platform. The result is cached in ``cache/`` under
the project root (git-ignored), keyed by a hash of the geometry block and
:data:`GENERATOR_VERSION`; bump the version whenever the generator changes.
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType

import numpy as np

from experiment.face import surface as SF
from experiment.face.head import HeadField, Landmarks, landmarks, lip_contours
from experiment.face.params import FaceParams, Geometry
from experiment.face.parts import LidShape, Part, dental_arch, ellipsoid_mesh, eyeball, eyelid
from experiment.files.paths import project_root

GENERATOR_VERSION = "face-mesh-6"


def generator_fingerprint() -> str:
    """The version plus a hash of the generator's source.

    A code change then never reuses a stale cache file.
    """
    import hashlib

    here = Path(__file__).resolve().parent
    h = hashlib.sha256(GENERATOR_VERSION.encode())
    for name in ("sdf.py", "head.py", "parts.py", "surface.py", "mesh.py"):
        h.update((here / name).read_bytes())
    return h.hexdigest()[:12]


#: Material ids (the ``material`` attribute).
SKIN, EYE, LID, TEETH, TONGUE = 0, 1, 2, 3, 4

#: Parts in vertex order: (name, material).
PARTS: tuple[tuple[str, int], ...] = (
    ("head", SKIN),
    ("eye_l", EYE),
    ("eye_r", EYE),
    ("lid_upper_l", LID),
    ("lid_lower_l", LID),
    ("lid_upper_r", LID),
    ("lid_lower_r", LID),
    ("teeth_upper", TEETH),
    ("teeth_lower", TEETH),
    ("tongue", TONGUE),
)


#: At the slit's ends, inside the lip corners: the share of the mouth's inside paint they
#: lose, and the least ambient occlusion they keep.
CORNER_PAINT = 0.75
CORNER_AO = 0.55

#: The array fields of :class:`FaceMesh` (also the cache file's entries).
_ARRAYS = ("positions", "normals", "material", "masks", "aux", "faces")


@dataclass(frozen=True)
class FaceMesh:
    """Neutral-face arrays. ``masks`` = (hair, lip, interior, ambient occlusion)."""

    positions: np.ndarray  # (n, 3) float32, cm
    normals: np.ndarray  # (n, 3) float32, unit
    material: np.ndarray  # (n,) uint8
    masks: np.ndarray  # (n, 4) float32 in [0, 1]
    aux: np.ndarray  # (n, 3) float32, per-part data for the shaders
    faces: np.ndarray  # (m, 3) uint32
    part_ranges: dict[str, tuple[int, int]]  # name -> (first vertex, count)
    lid_shape: LidShape
    landmarks: Landmarks
    key: str

    def __post_init__(self) -> None:
        for name in _ARRAYS:
            getattr(self, name).setflags(write=False)
        object.__setattr__(self, "part_ranges", MappingProxyType(dict(self.part_ranges)))

    def part(self, name: str) -> slice:
        start, count = self.part_ranges[name]
        return slice(start, start + count)


def cache_dir() -> Path:
    """``$PADLAB_CACHE`` if set, else ``<project>/cache`` (git-ignored)."""
    env = os.environ.get("PADLAB_CACHE")
    return Path(env) if env else project_root() / "cache"


def _bounds(g: Geometry) -> tuple[np.ndarray, np.ndarray]:
    """The grid's box (cm): the whole head with its hair (up to about 0.9 cm of it per unit
    of ``hair_volume`` on the crown; Chloe's 1.4 crossed the old top plane at 13.2 cm)."""
    t = 0.9 * g.hair_volume
    lo = np.array([-8.6 * g.width - 0.8 - t, -20.2, -11.8 * g.depth - 1.0 - t])
    hi = np.array([8.6 * g.width + 0.8 + t, 11.8 * g.height + 1.6 + t, 13.2 * g.depth + 1.4])
    return lo, hi


def ambient_occlusion(
    field: HeadField,
    p: np.ndarray,
    n: np.ndarray,
    step: float = 0.32,
    count: int = 5,
    strength: float = 1.1,
) -> np.ndarray:
    """Distance-field ambient occlusion (1 = open, 0 = fully occluded).

    The smooth unions make the field grow slower than the true distance where wide
    blends overlap (a flat cheek would read as occluded); the distances are divided by
    the field's own slope just off the surface, so only real concavities darken.
    """
    occ = np.zeros(len(p))
    e = 0.1 * step
    slope = field((p + e * n).astype(np.float32)).astype(np.float64) / e
    slope = np.clip(slope, 0.5, 1.0)
    for i in range(1, count + 1):
        h = step * i
        d = field((p + h * n).astype(np.float32)).astype(np.float64) / slope
        occ += np.maximum(h - d, 0.0) / (2.0 ** (i - 1))
    return np.clip(1.0 - strength * occ / step / 2.0, 0.0, 1.0)


#: Vertex pairs closer than this to each other's mirror image (cm) after the projection
#: onto the field are made exact mirror images (moving each by at most 1 um): float32
#: rounding of the field parts them by less than 1e-6 cm, and next to the hair's own
#: asymmetric detail, which smoothing carries a few rings into its mirrored neighbours,
#: the difference fades through this range (783 of the default face's 11 434 paired
#: vertices at 3 mm, 2026-12-22) to the millimetres of the hair itself (1e-4 left one
#: pair on Chloe's jaw beside her long hair 1.25 um apart once the jaw angle was tapered).
_SYMMETRIC_TOL = 2e-4
#: Vertices within this distance (cm) of the surface after one Newton step take a second.
_SECOND_STEP = 0.1
#: How far the eye opening's wall normals turn out from the eye centre (0-1): all the
#: way, the wall read as a pale ring round each eye in the front view; not at all, as a
#: dark brown crescent over the inner corner in the three-quarter view (2026-12-22).
WALL_TURN = 0.6
#: How far a lid's outer normals turn towards the skin's (0-1), within LID_REACH cm of
#: the skin, from 2 mm above the margin on.
LID_INTO_SKIN = 0.8
LID_REACH = 0.45
#: How far the inside of a nostril is painted as an inside (0-1, as the mouth's).
NOSTRIL_SHADE = 0.85


def _head_surface(field: HeadField, spacing: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The head's surface: an exact mirror image left to right wherever the field is.

    The field is sampled on the nodes x >= 0 of a grid with a plane on x = 0, and at their
    mirror images; the face (all but the hair's parting, waver, locks and tufts) is meshed
    once and reflected, the rest has its own triangles (:func:`surface.mirrored_mesh`).
    """
    lo, hi = _bounds(field.g)
    lo[0] = 0.0
    flip = np.array([-1.0, 1.0, 1.0], dtype=np.float32)

    def mirrored(p: np.ndarray) -> np.ndarray:
        return field(p * flip)

    right, origin = SF.sample_grid(field, lo, hi, spacing, align_y=field.lm.mouth_y)
    left, _ = SF.sample_grid(mirrored, lo, hi, spacing, align_y=field.lm.mouth_y)
    v, f, mirror = SF.mirrored_mesh(right, left, origin, spacing)
    v, f, mirror = SF.largest_mirrored_component(v, f, mirror)
    v = SF.taubin(v, f, iterations=4)
    v = SF.project_to_surface(field, v, steps=1)
    # a second step where the first one nearly got there (the mouth slit's faces: one
    # step left a lower-lip point 0.5 mm inside the lip, 2026-12-22); not on the long
    # hair's ragged ends, which the grid does not resolve and a second step folds
    near = np.abs(field(v.astype(np.float32))) < _SECOND_STEP
    v[near] = SF.project_to_surface(field, v[near], steps=1)
    r = np.array([-1.0, 1.0, 1.0])
    ok = mirror >= 0
    pairs = np.zeros(len(v), dtype=bool)
    pairs[ok] = np.linalg.norm(v[ok] - v[mirror[ok]] * r, axis=1) < _SYMMETRIC_TOL
    v = SF.symmetrise(v, mirror, pairs)
    n = SF.symmetrise(SF.gradient(field, v), mirror, pairs)
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    return v, f, n


def eye_wall(field: HeadField, v: np.ndarray) -> np.ndarray:
    """How much each vertex belongs to the eye opening's own wall (0-1).

    The opening is cut out to 0.5-1.1 cm past the lids' outer radius, where the face
    lies; the cut leaves a wall between the skin's edge and the lids, inside what the
    face was before the cut. An angled view sees it above the inner corner and at the
    outer one.
    """
    from experiment.face.sdf import smoothstep

    lm = field.lm
    q = v.astype(np.float64).copy()
    q[:, 0] = np.abs(q[:, 0])
    dist = np.linalg.norm(q - lm.eye_left, axis=1)
    near = np.flatnonzero(dist < lm.lid_outer + 1.8)
    w = np.zeros(len(v))
    depth = -field.parts(v[near].astype(np.float32))["solid"].astype(np.float64)
    w[near] = smoothstep(0.0, 0.06, depth) * smoothstep(
        lm.lid_outer + 1.8, lm.lid_outer + 1.3, dist[near]
    )
    return w


def _turn_eye_walls(field: HeadField, v: np.ndarray, n: np.ndarray, wall: np.ndarray) -> np.ndarray:
    """Normals of the opening's wall turned out from the eye centre, by its weight.

    Facing the eyeball, the wall was lit only by the fill: a dark brown crescent over
    the inner corner and a patch at the outer one in the three-quarter view (chloe,
    RGB 86, 47, 38 beside 200, 150, 128, 2026-12-22). Turned out like the lids below
    it, it reads as the lid's skin folding in, not as a hole.
    """
    w = WALL_TURN * wall[:, None]
    lm = field.lm
    centre = np.where(v[:, :1] < 0.0, lm.eye_right, lm.eye_left)
    out = v - centre
    out /= np.maximum(np.linalg.norm(out, axis=1, keepdims=True), 1e-6)
    m = n * (1.0 - w) + out * w
    return m / np.maximum(np.linalg.norm(m, axis=1, keepdims=True), 1e-6)


def _lid_normals_into_skin(
    part: Part, n: np.ndarray, skin_v: np.ndarray, skin_n: np.ndarray
) -> np.ndarray:
    """A lid's outer normals turned towards the skin's where the lid meets it.

    The shell is a sphere round the eyeball, so the lower lid's band curves under, away
    from the key light, and read as a darker, redder ring (chloe, three-quarter: RGB 200,
    147, 123 on the lid beside 219, 182, 160 on the skin below it, 2026-12-22): goggles.
    """
    from scipy.spatial import cKDTree

    from experiment.face.sdf import smoothstep

    d, j = cKDTree(skin_v).query(part.verts)
    w = LID_INTO_SKIN * smoothstep(0.05, 0.2, part.aux[:, 0]) * smoothstep(LID_REACH, 0.1, d)
    m = n * (1.0 - w[:, None]) + skin_n[j] * w[:, None]
    return m / np.maximum(np.linalg.norm(m, axis=1, keepdims=True), 1e-6)


def _head_masks(field: HeadField, v: np.ndarray, n: np.ndarray, wall: np.ndarray) -> np.ndarray:
    from experiment.face.sdf import smoothstep

    parts = field.parts(v.astype(np.float32))
    hair = np.zeros(len(v))
    hair_d, cover = parts["hair"], parts["hair_cover"]
    if hair_d is not None and cover is not None:
        # hair where the point is in the hair's cover and the hair is the outer surface
        outer = smoothstep(0.35, 0.02, hair_d - parts["solid"])
        hair = cover * outer
    up, lo = lip_contours(v[:, 0], field.lm, field.g)
    y = v[:, 1]
    front = smoothstep(field.lm.lip_front_z - 1.6, field.lm.lip_front_z - 1.1, v[:, 2])
    lip = smoothstep(0.03, -0.03, y - up) * smoothstep(-0.03, 0.03, y - lo) * front * (1.0 - hair)
    interior = smoothstep(-0.05, -0.45, parts["before_mouth"])
    # only the mouth has an inside: elsewhere a vertex below the surface is a coarse
    # grid's error (the parting's narrow groove at 6 mm), not a cavity to paint dark red
    lm = field.lm
    mouth = np.array([0.0, lm.mouth_y - 0.2, lm.lip_front_z - 2.75])
    interior = interior * smoothstep(5.0, 3.5, np.linalg.norm(v - mouth, axis=1))
    ao = ambient_occlusion(field, v, n)
    # the skin's edge where it tucks under the lids is a fold, not a cavity: no black seam
    q = v.copy()
    q[:, 0] = np.abs(q[:, 0])
    near_eye = smoothstep(
        field.lm.lid_outer + 0.7,
        field.lm.lid_outer + 0.2,
        np.linalg.norm(q - field.lm.eye_left, axis=1),
    )
    ao = np.maximum(ao, 0.8 * np.maximum(near_eye, wall))
    # the slit's ends inside the lip corners: their narrow crevice is dark at rest (little
    # occlusion, the mouth's inside paint), and an open mouth stretched its few vertices
    # into a dark star at each corner; they are lip in a soft shade
    mw = lm.mouth_half_width
    ax = np.abs(v[:, 0])
    corner = (
        smoothstep(mw - 0.7, mw - 0.15, ax)
        * (1.0 - smoothstep(mw + 0.05, mw + 0.4, ax))
        * (1.0 - smoothstep(0.15, 0.45, np.abs(v[:, 1] - lm.mouth_y)))
    )
    interior = interior * (1.0 - CORNER_PAINT * corner)
    ao = np.maximum(ao, CORNER_AO * corner)
    # the nostrils are dark openings, painted as an inside like the mouth's: the cut is
    # too shallow to be dark by itself, and the skin beyond it (the lip below, the
    # septum's sides) showed through as pale facets; the paint fades in from 2.5 mm
    # outside the cut (over 1.6 mm the 3 mm grid drew its edge as a jagged pale rim)
    interior = np.maximum(interior, NOSTRIL_SHADE * smoothstep(0.25, -0.1, parts["nostril"]))
    return np.stack([hair, lip, interior, ao], -1)


def generate(params: FaceParams, spacing_mm: float | None = None) -> FaceMesh:
    """Build the mesh from scratch (seconds at 1.5 mm); see :func:`load_mesh` for the cache."""
    g = params.geometry
    spacing = (spacing_mm or g.spacing_mm) / 10.0
    lm = landmarks(g)
    field = HeadField(g, lm)
    hv, hf, hn = _head_surface(field, spacing)
    wall = eye_wall(field, hv)  # (the opening's wall: its normals and its occlusion)
    hn = _turn_eye_walls(field, hv, hn, wall)
    masks_head = _head_masks(field, hv, hn, wall)

    shape = LidShape()
    coarse = spacing > 0.25
    eye_res = dict(rings=24, segments=32) if coarse else {}
    lid_res = dict(cols=28, rows_surface=8) if coarse else {}
    parts: list[tuple[str, Part]] = [
        ("eye_l", eyeball(lm.eye_left, lm.eye_radius, **eye_res)),
        ("eye_r", eyeball(lm.eye_right, lm.eye_radius, **eye_res)),
    ]
    for side, centre, lat in (("l", lm.eye_left, 1.0), ("r", lm.eye_right, -1.0)):
        for upper in (True, False):
            name = f"lid_{'upper' if upper else 'lower'}_{side}"
            parts.append(
                (
                    name,
                    eyelid(
                        centre,
                        lm.lid_inner,
                        lm.lid_outer,
                        shape,
                        upper=upper,
                        lateral_sign=lat,
                        **lid_res,
                    ),
                )
            )
    # the right eye mirrors the left: azimuth is measured towards each ear
    front = lm.lip_front_z - 0.62
    my = lm.mouth_y
    # the arches are wider than the mouth slit and run back to the molars inside the
    # cheeks, so no end of a band ever shows and the far side of an open mouth seen in
    # three-quarter view shows the far canine and premolars, not the cheek's inside;
    # the upper incisors end just above the mouth line (hidden in the closed slit)
    hw = 2.9 * g.mouth_width
    parts.append(
        (
            "teeth_upper",
            dental_arch(front, my + 0.95, my + 0.02, half_width=hw, depth=2.3, upper=True),
        )
    )
    parts.append(
        (
            "teeth_lower",
            dental_arch(
                front - 0.14, my - 0.08, my - 1.0, half_width=hw - 0.15, depth=2.45, upper=False
            ),
        )
    )
    parts.append(
        (
            "tongue",
            ellipsoid_mesh((0.0, my - 0.78, front - 1.55), (1.55 * g.mouth_width, 0.42, 1.45)),
        )
    )

    positions = [hv]
    normals = [hn]
    material = [np.full(len(hv), SKIN, np.uint8)]
    masks = [masks_head]
    aux = [np.zeros_like(hv)]
    faces = [hf]
    ranges = {"head": (0, len(hv))}
    offset = len(hv)
    mat_of = dict(PARTS)
    for name, part in parts:
        pn = SF.vertex_normals(part.verts, part.faces)
        if name.startswith("eye_"):
            pn = part.aux.copy()
        if name.startswith("lid_"):
            pn = _lid_normals_into_skin(part, pn, hv, hn)
        positions.append(part.verts)
        normals.append(pn)
        material.append(np.full(len(part.verts), mat_of[name], np.uint8))
        ao = ambient_occlusion(field, part.verts, pn, step=0.2, strength=0.8)
        if name.startswith("lid_"):
            # the outer lid slides under the skin: where it peeks out between the skin's
            # edge and the margin it must look like the skin it joins, not a dark crevice
            ao = np.maximum(ao, 0.85 * np.clip(part.aux[:, 0] / 0.15, 0.0, 1.0))
        m = np.zeros((len(part.verts), 4))
        m[:, 3] = ao
        masks.append(m)
        aux.append(part.aux)
        faces.append(part.faces + offset)
        ranges[name] = (offset, len(part.verts))
        offset += len(part.verts)
    return FaceMesh(
        positions=np.concatenate(positions).astype(np.float32),
        normals=np.concatenate(normals).astype(np.float32),
        material=np.concatenate(material),
        masks=np.concatenate(masks).astype(np.float32),
        aux=np.concatenate(aux).astype(np.float32),
        faces=np.concatenate(faces).astype(np.uint32),
        part_ranges=ranges,
        lid_shape=shape,
        landmarks=lm,
        key=mesh_key(params, spacing_mm),
    )


def mesh_key(params: FaceParams, spacing_mm: float | None) -> str:
    """Cache key: geometry parameters, generator fingerprint and any resolution override."""
    key = params.geometry_key(generator_fingerprint())
    return key + (f"-{spacing_mm:g}mm" if spacing_mm else "")


def load_mesh(
    params: FaceParams, spacing_mm: float | None = None, *, cache: bool = True
) -> FaceMesh:
    """The mesh for ``params``, from the cache when it is there (else generated and stored)."""
    key = mesh_key(params, spacing_mm)
    path = cache_dir() / f"face-{key}.npz"
    if cache and path.exists():
        try:
            with np.load(path) as z:
                arrays = {k: z[k] for k in _ARRAYS}
                names = [str(s) for s in z["part_names"]]
                pairs = zip(names, z["part_ranges"], strict=True)
                ranges = {n: (int(a), int(b)) for n, (a, b) in pairs}
            g = params.geometry
            return FaceMesh(
                **arrays, part_ranges=ranges, lid_shape=LidShape(), landmarks=landmarks(g), key=key
            )
        except (OSError, KeyError, ValueError):
            pass  # a damaged cache file is regenerated below
    mesh = generate(params, spacing_mm)
    if cache:
        _store(path, mesh)
    return mesh


def _store(path: Path, mesh: FaceMesh) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    names = list(mesh.part_ranges)
    # write to a temporary file and rename, so a concurrent reader never sees half a file
    fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".npz.tmp")
    os.close(fd)
    try:
        with open(tmp, "wb") as fh:
            np.savez(
                fh,
                **{k: getattr(mesh, k) for k in _ARRAYS},
                part_names=np.array(names),
                part_ranges=np.array([mesh.part_ranges[n] for n in names]),
            )
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
