"""The head of every shipped face: shape, hair, teeth, skin, and reference images per view.

Reference images (``tests/face/reference/head-<face>-<view>.png``) are regenerated only
on request: ``PADLAB_REGEN_REFERENCE=1 pytest tests/face/test_head.py`` (or
``--regen-reference``); look at them before committing.
"""

from __future__ import annotations

import colorsys
from pathlib import Path

import numpy as np
import pytest
from face_helpers import COARSE_MM, c_of, cheek_pixels, with_skin
from PIL import Image

from experiment.face import load_face
from experiment.face.head import HeadField
from experiment.face.headless import HeadlessRenderer
from experiment.face.surface import vertex_normals

FACES = ("default", "ben", "chloe", "dara")
VIEWS = ("front", "three-quarter")
REFERENCE = Path(__file__).parent / "reference"
#: RMS (0-255) tolerated against a reference: Mesa/LLVM versions round edge pixels differently
#: (the contact sheet's tolerance, tests/face/test_sheet.py).
TOLERANCE = 4.0
#: Vertex budget of a shipped face at its 3 mm spacing: software OpenGL runs the vertex
#: shader for every vertex (33k before the hair and teeth were rebuilt, 31.9-36.6k after,
#: counted 2026-12-15; 31.8-37.3k with the hairline, drape and neck of issue #10, 2026-12-18;
#: 31.8-39.1k with the parting, tufts and ragged locks of its second round, chloe the most;
#: 31.9-39.5k with the proportions of 2026-12-22).
BUDGET_3MM = 40_000


@pytest.fixture(scope="module")
def faces():
    return {name: load_face(name, resolution_mm=COARSE_MM) for name in FACES}


def _field(face) -> HeadField:
    return HeadField(face.params.geometry, face.mesh.landmarks)


def _render(gl_ctx, face, c, size, view="front"):
    with HeadlessRenderer(face, size, ctx=gl_ctx, samples=0) as r:
        return r.render(c, view=view)


