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
from face_helpers import c_of, front_index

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
    # measured: corners +431/+438 MNS, cheek +158 ENS, lower lid +408 IRISD, lips parted
    # 830 MNS, inner upper lip +467 MNS, jaw -175 MNS (corners and cheek: with the lip
    # split softened at the corners, round 3)
    for corner in ("8.3", "8.4"):
        assert moved("joy", corner, Y, "MNS") > 340, "AU12 E raises the lip corners"
    assert moved("joy", "5.3", Y, "ENS") > 120, "AU6 E lifts the cheeks"
    assert moved("joy", "3.3", Y, "IRISD") > 270, "AU6 E pushes the lower lids up"
    assert _gap(moved, "joy") > 500, "AU25/26 part the lips"
    assert moved("joy", "2.2", Y, "MNS") > 330, "AU10 lifts the upper lip off the teeth"


def test_anger_glares_with_lowered_brows_and_a_squared_mouth(moved):
    # measured (AU4 E + AU5 C + AU7 E + ...): inner brows -100 ENS and 55 ES together, upper
    # lids +220 IRISD (fear's +457: a glare, not alarm), lower lids +497, inner upper lip
    # +341 MNS, lips parted 546 MNS, jaw 0, nostril wing +30 ENS
    for inner, towards in (("4.1", -1), ("4.2", +1)):
        assert moved("anger", inner, Y, "ENS") < -70, "AU4 lowers the inner brows"
        assert towards * moved("anger", inner, X, "ES") > 35, "AU4 draws them together"
    for lid in ("3.1", "3.2"):
        upper = moved("anger", lid, Y, "IRISD")
        assert 145 < upper < 330, "AU5 C raises the upper lids, less than fear's AU5 E"
    assert moved("anger", "3.3", Y, "IRISD") > 330, "AU7 E tenses the lower lids"
    assert moved("anger", "2.2", Y, "MNS") > 250, "AU10 bares the upper teeth"
    assert _gap(moved, "anger") > 390, "AU25: the squared opening"
    assert moved("anger", "2.1", Y, "MNS") > -10, "clenched: no jaw drop (fear has one)"
    assert moved("anger", "9.1", X, "ENS") > 20, "the nostrils flare"


def test_fear_raises_the_brows_widens_the_eyes_and_opens_the_jaw(moved):
    # measured: brows +98..165 ENS, upper lids +457 IRISD, jaw -400 MNS, corners out
    # 374/-376 MW, inner upper lip +309 MNS (AU10 D: the upper teeth show)
    for brow in ("4.1", "4.2", "4.3", "4.5", "4.6"):
        # 90 ENS: the outer brow points sit at the edge of the brow region on the rebuilt head
        assert moved("fear", brow, Y, "ENS") > 90, f"AU1 + AU2 raise the brow {brow}"
    assert moved("fear", "4.1", X, "ES") < -20, "AU4 draws the raised brows together"
    assert moved("fear", "3.1", Y, "IRISD") > 300, "AU5 raises the upper lids"
    # the lower lids tensed a little (AU7 A): +70 IRISD measured (2026-12-22; 0 before,
    # when white ringed the iris and two naive viewers called the eyes doll-like), below
    # the shape test's narrowing (100), which keeps fear apart from anger and admiration
    for lid in ("3.3", "3.4"):
        assert 45 < moved("fear", lid, Y, "IRISD") < 100, "AU7 A tenses the lower lids"
    assert moved("fear", "2.2", Y, "MNS") > 200, "AU10 lifts the upper lip off the teeth"
    assert moved("fear", "2.1", Y, "MNS") < -260, "AU26 drops the jaw"
    assert moved("fear", "8.3", X, "MW") > 100 and moved("fear", "8.4", X, "MW") < -100, (
        "AU20 stretches the lips sideways"
    )


