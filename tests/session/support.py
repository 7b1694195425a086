"""Builders and fakes for the session tests (imported as ``support``)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from types import MappingProxyType

from experiment.app.renderers import NullRenderer
from experiment.datalog.folder import SessionPaths, create_session_folder
from experiment.datalog.logger import DataLog
from experiment.model.profiles import load_profile, resolve_profile_path
from experiment.model.step import ExpressiveModel
from experiment.protocol import (
    Agent,
    Block,
    CentreGate,
    Option,
    Protocol,
    Question,
    Scale,
    TrialSettings,
    make_plan,
)
from experiment.session.clock import FakeClock
from experiment.session.context import SessionIO, SessionSpec
from experiment.session.display import HeadlessDisplay
from experiment.session.drawing import RecordingScreen
from experiment.session.inputs import NoPointer
from experiment.session.keys import ScriptedKeys
from experiment.simulate import SimulatedParticipant, SimulatedStick

PROFILES = ("low_expressivity", "high_expressivity", "slow", "fast", "negative", "positive")


def tiny_protocol(duration: float = 1.0, profiles=PROFILES[:3], **trial) -> Protocol:
    """Three short trials, a choice and a slider question, no face."""
    agents = {p: Agent(p, p, "default", resolve_profile_path(p)) for p in profiles}
    questions = (
        Question(
            "profile_choice",
            "choice",
            "Which profile?",
            options=tuple(Option(p, p.replace("_", " ")) for p in profiles),
            options_from="profiles",
        ),
        Question(
            "expressivity",
            "slider",
            "How expressive?",
            scale=Scale(0.0, 1.0, (0.0, 0.5, 1.0), ("low", "high")),
        ),
    )
    settings = TrialSettings(duration=duration, centre_gate=CentreGate(True, 0.15, 0.2))
    settings = replace(settings, **trial)
    return Protocol(
        name="tiny",
        version="1",
        seed=7,
        blocks=(Block("main", tuple(profiles), order="random"),),
        agents=MappingProxyType(agents),
        trial=settings,
        questions=questions,
        sha256="0" * 64,
    )


class Models:
    def __init__(self):
        self._made = {}

    def __call__(self, name):
        if name not in self._made:
            self._made[name] = ExpressiveModel(load_profile(name))
        return self._made[name]


def axis_map(sample):
    return (sample.x, sample.y, sample.z)


def headless_session(
    tmp_path: Path,
    protocol=None,
    keys=(),
    outages=None,
    first_trial=0,
    extra_observers=(),
    participant_id="1",
    create=True,
    start=0.0,
    noise=0.0,
    resumed=False,
):
    """A whole headless session (fake clock, no window) writing into ``tmp_path``."""
    protocol = protocol or tiny_protocol()
    plan = make_plan(protocol, participant_id, 1)
    root = tmp_path / "tiny" / f"sub-{participant_id}" / "ses-1"
    qids = [q.id for q in protocol.questions]
    if create:
        paths = create_session_folder(root, "name: tiny\n", {}, qids, protocol.label_names)
    else:
        paths = SessionPaths(root)
    clock = FakeClock(start)
    models = Models()
    sim = SimulatedParticipant(protocol, Models(), clock, seed=plan.seed, noise=noise)
    source = SimulatedStick(sim, clock, outages)
    source.start()
    log = DataLog(paths, qids, protocol.label_names)
    io = SessionIO(
        display=HeadlessDisplay(clock),
        screen=RecordingScreen(),
        renderers=lambda face: NullRenderer(),
        source=source,
        keys=ScriptedKeys(keys, clock),
        pointer=NoPointer(),
        clock=clock,
    )
    info = {"participant": participant_id, "session": 1, "seed": plan.seed}
    spec = SessionSpec(
        protocol=protocol,
        plan=plan,
        participant=sim,
        models=models,
        axis_map=axis_map,
        observers=(log, sim, *extra_observers),
        info=info,
        first_trial=first_trial,
        resumed=resumed,
    )
    return spec, io, paths, log
