"""What a lab reads in the data: agent attributes, resume and SIGTERM events (issue #14)."""

from __future__ import annotations

import json
from dataclasses import replace
from types import MappingProxyType

import pytest
from support import headless_session, tiny_protocol

from experiment.datalog.csvfiles import read_rows
from experiment.record import trial_columns
from experiment.session.runner import run_session

LABELS = {
    "low_expressivity": {"condition": "low", "gender": "f"},
    "high_expressivity": {"condition": "high", "gender": "m"},
    "slow": {"condition": "low", "gender": "m"},
}


def labelled_protocol():
    p = tiny_protocol()
    agents = {
        k: replace(a, face=f"face_{k[:4]}", labels=MappingProxyType(LABELS[k]))
        for k, a in p.agents.items()
    }
    return replace(p, agents=MappingProxyType(agents))


def test_trials_csv_has_the_face_and_every_label_of_the_agent(tmp_path):
    spec, io, paths, log = headless_session(tmp_path, protocol=labelled_protocol())
    assert run_session(spec, io) == "complete"
    log.close()
    header, rows = read_rows(paths.trials_csv)
    assert header == list(
        trial_columns(["profile_choice", "expressivity"], ("condition", "gender"))
    )
    for row, planned in zip(rows, spec.plan.trials, strict=True):
        assert row["face"] == f"face_{planned.agent[:4]}"
        assert (row["condition"], row["gender"]) == (
            LABELS[planned.agent]["condition"],
            LABELS[planned.agent]["gender"],
        )
    starts = [
        json.loads(e["detail"])
        for e in read_rows(paths.events_csv)[1]
        if e["kind"] == "trial_start"
    ]
    assert [s["condition"] for s in starts] == [
        LABELS[t.agent]["condition"] for t in spec.plan.trials
    ]


def test_a_resume_before_any_finished_trial_is_logged_as_resume(tmp_path):
    spec, io, paths, log = headless_session(tmp_path, resumed=True)
    assert run_session(spec, io) == "complete"
    log.close()
    kinds = [e["kind"] for e in read_rows(paths.events_csv)[1]]
    assert kinds[0] == "resume" and "session_start" not in kinds


class Terminating:
    """A renderer whose 10th frame gets the SIGTERM handler's exception."""

    def __init__(self):
        self.calls = 0

    def draw(self, c):
        self.calls += 1
        if self.calls == 10:
            raise KeyboardInterrupt("terminated (SIGTERM)")


def test_sigterm_is_logged_as_terminated_not_ctrl_c(tmp_path):
    spec, io, paths, log = headless_session(tmp_path)
    boom = Terminating()
    io = type(io)(**{**io.__dict__, "renderers": lambda face: boom})
    with pytest.raises(KeyboardInterrupt):
        run_session(spec, io)
    log.close()
    aborts = [e["detail"] for e in read_rows(paths.events_csv)[1] if e["kind"] == "abort"]
    assert aborts == ["terminated (SIGTERM)"]


def test_a_20_s_trial_at_60_hz_logs_1200_frames(tmp_path):
    protocol = replace(tiny_protocol(duration=20.0, profiles=("fast",)), questions=())
    spec, io, paths, log = headless_session(tmp_path, protocol=protocol)
    assert run_session(spec, io) == "complete"
    log.close()
    row = read_rows(paths.trials_csv)[1][0]
    # 20 s x 60 Hz = 1,200 frame periods; the last frame is shown at 1199/60 s
    assert int(row["n_frames"]) == 1200
    assert float(row["duration"]) == pytest.approx(1199 / 60, abs=1e-6)
