"""Fixtures for the devices tests: fake sticks built on the issue's T.16000M vector."""

from __future__ import annotations

import pytest
from hid_vectors import T16000M, T16000M_INFO, counting_report

from experiment.devices.hid_fake import FakeStick, FakeTransport


@pytest.fixture
def fake_stick():
    """A T.16000M-like fake emitting report n at n / 500 s (X = n mod 16384)."""
    return FakeStick(T16000M_INFO, T16000M, counting_report, rate_hz=500.0)


@pytest.fixture
def fake_transport(fake_stick):
    return FakeTransport([fake_stick])
