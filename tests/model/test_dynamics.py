"""The attack/decay rule: per-frame equality at 60 Hz, no overshoot, rate independence."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from experiment.model.curves import BezierCurve
from experiment.model.dynamics import approach
from experiment.model.pad import EMOTIONS, load_corners
from experiment.model.profiles import EmotionProfile, Profile, load_profile
from experiment.model.step import ExpressiveModel
from experiment.offline.gestures import Sweep

CORNERS = load_corners()
rate = st.floats(0.001, 1.0)


def make_profile(incs, decs, curve=None):
    curve = curve or BezierCurve()
    emotions = {
        e: EmotionProfile(i, d, curve) for e, i, d in zip(EMOTIONS, incs, decs, strict=True)
    }
    return Profile("test", "test profile", emotions)


def paper_rule(c, target, inc, dec):
    """The paper's per-frame rule, literally: C += clamp(T - C, -dec/10, +inc/10)."""
    return c + np.minimum(np.maximum(target - c, -dec / 10), inc / 10)


@settings(max_examples=25, deadline=None)
@given(
    st.lists(rate, min_size=8, max_size=8),
    st.lists(rate, min_size=8, max_size=8),
    st.integers(0, 2**32 - 1),
)
def test_equals_per_frame_rule_at_60hz(incs, decs, seed):
    rng = np.random.default_rng(seed)
    model = ExpressiveModel(make_profile(incs, decs, BezierCurve(((0, 0), (0.3, 0.8), (1, 1)))))
    inc, dec = np.array(incs), np.array(decs)
    c_prev = np.zeros(8)
    m = np.zeros(3)
    for _ in range(1500):
        m = np.clip(m + rng.normal(0, 0.08, 3), -1, 1)
        r = model.step(m, 1 / 60)
        c_ref = paper_rule(c_prev, r.target, inc, dec)
        limited = (r.target - c_prev > inc / 10) | (c_prev - r.target > dec / 10)
        # Where the rate limit acts, the two rules are the same arithmetic: bit-identical.
        assert np.array_equal(r.c[limited], c_ref[limited])
        # On the frame C arrives, PADlab sets C = T exactly; the literal rule computes
        # C + (T - C), which can land one ulp (<= 2**-53 below 1) away from T.
        assert np.array_equal(r.c[~limited], r.target[~limited])
        assert np.max(np.abs(r.c - c_ref)) <= 2.0**-52
        c_prev = r.c


@given(rate, rate, st.floats(0, 1), st.floats(0, 1), st.floats(1e-4, 0.5))
def test_never_overshoots(inc, dec, c0, target, dt):
    # the numba kernel the model's step calls, at any frame interval
    c1 = approach(c0, target, inc, dec, dt)
    assert min(c0, target) <= c1 <= max(c0, target)


#: Frame intervals of common refresh rates (30 to 240 Hz) and of a long dropped frame.
DTS = (1 / 30, 1 / 60, 1 / 75, 1 / 120, 1 / 144, 1 / 240, 0.1)


@pytest.mark.parametrize("dt", DTS)
def test_approach_step_is_rate_over_ten_per_sixtieth_of_a_second(dt):
    # docs/profiles.md: the limit is inc/10 * (dt * 60) rising, dec/10 * (dt * 60) falling
    inc, dec = 0.3, 0.2
    assert approach(0.0, 1.0, inc, dec, dt) == pytest.approx(inc / 10 * dt * 60, rel=1e-15)
    assert approach(1.0, 0.0, inc, dec, dt) == pytest.approx(1 - dec / 10 * dt * 60, rel=1e-15)
    # within reach: exactly the target
    near = inc / 10 * dt * 60 / 2
    assert approach(0.5, 0.5 + near, inc, dec, dt) == 0.5 + near


@pytest.mark.parametrize("dt", DTS)
def test_the_model_rises_at_the_same_speed_in_seconds_at_any_dt(dt):
    # inc = 0.5, linear curve, the stick at joy: C rises 0.05 per 1/60 s, i.e. 3.0 per second,
    # and reaches 1 after 1/3 s whatever the frame interval
    model = ExpressiveModel(make_profile([0.5] * 8, [0.5] * 8))
    joy = CORNERS.vectors[EMOTIONS.index("joy")]
    k = EMOTIONS.index("joy")
    for step in range(1, int(0.5 / dt) + 1):
        c = model.step(joy, dt).c[k]
        assert c == pytest.approx(min(1.0, 3.0 * dt * step), rel=1e-12, abs=1e-12)