def test_the_lip_stretcher_thins_the_lips(coarse_face):
    """AU20 pulls the corners out and stretches the lips flat (FACS: the lips elongated and
    flattened): the outer borders 8.1 and 8.2 close in on the mouth line. Measured at E on
    the coarse default face (2026-12-22): 8.1 down 0.18 cm, 8.2 up 0.18 cm (0.01 and 0.0
    before: the stretched lips kept their full height and read as a thick ring round
    fear's open mouth)."""
    from experiment.face.aus import au_faps

    rig = coarse_face.rig
    moved = rig.deform(au_faps(20, 1.0)) - rig.mesh.positions
    upper, lower = (moved[rig.fp_index[k], 1] for k in ("8.1", "8.2"))
    assert upper < -0.1 and lower > 0.1 and lower - upper > 0.25, (upper, lower)


def test_distress_raises_the_inner_brows_and_lowers_the_lip_corners(moved):
    # measured (AU1 E + AU4 C + AU15 D + AU17 A): inner brows +165 ENS, outer -76, corners
    # -344/-346 MNS, lower lip +33 MNS, upper lids -113 IRISD
    for inner in ("4.1", "4.2"):
        assert moved("distress", inner, Y, "ENS") > 110, "AU1 raises the inner brows"
    for outer in ("4.5", "4.6"):
        assert moved("distress", outer, Y, "ENS") < -40, "the outer brows sink: oblique brows"
    for corner in ("8.3", "8.4"):
        assert moved("distress", corner, Y, "MNS") < -230, "AU15 D lowers the lip corners"
    lower_lip = moved("distress", "8.2", Y, "MNS")
    # issue #10 round 3: AU17 B (+79 MNS) with AU15 E bulged the lower lip into a pout whose
    # crease read as a fold in the mesh; AU17 A keeps a trace of the push
    assert 20 < lower_lip < 60, "AU17 A pushes the lower lip up a little, no bulging pout"
    assert moved("distress", "3.1", Y, "IRISD") < -70, "heavy upper lids"


def test_reproach_is_one_sided_disapproval(moved):
    # measured (AU4 A + AU2 D left + AU14 E left + AU12 D left + AU15 C right + AU17 D, lids
    # +300 IRISD): left corner +358 MNS, right -238, upper lids -289 IRISD, lower lids 0,
    # inner brow -15 ENS, outer brows +148 (left) / -5 ENS, lower lip +183 MNS, cheek +16
    # ENS, corners sideways +84 / -28 MNS (the left one pulled out, the right one barely)
    left_up, right_up = moved("reproach", "8.3", Y, "MNS"), moved("reproach", "8.4", Y, "MNS")
    assert left_up - right_up > 340, "the contempt display: one corner up, the other down"
    assert right_up < -100, "AU15 on the right: the corner turns down"
    for lid in ("3.1", "3.2"):
        assert moved("reproach", lid, Y, "IRISD") < -190, "lowered lids: looking down on"
    assert abs(moved("reproach", "3.3", Y, "IRISD")) < 5, "no AU7: anger tenses the lower lids"
    assert moved("reproach", "4.1", Y, "ENS") < -8, "AU4 draws the brows a little"
    assert moved("reproach", "4.1", Y, "ENS") > -40, "not anger's full brow lowering"
    assert moved("reproach", "8.2", Y, "MNS") > 80, "AU17 pushes the lower lip up"
    # the gap is negative when the pout presses the lower lip up against the upper (-119)
    assert _gap(moved, "reproach") < 100, "closed lips (anger bares the teeth)"
    assert moved("reproach", "5.3", Y, "ENS") < 30, "no cheek raise: not amusement"
    # a symmetric table moves 8.3 and 8.4 sideways as mirror images (sum 0)
    sideways = moved("reproach", "8.3", X, "MNS") + moved("reproach", "8.4", X, "MNS")
    assert sideways > 45, "AU14 + AU12 on the left only: one corner pulled to the side"
    left_brow, right_brow = moved("reproach", "4.5", Y, "ENS"), moved("reproach", "4.6", Y, "ENS")
    assert left_brow - right_brow > 100, "AU2 on the left only: one brow raised"


