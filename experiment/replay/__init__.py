"""Replay a recorded trial headless: ``padlab replay SESSION --trial N --out FILE``.

See ``docs/replay.md``. The pieces: :mod:`.session` reads the trial from the
session folder, :mod:`.timeline` maps video frames to recorded frames,
:mod:`.render` draws the face, :mod:`.panel` the optional side panel, and
:mod:`.writers` the MP4/GIF/PNG output; :mod:`.pipeline` runs them.
"""

from experiment.replay.pipeline import ReplayOptions, ReplayResult, replay_trial
from experiment.replay.session import TrialFrames, load_trial

__all__ = ["ReplayOptions", "ReplayResult", "TrialFrames", "load_trial", "replay_trial"]
