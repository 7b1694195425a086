"""A tiny session folder that follows the data contract, and a stand-in face renderer."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from experiment.record import FRAME_COLUMNS, TRIAL_COLUMNS

PROTOCOL_YAML = """\
name: tiny
version: "1"
seed: 1
agents:
  A: {profile: fast, face: default}
  B: {profile: slow, face: other}
blocks:
  - name: main
    agents: [A, B]
"""


def trial_frames(trial: int, count: int, t0: float, step: float = 1 / 60) -> list[list]:
    """Rows of frames.csv: C ramps up from 0 by 0.05 per frame on emotion ``frame % 8``."""
    rows = []
    for k in range(count):
        c = np.zeros(8)
        if k:
            c[k % 8] = min(1.0, 0.05 * k)
        n = c.copy()
        rows.append(
            [
                trial,
                k,
                t0 + k * step,
                step,
                t0 + k * step - 0.004,
                0.1,
                0.2,
                0.3,
                0,
                0.1 * (k % 10),
                -0.2,
                0.3,
                *n,
                *n,
                *c,
                0.0,
                0.0,
                0.0,
                0.0,
            ]
        )  # the agent-life columns: life off
    return rows


def write_session(
    folder: Path, frames: list[list], trials: list[dict], torn_tail: str = ""
) -> Path:
    """Write session.json, protocol.yaml, trials.csv and frames.csv into ``folder``."""
    folder.mkdir(parents=True)
    (folder / "session.json").write_text(
        json.dumps(
            {
                "status": "complete",
                "participant": "p01",
                "session": "1",
                "protocol": {"name": "tiny", "sha256": "00"},
            }
        )
    )
    (folder / "protocol.yaml").write_text(PROTOCOL_YAML)
    lines = [",".join(TRIAL_COLUMNS)]
    for t in trials:
        lines.append(",".join(str(t.get(c, "")) for c in TRIAL_COLUMNS))
    (folder / "trials.csv").write_text("\n".join(lines) + "\n")
    body = "\n".join(
        ",".join(f"{v:.10g}" if isinstance(v, float) else str(v) for v in r) for r in frames
    )
    (folder / "frames.csv").write_text(",".join(FRAME_COLUMNS) + "\n" + body + "\n" + torn_tail)
    return folder


@pytest.fixture
def session(tmp_path) -> Path:
    """Trial 1 (agent A, 6 frames) and trial 2 (agent B, 12 frames), both complete."""
    frames = trial_frames(1, 6, 1.0) + trial_frames(2, 12, 5.0)
    trials = [
        {"trial": 1, "profile": "fast", "agent": "A", "n_frames": 6},
        {"trial": 2, "profile": "slow", "agent": "B", "n_frames": 12},
    ]
    return write_session(tmp_path / "ses-1", frames, trials)


class BandRenderer:
    """Stand-in face: eight horizontal bands, band i has grey level round(255 C_i)."""

    def __init__(self, face: str, size: int):
        self.face, self.size = face, size
        self.closed = False

    def render(self, c: np.ndarray) -> np.ndarray:
        levels = np.round(np.clip(c, 0, 1) * 255).astype(np.uint8)
        rows = np.repeat(levels, -(-self.size // 8))[: self.size]
        return np.repeat(rows[:, None, None], self.size, axis=1).repeat(3, axis=2)

    def close(self) -> None:
        self.closed = True


def decode_bands(image: np.ndarray) -> np.ndarray:
    """The C vector (to 1/255) a BandRenderer image shows, read from its band centres."""
    size = image.shape[0]
    band = -(-size // 8)
    return image[band // 2 :: band, 0, 0][:8] / 255.0


@pytest.fixture
def band_renderers():
    """A renderer factory for replay_trial that keeps the renderers it made."""
    made: list[BandRenderer] = []

    def factory(face: str, size: int) -> BandRenderer:
        made.append(BandRenderer(face, size))
        return made[-1]

    factory.made = made
    return factory


@pytest.fixture
def decode():
    """``decode(image)``: the C vector a BandRenderer image shows."""
    return decode_bands


@pytest.fixture
def frames_for():
    """``frames_for(trial, count, t0, step=1/60)``: frames.csv rows of one trial."""
    return trial_frames


@pytest.fixture
def make_session():
    """``make_session(folder, frames, trials, torn_tail="")``: write a session folder."""
    return write_session
