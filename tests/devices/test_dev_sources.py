"""Scripted replay, the synthetic gesture, the pyglet joystick source and open_source."""

from __future__ import annotations

import json

import numpy as np
import pytest

from experiment.devices import Outages, open_source
from experiment.devices.pyglet_joystick import JoystickSource
from experiment.devices.scripted import ScriptedSource, load_trajectory
from experiment.devices.synthetic import (
    GestureSettings,
    SyntheticGesture,
    SyntheticSource,
    min_jerk,
)
from experiment.files.errors import InputError, UsageError


class FakeClock:
    """A session clock the test moves by hand."""

    def __init__(self, t: float = 10.0):
        self.t = t

    def __call__(self) -> float:
        return self.t


CSV = "time,x,y,z,buttons\n0,0,0,0,0\n1,1,-0.5,0.25,1\n3,-1,0.5,0,3\n"


@pytest.fixture
def csv_file(tmp_path):
    path = tmp_path / "traj.csv"
    path.write_text(CSV)
    return path


def test_scripted_replay_interpolates_on_the_session_clock(csv_file):
    clock = FakeClock(10.0)
    source = open_source(f"scripted:{csv_file}", clock=clock)
    source.start()  # file time 0 = session time 10
    expected = {  # linear between rows; buttons hold the previous row's value
        10.0: (0.0, 0.0, 0.0, 0),
        10.5: (0.5, -0.25, 0.125, 0),
        11.0: (1.0, -0.5, 0.25, 1),
        12.0: (0.0, 0.0, 0.125, 1),
        13.0: (-1.0, 0.5, 0.0, 3),
        20.0: (-1.0, 0.5, 0.0, 3),
    }
    for t, (x, y, z, b) in expected.items():
        clock.t = t
        s = source.latest()
        assert (s.time, s.x, s.y, s.z, s.buttons, s.connected) == (t, x, y, z, b, True)
    d = json.loads(json.dumps(source.describe()))
    assert (d["kind"], d["rows"], d["duration_s"]) == ("scripted", 3, 3.0)