def test_relief_is_the_relieved_face_not_drowsiness(moved):
    # issue #10 round 3: Unicode's "relieved face" (eyes closed, a soft smile, inner brows
    # a little up) with an exhale mouth; not drowsy: brows never lowered, a smile.
    # measured (AU1 C + AU12 C + AU25 B + AU26 A, upper lids +900 IRISD): upper lids -879
    # IRISD, lower lids 0, inner brows +121 ENS, outer -6, corners +187 MNS, lips parted
    # 213 MNS, jaw -75 MNS; 2026-12-22 AU1 B + AU12 D (with AU1 C + AU12 C the face read as
    # neutral or pained to naive viewers): inner brows +77 ENS, corners +302 MNS, lips
    # parted 194 MNS; later that day AU12 E (at D a photo recogniser's categories gave
    # neutral in three-quarter view): corners +383 MNS, lips parted 191 MNS
    for lid in ("3.1", "3.2"):
        assert moved("relief", lid, Y, "IRISD") < -590, "the eyes nearly closed"
    assert abs(moved("relief", "3.3", Y, "IRISD")) < 5, "the lower lids stay: no cheek raise"
    for inner in ("4.1", "4.2"):
        assert 40 < moved("relief", inner, Y, "ENS") < 170, "inner brows a little up"
    assert moved("relief", "4.5", Y, "ENS") < 20, "outer brows not raised (admiration)"
    assert moved("relief", "8.3", Y, "MNS") > 250, "a clear smile"
    assert 140 < _gap(moved, "relief") < 330, "lips parted softly: the exhale"
    assert moved("relief", "2.1", Y, "MNS") > -120, "the jaw barely let down"


def test_satisfaction_is_a_closed_lip_smile(moved):
    # measured (AU12 D + AU6 B + AU24 C + AU14 B, upper lids +90 IRISD): corners +344/+347
    # MNS, cheek +69 ENS, lower lid +137 IRISD, upper lid -108, gap -27 MNS; 2026-12-22
    # AU12 D + AU6 C + AU24 B (the dimpler and the firm press read as a smirk, contempt, to
    # naive viewers): corners +352, cheek +98 ENS, lower lid +219, upper lid -122, gap -40
    for corner in ("8.3", "8.4"):
        assert moved("satisfaction", corner, Y, "MNS") > 230, "AU12 D: a clear smile"
    assert 30 < moved("satisfaction", "5.3", Y, "ENS") < 130, "AU6 C: cheeks lift"
    assert moved("satisfaction", "3.3", Y, "IRISD") > 90, "AU6 raises the lower lids"
    assert moved("satisfaction", "3.1", Y, "IRISD") < -70, "relaxed upper lids"
    # AU24 presses the lips: the lower lip may rise more than the upper (a negative gap).
    # Measured -48 MNS on the mirrored mesh of 2026-12-22 (-13 on the mesh before it): the
    # inner-lip points are single vertices beside the slit, where the FAP weights change
    # steeply, so the press depends on which vertex the grid puts there; parted lips fail
    gap = _gap(moved, "satisfaction")
    assert -70 < gap < 40, "the lips stay closed"


def test_admiration_raises_the_brows_widens_the_eyes_and_smiles_lightly(moved):
    # issue #10 round 3: warm appreciation, not surprise. measured (AU1 C + AU2 D + AU5 B +
    # AU6 B + AU12 D + AU25 C + AU26 B): brows +121..146 ENS, upper lid +154 IRISD (fear's
    # +457), cheek +45 ENS, corner +260 MNS, lips parted 406 MNS, jaw -175 MNS
    for brow in ("4.1", "4.3", "4.5"):
        assert moved("admiration", brow, Y, "ENS") > 80, "AU1 + AU2 raise the brows"
    upper = moved("admiration", "3.1", Y, "IRISD")
    assert 100 < upper < 250, "AU5 B opens the eyes, less startled than fear's AU5 E"
    assert moved("admiration", "5.3", Y, "ENS") > 30, "AU6 B: the cheeks lift a little"
    assert moved("admiration", "8.3", Y, "MNS") > 220, "AU12 D: a clear smile"
    assert _gap(moved, "admiration") > 270, "lips parted: awe"
    assert -260 < moved("admiration", "2.1", Y, "MNS") < -110, "the jaw a little dropped"


