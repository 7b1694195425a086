"""Shading that reads less synthetic: the lighting ratio, separate teeth, the sclera, folds.

Measured on the coarse test faces (``COARSE_MM``) with the shipped appearances; the
bounds come from measurements of main (781aa9d) and of this shading on 2026-12-22 (EGL,
llvmpipe, LLVM 15.0.6), each stated where it is used.
"""

from __future__ import annotations

import numpy as np
import pytest
from face_helpers import COARSE_MM, c_of, front_pixel, patch, project, with_skin

from experiment.face import load_face
from experiment.face.headless import HeadlessRenderer

FACES = ("default", "ben", "chloe", "dara")
#: Rec. 709 luminance weights.
LUM = np.array([0.2126, 0.7152, 0.0722])


@pytest.fixture(scope="module")
def faces():
    return {name: load_face(name, resolution_mm=COARSE_MM) for name in FACES}


def _render(gl_ctx, face, c, size, *, samples=4):
    with HeadlessRenderer(face, size, ctx=gl_ctx, samples=samples) as r:
        return r.render(c)


def _scene_light(px: np.ndarray) -> np.ndarray:
    """Invert the shader's tone curve (exposure 0.45, Narkowicz's ACES fit, gamma 2.2):
    8-bit sRGB-ish pixels back to the linear scene radiance the lights gave."""
    x = np.linspace(0.0, 10.0, 100_001)
    e = 0.45 * x
    y = np.clip((e * (2.51 * e + 0.03)) / (e * (2.43 * e + 0.59) + 0.14), 0.0, 1.0)
    return np.interp((np.asarray(px, float) / 255.0) ** 2.2, y, x)


@pytest.mark.parametrize("name", FACES)
def test_the_key_side_of_the_face_takes_more_of_the_light(gl_ctx, faces, name):
    """A portrait lighting ratio: the cheek towards the key (the face's right) against the
    mirrored cheek, in scene light (the tone curve inverted: the same skin on both sides,
    so the ratio is the light's)."""
    face = faces[name]
    m = face.mesh
    lm = m.landmarks
    size = 256
    img = _render(gl_ctx, face, np.zeros(8), size, samples=0)
    light = []
    for side in (-1.0, 1.0):  # the face's right (key side), then its left
        at = front_pixel(m, side * (lm.eye_left[0] + 0.4), lm.eye_left[1] - 2.6, size)
        px = patch(img, at, radius=3)
        light.append(float((_scene_light(px) @ LUM).mean()))
    ratio = light[0] / light[1]
    # main (781aa9d) gave 1.23-1.33 (flat); a side key (x -0.74) gave 1.78-2.25, but its
    # terminator ran through the far eye socket, a dark jagged wedge from the brow to
    # the outer eye corner in every front view; the key nearer the camera gives 1.36
    # (ben, the broadest face) to 1.50 (dara), measured 2026-12-22, and 1.45-1.57 with
    # the rim's diffuse share at 0.6 and the fill at 0.30 (the same day): modelling that
    # keeps both halves of the face legible (a shadow at one mouth corner or eye reads
    # as a one-sided expression); above 3 the shadow side of dark skin would sink into
    # the background
    assert 1.3 < ratio < 3.0, f"{name}: key/fill {ratio:.2f}"


def _upper_tooth(face, pos, x, height=0.3):
    """Pixel (512 px, front) of the upper-tooth vertex nearest tooth coordinate x at
    the given height fraction, on the front of the arch."""
    m = face.mesh
    sl = m.part("teeth_upper")
    aux, p = m.aux[sl], pos[sl]
    back = p[:, 2] < p[:, 2].max() - 1.5
    i = np.argmin((aux[:, 0] - x) ** 2 + (aux[:, 1] - height) ** 2 + 10.0 * back)
    return project(p[i : i + 1], 512)[0]


