"""replay on damaged data (issue #13, item 6): NaN, infinite, duplicated or out-of-order rows
give a replay of what is sound or a clear UsageError, never a traceback."""

from __future__ import annotations

import numpy as np
import pytest

from experiment.datalog.journal import HEADER, N_FIELDS
from experiment.files.errors import UsageError
from experiment.replay import ReplayOptions, load_trial, replay_trial

QUIET = ReplayOptions(size=32, progress=False)


def frames_with(frames_for, bad_rows):
    rows = frames_for(1, 6, 1.0)
    return rows[:3] + bad_rows + rows[3:]


@pytest.mark.parametrize("value", [float("nan"), float("inf"), float("-inf")])
@pytest.mark.parametrize("column", [0, 1, 2, 3, 20])  # trial, frame, time, dt, an N value
def test_non_finite_cells_are_dropped(
    tmp_path, frames_for, make_session, band_renderers, value, column
):
    bad = frames_for(1, 1, 1.03)[0]
    bad[column] = value
    folder = make_session(
        tmp_path / "ses-1",
        frames_with(frames_for, [bad]),
        [{"trial": 1, "profile": "fast", "agent": "A"}],
    )
    trial = load_trial(folder, 1)
    assert np.isfinite(trial.time).all() and np.isfinite(trial.c).all()
    result = replay_trial(folder, 1, f"{tmp_path}/out/", band_renderers, QUIET)
    assert result.frames >= 1


def test_duplicated_rows_are_dropped(tmp_path, frames_for, make_session, band_renderers):
    rows = frames_for(1, 6, 1.0)
    folder = make_session(
        tmp_path / "ses-1", rows + rows[2:4], [{"trial": 1, "profile": "fast", "agent": "A"}]
    )
    trial = load_trial(folder, 1)
    assert trial.frame.tolist() == [0, 1, 2, 3, 4, 5]


def test_times_going_backwards_are_dropped(tmp_path, frames_for, make_session, band_renderers):
    rows = frames_for(1, 6, 1.0)
    rows[4][2] = 0.5  # frame 4 before frame 0
    folder = make_session(tmp_path / "ses-1", rows, [{"trial": 1, "profile": "fast"}])
    trial = load_trial(folder, 1)
    assert np.all(np.diff(trial.time) > 0)


def test_only_nan_rows_names_the_trials(tmp_path, frames_for, make_session):
    bad = frames_for(1, 2, 1.0)
    for r in bad:
        r[2] = float("nan")
    folder = make_session(
        tmp_path / "ses-1", bad + frames_for(2, 3, 4.0), [{"trial": 2, "profile": "slow"}]
    )
    with pytest.raises(UsageError, match="no frames for trial 1; trials with frames: 2"):
        load_trial(folder, 1)


def test_nan_trials_in_the_journal(tmp_path, frames_for, make_session):
    folder = make_session(tmp_path / "ses-1", frames_for(2, 3, 4.0), [])
    junk = np.full((3, N_FIELDS), np.nan)
    (folder / "frames.journal").write_bytes(HEADER + junk.astype("<f8").tobytes())
    with pytest.raises(UsageError, match="no frames for trial 7; trials with frames: 2"):
        load_trial(folder, 7)


def test_huge_cells_are_dropped(tmp_path, frames_for, make_session, band_renderers):
    bad = frames_for(1, 1, 1.03)[0]
    bad[1] = 1e300  # a frame number no int64 holds
    folder = make_session(
        tmp_path / "ses-1", frames_with(frames_for, [bad]), [{"trial": 1, "profile": "fast"}]
    )
    assert len(load_trial(folder, 1).frame) == 6
