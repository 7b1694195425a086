"""The protocol's ``life:`` section: the agent's blinks, gaze shifts and breathing.

``life: off`` (or absent, or ``enabled: false``) is the paper's static face;
``life: on`` the defaults of :class:`experiment.life.LifeSettings`; a mapping sets
each part (see ``docs/protocols.md``). Every number is checked against
:data:`experiment.life.RANGES`, with the problem located in the file.
"""

from __future__ import annotations

from types import MappingProxyType
from typing import Any

from experiment.files.checks import Checker, describe
from experiment.life import RANGES, LifeSettings
from experiment.protocol.fields import Section, number_list

KEYS = (
    "enabled",
    "blink",
    "blink_interval",
    "blink_duration",
    "gaze",
    "gaze_amplitude",
    "fixation",
    "breathing",
    "breathing_rate",
    "breathing_amplitude",
)
_BOUNDS = MappingProxyType({name: (low, high) for name, low, high in RANGES})


def read_life(ck: Checker, value: Any) -> LifeSettings:
    """The life settings at the top-level ``life`` key (absent = off)."""
    d = LifeSettings()
    if value is None or isinstance(value, bool):
        return LifeSettings(enabled=bool(value))
    if isinstance(value, str) and value in ("on", "off"):
        return LifeSettings(enabled=value == "on")
    if not isinstance(value, dict):
        ck.error(
            ("life",),
            f"expected on, off or a mapping of {', '.join(KEYS)}; found {describe(value)}",
        )
        return d
    s = Section.of(ck, value, ("life",), optional=KEYS)
    interval = _range(ck, s, "blink_interval", d.blink_interval)
    duration = _number(s, "blink_duration", d.blink_duration)
    if duration > interval[0] / 2:
        s.error(
            "blink_duration",
            f"expected at most half the shortest blink interval "
            f"({interval[0] / 2:g} s), found {duration:g}",
        )
    return LifeSettings(
        enabled=s.boolean("enabled", True),
        blink=s.boolean("blink", d.blink),
        blink_interval=interval,
        blink_duration=duration,
        gaze=s.boolean("gaze", d.gaze),
        gaze_amplitude=_number(s, "gaze_amplitude", d.gaze_amplitude),
        fixation=_range(ck, s, "fixation", d.fixation),
        breathing=s.boolean("breathing", d.breathing),
        breathing_rate=_number(s, "breathing_rate", d.breathing_rate),
        breathing_amplitude=_number(s, "breathing_amplitude", d.breathing_amplitude),
    )


def _number(s: Section, key: str, default: float) -> float:
    low, high = _BOUNDS[key]
    return s.number(key, default, low=low, high=high)


def _range(ck: Checker, s: Section, key: str, default: tuple[float, float]) -> tuple[float, float]:
    """``[low, high]`` seconds within the key's bounds, low <= high."""
    if not s.has(key):
        return default
    low, high = _BOUNDS[key]
    got = number_list(ck, s.data[key], s.at(key), length=2, low=low, high=high)
    if got is None:
        return default
    if got[0] > got[1]:
        s.error(
            key,
            f"expected [shortest, longest] with shortest <= longest, "
            f"found [{got[0]:g}, {got[1]:g}]",
        )
        return default
    return (got[0], got[1])
