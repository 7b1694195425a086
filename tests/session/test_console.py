"""The experimenter console (#14 item 3): status line and JSON file, off the frame loop."""

from __future__ import annotations

import io
import json
import timeit
from pathlib import Path

import numpy as np
from support import headless_session

from experiment.app.console import ExperimenterConsole
from experiment.cli import main
from experiment.devices.sample import Sample
from experiment.record import pack_frame
from experiment.session.runner import run_session

TINY = Path(__file__).parent / "data" / "tiny.yaml"


def run_with_console(tmp_path, **kw):
    out = io.StringIO()
    console = ExperimenterConsole(
        3, streams=("osc",), status_file=tmp_path / "status.json", out=out, interval=0.005, **kw
    )
    spec, io_, paths, log = headless_session(tmp_path / "s", extra_observers=(console,))
    assert run_session(spec, io_) == "complete"
    log.close()
    console.close()
    return json.loads((tmp_path / "status.json").read_text()), out.getvalue(), spec


def test_the_status_file_and_line_follow_the_session(tmp_path):
    status, text, spec = run_with_console(tmp_path)
    last = spec.plan.trials[-1]
    assert (status["state"], status["trial"], status["n_trials"], status["trials_done"]) == (
        "complete",
        3,
        3,
        3,
    )
    assert (status["agent"], status["profile"], status["block"]) == (
        last.agent,
        last.profile,
        "main",
    )
    assert status["last_answer"]["question"] == "expressivity"
    assert status["remaining_s"] == 0.0 and status["stick"] == "connected"
    assert status["streams"] == ["osc"] and status["dropped_frames"] == 0
    final = text.rsplit("\r", 1)[-1].strip()
    assert final.startswith(f"trial 3/3 [main] {last.agent}/{last.profile} | complete | ")
    assert "| dropped 0 | stick connected | streams osc" in final


def test_blind_hides_agent_and_profile(tmp_path):
    status, text, _ = run_with_console(tmp_path, blind=True)
    assert (status["agent"], status["profile"]) == ("(hidden)", "(hidden)")
    assert "(hidden)/(hidden)" in text


def test_the_frame_hook_costs_well_under_a_microsecond_or_two():
    console = ExperimenterConsole(1)
    sample = Sample(0.0, 0.0, 0.0, 0.0, 0, True)
    record = pack_frame(1, 0, 0.0, 1 / 60, 0.0, sample, np.zeros(3), np.zeros((3, 8)))
    per_call = min(timeit.repeat(lambda: console.frame(record), number=10_000, repeat=5)) / 1e4
    assert per_call < 5e-6  # a 60 Hz frame lasts 16,667 us; this hook is an attribute store


def test_padlab_run_writes_the_status_file(virtual_display, tmp_path):
    data, status = tmp_path / "data", tmp_path / "live.json"
    assert (
        main(
            [
                "run",
                str(TINY),
                "--participant",
                "9",
                "--renderer",
                "none",
                "--fast-forward",
                "--data",
                str(data),
                "--console",
                "off",
                "--status",
                str(status),
                "--blind",
            ]
        )
        == 0
    )
    got = json.loads(status.read_text())
    assert (got["state"], got["trials_done"], got["n_trials"], got["agent"]) == (
        "complete",
        4,
        4,
        "(hidden)",
    )
