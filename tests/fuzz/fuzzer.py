"""A seeded mutation fuzzer for every user file PADlab reads (issue #13).

Seeds: the shipped protocols, profiles, faces and expression tables, a saved
calibration, and a recorded headless session folder. Each case mutates one
seed (byte flips, cuts, repeats, hostile tokens: YAML aliases, tags, merge
keys, deep nesting, control characters, non-UTF-8 bytes, huge numbers, XML
entities and encodings) and runs what a user would run on it: ``padlab
validate`` for files; ``padlab recover``, the resume reader and the replay
reader for session folders. An outcome is ``ok`` (exit 0), ``refused`` (exit
2: a located message), ``traceback`` (any other exception) or ``hang`` (more
than :data:`HANG_S` seconds, interrupted by SIGALRM).

Run as a script it prints a JSON summary (with the peak RSS of the process)::

    PYTHONPATH=. python tests/fuzz/fuzzer.py --seed 1 --cases 60 --budget 40

Measured with ``--cases 400 --budget 120 --memory-mb 4000``, seeds 1, 2, 3, on
the shared 2-core machine: the code before issue #13 (be384f0) ran 1,616 cases
before the budget ran out, with 156 tracebacks (JSONDecodeError, ReaderError,
UnicodeDecodeError, RecursionError, ValueError, KeyError, OverflowError,
JournalError) and 46 hangs (alias bombs), peak RSS up to 652 MB (the 5 s alarm
stopped the bombs before they grew further); after: 2,100 cases, 0 tracebacks,
0 hangs, slowest case 1.3 s, peak RSS 251 MB.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import random
import resource
import shutil
import signal
import sys
import tempfile
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
HANG_S = 5.0

#: Hostile fragments, inserted at random places (or replacing a random span).
TOKENS: tuple[bytes, ...] = (
    b"&a ",
    b"*a",
    b"&r [*r]",
    b"!custom ",
    b"!!python/object/apply:os.system ['x'] ",
    b"!!int notanumber",
    b"!!binary aGk=",
    b"!!set {a}",
    b"<<: *a\n",
    b"<<: {x: 1}\n",
    b"[" * 3000,
    b"{a: " * 500,
    b"\x07",
    b"\x00",
    b"\xff\xfe",
    b"\xc3\x28",
    b"\t",
    b"99999999999999999999",
    b"1e400",
    b"-1.0e+400",
    b".nan",
    b".inf",
    b"-.inf",
    b"nan",
    b"-1",
    b"0",
    b"1.0e+12",
    b"null",
    b"~",
    b"''",
    b'"' + b"x" * 10_000 + b'"',
    b"\n- ",
    b": ",
    b"\n  ",
    b"---\n",
    b"...\n",
    b"%YAML 1.1\n",
    b"? ",
    b"|\n",
    b">\n",
    b'<!DOCTYPE x [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;">]>',
    b"&b;",
    b"&lt;",
    b'<?xml version="1.0" encoding="ebcdic"?>',
    b'<fap id="x">',
    b"</expression>",
    b"<![CDATA[",
    b"]]>",
    b'id="99999999999999999999"',
    b"/etc/passwd",
    b"../../../../etc/hostname",
    b"profile: /etc/passwd",
)
ALIAS_BOMB = (
    b"\n".join(
        [b"a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
        + [
            b"a%d: &a%d [" % (i, i) + b", ".join([b"*a%d" % (i - 1)] * 10) + b"]"
            for i in range(1, 9)
        ]
    )
    + b"\n"
)
ENTITY_BOMB = (
    b'<?xml version="1.0"?>\n<!DOCTYPE e [<!ENTITY a "aaaaaaaaaaaaaaaa">'
    + b"".join(
        b'<!ENTITY a%d "%s">' % (i, (b"&a%d;" % (i - 1) if i > 1 else b"&a;") * 16)
        for i in range(1, 8)
    )
    + b']>\n<expression emotion="joy"><fap id="3">&a7;</fap></expression>\n'
)


@dataclass
class Summary:
    cases: int = 0
    outcomes: dict[str, int] = field(default_factory=dict)
    tracebacks: list[str] = field(default_factory=list)  # "kind: Exception: msg (mutation)"
    hangs: list[str] = field(default_factory=list)
    slowest_s: float = 0.0
    by_kind: dict[str, int] = field(default_factory=dict)

    def add(self, kind: str, outcome: str, note: str, seconds: float) -> None:
        self.cases += 1
        self.outcomes[outcome] = self.outcomes.get(outcome, 0) + 1
        self.by_kind[kind] = self.by_kind.get(kind, 0) + 1
        self.slowest_s = max(self.slowest_s, seconds)
        if outcome == "traceback":
            self.tracebacks.append(f"{kind}: {note}"[:300])
        elif outcome == "hang":
            self.hangs.append(f"{kind}: {note}"[:300])


class Hang(BaseException):
    """Raised by SIGALRM in the case that ran too long (BaseException: not caught by code)."""


def _alarm(signum, frame):  # noqa: ARG001 - signal handler signature
    raise Hang()


def mutate(data: bytes, rng: random.Random) -> tuple[bytes, str]:
    """One to three random mutations of ``data``; returns the bytes and what was done."""
    done = []
    for _ in range(rng.randint(1, 3)):
        n = len(data)
        op = rng.choice(
            ("token", "token", "token", "flip", "cut", "repeat", "truncate", "swap_lines", "bomb")
        )
        i = rng.randrange(n + 1) if n else 0
        if op == "token":
            tok = rng.choice(TOKENS)
            j = min(n, i + rng.choice((0, 0, 1, 3, 10)))
            data = data[:i] + tok + data[j:]
            done.append(f"token {tok[:24]!r}@{i}")
        elif op == "flip" and n:
            k = rng.randrange(n)
            data = data[:k] + bytes([rng.randrange(256)]) + data[k + 1 :]
            done.append(f"flip@{k}")
        elif op == "cut" and n:
            j = min(n, i + rng.randint(1, 40))
            data = data[:i] + data[j:]
            done.append(f"cut {i}:{j}")
        elif op == "repeat" and n:
            j = min(n, i + rng.randint(1, 60))
            data = data[:i] + data[i:j] * rng.randint(2, 50) + data[j:]
            done.append(f"repeat {i}:{j}")
        elif op == "truncate":
            data = data[:i]
            done.append(f"truncate@{i}")
        elif op == "swap_lines":
            lines = data.split(b"\n")
            if len(lines) > 2:
                a, b = rng.randrange(len(lines)), rng.randrange(len(lines))
                lines[a], lines[b] = lines[b], lines[a]
                done.append(f"swap {a},{b}")
            data = b"\n".join(lines)
        elif op == "bomb":
            data = data + b"\n" + (ENTITY_BOMB if data.lstrip().startswith(b"<") else ALIAS_BOMB)
            done.append("bomb")
    return data, "; ".join(done)


def run_case(action: Callable[[], object], seconds: float = HANG_S) -> tuple[str, str, float]:
    """(outcome, note, seconds) of one action, output swallowed."""
    from experiment.files.errors import InputError, UsageError

    t0 = time.perf_counter()
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
            result = action()
        code = result if isinstance(result, int) and not isinstance(result, bool) else 0
        outcome = {0: "ok", 2: "refused"}.get(code, "traceback")
        note = f"exit {code}"
    except Hang:
        outcome, note = "hang", f"over {seconds:g} s"
    except (InputError, UsageError):
        outcome, note = "refused", ""
    except SystemExit as exc:
        outcome, note = ("refused" if exc.code == 2 else "traceback"), f"exit {exc.code}"
    except Exception as exc:  # noqa: BLE001 - exactly what the fuzzer counts
        where = traceback.extract_tb(exc.__traceback__)[-1]
        outcome = "traceback"
        note = (
            f"{type(exc).__name__}: {str(exc)[:120]} [{Path(where.filename).name}:{where.lineno}]"
        )
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
    return outcome, note, time.perf_counter() - t0


def file_seeds(work: Path) -> list[tuple[str, Path]]:
    """(kind, seed file) for every kind of user file."""
    from experiment.devices.calibration import Calibration, save_calibration

    seeds = [("protocol", p) for p in sorted((ROOT / "protocols").glob("*.yaml"))]
    seeds += [("profile", p) for p in sorted((ROOT / "profiles").glob("*.yaml"))]
    seeds += [("face", p) for p in sorted((ROOT / "stimuli" / "faces").glob("*.yaml"))]
    seeds += [("expression", p) for p in sorted((ROOT / "stimuli" / "expressions").glob("*.xml"))]
    cal = save_calibration(Calibration(), work / "seed_calibration.yaml")
    seeds.append(("calibration", Path(cal)))
    return seeds


def fuzz_files(
    rng: random.Random, work: Path, cases: int, summary: Summary, deadline: float
) -> None:
    from experiment.cli import main

    by_kind: dict[str, list[Path]] = {}
    for kind, path in file_seeds(work):
        by_kind.setdefault(kind, []).append(path)
    kinds = sorted(by_kind)
    for n in range(cases):
        if time.perf_counter() > deadline:
            return
        kind = kinds[n % len(kinds)]
        seed = rng.choice(by_kind[kind])
        data, how = mutate(seed.read_bytes(), rng)
        case = work / f"case{n}{seed.suffix}"  # next to nothing: references resolve by name
        case.write_bytes(data)
        outcome, note, sec = run_case(lambda case=case: main(["validate", str(case)]))
        summary.add(kind, outcome, f"{note} ({seed.name}: {how})", sec)
        case.unlink()


def recorded_session(work: Path) -> Path:
    """A whole headless session (three short trials) to mutate."""
    sys.path.insert(0, str(ROOT / "tests" / "session"))
    from support import headless_session

    from experiment.session.runner import run_session

    spec, io_, paths, log = headless_session(work / "seed", noise=0.0)
    try:
        run_session(spec, io_)
    finally:
        log.close()
    return paths.root


SESSION_FILES = (
    "session.json",
    "trials.csv",
    "frames.csv",
    "events.csv",
    "frames.journal",
    "protocol.yaml",
)


def fuzz_sessions(
    rng: random.Random, work: Path, cases: int, summary: Summary, deadline: float
) -> None:
    from experiment.cli import main
    from experiment.datalog.rebuild import read_folder
    from experiment.replay.session import load_trial

    seed = recorded_session(work)
    for n in range(cases):
        if time.perf_counter() > deadline:
            return
        folder = work / f"ses{n}"
        shutil.copytree(seed, folder)
        name = rng.choice(SESSION_FILES)
        target = folder / name
        if rng.random() < 0.1:
            target.unlink()
            how = f"{name} removed"
        else:
            data, how = mutate(target.read_bytes(), rng)
            target.write_bytes(data)
            how = f"{name}: {how}"
        for what, action in (
            ("read_folder", lambda f=folder: read_folder(f)),
            ("replay", lambda f=folder: load_trial(f, rng.randint(1, 3))),
            ("recover", lambda f=folder: main(["recover", "--force", str(f)])),
        ):
            outcome, note, sec = run_case(action)
            summary.add(f"session/{what}", outcome, f"{note} ({how})", sec)
        shutil.rmtree(folder)


def run(seed: int, cases: int, budget_s: float) -> dict:
    """Fuzz ``cases`` files and ``cases // 4`` session folders within ``budget_s`` seconds."""
    rng = random.Random(seed)
    summary = Summary()
    old = signal.signal(signal.SIGALRM, _alarm)
    start = time.perf_counter()
    try:
        with tempfile.TemporaryDirectory(prefix="padlab-fuzz-") as tmp:
            work = Path(tmp)
            fuzz_files(rng, work, cases, summary, start + budget_s * 0.7)
            fuzz_sessions(rng, work, max(1, cases // 4), summary, start + budget_s)
    finally:
        signal.signal(signal.SIGALRM, old)
    out = summary.__dict__ | {
        "seconds": round(time.perf_counter() - start, 2),
        "peak_rss_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1),
    }
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--cases", type=int, default=120)
    parser.add_argument("--budget", type=float, default=40.0, help="seconds")
    parser.add_argument(
        "--memory-mb", type=int, default=0, help="address-space limit for this process (0: none)"
    )
    args = parser.parse_args(argv)
    if args.memory_mb:
        limit = args.memory_mb * 2**20
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    print(json.dumps(run(args.seed, args.cases, args.budget), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
