"""make_observers: protocol settings, command-line overrides, external face mode."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from experiment.files.errors import UsageError
from experiment.protocol.schema import OscSettings, StreamSettings
from experiment.streams import make_observers, osc_target_for
from experiment.streams.lsl import LslStreams
from experiment.streams.osc import OscStream, OscTarget


def _protocol(**streams) -> SimpleNamespace:
    return SimpleNamespace(streams=StreamSettings(**streams))


def _close(observers) -> list[str | None]:
    return [obs.close() for obs in observers]


def test_everything_is_off_by_default():
    assert make_observers(_protocol()) == []


def test_command_line_enables_osc_and_lsl():
    observers = make_observers(_protocol(), osc="9100", lsl=True)
    assert [type(o) for o in observers] == [OscStream, LslStreams]
    assert observers[0].target == OscTarget("127.0.0.1", 9100)
    _close(observers)


def test_command_line_target_wins_over_protocol():
    proto = _protocol(osc=OscSettings("10.0.0.5", 7000))
    assert osc_target_for(proto) == OscTarget("10.0.0.5", 7000)
    assert osc_target_for(proto, "127.0.0.1:9200") == OscTarget("127.0.0.1", 9200)


def test_external_face_without_target_sends_to_loopback():
    assert osc_target_for(_protocol(external_face=True)) == OscTarget("127.0.0.1", 9000)
    assert osc_target_for(_protocol(lsl=True)) is None


def test_protocol_lsl_flag():
    observers = make_observers(_protocol(lsl=True))
    assert [type(o) for o in observers] == [LslStreams]


def test_bad_command_line_target():
    with pytest.raises(UsageError, match=r"found 'localhost:'"):
        make_observers(_protocol(), osc="localhost:")
