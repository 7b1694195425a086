"""Lab Streaming Layer outlets: a marker stream and a per-frame stream.

Both outlets open when the session starts (that is when the display rate and
the session's identity are known) and carry that identity in their metadata
(``desc/session``; the participant ID, seed, host and start time only when the
protocol opts in with ``streams.include_participant: true``). Frame and event
samples are stamped with their session-clock time mapped onto the LSL clock;
see ``docs/streams.md``.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from typing import Any

import pylsl

from experiment import __version__
from experiment.model.pad import AXES, EMOTIONS
from experiment.record import FrameRecord, SessionObserver

#: Channels of the frame stream, in order.
FRAME_CHANNELS: tuple[str, ...] = (
    AXES + tuple(f"n_{e}" for e in EMOTIONS) + tuple(f"c_{e}" for e in EMOTIONS)
)
#: session.json keys (after flattening nested keys with "_") copied into the metadata.
IDENTITY_KEYS: tuple[str, ...] = (
    "participant",
    "session",
    "protocol",
    "protocol_name",
    "protocol_version",
    "protocol_sha256",
    "seed",
    "start",
    "counterbalancing_cell",
    "host",
)
#: Of those, the ones that identify a person, a machine or a moment: sent only when the
#: protocol opts in (``streams.include_participant: true``).
PERSONAL_KEYS: frozenset[str] = frozenset({"participant", "seed", "start", "host"})
FALLBACK_RATE = 60.0
#: events.csv kinds that have their own observer hook (and a richer marker from it): the
#: event only lends its time to the hook's marker.
HOOKED_KINDS = frozenset(
    {"session_start", "trial_start", "question_onset", "answer", "trial_end", "session_end"}
)


def flatten(info: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """``{"a": {"b": 1}}`` → ``{"a_b": 1}``; lists are kept as JSON text."""
    out: dict[str, Any] = {}
    for key, value in info.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping):
            out.update(flatten(value, f"{name}_"))
        elif isinstance(value, (list, tuple)):
            out[name] = json.dumps(list(value))
        else:
            out[name] = value
    return out


def session_identity(info: Mapping[str, Any], include_participant: bool = True) -> dict[str, str]:
    """The identity fields of a session.json mapping, as strings (no personal ones unless
    ``include_participant``)."""
    flat = flatten(info)
    keys = [k for k in IDENTITY_KEYS if include_participant or k not in PERSONAL_KEYS]
    return {k: str(flat[k]) for k in keys if k in flat and flat[k] is not None}


def _positive(value: Any) -> float | None:
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        if math.isfinite(value) and value > 0:
            return float(value)
    return None


def display_rate(info: Mapping[str, Any]) -> float:
    """The frame rate used (Hz): ``1 / frame_interval``, else ``refresh_rate``, else 60.

    ``frame_interval`` is the period frames are actually shown at: the measured
    refresh under vsync, the software pacing otherwise (a virtual display may
    measure hundreds of Hz while frames are paced at 60).
    """
    interval = _positive(info.get("frame_interval"))
    if interval is not None and 1e-3 < interval < 1:
        return 1.0 / interval
    rate = _positive(info.get("refresh_rate"))
    if rate is not None and 1 < rate < 1000:
        return rate
    return FALLBACK_RATE


def source_id(identity: Mapping[str, str], stream: str) -> str:
    """A source id stable across restarts of the same session (lets recorders reconnect)."""
    proto = identity.get("protocol_name") or identity.get("protocol", "")
    who = f"{identity.get('participant', '-')}:{identity.get('session', '')}"
    return f"padlab:{proto}:{who}:{stream}"


def _describe(info: pylsl.StreamInfo, identity: Mapping[str, str]) -> None:
    desc = info.desc()
    acq = desc.append_child("acquisition")
    acq.append_child_value("manufacturer", "PADlab")
    acq.append_child_value("version", __version__)
    ses = desc.append_child("session")
    for key, value in identity.items():
        ses.append_child_value(key, value)


def marker_info(identity: Mapping[str, str], name: str = "PADlab-markers") -> pylsl.StreamInfo:
    """StreamInfo of the marker stream: one JSON string per marker, irregular rate."""
    info = pylsl.StreamInfo(
        name, "Markers", 1, pylsl.IRREGULAR_RATE, pylsl.cf_string, source_id(identity, "markers")
    )
    _describe(info, identity)
    return info


def frame_info(
    identity: Mapping[str, str], rate: float, name: str = "PADlab-frames"
) -> pylsl.StreamInfo:
    """StreamInfo of the frame stream: PAD point, N and C (19 float32 channels)."""
    info = pylsl.StreamInfo(
        name, "PAD", len(FRAME_CHANNELS), rate, pylsl.cf_float32, source_id(identity, "frames")
    )
    _describe(info, identity)
    channels = info.desc().append_child("channels")
    for label in FRAME_CHANNELS:
        ch = channels.append_child("channel")
        ch.append_child_value("label", label)
        ch.append_child_value("type", "PAD" if label in AXES else label.split("_")[0].upper())
        ch.append_child_value("unit", "normalized")
    return info


def marker_text(marker: Mapping[str, Any]) -> str:
    """One marker as compact JSON (non-finite numbers become null, numpy scalars plain)."""

    def plain(value: Any) -> Any:
        if hasattr(value, "item"):
            value = value.item()
        if isinstance(value, float) and not math.isfinite(value):
            return None
        return value

    return json.dumps({k: plain(v) for k, v in marker.items()}, default=str, separators=(",", ":"))


class ClockMap:
    """Session clock → LSL clock: offset = the smallest ``local_clock() - t`` seen.

    Frame flip times are observed (each is reported just after the flip, so
    every sample over-estimates the offset by its reporting latency; the
    minimum is the best estimate and only ever gets better); event times are
    only mapped, since an event may be reported long after it happened.
    """

    def __init__(self) -> None:
        self.offset = math.inf

    def observe(self, t: float) -> float:
        """Update with a just-happened session time ``t``; return it on the LSL clock."""
        self.offset = min(self.offset, pylsl.local_clock() - t)
        return t + self.offset

    def map(self, t: float) -> float:
        """``t`` on the LSL clock with the current estimate (observing it if there is none)."""
        return t + self.offset if math.isfinite(self.offset) else self.observe(t)


#: While markers are held, the frame hook checks for a consumer this often (frames).
HOLD_CHECK_FRAMES = 30
#: At most this many markers are held for the first inlet (the oldest are kept).
HOLD_LIMIT = 10000


class MarkerHold:
    """Markers kept until the marker outlet has its first consumer, then pushed in order.

    LSL delivers to an inlet only what is pushed after it connected, so a
    ``session_start`` pushed as the outlet opens would reach no recorder.
    Held markers keep their own time stamps; once a consumer has connected,
    nothing is held any more (a recorder that connects later gets only what
    comes after it, as LSL does).
    """

    def __init__(self, limit: int = HOLD_LIMIT):
        self.limit = limit
        self.pending: list[tuple[str, float]] = []
        self.open = False  # a consumer has connected

    def push(self, outlet: pylsl.StreamOutlet, text: str, stamp: float) -> None:
        if not self.open:
            self.release(outlet)
        if self.open:
            outlet.push_sample([text], stamp)
        elif len(self.pending) < self.limit:
            self.pending.append((text, stamp))

    def release(self, outlet: pylsl.StreamOutlet) -> None:
        """Push what is held if a consumer has connected."""
        if self.open or not outlet.have_consumers():
            return
        self.open = True
        for text, stamp in self.pending:
            outlet.push_sample([text], stamp)
        self.pending.clear()


class LslStreams(SessionObserver):
    """Session observer that publishes the marker and frame outlets."""

    def __init__(self, include_participant: bool = False) -> None:
        self.include_participant = include_participant
        self._markers: pylsl.StreamOutlet | None = None
        self._frames: pylsl.StreamOutlet | None = None
        self._clock = ClockMap()
        self._stamps: dict[str, float] = {}  # kind -> LSL time of its event, for the hook
        self._held = MarkerHold()
        self.n_markers = 0
        self.n_frames = 0

    def session_started(self, info: dict[str, Any]) -> None:
        identity = session_identity(info, self.include_participant)
        self._markers = pylsl.StreamOutlet(marker_info(identity))
        self._frames = pylsl.StreamOutlet(frame_info(identity, display_rate(info)))
        self._mark({"kind": "session_start", **identity}, pylsl.local_clock())

    def _mark(self, marker: dict[str, Any], timestamp: float | None = None) -> None:
        """Push one marker, stamped ``timestamp``, else its event's time, else now.

        Until the first inlet connects, markers are held (with their stamps) and
        pushed, in order, as soon as one has: see :class:`MarkerHold`.
        """
        if self._markers is None:
            return
        if timestamp is None:
            timestamp = self._stamps.pop(marker["kind"], 0.0) or pylsl.local_clock()
        self._held.push(self._markers, marker_text(marker), timestamp)
        self.n_markers += 1

    def trial_started(self, trial: Any, profile_name: str) -> None:
        marker = {
            "kind": "trial_start",
            "trial": int(getattr(trial, "index", trial)),
            "profile": str(profile_name),
        }
        for key in ("agent", "face", "block", "practice"):
            if hasattr(trial, key):
                marker[key] = getattr(trial, key)
        self._mark(marker)

    def frame(self, record: FrameRecord) -> None:
        if self._frames is None:
            return
        sample = [
            record.pleasure,
            record.arousal,
            record.dominance,
            *record.n.tolist(),
            *record.c.tolist(),
        ]
        self._frames.push_sample(sample, self._clock.observe(record.time))
        self.n_frames += 1
        if self._markers is not None and self.n_frames % HOLD_CHECK_FRAMES == 0:
            self._held.release(self._markers)

    def event(self, time: float, trial: int, kind: str, detail: str) -> None:
        stamp = self._clock.map(time) if math.isfinite(time) else 0.0
        if kind in HOOKED_KINDS:
            self._stamps[kind] = stamp
        else:
            self._mark({"kind": kind, "trial": int(trial), "detail": detail}, stamp)

    def question_onset(self, trial: Any, question_id: str) -> None:
        self._mark(
            {
                "kind": "question_onset",
                "trial": int(getattr(trial, "index", trial)),
                "question": question_id,
            }
        )

    def answer(self, trial: Any, question_id: str, value: Any, rt: float) -> None:
        self._mark(
            {
                "kind": "answer",
                "trial": int(getattr(trial, "index", trial)),
                "question": question_id,
                "value": value,
                "rt": rt,
            }
        )

    def trial_ended(self, row: dict[str, Any]) -> None:
        keep = ("trial", "profile", "agent", "duration", "n_frames", "end_reason")
        self._mark({"kind": "trial_end", **{k: row[k] for k in keep if k in row}})

    def session_ended(self, status: str) -> None:
        self._mark({"kind": "session_end", "status": status})

    def close(self) -> str | None:
        if self._markers is None:
            return "LSL: no session started, no outlets opened"
        text = (
            f"LSL: {self.n_frames} frames on PADlab-frames, "
            f"{self.n_markers} markers on PADlab-markers"
        )
        self._markers = self._frames = None  # pylsl destroys the outlets when collected
        return text
