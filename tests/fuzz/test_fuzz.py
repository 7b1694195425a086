"""The fuzz test of issue #13: seeded, time-bounded mutations of every kind of user file and
of a recorded session folder; no traceback, no case over 5 s, peak memory bounded.

It runs tests/fuzz/fuzzer.py in a child process with an address-space limit, so that a
regression (an alias bomb expanded again) fails here instead of exhausting the machine.
Numbers before and after the fix (same seeds): see the docstring of fuzzer.py.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

FUZZER = Path(__file__).with_name("fuzzer.py")
ROOT = FUZZER.parents[2]
#: The fuzzing process may use this much address space (numba and pandas alone map ~600 MB).
MEMORY_MB = 3000
#: Its resident memory must stay under this (after the fix: about 260 MB).
PEAK_RSS_MB = 1000


@pytest.mark.parametrize("seed", [1])
def test_fuzzed_inputs_never_traceback_or_hang(seed):
    out = subprocess.run(
        [
            sys.executable,
            str(FUZZER),
            "--seed",
            str(seed),
            "--cases",
            "160",
            "--budget",
            "30",
            "--memory-mb",
            str(MEMORY_MB),
        ],
        capture_output=True,
        text=True,
        timeout=300,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        cwd=ROOT,
    )
    assert out.returncode == 0, out.stderr[-2000:]
    summary = json.loads(out.stdout)
    assert summary["tracebacks"] == []
    assert summary["hangs"] == []
    assert summary["slowest_s"] < 5.0
    assert summary["peak_rss_mb"] < PEAK_RSS_MB
    # every kind was tried (files: 32 cases each; sessions: 40 folders x 3 readers)
    assert set(summary["by_kind"]) == {
        "calibration",
        "expression",
        "face",
        "profile",
        "protocol",
        "session/read_folder",
        "session/recover",
        "session/replay",
    }
    assert summary["cases"] >= 100  # fewer only if the 30 s budget ran out first
