"""Geometry of the shipped expressions: each emotion's defining action units move the right
feature points by a stated amount (in FAP units) at C = 1, lower C is the same expression
at lower intensity, and no expression, pair or profile corner folds, tears or pushes a lid
into an eyeball.

The minimum amounts are about two thirds of what the shipped tables give on the coarse
test face (measured 2026-12-15 on this head): a table that loses a defining unit, or
halves it, fails.
"""

from __future__ import annotations

import functools
import itertools

import numpy as np
import pytest
from face_helpers import c_of

from experiment.face.geometry import folded, lids_in_eyeballs, torn
from experiment.model.pad import EMOTIONS


@pytest.fixture(scope="module")
def moved(coarse_face):
    """moved(emotion, point, axis, unit) -> displacement at C = 1 in FAP units."""
    f = coarse_face
    cache: dict[str, np.ndarray] = {}

    def get(emotion: str, code: str, axis: int, unit: str) -> float:
        if emotion not in cache:
            cache[emotion] = f.blend_positions(c_of(**{emotion: 1.0})) - f.mesh.positions
        return float(cache[emotion][f.rig.fp_index[code], axis]) / f.fapu.of(unit)

    return get


def _gap(moved, emotion: str) -> float:
    """How far the lips part (MNS): inner upper lip up minus inner lower lip down."""
    return moved(emotion, "2.2", 1, "MNS") - moved(emotion, "2.3", 1, "MNS")


X, Y = 0, 1


def test_joy_is_a_duchenne_smile_with_parted_lips(moved):
    for corner in ("8.3", "8.4"):
        assert moved("joy", corner, Y, "MNS") > 300, "AU12 raises the lip corners"
    assert moved("joy", "5.3", Y, "ENS") > 90, "AU6 lifts the cheeks"
    assert moved("joy", "3.3", Y, "IRISD") > 100, "AU6 pushes the lower lids up"
    assert _gap(moved, "joy") > 300, "AU25/26 part the lips"
    assert moved("joy", "2.2", Y, "MNS") > 80, "AU10 lifts the upper lip off the teeth"


def test_anger_lowers_and_draws_the_brows_and_raises_the_upper_lids(moved):
    for inner, towards in (("4.1", -1), ("4.2", +1)):
        assert moved("anger", inner, Y, "ENS") < -70, "AU4 lowers the inner brows"
        assert towards * moved("anger", inner, X, "ES") > 35, "AU4 draws them together"
    for lid in ("3.1", "3.2"):
        assert moved("anger", lid, Y, "IRISD") > 190, "AU5 raises the upper lids"
    assert moved("anger", "3.3", Y, "IRISD") > 100, "AU7 tenses the lower lids"
    assert moved("anger", "8.3", X, "MW") < -70, "AU23 narrows the mouth"
    assert moved("anger", "8.2", Y, "MNS") > 150, "AU24 presses the lower lip up"


def test_fear_raises_the_brows_widens_the_eyes_and_opens_the_jaw(moved):
    for brow in ("4.1", "4.2", "4.3", "4.5", "4.6"):
        # 90 ENS: the outer brow points sit at the edge of the brow region on the rebuilt head
        assert moved("fear", brow, Y, "ENS") > 90, f"AU1 + AU2 raise the brow {brow}"
    assert moved("fear", "4.1", X, "ES") < -20, "AU4 draws the raised brows together"
    assert moved("fear", "3.1", Y, "IRISD") > 200, "AU5 raises the upper lids"
    assert moved("fear", "2.1", Y, "MNS") < -260, "AU26 drops the jaw"
    assert moved("fear", "8.3", X, "MW") > 100 and moved("fear", "8.4", X, "MW") < -100, (
        "AU20 stretches the lips sideways"
    )


def test_distress_raises_the_inner_brows_and_lowers_the_lip_corners(moved):
    for inner in ("4.1", "4.2"):
        assert moved("distress", inner, Y, "ENS") > 110, "AU1 raises the inner brows"
    for outer in ("4.5", "4.6"):
        assert moved("distress", outer, Y, "ENS") < -40, "the outer brows sink: oblique brows"
    for corner in ("8.3", "8.4"):
        assert moved("distress", corner, Y, "MNS") < -230, "AU15 lowers the lip corners"
    assert moved("distress", "8.2", Y, "MNS") > 40, "AU17 pushes the lower lip up"


