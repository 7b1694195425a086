"""The head as a signed distance function, built from a face's proportions.

Units are centimetres; +x is the face's own left (the viewer's right in a
front view), +y up, +z forward (out of the face). The eye line is y = 0.
The shape is a smooth union of anatomical masses (cranium, forehead, brow
ridge, cheekbones, midface, mandible, chin, nose, lips, ears, neck, hair),
minus the eye sockets, the mouth slit and the mouth cavity.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TypedDict

import numpy as np

from experiment.face import sdf as S
from experiment.face.params import Geometry
from experiment.face.parts import LidShape


@dataclass(frozen=True)
class Landmarks:
    """Anchor positions (cm) derived from the proportions; shared by mesh, eyes and rig."""

    eye_left: np.ndarray  # eyeball centre, face's left (+x)
    eye_right: np.ndarray
    eye_radius: float
    lid_inner: float  # lid shell inner radius
    lid_outer: float  # lid shell outer radius
    mouth_y: float  # mouth line (the grid has a sample plane here)
    mouth_half_width: float  # half the width of the mouth slit (corner x)
    lip_front_z: float
    nose_tip: np.ndarray
    jaw_pivot: np.ndarray  # temporomandibular axis point (x = 0)
    chin: np.ndarray  # bottom of the chin (feature point 2.1)
    neck_base_y: float
    head_pivot: np.ndarray  # head pose rotation centre (top of the neck)


def landmarks(g: Geometry) -> Landmarks:
    es = 3.15 * g.eye_spacing
    r = 1.2 * g.eye_size
    ez = 7.05 * g.depth
    return Landmarks(
        eye_left=np.array([es, 0.0, ez]),
        eye_right=np.array([-es, 0.0, ez]),
        eye_radius=r,
        lid_inner=r + 0.03,
        lid_outer=r + 0.2,
        mouth_y=-6.35 * g.lower_face,
        mouth_half_width=2.45 * g.mouth_width,
        lip_front_z=(9.75 + 0.2 * (g.lip_fullness - 1.0)) * g.depth,
        nose_tip=np.array(
            [0.0, -3.3 * g.nose_length, 10.95 * g.depth + 1.4 * (g.nose_projection - 1.0)]
        ),
        jaw_pivot=np.array([0.0, -1.6, 0.4 * g.depth]),
        chin=np.array([0.0, -11.2 * g.lower_face * g.chin_length, 8.3 * g.depth]),
        neck_base_y=-19.0,
        head_pivot=np.array([0.0, -7.5, -1.6 * g.depth]),
    )


def lip_contours(x: np.ndarray, lm: Landmarks, g: Geometry) -> tuple[np.ndarray, np.ndarray]:
    """Heights of the upper (with Cupid's bow) and lower vermilion borders at ``x``.

    The fragment shader draws the lip colour with the same formula (``lip_mask`` in
    :mod:`experiment.face.shaders`); keep the two in step.
    """
    hu, hl = lip_heights(g)
    mw, my = lm.mouth_half_width, lm.mouth_y
    ax = np.abs(x)
    s = np.clip(ax / mw, 0.0, 1.0)
    base = np.sqrt(np.clip(1.0 - s * s, 0.0, 1.0))
    upper = my + hu * (
        base**1.1 + 0.1 * np.exp(-(((ax - 0.45) / 0.3) ** 2)) - 0.12 * np.exp(-((ax / 0.2) ** 2))
    )
    lower = my - hl * base * (1.0 - 0.1 * s * s)
    return upper, lower


def lip_heights(g: Geometry) -> tuple[float, float]:
    """Vermilion heights (cm) of the upper and lower lip at the centre."""
    return 0.78 * g.lip_fullness, 0.95 * g.lip_fullness


def _mirror(p: np.ndarray) -> np.ndarray:
    """Points with x replaced by |x| (for paired features)."""
    q = p.copy()
    q[:, 0] = np.abs(q[:, 0])
    return q


def _skull(p: np.ndarray, m: np.ndarray, g: Geometry) -> np.ndarray:
    """Cranium, forehead, brow ridge and arches."""
    W, H, D = g.width, g.height, g.depth
    cranium = S.ellipsoid(p, (0, 2.6 * H, -1.3 * D), (7.0 * W, 8.6 * H, 9.7 * D))
    # parietal width above and behind the ears: the skull is not an egg
    parietal = S.ellipsoid(m, (3.2 * W, 4.4 * H, -2.6 * D), (4.2 * W, 5.8 * H, 6.6 * D))
    d = S.smin(cranium, parietal, 1.6)
    forehead = S.ellipsoid(p, (0, 3.7 * H, 3.4 * D), (5.7 * W, 5.1 * H, 5.8 * D))
    d = S.smin(d, forehead, 2.2)
    brow = S.ellipsoid(p, (0, 1.5, 7.75 * D), (4.7 * W, 1.05, 1.45 * g.brow_ridge))
    d = S.smin(d, brow, 1.4)
    arch = S.ellipsoid(m, (2.6 * g.eye_spacing, 1.7, 7.8 * D), (1.9, 0.75, 1.3 * g.brow_ridge))
    d = S.smin(d, arch, 0.9)
    return d


def _cheeks(p: np.ndarray, m: np.ndarray, g: Geometry) -> np.ndarray:
    """Midface, cheeks, buccal fat and cheekbones."""
    W, D, L = g.width, g.depth, g.lower_face
    midface = S.ellipsoid(p, (0, -4.2 * L, 5.3 * D), (4.5 * W, 4.0 * L, 4.3 * D))
    # the cheek sits forward and medial: the face turns back towards its side in a
    # curve (no flat front plane meeting a flat side at a ridge)
    cheek = S.ellipsoid(m, (2.9 * W, -3.1 * L, 6.15 * D), (1.85 * W, 1.85 * L, 2.0 * D))
    d = S.smin(midface, cheek, 1.9)
    # the malar side: the cheek turns back round the face to the zygion in one convex
    # arc (in plan), filling the hollow that left the arch standing out behind it
    side = S.ellipsoid(m, (4.1 * W, -2.7 * L, 4.3 * D), (1.75 * W, 1.8 * L, 2.6 * D))
    d = S.smin(d, side, 1.6)
    # buccal fat: kept inside the cheekbone's width, so the lower face is not puffy
    buccal = S.ellipsoid(m, (3.5 * W, -5.4 * L, 4.8 * D), (1.6 * W, 2.0 * L, 2.3 * D))
    d = S.smin(d, buccal, 2.0)
    # the zygomatic arch runs back towards the ear below the eye, not a lump under it
    # the lateral orbital rim: skin in front of the eyeball's outer side
    rim = S.ellipsoid(m, (4.35 * W, -0.3, 6.2 * D), (0.9, 1.7, 1.3))
    d = S.smin(d, rim, 0.9)
    # (a slim arch blended wide: no ledge under the cheekbone to cast a shadow patch)
    zyg = S.capsule(m, (4.2 * W, -1.8, 5.8 * D), (5.3 * W, -1.7, 2.8 * D), 0.5 * g.cheekbones)
    d = S.smin(d, zyg, 1.9)
    # a thin fill under the lower lid's outer two thirds: the skin wrapping the lid met
    # the cheek in a groove 1.3-2 mm deep, a dark crescent under the shadow-side eye (a
    # fill half as tall left a ridge with a dark band facing down below it)
    fill = S.ellipsoid(m, (3.5 * W, -1.8, 7.05 * D), (1.0 * W, 1.1, 0.9))
    return S.smin(d, fill, 0.5)


def _jaw(p: np.ndarray, m: np.ndarray, g: Geometry, lm: Landmarks) -> np.ndarray:
    """Mandible with its angle and lower border, the mouth area and the chin."""
    W, D, L, jw = g.width, g.depth, g.lower_face, g.jaw_width
    jaw = S.ellipsoid(p, (0, -7.4 * L, 3.6 * D), (4.1 * W * jw, 3.1 * L, 5.0 * D))
    lower = S.ellipsoid(p, (0, -8.0 * L, 4.4 * D), (3.35 * W * jw, 3.4 * L, 4.7 * D))
    d = S.smin(jaw, lower, 2.0)
    # the jaw line: from the angle below the ear to the chin, a rounded edge
    cy = lm.chin[1] + 0.9
    gonion = (3.8 * W * jw, -8.9 * L, 0.5 * D)
    border = S.capsule(m, gonion, (1.5, cy, 7.0 * D), 0.3, 0.8)
    d = S.smin(d, border, 1.6)
    # ramus and masseter: the side of the face runs flat from the cheekbone down to
    # the jaw angle (no hollow in front of the ear, no ridge down the cheek)
    ramus = S.capsule(m, (4.6 * W, -3.2, 2.0 * D), (3.9 * W * jw, -7.3 * L, 0.9 * D), 0.7, 0.4)
    d = S.smin(d, ramus, 2.4)
    muzzle = S.ellipsoid(p, (0, lm.mouth_y, 6.9 * D), (3.1 * g.mouth_width, 2.3 * L, 2.75 * D))
    d = S.smin(d, muzzle, 1.6)
    chin = S.ellipsoid(p, (0, -9.65 * L * g.chin_length, 8.35 * D), (1.9, 1.4, 1.45))
    d = S.smin(d, chin, 1.5)
    # mentolabial sulcus: the hollow between the lower lip and the chin boss
    sy = lm.mouth_y - 1.55
    sulcus = S.capsule(p, (-1.4, sy, 9.55 * D), (1.4, sy, 9.55 * D), 0.3)
    return S.smax(d, -sulcus, 0.5)


def _nose(
    p: np.ndarray, m: np.ndarray, g: Geometry, lm: Landmarks
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The nose (bridge, sides, tip, columella, lobule), its wings and the nostrils to cut.

    The wings come back apart: :class:`HeadField` joins them to the tip softly and to the
    cheek in a crease (the alar groove).
    """
    D, NL, NW = g.depth, g.nose_length, g.nose_width
    tip = lm.nose_tip
    top = np.array([0.0, 0.5, 7.8 * D])
    tilt = np.arctan2(tip[2] - top[2], top[1] - tip[1])  # the dorsum's lean from vertical
    bridge = S.capsule(p, top, (0, tip[1] + 0.5, tip[2] - 0.3), 0.45 * NW, 0.58 * NW)
    mid = 0.5 * (top + tip)
    side = S.ellipsoid(
        S.rotate(p, mid, "x", tilt), (0, mid[1] - 0.8, mid[2] - 0.45), (0.95 * NW, 1.8 * NL, 0.7)
    )
    nose = S.smin(bridge, side, 0.6)
    nose = S.smin(nose, S.sphere(p, tip, 0.76 * NW), 0.5)
    sub_y = tip[1] - 1.0 * NL
    columella = S.capsule(p, (0, tip[1] - 0.35, tip[2] - 0.25), (0, sub_y, 9.55 * D), 0.34 * NW)
    nose = S.smin(nose, columella, 0.35)
    # the lobule: the nose base from wing to wing round under the tip, so the tip and the
    # wings are one mass with an underside (not a ball beside two blobs)
    lobule = S.ellipsoid(m, (0.45 * NW, tip[1] - 0.4 * NL, tip[2] - 0.9), (0.8 * NW, 0.4, 0.75))
    nose = S.smin(nose, lobule, 0.5)
    # the sidewalls: the lower nose slopes down to the cheek as a rounded pyramid (the
    # dorsum alone stood 1.5-2 cm proud of the cheek in a sheer wall above the wing,
    # which the three-quarter view showed as a dark notch)
    wall_c = np.array([0.3 * NW, tip[1] + 0.75 * NL, tip[2] - 1.8])
    wall = S.ellipsoid(S.rotate(m, wall_c, "x", tilt), wall_c, (0.72 * NW, 1.05 * NL, 1.45))
    nose = S.smin(nose, wall, 0.4)
    # the wing: a lobe turned 34 degrees from the face's axis, its long side running from
    # the cheek forward and in towards the tip
    ala_c = (1.08 * NW, tip[1] - 0.5, 9.8 * D)
    ala = S.ellipsoid(S.rotate(m, ala_c, "y", 0.6), ala_c, (0.48 * NW, 0.52, 0.9))
    nostril = S.ellipsoid(m, (0.6 * NW, tip[1] - 0.85, tip[2] - 1.0), (0.32 * NW, 0.15, 0.48))
    return nose, ala, nostril


def _with_nose(
    d: np.ndarray, p: np.ndarray, m: np.ndarray, g: Geometry, lm: Landmarks
) -> tuple[np.ndarray, np.ndarray]:
    """The face ``d`` with the nose joined on and the nostrils cut; also the nostrils."""
    nose, ala, nostril = _nose(p, m, g, lm)
    d = S.smin(d, nose, 0.8)
    # the radix: the nose's root runs up the dorsum's line into the glabella, a shallow
    # saddle between them (the bridge's capsule dived into the face above the eyes, and the
    # brow ridge's underside ran on across the midline: a V-notch 2 mm deep, read as a dark
    # line from eye to eye)
    r = 0.5 * g.nose_width
    radix = S.capsule(p, (0, 0.5, 9.05 * g.depth - r), (0, -0.9, 9.85 * g.depth - r), r)
    d = S.smin(d, radix, 0.3)
    # the hollows beside the bridge, between it and the inner eye corners: the brow and
    # glabella masses filled them into a broad flat board (no dip between the eyes); a
    # smaller, sharper cut left dark pits at the inner corners, a 1 mm deeper one dark
    # blotches beside the bridge at 512 px
    hollow = S.ellipsoid(m, (1.1 * g.eye_spacing, -0.55, 9.5 * g.depth), (0.6, 0.8, 0.85))
    d = S.smax(d, -hollow, 0.9)
    # the wing joins the tip softly and the cheek in a crease (the alar groove); one blend
    # for both left the wings as two balls beside the tip (0.3) or lost them in the cheek
    # (0.8)
    wing_k = 0.6 - 0.3 * S.smoothstep(0.9 * g.nose_width, 1.4 * g.nose_width, m[:, 0])
    d = S.smin(d, ala, wing_k)
    return S.smax(d, -nostril, 0.12), nostril


def _lips(p: np.ndarray, g: Geometry, lm: Landmarks) -> np.ndarray:
    D, LF = g.depth, g.lip_fullness
    my, mw = lm.mouth_y, lm.mouth_half_width
    upper = S.ellipsoid(
        S.rotate(p, (0, my + 0.42, 9.45 * D), "x", -0.25),
        (0, my + 0.42, 9.45 * D),
        (mw * 0.98, 0.48 * LF, 0.74 * LF),
    )
    lower = S.ellipsoid(
        S.rotate(p, (0, my - 0.5, 9.22 * D), "x", 0.3),
        (0, my - 0.5, 9.22 * D),
        (mw * 0.88, 0.56 * LF, 0.74 * LF),
    )
    lips = S.smin(upper, lower, 0.25)
    # philtrum: two low columns from the columella to the peaks of Cupid's bow
    sub = lm.nose_tip[1] - 1.0 * g.nose_length
    cols = S.capsule(
        _abs_x(p), (0.3, sub - 0.1, 9.7 * D), (0.42, my + 0.75 * LF, 9.85 * D + 0.1 * LF), 0.16
    )
    return S.smin(lips, cols, 0.35)


def _abs_x(p: np.ndarray) -> np.ndarray:
    return _mirror(p)


def _ears(m: np.ndarray, g: Geometry) -> np.ndarray:
    """Ears: a tilted disc with a rolled helix, a scapha groove, the antihelix and the concha."""
    # set close to the head (11 degrees off its side, not the first head's 17), so they
    # do not stick out; about 6 cm long, the top near the brow line, the lobe near the
    # nose base (the earlier, smaller ear sat low)
    W, D, E = g.width, g.depth, 1.05 * g.ear_size
    c = np.array([6.95 * W, -1.45, -0.75 * D])
    q = S.rotate(S.rotate(m, c, "x", 0.25), c, "z", -0.2)  # ear plane: y-z, the face side +x
    disc = S.ellipsoid(q, c, (0.7, 3.0 * E, 1.8 * E))
    u = (q - c)[:, 1:] / np.array([3.0 * E, 1.8 * E])
    rho = np.sqrt(np.einsum("ij,ij->i", u, u))
    lateral = q[:, 0] - c[0]
    # scapha: a groove running inside the rim, open towards the top and back
    groove = np.sqrt(((rho - 0.72) * 1.9 * E) ** 2 + (lateral - 0.55) ** 2) - 0.33
    groove = np.maximum(groove, (q[:, 1] - c[1] + 1.0 * E) * -1.0)
    d = S.smax(disc, -groove, 0.12)
    concha = S.ellipsoid(q, (c[0] + 0.7, c[1] - 0.45 * E, c[2] + 0.2), (0.6, 1.05 * E, 0.75 * E))
    d = S.smax(d, -concha, 0.25)
    lobe = S.ellipsoid(q, (c[0] - 0.05, c[1] - 2.45 * E, c[2] + 0.15), (0.45, 0.7 * E, 0.65 * E))
    return S.smin(d, lobe, 0.3)


def _neck(p: np.ndarray, g: Geometry, lm: Landmarks) -> np.ndarray:
    """Neck: elliptical in section, set back under the jaw and leaning forward at the top."""
    D, NW = g.depth, g.neck_width
    q = p * np.array([1.0, 1.0, 0.92], dtype=p.dtype)
    # narrowest under the jaw, widening only low down towards the shoulders
    neck = S.capsule(q, (0, -7.0, -2.1 * D), (0, -15.0, -2.7 * D), 3.85 * NW, 4.05 * NW)
    base = S.capsule(q, (0, -15.0, -2.7 * D), (0, -22.0, -3.3 * D), 4.05 * NW, 5.6 * NW)
    neck = S.smin(neck, base, 1.0)
    throat = S.capsule(p, (0, -11.2, 1.0 * D), (0, -20.0, 1.4 * D), 2.5 * NW)
    neck = S.smin(neck, throat, 1.5)
    # sternocleidomastoids: from behind the ear down and forward to the sternum
    scm = S.capsule(_mirror(p), (3.6 * NW, -4.0, -2.8 * D), (1.2, -19.5, 2.6 * D), 0.7, 1.0)
    neck = S.smin(neck, scm, 1.3)
    return S.smax(neck, -(p[:, 1] - lm.neck_base_y), 1.2)


def hairline(p: np.ndarray, g: Geometry) -> np.ndarray:
    """Signed height above the hairline (cm): positive where the scalp carries hair."""
    hl = g.hairline
    x, y, z = np.abs(p[:, 0]), p[:, 1], p[:, 2]
    # the front: a soft arc over the forehead, a little lower in the middle
    front = 1.9 + 0.5 * z * hl + 0.9 * (hl - 1.0) * 4 - 0.45 * S.smoothstep(4.0, 0.0, x) ** 2
    front = front + 0.18 * np.sin(1.7 * p[:, 0] + 0.6)  # not a ruled line: a slight waver
    # hair parted on the face's left sweeps across the forehead to the right temple: its
    # edge falls from the parting's side to the far side (a level edge read as a
    # straight-cut fringe); none on a crop, which has no parting
    front = front + 0.45 * np.tanh((p[:, 0] - 0.5) / 2.0) * S.smoothstep(0.4, 0.8, g.hair_volume)
    # the hair falls over the edge in small clumps: a scalloped edge, not a ruled fringe
    clump = np.sin(4.3 * p[:, 0] + 0.8 * np.sin(2.1 * z)) * (0.6 + 0.4 * np.sin(1.3 * p[:, 0]))
    front = front - 0.3 * S.smoothstep(0.1, 0.9, clump)
    cut = y - front
    # temples: the hairline recedes at the front corners (less so under long hair)
    temple = S.smoothstep(3.5, 6.0, x) * S.smoothstep(2.0, 7.0, z)
    cut = cut - 1.0 * (1.0 - 0.6 * g.hair_length) * temple
    # at the side it runs down and back from the temple to a sideburn in front of the
    # ear: one slanted line, no step at the temple
    burn = y - (-1.5 - 1.2 * g.hair_length + 0.85 * np.clip(z - 0.8, 0.0, None))
    side = S.smoothstep(4.8, 6.4, x) * S.smoothstep(-1.2, 0.4, z)
    return S.smax(cut, burn - 6.0 * (1.0 - side), 0.6)


def _hair(p: np.ndarray, scalp: np.ndarray, g: Geometry) -> tuple[np.ndarray, np.ndarray] | None:
    """Hair as a layer over the scalp: thin at the hairline, full on top, long hair draped.

    Returns the hair's distance field and its cover (1 where a surface point is hair).
    """
    if g.hair_volume <= 0:
        return None
    t = g.hair_volume
    above = hairline(p, g)
    grow = S.smoothstep(-0.3, 5.5, above)
    # volume: most on the crown, less at the sides and the nape; soft clumps and broad
    # locks running down from the crown, so the outline is not a smooth shell
    crown = S.smoothstep(-2.0, 9.0, p[:, 1])
    clumps = 0.08 * np.sin(1.3 * p[:, 0] + 0.5 * p[:, 2]) * np.sin(1.1 * p[:, 2] - 0.7 * p[:, 1])
    az = np.arctan2(p[:, 0], p[:, 2] + 2.0)
    locks = 0.1 * np.sin(7.0 * az + 0.35 * p[:, 1]) + 0.06 * np.sin(13.0 * az - 0.5 * p[:, 1])
    # (the locks fan out from the crown: round the axis their angle turns fast, and at
    # full depth they spiked the top of the outline into a jagged notch)
    locks = locks * S.smoothstep(0.8, 3.0, np.hypot(p[:, 0], p[:, 2] + 2.0))
    # over the forehead the hair is combed back: it lies flatter there (no shelf)
    swept = 1.0 - 0.45 * S.smoothstep(2.0, 8.0, p[:, 2]) * S.smoothstep(4.0, 0.0, np.abs(p[:, 0]))
    thk = t * (0.45 + 0.85 * crown) * grow * swept * (1.0 + clumps + locks * grow)
    # the parting's groove is wider and shallower than the line of scalp it shows (a
    # 6 mm wide, 9 mm deep trench meshed at 3 mm into a ragged crack, 2026-12-22)
    part = _parting(p, t)
    thk = (
        thk * _swept(p, _parting(p, t, PARTING_GROOVE[0]), t)
        + (1.0 - min(g.hair_length, 1.0)) * _tufts(p) * grow
    )
    hair = scalp - thk
    hair = np.maximum(hair, -above - 0.6)
    cover = S.smoothstep(-0.5, 1.0, above)  # a soft hairline, about a centimetre wide
    if g.hair_length > 0:
        L = g.hair_length
        W, D = g.width, g.depth
        drape = S.ellipsoid(
            p, (0, -1.5 - 4.0 * L, -2.4 * D), (8.5 * W + 0.3 * t, 9.5 + 4.5 * L, 8.9 * D)
        )
        # the drape's front edge: behind the jaw low down, forward to the temples above
        front = 1.0 + 0.8 * np.clip(p[:, 1] + 0.6 + 1.2 * L, 0.0, 7.0)
        # everything the drape's volume reaches is hair, up to just past its front edge
        # (a wide reach: the scalp layer can stand a little proud of the drape behind the
        # cheek, and must not show skin there)
        near = S.smoothstep(1.6, 0.0, drape) * S.smoothstep(1.4, 0.6, p[:, 2] - front)
        # thinner towards its front edge, so it meets the temple and cheek without a step
        drape = S.smax(drape + 0.9 * S.smoothstep(-3.0, 0.0, p[:, 2] - front), p[:, 2] - front, 1.2)
        # locks: broad soft ridges running down the drape, so it reads as hair
        az = np.arctan2(p[:, 0], p[:, 2] + 2.4 * D)
        drape = drape - L * (0.1 * np.sin(11.0 * az + 0.25 * p[:, 1]) + 0.06 * np.sin(23.0 * az))
        # creases between the locks, deepest low down where the locks separate, and the
        # ends hanging to different lengths (a ragged lower edge, not a cut block)
        low = S.smoothstep(0.0, -8.0, p[:, 1])
        crease = np.abs(np.sin(8.5 * az + 0.3 * p[:, 1] + 0.5 * np.sin(3.0 * az)))
        drape = drape + L * (0.12 + 0.25 * low) * (1.0 - crease) ** 3
        ends = S.smoothstep(-6.0, -14.0, p[:, 1]) * (1.0 - crease) ** 2
        drape = drape + 1.2 * L * ends
        hair = S.smin(hair, drape, 1.2)
        cover = np.maximum(cover, np.maximum(S.smoothstep(0.4, 0.0, drape - hair), near))
    return hair, cover * (1.0 - 0.45 * part)  # the scalp shows a little along the parting


#: The parting's groove in the hair: its half width (cm) and how much of the hair's
#: thickness it takes at its middle (a third read as a dark crack once the shader's
#: scalp line grew faint).
PARTING_GROOVE = (0.55, 0.2)


def _parting(p: np.ndarray, t: float, width: float = 0.3) -> np.ndarray:
    """Depth (0-1) of a side parting: a narrow line on the face's left, from the front to
    the crown, ``width`` cm (1/e half width); none on a close crop."""
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    on_top = S.smoothstep(4.0, 7.5, y) * S.smoothstep(-3.0, 1.0, z) * S.smoothstep(0.4, 0.8, t)
    return np.exp(-(((x - 2.2 - 0.15 * np.sin(0.9 * z)) / width) ** 2)) * on_top


def _swept(p: np.ndarray, part: np.ndarray, t: float) -> np.ndarray:
    """Thickness factor: thinner in the parting, the hair swept up and over from it
    (fuller on the far side)."""
    on_top = S.smoothstep(4.0, 7.5, p[:, 1]) * S.smoothstep(-3.0, 1.0, p[:, 2])
    sweep = 0.18 * np.tanh((2.2 - p[:, 0]) / 1.5) * on_top * S.smoothstep(0.4, 0.8, t)
    return (1.0 - PARTING_GROOVE[1] * part) * (1.0 + sweep)


def _tufts(p: np.ndarray) -> np.ndarray:
    """Small irregular tufts (cm, up to 1.5 mm) so a crop's outline is not a smooth cap."""
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    n = np.sin(1.9 * x + 1.1 * y) * np.sin(1.7 * z - 0.9 * x) + 0.5 * np.sin(2.6 * y + 2.1 * z)
    return 0.1 * np.clip(n, -1.0, 1.5)


#: The eye opening (``HeadField._eye_openings``). The skin's tuck under the lids: how
#: far (cm) inside the lids' outer radius its cut edge lies (the lid shell is 1.7 mm
#: thick: within it) and over what band (cm along the lids' outer sphere, outside the
#: opening's outline) it slopes down to there. The cut: how far (cm) past the lids' outer
#: radius it reaches, medially (the nose beside the inner corner) and at the outer
#: corner (the face there lies 5-7 mm past the lids: a sphere at 5 mm left slivers), and
#: its blend (cm; at 0.1 the face's crossings of the sphere meshed into dark notches at
#: 3 mm; 0.4 left a few, 0.8 cut a new crease into the fold above the lid, 2026-12-22).
TUCK_DEPTH = 0.07
TUCK_BAND = 0.3
CUT_REACH = (0.5, 1.1)
CUT_BLEND = 0.6
#: How much of the cut's reach is left off at the cone's upper edge (0-1): all of it
#: carved a crease along the brow's underside, from above the inner corner out to the
#: brow's tail (35 deg between neighbouring normals on Ben's 3 mm mesh, 2026-12-22).
CUT_TAPER = 0.7
#: The blend (cm) of the skin onto the sphere that wraps the lids, below and above the
#: eye: above, 0.8 rather than 0.35 rounds the fold the brow's skin makes with it, once
#: the cut no longer carves there, and lets more light into the socket (shadow/key side
#: 0.40-0.50 -> 0.42-0.54); below, 0.8 puffed the lower lid out a millimetre further
#: over the cheek, 0.35 left a crease where it meets the cheek, dark under its outer
#: half (both naive viewers of the blind set of seed 1224 named it); 0.6 puffs it 0.4 mm
#: and softens the crease (the normal's 90th-percentile turn between neighbours below the
#: lower lid 39-48 -> 32-39 deg on the 4 mm faces, 2026-12-22).
WRAP_BLEND = (0.6, 0.8)


class HeadParts(TypedDict):
    """The head's distance field and its sub-fields (``HeadField.parts``)."""

    d: np.ndarray
    solid: np.ndarray
    before_mouth: np.ndarray
    skin: np.ndarray
    hair: np.ndarray | None  # None: no hair on this head
    hair_cover: np.ndarray | None  # None exactly when hair is
    lips: np.ndarray
    mouthcut: np.ndarray
    nostril: np.ndarray


@dataclass(frozen=True)
class HeadField:
    """The head's distance function and the sub-fields that colour it."""

    g: Geometry
    lm: Landmarks

    def parts(self, p: np.ndarray) -> HeadParts:
        g, lm = self.g, self.lm
        m = _mirror(p)
        skull = _skull(p, m, g)
        d = S.smin(skull, _cheeks(p, m, g), 2.2)
        d = S.smin(d, _jaw(p, m, g, lm), 2.2)
        d, nostril = _with_nose(d, p, m, g, lm)
        lips = _lips(p, g, lm)
        d = S.smin(d, lips, 0.3)
        scalp = d
        if g.hair_length < 0.3:  # long hair covers the ears
            d = S.smin(d, _ears(m, g), 0.4)
        d = S.smin(d, _neck(p, g, lm), 1.4)  # a soft under-jaw, not a crease
        skin = d
        hair_cover = _hair(p, scalp, g)
        hair = cover = None
        if hair_cover is not None:
            hair, cover = hair_cover
            d = np.minimum(d, hair)
        solid = d
        d = self._eye_openings(d, m)
        before_mouth = d
        d, mouthcut = self._mouth(d, p)
        return {
            "d": d,
            "solid": solid,
            "before_mouth": before_mouth,
            "skin": skin,
            "hair": hair,
            "hair_cover": cover,
            "lips": lips,
            "mouthcut": mouthcut,
            "nostril": nostril,
        }

    def _eye_openings(self, d: np.ndarray, m: np.ndarray) -> np.ndarray:
        """Wrap the skin over the lid shells, tuck it under them, open it along the margins.

        The opening is the cone of directions from the eye centre inside the lid margins
        (plus a few degrees), out to a sphere ``CUT_REACH`` past the lids (further at
        the outer corner, where the face lies further out). The skin wrapping the lids
        dips ``TUCK_DEPTH`` under their outer surface before the cone, so its cut edge
        lies inside a lid shell, and the cut is blended wide (``CUT_BLEND``) so where the
        face comes close to the sphere no thin sliver is left for the 3 mm grid to mesh
        into notches.
        """
        lm = self.lm
        q = m - lm.eye_left
        r = np.linalg.norm(q, axis=1)
        az = np.degrees(np.arctan2(q[:, 0], q[:, 2]))
        el = np.degrees(np.arcsin(np.clip(q[:, 1] / np.maximum(r, 1e-6), -1.0, 1.0)))
        shape = LidShape()
        # how far (cm along the lids' outer sphere) a direction lies outside the opening
        above = el - (shape.upper(az) + 7.0)  # > 0 above the opening's upper edge
        d_el = np.maximum(above, (shape.lower(az) - 5.0) - el)
        d_az = np.maximum(az - (shape.lateral + 2.0), (shape.medial - 3.0) - az)
        s = S.smax(d_el, d_az, 6.0) * (np.pi / 180.0) * lm.lid_outer
        # the skin covers the lids just outside their outer surface (the lateral
        # orbital rim in _cheeks keeps this from bulging under the outer corner) and
        # dips TUCK_DEPTH under it over the last TUCK_BAND before the opening
        dip = (0.14 + TUCK_DEPTH) * (1.0 - S.smoothstep(0.0, TUCK_BAND, s))
        wrap = WRAP_BLEND[0] + (WRAP_BLEND[1] - WRAP_BLEND[0]) * S.smoothstep(-5.0, 15.0, el)
        d = S.smin(d, r - (lm.lid_outer + 0.14 - dip), wrap)
        reach = CUT_REACH[0] + (CUT_REACH[1] - CUT_REACH[0]) * S.smoothstep(10.0, 50.0, az)
        # towards the cone's upper edge the cut reaches less far out: under the brow the
        # skin lies within the full reach, and the blended sphere cut a crease there (not
        # at the outer corner, where the face lies far out and a shorter cut left a notch)
        taper = CUT_TAPER * (1.0 - 0.6 * S.smoothstep(20.0, 70.0, az))
        reach = reach * (1.0 - taper * S.smoothstep(-12.0, 0.0, above))
        deep = r - (lm.lid_outer + reach)
        return S.smax(d, -np.maximum(s, deep), CUT_BLEND)

    def _mouth(self, d: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The mouth slit (ending inside the lip corners) and the cavity behind it."""
        g, lm = self.g, self.lm
        my, mw = lm.mouth_y, lm.mouth_half_width
        slit = S.ellipsoid(p, (0, my, lm.lip_front_z - 0.9), (0.93 * mw, 0.055, 1.3))
        cavity = S.ellipsoid(
            p, (0, my - 0.2, lm.lip_front_z - 2.75), (2.3 * g.mouth_width, 1.1, 1.85)
        )
        mouthcut = S.smin(slit, cavity, 0.2)
        return S.smax(d, -mouthcut, 0.08), mouthcut

    def __call__(self, p: np.ndarray) -> np.ndarray:
        return self.parts(p)["d"]
