"""examples/osc_receiver.py prints what an OscStream sends (run as a real process)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

from experiment.streams.osc import OscStream, OscTarget

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "osc_receiver.py"


def test_example_receiver_prints_the_stream(free_port, make_record):
    proc = subprocess.Popen(
        [sys.executable, str(EXAMPLE), "--port", str(free_port), "--count", "4", "--idle", "10"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        assert proc.stderr.readline().strip() == f"listening on 127.0.0.1:{free_port}"
        stream = OscStream(OscTarget("127.0.0.1", free_port), include_participant=True)
        stream.session_started({"participant": "p07", "session": "1", "protocol": "demo"})
        stream.trial_started(SimpleNamespace(index=1, agent="B", face="default"), "fast")
        stream.frame(make_record(1, 0, 2.5))
        stream.frame(make_record(1, 1, 2.5 + 1 / 60))
        stream.close()
        out, err = proc.communicate(timeout=20)
    finally:
        proc.kill()
    lines = out.splitlines()
    assert lines[:2] == ["/padlab/session/start p07 1 demo", "/padlab/trial/start 1 B fast default"]
    assert lines[2] == (
        "trial   1 frame      0 t     2.500  P +0.25 A -0.50 D +0.75  "
        "C fea 0.00 dis 0.05 ang 0.10 rep 0.15 joy 0.20 rel 0.25 sat 0.30 adm 0.35"
    )
    assert lines[3].startswith("trial   1 frame      1 t     2.517")
    assert err.strip() == "4 messages received"
