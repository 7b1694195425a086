"""The living-head channels: a blink amount and a gaze direction (renderer inputs).

The session will schedule blinks and gaze shifts; the renderer only takes the
current values. ``blink`` in [0, 1] closes both upper lids over the eyeball,
from wherever the expression holds them to the lower lid's margin at 1 (a
rotation of the lid shell over the eyeball sphere, folding towards its far
edge under the skin, so the lid never cuts into the eyeball and never uncovers
the eye opening). ``gaze`` (yaw, pitch) in degrees rotates
both eyeballs about their centres; the upper lids follow the pitch by
``LID_FOLLOW`` of it (lid-gaze coupling), never past the lower lid. Blink 0 and
gaze (0, 0) leave the face exactly as without these channels (the shader skips
the step). :func:`apply_eyes` is the CPU reference of the vertex shader's
``eyes()``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from experiment.face.head import Landmarks
    from experiment.face.model import FaceModel

#: How much of the gaze pitch the upper lids follow (at the lid centre).
LID_FOLLOW = 0.4

#: Elevation (deg) of the upper lid shell's far edge, under the skin (``parts.eyelid``).
#: A blink folds the lid: rigid from the margin to 35 % of the way to this edge, then
#: less and less, the edge itself fixed, so the shell never uncovers the eye opening.
UPPER_LID_FAR = 88.0

#: The gaze range the renderer accepts (degrees, each axis).
GAZE_LIMIT = 45.0


@dataclass(frozen=True, slots=True)
class EyeState:
    blink: float
    yaw: float  # degrees, + = towards the face's left
    pitch: float  # degrees, + = down

    @property
    def active(self) -> bool:
        return self.blink != 0.0 or self.yaw != 0.0 or self.pitch != 0.0


def check_eyes(blink: float, gaze: tuple[float, float]) -> EyeState:
    """Validated channels; raises ValueError for a blink outside [0, 1] or a wild gaze."""
    b = float(blink)
    if not (math.isfinite(b) and 0.0 <= b <= 1.0):
        raise ValueError(f"blink must be in [0, 1], found {blink!r}")
    try:
        yaw, pitch = (float(a) for a in gaze)
    except (TypeError, ValueError):
        raise ValueError(f"gaze must be (yaw, pitch) in degrees, found {gaze!r}") from None
    for a in (yaw, pitch):
        if not (math.isfinite(a) and abs(a) <= GAZE_LIMIT):
            raise ValueError(f"gaze angles must be within +-{GAZE_LIMIT:g} deg, found {gaze!r}")
    return EyeState(b, yaw, pitch)


def lid_travel(face: FaceModel, c: np.ndarray) -> tuple[float, float, float, float]:
    """The shown lid travel (degrees at the lid centre, + = closing) for C under the rule.

    Upper left, upper right, lower left, lower right (FAPs 19, 20, 21, 22).
    """
    if not np.any(c):
        return (0.0, 0.0, 0.0, 0.0)
    shown = face.fap_values(c)
    scale = face.fapu.IRISD / face.mesh.landmarks.lid_outer
    ul, ur, ll, lr = (math.degrees(shown.get(f, 0.0) * scale) for f in (19, 20, 21, 22))
    return (ul, ur, ll, lr)


def margin_contact(landmarks: Landmarks) -> float:
    """Degrees short of the margin lines at which the two rounded lid margins touch.

    Each margin is a half-round of radius ``(r_out - r_in) / 2`` bulging past its line
    (``parts.eyelid``), so closed lids stop two bulges apart.
    """
    rm = 0.5 * (landmarks.lid_outer - landmarks.lid_inner)
    return 2.0 * math.degrees(rm / (landmarks.lid_inner + rm))


def _meridian_rotate(v: np.ndarray, h: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Rotate rows of v by a (rad) about k = (-h_z, 0, h_x); positive a lifts h towards +y."""
    k = np.stack([-h[:, 2], np.zeros(len(h)), h[:, 0]], -1)
    ca, sa = np.cos(a)[:, None], np.sin(a)[:, None]
    dot = np.einsum("ij,ij->i", k, v)[:, None]
    return v * ca + np.cross(k, v) * sa + k * dot * (1.0 - ca)


def apply_eyes(
    face: FaceModel, positions: np.ndarray, c: np.ndarray, blink: float, gaze: tuple[float, float]
) -> np.ndarray:
    """CPU reference of the shader's ``eyes()``: blended positions -> with blink and gaze."""
    eyes = check_eyes(blink, gaze)
    out = np.array(positions, dtype=np.float64)
    if not eyes.active:
        return out.astype(np.float32)
    mesh = face.mesh
    lm = mesh.landmarks
    rest = mesh.positions.astype(np.float64)
    lat = np.where(rest[:, 0] > 0.0, 1.0, -1.0)
    centre = np.stack(
        [
            lat * lm.eye_left[0],
            np.full(len(lat), lm.eye_left[1]),
            np.full(len(lat), lm.eye_left[2]),
        ],
        -1,
    )
    for name in ("eye_l", "eye_r"):
        sl = mesh.part(name)
        q = out[sl] - centre[sl]
        cp, sp = math.cos(math.radians(eyes.pitch)), math.sin(math.radians(eyes.pitch))
        cy, sy = math.cos(math.radians(eyes.yaw)), math.sin(math.radians(eyes.yaw))
        y, z = cp * q[:, 1] - sp * q[:, 2], sp * q[:, 1] + cp * q[:, 2]
        x, z = cy * q[:, 0] + sy * z, -sy * q[:, 0] + cy * z
        out[sl] = centre[sl] + np.stack([x, y, z], -1)
    shape = mesh.lid_shape
    travel = lid_travel(face, c)
    contact = margin_contact(lm)
    centre_gap = float(shape.upper(np.array(0.0)) - shape.lower(np.array(0.0)))
    for name, k in (("lid_upper_l", 0), ("lid_upper_r", 1)):
        sl = mesh.part(name)
        az = mesh.aux[sl, 1].astype(np.float64)
        ratio = np.maximum((shape.upper(az) - shape.lower(az)) / centre_gap, 0.0)
        gap = (shape.upper(az) - travel[k] * ratio) - (shape.lower(az) + travel[k + 2] * ratio)
        gap = np.maximum(gap - contact, 0.0)
        follow = np.clip(LID_FOLLOW * eyes.pitch * ratio, -gap, gap)
        r0 = rest[sl] - centre[sl]
        el0 = np.degrees(np.arcsin(np.clip(r0[:, 1] / np.linalg.norm(r0, axis=1), -1.0, 1.0)))
        u = np.clip((el0 - shape.upper(az)) / (UPPER_LID_FAR - shape.upper(az)), 0.0, 1.0)
        t = np.clip((u - 0.35) / 0.65, 0.0, 1.0)
        fold = 1.0 - t * t * (3.0 - 2.0 * t)
        a = np.radians(follow + (gap - follow) * eyes.blink) * fold
        q = out[sl] - centre[sl]
        h = q * np.array([1.0, 0.0, 1.0]) + np.array([0.0, 0.0, 1e-9])
        h /= np.linalg.norm(h, axis=1, keepdims=True)
        out[sl] = centre[sl] + _meridian_rotate(q, h, -a)
    return out.astype(np.float32)
