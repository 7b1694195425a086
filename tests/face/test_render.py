"""Rendering on tiny framebuffers: exact pixels, determinism, C = 0, skin and wrinkles."""

from __future__ import annotations

import numpy as np
import pytest
from face_helpers import c_of, cheek_pixels, front_pixel, patch, with_skin

from experiment.face.headless import BACKGROUND, HeadlessRenderer, render_image
from experiment.face.renderer import FaceRenderer

SIZE = 32


def _render(gl_ctx, face, c, *, size=SIZE, blend=True, **kw):
    with HeadlessRenderer(face, size, ctx=gl_ctx, samples=0, blend=blend) as r:
        return r.render(c, **kw)


def test_background_and_face_pixels(gl_ctx, coarse_face):
    img = _render(gl_ctx, coarse_face, np.zeros(8))
    assert img.shape == (SIZE, SIZE, 3) and img.dtype == np.uint8
    # the clear colour converts to 8 bits by round(255 x value)
    expected = tuple(int(round(255 * v)) for v in BACKGROUND)
    assert tuple(img[0, 0]) == expected and tuple(img[0, -1]) == expected
    assert tuple(img[SIZE // 2, SIZE // 2]) != expected, "the face covers the centre"


def test_rendering_is_deterministic(gl_ctx, coarse_face):
    c = c_of(joy=0.6, admiration=0.3)
    a = _render(gl_ctx, coarse_face, c)
    b = _render(gl_ctx, coarse_face, c)
    np.testing.assert_array_equal(a, b)


def test_c_zero_is_bit_identical_to_the_static_neutral_mesh(gl_ctx, coarse_face):
    blended = _render(gl_ctx, coarse_face, np.zeros(8))
    static = _render(gl_ctx, coarse_face, np.zeros(8), blend=False)
    np.testing.assert_array_equal(blended, static)
    assert not np.array_equal(_render(gl_ctx, coarse_face, c_of(fear=1.0)), static)


def test_render_image_uses_the_given_context_and_restores_its_framebuffer(gl_ctx, coarse_face):
    fbo = gl_ctx.simple_framebuffer((8, 8))
    fbo.use()
    img = render_image(coarse_face, np.zeros(8), size=SIZE, ctx=gl_ctx, samples=0)
    assert gl_ctx.fbo is fbo
    np.testing.assert_array_equal(img, _render(gl_ctx, coarse_face, np.zeros(8)))
    gl_ctx.detect_framebuffer(0).use()
    fbo.release()


def test_pose_none_equals_zero_pose_and_a_pose_turns_the_head(gl_ctx, coarse_face):
    a = _render(gl_ctx, coarse_face, np.zeros(8))
    b = _render(gl_ctx, coarse_face, np.zeros(8), pose=(0.0, 0.0, 0.0))
    np.testing.assert_array_equal(a, b)
    turned = _render(gl_ctx, coarse_face, np.zeros(8), pose=(0.0, 0.4, 0.0))
    assert np.abs(turned.astype(int) - a).mean() > 2


def test_draw_rejects_bad_input(gl_ctx, coarse_face):
    r = FaceRenderer(gl_ctx, coarse_face)
    try:
        with pytest.raises(ValueError, match="shape"):
            r.draw(np.zeros(7))
        with pytest.raises(ValueError, match="finite"):
            r.draw(np.full(8, np.nan))
        with pytest.raises(ValueError, match="unknown view"):
            r.draw(np.zeros(8), view="profile")
    finally:
        r.release()


def _saturation(px):
    mx, mn = px.max(axis=1), px.min(axis=1)
    return float(np.mean((mx - mn) / np.maximum(mx, 1)))


def test_blush_raises_the_red_green_ratio_on_the_cheeks(gl_ctx, coarse_face):
    size = 96
    off = with_skin(coarse_face, blush=0.0)
    c = c_of(anger=1.0)
    flushed = cheek_pixels(coarse_face, _render(gl_ctx, coarse_face, c, size=size), size)
    plain = cheek_pixels(off, _render(gl_ctx, off, c, size=size), size)
    neutral = cheek_pixels(coarse_face, _render(gl_ctx, coarse_face, np.zeros(8), size=size), size)
    rg = lambda px: float(np.mean(px[:, 0] / np.maximum(px[:, 1], 1)))  # noqa: E731
    assert rg(flushed) > rg(plain) + 0.05
    assert rg(flushed) > rg(neutral) + 0.05
    reproach = cheek_pixels(
        coarse_face, _render(gl_ctx, coarse_face, c_of(reproach=1.0), size=size), size
    )
    # reproach raises and turns the head (its head units): compare it with the neutral face
    # in the same pose, so both sample the same cheek
    from experiment.face.expression_pose import table_pose

    held = table_pose(coarse_face.tables["reproach"])
    neutral_held = cheek_pixels(
        coarse_face, _render(gl_ctx, coarse_face, np.zeros(8), size=size, pose=held), size
    )
    # reproach is cool contempt, not anger's heat: no flush (reproach.xml, issue #10 round 2)
    assert abs(rg(reproach) - rg(neutral_held)) < 0.02


def test_pallor_lowers_the_saturation(gl_ctx, coarse_face):
    size = 96
    off = with_skin(coarse_face, pallor=0.0)
    for emotion in ("fear", "distress"):
        c = c_of(**{emotion: 1.0})
        pale = cheek_pixels(coarse_face, _render(gl_ctx, coarse_face, c, size=size), size)
        plain = cheek_pixels(off, _render(gl_ctx, off, c, size=size), size)
        assert _saturation(pale) < _saturation(plain) - 0.03, emotion


def test_wrinkles_follow_the_blended_faps_and_clamp(gl_ctx, coarse_face):
    flat = with_skin(coarse_face, wrinkles=0.0)
    size = 64
    # at C = 0 every wrinkle weight is 0: the gain changes nothing
    np.testing.assert_array_equal(
        _render(gl_ctx, coarse_face, np.zeros(8), size=size),
        _render(gl_ctx, flat, np.zeros(8), size=size),
    )
    for emotion, channel in (
        ("fear", "forehead_l"),
        ("anger", "frown"),
        ("joy", "crow_l"),
        ("joy", "naso_r"),
    ):
        w = coarse_face.wrinkle_weights(c_of(**{emotion: 1.0}))
        assert w[channel] > 0.3, (emotion, channel)
    c = c_of(fear=1.0)
    assert not np.array_equal(
        _render(gl_ctx, coarse_face, c, size=size), _render(gl_ctx, flat, c, size=size)
    )
    w = coarse_face.wrinkle_weights(np.ones(8))
    assert all(0.0 <= v <= 1.0 for v in w.values())
    # anger's own frown drive is 1.75 (its brow squeeze and lowering, bake.wrinkle_channels):
    # the weight clamps to 1 (under the blend rule a blend of all eight stays below that)
    assert coarse_face.wrinkle_weights(c_of(anger=1.0))["frown"] == 1.0, "weights clamp to 1"


def _front_pixels(face, img, size, x, y):
    """Pixels around the head vertex nearest (x, y) on the front of the head."""
    return patch(img, front_pixel(face.mesh, x, y, size), radius=2)


def test_the_hairline_recedes_at_the_temples(gl_ctx, coarse_face):
    """Not a straight cut across the forehead: skin at the front corners, hair in the middle.

    At 6.6 cm above the eyes the mesh's hair mask is full across the whole front (its ramp
    ends at 6.4-6.7 cm there, measured on the 3 mm default mesh, 2026-12-18), so only the
    shader's recession leaves skin at the temples; before it, both read as hair.
    """
    size = 160
    img = _render(gl_ctx, coarse_face, np.zeros(8), size=size)
    y = coarse_face.mesh.landmarks.eye_left[1] + 6.6
    lum = lambda px: float(np.mean(px @ np.array([0.3, 0.59, 0.11])))  # noqa: E731
    middle = lum(_front_pixels(coarse_face, img, size, 0.3, y))
    for side in (1.0, -1.0):
        temple = lum(_front_pixels(coarse_face, img, size, side * 3.7, y))
        # measured on the 4 mm test mesh, 2026-12-18: temples 142 and 182, middle 60 (8-bit
        # luminance); main's shader (23e80e8) gave 39 at the temple, 72 in the middle.
        # With the 2:1 key-to-fill light (2026-12-22) the temple on the fill side (the
        # face's left) is 101, the key side 179, the middle 53: skin still reads nearly
        # twice as light as the hair beside it
        assert temple > middle + 40, (side, temple, middle)


def _strand_tilt(img: np.ndarray, centre, radius: int = 12) -> float:
    """Tilt (deg from vertical, + = leaning right going up) of the strands in a patch:
    the dominant orientation of the luminance gradient (structure tensor), which lies
    across the strands."""
    y = img.astype(float) @ np.array([0.3, 0.59, 0.11])
    gy, gx = np.gradient(y)
    c, r = (int(round(v)) for v in centre)
    sl = (slice(r - radius, r + radius + 1), slice(c - radius, c + radius + 1))
    jxx, jyy, jxy = (gx[sl] ** 2).sum(), (gy[sl] ** 2).sum(), (gx[sl] * gy[sl]).sum()
    return float(0.5 * np.degrees(np.arctan2(2.0 * jxy, jxx - jyy)))


def test_parted_hair_sweeps_away_from_the_parting(gl_ctx, coarse_face):
    """Over the forehead the strands lean away from the parting on either side (not a
    fringe combed straight down).

    8 cm above the eyes, measured 2026-12-22 at 512 px: the far side (x = -2.5, -1.5 cm)
    +18 to +23 deg, the parting's own side (x = 3.0, 3.4 cm) -16 to -18 deg; before the
    sweep +2.5 to +3.6 and -7.7 to +0.9.
    """
    size = 512
    img = _render(gl_ctx, coarse_face, np.zeros(8), size=size)
    y = coarse_face.mesh.landmarks.eye_left[1] + 8.0
    for x, sign in ((-2.5, 1.0), (-1.5, 1.0), (3.0, -1.0), (3.4, -1.0)):
        tilt = _strand_tilt(img, front_pixel(coarse_face.mesh, x, y, size))
        assert sign * tilt > 10.0, (x, tilt)


def test_the_parting_is_a_faint_line_not_a_seam(gl_ctx, coarse_face):
    """The scalp shows along the parting as a faint line, mostly covered by stray hairs.

    The brightest pixel of a row across the parting (x 1.4-3.0 cm, 512 px, 8-bit
    luminance) against the row's median, at its largest over the rows 7.8-9.6 cm above
    the eyes: 22.6 with a fifth of the scalp line showing (measured 2026-12-22); 31.6
    with a third, which still read as a pale seam at 768 px and a ladder of stitches at
    1536 px (a 2 mm line of bare scalp, before, both naive viewers of two blind sets
    called a pale seam); 11.1 with no line at all (the strands' own highlights).
    """
    size = 512
    img = _render(gl_ctx, coarse_face, np.zeros(8), size=size).astype(float)
    lum = img @ np.array([0.3, 0.59, 0.11])
    ey = coarse_face.mesh.landmarks.eye_left[1]
    contrast = []
    for y in np.arange(ey + 7.8, ey + 9.61, 0.3):
        (c0, r0), (c1, _) = (front_pixel(coarse_face.mesh, x, y, size) for x in (1.4, 3.0))
        row = lum[int(round(r0)), int(c0) : int(c1) + 1]
        contrast.append(float(row.max() - np.median(row)))
    assert 14.0 < max(contrast) < 28.0


def _vertical_profile(img: np.ndarray, mesh, x: float, y_top: float, y_bottom: float):
    """The image's column under front_point(x, ...) from y_top down to y_bottom (a square
    render's rows between the two points' projections)."""
    size = img.shape[0]
    (col, top), (_, bottom) = (front_pixel(mesh, x, y, size) for y in (y_top, y_bottom))
    return img[int(top) : int(bottom) + 1, int(round(col))]


def _wrinkle_diff(gl_ctx, face, c: np.ndarray, size: int) -> np.ndarray:
    """Luminance of the face at C with its wrinkles minus without (4x multisampled)."""
    lum = np.array([0.2126, 0.7152, 0.0722])
    out = []
    for f in (face, with_skin(face, wrinkles=0.0)):
        with HeadlessRenderer(f, size, ctx=gl_ctx, samples=4) as r:
            out.append(r.render(c).astype(float) @ lum)
    return out[0] - out[1]


def _dark_runs(profile: np.ndarray, threshold: float) -> list[int]:
    """Lengths of the runs of consecutive values below ``threshold``."""
    runs, n = [], 0
    for dark in profile < threshold:
        if dark:
            n += 1
        elif n:
            runs.append(n)
            n = 0
    return runs + ([n] if n else [])


def test_crows_feet_are_fine_lines_not_streaks(gl_ctx, coarse_face):
    """Joy's crow's feet, 5 mm past the outer eye corner at display size (768 px, 30 px
    per cm): several fine creases, none a broad dark band.

    Measured 2026-12-22 on a vertical line 1.9 cm out from the eye centre (luminance of
    joy minus joy without wrinkles): four creases 3-4 px wide, the darkest -23.5; the
    three folds fanning from the corner before them gave three runs, one 8 px (2.7 mm)
    wide and -40.8 deep, which read as streaks drawn from the eye.
    """
    diff = _wrinkle_diff(gl_ctx, coarse_face, c_of(joy=1.0), 768)
    ex, ey = coarse_face.mesh.landmarks.eye_left[:2]
    profile = _vertical_profile(diff, coarse_face.mesh, ex + 1.9, ey + 1.2, ey - 1.2)
    runs = _dark_runs(profile, -3.0)
    assert len(runs) >= 3, runs
    assert max(runs) <= 5, f"a crease {max(runs)} px wide: {runs}"
    assert -30.0 < profile.min() < -10.0, "visible, not painted"


def test_forehead_lines_are_few_and_soft(gl_ctx, coarse_face):
    """Fear's forehead at 512 px: two or three lines above the brows, not a ribbed field.

    Measured 2026-12-22 on a vertical line 5 mm inside the pupil line, from 2.2 to 6.5 cm
    above the eyes (luminance of fear minus fear without wrinkles, below -4): three lines,
    the darkest -17.1 on the default face; four lines down to -20.9 when the lines ran
    3.6 cm up the forehead, which a naive viewer called exaggerated and drawn on
    (the women's faces, blind set of seed 1223).
    """
    diff = _wrinkle_diff(gl_ctx, coarse_face, c_of(fear=1.0), 512)
    ex, ey = coarse_face.mesh.landmarks.eye_left[:2]
    profile = _vertical_profile(diff, coarse_face.mesh, ex - 0.5, ey + 6.5, ey + 2.2)
    runs = _dark_runs(profile, -4.0)
    assert 2 <= len(runs) <= 3, runs
    assert -25.0 < profile.min() < -8.0, "visible, not carved"
