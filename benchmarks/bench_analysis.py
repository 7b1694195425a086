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
* with ``--scale``, the streamed first run's peak memory on 200 and 400 participants
  (the 100 sessions again under other participant ids: session.json rewritten,
  trials.csv and frames.csv hard-linked), to show it flat in the number of participants.

Usage: ``python benchmarks/bench_analysis.py [--repeats 3] [--data DIR] [--scale]``.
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


def _peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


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
    return {"load": time.perf_counter() - t0, "rows": len(df), "peak_mb": _peak_mb()}


def clear_cache(data: Path) -> None:
    """Remove every analysis-cache/ (a first run parses the CSV files)."""
    import shutil

    from analysis.cache import FOLDER

    for folder in list(data.rglob(FOLDER)):
        shutil.rmtree(folder)


def _timed(study_of, data: Path) -> dict:
    import analysis

    t0 = time.perf_counter()
    study = study_of(data)
    t1 = time.perf_counter()
    results = analysis.analyse(study)
    t2 = time.perf_counter()
    with tempfile.TemporaryDirectory() as out:
        analysis.write_outputs(results, out)
    t3 = time.perf_counter()
    return {
        "load": t1 - t0,
        "analyse": t2 - t1,
        "write": t3 - t2,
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


def run_child(kind: str, data: Path) -> dict:
    out = subprocess.run(
        [sys.executable, __file__, "--worker", kind, "--data", str(data)],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--data", type=Path, default=DEFAULT_DATA)
    ap.add_argument("--worker", choices=sorted(WORKERS))
    ap.add_argument("--scale", action="store_true")
    args = ap.parse_args()
    if args.worker:
        print(json.dumps(WORKERS[args.worker](args.data)))
        return 0
    generate(args.data)
    runs: dict[str, list[dict]] = {k: [] for k in WORKERS}
    for _ in range(args.repeats):  # interleaved, so that load on the box affects all alike
        for kind in WORKERS:
            runs[kind].append(run_child(kind, args.data))

    def med(kind: str, key: str) -> float:
        return statistics.median(r[key] for r in runs[kind])

    print(
        f"study: {PARTICIPANTS} participants x 36 trials x {DURATION:.0f} s, "
        f"{runs['baseline'][0]['rows']:,} frame rows; medians of {args.repeats} runs, each in "
        f"a fresh process; load average {os.getloadavg()[0]:.1f} at the end"
    )
    base = med("baseline", "load")
    print(
        f"load only, pandas.read_csv defaults     {base:7.2f} s   "
        f"peak {med('baseline', 'peak_mb'):6.0f} MB"
    )
    totals = {}
    for kind, label in (
        ("memory", "first run, all frames in memory"),
        ("first", "first run, streamed"),
        ("rerun", "re-run, streamed"),
    ):
        totals[kind] = med(kind, "load") + med(kind, "analyse")
        print(
            f"{label:<34} load {med(kind, 'load'):6.2f} s + analyse "
            f"{med(kind, 'analyse'):6.2f} s = {totals[kind]:6.2f} s   peak "
            f"{med(kind, 'peak_mb'):6.0f} MB   (write outputs {med(kind, 'write'):.2f} s)"
        )
    print(
        f"first run streamed / pandas defaults load: {totals['first'] / base:.2f}; "
        f"targets: first <= 30 s, re-run <= 5 s"
    )
    if args.scale:
        for n in (200, 400):
            r = run_child("first", scaled(args.data, n))
            print(
                f"streamed first run, {n} participants: {r['load'] + r['analyse']:.1f} s, "
                f"peak {r['peak_mb']:.0f} MB ({r['trials']} trials)"
            )
    return 0 if totals["first"] <= 30 and totals["rerun"] <= 5 else 1


if __name__ == "__main__":
    sys.exit(main())
