"""Benchmark: CPU time per frame of a simulated session in a real PsychoPy window.

One trial of SECONDS (default 60) s with the simulated participant, real time,
in a window (a virtual display is started when there is none). Every part of
the frame loop is timed with perf_counter around the collaborator call:

- input read: ``source.latest()``
- model step: ``model.step_into()``
- log write: the data log's ``frame()`` (journal record with os.write)
- draw: ``renderer.draw(c)`` (uniform upload + draw submission)
- keys poll and hint text: ``keys.poll()`` and the hint line under the agent
- CPU per frame: from the return of one flip to the call of the next (all of
  the above plus the hint text and the loop itself; the GPU/vsync wait and the
  software pacing sleep are inside flip and excluded)
- thread CPU per frame: the main thread's ``time.thread_time`` over a whole
  frame, ``win.flip`` included, the clock's spinning waits excluded (the
  figure the goal of issue #11 is about)
- flip thread CPU and draw thread CPU: the main thread's CPU inside ``win.flip``
  (pacing sleep excluded) and inside ``renderer.draw``: on software OpenGL the
  GL driver's share; "PADlab's own CPU per frame" is the thread CPU per frame
  minus those two (PADlab's and PsychoPy's Python work outside the driver)

The demo protocol is run with agent life off unless ``--life`` (the demo's own
life: blinks, gaze, breathing); ``--renderer none`` draws no agent at all.
``--face-resolution N`` sets ``display.face_resolution`` (the offscreen
square's side on software OpenGL). "Late frames" are the gaps between flips
(frames.csv) longer than 1.5 refresh periods. ``--face-smoothing none|fxaa|msaa4``
sets ``display.face_smoothing`` (the scaled face's edge-smoothing pass or multisampling).

and the input-to-flip latency (flip time - sample time, from frames.csv).
Baselines measured in the same run: a bare ``os.write`` of one record to a
file, and an empty Python call, so the logging figure can be read as a ratio.

``--input scripted:FILE.csv`` replaces the simulated gesture by a scripted
stick (a held position: the face stops changing once the model settles).

Usage: .venv/bin/python benchmarks/bench_session.py [--seconds S] [--size WxH]
       [--renderer auto|face|shape|none] [--input SOURCE] [--life]
       [--face-resolution N] [--face-smoothing none|fxaa|msaa4]
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


class Clocked:
    """Wraps ``method`` of ``target`` and records each call's duration (seconds)."""

    def __init__(self, target, method: str, sink: list, thread_sink: list | None = None):
        self._target, self._method, self._sink = target, method, sink
        self._thread_sink = thread_sink
        self._call = getattr(target, method)
        setattr(self, method, self._timed)

    def _timed(self, *args):
        c0, t0 = time.thread_time(), time.perf_counter()
        out = self._call(*args)
        self._sink.append(time.perf_counter() - t0)
        if self._thread_sink is not None:
            self._thread_sink.append(time.thread_time() - c0)
        return out

    def __getattr__(self, name):
        return getattr(self._target, name)