def _shape(moved, emotion: str) -> tuple[bool, ...]:
    """What a viewer sees first: mouth open, upper teeth bared, brows raised, eyes widened,
    eyes narrowed from below, upper lids lowered, eyes nearly closed, a smile, brows
    lowered (thresholds: about a third of the unit's apex, in FAP units; lids widened or
    lowered: 100 IRISD, the top of the iris shown or covered; nearly closed: 500 IRISD;
    a smile: both corners up 150 MNS; brows lowered: 50 ENS, half of AU4 E)."""
    corners = min(moved(emotion, c, Y, "MNS") for c in ("8.3", "8.4"))
    return (
        _gap(moved, emotion) > 150,
        moved(emotion, "2.2", Y, "MNS") > 250,
        moved(emotion, "4.1", Y, "ENS") > 80,
        moved(emotion, "3.1", Y, "IRISD") > 100,
        moved(emotion, "3.3", Y, "IRISD") > 100,
        moved(emotion, "3.1", Y, "IRISD") < -100,
        moved(emotion, "3.1", Y, "IRISD") < -500,
        corners > 150,
        moved(emotion, "4.1", Y, "ENS") < -50,
    )


def test_each_group_of_four_differs_in_shape_not_only_in_intensity(moved):
    # joy: open, teeth, narrowed, smile; satisfaction: closed, narrowed, lids lowered,
    # smile; relief: open, brows up, lids lowered, eyes closed, smile; admiration: open,
    # brows up, wide, narrowed, smile. fear: open, teeth, brows up, wide; distress: brows
    # up, lids lowered; anger: open, teeth, wide, narrowed below, brows lowered; reproach:
    # lids lowered
    for group in (EMOTIONS[4:], EMOTIONS[:4]):
        shapes = {e: _shape(moved, e) for e in group}
        assert len(set(shapes.values())) == 4, shapes


@pytest.mark.parametrize(
    "a, b",
    [
        ("relief", "admiration"),
        ("satisfaction", "joy"),
        ("reproach", "anger"),
        ("relief", "satisfaction"),
        ("admiration", "fear"),
        ("anger", "fear"),
    ],
)
def test_the_pairs_a_judge_confused_differ_in_three_shape_features(moved, a, b):
    # issue #10: naive judges told these apart only by intensity or one cue (round 2: the
    # first three; round 3: relief/satisfaction, admiration read as surprise or fear, the
    # wide-eyed anger as alarm); measured: relief/admiration differ in eye width, narrowing
    # and lids (4 with closure), satisfaction/joy in mouth, teeth and lids (3),
    # reproach/anger in 6, relief/satisfaction in mouth, brows, narrowing and closure (4),
    # admiration/fear in teeth, narrowing and smile (3), anger/fear in brows raised,
    # narrowing and brows lowered (3)
    differ = sum(x != y for x, y in zip(_shape(moved, a), _shape(moved, b), strict=True))
    assert differ >= 3, (a, b, _shape(moved, a), _shape(moved, b))


def test_the_pleasant_emotions_differ_from_each_other(coarse_face):
    # pairwise RMS difference of the positive tables' displacement fields (cm); the
    # pair closest in appearance still differs by more than a quarter of the smaller field
    fields = {e: coarse_face.displacements[EMOTIONS.index(e)].astype(np.float64) for e in EMOTIONS}
    for group in (EMOTIONS[4:], EMOTIONS[:4]):
        for a, b in itertools.combinations(group, 2):
            diff = np.sqrt(np.mean((fields[a] - fields[b]) ** 2))
            size = min(np.sqrt(np.mean(fields[e] ** 2)) for e in (a, b))
            assert diff > 0.25 * size, (a, b)


