"""Hardware triggers: codes sent on the flip where a session event becomes visible.

:func:`open_output` opens the protocol's backend (:mod:`.backends`);
:class:`~experiment.triggers.observer.TriggerObserver` is the session observer
that sends the codes (see ``docs/triggers.md``).
"""

from experiment.triggers.backends import (
    FakeOutput,
    LslMarkers,
    ParallelOutput,
    SerialOutput,
    TriggerOutput,
    open_output,
)
from experiment.triggers.observer import TriggerObserver

__all__ = [
    "FakeOutput",
    "LslMarkers",
    "ParallelOutput",
    "SerialOutput",
    "TriggerObserver",
    "TriggerOutput",
    "open_output",
]