class FrameTimer:
    """Wraps the display: CPU time per frame outside the waits, two ways.

    - ``CPU per frame`` (the figure of earlier runs): perf_counter from one
      flip's return to the next flip's call, minus the time spent in
      ``wait_for_frame``; ``win.flip`` itself is left out.
    - ``thread CPU per frame`` (honest): the main thread's ``time.thread_time``
      from one flip's return to the next one's return, flip included, minus the
      CPU the clock spun while waiting (the clock's ``sleep_until`` is wrapped
      and its thread time summed: the pacing and lead waits). Sleeping, vsync
      and GPU waits cost no thread time.
    """

    def __init__(self, display, sink: list, thread_sink: list, flip_sink: list):
        self._display, self._sink, self._thread_sink = display, sink, thread_sink
        self._flip_sink = flip_sink
        self._last = self._last_cpu = None
        self.period, self.refresh, self.win = display.period, display.refresh, display.win
        self.clock = display.clock
        self.active = False
        self._waited = 0.0
        self._spun = 0.0
        self.spun_total = 0.0
        sleep_until = self.clock.sleep_until

        def timed_sleep(t):
            c0 = time.thread_time()
            sleep_until(t)
            self.spun_total += time.thread_time() - c0

        self.clock.sleep_until = timed_sleep

    def wait_for_frame(self):
        t0 = time.perf_counter()
        self._display.wait_for_frame()
        self._waited += time.perf_counter() - t0

    def flip(self):
        t0 = time.perf_counter()
        if self.active and self._last is not None:
            self._sink.append(t0 - self._last - self._waited)
        c0, spun0 = time.thread_time(), self.spun_total
        out = self._display.flip()
        cpu, spun = time.thread_time(), self.spun_total
        if self.active and self._last_cpu is not None:
            self._thread_sink.append(cpu - self._last_cpu - (spun - self._spun))
            self._flip_sink.append(cpu - c0 - (spun - spun0))
        self._last, self._waited = time.perf_counter(), 0.0
        self._last_cpu, self._spun = cpu, spun
        return out

    def close(self):
        self._display.close()


def hot_loop(source, model, n: int = 20000) -> dict[str, np.ndarray]:
    """The same calls back to back (warm caches): the intrinsic cost of each part."""
    from types import SimpleNamespace

    from experiment.datalog.journal import FrameJournal
    from experiment.record import pack_frame

    out = {k: np.empty(n) for k in ("hot: input read", "hot: model step", "hot: log write")}
    m, ntc = np.zeros(3), np.zeros((3, 8))
    with tempfile.TemporaryDirectory() as tmp:
        journal = FrameJournal(Path(tmp) / "j")
        for k in range(n):
            t0 = time.perf_counter()
            s = source.latest()
            t1 = time.perf_counter()
            m[:] = (s.x, s.y, s.z)
            t2 = time.perf_counter()
            model.step_into(m, 1 / 60, ntc)
            t3 = time.perf_counter()
            rec = pack_frame(
                1, k, t0, 1 / 60, s.time, SimpleNamespace(x=s.x, y=s.y, z=s.z, buttons=0), m, ntc
            )
            t4 = time.perf_counter()
            journal.append(rec)
            t5 = time.perf_counter()
            out["hot: input read"][k] = t1 - t0
            out["hot: model step"][k] = t3 - t2
            out["hot: log write"][k] = t5 - t4
        journal.close()
    return out


def baselines(n: int = 20000) -> dict[str, np.ndarray]:
    rec = np.zeros(36)
    fd, path = tempfile.mkstemp()
    times = np.empty(n)
    for k in range(n):
        t0 = time.perf_counter()
        os.write(fd, rec)
        times[k] = time.perf_counter() - t0
    os.close(fd)
    os.unlink(path)
    empty = np.empty(n)

    def nothing(x):
        return None

    for k in range(n):
        t0 = time.perf_counter()
        nothing(rec)
        empty[k] = time.perf_counter() - t0
    return {"os.write(288 B)": times, "empty call": empty}


def build(
    seconds: float,
    size,
    data: Path,
    renderer: str,
    source: str = "simulated",
    face_resolution: str = "auto",
    life: bool = False,
    face_smoothing: str = "none",
):
    from experiment.app import wiring
    from experiment.app.options import Prepared, RunOptions
    from experiment.files.paths import protocols_dir
    from experiment.life import LIFE_OFF
    from experiment.protocol import load_protocol, make_plan
    from experiment.protocol.schema import Block, CentreGate

    proto = load_protocol(protocols_dir() / "demo.yaml")
    label = proto.blocks[0].agents[0]
    proto = replace(
        proto,
        blocks=(Block("bench", (label,)),),
        questions=(),
        life=proto.life if life else LIFE_OFF,
        display=replace(
            proto.display,
            face_resolution=_resolution(face_resolution),
            face_smoothing=face_smoothing,
        ),
        trial=replace(proto.trial, duration=seconds, centre_gate=CentreGate(False)),
    )
    plan = make_plan(proto, "bench", 1)
    answers = None  # the simulated participant (it continues the screens)
    if source != "simulated":  # scripted answers: no questions, screens go on after 0.3 s
        answers = str(data / "answers.csv")
        Path(answers).write_text("trial,question,value,rt\n")
    opts = RunOptions(
        answers=answers,
        protocol=Path("demo.yaml"),
        participant="bench",
        input=source,
        data=data,
        windowed=True,
        size=size,
        renderer=renderer,
    )
    root = data / "bench"
    return wiring.build(opts, Prepared(proto, plan, root)), proto


