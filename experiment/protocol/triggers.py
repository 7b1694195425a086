"""``triggers:``: the hardware trigger output of a protocol and its code table.

A protocol may send a code to an EEG amplifier, a physiology recorder or an
eye tracker whenever a session event becomes visible. ``backend`` says how:
``parallel`` (a parallel port through ``psychopy.parallel``, ``address``),
``serial`` (a serial or USB TTL box through pyserial, ``port`` and
``baudrate``), ``lsl`` (an LSL marker stream) or ``fake`` (nothing leaves the
machine; for tests and dry runs). ``codes`` maps event kinds to codes 1-255
(:data:`DEFAULT_CODES` when not given). See ``docs/triggers.md``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from experiment.files.checks import Checker, describe
from experiment.files.errors import suggest
from experiment.protocol.fields import Section

BACKENDS: tuple[str, ...] = ("parallel", "serial", "lsl", "fake")
#: Event kinds a code can be given for, with the default table.
DEFAULT_CODES: Mapping[str, int] = MappingProxyType(
    {
        "session_start": 1,
        "session_end": 2,
        "trial_start": 10,
        "exploration_end": 11,
        "trial_end": 12,
        "question_onset": 20,
        "answer": 21,
        "pause": 30,
        "resume_pause": 31,
        "device_lost": 40,
        "device_found": 41,
        "abort": 50,
    }
)
TRIGGER_KEYS: tuple[str, ...] = ("backend", "address", "port", "baudrate", "pulse_ms", "codes")


def _default_codes() -> Mapping[str, int]:
    return DEFAULT_CODES


@dataclass(frozen=True)
class TriggerSettings:
    """The trigger output (see the module's docstring)."""

    backend: str = "fake"
    address: int = 0x0378  # parallel: the port's I/O address
    port: str = ""  # serial: /dev/ttyUSB0, COM3, ...
    baudrate: int = 115200  # serial
    pulse_ms: float = 10.0  # parallel: how long a code stays on the data pins
    codes: Mapping[str, int] = field(default_factory=_default_codes)


def read_triggers(ck: Checker, value: Any) -> TriggerSettings | None:
    """The ``triggers`` section, or None when the protocol has none."""
    if value is None:
        return None
    s = Section.of(ck, value, ("triggers",), required=("backend",), optional=TRIGGER_KEYS[1:])
    d = TriggerSettings()
    backend = s.choice("backend", d.backend, BACKENDS)
    if backend == "serial" and not s.has("port"):
        s.error(None, "a serial backend needs port (e.g. /dev/ttyUSB0 or COM3)")
    return TriggerSettings(
        backend=backend,
        address=s.integer("address", d.address, low=0, high=0xFFFF),
        port=s.string("port", d.port),
        baudrate=s.integer("baudrate", d.baudrate, low=1),
        pulse_ms=s.number("pulse_ms", d.pulse_ms, low=0, low_open=True, high=1000),
        codes=_codes(s) if s.has("codes") else DEFAULT_CODES,
    )


def _codes(s: Section) -> Mapping[str, int]:
    table = s.sub("codes", optional=None)
    out: dict[str, int] = {}
    for kind in table.data:
        if kind not in DEFAULT_CODES:
            hint = suggest(str(kind), DEFAULT_CODES)
            table.error(
                kind,
                f"no event '{kind}' sends a trigger{hint}; events: {', '.join(DEFAULT_CODES)}",
                key_pos=True,
            )
            continue
        value = table.data[kind]
        if value is None:
            continue  # null: no trigger for this event
        code = s.ck.number(value, table.at(kind), integer=True, low=1, high=255)
        if code is not None:
            out[str(kind)] = int(code)
    if not out:
        s.error(
            "codes",
            f"expected at least one event with a code 1-255, found {describe(dict(table.data))}",
        )
    return MappingProxyType(out)


def triggers_to_yaml(t: TriggerSettings | None) -> dict[str, Any] | None:
    """The resolved ``triggers`` section (None: no triggers)."""
    if t is None:
        return None
    return {
        "backend": t.backend,
        "address": t.address,
        "port": t.port,
        "baudrate": t.baudrate,
        "pulse_ms": t.pulse_ms,
        "codes": dict(t.codes),
    }
