"""The settings of the agent's life (the protocol's ``life:`` section) and their ranges."""

from __future__ import annotations

from dataclasses import dataclass

#: The allowed ranges (inclusive) of each setting, for the protocol's validation.
RANGES: tuple[tuple[str, float, float], ...] = (
    ("blink_interval", 0.5, 60.0),  # s between blink onsets
    ("blink_duration", 0.05, 0.5),  # s, close + open
    ("gaze_amplitude", 0.0, 10.0),  # deg, largest distance of a fixation from straight ahead
    ("fixation", 0.1, 30.0),  # s a gaze direction is held
    ("breathing_rate", 0.05, 1.0),  # Hz
    ("breathing_amplitude", 0.0, 2.0),  # deg of head pitch
)


@dataclass(frozen=True)
class LifeSettings:
    """Blinks, gaze shifts and breathing; ``enabled=False`` is the paper's static face.

    Defaults follow the literature on spontaneous behaviour at rest: a blink every
    2-6 s lasting about 150 ms (Bentivoglio et al. 1997: 17 blinks/min at rest;
    closing about twice as fast as opening, Evinger et al. 1991); fixations of
    0.5-3 s joined by saccades of a few degrees (main sequence: ~21 + 2.2 ms/deg,
    Carpenter 1988); quiet breathing near 15 breaths/min (0.25 Hz) moving the head
    by a fraction of a degree.
    """

    enabled: bool = False
    blink: bool = True
    blink_interval: tuple[float, float] = (2.0, 6.0)
    blink_duration: float = 0.15
    gaze: bool = True
    gaze_amplitude: float = 3.0
    fixation: tuple[float, float] = (0.5, 3.0)
    breathing: bool = True
    breathing_rate: float = 0.25
    breathing_amplitude: float = 0.3

    def to_dict(self) -> dict[str, object]:
        """The protocol form (lists for the ranges), as ``protocol_to_yaml`` writes it."""
        return {
            "enabled": self.enabled,
            "blink": self.blink,
            "blink_interval": list(self.blink_interval),
            "blink_duration": self.blink_duration,
            "gaze": self.gaze,
            "gaze_amplitude": self.gaze_amplitude,
            "fixation": list(self.fixation),
            "breathing": self.breathing,
            "breathing_rate": self.breathing_rate,
            "breathing_amplitude": self.breathing_amplitude,
        }


#: The static face (no blink, no gaze shift, no breathing).
LIFE_OFF = LifeSettings()
