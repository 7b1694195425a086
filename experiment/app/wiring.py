"""Wiring the real collaborators of a session (window, input, renderer, observers).

:func:`build` is the only place that knows the concrete classes: PsychoPy's
window, the device factory, the simulated participant, the models, the data
log and the streams. The session runner sees them only through the interfaces
of :mod:`experiment.session.context`.
"""

from __future__ import annotations

import os
import platform
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

from experiment.app.options import Built, Prepared, RunOptions
from experiment.app.sessioninfo import frame_loop_info
from experiment.datalog.rebuild import iso_at
from experiment.datalog.sessionfile import seconds_between, utc_now
from experiment.fonts import font_note
from experiment.protocol.plan import Plan
from experiment.protocol.schema import Protocol
from experiment.record import SessionObserver
from experiment.session.context import SessionIO, SessionSpec, SessionWarning
from experiment.session.interfaces import Clock, Display, StickSource
from experiment.session.participant import Participant

if TYPE_CHECKING:
    from experiment.app.facedraw import FaceDrawing
    from experiment.app.renderers import RendererCache
    from experiment.datalog.folder import SessionPaths
    from experiment.datalog.logger import DataLog
    from experiment.datalog.resume import ResumePoint
    from experiment.life import AgentLife
    from experiment.model.step import ExpressiveModel
    from experiment.triggers import TriggerObserver

FAST_FORWARD_PERIOD = 1 / 60


def build(opts: RunOptions, prep: Prepared) -> Built:
    """Open everything ``padlab run`` needs.

    The session folder is created last, so a failure on the way leaves none.
    """
    from experiment.session.clock import FakeClock, SessionClock
    from experiment.session.display import WindowOptions, open_window

    resume = _resume_point(opts, prep)
    start = _clock_start(resume, opts.fast_forward)
    clock = FakeClock(start) if opts.fast_forward else SessionClock(start)
    zero_utc = iso_at(utc_now(), -start)  # the UTC time of session-clock zero
    win = open_window(
        WindowOptions.from_protocol(prep.protocol.display, opts.windowed, opts.size),
        wait_blanking=not opts.fast_forward,
    )
    source = trigger = None
    try:
        drawing = _face_drawing(win, prep.protocol)
        display = _display(opts, win, clock)
        spec_text = opts.input or prep.protocol.input.source
        participant, source, observers = _input(
            spec_text, prep.protocol, prep.plan, clock, win, opts
        )
        streams = _streams(prep.protocol, opts)
        observers += streams + _console(prep.plan, streams, opts) + list(opts.extra_observers)
        trigger = _triggers(prep.protocol, win, clock, opts.fast_forward)
        if opts.screenshot:
            from experiment.session.screenshot import Screenshot

            at = min(2.0, (prep.protocol.trial.duration or 4.0) / 2)
            shot = Screenshot(display, Path(opts.screenshot), at_seconds=at)
            display = shot
            observers.append(shot)
        info = _info(opts, prep, display, source, spec_text, win, resume)
        info["start"] = info.get("start") or zero_utc
        renderers = _renderers(win, prep.protocol, opts, drawing)
        if not resume:
            info.update(frame_loop_info(opts, display, renderers, drawing, win))
        io = _io(win, display, source, clock, renderers, prep.protocol, opts)
        datalog = _datalog(_folder(prep, resume), prep.protocol)  # the last step
        observers.insert(0, datalog)
        if trigger is not None:
            trigger.log = datalog.event  # trigger rows go to events.csv only
            observers.append(trigger)
    except BaseException:
        if source is not None:
            source.stop()
        if trigger is not None:
            trigger.output.close()
        win.close()
        raise
    spec = _spec(prep, participant, observers, info, resume)
    if resume and resume.recovery is not None:
        for line in resume.recovery.lines():
            print(line)
    return Built(spec, io, prep.root, win, tuple(observers))


def _display(opts: RunOptions, win: Any, clock: Any) -> Display:
    from experiment.session.display import FastForwardDisplay, WindowDisplay, measure_refresh

    if opts.fast_forward:
        return FastForwardDisplay(win, clock, FAST_FORWARD_PERIOD)
    return WindowDisplay(win, clock, measure_refresh(win))


def _io(
    win: Any,
    display: Display,
    source: StickSource,
    clock: Clock,
    renderers: RendererCache,
    protocol: Protocol,
    opts: RunOptions,
) -> SessionIO:
    from experiment.session.context import SessionIO
    from experiment.session.drawing import PsychoPyScreen
    from experiment.session.inputs import PsychoPyPointer
    from experiment.session.keys import PsychoPyKeys

    note = font_note()
    if note:
        warnings.warn(note, SessionWarning, stacklevel=2)
    return SessionIO(
        display=display,
        screen=PsychoPyScreen(win, protocol.strings.confirm),
        renderers=renderers,
        source=source,
        keys=PsychoPyKeys(win, clock),
        pointer=PsychoPyPointer(win),
        clock=clock,
    )


