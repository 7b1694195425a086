"""Camera framing for the face: the named views and the projection."""

from __future__ import annotations

import numpy as np

#: View name -> camera azimuth in degrees (positive: the camera moves to the face's left).
VIEWS: dict[str, float] = {"front": 0.0, "three-quarter": 35.0}

#: Where the camera looks (cm, face coordinates), how far it stands and its vertical field of view.
TARGET = np.array([0.0, -0.6, 1.5])
DISTANCE = 100.0
FOV_Y = 15.5


def check_view(view: str) -> str:
    if view not in VIEWS:
        raise ValueError(f"unknown view '{view}'; expected one of: {', '.join(VIEWS)}")
    return view


def view_matrix(view: str) -> np.ndarray:
    """World-to-camera matrix (4x4, float64) for a named view."""
    az = np.radians(VIEWS[check_view(view)])
    eye = TARGET + DISTANCE * np.array([np.sin(az), 0.04, np.cos(az)])
    f = TARGET - eye
    f /= np.linalg.norm(f)
    r = np.cross(f, [0.0, 1.0, 0.0])
    r /= np.linalg.norm(r)
    u = np.cross(r, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = r, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def projection(aspect: float, near: float | None = None, far: float | None = None) -> np.ndarray:
    """Perspective projection; for portrait viewports the horizontal field is kept instead."""
    near = DISTANCE - 30.0 if near is None else near
    far = DISTANCE + 30.0 if far is None else far
    fy = np.radians(FOV_Y)
    if aspect < 0.62:
        fy = 2.0 * np.arctan(np.tan(fy / 2.0) * 0.62 / aspect)
    t = 1.0 / np.tan(fy / 2.0)
    m = np.zeros((4, 4))
    m[0, 0] = t / aspect
    m[1, 1] = t
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2.0 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def pose_matrix(pose: tuple[float, float, float] | None) -> np.ndarray:
    """The head rotation of the vertex shader, for (pitch down, yaw left, roll right) in radians."""
    if pose is None:
        return np.eye(3)
    p, y, r = (float(a) for a in pose)
    cp, sp, cy, sy, cr, sr = np.cos(p), np.sin(p), np.cos(y), np.sin(y), np.cos(r), np.sin(r)
    rx = np.array([[1, 0, 0], [0, cp, sp], [0, -sp, cp]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cr, -sr, 0], [sr, cr, 0], [0, 0, 1]])
    return ry @ rx @ rz
