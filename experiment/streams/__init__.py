"""Live streams out of a running session: OSC/UDP activations and LSL outlets.

:func:`make_observers` turns the protocol's ``streams`` settings and the
command-line overrides into the session observers that do the sending.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from experiment.record import SessionObserver

if TYPE_CHECKING:
    from experiment.streams.osc import OscTarget

__all__ = ["make_observers", "osc_target_for"]


def osc_target_for(protocol: Any, osc: str | None = None) -> OscTarget | None:
    """The OSC target to use, or None when OSC is off.

    ``--osc`` (``osc``) wins over the protocol's ``streams.osc``; the external
    face mode without any target sends to 127.0.0.1:9000.
    """
    from experiment.streams.osc import OscTarget, parse_target

    if osc is not None:
        return parse_target(osc)
    streams = getattr(protocol, "streams", None)
    settings = getattr(streams, "osc", None)
    if settings is not None:
        return OscTarget(settings.host or OscTarget.host, int(settings.port))
    if getattr(streams, "external_face", False):
        return OscTarget()
    return None


def make_observers(
    protocol: Any, osc: str | None = None, lsl: bool = False
) -> list[SessionObserver]:
    """The stream observers a session needs (possibly none).

    ``osc`` is ``HOST:PORT`` (or ``PORT``) from the command line, ``lsl`` the
    ``--lsl`` flag; either enables its stream on top of ``protocol.streams``.
    Participant identifiers leave the process only when the protocol says
    ``streams.include_participant: true``.
    Raises :class:`~experiment.files.errors.UsageError` for a bad target.
    """
    observers: list[SessionObserver] = []
    streams = getattr(protocol, "streams", None)
    identify = bool(getattr(streams, "include_participant", False))
    target = osc_target_for(protocol, osc)
    if target is not None:
        from experiment.streams.osc import OscStream

        observers.append(OscStream(target, include_participant=identify))
    if lsl or getattr(streams, "lsl", False):
        from experiment.streams.lsl import LslStreams

        observers.append(LslStreams(include_participant=identify))
    return observers
