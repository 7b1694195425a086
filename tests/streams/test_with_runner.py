"""A whole headless session (the real runner, fake clock) with the stream observers on."""

from __future__ import annotations

import socket
from dataclasses import replace
from types import MappingProxyType

import numpy as np
import pandas as pd
from pythonosc.osc_message import OscMessage

from experiment.app.renderers import NullRenderer
from experiment.datalog.folder import create_session_folder
from experiment.datalog.logger import DataLog
from experiment.model.pad import EMOTIONS
from experiment.model.profiles import load_profile, resolve_profile_path
from experiment.model.step import ExpressiveModel
from experiment.protocol import Agent, Block, Protocol, TrialSettings, make_plan, protocol_to_yaml
from experiment.session.clock import FakeClock
from experiment.session.context import SessionIO, SessionSpec
from experiment.session.display import HeadlessDisplay
from experiment.session.drawing import RecordingScreen
from experiment.session.inputs import NoPointer
from experiment.session.keys import ScriptedKeys
from experiment.session.runner import run_session
from experiment.simulate import SimulatedParticipant, SimulatedStick
from experiment.streams.osc import OscStream, OscTarget

PROFILES = ("slow", "fast")


def _protocol() -> Protocol:
    agents = {p: Agent(p, p, "default", resolve_profile_path(p)) for p in PROFILES}
    return Protocol(
        name="tiny",
        version="1",
        seed=3,
        blocks=(Block("main", PROFILES, order="random"),),
        agents=MappingProxyType(agents),
        trial=replace(TrialSettings(), duration=0.5),
        sha256="0" * 64,
    )


def _run(tmp_path, observers) -> pd.DataFrame:
    """Run the session; return its frames.csv."""
    protocol = _protocol()
    plan = make_plan(protocol, "p1", 1)
    paths = create_session_folder(tmp_path / "ses-1", protocol_to_yaml(protocol), {}, [])
    clock = FakeClock(0.0)
    models = {p: ExpressiveModel(load_profile(p)) for p in PROFILES}
    sim = SimulatedParticipant(protocol, models.get, clock, seed=plan.seed, noise=0.0)
    source = SimulatedStick(sim, clock, None)
    source.start()
    io = SessionIO(
        display=HeadlessDisplay(clock),
        screen=RecordingScreen(),
        renderers=lambda face: NullRenderer(),
        source=source,
        keys=ScriptedKeys((), clock),
        pointer=NoPointer(),
        clock=clock,
    )
    spec = SessionSpec(
        protocol=protocol,
        plan=plan,
        participant=sim,
        models=models.get,
        axis_map=lambda s: (s.x, s.y, s.z),
        observers=(DataLog(paths, []), sim, *observers),
        info={"participant": "p1", "session": 1, "protocol": "tiny"},
    )
    assert run_session(spec, io) == "complete"
    return pd.read_csv(paths.frames_csv)


def test_every_displayed_frame_is_sent(tmp_path):
    listener = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    listener.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 21)
    listener.bind(("127.0.0.1", 0))
    listener.settimeout(0.5)
    osc = OscStream(OscTarget("127.0.0.1", listener.getsockname()[1]))
    frames = _run(tmp_path, [osc])
    summary = osc.close()
    messages = []
    try:
        while True:
            messages.append(OscMessage(listener.recv(4096)))
    except TimeoutError:
        pass
    listener.close()
    sent_frames = [m.params for m in messages if m.address == "/padlab/frame"]
    assert len(sent_frames) == len(frames) > 0
    assert [p[:2] for p in sent_frames] == frames[["trial", "frame"]].values.tolist()
    # frames.csv keeps 10 significant digits; OSC sends the double
    np.testing.assert_allclose([p[2] for p in sent_frames], frames["time"], rtol=1e-9)
    np.testing.assert_allclose(
        [p[-8:] for p in sent_frames], frames[[f"c_{e}" for e in EMOTIONS]], atol=1e-7
    )
    starts = [m.params for m in messages if m.address == "/padlab/trial/start"]
    assert [s[0] for s in starts] == [1, 2]
    assert messages[0].address == "/padlab/session/start"
    assert messages[-1].params == ["complete"]
    assert summary == f"OSC to 127.0.0.1:{osc.target.port}: {len(messages)} messages sent"


class _Flat:
    """Renderer stand-in: an image whose grey level is the summed C."""

    def render(self, c):
        return np.full((16, 16, 3), min(255, int(100 * c.sum())), np.uint8)

    def close(self):
        pass


def test_the_session_folder_replays(tmp_path):
    from experiment.replay import ReplayOptions, replay_trial

    frames = _run(tmp_path, [])
    out = tmp_path / "replay"
    result = replay_trial(
        tmp_path / "ses-1",
        2,
        f"{out}/",
        lambda face, size: _Flat(),
        ReplayOptions(size=16, progress=False),
    )
    trial2 = frames[frames["trial"] == 2]
    # The headless display flips exactly every 1/60 s: one video frame per recorded frame.
    assert (result.frames, result.fps, result.face) == (len(trial2), 60.0, "default")
    assert len(list(out.glob("frame_*.png"))) == len(trial2)
