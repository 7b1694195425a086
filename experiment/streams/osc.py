"""Activations out over OSC/UDP: one message per displayed frame, never blocking.

The layout is documented in ``docs/streams.md``. Per-frame messages are packed
with one precompiled :mod:`struct` (byte-identical to what python-osc's
``OscMessageBuilder`` produces, which the tests check); the rare session and
trial messages use python-osc directly. The socket is a *connected*,
non-blocking UDP socket: a send either hands the datagram to the kernel at
once or fails at once, and the failure is counted, never raised. Connecting
lets the kernel report "nothing is listening" (ECONNREFUSED) so the summary
can say so.
"""

from __future__ import annotations

import errno
import socket
import struct
from dataclasses import dataclass
from typing import Any

from pythonosc.osc_message_builder import OscMessageBuilder

from experiment.files.errors import UsageError
from experiment.record import FrameRecord, SessionObserver

#: Where the stream goes when it is enabled without a host.
DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 9000

FRAME_ADDRESS = "/padlab/frame"
#: events.csv kinds not sent as /padlab/event because they have their own message.
OWN_MESSAGES = frozenset({"session_start", "trial_start", "trial_end", "session_end"})
#: OSC type tags of a frame message: trial, frame, time (double), P, A, D, N x 8, C x 8.
FRAME_TYPETAGS = ",iid" + "f" * 19


def _osc_string(text: str) -> bytes:
    """An OSC string: UTF-8, NUL-terminated, padded to a multiple of 4 bytes."""
    raw = text.encode() + b"\0"
    return raw + b"\0" * (-len(raw) % 4)


_FRAME_HEAD = _osc_string(FRAME_ADDRESS) + _osc_string(FRAME_TYPETAGS)
_FRAME_ARGS = struct.Struct(">iid19f")


def pack_frame(record: FrameRecord) -> bytes:
    """The ``/padlab/frame`` datagram for one frame record."""
    return _FRAME_HEAD + _FRAME_ARGS.pack(
        record.trial,
        record.frame,
        record.time,
        record.pleasure,
        record.arousal,
        record.dominance,
        *record.n.tolist(),
        *record.c.tolist(),
    )


def osc_message(address: str, *args: Any) -> bytes:
    """A datagram for a rare message: str and int arguments; floats are sent as doubles."""
    builder = OscMessageBuilder(address=address)
    for value in args:
        if isinstance(value, float):
            builder.add_arg(value, OscMessageBuilder.ARG_TYPE_DOUBLE)
        else:
            builder.add_arg(value)
    return builder.build().dgram


@dataclass(frozen=True)
class OscTarget:
    """Where OSC messages go."""

    host: str = DEFAULT_HOST
    port: int = DEFAULT_PORT

    def __str__(self) -> str:
        host = f"[{self.host}]" if ":" in self.host else self.host
        return f"{host}:{self.port}"


def parse_target(text: str) -> OscTarget:
    """Parse ``HOST:PORT``, ``:PORT`` or ``PORT`` (host 127.0.0.1); UsageError otherwise."""
    host, sep, port_text = text.strip().rpartition(":")
    if not sep:
        host = ""
    host = host.strip("[]") or DEFAULT_HOST
    try:
        port = int(port_text)
    except ValueError:
        port = -1
    if not 0 < port < 65536:
        raise UsageError(
            f"--osc: expected HOST:PORT or PORT with a port in 1..65535, found '{text}'"
        )
    return OscTarget(host, port)


class UdpSender:
    """A connected non-blocking UDP socket that counts, never raises, send failures."""

    def __init__(self, target: OscTarget):
        self.target = target
        try:
            family, kind, proto, _, addr = socket.getaddrinfo(
                target.host, target.port, type=socket.SOCK_DGRAM
            )[0]
        except socket.gaierror as exc:
            raise UsageError(f"OSC: cannot resolve host '{target.host}': {exc}") from None
        self._sock = socket.socket(family, kind, proto)
        self._sock.setblocking(False)
        try:
            self._sock.connect(addr)  # UDP: only picks the route, sends nothing
        except OSError as exc:
            self._sock.close()
            raise UsageError(f"OSC: cannot send to {target}: {exc.strerror or exc}") from None
        self.sent = 0
        self.refused = 0  # nothing listening (ICMP port unreachable reported by the kernel)
        self.dropped = 0  # the socket's send buffer was full
        self.failed = 0  # any other OS error (network down, message too long, ...)

    def send(self, datagram: bytes) -> bool:
        """Hand one datagram to the kernel; True if it was taken."""
        try:
            self._sock.send(datagram)
        except BlockingIOError:
            self.dropped += 1
        except ConnectionRefusedError:
            self.refused += 1
        except OSError as exc:
            if exc.errno == errno.ECONNREFUSED:
                self.refused += 1
            else:
                self.failed += 1
        else:
            self.sent += 1
            return True
        return False

    def summary(self) -> str:
        text = f"OSC to {self.target}: {self.sent} messages sent"
        if self.refused:
            text += f", {self.refused} refused (nothing listening?)"
        if self.dropped:
            text += f", {self.dropped} dropped (send buffer full)"
        if self.failed:
            text += f", {self.failed} failed"
        return text

    def close(self) -> None:
        self._sock.close()


def _trial_fields(trial: Any) -> tuple[int, str, str]:
    """(index, agent label, face) of a planned trial (or a bare trial number)."""
    if isinstance(trial, int):
        return trial, "", ""
    return int(trial.index), str(trial.agent), str(trial.face)


class OscStream(SessionObserver):
    """Session observer that sends frames and session/trial moments over OSC."""

    def __init__(self, target: OscTarget, include_participant: bool = False):
        self.target = target
        self.include_participant = include_participant
        self._udp = UdpSender(target)

    def session_started(self, info: dict[str, Any]) -> None:
        protocol = info.get("protocol", "")
        if isinstance(protocol, dict):
            protocol = protocol.get("name", "")
        self._udp.send(
            osc_message(
                "/padlab/session/start",
                str(info.get("participant", "")) if self.include_participant else "",
                str(info.get("session", "")),
                str(protocol),
            )
        )

    def trial_started(self, trial: Any, profile_name: str) -> None:
        index, agent, face = _trial_fields(trial)
        self._udp.send(osc_message("/padlab/trial/start", index, agent, str(profile_name), face))

    def frame(self, record: FrameRecord) -> None:
        self._udp.send(pack_frame(record))

    def event(self, time: float, trial: int, kind: str, detail: str) -> None:
        if kind in OWN_MESSAGES:
            return
        self._udp.send(osc_message("/padlab/event", float(time), int(trial), kind, str(detail)))

    def trial_ended(self, row: dict[str, Any]) -> None:
        self._udp.send(
            osc_message(
                "/padlab/trial/end",
                int(row.get("trial", 0)),
                str(row.get("end_reason", "")),
            )
        )

    def session_ended(self, status: str) -> None:
        self._udp.send(osc_message("/padlab/session/end", str(status)))

    def close(self) -> str | None:
        self._udp.close()
        return self._udp.summary()