@pytest.mark.parametrize("name", FACES)
def test_teeth_read_as_separate_teeth_at_512_px(gl_ctx, faces, name):
    """Joy's open smile at 512 px: the gaps between the four upper incisors are dark
    against the teeth beside them (not one white strip)."""
    face = faces[name]
    c = c_of(joy=1.0)
    pos = face.blend_positions(c)
    y = _render(gl_ctx, face, c, 512).astype(float) @ LUM
    for k in (-1, 0, 1):  # the gaps between the incisors (0: the midline)
        col, row = (int(round(v)) for v in _upper_tooth(face, pos, k))
        gap = y[row, col - 1 : col + 2].min()
        teeth = [
            y[int(round(r)), int(round(q))]
            for q, r in (_upper_tooth(face, pos, k - 0.5), _upper_tooth(face, pos, k + 0.5))
        ]
        # main (781aa9d): 0.52-0.80 of the neighbouring teeth (a strip with faint lines);
        # this shading 0.20-0.40, measured 2026-12-22, which at 384-512 px read as sparse,
        # gappy blocks to a naive viewer (a pixel-wide floor on the gap, at full
        # darkness); with the floored gap lighter in proportion 0.36-0.51
        assert gap < 0.52 * np.mean(teeth), (name, k, gap, teeth)


def _sclera(face, img, dx):
    """Mean pixel of the left eyeball's sclera at rest direction x = dx, just below the
    eye line (512 px, front)."""
    m = face.mesh
    sl = m.part("eye_l")
    aux, p = m.aux[sl], m.positions[sl]
    i = np.argmin((aux[:, 0] - dx) ** 2 + (aux[:, 1] + 0.05) ** 2 + 10.0 * (aux[:, 2] < 0))
    return patch(img, project(p[i : i + 1], 512)[0], radius=1).mean(axis=0)


@pytest.mark.parametrize("name", FACES)
def test_the_sclera_is_warm_off_white_and_redder_at_the_corner(gl_ctx, faces, name):
    face = faces[name]
    img = _render(gl_ctx, face, np.zeros(8), 512)
    near = _sclera(face, img, -0.62)  # towards the nose, beside the iris, in the key light
    corner = _sclera(face, img, -0.8)  # further towards the inner corner
    # not paper white: main gave 210-211 in the lit white, this shading 207-208
    # (2026-12-22); the brightest channel stays under 225, well below clipping
    assert near.max() < 225.0, near
    # warm: red above blue (main: by 12, this shading by 19-20; 2026-12-22)
    assert near[0] - near[2] > 15.0, near
    # redder towards the corner: r/g rises from 1.056 beside the iris to 1.074-1.11
    # (2026-12-22)
    assert corner[0] / corner[1] > near[0] / near[1] + 0.01, (near, corner)


def test_folds_change_only_the_frames_with_a_wrinkle_drive(gl_ctx, faces):
    """The rest-space slope of the folds runs only where a wrinkle drive is on: the
    neutral face is the same with and without the wrinkle gain, joy's is not."""
    face = faces["chloe"]
    flat = with_skin(face, wrinkles=0.0)
    np.testing.assert_array_equal(
        _render(gl_ctx, face, np.zeros(8), 96, samples=0),
        _render(gl_ctx, flat, np.zeros(8), 96, samples=0),
    )
    joy = c_of(joy=1.0)
    diff = np.abs(
        _render(gl_ctx, face, joy, 96, samples=0).astype(int)
        - _render(gl_ctx, flat, joy, 96, samples=0).astype(int)
    )
    # (joy's crow's feet and nasolabial folds at 96 px: 8 at the most since the folds'
    # crease was halved, 2026-12-22, the rig's cheek bunch carrying the furrow)
    assert diff.max() > 5