def _spec(
    prep: Prepared,
    participant: Participant,
    observers: list[SessionObserver],
    info: dict[str, Any],
    resume: ResumePoint | None,
) -> SessionSpec:
    from experiment.session.context import SessionSpec

    return SessionSpec(
        protocol=prep.protocol,
        plan=prep.plan,
        participant=participant,
        models=ModelCache(prep.protocol),
        axis_map=_axis_map(prep.protocol),
        observers=tuple(observers),
        info=info,
        first_trial=resume.first_trial if resume else 0,
        resumed=resume is not None,
        life=trial_life(prep.protocol, prep.plan),
    )


def trial_life(protocol: Protocol, plan: Plan) -> Callable[[int], AgentLife] | None:
    """Each trial's agent life (seeded by the plan's seed and the trial), None when off."""
    from experiment.life import AgentLife

    settings = protocol.life
    if not settings.enabled:
        return None
    return lambda trial: AgentLife(settings, plan.seed, trial)


class ModelCache:
    """One ExpressiveModel per profile name (the protocol's profile files)."""

    def __init__(self, protocol: Protocol):
        self._paths = {a.profile: a.profile_path for a in protocol.agents.values()}
        self._made: dict[str, Any] = {}

    def __call__(self, name: str) -> ExpressiveModel:
        model = self._made.get(name)
        if model is None:
            from experiment.model.profiles import load_profile
            from experiment.model.step import ExpressiveModel

            model = ExpressiveModel(load_profile(self._paths.get(name) or name))
            self._made[name] = model
        return model


def _clock_start(resume: ResumePoint | None, fast_forward: bool) -> float:
    """Session-clock time to start at: 0, or on resume the time since the session began."""
    if resume is None:
        return 0.0
    since = seconds_between(resume.info.get("start"), utc_now())
    if fast_forward or since is None or since <= resume.last_time:
        return resume.last_time + 1.0
    return since


def _resume_point(opts: RunOptions, prep: Prepared) -> ResumePoint | None:
    if not opts.resume:
        return None
    from experiment.datalog.resume import prepare_resume

    return prepare_resume(prep.root, prep.protocol, prep.plan)


def _input(
    spec: str, protocol: Protocol, plan: Plan, clock: Any, win: Any, opts: RunOptions
) -> tuple[Participant, StickSource, list[SessionObserver]]:
    """(participant driver, AxisSource, the observers among them).

    ``--answers simulated`` lets the simulated participant answer whatever moves
    the stick; ``--answers FILE`` plays a scripted answers file. A scripted
    source with a ``trial`` column listens to the session (per-trial timing).
    """
    sim = None
    if spec == "simulated" or opts.answers == "simulated":
        from experiment.simulate import SimulatedParticipant

        sim = SimulatedParticipant(
            protocol, ModelCache(protocol), clock, seed=plan.seed, noise=opts.noise
        )
    participant = _answerer(protocol, plan, win, opts, sim)  # a bad answers file: no source
    source = _source(spec, protocol, plan, clock, win, opts, sim)
    observers: list[SessionObserver] = [o for o in (sim, source) if isinstance(o, SessionObserver)]
    return participant, source, observers


def _source(
    spec: str, protocol: Protocol, plan: Plan, clock: Any, win: Any, opts: RunOptions, sim: Any
) -> StickSource:
    if spec == "simulated":
        from experiment.simulate import SimulatedStick

        stick = SimulatedStick(sim, clock)
        stick.start()
        return stick
    from experiment.devices.factory import open_source

    calibration = None
    path = opts.calibration or protocol.input.calibration
    if path is not None:
        from experiment.devices.calibration import load_calibration

        calibration = load_calibration(path)
    source = open_source(spec, clock=clock, window=win, calibration=calibration, seed=plan.seed)
    source.start()
    return source


def _answerer(protocol: Protocol, plan: Plan, win: Any, opts: RunOptions, sim: Any) -> Participant:
    from experiment.session.layout import Layout
    from experiment.session.participant import HumanParticipant

    if opts.answers not in (None, "simulated"):
        from experiment.simulate.answers import ScriptedParticipant, load_answers

        answers = load_answers(opts.answers, protocol, plan)
        return ScriptedParticipant(answers, protocol.trial.min_duration)
    if sim is not None:
        return cast(Participant, sim)
    w, h = win.size
    return HumanParticipant(protocol.input.end_button, protocol.input.confirm_button, Layout(w / h))


def _axis_map(protocol: Protocol) -> Callable[[Any], Any]:
    return protocol.input.axis_map.apply


def _renderers(
    win: Any, protocol: Protocol, opts: RunOptions, drawing: FaceDrawing
) -> RendererCache:
    from experiment.app.renderers import RendererCache

    kind = opts.renderer
    if protocol.streams.external_face:
        kind = "none"
    elif kind == "auto":
        kind = "face"
    return RendererCache(win, kind, drawing)


