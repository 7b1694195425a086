"""LSL: both outlets resolve on this machine, carry the session identity and deliver."""

from __future__ import annotations

import json
import os
from types import SimpleNamespace

import numpy as np
import pylsl

from experiment.streams.lsl import (
    FRAME_CHANNELS,
    LslStreams,
    display_rate,
    marker_text,
    session_identity,
)


def test_pylsl_loads_its_bundled_liblsl():
    import pylsl.lib

    assert pylsl.library_version() == 118  # liblsl 1.18
    assert os.path.dirname(pylsl.lib.lib._name) == os.path.dirname(pylsl.lib.__file__)


def test_identity_and_rate_from_session_json():
    # The shape session.json has at start (experiment/app/wiring.py).
    info = {
        "status": "running",
        "participant": "p01",
        "session": 2,
        "seed": 7,
        "protocol": {"name": "demo", "version": "1", "sha256": "abc", "file": "x.yaml"},
        "counterbalancing": {"cell": 3, "n_cells": 6},
        "start": None,
        "screen": [1280, 1024],
        "refresh_rate": 120.0,
        "frame_interval": 1 / 120,
    }
    assert session_identity(info) == {
        "participant": "p01",
        "session": "2",
        "protocol_name": "demo",
        "protocol_version": "1",
        "protocol_sha256": "abc",
        "seed": "7",
        "counterbalancing_cell": "3",
    }
    assert display_rate(info) == 120.0
    assert display_rate({**info, "refresh_rate": None, "frame_interval": 0.01}) == 100.0
    # a virtual display measured at 428 Hz, frames paced at 60: the rate used is 60
    assert display_rate({**info, "refresh_rate": 428.0, "frame_interval": 1 / 60}) == 60.0
    assert display_rate({"refresh_rate": 75.0}) == 75.0
    assert display_rate({"participant": "p01"}) == 60.0
    assert display_rate({"refresh_rate": True}) == 60.0


def test_marker_text_is_json_with_nan_as_null():
    text = marker_text({"kind": "answer", "value": np.int64(3), "rt": float("nan")})
    assert text == '{"kind":"answer","value":3,"rt":null}'


def _resolve(source: str) -> pylsl.StreamInfo:
    found = pylsl.resolve_byprop("source_id", source, timeout=5.0)
    assert len(found) == 1, f"stream {source} not resolved"
    return found[0]


def _pull(inlet: pylsl.StreamInlet, count: int) -> tuple[list, list]:
    samples, stamps = [], []
    for _ in range(50):  # bounded: at most 50 x 0.1 s
        chunk, ts = inlet.pull_chunk(timeout=0.1)
        samples += chunk
        stamps += ts
        if len(samples) >= count:
            break
    return samples, stamps


