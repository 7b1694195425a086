"""Readers for the simple protocol sections: display, input, trial, streams, strings."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from experiment.devices.calibration import parse_vid_pid
from experiment.files.checks import Checker, describe
from experiment.files.errors import UsageError, suggest
from experiment.files.yamlio import Key
from experiment.protocol.fields import Section, number_list
from experiment.protocol.references import check_calibration, report_once
from experiment.protocol.schema import (
    AXIS_NAMES,
    TRIAL_ENDS,
    UNITS,
    AxisMap,
    CentreGate,
    DisplaySettings,
    InputSettings,
    Monitor,
    OscSettings,
    StreamSettings,
    TrialSettings,
)
from experiment.protocol.strings import (
    KEY_STRINGS,
    PLACEHOLDERS,
    Strings,
    placeholders_in,
    string_keys,
)

_HEX_COLOUR = re.compile(r"^#[0-9a-fA-F]{6}$")
_KEY_NAME = re.compile(r"^(?!escape$)[a-z0-9_]+$")  # Escape always means "go on"
_SIMPLE_SOURCES = ("hid", "joystick", "mouse", "simulated")
#: Upper bounds so that what validates also runs (a window PsychoPy can open, a trial that
#: ends the same day, a button a HID report can carry).
MAX_WINDOW = 16384  # pixels per side (also ``padlab run --size``)
MAX_SCREEN = 15
MAX_CM = 10_000.0
MAX_TRIAL_S = 3600.0  # trial duration and min_duration, seconds
MAX_WAIT_S = 60.0  # countdown and centre-gate hold, seconds
MAX_BUTTON = 63

#: The keys of each section (the loader's and the JSON Schema's, experiment/schemas/).
DISPLAY_KEYS = (
    "fullscreen",
    "size",
    "screen",
    "background",
    "units",
    "monitor",
    "face_resolution",
    "face_mesh",
    "face_smoothing",
)
MONITOR_KEYS = ("width_cm", "distance_cm")
INPUT_KEYS = ("source", "axis_map", "calibration", "end_button", "confirm_button")
AXIS_MAP_KEYS = ("pleasure", "arousal", "dominance")
TRIAL_KEYS = ("duration", "min_duration", "end", "centre_gate", "countdown")
GATE_KEYS = ("enabled", "radius", "hold")
STREAM_KEYS = ("osc", "lsl", "external_face", "include_participant")
OSC_KEYS = ("host", "port")
SOURCE_FORMS = (
    "hid, hid:VID:PID (hexadecimal), joystick, joystick:N, mouse, scripted:FILE, simulated"
)


def read_display(ck: Checker, value: Any) -> DisplaySettings:
    s = Section.of(ck, value, ("display",), optional=DISPLAY_KEYS)
    d = DisplaySettings()
    size = d.size
    if s.has("size"):
        got = number_list(
            ck, s.data["size"], s.at("size"), length=2, low=16, high=MAX_WINDOW, integer=True
        )
        size = (int(got[0]), int(got[1])) if got else size
    mon = s.sub("monitor", optional=MONITOR_KEYS)
    return DisplaySettings(
        fullscreen=s.boolean("fullscreen", d.fullscreen),
        size=size,
        screen=s.integer("screen", d.screen, low=0, high=MAX_SCREEN),
        background=_colour(ck, s, d.background),
        units=s.choice("units", d.units, UNITS),
        monitor=Monitor(
            width_cm=mon.number("width_cm", d.monitor.width_cm, low=0, low_open=True, high=MAX_CM),
            distance_cm=mon.number(
                "distance_cm", d.monitor.distance_cm, low=0, low_open=True, high=MAX_CM
            ),
        ),
        face_resolution=_auto_or_number(s, "face_resolution", FACE_RESOLUTION_RANGE, True),
        face_mesh=_auto_or_number(s, "face_mesh", FACE_MESH_RANGE, False),
        face_smoothing=s.choice("face_smoothing", d.face_smoothing, FACE_SMOOTHINGS),
    )


#: Accepted numbers of ``display.face_resolution`` (pixels) and ``display.face_mesh`` (mm).
FACE_RESOLUTION_RANGE = (16, 4096)
FACE_MESH_RANGE = (0.8, 6.0)
#: ``display.face_smoothing``: how a face drawn at a reduced resolution is smoothed
#: before it is scaled up (none; one FXAA pass; 4x multisampling of the square).
FACE_SMOOTHINGS = ("none", "fxaa", "msaa4")
_AUTO_WORDS = ("auto", "full")


def _auto_or_number(s: Section, key: str, bounds: tuple[float, float], integer: bool) -> Any:
    """``'auto'``, ``'full'`` or a number in ``bounds`` (an integer when ``integer``)."""
    if not s.has(key):
        return "auto"
    value = s.data[key]
    low, high = bounds
    kind = f"an integer in [{low}, {high}]" if integer else f"a number in [{low}, {high}]"
    if isinstance(value, str):
        if value in _AUTO_WORDS:
            return value
        s.error(
            key,
            f"expected 'auto', 'full' or {kind}, found {describe(value)}"
            f"{suggest(value, _AUTO_WORDS)}",
        )
        return "auto"
    got = s.ck.number(value, s.at(key), integer=integer, low=low, high=high)
    if got is None:
        return "auto"
    return int(got) if integer else float(got)


def _colour(ck: Checker, s: Section, default: tuple[float, float, float]):
    """PsychoPy rgb: three numbers in [-1, 1], or ``'#rrggbb'``."""
    if not s.has("background"):
        return default
    value = s.data["background"]
    if isinstance(value, str):
        if _HEX_COLOUR.match(value):
            return tuple(round(int(value[i : i + 2], 16) / 255 * 2 - 1, 6) for i in (1, 3, 5))
        s.error(
            "background", f"expected '#rrggbb' or [r, g, b] in [-1, 1], found {describe(value)}"
        )
        return default
    got = number_list(ck, value, s.at("background"), length=3, low=-1, high=1)
    return tuple(got) if got else default


def read_input(ck: Checker, value: Any, base: Path) -> InputSettings:
    s = Section.of(ck, value, ("input",), optional=INPUT_KEYS)
    d = InputSettings()
    calibration = None
    if s.text("calibration", None) is not None:
        calibration = check_calibration(ck, s.data["calibration"], s.at("calibration"), base)
    return InputSettings(
        source=_source(ck, s, base, d.source),
        axis_map=_axis_map(ck, s),
        calibration=calibration,
        end_button=s.integer("end_button", d.end_button, low=0, high=MAX_BUTTON),
        confirm_button=s.integer("confirm_button", d.confirm_button, low=0, high=MAX_BUTTON),
    )


def _source(ck: Checker, s: Section, base: Path, default: str) -> str:
    """An input spec as ``experiment.devices.open_source`` takes it (scripted paths resolved)."""
    value = s.string("source", default)
    kind, sep, arg = value.partition(":")
    if value in _SIMPLE_SOURCES or (kind == "joystick" and arg.isdigit()):
        return value
    if kind == "hid" and sep:
        try:
            parse_vid_pid(arg)
        except UsageError as exc:
            s.error("source", f"hid:VID:PID: {exc}")
        return value
    if kind == "scripted" and arg:
        path = Path(arg).expanduser()
        path = (path if path.is_absolute() else base / path).resolve()
        if not path.is_file():
            s.error("source", f"the scripted input file {path} does not exist")
        else:
            report_once(
                ck,
                s.at("source"),
                path,
                {},
                "scripted input",
                "experiment.devices.scripted",
                "load_trajectory",
            )
        return f"scripted:{path}"
    s.error(
        "source",
        f"expected one of {SOURCE_FORMS}; found {describe(value)}"
        f"{suggest(kind, (*_SIMPLE_SOURCES, 'scripted'))}",
    )
    return default


def _axis_map(ck: Checker, s: Section) -> AxisMap:
    m = s.sub("axis_map", optional=AXIS_MAP_KEYS)
    d = AxisMap()
    out = {axis: m.choice(axis, getattr(d, axis), AXIS_NAMES) for axis in d.to_dict()}
    used: dict[str, str] = {}
    for pad_axis, stick in out.items():
        bare = stick.lstrip("-")
        if bare in used:
            m.error(
                pad_axis,
                f"stick axis {bare} already drives {used[bare]}; "
                "each of x, y, z must drive exactly one PAD axis",
            )
            return d
        used[bare] = pad_axis
    return AxisMap(**out)


def read_trial(ck: Checker, value: Any) -> TrialSettings:
    s = Section.of(ck, value, ("trial",), optional=TRIAL_KEYS)
    d = TrialSettings()
    end = s.choice("end", d.end, TRIAL_ENDS)
    duration: float | None = d.duration
    if end == "button":
        duration = None
        if s.has("duration"):
            s.error(
                "duration",
                "has no effect with end: button (no time limit); "
                "use end: either for a button with a time limit",
            )
    else:
        duration = s.number("duration", d.duration, low=0, low_open=True, high=MAX_TRIAL_S)
    min_duration = s.number("min_duration", d.min_duration, low=0, high=MAX_TRIAL_S)
    if duration is not None and min_duration > duration:
        s.error(
            "min_duration", f"expected at most duration ({duration:g} s), found {min_duration:g}"
        )
    if end == "time" and min_duration > 0:
        s.error(
            "min_duration",
            "has no effect with end: time (the button cannot end "
            "the trial); use end: either or end: button",
        )
    return TrialSettings(
        duration=duration,
        min_duration=min_duration,
        end=end,
        centre_gate=_centre_gate(ck, s),
        countdown=s.number("countdown", d.countdown, low=0, high=MAX_WAIT_S),
    )


def _centre_gate(ck: Checker, s: Section) -> CentreGate:
    d = CentreGate()
    value = s.data.get("centre_gate")
    if isinstance(value, bool):
        return CentreGate(enabled=value)
    g = s.sub("centre_gate", optional=GATE_KEYS)
    return CentreGate(
        enabled=g.boolean("enabled", d.enabled),
        radius=g.number("radius", d.radius, low=0, high=1, low_open=True),
        hold=g.number("hold", d.hold, low=0, high=MAX_WAIT_S),
    )


def read_streams(ck: Checker, value: Any) -> StreamSettings:
    s = Section.of(ck, value, ("streams",), optional=STREAM_KEYS)
    osc = None
    if s.data.get("osc") not in (None, False):
        o = s.sub("osc", optional=OSC_KEYS)
        d = OscSettings()
        osc = OscSettings(
            host=o.string("host", d.host), port=o.integer("port", d.port, low=1, high=65535)
        )
    external = s.boolean("external_face", False)
    if external and osc is None:
        s.error("external_face", "needs streams.osc (the external face is driven over OSC)")
    return StreamSettings(
        osc=osc,
        lsl=s.boolean("lsl", False),
        external_face=external,
        include_participant=s.boolean("include_participant", False),
    )


def read_strings(ck: Checker, value: Any) -> Strings:
    keys = string_keys()
    s = Section.of(ck, value, ("strings",), optional=keys)
    out = {}
    for key in keys:
        if key in s.data:
            out[key] = check_placeholders(ck, s.data[key], s.at(key), PLACEHOLDERS.get(key))
    for key in KEY_STRINGS:
        if out.get(key) is not None and not _KEY_NAME.match(str(out[key])):
            s.error(
                key,
                f"expected a key name like y, o or return (lower case), found {describe(out[key])}",
            )
            out[key] = None
    strings = Strings(**{k: v for k, v in out.items() if v is not None})
    if strings.escape_yes == strings.escape_no:
        s.error("escape_no", f"expected another key than escape_yes ('{strings.escape_yes}')")
    return strings


def check_placeholders(ck: Checker, value: Any, path: Key, allowed: frozenset | None) -> str | None:
    """A string whose ``{names}`` are all in ``allowed`` (none when ``allowed`` is None)."""
    text = ck.string(value, path, nonempty=False)
    if text is None:
        return None
    allowed = allowed or frozenset()
    try:
        used = placeholders_in(text)
    except ValueError as exc:
        ck.error(path, f"malformed placeholder ({exc}); write {{{{ and }}}} for literal braces")
        return None
    for name in sorted(used - allowed):
        hint = (
            f"allowed: {', '.join('{' + a + '}' for a in sorted(allowed))}"
            if allowed
            else "this text takes no placeholders (write {{ and }} for literal braces)"
        )
        ck.error(path, f"unknown placeholder {{{name}}}{suggest(name, allowed)}; {hint}")
    return text
