"""The head as a signed distance function, built from a face's proportions.

Units are centimetres; +x is the face's own left (the viewer's right in a
front view), +y up, +z forward (out of the face). The eye line is y = 0.
The shape is a smooth union of anatomical masses (cranium, forehead, brow
ridge, cheekbones, midface, mandible, chin, nose, lips, ears, neck, hair),
minus the eye sockets, the mouth slit and the mouth cavity.
"""

from __future__ import annotations

from dataclasses import dataclass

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
        mouth_y=-6.9 * g.lower_face,
        mouth_half_width=2.45 * g.mouth_width,
        lip_front_z=(9.75 + 0.2 * (g.lip_fullness - 1.0)) * g.depth,
        nose_tip=np.array(
            [0.0, -3.9 * g.nose_length, 10.95 * g.depth + 1.4 * (g.nose_projection - 1.0)]
        ),
        jaw_pivot=np.array([0.0, -1.6, 0.4 * g.depth]),
        chin=np.array([0.0, -11.55 * g.lower_face * g.chin_length, 8.0 * g.depth]),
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


@dataclass(frozen=True)
class HeadField:
    """The head's distance function and the sub-fields that colour it."""

    g: Geometry
    lm: Landmarks

    def parts(self, p: np.ndarray) -> dict[str, np.ndarray]:
        g, lm = self.g, self.lm
        W, H, D = g.width, g.height, g.depth
        L = g.lower_face
        m = _mirror(p)
        ez = lm.eye_left[2]
        ex = lm.eye_left[0]

        # -- skull, forehead, brow ridge
        cranium = S.ellipsoid(p, (0, 2.4 * H, -1.2 * D), (7.2 * W, 8.8 * H, 9.6 * D))
        forehead = S.ellipsoid(p, (0, 3.6 * H, 3.5 * D), (5.8 * W, 5.2 * H, 5.7 * D))
        d = S.smin(cranium, forehead, 2.2)
        brow = S.ellipsoid(p, (0, 1.45, 7.75 * D), (4.8 * W, 1.1, 1.4 * g.brow_ridge))
        d = S.smin(d, brow, 1.5)
        arch = S.ellipsoid(m, (2.7 * g.eye_spacing, 1.75, 7.7 * D), (1.8, 0.8, 1.3 * g.brow_ridge))
        d = S.smin(d, arch, 1.0)
        temple = S.ellipsoid(m, (6.95 * W, 1.8, 4.0 * D), (0.5, 1.4, 1.3))
        d = S.smax(d, -temple, 1.2)

        # -- midface and cheeks
        midface = S.ellipsoid(p, (0, -4.2 * L, 5.3 * D), (4.6 * W, 4.0 * L, 4.3 * D))
        d = S.smin(d, midface, 2.2)
        cheek = S.ellipsoid(m, (3.6 * W, -2.9 * L, 6.4 * D), (2.1 * W, 2.0 * L, 2.3 * D))
        d = S.smin(d, cheek, 2.4)
        buccal = S.ellipsoid(m, (4.0 * W, -5.4 * L, 4.9 * D), (1.9 * W, 2.2 * L, 2.5 * D))
        d = S.smin(d, buccal, 2.2)
        zyg = S.ellipsoid(m, (4.9 * W, -1.25, 5.1 * D), (1.8 * W, 1.1 * g.cheekbones, 2.1 * D))
        d = S.smin(d, zyg, 1.3)

        # -- mandible, mouth area and chin
        jw = g.jaw_width
        jaw = S.ellipsoid(p, (0, -7.6 * L, 2.6 * D), (4.7 * W * jw, 3.3 * L, 6.0 * D))
        d = S.smin(d, jaw, 2.4)
        lower = S.ellipsoid(p, (0, -8.0 * L, 4.3 * D), (3.8 * W * jw, 3.6 * L, 4.8 * D))
        d = S.smin(d, lower, 2.0)
        muzzle = S.ellipsoid(p, (0, -6.9 * L, 6.9 * D), (3.1 * g.mouth_width, 2.3 * L, 2.75 * D))
        d = S.smin(d, muzzle, 1.6)
        chin = S.ellipsoid(p, (0, -9.9 * L * g.chin_length, 7.95 * D), (2.0, 1.45, 1.35))
        d = S.smin(d, chin, 1.6)

        # -- nose: a wedge from the nasion to the tip, the tip, columella and wings
        NL, NW = g.nose_length, g.nose_width
        tip = lm.nose_tip
        top = np.array([0.0, 0.45, 8.25 * D])
        bridge = S.capsule(p, top, (0, tip[1] + 0.5, tip[2] - 0.3), 0.5 * NW, 0.6 * NW)
        mid = 0.5 * (top + tip)
        side = S.ellipsoid(
            S.rotate(p, mid, "x", np.arctan2(tip[2] - top[2], top[1] - tip[1])),
            (0, mid[1] - 0.8, mid[2] - 0.45),
            (0.95 * NW, 1.8 * NL, 0.7),
        )
        nose = S.smin(bridge, side, 0.6)
        nose = S.smin(nose, S.sphere(p, tip, 0.78 * NW), 0.5)
        sub_y = tip[1] - 1.0 * NL
        columella = S.capsule(p, (0, tip[1] - 0.35, tip[2] - 0.25), (0, sub_y, 9.55 * D), 0.34 * NW)
        nose = S.smin(nose, columella, 0.35)
        ala = S.ellipsoid(m, (1.2 * NW, tip[1] - 0.5, 9.4 * D), (0.7 * NW, 0.58, 0.85))
        nose = S.smin(nose, ala, 0.55)
        d = S.smin(d, nose, 0.8)
        nostril = S.ellipsoid(m, (0.6 * NW, tip[1] - 0.85, tip[2] - 1.0), (0.32 * NW, 0.15, 0.48))
        d = S.smax(d, -nostril, 0.12)

        # -- lips
        LF = g.lip_fullness
        my = lm.mouth_y
        mw = lm.mouth_half_width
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
        d = S.smin(d, lips, 0.3)

        # -- ears
        ear_c = (7.2 * W, -1.7, -0.7 * D)
        ear_p = S.rotate(m, ear_c, "x", 0.25)
        ear = S.ellipsoid(
            S.rotate(ear_p, ear_c, "z", -0.15), ear_c, (0.75, 3.0 * g.ear_size, 1.85 * g.ear_size)
        )
        concha = S.ellipsoid(
            ear_p, (ear_c[0] + 0.75, ear_c[1] - 0.3, ear_c[2] + 0.1), (0.55, 1.3, 0.85)
        )
        ear = S.smax(ear, -concha, 0.3)
        d = S.smin(d, ear, 0.45)

        # -- neck (closed, rounded at the bottom)
        neck = S.capsule(p, (0, -7.5, -2.4 * D), (0, -22.0, -1.4 * D), 5.3 * g.neck_width)
        neck = S.smax(neck, -(p[:, 1] - lm.neck_base_y), 1.2)
        d = S.smin(d, neck, 1.4)

        skin = d

        # -- hair (a shell over the cranium above a hairline)
        hair = None
        if g.hair_volume > 0:
            t = g.hair_volume
            # thicker on top than at the sides, as short hair lies
            shell = S.ellipsoid(
                p,
                (0, 2.4 * H + 0.35 * t, -1.2 * D - 0.1 * t),
                (7.2 * W + 0.38 * t, 8.8 * H + 0.8 * t, 9.6 * D + 0.6 * t),
            )
            front = S.ellipsoid(
                p,
                (0, 3.6 * H + 0.45 * t, 3.5 * D),
                (5.8 * W + 0.38 * t, 5.2 * H + 0.5 * t, 5.7 * D + 0.35 * t),
            )
            shell = S.smin(shell, front, 1.5)
            hl = g.hairline
            cut = p[:, 1] - (1.9 + 0.5 * p[:, 2] * hl + 0.9 * (hl - 1.0) * 4)
            # temples: the hairline recedes at the front corners
            cut = cut - 1.2 * S.smoothstep(3.5, 6.0, np.abs(p[:, 0])) * S.smoothstep(
                2.0, 7.0, p[:, 2]
            )
            hair = S.smax(shell, -cut, 0.6)
            d = S.smin(d, hair, 0.25)

        solid = d
        # -- cuts: the eye openings, then the mouth slit and cavity
        eye_c = np.array([ex, lm.eye_left[1], ez])
        q = m - eye_c
        r = np.linalg.norm(q, axis=1)
        fill = r - (lm.lid_outer + 0.14)
        d = S.smin(d, fill, 0.45)
        az = np.degrees(np.arctan2(q[:, 0], q[:, 2]))
        el = np.degrees(np.arcsin(np.clip(q[:, 1] / np.maximum(r, 1e-6), -1.0, 1.0)))
        shape = LidShape()
        d_el = np.maximum(el - (shape.upper(az) + 11.0), (shape.lower(az) - 7.0) - el)
        d_az = np.maximum(az - (shape.lateral + 4.0), (shape.medial - 4.0) - az)
        cone = np.maximum(d_el, d_az) * (np.pi / 180.0) * np.maximum(r, 0.3)
        eyecut = np.maximum(r - (lm.lid_outer + 0.5), cone)
        d = S.smax(d, -eyecut, 0.12)
        before_mouth = d
        slit = S.ellipsoid(p, (0, my, lm.lip_front_z - 0.9), (mw, 0.05, 1.3))
        cavity = S.ellipsoid(
            p, (0, my - 0.2, lm.lip_front_z - 2.75), (2.3 * g.mouth_width, 1.1, 1.85)
        )
        mouthcut = S.smin(slit, cavity, 0.2)
        d = S.smax(d, -mouthcut, 0.08)
        return {
            "d": d,
            "solid": solid,
            "before_mouth": before_mouth,
            "skin": skin,
            "hair": hair,
            "lips": lips,
            "eyecut": eyecut,
            "mouthcut": mouthcut,
        }

    def __call__(self, p: np.ndarray) -> np.ndarray:
        return self.parts(p)["d"]