def test_reproach_is_one_sided_disapproval(moved):
    # measured on the coarse face (2026-12-15, AU4 B + AU7 C + AU14 E left + AU12 B left
    # + AU15 C right + AU17 B): left corner +181 MNS, right -238, lower lid +166 IRISD,
    # inner brow -35 ENS, upper lid -31 IRISD, lower lip +80 MNS, corners in 52 / -28
    left_up, right_up = moved("reproach", "8.3", Y, "MNS"), moved("reproach", "8.4", Y, "MNS")
    assert left_up - right_up > 280, "the contempt display: one corner up, the other down"
    assert right_up < -160, "AU15 on the right: the corner turns down"
    assert moved("reproach", "3.3", Y, "IRISD") > 110, "AU7 narrows the eyes"
    assert moved("reproach", "4.1", Y, "ENS") < -20, "AU4 lowers the brows a little"
    assert moved("reproach", "4.1", Y, "ENS") > -60, "not anger's full brow lowering"
    assert moved("reproach", "3.1", Y, "IRISD") < 0, "no upper-lid raise (anger has one)"
    assert moved("reproach", "8.2", Y, "MNS") < 120, "no pressed lips (anger's AU24)"
    left_in = -moved("reproach", "8.3", X, "MNS")
    right_in = moved("reproach", "8.4", X, "MNS")
    assert left_in - right_in > 50, "AU14 on the left only: one-sided"


def test_relief_is_a_release_not_drowsiness(moved):
    # measured on the coarse face (2026-12-15, AU1 C + AU2 B + AU6 A + AU12 0.65 + AU25 B
    # + AU26 A, AU6's upper-lid share cancelled): upper lids 0 IRISD, inner brows +121 ENS,
    # corner +262 MNS, cheek +26 ENS, lips parted 213 MNS
    for lid in ("3.1", "3.2"):
        assert abs(moved("relief", lid, Y, "IRISD")) < 5, "the lids stay open"
    for inner in ("4.1", "4.2"):
        assert moved("relief", inner, Y, "ENS") > 80, "brows a little raised"
    assert moved("relief", "8.3", Y, "MNS") > 170, "a soft smile"
    assert moved("relief", "5.3", Y, "ENS") > 15, "a trace of AU6: light crow's feet"
    assert _gap(moved, "relief") > 140, "lips parted: the exhale"


def test_satisfaction_is_a_closed_lip_smile(moved):
    for corner in ("8.3", "8.4"):
        assert moved("satisfaction", corner, Y, "MNS") > 220, "AU12: a clear smile"
    assert moved("satisfaction", "5.3", Y, "ENS") > 60, "AU6: the cheeks lift a little"
    assert abs(_gap(moved, "satisfaction")) < 40, "the lips stay closed"


def test_admiration_raises_the_brows_widens_the_eyes_and_smiles_lightly(moved):
    # measured on the coarse face (2026-12-15, AU1 D + AU2 D + AU5 C + AU12 C + AU25 A):
    # brows +152..176 ENS, upper lid +177 IRISD, corner +217 MNS, lips parted 53 MNS,
    # jaw 0
    for brow in ("4.1", "4.3", "4.5"):
        assert moved("admiration", brow, Y, "ENS") > 120, "AU1 + AU2 raise the brows"
    assert moved("admiration", "3.1", Y, "IRISD") > 110, "AU5 widens the eyes"
    assert moved("admiration", "8.3", Y, "MNS") > 140, "AU12: a light smile"
    assert _gap(moved, "admiration") > 35, "lips just parted"
    assert moved("admiration", "2.1", Y, "MNS") > -10, "no jaw drop: impressed, not surprised"