@pytest.mark.parametrize("name", FACES)
def test_head_is_closed_finite_and_outward(faces, name):
    mesh = faces[name].mesh
    assert np.isfinite(mesh.positions).all() and np.isfinite(mesh.normals).all()
    sl = mesh.part("head")
    f = mesh.faces.astype(np.int64)
    head = f[(f >= sl.start).all(axis=1) & (f < sl.stop).all(axis=1)]
    edges = np.sort(np.concatenate([head[:, [0, 1]], head[:, [1, 2]], head[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    assert np.all(counts == 2), "the head is a closed surface"
    # the field's gradient (the stored normal) and the triangles' winding agree: outward
    wound = vertex_normals(mesh.positions.astype(np.float64), head)[sl]
    agree = np.einsum("ij,ij->i", wound, mesh.normals[sl]) > 0
    assert agree.mean() > 0.995


@pytest.mark.parametrize("name", FACES)
def test_feature_points_lie_on_the_skin(faces, name):
    face = faces[name]
    field = _field(face)
    sl = face.mesh.part("head")
    for code, i in face.rig.fp_index.items():
        if sl.start <= i < sl.stop:
            d = float(field(face.mesh.positions[i : i + 1].astype(np.float32))[0])
            assert abs(d) < 0.05, f"{name} {code}: {d:.3f} cm off the surface"


def _front_z(field, x: float, y: float, fine: bool = False) -> float:
    """Depth of the skin at (``x``, ``y``): march from the front (in 0.5 mm steps, or
    0.05 mm over the face's depth with ``fine``)."""
    z = np.linspace(12.0, 4.0, 16001) if fine else np.linspace(16.0, 0.0, 3201)
    pts = np.stack([np.full_like(z, x), np.full_like(z, y), z], -1).astype(np.float32)
    return float(z[np.argmax(field(pts) < 0)])


def _profile_z(field, y: float) -> float:
    """Depth of the skin on the midline at height ``y``."""
    return _front_z(field, 0.0, y)


@pytest.mark.parametrize("name", FACES)
def test_profile_has_depth(faces, name):
    face = faces[name]
    field, fp = _field(face), face.feature_points
    glabella = _profile_z(field, 1.5)
    nasion = min(_profile_z(field, y) for y in np.linspace(0.0, 1.0, 11))
    assert glabella - nasion > 0.15, "the nose bridge starts behind the brow ridge"
    assert fp["9.3"][2] - nasion > 1.6, "the nose projects from the nasion"
    my = face.mesh.landmarks.mouth_y
    sulcus = min(_profile_z(field, y) for y in np.linspace(my - 2.0, my - 1.2, 9))
    assert fp["2.10"][2] - sulcus > 0.1 or _profile_z(field, fp["2.10"][1]) - sulcus > 0.1


@pytest.mark.parametrize("name", FACES)
def test_the_nasion_is_a_saddle_above_the_eye_line(faces, name):
    """The midline dips from the glabella to the nasion and rises along the dorsum softly.

    The soft-tissue nasion lies near the upper lid's crease, above the pupils (Farkas
    1994 puts it about 1 cm above them). Measured at 0.05 mm steps (2026-12-22): the
    deepest point between y = 1.5 and -0.5 at y = 0.60-0.75, 2.3-3.6 mm behind the
    glabella; the sharpest bend over 2 mm arms 0.8-1.0 mm. Before, the bridge's capsule
    dived into the face above the eyes and the brow ridge's underside ran on across the
    midline: the nasion at 0.30-0.45, a V-notch bending 1.1-2.2 mm over the same arms,
    which the front view showed as a dark line from eye to eye.
    """
    field = _field(faces[name])
    ys = np.round(np.arange(1.5, -0.91, -0.1), 2)
    z = np.array([_front_z(field, 0.0, y, fine=True) for y in ys])
    inside = ys >= -0.5
    nasion_y = ys[inside][np.argmin(z[inside])]
    assert nasion_y >= 0.5
    assert z[0] - z[inside].min() > 0.2
    bend = z[:-4] + z[4:] - 2.0 * z[2:-2]
    assert float(bend.max()) <= 0.105


@pytest.mark.parametrize("name", FACES)
def test_the_nose_has_sidewalls_and_wings(faces, name):
    """The lower nose slopes to the cheek, and each wing stands off it at the alar groove.

    Measured at 4 mm (2026-12-22): the sidewall 0.5 cm above the tip, at 0.9 nose widths
    from the midline, stands 0.82-0.90 cm off the cheek at 1.8 widths (0.26-0.34 before:
    the dorsum rose from a flat cheek in a sheer wall, a dark notch above the wing in the
    three-quarter view); at the wings' level the wing at 1.3 widths stands 1.13-1.39 cm
    off the cheek (0.43-0.48 before: the wing sloped into the cheek, and the front view
    showed no wings).
    """
    face = faces[name]
    field, nw = _field(face), face.params.geometry.nose_width
    tip_y = face.mesh.landmarks.nose_tip[1]
    y = tip_y + 0.5
    assert _front_z(field, 0.9 * nw, y) - _front_z(field, 1.8 * nw, y) > 0.6
    y = tip_y - 0.45
    assert _front_z(field, 1.3 * nw, y) - _front_z(field, 1.8 * nw, y) > 0.9


@pytest.mark.parametrize("name", FACES)
def test_the_nose_bridge_stands_off_the_inner_corners(faces, name):
    """At the eye line the bridge is a ridge between two hollows, not a broad flat board.

    Measured at 4 mm (2026-12-22): the midline stands 0.68-0.77 cm in front of the skin
    1 cm beside it (0.47-0.51 before: the brow and glabella masses filled the medial
    corners, and a naive viewer saw the bridge run "straight into the brows with no dip
    between the eyes"); from the midline out to 1.25 cm the skin only falls back (the
    hollow is no pit), at the eye line and 4 mm below it.
    """
    field = _field(faces[name])
    assert _front_z(field, 0.0, 0.0) - _front_z(field, 1.0, 0.0) > 0.62
    xs = np.linspace(0.0, 1.25, 11)
    for y in (0.0, -0.4):
        z = np.array([_front_z(field, x, y) for x in xs])
        assert float(np.diff(z).max()) <= 0.005, y


@pytest.mark.parametrize("name", FACES)
def test_no_groove_under_the_lower_lid(faces, name):
    """Below the eye the skin runs from the lower lid onto the cheek without a groove.

    Deepest sag below the chord from 1.0 to 2.2 cm under the eye line, on vertical lines
    0.4, 0.8 and 1.2 cm outside the pupil: 0.3-0.9 mm measured (2026-12-22); 1.3-2.0 mm
    before, where the skin wrapping the lid met the cheek (a dark crescent under the
    shadow-side eye).

    Nor does the fill leave a ridge: further out (1.2-2.2 cm outside the pupil, 1.9-3.1 cm
    under the eye line) the cheek's steepest rise towards the eye, dz/dy, is 0.005-0.21
    (0.09-0.21 without the fill); a first, narrower fill (6 mm tall) gave 0.26-0.37, a
    band facing down that the key light drew as a dark streak down the cheek.
    """
    face = faces[name]
    field, ex = _field(face), face.mesh.landmarks.eye_left[0]
    ys = np.linspace(-1.0, -2.2, 13)
    for dx in (0.4, 0.8, 1.2):
        z = np.array([_front_z(field, ex + dx, y) for y in ys])
        chord = z[0] + (z[-1] - z[0]) * (ys - ys[0]) / (ys[-1] - ys[0])
        assert (chord - z).max() < 0.1, (dx, round(float((chord - z).max()), 3))
    ys = np.linspace(-1.9, -3.1, 13)
    for x in np.linspace(ex + 1.2, ex + 2.2, 6):
        z = np.array([_front_z(field, x, y, fine=True) for y in ys])
        assert float((np.diff(z) / np.diff(ys)).max()) < 0.23, x


@pytest.mark.parametrize("name", FACES)
def test_face_proportions_are_near_adult_norms(faces, name):
    """The facial thirds and the nose length (feature points, cm, eye line y = 0).

    Adult norms (Farkas 1994; the classical thirds): the nasion about 1 cm above the
    pupils and nasion to subnasale about 5 cm, so eye line to subnasale 4-4.3 cm; the lower
    third (subnasale to menton) about as long as the middle one, 6.5-7 cm; the chin's soft
    tissue a little behind the lower lip (the E line).
    """
    fp = faces[name].feature_points
    eye_sn = -fp["9.15"][1]
    middle = fp["4.3"][1] - fp["9.15"][1]  # brow top to subnasale (the brief's middle third)
    lower = fp["9.15"][1] - fp["2.1"][1]
    # measured at 4 mm (2026-12-22): 4.08-4.52 cm; 4.62-5.26 on the head before (the
    # nose and midface 0.8 cm too long)
    assert 3.9 < eye_sn < 4.6, f"eye to subnasale {eye_sn:.2f} cm"
    # measured: lower / middle 0.99-1.11; 0.875-0.97 before (a short lower face)
    assert lower / middle > 0.95, f"lower third {lower:.2f} cm, middle {middle:.2f} cm"
    # the chin boss 2.10 against the lower lip 8.2 (z): -0.10 to -0.18 cm measured; -0.27 to
    # -0.61 before (a receding chin)
    assert fp["2.10"][2] - fp["8.2"][2] > -0.25, "the chin projects"


def _outline_hollow(field, y: float) -> float:
    """Deepest hollow (cm) of the face's outline in plan at height ``y``, from just in
    front of the ear (z = 1) to the cheek (z = 8): how far the half-width x(z) falls inside
    the chord between any two of its samples."""
    x = np.linspace(9.0, 0.0, 1801)
    zs = np.linspace(1.0, 8.0, 29)
    w = np.empty(len(zs))
    for k, z in enumerate(zs):
        pts = np.stack([x, np.full_like(x, y), np.full_like(x, z)], -1).astype(np.float32)
        w[k] = x[np.argmax(field.parts(pts)["skin"] < 0)]
    sag = 0.0
    for i in range(len(zs)):
        for j in range(i + 2, len(zs)):
            t = (zs[i + 1 : j] - zs[i]) / (zs[j] - zs[i])
            sag = max(sag, float(np.max(w[i] + t * (w[j] - w[i]) - w[i + 1 : j])))
    return sag


@pytest.mark.parametrize("name", FACES)
def test_the_cheek_turns_back_to_the_ear_without_a_lump(faces, name):
    """In plan the cheek runs round to the side in one convex curve: no mass standing out
    behind the cheek with a hollow in front of it (the lump of the three-quarter view)."""
    field = _field(faces[name])
    for y in (-2.5, -3.0, -3.5, -4.5):  # below the ears' reach on Ben and Dara
        # measured (2026-12-22): 0.01-0.04 cm on the four faces; 0.14-0.34 cm on the head
        # before the malar side mass (the zygomatic arch and masseter standing out)
        assert _outline_hollow(field, y) < 0.1, f"{name}: a hollow in the outline at y = {y}"


def _half_width(mesh, y: float, hairless: bool = True) -> float:
    sl = mesh.part("head")
    p = mesh.positions[sl]
    keep = np.abs(p[:, 1] - y) < 0.4
    if hairless:
        keep &= mesh.masks[sl, 0] < 0.2
    return float(np.abs(p[keep, 0]).max())


@pytest.mark.parametrize("name", ("ben", "dara"))
def test_the_jaw_overhangs_the_neck(faces, name):
    mesh = faces[name].mesh
    jaw = _half_width(mesh, -8.6)
    neck = _half_width(mesh, -13.5)
    # measured at 4 mm (2026-12-18): ben 0.94 cm, dara 0.73 cm with the tapering neck;
    # 0.47 and 0.34 cm with the capsule neck before it, and the first cylinder neck was
    # wider than the jaw (negative); 1.10 and 0.95 cm with the narrower neck top and the
    # jaw mass off the back of 2026-12-22; 0.41 and 0.32 cm once the jaw angle was no
    # longer a ball standing out below the ear (the outline test below; the overhang of
    # 1.1 cm was mostly that lump)
    assert jaw - neck > 0.25, f"jaw {jaw:.2f} cm vs neck {neck:.2f} cm: a jaw line, not a cylinder"
    # narrowest under the jaw, widening towards the shoulders (measured: ben +0.3, dara +0.3;
    # +0.43 and +0.36 on 2026-12-22)
    assert _half_width(mesh, -17.0) - neck > 0.15, "the neck widens towards the shoulders"


@pytest.mark.parametrize("name", ("default", "chloe"))
def test_hair_covers_the_temples(faces, name):
    """A bob or long hair covers the side of the head above the cheekbone: no skin gap there."""
    m = faces[name].mesh
    sl = m.part("head")
    p, h = m.positions[sl], m.masks[sl, 0]
    temple = (np.abs(p[:, 0]) > 5.0) & (p[:, 1] > 1.0) & (p[:, 1] < 4.0)
    temple &= (p[:, 2] > 0.0) & (p[:, 2] < 3.0)
    assert temple.sum() > 50
    # the head before the slanted side hairline left skin there (minimum 0.0 on both)
    assert float(h[temple].min()) > 0.5, "skin shows at the temple"


@pytest.mark.parametrize("name", ("ben", "dara"))
def test_short_hair_has_sideburns(faces, name):
    m = faces[name].mesh
    sl = m.part("head")
    p, h = m.positions[sl], m.masks[sl, 0]
    # in front of the ear, at the tragus; the ear's own front edge (|x| 7.2-7.4 cm on Dara)
    # is not the sideburn (6 of the box's 16 vertices on the mirrored mesh of 2026-12-22)
    burn = (np.abs(p[:, 0]) > 5.5) & (np.abs(p[:, 0]) < 7.0) & (np.abs(p[:, 1] + 0.3) < 0.4)
    burn &= (p[:, 2] > 1.2) & (p[:, 2] < 2.0)
    assert burn.sum() >= 4
    # measured at 4 mm: ben 0.82, dara 0.6 (0.0 before the sideburn); on the mirrored mesh
    # (2026-12-22, without the ear) ben 0.80, dara 0.53
    assert float(np.median(h[burn])) > 0.4, "hair comes down in front of the ear"


def test_hair_styles(faces):
    chin_y = {n: faces[n].mesh.landmarks.chin[1] for n in FACES}
    hair_low = {}
    for n in FACES:
        m = faces[n].mesh
        p = m.positions[m.part("head")]
        hair = m.masks[m.part("head"), 0] > 0.5
        hair_low[n] = float(p[hair, 1].min())
    assert hair_low["chloe"] < chin_y["chloe"], "Chloe's hair falls below the chin"
    assert hair_low["ben"] > -4.0 and hair_low["dara"] > -4.0, "short hair ends at the nape"


@pytest.mark.parametrize("name", FACES)
def test_hair_is_flush_at_the_hairline_and_full_on_top(faces, name):
    """No helmet: at the hairline the hair lies on the skin; its volume is on the crown."""
    face = faces[name]
    m = face.mesh
    sl = m.part("head")
    p = m.positions[sl]
    h = m.masks[sl, 0]
    above_skin = _field(face).parts(p.astype(np.float32))["skin"]
    edge = (h > 0.1) & (h < 0.6) & (p[:, 2] > 3.0)  # the front hairline
    assert edge.sum() > 10
    assert float(np.median(above_skin[edge])) < 0.15, "thin where it starts"
    top = (h > 0.9) & (p[:, 1] > p[:, 1].max() - 1.0)
    expected = 0.4 * face.params.geometry.hair_volume
    assert float(np.median(above_skin[top])) > expected, "volume on the crown"


@pytest.mark.parametrize("name", FACES)
def test_teeth_arches_end_inside_the_cheeks(faces, name):
    face = faces[name]
    field = _field(face)
    for part in ("teeth_upper", "teeth_lower"):
        sl = face.mesh.part(part)
        u = np.abs(face.mesh.aux[sl, 0])
        ends = face.mesh.positions[sl][u > u.max() - 1e-3]
        assert float(field(ends.astype(np.float32)).max()) < 0.0, f"{part}: the ends show"


def test_vertex_budget_of_the_shipped_faces():
    from experiment.face.mesh import load_mesh
    from experiment.face.params import load_params, resolve_face

    for name in FACES:
        n = len(load_mesh(load_params(resolve_face(name))).positions)
        assert 20_000 < n <= BUDGET_3MM, f"{name}: {n} vertices"


def test_pallor_on_dark_skin_takes_out_red_without_turning_violet(gl_ctx, faces):
    face = faces["dara"]
    off = with_skin(face, pallor=0.0)
    size = 96
    pale = cheek_pixels(face, _render(gl_ctx, face, c_of(fear=1.0), size), size).mean(axis=0)
    plain = cheek_pixels(off, _render(gl_ctx, off, c_of(fear=1.0), size), size).mean(axis=0)
    r, g, b = pale
    r0, g0, _ = plain
    assert r / g < r0 / g0 - 0.05, "less red"
    # hue stays orange-yellow (skin), never towards violet (> 250 degrees) or grey-blue
    hue = 360.0 * colorsys.rgb_to_hsv(*(pale / 255.0))[0]
    assert 15.0 < hue < 50.0, f"hue {hue:.0f} degrees"
    assert b / r < 0.75, "blue stays well below red"
    assert pale.sum() > plain.sum(), "a little lighter, not grey-darker"


def test_blush_on_dark_skin_is_visible_and_red(gl_ctx, faces):
    face = faces["dara"]
    size = 96
    flushed = cheek_pixels(face, _render(gl_ctx, face, c_of(anger=1.0), size), size).mean(axis=0)
    neutral = cheek_pixels(face, _render(gl_ctx, face, np.zeros(8), size), size).mean(axis=0)
    assert flushed[0] / flushed[1] > neutral[0] / neutral[1] + 0.08


@pytest.mark.parametrize("view", VIEWS)
@pytest.mark.parametrize("name", FACES)
def test_reference_image(gl_ctx, faces, name, view, regen_reference):
    img = _render(gl_ctx, faces[name], np.zeros(8), 96, view)
    ref_path = REFERENCE / f"head-{name}-{view}.png"
    if regen_reference:
        REFERENCE.mkdir(parents=True, exist_ok=True)
        Image.fromarray(img).save(ref_path)
    assert ref_path.exists(), (
        f"{ref_path} is missing: run PADLAB_REGEN_REFERENCE=1 pytest {__file__}"
    )
    ref = np.asarray(Image.open(ref_path).convert("RGB")).astype(float)
    assert ref.shape == img.shape
    rms = float(np.sqrt(np.mean((ref - img.astype(float)) ** 2)))
    assert rms < TOLERANCE, f"{name} {view}: RMS {rms:.2f} against the reference"


@pytest.mark.parametrize("name", FACES)
def test_the_side_of_the_face_is_open_skin(faces, name):
    """Below the cheekbone and in front of the ear the skin is convex and lit, not shadowed.

    The smooth unions make the field grow slower than the distance where wide blends
    overlap; occlusion read from the raw field put a dark patch there (10th percentile
    0.25-0.31 on the head of 2ff425f; 0.96-0.98 measured at 4 mm on 2026-12-18).
    """
    m = faces[name].mesh
    sl = m.part("head")
    p, h, ao = m.positions[sl], m.masks[sl, 0], m.masks[sl, 3]
    side = (np.abs(p[:, 0]) > 4.5) & (p[:, 1] < -2.0) & (p[:, 1] > -5.0)
    side &= (p[:, 2] > 2.0) & (p[:, 2] < 5.0) & (h < 0.1)
    assert side.sum() > 100
    assert float(np.percentile(ao[side], 10)) > 0.85


@pytest.mark.parametrize("name", FACES)
def test_a_parted_fringe_falls_away_from_the_parting(faces, name):
    """The hairline over the forehead is higher on the parting's side (the face's left):
    hair parted there sweeps across to the right temple.

    Mean height difference of the edge between x and -x (1-3.5 cm, 6 cm above the eyes):
    0.60 cm on Ada and Chloe, 0.26 on Ben's shorter hair, -0.07 on Dara's crop, which has
    no parting (-0.07 on every face before: the edge's waver alone).
    """
    from experiment.face.head import hairline

    g = faces[name].params.geometry
    xs = np.linspace(1.0, 3.5, 11)
    left = np.stack([xs, np.full_like(xs, 6.0), np.full_like(xs, 8.0)], 1)
    fall = float((hairline(left * np.array([-1.0, 1.0, 1.0]), g) - hairline(left, g)).mean())
    low, high = {"default": (0.4, 1.0), "chloe": (0.4, 1.0), "ben": (0.15, 0.4)}.get(
        name, (-0.15, 0.15)
    )
    assert low < fall < high, fall


@pytest.mark.parametrize("name", ("default", "ben", "chloe"))
def test_hair_has_a_parting(faces, name):
    """A side parting on the crown shows a little scalp (none on Dara's close crop)."""
    m = faces[name].mesh
    sl = m.part("head")
    p, h, n = m.positions[sl], m.masks[sl, 0], m.normals[sl]
    top = (p[:, 1] > 6.0) & (p[:, 2] > -1.0) & (p[:, 2] < 3.0) & (n[:, 1] > 0.5)
    off = np.abs(p[:, 0] - 2.2)
    on_line, beside = top & (off < 0.3), top & (off > 1.0) & (off < 2.0)
    assert on_line.sum() >= 5 and beside.sum() >= 50
    # measured at 4 mm (2026-12-18): 0.63-0.88 on the line, 1.0 beside it (1.0 and 1.0
    # on the head before the parting)
    assert float(h[on_line].mean()) < float(h[beside].mean()) - 0.1


def test_only_the_mouth_is_painted_as_its_inside():
    """On the coarse 6 mm mesh of software OpenGL, vertices that fall below the surface in
    the parting's narrow groove are not the mouth's inside (they were painted dark red
    there: a vertex at y = 10.6 cm had interior 1.0 before the mouth-region limit); the
    nostrils' inside, 3.3 cm from the mouth's, is within the bound."""
    face = load_face("default", resolution_mm=6.0)
    m = face.mesh
    sl = m.part("head")
    p, inside = m.positions[sl], m.masks[sl, 2] > 0.5
    lm = m.landmarks
    mouth = np.array([0.0, lm.mouth_y - 0.2, lm.lip_front_z - 2.75])
    assert inside.sum() > 20, "the mouth's inside is still marked"
    assert float(np.linalg.norm(p[inside] - mouth, axis=1).max()) < 5.0


#: The 99th percentile of the turn (deg) of the hair's normal between neighbouring
#: vertices over the parting (within 1.2 cm of its line, 7 cm or more above the eyes).
#: A trench 6 mm wide and 9 mm deep meshed at 4 mm into a ragged crack (Ada 129°, Chloe
#: 131°); a groove 11 mm wide taking a third of the hair's thickness, 66° and 77°,
#: while the line of scalp it shows stays narrow (measured 2026-12-22); taking a fifth
#: (its shading had read as a dark crack once the scalp line grew faint), 72° and 73°.
MAX_PARTING_TURN = 90.0


@pytest.mark.parametrize("name", FACES)
def test_the_parting_is_a_groove_not_a_crack(faces, name):
    m = faces[name].mesh
    h = m.part("head")
    p, n = m.positions[h], m.normals[h]
    f = m.faces[(m.faces < h.stop).all(axis=1)]
    e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    zone = (np.abs(p[:, 0] - 2.2) < 1.2) & (p[:, 1] > m.landmarks.eye_left[1] + 7.0)
    zone &= (p[:, 2] > -3.0) & (m.masks[h][:, 0] > 0.3)
    sel = zone[e[:, 0]] & zone[e[:, 1]]
    assert sel.sum() > 1000  # the top of the head's hair: 1,490-1,892 edges at 4 mm
    cos = np.einsum("ij,ij->i", n[e[sel, 0]], n[e[sel, 1]])
    turn = np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))
    assert float(np.percentile(turn, 99)) < MAX_PARTING_TURN


#: The face's outline (front, skin only) may not bulge out locally between the cheek and
#: the chin: the half width at a height against the mean of the half widths 1.5 cm above
#: and below it (cm). The jaw angle built from two capsules' round ends stood out below
#: the ear as a ball in both views: 0.51-0.66 cm at y = -8.5 to -9 cm; the tapered angle
#: 0.13-0.20 cm (4 mm faces, measured 2026-12-22).
MAX_JAW_BULGE = 0.3


@pytest.mark.parametrize("name", FACES)
def test_the_jaw_angle_is_no_lump_below_the_ear(faces, name):
    m = faces[name].mesh
    sl = m.part("head")
    p, hair = m.positions[sl], m.masks[sl, 0]
    ys = np.arange(-5.5, -10.6, -0.25)
    w = []
    for y in ys:
        keep = (np.abs(p[:, 1] - y) < 0.2) & (hair < 0.2) & (p[:, 2] > -1.0)
        w.append(float(np.abs(p[keep, 0]).max()))
    w = np.array(w)
    bulge = w[6:-6] - 0.5 * (w[:-12] + w[12:])
    worst = int(np.argmax(bulge))
    assert bulge[worst] < MAX_JAW_BULGE, f"{bulge[worst]:.2f} cm at y = {ys[6 + worst]:.2f}"


#: How high (cm above the eye centre) the eye opening's upper edge may lie, from 6 mm
#: inside to 1 cm outside the pupil line: where the opened skin first lies more than
#: 1 mm behind the uncut skin, scanning down a vertical line. The cut reached as far out
#: under the brow as at the lid margin and left a cliff there whose edge ran up into the
#: brow's tail: 1.26-1.38 cm at 1 cm out on the four faces, which showed as a drawn dark
#: line under the brow on the shadow side (both naive viewers of the blind set of seed
#: 1223 named it); with the reach tapered towards the cone's upper edge 0.84-1.06 cm, a
#: lid fold that follows the lid (measured 2026-12-22).
MAX_FOLD_HEIGHT = 1.1


@pytest.mark.parametrize("name", FACES)
def test_the_fold_over_the_upper_lid_follows_the_lid(faces, name):
    field = _field(faces[name])
    ex, ey, _ = field.lm.eye_left
    zs = np.linspace(11.0, 6.0, 1001).astype(np.float32)
    for dx in (-0.6, -0.2, 0.2, 0.6, 1.0):
        top = None
        for y in np.arange(ey + 2.0, ey + 0.2, -0.02):
            pts = np.stack([np.full_like(zs, ex + dx), np.full_like(zs, y), zs], -1)
            parts = field.parts(pts.astype(np.float32))
            solid, cut = (zs[np.argmax(parts[k] < 0)] for k in ("solid", "before_mouth"))
            if solid - cut > 0.1:
                top = y - ey
                break
        assert top is not None, f"no opening under x - ex = {dx}"
        assert top < MAX_FOLD_HEIGHT, f"{top:.2f} cm above the eye at x - ex = {dx}"


#: The 99th percentile of the turn (deg) of the skin's normal between neighbouring
#: vertices under the chin and along the jaw's lower border near it (0.8-3.5 cm from the
#: midline, from 5 mm below to 2 cm above the menton, in front of z = 3 cm). The jaw's
#: lower border, a capsule blended over 1 cm, ended under the chin in a rounded cap that
#: showed at the key light's terminator as a dark, bruise-like blotch in Ben's
#: three-quarter view (a naive viewer's words, blind set of seed 1223): 26.7 deg on Ben,
#: 15.7-17.0 on the others; blended over 1.6 cm 21.5 and 15.6-17.6 (4 mm faces, measured
#: 2026-12-22).
MAX_CHIN_TURN = 24.0


@pytest.mark.parametrize("name", FACES)
def test_the_underside_of_the_chin_is_smooth(faces, name):
    m = faces[name].mesh
    sl = m.part("head")
    p, n = m.positions[sl].astype(float), m.normals[sl].astype(float)
    f = m.faces.astype(np.int64)
    f = f[(f >= sl.start).all(axis=1) & (f < sl.stop).all(axis=1)] - sl.start
    e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    mid = 0.5 * (p[e[:, 0]] + p[e[:, 1]])
    cy = m.landmarks.chin[1]
    ax = np.abs(mid[:, 0])
    sel = (ax > 0.8) & (ax < 3.5) & (mid[:, 1] > cy - 0.5) & (mid[:, 1] < cy + 2.0)
    sel &= mid[:, 2] > 3.0
    cos = np.einsum("ij,ij->i", n[e[sel, 0]], n[e[sel, 1]])
    turn = np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))
    assert float(np.percentile(turn, 99)) < MAX_CHIN_TURN