def _position(table) -> tuple[float, float, float, float]:
    """Head pitch (+ down), yaw (+ left), roll (+ right shoulder) and eye pitch (+ down),
    in degrees to 0.1, of one table at C = 1."""
    from experiment.face.expression_pose import table_gaze, table_pose

    pitch, yaw, roll = (round(float(np.degrees(a)), 1) for a in table_pose(table))
    assert table.eyes.get(26, 0.0) == table.eyes.get(25, 0.0), "both eyes alike"
    return (pitch, yaw, roll, round(table_gaze(table)[1], 1))


def test_the_quiet_four_hold_the_head_and_eyes_as_the_tables_say(coarse_face):
    # issue: naive viewers told reproach, relief, satisfaction and admiration apart by one
    # facial cue each; two now have a head/eye position of their own (docs/face.md, "The
    # eight expressions"): B = 0.35 x 20 deg = 7.0, A = 3.0, C = 11.0 (eyes: 0.55 x 20);
    # satisfaction's tilt read as smug and relief's head down or back as asleep or
    # pained to naive viewers, and were dropped (2026-12-22)
    positions = {e: _position(coarse_face.tables[e]) for e in EMOTIONS}
    assert {e: positions[e] for e in ("reproach", "relief", "satisfaction", "admiration")} == {
        "reproach": (-7.0, -3.0, 0.0, 11.0),  # head up, turned right, eyes down on the other
        "relief": (0.0, 0.0, 0.0, 0.0),  # straight
        "satisfaction": (0.0, 0.0, 0.0, 0.0),  # straight
        "admiration": (-3.0, 0.0, 0.0, -11.0),  # eyes up, looking up to the other
    }
    # the basic four keep the head straight (no sourced cue that fits: docs/face.md)
    assert {positions[e] for e in ("fear", "distress", "anger", "joy")} == {(0.0,) * 4}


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


def _elevation(face, p: np.ndarray, code: str) -> float:
    """Elevation (degrees) of a lid feature point seen from its eye's centre."""
    lm = face.mesh.landmarks
    centre = lm.eye_left if code in ("3.1", "3.3") else lm.eye_right
    q = p[face.rig.fp_index[code]] - centre
    return float(np.degrees(np.arcsin(q[1] / np.linalg.norm(q))))


@pytest.mark.parametrize("name", ["default", "ben", "chloe", "dara"])
def test_the_eye_aperture_reads(coarse_face, name):
    # issue #10 round 2: AU5 must show white above the iris, AU6/AU7 must narrow the eye
    # from below; round 3: anger (AU5 C) and admiration (AU5 B) open the eyes less than
    # fear (AU5 E), and relief nearly closes them. The iris's edge sits at
    # asin(0.49 x iris_size) from the eye's axis (the eyeball shader's iris_r, shaders.py);
    # measured on all four faces (iris 29.3-30.6 deg): upper margin fear 47.5, anger 33.1,
    # admiration 29.5, relief -20.0 (neutral 21.6); lower margin joy -7.5, anger -3.3,
    # relief -27.3 (neutral -27.3)
    from face_helpers import COARSE_MM

    from experiment.face import load_face

    face = coarse_face if name == "default" else load_face(name, resolution_mm=COARSE_MM)
    iris = float(np.degrees(np.arcsin(0.49 * face.params.eyes.iris_size)))
    neutral = face.blend_positions(np.zeros(len(EMOTIONS)))
    fear = face.blend_positions(c_of(fear=1.0))
    relief = face.blend_positions(c_of(relief=1.0))
    for code, lower in (("3.1", "3.3"), ("3.2", "3.4")):
        assert _elevation(face, fear, code) > iris + 9.0, f"{name}, fear: white above"
        for emotion in ("anger", "admiration"):
            e = _elevation(face, face.blend_positions(c_of(**{emotion: 1.0})), code)
            assert e > _elevation(face, neutral, code) + 5.0, f"{name}, {emotion}: raised"
            assert e < _elevation(face, fear, code) - 10.0, f"{name}, {emotion}: not fear's"
        closed = _elevation(face, relief, code) - _elevation(face, relief, lower)
        assert 0.0 < closed < 10.0, f"{name}, relief: the eyes nearly closed"
    for emotion in ("joy", "anger"):
        p = face.blend_positions(c_of(**{emotion: 1.0}))
        for code in ("3.3", "3.4"):
            assert _elevation(face, p, code) > -iris + 14.0, f"{name}, {emotion}: narrowed"


