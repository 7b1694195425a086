"""Issue #11: frame records packed straight into the journal's row when no observer keeps them."""

from __future__ import annotations

import numpy as np

from experiment.record import SessionObserver, keeps_frames
from experiment.session.events import EventLog


class Keeper(SessionObserver):
    def __init__(self):
        self.kept = []

    def frame(self, record):
        self.kept.append(record)


class Counter(SessionObserver):
    keeps_frames = False

    def __init__(self):
        self.n = 0

    def frame(self, record):
        self.n += 1


class Lender(Counter):
    def __init__(self):
        super().__init__()
        self.row = np.zeros(40)

    def frame_row(self):
        return self.row


def test_an_observer_keeps_frames_if_it_says_so_or_has_its_own_frame_hook():
    assert keeps_frames(Keeper()) is True  # its own hook, nothing declared
    assert keeps_frames(Counter()) is False  # declared
    assert keeps_frames(SessionObserver()) is False  # the base class's hook keeps nothing


def test_the_loop_gets_the_journal_s_row_only_when_nobody_keeps_records():
    lender = Lender()
    assert EventLog([lender, Counter(), SessionObserver()], float).frame_row() is lender.row
    assert EventLog([lender, Keeper()], float).frame_row() is None
    assert EventLog([Counter()], float).frame_row() is None  # nobody lends a row


def _scripted_session(tmp_path, *observers):
    """A headless session whose stick replays a trajectory; the observers besides the log."""
    from dataclasses import replace

    from support import headless_session, tiny_protocol

    from experiment.devices.scripted import ScriptedSource, load_trajectory
    from experiment.session.runner import run_session

    tmp_path.mkdir()
    traj = tmp_path / "traj.csv"
    traj.write_text("trial,time,x,y,z\n1,0,0.5,0,0\n1,1,0.5,0.6,-0.2\n2,0,-0.3,0.1,0.9\n")
    spec, io, paths, log = headless_session(tmp_path, replace(tiny_protocol(), questions=()))
    source = ScriptedSource(load_trajectory(traj), clock=io.clock)
    source.start()
    io = replace(io, source=source)
    spec = replace(spec, observers=(log, source, *observers))  # the participant observes not
    assert run_session(spec, io) == "complete"
    log.close()
    return log.journal.in_place, paths


def test_a_session_without_record_keepers_packs_frames_into_the_journal(tmp_path):
    copied, a = _scripted_session(tmp_path / "a", Counter(), Keeper())
    in_place, b = _scripted_session(tmp_path / "b", Counter())
    assert copied == 0  # Keeper keeps every record: each is a new array, copied
    n = len((a.frames_csv).read_text().splitlines()) - 1
    assert in_place == n > 0  # nobody keeps them: every frame packed in place
    for name in ("frames_csv", "trials_csv", "journal"):
        assert getattr(a, name).read_bytes() == getattr(b, name).read_bytes(), name