def test_the_pleasant_emotions_differ_from_each_other(coarse_face):
    # pairwise RMS difference of the positive tables' displacement fields (cm); the
    # pair closest in appearance still differs by more than a quarter of the smaller field
    fields = {e: coarse_face.displacements[EMOTIONS.index(e)].astype(np.float64) for e in EMOTIONS}
    for group in (EMOTIONS[4:], EMOTIONS[:4]):
        for a, b in itertools.combinations(group, 2):
            diff = np.sqrt(np.mean((fields[a] - fields[b]) ** 2))
            size = min(np.sqrt(np.mean(fields[e] ** 2)) for e in (a, b))
            assert diff > 0.25 * size, (a, b)


@pytest.mark.parametrize("emotion", EMOTIONS)
def test_lower_c_is_the_same_expression_at_lower_intensity(coarse_face, emotion):
    mesh = coarse_face.mesh
    v0 = mesh.positions.astype(np.float64)
    lids = np.zeros(len(v0), bool)
    for name in ("lid_upper_l", "lid_lower_l", "lid_upper_r", "lid_lower_r"):
        lids[mesh.part(name)] = True
    full = coarse_face.blend_positions(c_of(**{emotion: 1.0})) - v0
    before = None
    for c in (0.25, 0.5, 0.75, 1.0):
        pos = coarse_face.blend_positions(c_of(**{emotion: c}))
        part = pos - v0
        # a single emotion is exactly C x its table under the saturating rule (float32),
        # except the lids, which slide over their sphere (the angle grows with C)
        np.testing.assert_allclose(part[~lids], c * full[~lids], atol=2e-5)
        size = np.linalg.norm(part[lids], axis=1)
        if before is not None:
            assert np.all(size >= before - 1e-5), "the lids move further as C grows"
        before = size


@functools.lru_cache(maxsize=1)
def _blends() -> tuple:
    """Every single emotion at C = 1, the 28 pairs at C = 2/3, every profile's corners."""
    from experiment.model.profiles import available_profiles, load_profile
    from experiment.offline.corners import corner_tiles

    out = [(e, c_of(**{e: 1.0})) for e in EMOTIONS]
    out += [
        (f"{a}+{b}", c_of(**{a: 2 / 3, b: 2 / 3})) for a, b in itertools.combinations(EMOTIONS, 2)
    ]
    for path in available_profiles():
        profile = load_profile(path)
        out += [(f"{profile.name}: {t.label.splitlines()[0]}", t.c) for t in corner_tiles(profile)]
    return tuple(out)


def test_blends_keep_every_fap_in_its_natural_range(coarse_face):
    from experiment.face.blend import build_blender

    b = coarse_face.blender
    linear = build_blender(coarse_face.tables, "linear")
    over_linear = 0
    for label, c in _blends():
        shown = b.fap_vector(c) * b.scales(c)[b.region]
        assert np.all(shown <= b.high + 1e-9) and np.all(-shown <= b.low + 1e-9), label
        lin = linear.fap_vector(c)
        over_linear += int(np.any(lin > linear.high + 1e-9) or np.any(-lin > linear.low + 1e-9))
    # the paper's sum does leave the range (at the joy corner of high_expressivity, ...)
    assert over_linear > 0


@pytest.mark.parametrize("name", ["default", "ben", "chloe", "dara"])
def test_no_blend_folds_tears_or_cuts_the_eyeballs(coarse_face, name):
    from face_helpers import COARSE_MM

    from experiment.face import load_face

    face = coarse_face if name == "default" else load_face(name, resolution_mm=COARSE_MM)
    mesh = face.mesh
    # every profile's corners on the default face; the 36 tables and pairs on the others
    blends = _blends() if name == "default" else _blends()[: 8 + 28]
    for label, c in blends:
        p = face.blend_positions(c)
        assert len(folded(mesh, p)) == 0, f"{name}, {label}: the skin folds"
        assert len(torn(mesh, p)) == 0, f"{name}, {label}: torn skin"
        assert len(lids_in_eyeballs(mesh, p)) == 0, f"{name}, {label}: a lid inside an eyeball"


def test_the_fold_check_finds_a_fold(coarse_face):
    # the check itself: a brow lowering far past the lid folds the skin under the brow
    rig = coarse_face.rig
    p = rig.deform({31: -600.0, 32: -600.0, 33: -600.0, 34: -600.0})
    assert len(folded(coarse_face.mesh, p)) > 0