@pytest.mark.parametrize("emotion", [e for e in EMOTIONS if e != "reproach"])
def test_the_symmetric_tables_move_the_mouth_symmetrically(moved, emotion):
    # an open mouth that looks lopsided in three-quarter view must be the view, not the
    # table: every table but reproach (AU14/AU12 left, AU15 right) moves the left and
    # right mouth points as mirror images. The mesh's own left-right residue gave up to
    # 171 MNS here (marching cubes and smoothing do not give mirrored vertices) until the
    # face was meshed once and reflected, and the midline points put on the mirror plane;
    # measured 2026-12-22: 0 on the coarse and the shipped meshes of all four faces (float32
    # sums of mirrored terms). 1 MNS (0.02 mm) leaves room for rounding only: a one-sided
    # unit (AU12 B: 150+) fails.
    pairs = (("2.4", "2.5"), ("8.3", "8.4"), ("2.6", "2.7"), ("2.8", "2.9"), ("8.5", "8.6"))
    for left, right in pairs + (("8.7", "8.8"),):
        for axis, sign in ((X, -1.0), (Y, 1.0)):
            a, b = moved(emotion, left, axis, "MNS"), moved(emotion, right, axis, "MNS")
            assert abs(a - sign * b) < 1.0, (left, axis, a, b)


def _bunch(face, emotion: str, side: float) -> float:
    """How much further forward (cm) the skin 8 mm out from the nasolabial line moves than
    the skin 5 mm inside it, 1 cm above the mouth line, at C = 1."""
    from experiment.face.rig import nasolabial_line

    lm = face.mesh.landmarks
    e = (face.blend_positions(c_of(**{emotion: 1.0})) - face.mesh.positions)[face.mesh.part("head")]
    y = lm.mouth_y + 1.0
    fold = float(nasolabial_line(np.array(y), lm.nose_tip[1], lm.mouth_y, lm.mouth_half_width))

    def forward(x: float) -> float:
        return float(e[front_index(face.mesh, side * x, y), 2])

    return forward(fold + 0.8) - forward(fold - 0.5)


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_a_smile_bunches_the_cheek_against_the_nasolabial_fold(coarse_face, side):
    # measured on the coarse default face (2026-12-22): joy 0.33 cm, satisfaction 0.33,
    # relief 0.35, admiration 0.23; -0.10 before (the corner raise moved the skin up only,
    # and a smile showed no nasolabial furrow); corners pulled down (distress) bunch none
    assert _bunch(coarse_face, "joy", side) > 0.22
    assert _bunch(coarse_face, "admiration", side) > 0.15
    assert abs(_bunch(coarse_face, "distress", side)) < 0.01


def test_the_skin_under_a_raised_lower_lid_rises_with_it(coarse_face):
    """AU7 (anger) and AU6 (joy) raise the lower lid, and the skin 3.5 mm under its margin
    rises with it (``rig.LOWER_SKIN_FOLLOW``): the lid's shell no longer comes out from
    under a fixed skin as a round pouch, which a naive viewer saw as swollen bags under
    angry eyes. Measured on the coarse default face (2026-12-22), the margin 3.3 rising
    0.56 cm (anger) and 0.46 cm (joy): the skin under it 0.33 and 0.36 cm (0.01 and 0.10
    before, the cheek lift alone)."""
    f = coarse_face
    head = f.mesh.part("head")
    rest = f.mesh.positions[head]
    margin = f.mesh.positions[f.rig.fp_index["3.3"]]
    below = np.argmin(np.linalg.norm(rest - (margin + [0.0, -0.35, 0.2]), axis=1))
    for emotion in ("anger", "joy"):
        e = f.blend_positions(c_of(**{emotion: 1.0})) - f.mesh.positions
        lid = e[f.rig.fp_index["3.3"], 1]
        assert e[head][below, 1] > 0.45 * lid, emotion
