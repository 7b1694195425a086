"""Face renderer: per-frame CPU cost of drawing the agent, and the cost of GPU blending.

1. CPU cost per frame (uniform upload + draw submission, the raster wait excluded):
   ``FaceRenderer.draw`` timed alone, then ``ctx.finish()`` outside the timing.
   Shown twice: the whole call, and the same call with the draw itself stubbed out
   (what PADlab does per frame: the 8 C values, pose, state). On a GPU the driver
   only queues the draw; on Mesa's software renderer (llvmpipe) the draw call runs
   the vertex shader for every vertex on this CPU thread, so the first figure
   includes that work. Target: median <= 0.2 ms.
2. Blend overhead at 1280x1024: a frame with all eight emotions active (C = 0.5
   each) against the static neutral mesh (the same shaders compiled without the
   blend), interleaved frame by frame in one run, draw + finish timed. Target:
   overhead of the medians <= 15 %.

Run: ``python benchmarks/bench_face.py`` (``--update-results`` rewrites the Face
section of benchmarks/RESULTS.md).
"""

from __future__ import annotations

import argparse
import os
import platform
import re
import time
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

SIZE = (1280, 1024)
FRAMES_CPU = 300
FRAMES_BLEND = 40
RESULTS = Path(__file__).resolve().parent / "RESULTS.md"


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def stats(ms: np.ndarray) -> tuple[float, float]:
    return float(np.median(ms)), float(np.percentile(ms, 99))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--update-results", action="store_true")
    args = ap.parse_args(argv)

    import moderngl

    from experiment.face import load_face
    from experiment.face.renderer import FaceRenderer

    t0 = time.perf_counter()
    face = load_face("default")
    load_s = time.perf_counter() - t0
    ctx = moderngl.create_standalone_context(backend="egl", require=330)
    renderer_name = ctx.info["GL_RENDERER"]
    fbo = ctx.framebuffer([ctx.renderbuffer(SIZE)], ctx.depth_renderbuffer(SIZE))
    fbo.use()
    ctx.viewport = (0, 0, *SIZE)
    blend = FaceRenderer(ctx, face)
    static = FaceRenderer(ctx, face, blend=False)
    rng = np.random.default_rng(3)
    cs = rng.uniform(0.0, 1.0, (FRAMES_CPU, 8))
    for r, c in ((blend, cs[0]), (static, np.zeros(8))):  # warm-up: compile, first upload
        for _ in range(3):
            ctx.clear(0.5, 0.5, 0.5, 1.0)
            r.draw(c)
            ctx.finish()

    # 1. CPU cost of one draw() call, raster wait excluded
    whole = np.empty(FRAMES_CPU)
    for k, c in enumerate(cs):
        ctx.clear(0.5, 0.5, 0.5, 1.0)
        a = time.perf_counter()
        blend.draw(c)
        whole[k] = (time.perf_counter() - a) * 1e3
        ctx.finish()

    class NoDraw:
        def render(self, *args, **kwargs):
            pass

    draws = blend._draws
    blend._draws = [(lo, hi, NoDraw(), *rest) for lo, hi, _, *rest in draws]
    upload = np.empty(FRAMES_CPU)
    try:
        for k, c in enumerate(cs):
            a = time.perf_counter()
            blend.draw(c)
            upload[k] = (time.perf_counter() - a) * 1e3
    finally:
        blend._draws = draws

    # 2. blend overhead: all eight active vs the static neutral mesh, interleaved
    active = np.full(8, 0.5)
    frame = {
        "static": np.empty(FRAMES_BLEND),
        "blend": np.empty(FRAMES_BLEND),
        "blend, C = 0": np.empty(FRAMES_BLEND),
    }
    runs = (
        ("static", static, np.zeros(8)),
        ("blend", blend, active),
        ("blend, C = 0", blend, np.zeros(8)),
    )
    for k in range(FRAMES_BLEND):
        for name, r, c in runs:
            ctx.clear(0.5, 0.5, 0.5, 1.0)
            ctx.finish()
            a = time.perf_counter()
            r.draw(c)
            ctx.finish()
            frame[name][k] = (time.perf_counter() - a) * 1e3
    blend.release()
    static.release()
    fbo.release()
    ctx.release()

    software = any(s in renderer_name.lower() for s in ("llvmpipe", "softpipe", "swrast"))
    w_med, w_p99 = stats(whole)
    u_med, u_p99 = stats(upload)
    s_med, s_p99 = stats(frame["static"])
    b_med, b_p99 = stats(frame["blend"])
    z_med, z_p99 = stats(frame["blend, C = 0"])
    overhead = b_med / s_med - 1.0
    when = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    n_vert = face.vertex_count
    n_tri = len(face.mesh.faces)
    lines = [
        "## Face",
        "",
        f"`benchmarks/bench_face.py`, {when}, {cpu_model()} ({os.cpu_count()} cores, "
        f"{platform.machine()}, Python {platform.python_version()}), OpenGL renderer "
        f"**{renderer_name}** ({'software' if software else 'GPU'}); face `default`: "
        f"{n_vert:,} vertices, {n_tri:,} triangles (load_face {load_s:.1f} s); "
        f"framebuffer {SIZE[0]}x{SIZE[1]}, no MSAA.",
        "",
        f"Per-frame CPU cost of drawing the agent, {FRAMES_CPU} frames with random C, "
        "`ctx.finish()` outside the timing:",
        "",
        "| per frame | median (ms) | p99 (ms) | target |",
        "|---|---:|---:|---|",
        f"| uniform upload + state (8 C values, pose; the 4 draw calls stubbed out) | {u_med:.3f} "
        f"| {u_p99:.3f} | ≤ 0.2 ms: {'pass' if u_med <= 0.2 else 'FAIL'} |",
        f"| whole `FaceRenderer.draw` (includes the 4 draw calls) | {w_med:.3f} | {w_p99:.3f} "
        f"| ≤ 0.2 ms: {'pass' if w_med <= 0.2 else 'FAIL'} |",
        "",
        f"Blend cost, {FRAMES_BLEND} frames each, interleaved, draw + finish timed. "
        "Baseline: the static neutral mesh (shaders compiled without blending).",
        "",
        "| frame | median (ms) | p99 (ms) | median / static |",
        "|---|---:|---:|---:|",
        f"| static neutral mesh (baseline) | {s_med:.1f} | {s_p99:.1f} | 1.000 |",
        f"| all eight emotions active (C = 0.5 each) | {b_med:.1f} | {b_p99:.1f} "
        f"| {b_med / s_med:.3f} |",
        f"| blending program, C = 0 | {z_med:.1f} | {z_p99:.1f} | {z_med / s_med:.3f} |",
        "",
        f"Blend overhead: {100 * overhead:+.1f} % (target ≤ 15 %: "
        f"{'pass' if overhead <= 0.15 else 'FAIL'}).",
    ]
    if software:
        lines += [
            "",
            "On llvmpipe the draw call itself runs the vertex shader and primitive setup "
            "for every vertex on the calling thread, which is why the whole call costs "
            "milliseconds here; what PADlab adds per frame is the first row. On a GPU the "
            "draw call only queues work for the GPU.",
        ]
    text = "\n".join(lines) + "\n"
    print(text)
    if args.update_results:
        old = RESULTS.read_text(encoding="utf-8")
        pattern = re.compile(r"^## Face\n.*?(?=^## |\Z)", re.S | re.M)
        new = (
            pattern.sub(text + "\n", old)
            if pattern.search(old)
            else old.rstrip("\n") + "\n\n" + text
        )
        RESULTS.write_text(new, encoding="utf-8")
        print(f"updated {RESULTS}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