@pytest.mark.parametrize("name", FACES)
def test_the_slits_ends_are_lip_in_a_soft_shade(faces, name):
    """Inside each lip corner (1.5-4.5 mm from it, within 1.2 mm of the mouth line, the
    front 1.5 cm of the lips) the slit's vertices keep some ambient light and lose most of
    the mouth's inside paint: measured at 4 mm (2026-12-22) occlusion 0.24-0.39 at the
    least and inside paint 0.47-0.67 at the most; 0 and 1 before, which an open mouth
    stretched into a dark star at each corner."""
    m = faces[name].mesh
    lm = m.landmarks
    sl = m.part("head")
    p, masks = m.positions[sl], m.masks[sl]
    ax, mw = np.abs(p[:, 0]), lm.mouth_half_width
    ends = (
        (ax > mw - 0.45)
        & (ax < mw - 0.15)
        & (np.abs(p[:, 1] - lm.mouth_y) < 0.12)
        & (p[:, 2] > lm.lip_front_z - 1.5)
    )
    assert ends.sum() >= 3
    assert float(masks[ends, 3].min()) > 0.2
    assert float(masks[ends, 2].max()) < 0.75


@pytest.mark.parametrize("name", FACES)
def test_the_crown_is_a_smooth_outline(faces, name):
    """Across the top of the head the hair's outline has no spikes.

    The locks fan out from the crown, where their angle round the axis turns fast; at
    full depth there they spiked the outline of the head's top into a jagged notch, which
    naive viewers of two blind sets named on Chloe. The height of the hair's top, 1 mm
    apart over x = -2..2 cm at three depths behind the ears (0.05 mm steps): the sharpest
    bend over 1 mm arms 0.10-0.34 cm before, 0.010-0.020 cm measured 2026-12-22.
    """
    field = _field(faces[name])
    ys = np.linspace(17.0, 8.0, 1801)
    worst = 0.0
    for z in (-3.0, -2.0, -1.0):
        tops = []
        for x in np.arange(-2.0, 2.01, 0.1):
            pts = np.stack([np.full_like(ys, x), ys, np.full_like(ys, z)], -1).astype(np.float32)
            tops.append(ys[np.argmax(field(pts) < 0)])
        top = np.array(tops)
        worst = max(worst, float(np.abs(top[:-2] + top[2:] - 2.0 * top[1:-1]).max()))
    assert worst < 0.05