def test_inc_half_rises_by_exactly_a_twentieth():
    # inc = 0.5 -> step limit 0.5 / 10 = 0.05 per 60 Hz frame, linear curve, target 1 at joy.
    profile = make_profile([0.5] * 8, [0.5] * 8)
    model = ExpressiveModel(profile)
    joy = CORNERS.vectors[EMOTIONS.index("joy")]
    values = [model.step(joy, 1 / 60).c[EMOTIONS.index("joy")] for _ in range(30)]
    diffs = np.diff([0.0, *values])
    assert np.allclose(diffs[:20], 0.05, rtol=0, atol=1e-15)  # 20 frames x 0.05 = 1
    assert values[19] == 1.0 and values[29] == 1.0  # then holds the target


def run(profile, gesture, duration, hz):
    """Frame k ends at (k+1)/hz with the stick read just before it (as in a session)."""
    model = ExpressiveModel(profile)
    n = int(round(duration * hz))
    return np.array([model.step(gesture((k + 1) / hz), 1 / hz).c for k in range(n)])


def push_hold_release(t):
    """Smoothly (sin^2 over 0.5 s) out to the joy corner, held to 3 s, back over 0.5 s."""
    joy = CORNERS.vectors[EMOTIONS.index("joy")]
    if t < 0.5:
        return joy * np.sin(np.pi * t) ** 2
    if t < 3.0:
        return joy
    return joy * np.cos(np.pi * min(t - 3.0, 0.5)) ** 2


ALL = ["neutral", "fast", "slow", "low_expressivity", "high_expressivity", "negative", "positive"]
# The sweep changes direction every 0.5 s. Each time C turns or catches its target,
# the 60 Hz run can be off by up to one step (it turns only on its own frames); for
# a profile that never catches up (slow), these offsets add up over many turns, so
# the sweep is used for the profiles that track their target between turns.
CASES = [(n, "hold") for n in ALL] + [
    (n, "sweep") for n in ["neutral", "fast", "high_expressivity", "negative"]
]


@pytest.mark.parametrize("name, gesture", CASES)
def test_frame_rate_independence(name, gesture):
    profile = load_profile(name)
    g = push_hold_release if gesture == "hold" else Sweep(CORNERS, 8.0)
    c60 = run(profile, g, 8.0, 60)
    c120 = run(profile, g, 8.0, 120)
    # Frame k at 60 Hz and frame 2k+1 at 120 Hz both end at t = (k+1)/60.
    shared = c120[1::2]
    one_step = max(max(s.inc, s.dec) for s in profile.ordered()) / 10
    assert np.max(np.abs(c60 - shared)) <= one_step


def test_reset_returns_to_neutral_and_no_hidden_state():
    profile = load_profile("neutral")
    a, b = ExpressiveModel(profile), ExpressiveModel(profile)
    for _ in range(10):
        a.step([1, 1, 1], 1 / 60)
    assert a.c.max() > 0
    a.reset()
    assert a.c.tolist() == [0.0] * 8
    ra, rb = a.step([0.2, -0.4, 0.9], 1 / 60), b.step([0.2, -0.4, 0.9], 1 / 60)
    assert np.array_equal(ra.c, rb.c) and np.array_equal(ra.n, rb.n)


def test_step_n_and_target_match_reference():
    from experiment.model.pad import activation

    profile = load_profile("high_expressivity")
    model = ExpressiveModel(profile)
    rng = np.random.default_rng(1)
    for m in rng.uniform(-1.2, 1.2, size=(200, 3)):
        r = model.step(m, 1 / 60)
        n_ref = activation(m, CORNERS)
        assert np.allclose(r.n, n_ref, rtol=0, atol=1e-15)
        t_ref = [profile.emotions[e].curve(n) for e, n in zip(EMOTIONS, n_ref, strict=True)]
        assert np.allclose(r.target, t_ref, rtol=0, atol=1e-12)


def test_step_into_equals_step():
    profile = load_profile("negative")
    a, b = ExpressiveModel(profile), ExpressiveModel(profile)
    out = np.empty((3, 8))
    for m in np.random.default_rng(2).uniform(-1, 1, size=(50, 3)):
        r = a.step(m, 0.013)
        b.step_into(m, 0.013, out)
        assert np.array_equal(out, np.vstack([r.n, r.target, r.c]))


def test_continue_from_takes_over_the_face_and_then_follows_the_new_profile():
    """A profile swapped live (padlab design) starts from the C the old one showed."""
    slow, fast = load_profile("slow"), load_profile("fast")
    m = load_corners().vectors[EMOTIONS.index("joy")]
    old = ExpressiveModel(slow)
    for _ in range(30):
        shown = old.step(m, 1 / 60).c
    new = ExpressiveModel(fast)
    new.continue_from(old)
    assert np.array_equal(new.c, shown)
    fresh = ExpressiveModel(fast)
    # both step with the fast profile; only the one that took over starts from `shown`
    assert not np.array_equal(new.step(m, 1 / 60).c, fresh.step(m, 1 / 60).c)
