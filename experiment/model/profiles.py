"""Expressive profiles: per-emotion attack rate, decay rate and curve.

A profile file (``profiles/<name>.yaml``) gives ``name``, ``description`` and
values at three levels, the most specific winning::

    defaults:            # every emotion
      inc: 0.3
      dec: 0.3
      curve: linear      # or a list of [x, y] control points
    groups:              # by valence (sign of the corner's pleasure)
      positive: {inc: 0.05}
    emotions:            # one emotion
      joy: {curve: [[0, 0], [0.2, 0.9], [1, 1]]}

Each emotion must end up with ``inc`` and ``dec`` in (0, 1] and a valid curve.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any

from experiment.files.checks import Checker
from experiment.files.errors import suggest
from experiment.files.paths import profiles_dir, resolve_named
from experiment.files.yamlio import Key, load_located
from experiment.model.curves import LINEAR, BezierCurve, control_point_problems
from experiment.model.pad import EMOTIONS, NEGATIVE, POSITIVE

FIELDS = ("inc", "dec", "curve")
GROUPS: Mapping[str, tuple[str, ...]] = MappingProxyType(
    {"negative": NEGATIVE, "positive": POSITIVE}
)
CURVE_NAMES: Mapping[str, tuple[tuple[float, float], ...]] = MappingProxyType({"linear": LINEAR})


@dataclass(frozen=True)
class EmotionProfile:
    """How one emotion reacts: attack rate, decay rate (per 1/60 s, x10) and curve."""

    inc: float
    dec: float
    curve: BezierCurve


@dataclass(frozen=True)
class Profile:
    """A resolved expressive profile: one :class:`EmotionProfile` per emotion."""

    name: str
    description: str
    emotions: Mapping[str, EmotionProfile]
    source: str = "built-in"

    def __post_init__(self) -> None:
        missing = [e for e in EMOTIONS if e not in self.emotions]
        if missing:
            raise ValueError(f"profile {self.name!r} lacks emotions: {', '.join(missing)}")
        object.__setattr__(
            self, "emotions", MappingProxyType({e: self.emotions[e] for e in EMOTIONS})
        )

    def ordered(self) -> tuple[EmotionProfile, ...]:
        """The emotions' settings in canonical order."""
        return tuple(self.emotions[e] for e in EMOTIONS)


def looks_like(path: Path, data: Any) -> bool:
    """Validator detection: a mapping with profile keys (and no protocol keys)."""
    return (
        isinstance(data, dict)
        and bool({"defaults", "groups", "emotions"} & set(data))
        and "blocks" not in data
        and not _is_corner_table(data)
    )


def _is_corner_table(data: dict) -> bool:
    return (
        set(data) == {"emotions"}
        and isinstance(data["emotions"], dict)
        and all(isinstance(v, list) for v in data["emotions"].values())
    )


def resolve_profile_path(name_or_path: str | Path) -> Path:
    """``profiles/<name>.yaml`` for a bare name, else the path itself."""
    return resolve_named(name_or_path, profiles_dir(), ".yaml", "profile")


def load_profile(name_or_path: str | Path) -> Profile:
    """Load and validate a profile by name (``profiles/NAME.yaml``) or path."""
    path = resolve_profile_path(name_or_path)
    data, loc = load_located(path)
    ck = Checker(loc)
    profile = _build(data, ck, str(path))
    ck.done()
    assert profile is not None  # done() raised otherwise
    return profile


def validate_file(path: Path) -> None:
    load_profile(path)


def available_profiles() -> list[Path]:
    return sorted(profiles_dir().glob("*.yaml"))


# -- building ------------------------------------------------------------------


