"""Benchmark: load plus every analysis on 100 participants x 36 trials x 30 s at 60 Hz.

The study (about 6.5 million frame rows, 1.6 GB of CSV) is generated once by
:mod:`analysis.synthetic` into ``cache/bench_analysis/`` (git-ignored) and reused.
Each measurement runs in a fresh child process so that its peak memory
(``ru_maxrss``) is its own. Printed: medians over ``--repeats`` runs of

* loading with ``analysis.load`` (no cache) against the baseline of plain
  ``pandas.read_csv`` with default arguments on every session's files (ratio);
* the whole pipeline: load, ``analysis.analyse`` (recognition, bootstrap, mixed
  model, ratings, exploration, dynamics and profile fits) and
  ``analysis.write_outputs`` (CSV, figures, report), as a first run (every
  ``analysis-cache/`` removed before, so the CSV files are parsed and the cache
  written; target 30 s for load + analyse) and as a re-run over the cached
  frames (target 5 s).

Usage: ``python benchmarks/bench_analysis.py [--repeats 3] [--data DIR]``.
"""

from __future__ import annotations

import argparse
import json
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
    spec = StudySpec(participants=PARTICIPANTS, repeats=REPEATS_PER_PROFILE, duration=DURATION,
                     practice=0, observer=Observer(accuracy=0.6), seed=2026, drop_rate=0.002,
                     protocol="bench")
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


def worker_load(data: Path) -> dict:
    import analysis

    t0 = time.perf_counter()
    study = analysis.load(data, progress=False, cache=False)
    return {"load": time.perf_counter() - t0, "rows": len(study.frames), "peak_mb": _peak_mb()}


def clear_cache(data: Path) -> None:
    """Remove every session's analysis-cache/ (a first run parses the CSV files)."""
    import shutil

    from analysis.cache import FOLDER

    for folder in data.rglob(FOLDER):
        shutil.rmtree(folder)


def worker_full(data: Path) -> dict:
    import analysis
    from analysis.load import ANALYSIS_COLUMNS

    t0 = time.perf_counter()
    study = analysis.load(data, progress=False, frame_columns=ANALYSIS_COLUMNS)  # as the CLI
    t1 = time.perf_counter()
    results = analysis.analyse(study)
    t2 = time.perf_counter()
    with tempfile.TemporaryDirectory() as out:
        analysis.write_outputs(results, out)
    t3 = time.perf_counter()
    return {"load": t1 - t0, "analyse": t2 - t1, "write": t3 - t2, "rows": len(study.frames),
            "peak_mb": _peak_mb()}


def worker_first(data: Path) -> dict:
    clear_cache(data)
    return worker_full(data)


WORKERS = {"baseline": worker_baseline, "load": worker_load, "first": worker_first,
           "rerun": worker_full}


def run_child(kind: str, data: Path) -> dict:
    out = subprocess.run([sys.executable, __file__, "--worker", kind, "--data", str(data)],
                         capture_output=True, text=True, check=True, cwd=ROOT)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--data", type=Path, default=DEFAULT_DATA)
    ap.add_argument("--worker", choices=sorted(WORKERS))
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

    rows = runs["load"][0]["rows"]
    print(f"study: {PARTICIPANTS} participants x 36 trials x {DURATION:.0f} s, {rows:,} frame "
          f"rows; medians of {args.repeats} runs, each in a fresh process")
    base, ours = med("baseline", "load"), med("load", "load")
    print(f"load   pandas.read_csv defaults  {base:7.2f} s   "
          f"peak {med('baseline', 'peak_mb'):6.0f} MB")
    print(f"load   analysis.load             {ours:7.2f} s   "
          f"peak {med('load', 'peak_mb'):6.0f} MB   ratio {base / ours:.2f}x faster")
    totals = {}
    for kind, target in (("first", 30.0), ("rerun", 5.0)):
        totals[kind] = med(kind, "load") + med(kind, "analyse")
        print(f"{kind:<6} load {med(kind, 'load'):.2f} s + analyse {med(kind, 'analyse'):.2f} s "
              f"= {totals[kind]:.2f} s (target <= {target:.0f} s); write outputs "
              f"{med(kind, 'write'):.2f} s; peak {med(kind, 'peak_mb'):.0f} MB")
    print(f"rerun load / pandas defaults: {med('rerun', 'load') / base:.3f}")
    ok = totals["first"] <= 30 and med("first", "peak_mb") <= 4096
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
