"""Helpers for the stream tests: frame records and a loopback UDP listener."""

from __future__ import annotations

import socket

import numpy as np
import pytest

from experiment.record import FrameRecord


def _make_record(trial: int, frame: int, time: float) -> FrameRecord:
    n = np.arange(8) / 10.0 + frame / 1000.0
    c = np.arange(8) / 20.0 + frame / 1000.0
    return FrameRecord(
        trial=trial,
        frame=frame,
        time=time,
        dt=1 / 60,
        input_time=time - 0.002,
        x=0.1,
        y=0.2,
        z=0.3,
        buttons=0,
        pleasure=0.25,
        arousal=-0.5,
        dominance=0.75,
        n=n,
        target=n.copy(),
        c=c,
    )


@pytest.fixture
def make_record():
    """``make_record(trial, frame, time)``: a record whose values derive from ``frame``."""
    return _make_record


@pytest.fixture
def listener():
    """A UDP socket bound to 127.0.0.1 on a free port (1 s receive timeout)."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1", 0))
    sock.settimeout(1.0)
    yield sock
    sock.close()


@pytest.fixture
def free_port() -> int:
    """A loopback UDP port with nothing listening on it (bound, then released)."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    sock.close()
    return port