def _resolution(text: str) -> str | int:
    return text if text in ("auto", "full") else int(text)


class Gate:
    """An observer that switches frame timing on during the exploration only."""

    keeps_frames = False

    def __init__(self, timer):
        self.timer = timer

    def trial_started(self, trial, profile):
        self.timer.active = True

    def event(self, time, trial, kind, detail):
        if kind == "exploration_end":
            self.timer.active = False

    def __getattr__(self, name):
        return lambda *a: None


def run(
    seconds: float,
    size,
    renderer: str,
    source: str = "simulated",
    face_resolution: str = "auto",
    life: bool = False,
    face_smoothing: str = "none",
) -> dict[str, np.ndarray]:
    from experiment.session.runner import run_session

    sinks = {
        k: []
        for k in (
            "input read",
            "model step",
            "log write",
            "draw",
            "keys poll",
            "hint text",
            "CPU per frame",
            "thread CPU per frame",
            "flip thread CPU",
            "draw thread CPU",
        )
    }
    with tempfile.TemporaryDirectory() as tmp:
        built, _ = build(
            seconds, size, Path(tmp), renderer, source, face_resolution, life, face_smoothing
        )
        spec, io = built.spec, built.io
        log = spec.observers[0]
        timer = FrameTimer(
            io.display,
            sinks["CPU per frame"],
            sinks["thread CPU per frame"],
            sinks["flip thread CPU"],
        )
        models_made, base_models, base_renderers = {}, spec.models, io.renderers

        def models(name):
            if name not in models_made:
                models_made[name] = Clocked(base_models(name), "step_into", sinks["model step"])
            return models_made[name]

        renderers = {}

        def renderer(face):
            if face not in renderers:
                renderers[face] = Clocked(
                    base_renderers(face), "draw", sinks["draw"], sinks["draw thread CPU"]
                )
            return renderers[face]

        observers = (Clocked(log, "frame", sinks["log write"]), *spec.observers[1:], Gate(timer))
        spec = replace(spec, models=models, observers=observers)
        io = replace(
            io,
            display=timer,
            renderers=renderer,
            source=Clocked(io.source, "latest", sinks["input read"]),
            keys=Clocked(io.keys, "poll", sinks["keys poll"]),
            screen=Clocked(io.screen, "exploration", sinks["hint text"]),
        )
        kind = type(built.io.renderers(proto_face(spec))).__name__
        try:
            assert run_session(spec, io) == "complete"
            from experiment.devices.synthetic import SyntheticGesture, SyntheticSource

            gesture_source = SyntheticSource(SyntheticGesture(1), clock=time.perf_counter)
            gesture_source.start()
            hot = hot_loop(gesture_source, base_models(spec.plan.trials[0].profile))
        finally:
            io.source.stop()
            built.io.display.close()
            log.close()
        import pandas as pd

        frames = pd.read_csv(built.root / "frames.csv")
        latency = (frames["time"] - frames["input_time"]).to_numpy()
        n_frames, span = len(frames), frames["time"].iloc[-1] - frames["time"].iloc[0]
    out = {k: np.array(v) for k, v in sinks.items()}
    n = min(len(out["thread CPU per frame"]), len(out["draw thread CPU"]))
    out["PADlab's own CPU/frame"] = (
        out["thread CPU per frame"][-n:] - out["flip thread CPU"][-n:] - out["draw thread CPU"][-n:]
    )
    out["input-to-flip latency"] = latency
    out["_in_place"] = getattr(log.journal, "in_place", None)
    out.update(hot)
    gaps = np.diff(frames["time"].to_numpy())
    out["_meta"] = (
        kind,
        n_frames,
        span,
        built.io.display.refresh,
        float(1 / np.median(gaps)) if len(gaps) else float("nan"),
        int(np.sum(gaps > 1.5 * built.io.display.refresh.period)),
        getattr(built.io.renderers(proto_face(spec)), "square_px", None),
    )
    return out


