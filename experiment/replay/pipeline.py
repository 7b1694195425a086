"""Replay one trial: recorded frames → video frames → face (+ panel) → writer."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from experiment.files.errors import UsageError
from experiment.replay.panel import Panel
from experiment.replay.render import CachedRenderer, FrameRenderer
from experiment.replay.session import TrialFrames, load_trial, session_label
from experiment.replay.timeline import default_fps, display_interval, video_indices
from experiment.replay.writers import check_output, open_writer

#: Makes the renderer for (face name, image size in pixels).
RendererFactory = Callable[[str, int], FrameRenderer]


@dataclass(frozen=True)
class ReplayOptions:
    """How to replay: video rate (None = display rate; GIF 25), face size, panel, overwrite."""

    fps: float | None = None
    size: int = 360
    panel: bool = False
    overwrite: bool = False
    progress: bool = True
    face: str | None = None  # None = the face the trial used


@dataclass(frozen=True)
class ReplayResult:
    out: str
    frames: int
    fps: float
    duration: float  # seconds of video
    face: str
    note: str = ""


def check_options(options: ReplayOptions) -> None:
    """UsageError for a size or rate out of range."""
    if not 16 <= options.size <= 4096 or options.size % 2:
        raise UsageError(
            f"--size: expected an even number of pixels in 16..4096, found {options.size}"
        )
    if options.fps is not None and not 0 < options.fps <= 240:
        raise UsageError(f"--fps: expected a rate in (0, 240], found {options.fps}")


def panel_title(frames: TrialFrames) -> str:
    """``trial 3 · fast (agent B)``; the agent is left out when it is named after the profile."""
    title = f"trial {frames.trial} · {frames.profile or '?'}"
    if frames.agent and frames.agent != frames.profile:
        title += f" (agent {frames.agent})"
    return title


def compose(face: np.ndarray, panel: Panel | None, trial: TrialFrames, i: int) -> np.ndarray:
    """The face image, with the panel for recorded frame ``i`` on its right."""
    if panel is None:
        return face
    side = panel.draw(trial.pad[i], trial.n[i], trial.c[i], trial.time[i] - trial.time[0])
    return np.concatenate([face, side], axis=1)


def replay_trial(
    session_dir: str | Path,
    trial: int,
    out: str,
    make_renderer: RendererFactory,
    options: ReplayOptions = ReplayOptions(),
) -> ReplayResult:
    """Re-render ``trial`` of a session folder into ``out`` (FILE.mp4, FILE.gif or DIR/)."""
    check_options(options)
    kind = check_output(out, options.overwrite)
    frames = load_trial(session_dir, trial)
    interval = display_interval(frames.time, frames.dt)
    fps = options.fps or default_fps(interval, f".{kind}")
    indices = video_indices(frames.time, interval, fps)
    face = options.face or frames.face
    panel = None
    if options.panel:
        panel = Panel(
            options.size,
            panel_title(frames),
            session_label(Path(session_dir)),
            frames.duration + interval,
        )
    renderer = CachedRenderer(make_renderer(face, options.size))
    writer = open_writer(out, fps, options.overwrite)
    try:
        for i in _progress(indices, options.progress, f"trial {trial}"):
            image = compose(renderer.render(frames.c[i], frames.life[i]), panel, frames, int(i))
            writer.append(image, float(frames.time[i]), int(frames.frame[i]))
    except BaseException:
        writer.abort()
        raise
    finally:
        renderer.close()
    writer.close()
    return ReplayResult(out, len(indices), fps, len(indices) / fps, face, frames.note)


def _progress(items: np.ndarray, enabled: bool, label: str):
    """``items`` with a tqdm bar on stderr when enabled (hidden when stderr is not a TTY)."""
    if not enabled:
        return items
    from tqdm import tqdm

    return tqdm(items, desc=label, unit="frame", disable=None, leave=False)
