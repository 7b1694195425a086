"""Geometry of the shipped expressions: each emotion's defining action units move the right
feature points by a stated amount (in FAP units) at C = 1, lower C is the same expression
at lower intensity, and no expression, pair or profile corner folds, tears or pushes a lid
into an eyeball.

The minimum amounts are about two thirds of what the shipped tables give on the coarse
test face (measured 2026-12-18 on this head): a table that loses a defining unit, or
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


# The thresholds below are about two thirds of what the tables give on the coarse test
# face; the measured values (default face at 4 mm, 2026-12-18, the tables of this commit)
# are in each test's comment.


def test_joy_is_a_broad_duchenne_smile_with_the_upper_teeth(moved):
    # measured: corners +521/+491 MNS, cheek +179 ENS, lower lid +300 IRISD, lips parted
    # 785 MNS, inner upper lip +422 MNS, jaw -175 MNS
    for corner in ("8.3", "8.4"):
        assert moved("joy", corner, Y, "MNS") > 340, "AU12 E raises the lip corners"
    assert moved("joy", "5.3", Y, "ENS") > 120, "AU6 E lifts the cheeks"
    assert moved("joy", "3.3", Y, "IRISD") > 200, "AU6 E pushes the lower lids up"
    assert _gap(moved, "joy") > 500, "AU25/26 part the lips"
    assert moved("joy", "2.2", Y, "MNS") > 280, "AU10 lifts the upper lip off the teeth"


def test_anger_glares_with_lowered_brows_and_a_squared_mouth(moved):
    # measured: inner brows -100 ENS and 55 ES together, upper lids +272 IRISD, lower lids
    # +300, inner upper lip +296 MNS, lips parted 501 MNS, jaw 0, nostril wing +30 ENS
    for inner, towards in (("4.1", -1), ("4.2", +1)):
        assert moved("anger", inner, Y, "ENS") < -70, "AU4 lowers the inner brows"
        assert towards * moved("anger", inner, X, "ES") > 35, "AU4 draws them together"
    for lid in ("3.1", "3.2"):
        assert moved("anger", lid, Y, "IRISD") > 180, "AU5 raises the upper lids"
    assert moved("anger", "3.3", Y, "IRISD") > 200, "AU7 tenses the lower lids"
    assert moved("anger", "2.2", Y, "MNS") > 200, "AU10 bares the upper teeth"
    assert _gap(moved, "anger") > 330, "AU25: the squared opening"
    assert moved("anger", "2.1", Y, "MNS") > -10, "clenched: no jaw drop (fear has one)"
    assert moved("anger", "9.1", X, "ENS") > 20, "the nostrils flare"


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
    # measured: inner brows +165 ENS, outer -76, corners -429/-432 MNS, lower lip +79 MNS,
    # upper lids -113 IRISD
    for inner in ("4.1", "4.2"):
        assert moved("distress", inner, Y, "ENS") > 110, "AU1 raises the inner brows"
    for outer in ("4.5", "4.6"):
        assert moved("distress", outer, Y, "ENS") < -40, "the outer brows sink: oblique brows"
    for corner in ("8.3", "8.4"):
        assert moved("distress", corner, Y, "MNS") < -280, "AU15 E lowers the lip corners"
    assert moved("distress", "8.2", Y, "MNS") > 40, "AU17 pushes the lower lip up"
    assert moved("distress", "3.1", Y, "IRISD") < -70, "heavy upper lids"


def test_reproach_is_one_sided_disapproval(moved):
    # measured (AU4 B + AU7 B + AU14 E left + AU12 B left + AU15 B right + AU17 C, lids
    # lowered): left corner +181 MNS, right -151, lower lid +128 IRISD, inner brow -35 ENS,
    # upper lid -124 IRISD, lower lip +126 MNS, cheek +7 ENS, corners in 52 / -18 MNS
    left_up, right_up = moved("reproach", "8.3", Y, "MNS"), moved("reproach", "8.4", Y, "MNS")
    assert left_up - right_up > 220, "the contempt display: one corner up, the other down"
    assert right_up < -100, "AU15 on the right: the corner turns down"
    assert moved("reproach", "3.3", Y, "IRISD") > 85, "AU7 narrows the eyes"
    assert moved("reproach", "3.1", Y, "IRISD") < -80, "lowered lids: looking down on"
    assert moved("reproach", "4.1", Y, "ENS") < -20, "AU4 lowers the brows a little"
    assert moved("reproach", "4.1", Y, "ENS") > -60, "not anger's full brow lowering"
    assert moved("reproach", "8.2", Y, "MNS") > 80, "AU17 pushes the lower lip up"
    assert abs(_gap(moved, "reproach")) < 100, "closed lips (anger bares the teeth)"
    assert moved("reproach", "5.3", Y, "ENS") < 30, "no cheek raise: not amusement"
    left_in = -moved("reproach", "8.3", X, "MNS")
    right_in = moved("reproach", "8.4", X, "MNS")
    assert left_in - right_in > 45, "AU14 on the left only: one-sided"


def test_relief_is_a_release_not_drowsiness(moved):
    # measured (AU1 C + AU12 C + AU25 B + AU26 C, corners in): upper lids 0 IRISD, lower
    # lids 0, inner brows +121 ENS, outer -25, corners +217 MNS, lips parted 462 MNS,
    # jaw -275 MNS, corners in 60 MNS
    for lid in ("3.1", "3.2", "3.3"):
        assert abs(moved("relief", lid, Y, "IRISD")) < 5, "the lids stay open and relaxed"
    for inner in ("4.1", "4.2"):
        assert moved("relief", inner, Y, "ENS") > 80, "inner brows a little raised"
    assert moved("relief", "4.5", Y, "ENS") < 20, "outer brows not raised (admiration)"
    assert moved("relief", "8.3", Y, "MNS") > 140, "a soft smile"
    assert _gap(moved, "relief") > 300, "lips parted: the exhale"
    assert moved("relief", "2.1", Y, "MNS") < -180, "the jaw let down"
    assert moved("relief", "8.3", X, "MNS") < -40, "corners a little in: a rounded opening"


def test_satisfaction_is_a_closed_lip_smile(moved):
    # measured: corners +426/+429 MNS, cheek +140 ENS, lower lid +238 IRISD, gap -17 MNS
    for corner in ("8.3", "8.4"):
        assert moved("satisfaction", corner, Y, "MNS") > 280, "AU12 E: a clear smile"
    assert moved("satisfaction", "5.3", Y, "ENS") > 90, "AU6: the cheeks lift"
    assert moved("satisfaction", "3.3", Y, "IRISD") > 150, "AU6 raises the lower lids"
    assert abs(_gap(moved, "satisfaction")) < 40, "the lips stay closed"


def test_admiration_raises_the_brows_widens_the_eyes_and_smiles_lightly(moved):
    # measured (AU1 D + AU2 D + AU5 C + AU12 C + AU25 C + AU26 A): brows +146..176 ENS,
    # upper lid +177 IRISD, corner +217 MNS, lips parted 283 MNS, jaw -75 MNS
    for brow in ("4.1", "4.3", "4.5"):
        assert moved("admiration", brow, Y, "ENS") > 95, "AU1 + AU2 raise the brows"
    assert moved("admiration", "3.1", Y, "IRISD") > 110, "AU5 widens the eyes"
    assert moved("admiration", "8.3", Y, "MNS") > 140, "AU12: a light smile"
    assert _gap(moved, "admiration") > 180, "lips parted: awe"
    assert moved("admiration", "2.1", Y, "MNS") > -120, "a trace of jaw drop, not a gape"


def _shape(moved, emotion: str) -> tuple[bool, ...]:
    """What a viewer sees first: mouth open, upper teeth bared, brows raised, eyes widened,
    eyes narrowed from below (thresholds: a third of the unit's apex, in FAP units)."""
    return (
        _gap(moved, emotion) > 150,
        moved(emotion, "2.2", Y, "MNS") > 250,
        moved(emotion, "4.1", Y, "ENS") > 80,
        moved(emotion, "3.1", Y, "IRISD") > 100,
        moved(emotion, "3.3", Y, "IRISD") > 100,
    )


def test_each_group_of_four_differs_in_shape_not_only_in_intensity(moved):
    # joy: open, teeth, narrowed; satisfaction: closed, narrowed; relief: open, brows up;
    # admiration: open, brows up, wide. fear: open, brows up, wide; distress: brows up;
    # anger: open, teeth, wide, narrowed below; reproach: narrowed below
    for group in (EMOTIONS[4:], EMOTIONS[:4]):
        shapes = {e: _shape(moved, e) for e in group}
        assert len(set(shapes.values())) == 4, shapes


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