def test_scripted_without_buttons_column(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text("time,x,y,z\n0,0.5,0,0\n")
    tr = load_trajectory(path)
    assert tr.at(5.0)[1] == 0 and tr.xyz.tolist() == [[0.5, 0.0, 0.0]]


@pytest.mark.parametrize(
    ("text", "problem"),
    [
        ("t,x,y,z\n0,0,0,0\n", ":1:1: expected columns time,x,y,z[,buttons]; missing time"),
        ("time,x,y,z\n0,0,0,0\n1,2,0,0\n", ":3:3: x: expected a number in [-1, 1], found '2'"),
        ("time,x,y,z\n0,0,0,0\n0,0,0,0\n", ":3:1: time: expected a time after 0.0, found 0.0"),
        (
            "time,x,y,z,buttons\n0,0,0,0,-1\n",
            ":2:9: buttons: expected a non-negative integer, found '-1'",
        ),
        ("time,x,y,z\n0,0,zz\n", ":2:5: y: expected a number in [-1, 1], found 'zz'"),
        ("", ":1:1: the file is empty"),
    ],
)
def test_scripted_file_problems(tmp_path, text, problem):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(InputError) as err:
        load_trajectory(path)
    assert problem in str(err.value.problems[0])
    assert str(err.value.problems[0]).startswith(str(path))


def test_outage_window_disconnects_and_holds_the_last_sample(csv_file):
    clock = FakeClock(0.0)
    source = ScriptedSource(
        load_trajectory(csv_file), clock=clock, outages=Outages.between((1.0, 2.0))
    )
    source.start()
    clock.t = 0.5
    before = source.latest()
    clock.t = 1.5
    lost = source.latest()
    assert (lost.connected, lost.time, lost.x) == (False, 0.5, before.x)
    clock.t = 2.0
    assert source.latest().connected and source.latest().x == 0.0  # midway 1..3


def test_set_connected_hook_with_centre_policy():
    clock = FakeClock(0.0)
    source = open_source("simulated", clock=clock, seed=1, loss="centre")
    source.start()
    clock.t = 3.0
    source.set_connected(False)
    s = source.latest()
    assert (s.connected, s.x, s.y, s.z, s.time) == (False, 0.0, 0.0, 0.0, 3.0)
    source.set_connected(True)
    assert source.latest().connected


def test_min_jerk_profile():
    # s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5: s(0.5) = 1.25 - 0.9375 + 0.1875 = 0.5
    assert (min_jerk(0.0), min_jerk(0.5), min_jerk(1.0), min_jerk(2.0)) == (0.0, 0.5, 1.0, 1.0)


def test_synthetic_gesture_is_deterministic_for_a_seed_however_queried():
    a, b = SyntheticGesture(7), SyntheticGesture(7)
    ts = np.linspace(0, 60, 601)
    forward = np.array([a(t) for t in ts])
    backward = np.array([b(t) for t in ts[::-1]])[::-1]  # b builds its plan from the end
    assert np.array_equal(forward, backward)
    assert not np.array_equal(forward, np.array([SyntheticGesture(8)(t) for t in ts]))


def test_synthetic_gesture_is_varied_and_stays_in_the_cube():
    g = SyntheticGesture(3, GestureSettings(noise=0.0))
    ts = np.arange(0, 300, 0.05)
    xyz = np.array([g(t) for t in ts])
    assert xyz.min() >= -1.0 and xyz.max() <= 1.0
    # movements are continuous (minimum jerk): no jumps between 50 ms samples
    assert np.abs(np.diff(xyz, axis=0)).max() < 0.2
    # it visits all eight octants, at large (> 0.6) and small (< 0.45) amplitude
    far = np.abs(xyz).min(axis=1) > 0.05
    octants = {tuple(np.sign(p).astype(int)) for p in xyz[far]}
    assert len(octants) == 8
    peak = np.abs(xyz).max(axis=1)
    assert (peak > 0.6).mean() > 0.1 and ((peak > 0.1) & (peak < 0.45)).mean() > 0.05
    # returns to the centre and holds (still for >= 0.3 s) happen repeatedly
    plan = g.plan(300)
    holds = [s for s in plan if np.array_equal(s[2], s[3]) and s[1] - s[0] >= 0.3]
    returns = [s for s in plan if not np.array_equal(s[2], s[3]) and not s[3].any()]
    assert len(holds) > 20 and len(returns) > 10


def test_synthetic_noise_is_small():
    quiet, noisy = SyntheticGesture(5, GestureSettings(noise=0.0)), SyntheticGesture(5)
    diff = max(np.abs(quiet(t) - noisy(t)).max() for t in np.arange(0, 20, 0.1))
    assert 0.0 < diff <= 0.01  # three sinusoids of amplitude noise/3 each


def test_synthetic_gesture_scalar_path_equals_the_array_formula():
    # the frame loop's xyz() uses math on floats; it must give exactly what the array
    # formula (the gesture's definition, as written before issue #11's frame-CPU work) gives
    g = SyntheticGesture(11)
    ts = np.arange(0, 90, 1 / 60)
    g.plan(90)
    starts = np.array([seg[0] for seg in g._segments])
    for t in ts:
        t0, t1, p0, p1 = g._segments[int(np.searchsorted(starts, t, side="right")) - 1]
        pos = p0 + (p1 - p0) * min_jerk((t - t0) / (t1 - t0))
        tremor = np.sin(g._freq * t + g._phase).sum(axis=1) * (g.settings.noise / 3)
        expected = np.clip(pos + tremor, -1.0, 1.0).tolist()
        assert list(g.xyz(t)) == expected == g(t).tolist()
        assert all(type(v) is float for v in g.xyz(t))


def test_synthetic_source_evaluates_on_the_clock_without_threads():
    clock = FakeClock(100.0)
    source = SyntheticSource(SyntheticGesture(2), clock=clock)
    source.start()
    clock.t = 104.25
    s = source.latest()
    assert (s.time, s.connected) == (104.25, True)
    assert [s.x, s.y, s.z] == SyntheticGesture(2)(4.25).tolist()


class FakePygletJoystick:
    """What pyglet.input.Joystick offers: axes in [-1, 1], buttons, open/close."""

    def __init__(self):
        self.x, self.y, self.z, self.rx, self.ry, self.rz = 0.5, -1.0, 0.0, 0.0, 0.0, -0.5
        self.buttons = [True, False, True]
        self.opened = 0

    def open(self, window=None):
        self.opened += 1

    def close(self):
        self.opened -= 1


def test_pyglet_joystick_source_reads_cached_values():
    joy = FakePygletJoystick()
    source = JoystickSource(joy, clock=FakeClock(2.0))
    with source:
        s = source.latest()
        assert joy.opened == 1
    assert joy.opened == 0
    # dead zone 0.05 rescales: 0.5 -> (0.5 - 0.05) / 0.95; pyglet y -1 = pushed forward = +1
    assert (s.time, s.x, s.y, s.z, s.buttons) == (
        2.0,
        pytest.approx(0.45 / 0.95),
        1.0,
        pytest.approx(-0.45 / 0.95),
        0b101,
    )
    assert source.describe()["kind"] == "joystick"


def test_pyglet_enumeration_is_guarded():
    # no /dev/input and no display here: an empty list, not FileNotFoundError
    from experiment.devices.pyglet_joystick import pyglet_joysticks

    sticks = pyglet_joysticks()
    if sticks:
        pytest.skip("a joystick is attached")
    with pytest.raises(UsageError, match=r"no joystick found by PsychoPy/pyglet"):
        open_source("joystick", clock=FakeClock())


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("mous", r"unknown input 'mous' \(did you mean 'mouse'\?\); expected one of hid, "),
        ("simulatd", r"did you mean 'simulated'"),
        ("scripted", r"expected scripted:FILE.csv"),
        ("mouse", r"the mouse source needs a PsychoPy window"),
        ("joystick:x", r"expected joystick:N with N a number"),
    ],
)
def test_open_source_usage_errors(spec, message):
    with pytest.raises(UsageError, match=message):
        open_source(spec, clock=FakeClock())


def test_scripted_missing_file_is_an_input_error(tmp_path):
    with pytest.raises(InputError, match=r"nope.csv:0:0: cannot read the file"):
        open_source(f"scripted:{tmp_path / 'nope.csv'}", clock=FakeClock())
