"""The profile file being edited, round-tripped with its comments and key order.

:class:`ProfileDocument` holds the file's YAML tree (``ruamel.yaml`` round-trip
mode, so comments, key order and flow-style lists survive a save) and answers
for each emotion the ``inc``, ``dec`` and curve it resolves to, with the same
precedence as :mod:`experiment.model.profiles` (``emotions.<e>``, then
``groups.<valence>``, then ``defaults``). Edits write to the most specific
level; :meth:`ProfileDocument.save` validates the text with the checks of
``padlab validate`` before it replaces the file.
"""

from __future__ import annotations

import copy
import io
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ruamel.yaml import YAML
from ruamel.yaml.comments import CommentedMap, CommentedSeq

from experiment.designer.saving import save_validated
from experiment.files.validate import validate_path
from experiment.model.curves import BezierCurve
from experiment.model.pad import EMOTIONS
from experiment.model.profiles import CURVE_NAMES, GROUPS, EmotionProfile, Profile

#: Where :meth:`ProfileDocument.copy_to_group` can copy: the valence groups and "all".
TARGETS: tuple[str, ...] = (*GROUPS, "all")
FIELDS = ("inc", "dec", "curve")


def _yaml() -> YAML:
    y = YAML(typ="rt")
    y.preserve_quotes = True
    y.width = 100
    y.indent(mapping=2, sequence=4, offset=2)
    return y


def group_of(emotion: str) -> str:
    """The valence group (``negative`` or ``positive``) an emotion belongs to."""
    return next(g for g, members in GROUPS.items() if emotion in members)


def curve_node(points: Sequence[Sequence[float]]) -> CommentedSeq:
    """A flow-style ``[[x, y], ...]`` list, ints where the value is whole."""

    def num(v: float) -> float | int:
        return int(v) if float(v).is_integer() else float(v)

    outer = CommentedSeq()
    for x, y in points:
        inner = CommentedSeq([num(x), num(y)])
        inner.fa.set_flow_style()
        outer.append(inner)
    outer.fa.set_flow_style()
    return outer


class ProfileDocument:
    """One profile file's YAML tree with resolution and edits."""

    def __init__(self, data: CommentedMap, path: Path | None = None):
        if not isinstance(data, CommentedMap):
            raise TypeError("expected a YAML mapping at the top of the profile")
        self.data = data
        self.path = path

    # -- loading -----------------------------------------------------------
    @classmethod
    def from_text(cls, text: str, path: Path | None = None) -> ProfileDocument:
        return cls(_yaml().load(text), path)

    @classmethod
    def load(cls, path: str | Path) -> ProfileDocument:
        """Read a profile file; it is validated first (``padlab validate``'s checks)."""
        path = Path(path)
        validate_path(path, "profile")
        return cls.from_text(path.read_text(encoding="utf-8"), path)

    # -- reading -----------------------------------------------------------
    @property
    def name(self) -> str:
        return str(self.data.get("name", ""))

    @property
    def description(self) -> str:
        return str(self.data.get("description", "")).strip()

    def _layers(self, emotion: str) -> list[Any]:
        """Settings mappings for ``emotion``, most specific first."""
        out = []
        for section, key in (("emotions", emotion), ("groups", group_of(emotion))):
            m = self.data.get(section) or {}
            if isinstance(m.get(key), dict):
                out.append(m[key])
        if isinstance(self.data.get("defaults"), dict):
            out.append(self.data["defaults"])
        return out

    def value(self, emotion: str, field: str) -> Any:
        for layer in self._layers(emotion):
            if field in layer:
                return layer[field]
        raise KeyError(f"emotion '{emotion}' has no {field}")

    def rate(self, emotion: str, field: str) -> float:
        return float(self.value(emotion, field))

    def points(self, emotion: str) -> tuple[tuple[float, float], ...]:
        curve = self.value(emotion, "curve")
        if isinstance(curve, str):
            return CURVE_NAMES[curve]
        return tuple((float(x), float(y)) for x, y in curve)

    def emotion_profile(self, emotion: str) -> EmotionProfile:
        return EmotionProfile(
            self.rate(emotion, "inc"), self.rate(emotion, "dec"), BezierCurve(self.points(emotion))
        )

    def profile(self) -> Profile:
        """The resolved :class:`Profile` the model runs (raises ValueError when invalid)."""
        source = str(self.path) if self.path else "designer"
        return Profile(
            self.name, self.description, {e: self.emotion_profile(e) for e in EMOTIONS}, source
        )

    # -- editing -------------------------------------------------------------
    def _section(self, name: str) -> CommentedMap:
        if not isinstance(self.data.get(name), dict):
            self.data[name] = CommentedMap()
        return self.data[name]

    def _entry(self, section: str, key: str) -> CommentedMap:
        m = self._section(section)
        if not isinstance(m.get(key), dict):
            m[key] = CommentedMap()
        return m[key]

    @staticmethod
    def _encode(field: str, value: Any) -> Any:
        if field == "curve":
            return curve_node(value)
        return round(float(value), 4)

    def set(self, emotion: str, field: str, value: Any) -> None:
        """Set ``emotions.<emotion>.<field>`` (a rate, or the curve's points)."""
        if field not in FIELDS:
            raise KeyError(f"unknown field '{field}'; expected one of {', '.join(FIELDS)}")
        self._entry("emotions", emotion)[field] = self._encode(field, value)

    def copy_to_group(
        self, emotion: str, target: str, fields: Sequence[str] = FIELDS
    ) -> tuple[str, ...]:
        """Give ``target`` (a valence group or ``all``) ``emotion``'s settings.

        The settings go to ``groups.<target>`` (``defaults`` for ``all``) and the
        more specific entries of those fields are removed so that they apply.
        Returns the emotions that now share the settings.
        """
        if target not in TARGETS:
            raise KeyError(f"unknown group '{target}'; expected one of {', '.join(TARGETS)}")
        values = {
            f: (self.points(emotion) if f == "curve" else self.rate(emotion, f)) for f in fields
        }
        members = EMOTIONS if target == "all" else GROUPS[target]
        dest = self._section("defaults") if target == "all" else self._entry("groups", target)
        for f, v in values.items():
            dest[f] = self._encode(f, v)
        self._drop(fields, members, groups=target == "all")
        return tuple(members)

    def _drop(self, fields: Sequence[str], members: Sequence[str], *, groups: bool) -> None:
        sections = [("emotions", m) for m in members]
        if groups:
            sections += [("groups", g) for g in GROUPS]
        for section, key in sections:
            table = self.data.get(section)
            entry = table.get(key) if isinstance(table, dict) else None
            if not isinstance(entry, dict):
                continue
            for f in fields:
                entry.pop(f, None)
            if not entry:
                del table[key]
            if not table:
                del self.data[section]

    # -- snapshots and text ----------------------------------------------------
    def snapshot(self) -> CommentedMap:
        return copy.deepcopy(self.data)

    def restore(self, snapshot: CommentedMap) -> None:
        self.data = copy.deepcopy(snapshot)

    def text(self) -> str:
        buf = io.StringIO()
        _yaml().dump(self.data, buf)
        return buf.getvalue()

    def save(self, path: str | Path | None = None) -> Path:
        """Write the file (``name`` follows the file name); validated before it is replaced.

        Raises :class:`InputError` (with the target file's name) when the text does
        not pass ``padlab validate``'s profile checks; the file is then untouched.
        """
        target = Path(path) if path is not None else self.path
        if target is None:
            raise ValueError("no file to save to: give a path")
        self.data["name"] = target.stem
        text = self.text()
        save_validated(text, target, "profile")
        self.path = target
        return target