def test_the_beard_shadow_is_a_skin_key_in_range(tmp_path, gl_ctx, faces):
    """``skin.beard`` (0-1) is read and range-checked, and darkens the jaw, not the
    forehead."""
    from experiment.face.params import load_params
    from experiment.files.errors import InputError

    p = tmp_path / "bad.yaml"
    p.write_text("face:\n  name: X\n  skin:\n    beard: 1.5\n")
    with pytest.raises(InputError, match=r"beard: expected a number in \[0, 1\], found 1.5"):
        load_params(p)
    p.write_text("face:\n  name: X\n  skin:\n    beard: 0.6\n")
    assert load_params(p).skin.beard == 0.6

    face = faces["ben"]
    shaven = with_skin(face, beard=0.0)
    size = 128
    with_beard = _render(gl_ctx, face, np.zeros(8), size, samples=0).astype(float)
    without = _render(gl_ctx, shaven, np.zeros(8), size, samples=0).astype(float)
    m = face.mesh
    lm = m.landmarks

    def at(x, y):
        return front_pixel(m, x, y, size)

    jaw = at(lm.eye_left[0] + 0.5, lm.mouth_y - 2.0)
    brow = at(lm.eye_left[0], lm.eye_left[1] + 3.0)
    # ben's beard 0.6 takes about 10-15 % of the jaw's light (albedo x (0.74, 0.79, 0.8)
    # at full mask; 2026-12-22), the forehead none; measured 7 % on this 128 px patch
    # (a patch 1 cm outside the pupil line half fell off the outline once the jaw angle
    # was tapered, 2026-12-22)
    assert (patch(with_beard, jaw) @ LUM).mean() < 0.95 * (patch(without, jaw) @ LUM).mean()
    np.testing.assert_array_equal(patch(with_beard, brow), patch(without, brow))


@pytest.mark.parametrize("name", FACES)
def test_no_blown_highlights(gl_ctx, faces, name):
    """The stronger key and the skin's specular stay under the tone curve's top: no pixel
    of the neutral face or of joy (moist lips, teeth) at 250 or above in any channel."""
    for c in (np.zeros(8), c_of(joy=1.0)):
        for view in ("front", "three-quarter"):
            with HeadlessRenderer(faces[name], 384, ctx=gl_ctx) as r:
                img = r.render(c, view=view)
            # brightest pixel 205-238 on the four faces at 384 px (chloe the fairest;
            # main: 217-237), measured 2026-12-22
            assert img.max() < 250, (name, view, int(img.max()))


def test_the_shadow_side_of_dark_skin_stays_brown(gl_ctx, faces):
    """On dara, the cheek in the fill light is a warm brown, not grey: orange-red hue and
    clearly saturated (the fill is only slightly cool and the skin scatters red light)."""
    import colorsys

    face = faces["dara"]
    m = face.mesh
    lm = m.landmarks
    size = 256
    img = _render(gl_ctx, face, np.zeros(8), size, samples=0)
    at = front_pixel(m, lm.eye_left[0] + 0.4, lm.eye_left[1] - 2.6, size)  # the face's left
    px = patch(img, at, radius=3).mean(axis=0) / 255.0
    hue, sat, _ = colorsys.rgb_to_hsv(*px)
    # measured 2026-12-22: hue 11.8 degrees, saturation 0.74, value 0.31 (main: 14.3,
    # 0.70, 0.42): darker, not greyer; grey skin would be below 0.2
    assert 5.0 < 360.0 * hue < 40.0, 360.0 * hue
    assert sat > 0.4, sat


#: The upper orbit (between brow and eye, lateral) on the shadow side against the
#: mirrored point on the key side, in scene light (384 px, front). The side key gave
#: 0.32-0.40 (the terminator through the socket, broken into dark jagged blots by the
#: skin's fine relief); the key nearer the camera with the diffuse light seeing softened
#: relief 0.58-0.63. That point then lay on the eye opening's cut wall, which faced up
#: into the key light; once the cut no longer carved a cliff under the brow (see
#: test_head's fold test) it lies on the lid fold, in the brow's soft shadow: 0.42-0.54
#: (4 mm faces, measured 2026-12-22; 0.41-0.54 with the rim's diffuse share at 0.6 and
#: the fill at 0.30, whose light on the shadow side it lost in part). The blotchiness
#: this test also checked (standard deviation over mean in the 9-pixel square: 0.25-0.27
#: for the blots, 0.11-0.18 lit) was
#: dropped then: the fold's shadow edge crosses the square (0.28-0.45), so it no longer
#: told blots from a fold.
MIN_ORBIT_RATIO = 0.4


