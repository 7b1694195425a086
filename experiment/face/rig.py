"""How FAP values move the mesh: region memberships, kernels and the deformation.

A translation FAP moves its feature point by ``value x FAPU`` along its
direction; every other vertex moves by the same vector times its weight,
``kernel(distance to the feature point) x membership(region)``. The kernel is
the biweight ``(1 - t^2)^2`` of the scaled distance t (1 at the feature
point, 0 beyond the FAP's radii, smooth in between); the memberships are soft
masks that keep the upper lip out of lower-lip FAPs, the two brows apart, and
so on. The jaw opens as a rotation of the lower face about the
temporomandibular axis, the eyelids slide
over the eyeball sphere (the skin over a raised upper lid and under a raised lower one
turns with them), and a lip-corner raise also bunches the cheek beside the nasolabial
line forward (``Rig._cheek_bunch``; it leaves the corner's own feature point where the
FAP puts it). The eyeballs are not rigged: a table's eyeball FAPs (23-26)
are a gaze (:mod:`experiment.face.expression_pose`), drawn by the shader like life's.

The deformation is a sum of one displacement field per FAP, each computed from
the neutral mesh, so a single FAP is exact (its feature point moves by exactly
``value x FAPU``) and an expression table is the sum of its FAPs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from experiment.face.faps import BY_ID, FapDef
from experiment.face.features import FAPU, locate
from experiment.face.mesh import FaceMesh
from experiment.face.sdf import smoothstep

#: Where the skin follows a raised upper lid (cm past the lid's outer radius): fully to
#: the first value, not at all from the second (see ``Rig._lid_skin``).
SKIN_FOLLOW = (0.2, 1.4)

#: How far the skin under a raised lower lid follows it (a share of the margin's travel).
LOWER_SKIN_FOLLOW = 0.6

#: Half-width (cm) of the upper/lower lip split at the mouth corners (0.03 cm mid-lip):
#: the lips part less towards the corners (``memberships``).
CORNER_TAPER = 0.7

#: How much further back into the mouth than forward an inner-lip FAP's kernel reaches
#: (feature points 2.x in the lip regions): the lip's inner wall moves with its edge. A
#: wall that followed the edge less (the kernel's own depth, 1.5 cm) tilted towards the
#: viewer as the lips parted, and the open mouths of fear and joy read as a thick,
#: everted ring of lip with the teeth half hidden.
INNER_LIP_DEPTH = 3.0

#: The lip-corner raises that bunch the cheek (FAP -> the side, +1 the face's left).
CHEEK_BUNCH_FAPS = {12: 1.0, 59: 1.0, 13: -1.0, 60: -1.0}

#: How far forward (and a little up) the cheek beside the nasolabial line bunches, per
#: cm a lip-corner raise lifts its corner.
CHEEK_BUNCH = 0.6

REGIONS = (
    "upper_lip",
    "lower_lip",
    "lips",
    "jaw",
    "chin",
    "brow_l",
    "brow_r",
    "cheek_l",
    "cheek_r",
    "nose",
    "eye_l",
    "eye_r",
    "lid_upper_l",
    "lid_lower_l",
    "lid_upper_r",
    "lid_lower_r",
)


def kernel(t: np.ndarray) -> np.ndarray:
    """The biweight kernel: 1 at 0, 0 from 1 on, ``(1 - t^2)^2`` between (C1, flat at 0)."""
    t = np.clip(t, 0.0, 1.0)
    return (1.0 - t * t) ** 2


@dataclass(frozen=True)
class Rig:
    """Feature points, FAP units and region memberships of one mesh (read-only arrays)."""

    mesh: FaceMesh
    fp_index: dict[str, int]
    fapu: FAPU
    membership: dict[str, np.ndarray]  # region -> (n,) weights in [0, 1]

    def fp(self, code: str) -> np.ndarray:
        return self.mesh.positions[self.fp_index[code]].astype(np.float64)

    @property
    def feature_points(self) -> dict[str, np.ndarray]:
        return {k: self.fp(k) for k in self.fp_index}

    # -- per-FAP displacement fields -------------------------------------
    def weights(self, fap: FapDef) -> np.ndarray:
        """Per-vertex weight of a translation FAP (1 at its feature point)."""
        p = self.mesh.positions.astype(np.float64)
        q = p - self.fp(fap.fp)
        rx, ry_up, ry_down, rz_front = fap.radii
        ry = np.where(q[:, 1] > 0, ry_up, ry_down)
        inner_lip = fap.fp.startswith("2.") and fap.region in ("upper_lip", "lower_lip")
        rz = np.where(q[:, 2] < 0, (INNER_LIP_DEPTH if inner_lip else 1.0) * rz_front, rz_front)
        t = np.sqrt((q[:, 0] / rx) ** 2 + (q[:, 1] / ry) ** 2 + (q[:, 2] / rz) ** 2)
        w = kernel(t) * self.membership[fap.region]
        w[self.fp_index[fap.fp]] = (
            1.0 if self.membership[fap.region][self.fp_index[fap.fp]] > 0 else 0.0
        )
        return w

    def displacement(self, fap_id: int, value: float) -> np.ndarray:
        """The (n, 3) displacement of the neutral mesh for one FAP at ``value``."""
        fap = BY_ID[fap_id]
        p = self.mesh.positions.astype(np.float64)
        out = np.zeros_like(p)
        if value == 0.0:
            return out
        amount = value * self.fapu.of(fap.unit)
        if fap.kind == "translate":
            out = self.weights(fap)[:, None] * (amount * np.asarray(fap.direction))[None, :]
            if fap.id in CHEEK_BUNCH_FAPS and amount > 0.0:
                out += self._cheek_bunch(CHEEK_BUNCH_FAPS[fap.id], amount)
            return out
        if fap.kind == "jaw":
            return self._jaw(amount)
        if fap.kind == "lid":
            return self._lid(fap, amount)
        raise ValueError(f"unknown FAP kind {fap.kind}")  # pragma: no cover

    def deform(self, values: dict[int, float]) -> np.ndarray:
        """Neutral positions plus the displacement of every FAP in ``values``."""
        p = self.mesh.positions.astype(np.float64)
        total = np.zeros_like(p)
        for fap_id, value in sorted(values.items()):
            total += self.displacement(fap_id, value)
        return p + total

    def _cheek_bunch(self, lat: float, lift: float) -> np.ndarray:
        """The cheek beside the nasolabial line bunches forward as a lip corner rises.

        Pulled up and back by the zygomaticus, the corner pushes the cheek's tissue ahead of
        it against the fold, which deepens into the nasolabial furrow (the lip side of
        the line stays). ``lat`` is the side (+1 the face's left), ``lift`` the corner's
        rise in cm; the line is the shader's fold line (:func:`nasolabial_line`).
        """
        mesh = self.mesh
        lm = mesh.landmarks
        p = mesh.positions.astype(np.float64)
        y = p[:, 1]
        fold_x = nasolabial_line(y, lm.nose_tip[1], lm.mouth_y, lm.mouth_half_width)
        d = lat * p[:, 0] - fold_x  # > 0: the cheek's side of the line
        across = smoothstep(-0.3, 0.6, d) * (1.0 - smoothstep(0.7, 2.0, d))
        along = smoothstep(lm.mouth_y - 1.6, lm.mouth_y - 0.6, y) * (
            1.0 - smoothstep(lm.nose_tip[1] + 0.2, lm.nose_tip[1] + 1.6, y)
        )
        # (the front of the face: the side of the jaw, 4-5 cm out, stays)
        front = smoothstep(4.0, 6.5, p[:, 2])
        w = np.zeros(len(p))
        head = mesh.part("head")
        w[head] = (across * along * front)[head]
        direction = np.array([0.0, 0.4, 1.0]) / np.hypot(0.4, 1.0)
        return (CHEEK_BUNCH * lift * w)[:, None] * direction[None, :]

    def _jaw(self, drop: float) -> np.ndarray:
        """Rotate the jaw region about the x axis through the pivot so 2.1 drops by ``drop``."""
        p = self.mesh.positions.astype(np.float64)
        pivot = self.mesh.landmarks.jaw_pivot
        chin = self.fp("2.1") - pivot
        angle = _angle_for_drop(chin, drop)
        q = p - pivot
        c, s = np.cos(angle), np.sin(angle)
        # positive angle opens the mouth: the chin goes down and back
        y = c * q[:, 1] - s * q[:, 2]
        z = s * q[:, 1] + c * q[:, 2]
        rotated = np.stack([q[:, 0], y, z], -1) + pivot
        return (rotated - p) * self.membership["jaw"][:, None]

    def _lid(self, fap: FapDef, amount: float) -> np.ndarray:
        """Slide a lid over the eyeball sphere; ``amount`` (cm) is the margin travel at 3.1/3.3."""
        mesh = self.mesh
        upper = "upper" in fap.region
        side = fap.region[-1]
        centre = mesh.landmarks.eye_left if side == "l" else mesh.landmarks.eye_right
        lat = 1.0 if side == "l" else -1.0
        sl = mesh.part(fap.region)
        p = mesh.positions[sl].astype(np.float64) - centre
        r = np.linalg.norm(p, axis=1)
        el = np.degrees(np.arcsin(np.clip(p[:, 1] / r, -1, 1)))
        az = np.degrees(np.arctan2(lat * p[:, 0], p[:, 2]))
        shape = mesh.lid_shape
        opening = shape.upper(az) - shape.lower(az)
        centre_opening = float(shape.upper(np.array(0.0)) - shape.lower(np.array(0.0)))
        # travel in degrees at the centre: the margin ring moves amount/r_out along the sphere
        deg = np.degrees(amount / mesh.landmarks.lid_outer)
        travel = deg * np.clip(opening / centre_opening, 0.0, None)
        new_el = el - travel if upper else el + travel
        a, e = np.radians(az), np.radians(new_el)
        q = (
            np.stack([lat * np.cos(e) * np.sin(a), np.sin(e), np.cos(e) * np.cos(a)], -1)
            * r[:, None]
        )
        out = np.zeros_like(mesh.positions, dtype=np.float64)
        out[sl] = q - p
        if upper and amount < 0.0:
            out += self._lid_skin(centre, lat, -deg)
        elif not upper and amount > 0.0:
            out += self._lid_skin(centre, lat, LOWER_SKIN_FOLLOW * deg, upper=False)
        return out

    def _lid_skin(
        self, centre: np.ndarray, lat: float, deg: float, upper: bool = True
    ) -> np.ndarray:
        """The skin over a raised upper lid (AU5) slides up with it, ``deg`` at the margin;
        with ``upper`` false, the skin under a raised lower lid (AU6, AU7) slides up.

        Without it the lid only slides under the skin's fixed opening and the eye hardly
        widens (upper), or the lower lid's shell rises out from under the skin as a round
        pouch, read as a swollen bag under each eye (lower). The skin turns about the eye
        centre like the lid, fully where it wraps the lid (up to ``SKIN_FOLLOW`` cm past the
        lid's outer radius), fading out towards the brow (AU1/AU2 move the brow) or the
        cheek, and towards the eye corners (where the lid stays).
        """
        mesh = self.mesh
        sl = mesh.part("head")
        p = mesh.positions[sl].astype(np.float64) - centre
        r = np.linalg.norm(p, axis=1)
        el = np.degrees(np.arcsin(np.clip(p[:, 1] / np.maximum(r, 1e-9), -1, 1)))
        az = np.degrees(np.arctan2(lat * p[:, 0], p[:, 2]))
        shape = mesh.lid_shape
        opening = shape.upper(az) - shape.lower(az)
        centre_opening = float(shape.upper(np.array(0.0)) - shape.lower(np.array(0.0)))
        r_out = mesh.landmarks.lid_outer
        if upper:
            band = smoothstep(shape.upper(az) - 14.0, shape.upper(az) + 4.0, el) * (
                1.0 - smoothstep(45.0, 75.0, el)
            )
        else:
            band = (1.0 - smoothstep(shape.lower(az) - 4.0, shape.lower(az) + 14.0, el)) * (
                smoothstep(-75.0, -45.0, el)
            )
        w = (
            (1.0 - smoothstep(r_out + SKIN_FOLLOW[0], r_out + SKIN_FOLLOW[1], r))
            * band
            * np.clip(opening / centre_opening, 0.0, 1.0) ** 1.5
            * smoothstep(0.0, 0.6, p[:, 2])
        )
        new_el = np.radians(el + deg * w)
        a = np.radians(az)
        q = (
            np.stack(
                [lat * np.cos(new_el) * np.sin(a), np.sin(new_el), np.cos(new_el) * np.cos(a)],
                -1,
            )
            * r[:, None]
        )
        out = np.zeros_like(mesh.positions, dtype=np.float64)
        out[sl] = np.where((w > 0.0)[:, None], q - p, 0.0)
        return out


def nasolabial_line(
    y: np.ndarray, nose_tip_y: float, mouth_y: float, mouth_half_width: float
) -> np.ndarray:
    """|x| (cm) of the nasolabial line at height ``y``: from beside the nose wing, just
    below the tip, out and down to beyond the mouth corner (the fragment shader's fold)."""
    top, bottom = nose_tip_y - 0.5, mouth_y - 0.9
    t = np.clip((top - y) / (top - bottom), 0.0, 1.0)
    return 1.5 + (mouth_half_width + 0.8 - 1.5) * t + 0.3 * np.sin(np.pi * t)


def _angle_for_drop(chin: np.ndarray, drop: float) -> float:
    """Rotation angle (rad) about the x axis that lowers the point ``chin`` by ``drop``."""
    y0, z0 = chin[1], chin[2]
    a = drop / max(abs(z0), 1e-6)
    for _ in range(8):  # Newton on f(a) = y(a) - y0 + drop
        f = np.cos(a) * y0 - np.sin(a) * z0 - y0 + drop
        df = -np.sin(a) * y0 - np.cos(a) * z0
        a -= f / df
    return float(a)


def memberships(mesh: FaceMesh) -> dict[str, np.ndarray]:
    """Soft region masks for every vertex (1 inside, 0 outside, smooth at the borders)."""
    lm = mesh.landmarks
    p = mesh.positions.astype(np.float64)
    n = len(p)
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    head = np.zeros(n)
    head[mesh.part("head")] = 1.0
    my, mw = lm.mouth_y, lm.mouth_half_width
    ax = np.abs(x)

    # upper/lower of the mouth: a sharp split inside the mouth, widening past the
    # corners and slanting up towards the jaw joint so the cheeks stretch smoothly
    beyond = np.maximum(ax - (mw - 0.1), 0.0)
    pivot = lm.jaw_pivot
    slope = (pivot[1] + 0.5 - my) / (5.6 - mw)
    boundary = my + np.clip(beyond, 0, None) * slope * smoothstep(0.0, 1.2, beyond)
    # the split softens over the last centimetre before each corner, so an open mouth
    # tapers to its corners instead of ending in a vertical wall (issue #10, round 3)
    corner = CORNER_TAPER * smoothstep(mw - 1.6, mw - 0.1, ax)
    width = 0.03 + corner + 0.55 * beyond
    upper = smoothstep(-width, width, y - boundary)
    # inside the mouth cavity, a vertex belongs to the half it faces
    lower = 1.0 - upper

    near_mouth = 1.0 - smoothstep(
        1.2, 3.0, np.hypot(np.maximum(ax - mw, 0.0) * 0.8, np.maximum(np.abs(y - my) - 1.2, 0.0))
    )
    behind = smoothstep(pivot[2] - 1.0, pivot[2] + 2.5, z)
    neck = smoothstep(-15.0, -12.2, y) + (1.0 - smoothstep(-15.0, -12.2, y)) * smoothstep(
        6.0, 8.5, z
    )
    # the jaw's own split is wider past the corners than the lips' (the cheek skin
    # stretches over centimetres when the mouth opens, the lips part at the slit)
    jaw_width = 0.03 + corner + 3.0 * beyond
    jaw_lower = 1.0 - smoothstep(-jaw_width, jaw_width, y - boundary)
    # nothing above the jaw joint turns with the jaw: the wide split past the corners
    # reached the temple (a weight of 0.23 at the outer brow point 4.5, which the open jaw
    # of fear pulled down by 0.2 cm)
    jaw_lower = jaw_lower * (1.0 - smoothstep(pivot[1] - 0.5, pivot[1] + 1.5, y))
    jaw = jaw_lower * behind * np.clip(neck, 0, 1) * head

    # the brows part over a wider midline band: drawn together (AU4) they squeeze the
    # glabella between them, which a 1 cm band folds
    brow_left = smoothstep(-0.9, 0.9, x)
    # the brows' skin: off below eye + 0.35 cm (the lids' skin stays with the lids), full
    # from eye + 1.45 cm (just under the inner brow): a ramp wide enough that a full
    # brow lowering compresses the skin under the brow without folding it
    upper_face = smoothstep(lm.eye_left[1] + 0.35, lm.eye_left[1] + 1.45, y)
    mid_face = (1.0 - smoothstep(lm.eye_left[1] - 0.9, lm.eye_left[1] + 0.2, y)) * upper
    chin = lower * (1.0 - smoothstep(my - 1.2, my - 0.6, y)) * head
    nose = (
        (1.0 - smoothstep(2.0, 2.8, ax))
        * smoothstep(my + 0.7, my + 1.4, y)
        * (1.0 - smoothstep(0.6, 1.4, y))
        * head
    )
    out = {
        "upper_lip": upper * head * near_mouth,
        "lower_lip": lower * head * near_mouth,
        "lips": head * near_mouth,
        "jaw": jaw,
        "chin": chin,
        "brow_l": upper_face * brow_left * head,
        "brow_r": upper_face * (1.0 - brow_left) * head,
        "cheek_l": mid_face * smoothstep(0.8, 1.6, x) * head,
        "cheek_r": mid_face * smoothstep(0.8, 1.6, -x) * head,
        "nose": nose,
    }
    for name in ("eye_l", "eye_r", "lid_upper_l", "lid_lower_l", "lid_upper_r", "lid_lower_r"):
        m = np.zeros(n)
        m[mesh.part(name)] = 1.0
        out[name] = m
    # the lower teeth and the tongue ride on the jaw
    for name in ("teeth_lower", "tongue"):
        out["jaw"][mesh.part(name)] = 1.0
        out["lower_lip"][mesh.part(name)] = 0.0
    for v in out.values():
        v.setflags(write=False)
    return out


def build_rig(mesh: FaceMesh) -> Rig:
    fp_index = locate(mesh)
    fp = {k: mesh.positions[i].astype(np.float64) for k, i in fp_index.items()}
    return Rig(mesh, fp_index, FAPU.from_points(fp), memberships(mesh))
