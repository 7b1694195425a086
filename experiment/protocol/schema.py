"""The validated protocol: frozen, typed objects built by :mod:`.load`.

Nothing here reads files or checks values; :func:`experiment.protocol.load_protocol`
is the one boundary that turns YAML into these objects. Mappings are read-only
(:class:`types.MappingProxyType`), sequences are tuples.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

from experiment.devices.calibration import AxisMap  # the devices package owns it
from experiment.life import LIFE_OFF, LifeSettings  # agent life (issue #10)
from experiment.protocol.participants import InfoField
from experiment.protocol.strings import DEFAULT_BREAK, DEFAULT_END, DEFAULT_START, Strings
from experiment.protocol.triggers import TriggerSettings

#: Allowed values, shared by the loader, the docs and the tests.
ORDERS: tuple[str, ...] = ("fixed", "random", "latin_square", "balanced_latin_square")
TRIAL_ENDS: tuple[str, ...] = ("time", "button", "either")
RESPONSE_DEVICES: tuple[str, ...] = ("stick", "keyboard", "mouse")
UNITS: tuple[str, ...] = ("height", "norm", "pix", "deg", "cm")
AXIS_NAMES: tuple[str, ...] = ("x", "y", "z", "-x", "-y", "-z")


def _frozen_map(items: Mapping | None = None) -> Mapping:
    return MappingProxyType(dict(items or {}))


@dataclass(frozen=True)
class Monitor:
    """Physical monitor, needed by PsychoPy for ``deg`` and ``cm`` units."""

    width_cm: float = 53.0
    distance_cm: float = 60.0


@dataclass(frozen=True)
class DisplaySettings:
    """The PsychoPy window. ``background`` is PsychoPy ``rgb`` (each in [-1, 1])."""

    fullscreen: bool = True
    size: tuple[int, int] = (1280, 1024)
    screen: int = 0
    background: tuple[float, float, float] = (-0.2, -0.2, -0.2)
    units: str = "height"
    monitor: Monitor = field(default_factory=Monitor)
    #: side of the square the face is drawn at before scaling into the window (pixels),
    #: "full" (the window's own pixels) or "auto" (reduced on a software renderer)
    face_resolution: str | int = "auto"
    #: the face mesh's spacing in mm, "full" (the face's own) or "auto" (coarser in software)
    face_mesh: str | float = "auto"
    #: smoothing of a reduced-resolution face before scaling: "none", "fxaa" or "msaa4"
    face_smoothing: str = "none"


@dataclass(frozen=True)
class InputSettings:
    """The input device (a spec accepted by ``experiment.devices.open_source``)."""

    source: str = "hid"
    axis_map: AxisMap = field(default_factory=AxisMap)
    calibration: Path | None = None
    end_button: int = 0
    confirm_button: int = 0


@dataclass(frozen=True)
class Agent:
    """What the participant sees: a label, the expressive profile and the face.

    ``labels`` are the protocol's own attributes of the agent (``condition``,
    ``gender``, ...): each is a ``trials.csv`` column (see ``docs/data-format.md``).
    """

    label: str
    profile: str  # profile name (file stem), as written in trials.csv
    face: str = "default"
    profile_path: Path | None = None
    face_path: Path | None = None
    labels: Mapping[str, str] = field(default_factory=_frozen_map)


@dataclass(frozen=True)
class Constraints:
    """Ordering constraints within a block."""

    no_immediate_repeat: bool = False


@dataclass(frozen=True)
class Block:
    """A block: ``agents`` (labels, in the order given) x ``repetitions``, ordered by ``order``.

    For ``latin_square`` orders the distinct agents are permuted by the participant's
    row and that sequence is repeated ``repetitions`` times.
    """

    name: str
    agents: tuple[str, ...]
    repetitions: int = 1
    order: str = "fixed"
    practice: bool = False
    constraints: Constraints = field(default_factory=Constraints)

    @property
    def n_trials(self) -> int:
        return len(self.agents) * self.repetitions


@dataclass(frozen=True)
class CentreGate:
    """Before each trial the stick must stay within ``radius`` of the centre for ``hold`` s."""

    enabled: bool = True
    radius: float = 0.1
    hold: float = 0.5


@dataclass(frozen=True)
class TrialSettings:
    """One exploration.

    ``end``: ``time`` ends at ``duration``; ``button`` ends on ``end_button`` once
    ``min_duration`` has passed (``duration`` is then ``None``: no time limit);
    ``either`` ends on whichever comes first.
    """

    duration: float | None = 30.0
    min_duration: float = 0.0
    end: str = "time"
    centre_gate: CentreGate = field(default_factory=CentreGate)
    countdown: float = 0.0


@dataclass(frozen=True)
class Option:
    """One answer of a choice question: ``id`` is logged, ``label`` is shown."""

    id: str
    label: str


@dataclass(frozen=True)
class Scale:
    """A slider or Likert scale. Likert: ``min=1``, ``max=points``, ``granularity=1``."""

    min: float
    max: float
    ticks: tuple[float, ...]
    labels: tuple[str, ...]
    start: float | None = None  # where the marker starts; None = no marker until moved
    granularity: float = 0.0  # 0 = continuous


@dataclass(frozen=True)
class Question:
    """A question asked after each (non-practice and practice) trial."""

    id: str
    type: str
    prompt: str
    response: str = "stick"
    options: tuple[Option, ...] = ()  # choice only
    options_from: str | None = None  # "profiles" or "agents" when given as the shorthand
    scale: Scale | None = None  # slider and likert only
    max_length: int = 200  # text only
    show_value: bool = False  # slider and likert: show the marker's value, rounded to the step
    measures: str | None = None  # slider and likert: what the scale rates (see MEASURES)


@dataclass(frozen=True)
class Instructions:
    """Texts shown at the start, before each block (by block name), at breaks and at the end."""

    start: str = DEFAULT_START
    block_intro: Mapping[str, str] = field(default_factory=_frozen_map)  # blocks without: none
    break_every: int = 0  # 0 = no breaks; see Plan.break_after
    break_text: str = DEFAULT_BREAK
    end: str = DEFAULT_END


@dataclass(frozen=True)
class OscSettings:
    host: str = "127.0.0.1"
    port: int = 9000


@dataclass(frozen=True)
class StreamSettings:
    """Optional live streams; all off by default."""

    osc: OscSettings | None = None
    lsl: bool = False
    external_face: bool = False
    include_participant: bool = False  # participant, seed, host, start in stream metadata


@dataclass(frozen=True)
class Protocol:
    """A whole validated protocol (see ``docs/protocols.md``)."""

    name: str
    version: str
    seed: int
    blocks: tuple[Block, ...]
    agents: Mapping[str, Agent]
    description: str = ""
    display: DisplaySettings = field(default_factory=DisplaySettings)
    input: InputSettings = field(default_factory=InputSettings)
    trial: TrialSettings = field(default_factory=TrialSettings)
    questions: tuple[Question, ...] = ()
    instructions: Instructions = field(default_factory=Instructions)
    strings: Strings = field(default_factory=Strings)
    streams: StreamSettings = field(default_factory=StreamSettings)
    participant_info: tuple[InfoField, ...] = ()
    triggers: TriggerSettings | None = None
    life: LifeSettings = LIFE_OFF  # agent life (issue #10): blinks, gaze, breathing
    source_path: Path | None = None
    sha256: str = ""

    def block(self, name: str) -> Block:
        """The block called ``name`` (KeyError if none)."""
        for b in self.blocks:
            if b.name == name:
                return b
        raise KeyError(name)

    def question(self, qid: str) -> Question:
        """The question with id ``qid`` (KeyError if none)."""
        for q in self.questions:
            if q.id == qid:
                return q
        raise KeyError(qid)

    @property
    def profiles_used(self) -> tuple[str, ...]:
        """Profile names of all agents used by any block, in order of first use."""
        seen: dict[str, None] = {}
        for b in self.blocks:
            for label in b.agents:
                seen.setdefault(self.agents[label].profile, None)
        return tuple(seen)

    @property
    def n_trials(self) -> int:
        return sum(b.n_trials for b in self.blocks)

    @property
    def label_names(self) -> tuple[str, ...]:
        """The agents' ``labels:`` names, in order of first appearance (trials.csv columns)."""
        seen: dict[str, None] = {}
        for a in self.agents.values():
            for name in a.labels:
                seen.setdefault(name, None)
        return tuple(seen)