@pytest.mark.parametrize("name", FACES)
def test_the_shadow_side_eye_socket_is_lit(gl_ctx, faces, name):
    face = faces[name]
    m = face.mesh
    lm = m.landmarks
    size = 384
    img = _render(gl_ctx, face, np.zeros(8), size)
    light = []
    for side in (-1.0, 1.0):  # the key side (the face's right), then the shadow side
        at = front_pixel(m, side * (lm.eye_left[0] + 0.8), lm.eye_left[1] + 0.9, size)
        px = patch(img, at, radius=4)
        light.append(_scene_light(px) @ LUM)
    ratio = float(light[1].mean() / light[0].mean())
    assert ratio > MIN_ORBIT_RATIO, f"{name}: shadow/key side {ratio:.2f}"


#: Redness (R/G) on the mouth line 5 mm past the lip corner, less the mean of the skin
#: 3.5 mm above and below it (512 px, front, neutral). Past the corners the lip mask's
#: two borders meet on the mouth line and their product painted a pink streak out onto
#: the cheek: +0.085 to +0.173; with the red ending at the corners +0.032 to +0.054 (the
#: corner's shading), 4 mm faces, measured 2026-12-22.
MAX_STREAK_REDNESS = 0.07


@pytest.mark.parametrize("name", FACES)
def test_no_lip_colour_runs_past_the_mouth_corners(gl_ctx, faces, name):
    face = faces[name]
    m = face.mesh
    lm = m.landmarks
    size = 512
    img = _render(gl_ctx, face, np.zeros(8), size)
    red = []
    for dy in (0.0, 0.35, -0.35):
        at = front_pixel(m, lm.mouth_half_width + 0.5, lm.mouth_y + dy, size)
        px = patch(img, at, radius=1).reshape(-1, 3)
        red.append(float(px[:, 0].astype(float).mean() / px[:, 1].astype(float).mean()))
    excess = red[0] - 0.5 * (red[1] + red[2])
    assert excess < MAX_STREAK_REDNESS, f"{name}: the mouth line is {excess:+.3f} redder"


#: The nostrils in the front view (512 px): the median luminance of a 9-pixel square on
#: each nostril against the nose tip's. The shallow cut at the 3 mm grid showed the lip's
#: and the septum's skin through it as pale facets, 0.44-0.91 of the tip; painted as an
#: inside (mesh.NOSTRIL_SHADE) 0.32-0.54 (4 mm faces, measured 2026-12-22).
MAX_NOSTRIL_LIGHT = 0.6


@pytest.mark.parametrize("name", FACES)
def test_the_nostrils_are_dark_openings(gl_ctx, faces, name):
    face = faces[name]
    y = _render(gl_ctx, face, np.zeros(8), 512).astype(float) @ LUM
    tip = face.mesh.landmarks.nose_tip
    nw = face.params.geometry.nose_width
    col, row = (int(v) for v in project(np.array([tip]), 512)[0])
    lit = float(np.median(y[row - 2 : row + 3, col - 2 : col + 3]))
    for side in (1.0, -1.0):
        centre = np.array([[side * 0.6 * nw, tip[1] - 0.85, tip[2] - 1.0]])
        col, row = (int(v) for v in project(centre, 512)[0])
        nostril = float(np.median(y[row - 4 : row + 5, col - 4 : col + 5]))
        assert nostril < MAX_NOSTRIL_LIGHT * lit, (name, side, nostril / lit)


def _glsl_function(src: str, signature: str) -> str:
    """The text of one GLSL function (its signature up to its closing brace) in ``src``."""
    start = src.index(signature)
    end = src.index("\n}\n", start) + 3
    return src[start:end]


