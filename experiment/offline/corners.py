"""The corner sheet: what a participant sees at the eight PAD corners and the centre.

C at each corner comes from the real model (Act, the profile's curves, the
dynamics run until C settles); the face room only draws the tiles.
"""

from __future__ import annotations

import moderngl
import numpy as np

from experiment.face.model import FaceModel
from experiment.face.sheet import Tile, contact_sheet
from experiment.model.pad import Corners, load_corners
from experiment.model.profiles import Profile
from experiment.model.step import ExpressiveModel
from experiment.vocabulary import EMOTIONS

#: Simulated time step and limit when driving the model to a corner (s).
SETTLE_DT = 0.02
SETTLE_MAX_S = 300.0


def settled_c(model: ExpressiveModel, m: np.ndarray) -> np.ndarray:
    """C once the dynamics have converged with the stick held at PAD point ``m``."""
    model.reset()
    c = model.step(m, SETTLE_DT).c
    for _ in range(int(SETTLE_MAX_S / SETTLE_DT)):
        nxt = model.step(m, SETTLE_DT).c
        if np.max(np.abs(nxt - c)) < 1e-9:
            return nxt
        c = nxt
    return c


def _short(c: np.ndarray) -> str:
    parts = [f"{e} {v:.2f}" for e, v in zip(EMOTIONS, c, strict=True) if v >= 0.005]
    return ", ".join(parts) if parts else "C = 0"


def corner_tiles(profile: Profile, corners: Corners | None = None) -> list[Tile]:
    """What a participant sees under ``profile``: the eight cube corners and the centre.

    C at each corner is computed by the real model (Act, the profile's curves, the
    dynamics run until C settles), so a corner shows the blend of every emotion that
    profile gives there, not the single table.
    """
    corners = corners if corners is not None else load_corners()
    model = ExpressiveModel(profile, corners)
    centre = settled_c(model, np.zeros(3))
    tiles = [Tile(f"centre (0, 0, 0)\n{_short(centre)}", centre)]
    for i, emotion in enumerate(EMOTIONS):
        m = corners.vectors[i]
        c = settled_c(model, m)
        sign = " ".join(f"{'+' if v > 0 else '-'}{ax}" for v, ax in zip(m, "PAD", strict=True))
        tiles.append(Tile(f"{emotion} corner ({sign})\n{_short(c)}", c))
    return tiles


def corner_sheet(
    face: FaceModel,
    profile: Profile,
    *,
    tile: int = 384,
    view: str = "front",
    ctx: moderngl.Context | None = None,
    samples: int = 4,
) -> np.ndarray:
    """The corner sheet of ``profile``: centre and negative corners, then positive corners."""
    tiles = corner_tiles(profile)
    layout = [*tiles[:5], None, *tiles[5:]]
    legend = (
        f"{face.name}, profile {profile.name}: C at each corner of the PAD cube "
        f"after the dynamics settle, blend rule {face.blend_rule}; view {view}"
    )
    return contact_sheet(
        face, tile=tile, view=view, tiles=layout, ctx=ctx, samples=samples, legend=legend
    )
