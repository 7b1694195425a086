"""Wiring the real collaborators of a session (window, input, renderer, observers).

:func:`build` is the only place that knows the concrete classes: PsychoPy's
window, the device factory, the simulated participant, the models, the data
log and the streams. The session runner sees them only through the interfaces
of :mod:`experiment.session.context`.
"""

from __future__ import annotations

import os
import platform
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from experiment.app.options import Built, Prepared, RunOptions
from experiment.datalog.rebuild import iso_at
from experiment.datalog.sessionfile import seconds_between, utc_now
from experiment.protocol.plan import Plan
from experiment.protocol.schema import Protocol
from experiment.record import SessionObserver
from experiment.session.context import SessionIO, SessionSpec
from experiment.session.interfaces import Clock, Display, StickSource
from experiment.session.participant import Participant

if TYPE_CHECKING:
    from experiment.app.renderers import RendererCache
    from experiment.datalog.folder import SessionPaths
    from experiment.datalog.logger import DataLog
    from experiment.datalog.resume import ResumePoint
    from experiment.life import AgentLife
    from experiment.model.step import ExpressiveModel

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
    win = open_window(WindowOptions.from_protocol(prep.protocol.display, opts.windowed,
                                                  opts.size), wait_blanking=not opts.fast_forward)
    source = None
    try:
        display = _display(opts, win, clock)
        spec_text = opts.input or prep.protocol.input.source
        participant, source, sim = _input(spec_text, prep.protocol, prep.plan, clock, win, opts)
        observers = ([sim] if sim is not None else [])
        observers += _streams(prep.protocol, opts) + list(opts.extra_observers)
        if opts.screenshot:
            from experiment.session.screenshot import Screenshot

            at = min(2.0, (prep.protocol.trial.duration or 4.0) / 2)
            shot = Screenshot(display, Path(opts.screenshot), at_seconds=at)
            display = shot
            observers.append(shot)
        info = _info(opts, prep, display, source, spec_text, win, resume)
        info["start"] = info.get("start") or zero_utc
        io = _io(win, display, source, clock, prep.protocol, opts)
        observers.insert(0, _datalog(_folder(prep, resume), prep.protocol))  # the last step
    except BaseException:
        if source is not None:
            source.stop()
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


def _io(win: Any, display: Display, source: StickSource, clock: Clock, protocol: Protocol,
        opts: RunOptions) -> SessionIO:
    from experiment.session.context import SessionIO
    from experiment.session.drawing import PsychoPyScreen
    from experiment.session.inputs import PsychoPyPointer
    from experiment.session.keys import PsychoPyKeys

    return SessionIO(display=display, screen=PsychoPyScreen(win, protocol.strings.confirm),
                     renderers=_renderers(win, protocol, opts), source=source,
                     keys=PsychoPyKeys(win, clock), pointer=PsychoPyPointer(win), clock=clock)


def _spec(prep: Prepared, participant: Participant, observers: list[SessionObserver],
          info: dict[str, Any], resume: ResumePoint | None) -> SessionSpec:
    from experiment.session.context import SessionSpec

    return SessionSpec(protocol=prep.protocol, plan=prep.plan, participant=participant,
                       models=ModelCache(prep.protocol), axis_map=_axis_map(prep.protocol),
                       observers=tuple(observers), info=info,
                       first_trial=resume.first_trial if resume else 0,
                       life=trial_life(prep.protocol, prep.plan))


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


def _input(spec: str, protocol: Protocol, plan: Plan, clock: Any, win: Any,
           opts: RunOptions) -> tuple[Participant, StickSource, SessionObserver | None]:
    """(participant driver, AxisSource, simulated participant or None)."""
    from experiment.session.layout import Layout
    from experiment.session.participant import HumanParticipant

    if spec == "simulated":
        from experiment.simulate import SimulatedParticipant, SimulatedStick

        sim = SimulatedParticipant(protocol, ModelCache(protocol), clock, seed=plan.seed,
                                   noise=opts.noise)
        stick = SimulatedStick(sim, clock)
        stick.start()
        return sim, stick, sim
    from experiment.devices.factory import open_source

    calibration = None
    if protocol.input.calibration is not None:
        from experiment.devices.calibration import load_calibration

        calibration = load_calibration(protocol.input.calibration)
    source = open_source(spec, clock=clock, window=win, calibration=calibration, seed=plan.seed)
    source.start()
    w, h = win.size
    human = HumanParticipant(protocol.input.end_button, protocol.input.confirm_button,
                             Layout(w / h))
    return human, source, None


def _axis_map(protocol: Protocol) -> Callable[[Any], Any]:
    return protocol.input.axis_map.apply


def _renderers(win: Any, protocol: Protocol, opts: RunOptions) -> RendererCache:
    from experiment.app.renderers import RendererCache

    kind = opts.renderer
    if protocol.streams.external_face:
        kind = "none"
    elif kind == "auto":
        kind = "face"
    return RendererCache(win, kind)


def _folder(prep: Prepared, resume: ResumePoint | None) -> SessionPaths:
    from experiment.datalog.folder import SessionPaths, create_session_folder
    from experiment.protocol import protocol_to_yaml

    if resume:
        return SessionPaths(prep.root)
    protocol = prep.protocol
    files = {a.profile: a.profile_path for a in protocol.agents.values()
             if a.profile_path is not None and a.profile in protocol.profiles_used}
    return create_session_folder(prep.root, protocol_to_yaml(protocol), files,
                                 [q.id for q in protocol.questions])


def _datalog(paths: SessionPaths, protocol: Protocol) -> DataLog:
    from experiment.datalog.logger import DataLog

    return DataLog(paths, [q.id for q in protocol.questions])


def _streams(protocol: Protocol, opts: RunOptions) -> list[SessionObserver]:
    wanted = opts.osc or opts.lsl or protocol.streams.osc or protocol.streams.lsl \
        or protocol.streams.external_face
    if not wanted:
        return []
    from experiment.streams import make_observers

    return list(make_observers(protocol, osc=opts.osc, lsl=opts.lsl))


def _info(opts: RunOptions, prep: Prepared, display: Any, source: StickSource, spec: str,
          win: Any, resume: ResumePoint | None) -> dict[str, Any]:
    if resume:
        return resume.info
    protocol, plan = prep.protocol, prep.plan
    refresh = display.refresh
    try:
        described = source.describe()
    except Exception:  # noqa: BLE001 - informative only
        described = {}
    return {
        "status": "running", "participant": plan.participant, "session": plan.session,
        "protocol": {"name": protocol.name, "version": protocol.version,
                     "sha256": protocol.sha256, "file": str(protocol.source_path or "")},
        "seed": plan.seed,
        "counterbalancing": {"cell": plan.cell, "n_cells": plan.n_cells},
        "start": None, "end": None,
        "versions": versions(), "os": platform.platform(),
        "screen": [int(v) for v in win.size], "fullscreen": bool(win.fullscr),
        "refresh_rate": refresh.measured_hz, "frame_interval": refresh.period,
        "frame_pacing": "software" if refresh.paced else (
            "fast-forward" if opts.fast_forward else "vsync"),
        "refresh_note": refresh.note or None,
        "clock": "fast-forward" if opts.fast_forward else "real-time",
        "dropped_frames": 0, "n_trials": len(plan.trials), "trials_completed": 0,
        "input": {"device": spec, "description": described,
                  "calibration": str(protocol.input.calibration or "") or None,
                  "axis_map": _axis_names(protocol.input.axis_map)},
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

    return {"padlab": __version__, "psychopy": pp, "python": platform.python_version(),
            "numpy": numpy.__version__}