def proto_face(spec):
    return spec.plan.trials[0].face


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--size", default="800x600")
    ap.add_argument(
        "--renderer",
        choices=("auto", "face", "shape", "none"),
        default="shape",
        help="the agent drawing (default: the stand-in disc; the face in "
        "software OpenGL costs far more than a frame)",
    )
    ap.add_argument(
        "--input",
        default="simulated",
        help="the stick (default: the simulated participant's gesture); e.g. "
        "scripted:FILE.csv with a held position, where the face stops changing",
    )
    ap.add_argument(
        "--face-resolution",
        default="auto",
        help="display.face_resolution: auto, full or the offscreen square's side (pixels)",
    )
    ap.add_argument("--life", action="store_true", help="keep the demo's agent life on")
    ap.add_argument(
        "--face-smoothing",
        choices=("none", "fxaa", "msaa4"),
        default="none",
        help="display.face_smoothing: how the scaled face's square is smoothed",
    )
    args = ap.parse_args()
    size = tuple(int(v) for v in args.size.split("x"))
    from experiment.virtual_display import virtual_display

    with virtual_display(size):
        virtual = "virtual display (Xvfb)" if not os.environ.get("PADLAB_REAL_DISPLAY") else ""
        results = run(
            args.seconds,
            size,
            args.renderer,
            args.input,
            args.face_resolution,
            args.life,
            args.face_smoothing,
        )
    base = baselines()
    kind, n_frames, span, refresh, rate, late, square = results.pop("_meta")
    in_place = results.pop("_in_place")
    load = os.getloadavg()
    print(
        f"bench_session: {platform.node()} {platform.machine()}, {os.cpu_count()} CPUs, "
        f"load {load[0]:.1f} {load[1]:.1f} {load[2]:.1f}, "
        f"{virtual}, window {size[0]}x{size[1]}, renderer {kind}, input {args.input}, "
        f"face_resolution {args.face_resolution}, face_smoothing {args.face_smoothing}, "
        f"life {'on' if args.life else 'off'}, "
        f"face square {square} px"
    )
    print(
        f"  {n_frames} frames in {span:.1f} s, median {rate:.1f} frames/s "
        f"({refresh.note or 'vsync'}), late frames (gap > 1.5 periods) {late}"
    )
    print(f"  {'part':<24}{'median':>10}{'p99':>10}   (microseconds)")
    for name, v in {**results, **base}.items():
        print(f"  {name:<24}{np.median(v) * 1e6:>10.1f}{np.percentile(v, 99) * 1e6:>10.1f}")
    cpu = results["thread CPU per frame"]
    log = results["log write"]
    print(
        f"  log write / bare os.write (medians): "
        f"{np.median(log) / np.median(base['os.write(288 B)']):.2f}x"
    )
    print(f"  thread CPU per frame / frame period (median): {np.median(cpu) / refresh.period:.3f}")
    if in_place is not None:
        print(f"  frame records packed straight into the journal's row: {in_place}")
    ok = np.median(cpu) <= 0.5e-3 and np.percentile(cpu, 99) <= 1.5e-3 and np.median(log) <= 20e-6
    print(
        f"  targets (thread CPU median <= 500 us, p99 <= 1500 us, log median <= 20 us): "
        f"{'met' if ok else 'NOT met'}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
