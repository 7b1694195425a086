"""OSC: the documented layout, received on loopback; nothing raises with no listener."""

from __future__ import annotations

import time
from types import SimpleNamespace

import numpy as np
import pytest
from pythonosc.osc_message import OscMessage
from pythonosc.osc_message_builder import OscMessageBuilder

from experiment.files.errors import UsageError
from experiment.streams.osc import (
    FRAME_ADDRESS,
    OscStream,
    OscTarget,
    pack_frame,
    parse_target,
)


def test_pack_frame_is_byte_identical_to_python_osc(make_record):
    rec = make_record(3, 17, 12.345678901234)
    builder = OscMessageBuilder(address=FRAME_ADDRESS)
    builder.add_arg(3)
    builder.add_arg(17)
    builder.add_arg(12.345678901234, OscMessageBuilder.ARG_TYPE_DOUBLE)
    for v in [0.25, -0.5, 0.75, *rec.n.tolist(), *rec.c.tolist()]:
        builder.add_arg(v, OscMessageBuilder.ARG_TYPE_FLOAT)
    assert pack_frame(rec) == builder.build().dgram


@pytest.mark.parametrize(
    "text, host, port",
    [
        ("9000", "127.0.0.1", 9000),
        (":9001", "127.0.0.1", 9001),
        ("192.168.1.20:7000", "192.168.1.20", 7000),
        ("engine.local:57120", "engine.local", 57120),
        ("[::1]:9000", "::1", 9000),
    ],
)
def test_parse_target(text, host, port):
    assert parse_target(text) == OscTarget(host, port)
    assert str(parse_target(text)) == (
        text if ":" in text and text[0] != ":" else f"127.0.0.1:{port}"
    )


@pytest.mark.parametrize("text", ["abc", "host:", "127.0.0.1:0", "x:70000", "x:9o00"])
def test_parse_target_rejects_bad_text(text):
    with pytest.raises(UsageError, match=r"--osc: expected HOST:PORT or PORT"):
        parse_target(text)


def _receive(sock, count: int) -> list[OscMessage]:
    return [OscMessage(sock.recv(4096)) for _ in range(count)]


def test_session_messages_arrive_with_documented_layout(listener, make_record):
    port = listener.getsockname()[1]
    stream = OscStream(OscTarget("127.0.0.1", port), include_participant=True)
    trial = SimpleNamespace(index=2, agent="A", face="default", profile="fast")
    stream.session_started(
        {"participant": "p01", "session": "1", "protocol": {"name": "demo", "sha256": "ab"}}
    )
    stream.event(9.9, 2, "trial_start", "{}")  # not sent: /padlab/trial/start says it
    stream.trial_started(trial, "fast")
    records = [make_record(2, i, 10.0 + i / 60) for i in range(5)]
    for rec in records:
        stream.frame(rec)
    stream.event(10.1, 2, "pause", "space")
    stream.trial_ended({"trial": 2, "end_reason": "timeout", "duration": 1.0})
    stream.session_ended("complete")
    summary = stream.close()

    msgs = _receive(listener, 10)
    assert [m.address for m in msgs] == (
        ["/padlab/session/start", "/padlab/trial/start"]
        + ["/padlab/frame"] * 5
        + ["/padlab/event", "/padlab/trial/end", "/padlab/session/end"]
    )
    assert msgs[0].params == ["p01", "1", "demo"]
    assert msgs[1].params == [2, "A", "fast", "default"]
    for msg, rec in zip(msgs[2:7], records, strict=True):
        trial_no, frame_no, t, *values = msg.params
        assert (trial_no, frame_no, t) == (2, rec.frame, rec.time)  # time is a double
        assert len(values) == 19
        expected = np.r_[0.25, -0.5, 0.75, rec.n, rec.c]
        np.testing.assert_allclose(values, expected, rtol=0, atol=1e-7)  # float32 rounding
    assert msgs[7].params == [10.1, 2, "pause", "space"]
    assert msgs[8].params == [2, "timeout"]
    assert msgs[9].params == ["complete"]
    assert summary == f"OSC to 127.0.0.1:{port}: 10 messages sent"


def test_no_listener_is_not_an_error(free_port, make_record, capsys):
    stream = OscStream(OscTarget("127.0.0.1", free_port))
    n = 600
    start = time.perf_counter()
    for i in range(n):
        stream.frame(make_record(1, i, i / 60))
    per_frame = (time.perf_counter() - start) / n
    udp = stream._udp
    summary = stream.close()
    # Linux reports the ICMP "port unreachable" of one datagram on the next send.
    assert udp.sent + udp.refused == n
    assert udp.refused >= 1
    assert summary.startswith(f"OSC to 127.0.0.1:{free_port}: {udp.sent} messages sent, ")
    assert summary.endswith(f"{udp.refused} refused (nothing listening?)")
    with capsys.disabled():
        print(f"\n  OSC frame() with no listener: {per_frame * 1e6:.1f} us per frame (mean)")


def test_unresolvable_host_is_a_usage_error():
    with pytest.raises(UsageError, match=r"OSC: cannot resolve host 'no-such-host\.invalid'"):
        OscStream(OscTarget("no-such-host.invalid", 9000))


def test_session_start_carries_no_participant_without_opt_in(listener):
    """Issue #13 item 8: the participant ID goes to the --osc host only when opted in."""
    stream = OscStream(OscTarget("127.0.0.1", listener.getsockname()[1]))
    stream.session_started(
        {"participant": "p-secret", "session": "1", "protocol": {"name": "demo"}}
    )
    stream.close()
    assert _receive(listener, 1)[0].params == ["", "1", "demo"]