def _sample_wrap(gl_ctx, w: float, n: int = 256) -> tuple[np.ndarray, np.ndarray]:
    """The fragment shader's ``wrap(ndl, w)`` at ``n`` values of ndl across [-1, 1]."""
    from experiment.face.shaders import FRAGMENT

    prog = gl_ctx.program(
        vertex_shader="""#version 330
        in vec2 pos;
        void main() { gl_Position = vec4(pos, 0.0, 1.0); }""",
        fragment_shader="#version 330\nuniform float w;\nuniform float n;\nout vec4 o;\n"
        + _glsl_function(FRAGMENT, "float wrap(float ndl, float w)")
        + "void main() { o = vec4(wrap(-1.0 + 2.0 * gl_FragCoord.x / n, w)); }\n",
    )
    prog["w"].value, prog["n"].value = w, float(n)
    vbo = gl_ctx.buffer(np.array([-1, -1, 3, -1, -1, 3], dtype="f4").tobytes())
    vao = gl_ctx.vertex_array(prog, [(vbo, "2f", "pos")])
    tex = gl_ctx.texture((n, 1), 4, dtype="f4")
    fbo = gl_ctx.framebuffer([tex])
    try:
        fbo.use()
        vao.render()
        out = np.frombuffer(fbo.read(components=4, dtype="f4"), "f4").reshape(n, 4)[:, 0]
    finally:
        gl_ctx.detect_framebuffer(0).use()  # (as HeadlessRenderer.release leaves it)
        for obj in (fbo, tex, vao, vbo, prog):
            obj.release()
    ndl = -1.0 + 2.0 * (np.arange(n) + 0.5) / n
    return ndl, out.astype(float)


@pytest.mark.parametrize("w", [0.42 * 0.4, 0.42])
def test_the_lights_wrap_has_no_kink_at_the_terminator(gl_ctx, w):
    """Wrapped diffuse light fades out with a continuous slope (C1), not at a corner.

    A clamped linear wrap turns from slope 0 to 1/(1 + w) in one step where the light
    ends; the eye sees such a corner in shading as a line (a Mach band), and the key's
    terminator (w = 0.168) drew one down the face from the nose wing to the chin in every
    front view (2026-12-22). Here the wrap rounds the corner over a toe 0.15 wide (a
    quadratic that meets the line with its slope): above the toe it is the linear wrap
    exactly; on a 256-sample ramp the slope changes by at most 0.06 between samples
    (0.86 with the corner).
    """
    ndl, v = _sample_wrap(gl_ctx, w)
    linear = (ndl + w) / (1.0 + w)
    above = linear >= 0.15
    assert np.allclose(v[above], linear[above], atol=1e-6)
    assert np.all(v[linear <= -0.15] == 0.0)
    assert np.all(np.diff(v) >= 0.0)
    slope = np.diff(v) / np.diff(ndl)
    assert float(np.abs(np.diff(slope)).max()) < 0.1


@pytest.mark.parametrize("name", FACES)
def test_the_lower_lids_wet_margin_takes_the_skins_tone(gl_ctx, faces, name):
    """The lower lid's margin under the pupil is no pale pink ring round the eye.

    Down the column through the pupil of a 512 px front render: the iris, then the
    margin (the first row far brighter than the iris above it, and the row after),
    then the lid's skin. A fixed pink margin stood 1.64 times as bright as Dara's skin
    (0.69-1.06 on the others), ringing her brown eyes as if sore; tinted from the skin
    it is 0.59-1.10 times as bright, the palest skin the most (measured on the coarse
    test faces, 2026-12-22).
    """
    face = faces[name]
    lm = face.mesh.landmarks
    size = 512
    img = _render(gl_ctx, face, np.zeros(8), size, samples=0).astype(float)
    top = lm.eye_left + np.array([0.0, 0.0, lm.eye_radius])
    (col, r0), (_, r1) = project(np.array([top, top - [0.0, 1.6, 0.0]]), size)
    col = int(round(col))
    px = img[int(round(r0)) : int(round(r1)), col - 1 : col + 2, :3].mean(1)
    lum = px @ LUM
    # (the iris is dark, or bluer than red: the margin is the first bright, red row)
    first = next(i for i in range(len(lum)) if lum[i] > 40 and px[i, 0] > 1.3 * px[i, 2])
    margin = lum[first : first + 2].mean()
    skin = float(np.median(lum[first + 3 : first + 9]))
    assert margin < 1.2 * skin, f"{name}: margin {margin:.0f}, skin {skin:.0f}"


def _mouth_open(r: HeadlessRenderer) -> float:
    """The lips' opening the skin program was last given (``u_mouth_open``, cm)."""
    return float(r.renderer.programs[0]["u_mouth_open"].value)


