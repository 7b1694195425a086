"""Replay with the real face (coarse mesh, tiny images, the session's headless GL context)."""

from __future__ import annotations

import imageio.v3 as iio
import numpy as np
import pytest

from experiment.replay import ReplayOptions, replay_trial
from experiment.replay.render import face_renderer_factory

SIZE = 48


@pytest.fixture(scope="module")
def coarse_face():
    from experiment.face import load_face

    return load_face("default", resolution_mm=4)


def test_first_frame_matches_the_neutral_render(session, tmp_path, gl_ctx, coarse_face):
    from experiment.face import render_image

    make = face_renderer_factory(samples=0, resolution_mm=4, ctx=gl_ctx)
    out = tmp_path / "frames"
    result = replay_trial(session, 1, f"{out}/", make, ReplayOptions(size=SIZE, progress=False))
    assert (result.frames, result.face) == (6, "default")
    pngs = sorted(out.glob("frame_*.png"))
    assert len(pngs) == 6
    first = iio.imread(pngs[0])
    neutral = render_image(coarse_face, np.zeros(8), size=SIZE, ctx=gl_ctx, samples=0)
    gl_ctx.detect_framebuffer(0).use()  # render_image leaves its released framebuffer bound
    np.testing.assert_array_equal(first, neutral)
    # Frame 5 shows C = 0.25 on emotion 5 (relief): the face has moved.
    assert np.abs(iio.imread(pngs[5]).astype(int) - neutral).max() > 0


def test_reduced_replay_renders_small_and_scales_to_the_video_size(
    session, tmp_path, gl_ctx, coarse_face
):
    from PIL import Image

    from experiment.face import render_image

    make = face_renderer_factory(samples=0, resolution_mm=4, ctx=gl_ctx, render_px=SIZE // 2)
    out = tmp_path / "frames"
    result = replay_trial(session, 1, f"{out}/", make, ReplayOptions(size=SIZE, progress=False))
    first = iio.imread(sorted(out.glob("frame_*.png"))[0])
    assert result.frames == 6 and first.shape == (SIZE, SIZE, 3)
    small = render_image(coarse_face, np.zeros(8), size=SIZE // 2, ctx=gl_ctx, samples=0)
    gl_ctx.detect_framebuffer(0).use()
    # the half-size render, resized bilinearly: exactly what the replay wrote
    scaled = np.asarray(Image.fromarray(small).resize((SIZE, SIZE), Image.Resampling.BILINEAR))
    np.testing.assert_array_equal(first, scaled)