def _face_drawing(win: Any, protocol: Protocol) -> FaceDrawing:
    from experiment.app.facedraw import choose
    from experiment.session.display import gl_renderer

    return choose(gl_renderer(), protocol.display)


def _folder(prep: Prepared, resume: ResumePoint | None) -> SessionPaths:
    from experiment.datalog.folder import SessionPaths, create_session_folder
    from experiment.protocol import protocol_to_yaml

    if resume:
        return SessionPaths(prep.root)
    protocol = prep.protocol
    files = {
        a.profile: a.profile_path
        for a in protocol.agents.values()
        if a.profile_path is not None and a.profile in protocol.profiles_used
    }
    return create_session_folder(
        prep.root,
        protocol_to_yaml(protocol),
        files,
        [q.id for q in protocol.questions],
        protocol.label_names,
    )


def _datalog(paths: SessionPaths, protocol: Protocol) -> DataLog:
    from experiment.datalog.logger import DataLog

    return DataLog(paths, [q.id for q in protocol.questions], protocol.label_names)


def _streams(protocol: Protocol, opts: RunOptions) -> list[SessionObserver]:
    wanted = (
        opts.osc
        or opts.lsl
        or protocol.streams.osc
        or protocol.streams.lsl
        or protocol.streams.external_face
    )
    if not wanted:
        return []
    from experiment.streams import make_observers

    return list(make_observers(protocol, osc=opts.osc, lsl=opts.lsl))


def _triggers(
    protocol: Protocol, win: Any, clock: Clock, fast_forward: bool
) -> TriggerObserver | None:
    """The protocol's trigger output, sending on the window's flips (None: no triggers).

    In fast-forward the display advances its clock by one period after the
    window's flip, so the flip the callbacks run on is logged at that time.
    """
    if protocol.triggers is None:
        return None
    from experiment.triggers import TriggerObserver, open_output

    flip_time = (lambda: clock() + FAST_FORWARD_PERIOD) if fast_forward else clock
    output = open_output(protocol.triggers)
    return TriggerObserver(output, protocol.triggers.codes, win.callOnFlip, flip_time)


def _console(plan: Plan, streams: list[SessionObserver], opts: RunOptions) -> list[SessionObserver]:
    from experiment.app.console import make_console

    names = tuple(
        type(s).__name__.removesuffix("Stream").removesuffix("Streams").lower() for s in streams
    )
    console = make_console(len(plan.trials), names, opts.console, opts.blind, opts.status)
    return [console] if console is not None else []


def _info(
    opts: RunOptions,
    prep: Prepared,
    display: Any,
    source: StickSource,
    spec: str,
    win: Any,
    resume: ResumePoint | None,
) -> dict[str, Any]:
    if resume:
        return resume.info
    protocol, plan = prep.protocol, prep.plan
    refresh = display.refresh
    try:
        described = source.describe()
    except Exception:  # noqa: BLE001 - informative only
        described = {}
    return {
        "status": "running",
        "participant": plan.participant,
        "session": plan.session,
        "protocol": {
            "name": protocol.name,
            "version": protocol.version,
            "sha256": protocol.sha256,
            "file": str(protocol.source_path or ""),
        },
        "seed": plan.seed,
        "counterbalancing": {"cell": plan.cell, "n_cells": plan.n_cells},
        "participant_info": dict(prep.participant_info),
        "start": None,
        "end": None,
        "versions": versions(),
        "os": platform.platform(),
        "screen": [int(v) for v in win.size],
        "fullscreen": bool(win.fullscr),
        "refresh_rate": refresh.measured_hz,
        "frame_interval": refresh.period,
        "frame_pacing": "software"
        if refresh.paced
        else ("fast-forward" if opts.fast_forward else "vsync"),
        "refresh_note": refresh.note or None,
        "clock": "fast-forward" if opts.fast_forward else "real-time",
        "dropped_frames": 0,
        "n_trials": len(plan.trials),
        "trials_completed": 0,
        "input": {
            "device": spec,
            "description": described,
            "calibration": str(opts.calibration or protocol.input.calibration or "") or None,
            "answers": opts.answers,
            "axis_map": _axis_names(protocol.input.axis_map),
        },
        "host": os.uname().nodename if hasattr(os, "uname") else None,
        "life": protocol.life.to_dict(),  # agent life (issue #10); seeds: docs/face.md
    }


def _axis_names(axis_map: Any) -> dict[str, str]:
    return {k: getattr(axis_map, k) for k in ("pleasure", "arousal", "dominance")}


def versions() -> dict[str, str | None]:
    """Software versions for session.json."""
    from experiment import __version__

    try:
        import psychopy

        pp = psychopy.__version__
    except Exception:  # noqa: BLE001
        pp = None
    import numpy

    return {
        "padlab": __version__,
        "psychopy": pp,
        "python": platform.python_version(),
        "numpy": numpy.__version__,
    }
