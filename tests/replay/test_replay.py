"""replay_trial with a stand-in face: frame counts, content, outputs, recovered sessions."""

from __future__ import annotations

import csv

import imageio.v2 as iio2
import imageio.v3 as iio
import numpy as np
import pytest

from experiment.files.errors import UsageError
from experiment.replay import ReplayOptions, load_trial, replay_trial

QUIET = ReplayOptions(size=32, progress=False)


def _pngs(folder):
    return sorted(folder.glob("frame_*.png"))


def test_dir_has_one_png_per_recorded_frame(session, tmp_path, band_renderers, decode):
    out = tmp_path / "frames"
    result = replay_trial(session, 2, f"{out}/", band_renderers, QUIET)
    assert (result.frames, result.fps, result.face) == (12, 60.0, "other")  # agent B's face
    pngs = _pngs(out)
    assert len(pngs) == 12
    trial = load_trial(session, 2)
    for k, path in enumerate(pngs):
        np.testing.assert_allclose(decode(iio.imread(path)), trial.c[k], atol=0.5 / 255)
    with open(out / "index.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert [int(r["frame"]) for r in rows] == list(range(12))
    assert rows[3]["time"] == f"{5.0 + 3 / 60:.6f}"
    assert band_renderers.made[0].closed


def test_first_frame_is_the_neutral_render(session, tmp_path, band_renderers):
    out = tmp_path / "frames"
    replay_trial(session, 1, f"{out}/", band_renderers, QUIET)
    first = iio.imread(_pngs(out)[0])
    np.testing.assert_array_equal(first, band_renderers.made[0].render(np.zeros(8)))


def test_mp4_has_the_right_frame_count(session, tmp_path, band_renderers):
    out = tmp_path / "trial2.mp4"
    result = replay_trial(
        session, 2, str(out), band_renderers, ReplayOptions(size=32, fps=30, progress=False)
    )
    assert result.frames == 6  # 12 frames at 60 Hz = 0.2 s = 6 frames at 30 fps
    reader = iio2.get_reader(out)
    assert reader.count_frames() == 6
    assert reader.get_meta_data()["fps"] == 30.0
    assert reader.get_data(0).shape == (32, 32, 3)
    assert not list(tmp_path.glob("*.partial.*"))


def test_gif_loops_at_25_fps(session, tmp_path, band_renderers):
    out = tmp_path / "trial2.gif"
    result = replay_trial(session, 2, str(out), band_renderers, QUIET)
    assert (result.frames, result.fps) == (5, 25.0)  # ceil(0.2 s x 25)
    meta = iio.immeta(out)
    assert (meta["loop"], meta["duration"]) == (0, 40)


def test_panel_is_drawn_on_the_right(session, tmp_path, band_renderers):
    out = tmp_path / "frames"
    replay_trial(
        session, 2, f"{out}/", band_renderers, ReplayOptions(size=64, panel=True, progress=False)
    )
    images = [iio.imread(p) for p in _pngs(out)]
    assert images[0].shape == (64, 64 + 52, 3)  # panel width 2 * round(0.4 * 64)
    np.testing.assert_array_equal(
        images[5][:, :64], band_renderers.made[0].render(load_trial(session, 2).c[5])
    )
    assert not np.array_equal(images[0][:, 64:], images[5][:, 64:])  # bars and point move


def test_recovered_session(tmp_path, band_renderers, make_session, frames_for):
    # Trial 2 was restarted after a crash (its first attempt has 4 frames), trial 3 was
    # cut by a crash: no trials.csv row and a torn last frames.csv line.
    frames = frames_for(1, 6, 1.0) + frames_for(2, 4, 3.0) + frames_for(2, 9, 9.0)
    frames += frames_for(3, 7, 20.0)
    trials = [
        {"trial": 1, "profile": "fast", "agent": "A"},
        {"trial": 2, "profile": "slow", "agent": "B"},
    ]
    folder = make_session(tmp_path / "ses-2", frames, trials, torn_tail="3,7,20.1166,0.0")
    assert load_trial(folder, 2).time[0] == 9.0
    out = tmp_path / "t3"
    result = replay_trial(folder, 3, f"{out}/", band_renderers, QUIET)
    assert result.frames == 7
    assert result.face == "default"
    assert result.note == "trial not in trials.csv; using face 'default'"
    assert replay_trial(folder, 2, f"{tmp_path / 't2'}/", band_renderers, QUIET).frames == 9


def test_bad_inputs_are_usage_errors(session, tmp_path, band_renderers):
    with pytest.raises(UsageError, match=r"has no frames for trial 7; trials with frames: 1, 2"):
        replay_trial(session, 7, str(tmp_path / "x.mp4"), band_renderers, QUIET)
    with pytest.raises(UsageError, match=r"is not a PADlab session folder \(no session.json"):
        replay_trial(tmp_path, 1, str(tmp_path / "x.mp4"), band_renderers, QUIET)
    with pytest.raises(UsageError, match=r"expected FILE.mp4, FILE.gif or DIR/"):
        replay_trial(session, 1, str(tmp_path / "x.avi"), band_renderers, QUIET)
    with pytest.raises(UsageError, match=r"--size: expected an even number"):
        replay_trial(session, 1, str(tmp_path / "x.mp4"), band_renderers, ReplayOptions(size=33))
    (tmp_path / "old.mp4").write_bytes(b"")
    with pytest.raises(UsageError, match=r"old.mp4 exists \(use --overwrite"):
        replay_trial(session, 1, str(tmp_path / "old.mp4"), band_renderers, QUIET)


def test_killed_session_not_recovered_reads_the_journal(
    tmp_path, band_renderers, make_session, frames_for
):
    from experiment.datalog.journal import FrameJournal
    from experiment.record import FrameRecord

    # Killed during trial 2: frames.csv has trial 1 only, the journal has both; the face
    # comes from trial 2's trial_start event (no trials.csv row).
    folder = make_session(
        tmp_path / "ses-3", frames_for(1, 6, 1.0), [{"trial": 1, "profile": "fast", "agent": "A"}]
    )
    journal = FrameJournal(folder / "frames.journal")
    for row in frames_for(1, 6, 1.0) + frames_for(2, 10, 4.0):
        journal.append(
            FrameRecord(*row[:12], np.array(row[12:20]), np.array(row[20:28]), np.array(row[28:36]))
        )
    journal.close()
    (folder / "events.csv").write_text(
        'time,trial,kind,detail\n4.0,2,trial_start,"{""agent"": ""Z"", ""face"": ""other""}"\n'
    )
    result = replay_trial(folder, 2, f"{tmp_path / 'out'}/", band_renderers, QUIET)
    assert (result.frames, result.face) == (10, "other")
    assert result.note == "frames read from frames.journal (session not recovered)"
    with pytest.raises(UsageError, match=r"trials with frames: 1, 2$"):
        load_trial(folder, 5)