def _build(data: Any, ck: Checker, source: str) -> Profile | None:
    top = ck.mapping(data, ())
    if top is None:
        return None
    ck.keys(top, (), required=("name", "description"), optional=("defaults", "groups", "emotions"))
    name = ck.string(top.get("name"), ("name",)) if "name" in top else None
    stem = Path(source).stem
    if name is not None and name != stem:
        # Protocols and the data refer to a profile by its file name: keep them one.
        ck.error(
            ("name",),
            f"expected '{stem}' (the file name, which protocols and the data "
            f"use), found '{name}'; rename the file or the profile",
        )
    desc = ck.string(top.get("description"), ("description",)) if "description" in top else None
    layers = _layers(top, ck)
    resolved: dict[str, EmotionProfile] = {}
    for emotion in EMOTIONS:
        settings = _resolve(emotion, layers, ck)
        if settings is not None:
            resolved[emotion] = settings
    if ck.problems or name is None or desc is None:
        return None
    return Profile(name, desc.strip(), resolved, source)


def _layers(top: Mapping[str, Any], ck: Checker) -> list[tuple[Key, Mapping[str, Any], tuple]]:
    """(key path, settings mapping, emotions it applies to), least specific first."""
    layers: list[tuple[Key, Mapping[str, Any], tuple]] = []
    if "defaults" in top:
        m = ck.mapping(top["defaults"], ("defaults",))
        if m is not None:
            layers.append((("defaults",), _fields(m, ("defaults",), ck), EMOTIONS))
    for section, table in (("groups", GROUPS), ("emotions", {e: (e,) for e in EMOTIONS})):
        if section not in top:
            continue
        m = ck.mapping(top[section], (section,))
        for key, value in (m or {}).items():
            path: Key = (section, key)
            if key not in table:
                what = "valence group" if section == "groups" else "emotion"
                ck.error(
                    path,
                    f"unknown {what} '{key}'{suggest(key, table)}; "
                    f"expected one of: {', '.join(table)}",
                    key=True,
                )
                continue
            sub = ck.mapping(value, path)
            if sub is not None:
                layers.append((path, _fields(sub, path, ck), table[key]))
    return layers


def _fields(m: Mapping[str, Any], path: Key, ck: Checker) -> dict[str, Any]:
    """Validate the ``inc``/``dec``/``curve`` entries of one settings mapping."""
    ck.keys(m, path, optional=FIELDS)
    out: dict[str, Any] = {}
    for rate in ("inc", "dec"):
        if rate in m:
            v = ck.number(m[rate], (*path, rate), low=0.0, high=1.0, low_open=True)
            if v is not None:
                out[rate] = float(v)
    if "curve" in m:
        curve = _curve(m["curve"], (*path, "curve"), ck)
        if curve is not None:
            out["curve"] = curve
    return out


def _curve(value: Any, path: Key, ck: Checker) -> BezierCurve | None:
    if isinstance(value, str):
        if value in CURVE_NAMES:
            return BezierCurve(CURVE_NAMES[value])
        ck.choice(value, path, tuple(CURVE_NAMES))
        return None
    items = ck.sequence(value, path, min_len=2)
    if items is None:
        return None
    points: list[tuple[float, float]] = []
    for i, item in enumerate(items):
        if not (isinstance(item, list) and len(item) == 2):
            ck.error((*path, i), f"expected a control point [x, y], found {item!r}")
            continue
        x, y = (ck.number(v, (*path, i, j)) for j, v in enumerate(item))
        if x is not None and y is not None:
            points.append((float(x), float(y)))
    if len(points) != len(items):
        return None
    problems = control_point_problems(points)
    for index, message in problems:
        ck.error(path if index is None else (*path, index), message)
    return None if problems else BezierCurve(tuple(points))


def _resolve(emotion: str, layers: list, ck: Checker) -> EmotionProfile | None:
    found: dict[str, Any] = {}
    for _path, fields, applies in layers:
        if emotion in applies:
            found.update(fields)
    missing = [f for f in FIELDS if f not in found]
    if missing:
        if not ck.problems:
            group = "positive" if emotion in POSITIVE else "negative"
            ck.error(
                (),
                f"emotion '{emotion}' has no {' or '.join(missing)}: give it under "
                f"emotions.{emotion}, groups.{group} or defaults",
            )
        return None
    return EmotionProfile(found["inc"], found["dec"], found["curve"])
