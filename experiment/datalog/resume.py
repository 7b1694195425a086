"""``padlab run --resume``: continue an interrupted session at its first unfinished trial.

The plan is made again from the same protocol, participant and session, and
must be the one the folder was run with (same protocol sha256, same seed,
same profile for every finished trial). A session that was killed (status
still ``running``) is recovered first. Rows and frames of unfinished attempts
are taken out of trials.csv and frames.csv (they stay in frames.journal and
events.csv), so each trial appears once in the CSV files.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from experiment.datalog.lock import SessionLock
from experiment.datalog.rebuild import (
    last_time,
    number,
    read_folder,
    rewrite_frames,
    rewrite_trials,
)
from experiment.datalog.recover import RecoveryReport, recover_held
from experiment.datalog.sessionfile import utc_now
from experiment.files.errors import UsageError


@dataclass(frozen=True)
class ResumePoint:
    first_trial: int  # position in plan.trials of the first trial to run
    info: dict[str, Any]  # session.json to continue with
    last_time: float  # the latest session-clock time recorded
    restarted: tuple[int, ...]  # unfinished trials whose partial attempt was set aside
    recovery: RecoveryReport | None


def prepare_resume(root: Path, protocol: Any, plan: Any) -> ResumePoint:
    """Check the folder against the plan and set it up for the remaining trials.

    Holds the folder's lock while it reads and rewrites it: resuming a session that is still
    running (or being recovered) is a UsageError naming the holder. The data log takes the
    lock again for the rest of the session.
    """
    read_folder(root)  # not a session folder: say so before creating a lock file in it
    with SessionLock.acquire(Path(root), "resuming it"):
        return _prepare(root, protocol, plan)


def _prepare(root: Path, protocol: Any, plan: Any) -> ResumePoint:
    f = read_folder(root)
    status = f.info.get("status")
    if status == "complete":
        raise UsageError(f"{root}: the session is complete; there is nothing to resume")
    report = recover_held(root) if status == "running" else None
    if report is not None:
        f = read_folder(root)
    _check_same_plan(f, protocol, plan, root)
    finished = f.finished
    by_index = {t.index: t for t in plan.trials}
    for r in f.rows:
        t = by_index.get(int(r["trial"]))
        if int(r["trial"]) in finished and (t is None or t.profile != r.get("profile")):
            raise UsageError(
                f"{root}: trial {r['trial']} was run with profile "
                f"{r.get('profile')!r} but the plan now has "
                f"{getattr(t, 'profile', None)!r}; cannot resume with this plan"
            )
    positions = [i for i, t in enumerate(plan.trials) if t.index not in finished]
    if not positions:
        raise UsageError(f"{root}: every trial of the plan is finished; nothing to resume")
    keep = [r for r in f.rows if int(r["trial"]) in finished]
    restarted = tuple(sorted({int(r["trial"]) for r in f.rows} - finished))
    rewrite_trials(f, keep)
    rewrite_frames(f, [int(r["trial"]) for r in keep])
    info = dict(f.info)
    info["status"] = "running"
    info["end"] = None
    info["trials_completed"] = len(keep)
    info["dropped_frames"] = sum(int(number(r.get("dropped_frames"))) for r in keep)
    if not isinstance(info.get("resumed"), list):
        info["resumed"] = []
    info["resumed"].append(
        {
            "at": utc_now(),
            "first_trial": plan.trials[positions[0]].index,
            "restarted": list(restarted),
        }
    )
    return ResumePoint(positions[0], info, last_time(f) or 0.0, restarted, report)


def _check_same_plan(f: Any, protocol: Any, plan: Any, root: Path) -> None:
    recorded = f.info.get("protocol") or {}
    sha = recorded.get("sha256") if isinstance(recorded, dict) else None
    if sha and protocol.sha256 and sha != protocol.sha256:
        raise UsageError(
            f"{root}: the protocol file changed since the session started "
            f"(sha256 {sha[:12]}... then, {protocol.sha256[:12]}... now); "
            "resume with the protocol it was run with"
        )
    seed = f.info.get("seed")
    if seed is not None and number(seed, default=-1) != int(plan.seed):
        raise UsageError(
            f"{root}: the plan's seed is {plan.seed} but the session ran with "
            f"{seed} (another participant or session number?)"
        )
