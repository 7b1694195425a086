"""The agent's life: seeded blinks, gaze shifts and breathing (see ``docs/face.md``).

A pure room: it imports only numpy. :class:`LifeSettings` is what the protocol's
``life:`` section holds; :class:`AgentLife` is one trial's schedule, a function of
the session seed, the trial number and the time since the trial's first frame,
and nothing else (not of the frame rate, not of when it is asked).
"""

from experiment.life.schedule import AgentLife, life_seed
from experiment.life.settings import LIFE_OFF, RANGES, LifeSettings

__all__ = ["LIFE_OFF", "RANGES", "AgentLife", "LifeSettings", "life_seed"]
