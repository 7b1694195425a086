"""The scriptable designer: drags, rates, groups, undo/redo, live C, comparison, saving."""

from __future__ import annotations

import numpy as np
import pytest

from experiment.designer.rates import apex_time
from experiment.designer.session import Designer
from experiment.model.pad import EMOTIONS
from experiment.model.profiles import load_profile

JOY = EMOTIONS.index("joy")
JOY_CORNER = (1.0, 1.0, 1.0)


@pytest.fixture()
def designer() -> Designer:
    return Designer.open("neutral")


def settle(d: Designer, m=JOY_CORNER, frames: int = 120) -> np.ndarray:
    for _ in range(frames):
        r = d.step(m, 1 / 60)
    return r.c


def test_a_drag_changes_the_curve_and_the_live_c(designer):
    assert settle(designer)[JOY] == 1.0  # linear curve: B(1) = 1
    designer.drag_point("joy", 1, 1.0, 0.4)  # the end point: apex at 40 %
    assert designer.points("joy") == ((0.0, 0.0), (1.0, 0.4))
    # C falls towards 0.4 at dec = 0.3 (0.03 per frame at 60 Hz): exactly 0.4 after 20 frames
    assert settle(designer, frames=30)[JOY] == pytest.approx(0.4, abs=1e-12)


def test_live_c_carries_over_when_the_profile_changes(designer):
    c = settle(designer, frames=10)  # joy rising: 10 frames x 0.03 = 0.3
    assert c[JOY] == pytest.approx(0.3, abs=1e-12)
    designer.set_rate("joy", "inc", 0.6)
    assert designer.rig.c()[JOY] == pytest.approx(0.3, abs=1e-12)
    # the next frame rises by inc / 10 = 0.06 (docs/profiles.md)
    assert designer.step(JOY_CORNER, 1 / 60).c[JOY] == pytest.approx(0.36, abs=1e-12)


def test_one_drag_is_one_undo_step(designer):
    designer.insert_point("joy", 0.5)
    designer.begin_drag("joy", 1)
    for x, y in ((0.4, 0.6), (0.3, 0.8), (0.2, 0.9)):
        designer.drag_to(x, y)
    designer.end_drag()
    assert designer.points("joy")[1] == (0.2, 0.9)
    assert designer.undo() is True
    assert designer.points("joy") == ((0.0, 0.0), (0.5, 0.5), (1.0, 1.0))
    assert designer.undo() is True
    assert designer.points("joy") == ((0.0, 0.0), (1.0, 1.0))
    assert designer.undo() is False
    assert designer.redo() and designer.redo()
    assert designer.points("joy")[1] == (0.2, 0.9)


def test_slider_moves_merge_until_released(designer):
    for v in (0.4, 0.5, 0.61234):
        designer.set_rate("anger", "dec", v)
    designer.history.close()
    designer.set_rate("anger", "dec", 0.2)
    assert designer.rate("anger", "dec") == 0.2
    designer.undo()
    assert designer.rate("anger", "dec") == 0.6123  # rates keep 4 decimals
    designer.undo()
    assert designer.rate("anger", "dec") == 0.3


def test_rates_are_clamped_to_the_format_range(designer):
    assert designer.set_rate("joy", "inc", 0.0) == 0.005
    assert designer.set_rate("joy", "inc", 7.0) == 1.0


def test_apex_times_in_seconds_and_frames():
    # docs/profiles.md: inc 0.3 -> 10 / 0.3 = 33.3 frames at 60 Hz = 0.556 s
    t = apex_time(0.3, fps=144)
    assert t.seconds == pytest.approx(10 / 0.3 / 60)
    assert t.frames == pytest.approx(10 / 0.3 / 60 * 144)
    assert t.label() == "0.300: 0.56 s = 80 frames at 144 Hz"


def test_step_response_follows_the_rates(designer):
    t, c, hold = designer.step_response("joy")
    # inc 0.3: 0.03 per frame, at the apex after 34 frames (33.3 rounded up)
    assert np.argmax(c >= 1.0) == 33
    designer.set_rate("joy", "inc", 0.6)
    t, c, hold = designer.step_response("joy")
    assert np.argmax(c >= 1.0) == 16  # 10 / 0.6 = 16.7 frames -> frame index 16


def test_copy_to_group_is_undoable(designer):
    designer.set_rate("joy", "inc", 0.9)
    designer.copy_to_group("joy", "positive")
    assert [designer.rate(e, "inc") for e in EMOTIONS[4:]] == [0.9] * 4
    designer.undo()
    assert [designer.rate(e, "inc") for e in EMOTIONS[4:]] == [0.9, 0.3, 0.3, 0.3]


def test_compare_runs_two_profiles_on_the_same_input(designer):
    designer.compare("slow")
    settle(designer, frames=10)
    a, b = designer.rig.c(0), designer.rig.c(1)
    # neutral rises 0.03 per frame, slow 0.003 (inc 0.03): 10 frames
    assert (a[JOY], b[JOY]) == (pytest.approx(0.3), pytest.approx(0.03))
    designer.compare(None)
    assert designer.compare_profile is None


def test_save_writes_a_valid_profile_that_loads_equal(designer, tmp_path):
    designer.drag_point("joy", 1, 1.0, 0.5)
    designer.set_rate("fear", "dec", 0.05)
    path = designer.save(tmp_path / "designed.yaml")
    loaded = load_profile(path)
    assert loaded.name == "designed"
    assert loaded.emotions == designer.profile.emotions


def test_listeners_hear_changes(designer):
    heard: list[str] = []
    designer.listeners.append(heard.append)
    designer.set_rate("joy", "inc", 0.5)
    designer.undo()
    designer.set_fap("joy", 12, 200)
    assert heard == ["profile", "profile", "expression", "history", "expression"]
