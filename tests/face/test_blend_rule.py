"""The display rule (experiment/face/blend.py): saturate by default, linear on request."""

from __future__ import annotations

import numpy as np
import pytest
from face_helpers import c_of

from experiment.face.blend import HEADROOM, KNEE, build_blender, region_of, soft_limit
from experiment.face.expressions import load_tables
from experiment.model.pad import EMOTIONS


@pytest.fixture(scope="module")
def tables():
    return load_tables()


def test_soft_limit_is_the_identity_to_the_knee_then_stays_below_one():
    x = np.array([0.0, 0.3, KNEE, -KNEE, 1.0, 2.0, 50.0, -50.0])
    y = soft_limit(x)
    np.testing.assert_allclose(y[:4], x[:4], atol=1e-12)
    # above the knee it rises towards 1 and never passes it (1.0 in float64 for huge x)
    assert np.all(np.abs(y[4:]) <= 1.0) and np.all(np.abs(y[4:]) > KNEE)
    assert np.all(np.diff(y[4:7]) > 0)
    # continuous slope at the knee: the tanh branch starts with slope 1
    eps = 1e-6
    assert (soft_limit(np.array([KNEE + eps]))[0] - KNEE) / eps == pytest.approx(1.0, abs=1e-4)


def test_regions():
    assert [region_of(f) for f in (31, 38, 19, 26, 3, 41, 59, 64)] == [
        "upper",
        "upper",
        "eyes",
        "eyes",
        "lower",
        "lower",
        "lower",
        "lower",
    ]


def test_the_natural_range_is_the_largest_apex_value_with_headroom(tables):
    b = build_blender(tables)
    k = b.fap_ids.index(59)  # raise_l_cornerlip_o
    top = max(t.values.get(59, 0.0) for t in tables.values())
    assert b.high[k] == pytest.approx(HEADROOM * top)


@pytest.mark.parametrize("emotion", EMOTIONS)
def test_a_single_emotion_is_shown_exactly(tables, emotion):
    b = build_blender(tables)
    for c in (0.3, 1.0):
        np.testing.assert_allclose(b.scales(c_of(**{emotion: c})), 1.0)


def test_the_joy_corner_of_high_expressivity(tables):
    # joy 1.0 + anger, relief, admiration 0.71 (the numbers): the sum of three
    # smiles leaves the lip corners' range; the rule brings the mouth back inside it
    c = c_of(joy=1.0, anger=0.71, relief=0.71, admiration=0.71)
    lin, sat = build_blender(tables, "linear"), build_blender(tables)
    k = lin.fap_ids.index(59)
    assert lin.fap_vector(c)[k] > lin.high[k]
    s = sat.scales(c)
    assert s[2] < 1.0
    shown = sat.fap_vector(c) * s[sat.region]
    assert np.all(shown <= sat.high + 1e-9) and np.all(-shown <= sat.low + 1e-9)
    np.testing.assert_allclose(lin.scales(c), 1.0)


def test_the_factors_change_continuously_with_c(tables):
    b = build_blender(tables)
    rng = np.random.default_rng(5)
    for _ in range(50):
        c = rng.uniform(0.0, 1.0, 8)
        d = rng.normal(0.0, 1.0, 8) * 1e-4
        # the rule is Lipschitz: a 1e-4 change of C moves no factor by more than 1e-2
        assert np.max(np.abs(b.scales(np.clip(c + d, 0, 1)) - b.scales(c))) < 1e-2


def test_an_unknown_rule_is_refused(tables):
    with pytest.raises(ValueError, match="blend rule must be one of saturate, linear"):
        build_blender(tables, "sum")


def test_load_face_takes_the_rule(coarse_face):
    from face_helpers import COARSE_MM

    from experiment.face import load_face

    lin = load_face("default", resolution_mm=COARSE_MM, blend="linear")
    c = c_of(joy=1.0, relief=0.71, admiration=0.71)
    assert lin.blend_rule == "linear" and coarse_face.blend_rule == "saturate"
    v0 = coarse_face.mesh.positions
    spread = np.abs(lin.blend_positions(c) - v0).max()
    held = np.abs(coarse_face.blend_positions(c) - v0).max()
    assert held < spread
    assert lin.fap_values(c) == pytest.approx(lin.linear_fap_values(c))
