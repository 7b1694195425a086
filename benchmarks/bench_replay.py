"""Cost of one replay video frame at 360 px: face render (full, no MSAA, reduced), panel, writers.

Baseline: the face render with 4x multisampling (what ``padlab replay`` does by
default), measured in the same run; every other figure is a ratio to it. On a
machine without a GPU the face goes through Mesa's software renderer, so the
absolute numbers say more about the machine than about PADlab. Prints a
Markdown block for benchmarks/RESULTS.md.
"""

from __future__ import annotations

import platform
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from experiment.replay.panel import Panel
from experiment.replay.render import (
    SOFTWARE_MESH_MM,
    SOFTWARE_SCALE,
    FaceImageRenderer,
    ScaledImageRenderer,
)
from experiment.replay.writers import open_writer

SIZE = 360
FRAMES = 12


def c_sequence(count: int) -> np.ndarray:
    rng = np.random.default_rng(2)
    return rng.random((count, 8)) * 0.8


def per_frame_ms(fn, items) -> np.ndarray:
    out = []
    for item in items:
        t0 = time.perf_counter()
        fn(item)
        out.append((time.perf_counter() - t0) * 1e3)
    return np.array(out)


def main() -> None:
    from experiment.face import load_face

    t0 = time.perf_counter()
    face = load_face("default")
    load_s = time.perf_counter() - t0
    cs = c_sequence(FRAMES)
    results = {}
    for samples, name in ((4, "face render, 4x MSAA (baseline)"), (0, "face render, no MSAA")):
        r = FaceImageRenderer(face, SIZE, samples=samples)
        r.render(np.zeros(8))  # warm-up: shader compile, first upload
        results[name] = per_frame_ms(r.render, cs)
        image = r.render(cs[0])
        r.close()
    coarse = load_face("default", resolution_mm=SOFTWARE_MESH_MM)
    px = int(SIZE * SOFTWARE_SCALE)
    reduced = ScaledImageRenderer(FaceImageRenderer(coarse, px, samples=0), SIZE)
    reduced.render(np.zeros(8))
    name = (
        f"face render, reduced ({px} px, no MSAA, {SOFTWARE_MESH_MM:g} mm mesh, resized to {SIZE})"
    )
    results[name] = per_frame_ms(reduced.render, cs)
    reduced.close()
    panel = Panel(SIZE, "trial 1 · fast", "bench", 10.0)
    results["side panel"] = per_frame_ms(lambda c: panel.draw(c[:3], c, c, 1.0), cs)
    frame = np.concatenate([image, panel.draw(cs[0][:3], cs[0], cs[0], 1.0)], axis=1)
    with tempfile.TemporaryDirectory() as tmp:
        for out, name in ((f"{tmp}/x.mp4", "MP4 append (H.264)"), (f"{tmp}/png/", "PNG write")):
            w = open_writer(out, 60.0)
            results[name] = per_frame_ms(lambda _, w=w: w.append(frame, 0.0, 0), range(FRAMES * 5))
            w.close()
        assert Path(f"{tmp}/x.mp4").stat().st_size > 0
    base = float(np.median(results["face render, 4x MSAA (baseline)"]))
    stamp = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    print(
        f"{stamp}, {platform.node()} ({platform.machine()}, Python "
        f"{platform.python_version()}); load_face('default'): {load_s:.1f} s\n"
    )
    print(f"| per video frame ({SIZE} px face) | median (ms) | p99 (ms) | median / baseline |")
    print("|---|---|---|---|")
    for name, ms in results.items():
        med = float(np.median(ms))
        print(f"| {name} | {med:.1f} | {np.percentile(ms, 99):.1f} | {med / base:.3f} |")
    writer = float(np.median(results["MP4 append (H.264)"]))
    print()
    for name in results:
        if name.startswith("face render"):
            total = float(np.median(results[name])) + writer
            print(f"- {name} + MP4 append: {1000 / total:.1f} video frames/s")


if __name__ == "__main__":
    main()
