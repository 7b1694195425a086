"""A session with the agent's life on (issue #10, deliverable 5): what is drawn is what is
logged, the log is the seeded schedule, and ``padlab replay`` draws the logged blinks."""

from __future__ import annotations

import csv
from dataclasses import replace

import imageio.v3 as iio
import numpy as np
import pytest
from support import headless_session, tiny_protocol

from experiment.app.wiring import trial_life
from experiment.datalog.csvfiles import read_rows
from experiment.life import AgentLife, LifeSettings
from experiment.record import FRAME_COLUMNS, LIFE_COLUMNS
from experiment.replay import ReplayOptions, load_trial, replay_trial
from experiment.replay.render import face_renderer_factory
from experiment.session.runner import run_session

PERIOD = 1 / 60  # the headless display's refresh
#: Short blink intervals and fixations so that a 2 s trial has blinks and saccades.
BUSY = LifeSettings(
    enabled=True, blink_interval=(0.6, 1.0), fixation=(0.2, 0.5), gaze_amplitude=6.0
)


class Drawn:
    """A renderer that keeps what it was asked to draw."""

    def __init__(self):
        self.calls: list[tuple] = []

    def draw(self, c, life=None):
        self.calls.append((c.copy(), None if life is None else life.copy()))


def run(tmp_path, life: LifeSettings | None):
    protocol = tiny_protocol(duration=2.0, profiles=("fast",))
    if life is not None:
        protocol = replace(protocol, life=life)
    spec, io, paths, log = headless_session(tmp_path, protocol=protocol)
    drawn = Drawn()
    spec = replace(spec, life=trial_life(protocol, spec.plan))
    io = replace(io, renderers=lambda face: drawn)
    assert run_session(spec, io) == "complete"
    log.close()
    header, rows = read_rows(paths.frames_csv)
    assert header == list(FRAME_COLUMNS)
    table = np.loadtxt(paths.frames_csv, delimiter=",", skiprows=1, ndmin=2)
    return spec, paths, drawn, table


def test_the_logged_life_is_what_was_drawn_and_the_seeded_schedule(tmp_path):
    spec, _, drawn, table = run(tmp_path, BUSY)
    life = table[:, -4:]
    assert len(drawn.calls) == len(table)
    np.testing.assert_allclose(
        np.array([d[1] for d in drawn.calls]), life, rtol=1e-9, atol=1e-12
    )  # frames.csv keeps 10 significant digits
    # Frame k's state is the schedule at the coming flip: 0, then last flip + one period.
    time = table[:, FRAME_COLUMNS.index("time")]
    t_life = np.r_[0.0, time[:-1] + PERIOD - time[0]]
    expected = np.zeros_like(life)
    schedule = AgentLife(BUSY, spec.plan.seed, 1)
    for k, t in enumerate(t_life):
        schedule.at_into(float(t), expected[k])
    # The logged times have 10 significant digits (~1e-9 s here); the fastest channel, a
    # 6 deg saccade in 34 ms, moves at most ~270 deg/s: 3e-7 deg per 1e-9 s, hence 1e-6.
    np.testing.assert_allclose(life, expected, rtol=0, atol=1e-6)
    assert life[:, 0].max() > 0.8 and life[:, 0].min() == 0.0  # at least one blink
    assert len(np.unique(life[:, 1])) > 3  # the gaze moved


def test_life_off_draws_and_logs_the_static_face(tmp_path):
    _, _, drawn, table = run(tmp_path, None)
    assert all(d[1] is None for d in drawn.calls)  # the renderer's call of today: draw(c)
    assert not table[:, -4:].any()
    assert FRAME_COLUMNS[-4:] == LIFE_COLUMNS


def test_replay_draws_a_logged_blink_with_closed_lids(tmp_path, gl_ctx):
    from experiment.face import load_face, render_image

    _, paths, _, table = run(tmp_path, replace(BUSY, breathing=False))
    frames = load_trial(paths.root, 1)
    np.testing.assert_array_equal(frames.life, table[:, -4:])
    k = int(np.argmax(frames.life[:, 0]))  # the most closed frame of the trial
    assert frames.life[k, 0] > 0.8
    out = tmp_path / "replay"
    make = face_renderer_factory(samples=0, resolution_mm=4, ctx=gl_ctx)
    replay_trial(paths.root, 1, f"{out}/", make, ReplayOptions(size=96, progress=False))
    with open(out / "index.csv", encoding="utf-8") as fh:
        video = {int(r["frame"]): int(r["video_frame"]) for r in csv.DictReader(fh)}
    shown = iio.imread(out / f"frame_{video[k]:06d}.png")
    face = load_face("default", resolution_mm=4)
    c, (blink, yaw, pitch) = frames.c[k], frames.life[k, :3]
    same = render_image(face, c, size=96, ctx=gl_ctx, samples=0, blink=blink, gaze=(yaw, pitch))
    gl_ctx.detect_framebuffer(0).use()
    np.testing.assert_array_equal(shown, same)  # the replay drew the logged life exactly
    closed = render_image(face, c, size=96, ctx=gl_ctx, samples=0, blink=1.0, gaze=(yaw, pitch))
    gl_ctx.detect_framebuffer(0).use()
    open_ = render_image(face, c, size=96, ctx=gl_ctx, samples=0, gaze=(yaw, pitch))
    gl_ctx.detect_framebuffer(0).use()

    def dist(a, b):
        return float(np.abs(a.astype(int) - b.astype(int)).sum())

    assert dist(shown, closed) < 0.5 * dist(shown, open_)  # the lids are (nearly) shut
    assert dist(open_, closed) > 0


@pytest.mark.parametrize("life", [None, np.zeros(4)])
def test_a_zero_life_renders_the_face_of_today_byte_for_byte(gl_ctx, life):
    from experiment.face import load_face
    from experiment.replay.render import CachedRenderer, FaceImageRenderer

    face = load_face("default", resolution_mm=4)
    c = np.linspace(0.0, 0.7, 8)
    inner = FaceImageRenderer(face, 64, samples=0, ctx=gl_ctx)
    try:
        today = inner.render(c)
        assert np.array_equal(CachedRenderer(inner).render(c, life), today)
    finally:
        inner.close()


def test_the_session_renderer_turns_a_life_state_into_the_face_arguments():
    from experiment.app.renderers import FaceStimRenderer, life_arguments

    class Stim:
        def __init__(self):
            self.calls = []

        def draw(self, c, **kw):
            self.calls.append(kw)

    r = FaceStimRenderer.__new__(FaceStimRenderer)  # without a window
    r._stim = Stim()
    r.draw(np.zeros(8))
    r.draw(np.zeros(8), np.array([0.5, 2.0, -1.0, 0.3]))
    assert r._stim.calls[0] == {}  # life off: today's call, draw(c)
    assert r._stim.calls[1] == life_arguments(np.array([0.5, 2.0, -1.0, 0.3]))
    assert life_arguments(np.array([0.5, 2.0, -1.0, 0.3])) == {
        "blink": 0.5,
        "gaze": (2.0, -1.0),
        "pose": (pytest.approx(0.3 * np.pi / 180), 0.0, 0.0),
    }