def test_the_shown_lip_gap_reaches_the_shader(gl_ctx, faces):
    """The skin shader learns how far the lips part: fear's open mouth, joy's parted lips,
    none for a closed smile or the neutral face (measured 2026-12-22 on the coarse
    default face: fear 1.96 cm, joy 1.53, anger 1.0, relief 0.34, satisfaction 0, neutral
    0)."""
    face = faces["default"]
    with HeadlessRenderer(face, 64, ctx=gl_ctx, samples=0) as r:
        got = {}
        for emotion in ("fear", "joy", "satisfaction"):
            r.render(c_of(**{emotion: 1.0}))
            got[emotion] = _mouth_open(r)
        r.render(np.zeros(8))
        got["neutral"] = _mouth_open(r)
    assert got["fear"] > 0.9 and got["joy"] > 0.9
    assert got["satisfaction"] == 0.0 and got["neutral"] == 0.0


@pytest.mark.parametrize("name", FACES)
def test_an_open_mouth_has_no_dark_slash_at_its_corners(gl_ctx, faces, name):
    """Parted, the lips' inner edges are not shaded as the closed slit's crease.

    The closed slit is darkened to a quarter along its rows (rest positions within 1 mm
    of the mouth line); an open mouth carries those rows apart, and at each corner it
    stretched them into a dark slash. Fear at 512 px: the mean light of a patch just
    inside each corner (3-13 px towards the midline, 7 rows), as drawn against with the
    crease forced back on (``u_mouth_open`` set to 0 for a second draw of the same C):
    1.12-1.24 times as light (measured 2026-12-22 on the coarse test faces).
    """
    face = faces[name]
    c = c_of(fear=1.0)
    size = 512
    with HeadlessRenderer(face, size, ctx=gl_ctx, samples=4) as r:
        open_img = r.render(c).astype(float)
        for prog in r.renderer.programs:
            if "u_mouth_open" in prog:
                prog["u_mouth_open"].value = 0.0
        crease_img = r.render(c).astype(float)  # the same C: nothing uploaded again
    p = face.blend_positions(c)
    for code, inward in (("2.4", -1), ("2.5", 1)):
        col, row = (int(round(v)) for v in project(p[face.rig.fp_index[code]][None], size)[0])
        cols = sorted((col + inward * 3, col + inward * 13))
        lit = [
            float((img[row - 3 : row + 4, cols[0] : cols[1], :3] @ LUM).mean())
            for img in (open_img, crease_img)
        ]
        assert lit[0] > 1.08 * lit[1], f"{name} {code}: {lit[0]:.1f} vs {lit[1]:.1f}"


def test_a_closed_mouth_shows_no_red_line_between_the_lips(gl_ctx, faces):
    """Behind closed lips only the slit's far walls and the teeth show, and they are dark.

    Dara, neutral, three-quarter view at 512 px: along the mouth line from corner to
    corner, the reddest pixel (R - G) within 3 rows of it. Lit through the slit, the
    walls' cavity colour drew a jagged red line there (R - G 91, where the lips give 47),
    which a naive viewer named (measured 2026-12-22 on the coarse test face: 47 with the
    walls darkened while the lips meet).
    """
    face = faces["dara"]
    size = 512
    with HeadlessRenderer(face, size, ctx=gl_ctx, samples=4) as r:
        img = r.render(np.zeros(8), view="three-quarter").astype(float)
    p, fi = face.mesh.positions, face.rig.fp_index
    (lc, lr), (rc, rr) = (project(p[fi[k]][None], size, "three-quarter")[0] for k in ("2.4", "2.5"))
    reddest = brightest = 0.0
    for col in range(int(min(lc, rc)) + 3, int(max(lc, rc)) - 2):
        row = int(rr + (col - rc) / (lc - rc) * (lr - rr))
        band = img[row - 3 : row + 4, col]
        reddest = max(reddest, float((band[:, 0] - band[:, 1]).max()))
        brightest = max(brightest, float((band @ LUM).max()))
    assert reddest < 60.0
    # the teeth behind the closed lips glinted through the slit as white specks: the
    # brightest pixel along the mouth line 137 (8-bit luminance), 67 with the teeth in
    # the slit's shadow while the lips meet
    assert brightest < 90.0
