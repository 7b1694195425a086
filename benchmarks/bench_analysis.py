"""Benchmark: load plus every analysis on 100 participants x 36 trials x 30 s at 60 Hz.

The study (about 6.5 million frame rows, 1.4 GB of CSV) is generated once by
:mod:`analysis.synthetic` into ``cache/bench_analysis/`` (git-ignored) and reused.
Each measurement runs in a fresh child process so that its peak memory
(``ru_maxrss``) is its own. Printed: medians over ``--repeats`` runs of

* the baseline: plain ``pandas.read_csv`` with default arguments on every session's
  files, concatenated;
* the previous path, all frames in memory: ``analysis.load(frame_columns=ANALYSIS_COLUMNS)``
  then ``analysis.analyse(study)``, every ``analysis-cache/`` removed before;
* the streamed path (what ``padlab analyse`` does): ``analysis.load(frames="stream")`` then
  ``analysis.analyse``, as a first run (caches removed: every CSV parsed, frame caches,
  per-session aggregates and the fits written; target 30 s) and as a re-run (target 5 s);
  ``write_outputs`` (CSV, figures, report) timed separately;
* with ``--scale``, the streamed first run's peak memory on 200, 400 and 1,000
  participants (the 100 sessions again under other participant ids: session.json
  rewritten, trials.csv and frames.csv hard-linked), to show it flat in the number of
  participants (target: <= 1.5 GB at 1,000);
* with ``--before TREE``, the streamed first run and re-run of another checkout of the
  project (e.g. ``git worktree add /tmp/before <commit>``) on the same study, interleaved
  with this tree's, so that a change is measured against its predecessor in the same run.

Each run also reports its process CPU time (user + system, all threads), which the other
jobs on a shared box disturb less than the wall-clock time.

Usage: ``python benchmarks/bench_analysis.py [--repeats 3] [--data DIR] [--scale]
[--before TREE]``.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_DATA = ROOT / "cache" / "bench_analysis"
PARTICIPANTS, REPEATS_PER_PROFILE, DURATION = 100, 6, 30.0


def generate(data: Path) -> None:
    """Write the study unless a complete copy is already there."""
    marker = data / "COMPLETE"
    if marker.exists():
        return
    from analysis.synthetic import Observer, StudySpec, write_study

    if data.exists():
        import shutil

        shutil.rmtree(data)
    spec = StudySpec(
        participants=PARTICIPANTS,
        repeats=REPEATS_PER_PROFILE,
        duration=DURATION,
        practice=0,
        observer=Observer(accuracy=0.6),
        seed=2026,
        drop_rate=0.002,
        protocol="bench",
    )
    t0 = time.perf_counter()
    write_study(data, spec)
    marker.write_text(f"generated in {time.perf_counter() - t0:.0f} s\n")


SCALES = (200, 400, 1000)


def _peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _cpu_s() -> float:
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def worker_baseline(data: Path) -> dict:
    import pandas as pd

    t0 = time.perf_counter()
    frames, trials = [], []
    for folder in sorted(p.parent for p in data.rglob("session.json")):
        json.loads((folder / "session.json").read_text())
        trials.append(pd.read_csv(folder / "trials.csv"))
        frames.append(pd.read_csv(folder / "frames.csv"))
    df = pd.concat(frames, ignore_index=True)
    pd.concat(trials, ignore_index=True)
    return {
        "load": time.perf_counter() - t0,
        "rows": len(df),
        "peak_mb": _peak_mb(),
        "cpu": _cpu_s(),
    }


def clear_cache(data: Path) -> None:
    """Remove every analysis-cache/ (a first run parses the CSV files)."""
    import shutil

    from analysis.cache import FOLDER

    for folder in list(data.rglob(FOLDER)):
        shutil.rmtree(folder)


def _timed(study_of, data: Path) -> dict:
    import analysis

    c0, t0 = _cpu_s(), time.perf_counter()
    study = study_of(data)
    t1 = time.perf_counter()
    results = analysis.analyse(study)
    t2, c2 = time.perf_counter(), _cpu_s()
    with tempfile.TemporaryDirectory() as out:
        analysis.write_outputs(results, out)
    t3 = time.perf_counter()
    return {
        "load": t1 - t0,
        "analyse": t2 - t1,
        "write": t3 - t2,
        "cpu": c2 - c0,
        "trials": len(results.tables["trial_metrics"]),
        "peak_mb": _peak_mb(),
    }


def worker_memory(data: Path) -> dict:
    import analysis

    clear_cache(data)
    return _timed(lambda d: analysis.load(d, frame_columns=analysis.ANALYSIS_COLUMNS), data)


def worker_first(data: Path) -> dict:
    import analysis

    clear_cache(data)
    return _timed(lambda d: analysis.load(d, frames="stream"), data)


def worker_rerun(data: Path) -> dict:
    import analysis

    return _timed(lambda d: analysis.load(d, frames="stream"), data)


WORKERS = {
    "baseline": worker_baseline,
    "memory": worker_memory,
    "first": worker_first,
    "rerun": worker_rerun,
}


def scaled(data: Path, participants: int) -> Path:
    """``data`` repeated to ``participants`` participants (hard links, new session.json)."""
    root = data.parent / f"{data.name}-x{participants}"
    if (root / "COMPLETE").exists():
        return root
    sessions = sorted(p.parent for p in data.rglob("session.json"))
    for k in range(participants):
        src = sessions[k % len(sessions)]
        dst = root / "bench" / f"sub-{k + 1:04d}" / src.name
        dst.mkdir(parents=True, exist_ok=True)
        meta = json.loads((src / "session.json").read_text())
        meta["participant"] = f"{k + 1:04d}"
        (dst / "session.json").write_text(json.dumps(meta))
        for name in ("trials.csv", "frames.csv", "protocol.yaml"):
            if (src / name).exists() and not (dst / name).exists():
                os.link(src / name, dst / name)
    (root / "COMPLETE").write_text("hard links of the 100-participant study\n")
    return root


def run_child(kind: str, data: Path, tree: Path = ROOT) -> dict:
    """One worker in a fresh process, importing ``analysis`` from ``tree``."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    out = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "bench_analysis.py"), "--worker", kind]
        + ["--data", str(data)],
        capture_output=True,
        text=True,
        check=True,
        cwd=tree,
        env=env,
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def _loadavg() -> str:
    return "/".join(f"{x:.1f}" for x in os.getloadavg())


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--data", type=Path, default=DEFAULT_DATA)
    ap.add_argument("--worker", choices=sorted(WORKERS))
    ap.add_argument("--scale", action="store_true")
    ap.add_argument("--before", type=Path, help="another checkout, timed interleaved")
    args = ap.parse_args()
    if args.worker:
        print(json.dumps(WORKERS[args.worker](args.data)))
        return 0
    generate(args.data)
    kinds = [(k, k, ROOT) for k in WORKERS]
    if args.before:
        kinds += [(f"before_{k}", k, args.before.resolve()) for k in ("first", "rerun")]
    runs: dict[str, list[dict]] = {name: [] for name, _, _ in kinds}
    print(f"start {time.strftime('%H:%M:%S')} UTC, load average {_loadavg()}")
    for _ in range(args.repeats):  # interleaved, so that load on the box affects all alike
        for name, kind, tree in kinds:
            runs[name].append(run_child(kind, args.data, tree))
    print(f"end {time.strftime('%H:%M:%S')} UTC, load average {_loadavg()}")

    def med(kind: str, key: str) -> float:
        return statistics.median(r[key] for r in runs[kind])

    print(
        f"study: {PARTICIPANTS} participants x 36 trials x {DURATION:.0f} s, "
        f"{runs['baseline'][0]['rows']:,} frame rows; medians of {args.repeats} runs, each in "
        "a fresh process"
    )
    base = med("baseline", "load")
    print(
        f"load only, pandas.read_csv defaults     {base:7.2f} s   "
        f"peak {med('baseline', 'peak_mb'):6.0f} MB   cpu {med('baseline', 'cpu'):6.2f} s"
    )
    totals = {}
    labels = [
        ("memory", "first run, all frames in memory"),
        ("first", "first run, streamed"),
        ("rerun", "re-run, streamed"),
    ]
    if args.before:
        labels += [
            ("before_first", "BEFORE first run, streamed"),
            ("before_rerun", "BEFORE re-run"),
        ]
    for kind, label in labels:
        totals[kind] = med(kind, "load") + med(kind, "analyse")
        print(
            f"{label:<34} load {med(kind, 'load'):6.2f} s + analyse "
            f"{med(kind, 'analyse'):6.2f} s = {totals[kind]:6.2f} s   peak "
            f"{med(kind, 'peak_mb'):6.0f} MB   cpu {med(kind, 'cpu'):6.2f} s   "
            f"(write outputs {med(kind, 'write'):.2f} s)"
        )
        each = ", ".join(f"{r['load'] + r['analyse']:.2f}" for r in runs[kind])
        print(f"    each run: {each} s")
    print(
        f"first run streamed / pandas defaults load: {totals['first'] / base:.2f}; "
        f"targets: first <= 30 s, re-run <= 5 s"
    )
    if args.before:
        ratio = totals["first"] / totals["before_first"]
        cpu = med("first", "cpu") / med("before_first", "cpu")
        print(f"first run streamed, this tree / before: {ratio:.2f} (cpu {cpu:.2f})")
    if args.scale:
        for n in SCALES:
            root = scaled(args.data, n)
            t0 = time.strftime("%H:%M:%S")
            r = run_child("first", root)
            print(
                f"streamed first run, {n} participants: {r['load'] + r['analyse']:.1f} s, "
                f"peak {r['peak_mb']:.0f} MB, cpu {r['cpu']:.1f} s ({r['trials']} trials; "
                f"{t0}-{time.strftime('%H:%M:%S')} UTC, load average {_loadavg()})"
            )
    return 0 if totals["first"] <= 30 and totals["rerun"] <= 5 else 1


if __name__ == "__main__":
    sys.exit(main())