def test_streams_resolve_and_read(make_record):
    participant = f"lsltest{os.getpid()}"
    info = {
        "participant": participant,
        "session": "1",
        "protocol": {"name": "demo", "sha256": "f00d"},
        "refresh_rate": 60.0,
    }
    streams = LslStreams(include_participant=True)  # the protocol opted in
    streams.session_started(info)
    prefix = f"padlab:demo:{participant}:1"
    marker_in = pylsl.StreamInlet(_resolve(f"{prefix}:markers"))
    frame_in = pylsl.StreamInlet(_resolve(f"{prefix}:frames"))
    marker_in.open_stream(timeout=5.0)
    frame_in.open_stream(timeout=5.0)

    meta = frame_in.info(timeout=5.0)
    assert (meta.name(), meta.type(), meta.channel_count(), meta.nominal_srate()) == (
        "PADlab-frames",
        "PAD",
        19,
        60.0,
    )
    session = meta.desc().child("session")
    assert session.child_value("participant") == participant
    assert session.child_value("protocol_sha256") == "f00d"
    ch = meta.desc().child("channels").child("channel")
    labels = []
    while not ch.empty():
        labels.append(ch.child_value("label"))
        ch = ch.next_sibling()
    assert tuple(labels) == FRAME_CHANNELS
    mmeta = marker_in.info(timeout=5.0)
    assert mmeta.desc().child("session").child_value("participant") == participant

    trial = SimpleNamespace(index=1, agent="A", face="default", block="main", practice=False)
    streams.event(0.0, 0, "session_start", "first trial 1")  # the hook's marker covers it
    t0 = pylsl.local_clock()
    streams.event(pylsl.local_clock() - t0, 1, "trial_start", "{}")
    streams.trial_started(trial, "slow")
    records = [make_record(1, i, pylsl.local_clock() - t0) for i in range(20)]
    for rec in records:
        streams.frame(rec)
    streams.event(records[-1].time, 1, "pause", "space")
    streams.question_onset(trial, "emotion")
    answer_time = pylsl.local_clock() - t0
    streams.event(answer_time, 1, "answer", '{"question": "emotion"}')
    streams.answer(trial, "emotion", "joy", 1.25)
    streams.trial_ended({"trial": 1, "profile": "slow", "end_reason": "timeout"})
    streams.session_ended("complete")

    samples, stamps = _pull(frame_in, 20)
    assert len(samples) == 20
    np.testing.assert_allclose(
        samples[5], np.r_[0.25, -0.5, 0.75, records[5].n, records[5].c], atol=1e-7
    )
    # Timestamps are the session times moved onto the LSL clock (offset ~ t0).
    np.testing.assert_allclose(np.array(stamps) - [r.time for r in records], t0, atol=2e-3)

    markers, marker_stamps = _pull(marker_in, 7)
    parsed = [json.loads(m[0]) for m in markers]
    # session_start was held until the inlet connected, then sent first
    assert [m["kind"] for m in parsed] == [
        "session_start",
        "trial_start",
        "pause",
        "question_onset",
        "answer",
        "trial_end",
        "session_end",
    ]
    assert parsed[0]["participant"] == participant
    assert marker_stamps[0] < t0  # stamped when the session started, not when it was sent
    assert parsed[1] == {
        "kind": "trial_start",
        "trial": 1,
        "profile": "slow",
        "agent": "A",
        "face": "default",
        "block": "main",
        "practice": False,
    }
    assert parsed[4] == {
        "kind": "answer",
        "trial": 1,
        "question": "emotion",
        "value": "joy",
        "rt": 1.25,
    }
    # The answer marker carries its event's time; the pause marker too.
    assert abs(marker_stamps[4] - (answer_time + t0)) < 2e-3
    assert abs(marker_stamps[2] - (records[-1].time + t0)) < 2e-3
    assert streams.close() == "LSL: 20 frames on PADlab-frames, 7 markers on PADlab-markers"


def test_close_without_session_opens_nothing():
    assert LslStreams().close() == "LSL: no session started, no outlets opened"


def test_frames_before_session_start_are_ignored(make_record):
    streams = LslStreams()
    streams.frame(make_record(1, 0, 0.0))
    assert streams.n_frames == 0


def test_no_personal_metadata_without_opt_in():
    """Issue #13 item 8: participant, seed, host and start stay home unless opted in."""
    info = {
        "participant": "p-secret",
        "session": "2",
        "seed": 123,
        "host": "lab-pc",
        "start": "2026-01-01T00:00:00Z",
        "protocol": {"name": "demo", "sha256": "f00d"},
        "refresh_rate": 60.0,
    }
    assert session_identity(info, include_participant=False) == {
        "session": "2",
        "protocol_name": "demo",
        "protocol_sha256": "f00d",
    }
    streams = LslStreams()
    streams.session_started(info)
    found = pylsl.resolve_byprop("source_id", "padlab:demo:-:2:frames", timeout=5.0)
    assert found
    meta = pylsl.StreamInlet(found[0]).info(timeout=5.0)
    session = meta.desc().child("session")
    assert session.child_value("participant") == "" and session.child_value("host") == ""
    assert session.child_value("session") == "2"
    streams.close()


class FakeOutlet:
    def __init__(self):
        self.consumers, self.pushed = False, []

    def have_consumers(self):
        return self.consumers

    def push_sample(self, sample, stamp):
        self.pushed.append((sample[0], stamp))


def test_markers_are_held_until_the_first_consumer_then_sent_in_order():
    from experiment.streams.lsl import MarkerHold

    outlet, hold = FakeOutlet(), MarkerHold(limit=3)
    for k in range(5):  # no consumer yet: held, the first three kept
        hold.push(outlet, f"m{k}", 10.0 + k)
    hold.release(outlet)
    assert outlet.pushed == [] and len(hold.pending) == 3
    outlet.consumers = True
    hold.push(outlet, "m5", 15.0)
    assert outlet.pushed == [("m0", 10.0), ("m1", 11.0), ("m2", 12.0), ("m5", 15.0)]
    outlet.consumers = False  # once one has connected, nothing is held any more
    hold.push(outlet, "m6", 16.0)
    assert outlet.pushed[-1] == ("m6", 16.0)
