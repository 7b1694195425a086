"""Synthetic studies: session folders that follow the data contract exactly.

Used by the tests and the benchmark. A simulated participant moves the stick
in smooth gestures towards random points of the PAD cube; the face follows the
profile's dynamics (docs/profiles.md: ``T = B(N)``, ``C += clamp(T - C, -dec/10 *
dt*60, +inc/10 * dt*60)``); after each trial an :class:`Observer` answers the
recognition question and two rating questions.

Profile parameters come from ``profiles/<name>.yaml`` through
:func:`experiment.model.profiles.load_profile` (imported lazily, and pure); a name
that is not a profile file gets the neutral dynamics (linear, 30 %).
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pandas as pd
import pyarrow as pa
import pyarrow.csv as pacsv
import yaml
from scipy.signal import lfilter

from analysis.bezier import bezier_eval
from analysis.contract import CORNER_SIGNS, EMOTIONS, FRAME_COLUMNS, PAPER_ORDER

QUESTION = "perceived"
RATINGS = ("intensity", "naturalness")


@dataclass(frozen=True)
class Dynamics:
    """One profile's dynamics: rates (8,) and one control polygon per emotion."""

    name: str
    inc: tuple[float, ...]
    dec: tuple[float, ...]
    curves: tuple[tuple[tuple[float, float], ...], ...]


@dataclass(frozen=True)
class Observer:
    """How a simulated participant answers the forced choice.

    With probability ``bias`` the answer is ``bias_to``; otherwise it is the
    presented profile with probability ``accuracy`` and one of the other
    options, uniformly, else. ``accuracy=None`` answers uniformly at random.
    """

    accuracy: float | None = 1.0
    bias_to: str | None = None
    bias: float = 0.0

    def probabilities(self, profile: str, options: tuple[str, ...]) -> np.ndarray:
        k = len(options)
        if self.accuracy is None:
            p = np.full(k, 1.0 / k)
        else:
            p = np.full(k, (1.0 - self.accuracy) / max(k - 1, 1))
            p[options.index(profile)] = self.accuracy
        if self.bias_to is not None:
            p = (1.0 - self.bias) * p
            p[options.index(self.bias_to)] += self.bias
        return p / p.sum()


@dataclass(frozen=True)
class StudySpec:
    """What to generate. ``repeats`` presentations of each profile per participant.

    With ``faces``, a factorial design: every profile on every face (agents labelled
    ``<profile>@<face>`` in protocol.yaml, the face given only there, as padlab run
    writes it), ``repeats`` times each; ``face_accuracy`` (one per face) then replaces
    the observer's accuracy on that face's trials.
    """

    participants: int = 4
    repeats: int = 2
    profiles: tuple[str, ...] = PAPER_ORDER
    duration: float = 2.0
    rate: float = 60.0
    practice: int = 1
    observer: Observer = field(default_factory=Observer)
    seed: int = 0
    protocol: str = "synthetic"
    drop_rate: float = 0.0
    frames: bool = True
    faces: tuple[str, ...] = ()
    face_accuracy: tuple[float, ...] = ()


def load_dynamics(name: str) -> Dynamics:
    """The dynamics of ``profiles/<name>.yaml`` (neutral dynamics for unknown names)."""
    from experiment.model.profiles import available_profiles, load_profile

    if name not in {p.stem for p in available_profiles()}:
        line = ((0.0, 0.0), (1.0, 1.0))
        return Dynamics(name, (0.3,) * 8, (0.3,) * 8, (line,) * 8)
    prof = load_profile(name)
    emo = prof.ordered()
    return Dynamics(
        name,
        tuple(e.inc for e in emo),
        tuple(e.dec for e in emo),
        tuple(e.curve.points for e in emo),
    )


def curve_table(points: npt.ArrayLike, size: int = 8193) -> tuple[np.ndarray, np.ndarray]:
    """Dense samples ``(N, B(N))`` of a curve, for fast interpolation."""
    grid = np.linspace(0.0, 1.0, size)
    return grid, bezier_eval(np.asarray(points), grid)


def gestures(
    rng: np.random.Generator, n_trials: int, n_frames: int, rate: float, amplitude: float
) -> np.ndarray:
    """Stick paths (n_trials, n_frames, 3): smooth moves between random waypoints."""
    hold = max(int(1.2 * rate), 1)
    n_way = n_frames // hold + 1
    way = rng.uniform(-1, 1, (n_trials, n_way, 3)) * amplitude
    way[rng.random((n_trials, n_way)) < 0.3] = 0.0  # back to the centre now and then
    way[:, 0] = 0.0
    steps = np.repeat(way, hold, axis=1)[:, :n_frames]
    alpha = 1.0 - np.exp(-1.0 / (0.25 * rate))
    path = lfilter([alpha], [1.0, alpha - 1.0], steps, axis=1)
    return np.clip(path, -1.0, 1.0)


def simulate_dynamics(dyn: Dynamics, n: np.ndarray, dt: np.ndarray) -> tuple[np.ndarray, ...]:
    """Targets and displayed values for activations ``n`` (trials, frames, 8).

    ``dt`` has shape (trials, frames). C starts at 0 in every trial.
    """
    target = np.empty_like(n)
    for i, pts in enumerate(dyn.curves):
        grid, val = curve_table(pts)
        target[..., i] = np.interp(n[..., i], grid, val)
    inc = np.asarray(dyn.inc) / 10.0
    dec = np.asarray(dyn.dec) / 10.0
    c = np.empty_like(n)
    cur = np.zeros((n.shape[0], n.shape[2]))
    for k in range(n.shape[1]):
        scale = (dt[:, k] * 60.0)[:, None]
        cur = cur + np.clip(target[:, k] - cur, -dec * scale, inc * scale)
        c[:, k] = cur
    return target, c


def _frames_table(
    trials: np.ndarray, m: np.ndarray, dt: np.ndarray, t0: np.ndarray, dyn_by_trial: list[Dynamics]
) -> pa.Table:
    n_trials, n_frames, _ = m.shape
    corners = np.asarray(CORNER_SIGNS, dtype=np.float64)
    act = np.clip(m @ (corners / 3.0).T, 0.0, 1.0)
    target = np.empty_like(act)
    c = np.empty_like(act)
    for name in {d.name for d in dyn_by_trial}:
        rows = [i for i, d in enumerate(dyn_by_trial) if d.name == name]
        target[rows], c[rows] = simulate_dynamics(dyn_by_trial[rows[0]], act[rows], dt[rows])
    time = t0[:, None] + np.cumsum(dt, axis=1)
    cols: dict[str, np.ndarray] = {
        "trial": np.repeat(trials, n_frames),
        "frame": np.tile(np.arange(n_frames), n_trials),
        "time": time.ravel(),
        "dt": dt.ravel(),
        "input_time": (time - 0.008).ravel(),
        "x": m[..., 0].ravel(),
        "y": m[..., 1].ravel(),
        "z": m[..., 2].ravel(),
        "buttons": np.zeros(n_trials * n_frames, dtype=np.int64),
        "pleasure": m[..., 0].ravel(),
        "arousal": m[..., 1].ravel(),
        "dominance": m[..., 2].ravel(),
    }
    for group, arr in (("n", act), ("target", target), ("c", c)):
        for i, e in enumerate(EMOTIONS):
            cols[f"{group}_{e}"] = arr[..., i].ravel()
    return pa.table({k: (np.round(v, 6) if v.dtype.kind == "f" else v) for k, v in cols.items()})


def write_frames(path: Path, table: pa.Table) -> None:
    """Write ``frames.csv`` with the contract header (unquoted) and 6-decimal values."""
    if tuple(table.column_names) != FRAME_COLUMNS:
        raise ValueError(f"frame columns {table.column_names} are not the contract's")
    with open(path, "wb") as fh:
        fh.write((",".join(FRAME_COLUMNS) + "\n").encode())
        pacsv.write_csv(table, fh, pacsv.WriteOptions(include_header=False))


def _protocol(spec: StudySpec) -> dict:
    options = [{"id": p, "label": p.replace("_", " ").capitalize()} for p in spec.profiles]
    agents = (
        {f"{p}@{f}": {"profile": p, "face": f} for p in spec.profiles for f in spec.faces}
        if spec.faces
        else {}
    )
    return {
        "name": spec.protocol,
        "version": "1",
        "seed": spec.seed,
        **({"agents": agents} if agents else {}),
        "questions": [
            {
                "id": QUESTION,
                "type": "choice",
                "prompt": "Which face did you see?",
                "options": options,
            },
            {
                "id": "intensity",
                "type": "slider",
                "prompt": "How intense?",
                "min": 0,
                "max": 100,
                "labels": ["weak", "strong"],
            },
            {
                "id": "naturalness",
                "type": "likert",
                "prompt": "How natural?",
                "min": 1,
                "max": 7,
                "labels": ["not at all", "very"],
            },
        ],
    }


def _rating_means(profile: str) -> tuple[float, float]:
    intensity = {"high_expressivity": 75, "low_expressivity": 30, "fast": 65, "slow": 40}
    natural = {"positive": 5.5, "negative": 3.5, "slow": 3.0}
    return intensity.get(profile, 50.0), natural.get(profile, 4.5)


def _answers(
    rng: np.random.Generator,
    spec: StudySpec,
    profiles: list[str],
    practice: np.ndarray,
    agents: list[str],
) -> dict:
    options = spec.profiles
    out: dict[str, list] = {QUESTION: [], "intensity": [], "naturalness": []}
    for prof, prac, agent in zip(profiles, practice, agents, strict=True):
        if prac or prof not in options:
            out[QUESTION].append(options[rng.integers(len(options))])
        else:
            observer = spec.observer
            if spec.face_accuracy:
                face = agent.split("@", 1)[1]
                observer = Observer(spec.face_accuracy[spec.faces.index(face)])
            p = observer.probabilities(prof, options)
            out[QUESTION].append(options[rng.choice(len(options), p=p)])
        mi, mn = _rating_means(prof)
        out["intensity"].append(float(np.clip(np.round(rng.normal(mi, 12), 1), 0, 100)))
        out["naturalness"].append(int(np.clip(np.round(rng.normal(mn, 1.0)), 1, 7)))
    return out


def write_session(root: Path, spec: StudySpec, index: int, dynamics: dict[str, Dynamics]) -> Path:
    """Write participant ``index`` (0-based) of ``spec`` under ``root``; returns the folder."""
    rng = np.random.default_rng([spec.seed, index])
    pid = f"{index + 1:03d}"
    folder = Path(root) / spec.protocol / f"sub-{pid}" / "ses-1"
    (folder / "profiles").mkdir(parents=True, exist_ok=False)
    faces = spec.faces or ("",)
    main = [(p, f) for p in spec.profiles for f in faces for _ in range(spec.repeats)]
    order = [main[i] for i in rng.permutation(len(main))]
    profiles = ["neutral"] * spec.practice + [p for p, _ in order]
    agents = ["agent_neutral"] * spec.practice + [
        f"{p}@{f}" if f else f"agent_{p}" for p, f in order
    ]
    practice = np.array([1] * spec.practice + [0] * len(main))
    n_trials = len(profiles)
    n_frames = int(round(spec.duration * spec.rate))
    dt = np.where(rng.random((n_trials, n_frames)) < spec.drop_rate, 2.0, 1.0) / spec.rate
    answer_time = rng.uniform(2.0, 6.0, n_trials)
    span = dt.sum(axis=1)
    t0 = 1.0 + np.concatenate([[0.0], np.cumsum(span + answer_time)[:-1]])
    amplitude = rng.uniform(0.4, 1.0)
    trials = np.arange(1, n_trials + 1)
    answers = _answers(rng, spec, profiles, practice, agents)
    rows = {
        "trial": trials,
        "block": np.where(practice == 1, "practice", "main"),
        "practice": practice,
        "profile": profiles,
        "agent": agents,
        "start_time": np.round(t0, 6),
        "end_time": np.round(t0 + span, 6),
        "duration": np.round(span, 6),
        "n_frames": n_frames,
        "dropped_frames": (dt > 1.5 / spec.rate).sum(axis=1),
        "end_reason": "time",
    }
    for q in (QUESTION, *RATINGS):
        rows[q] = answers[q]
        rows[f"{q}_rt"] = np.round(rng.uniform(0.8, 4.0, n_trials), 3)
    pd.DataFrame(rows).to_csv(folder / "trials.csv", index=False)
    if spec.frames:
        m = gestures(rng, n_trials, n_frames, spec.rate, amplitude)
        table = _frames_table(trials, m, dt, t0, [dynamics[p] for p in profiles])
        write_frames(folder / "frames.csv", table)
    events = pd.DataFrame(
        {
            "time": np.round(np.concatenate([t0, t0 + span]), 6),
            "trial": np.concatenate([trials, trials]),
            "kind": ["trial_start"] * n_trials + ["trial_end"] * n_trials,
            "detail": "",
        }
    ).sort_values("time")
    events.to_csv(folder / "events.csv", index=False)
    _write_meta(folder, spec, pid, int((dt > 1.5 / spec.rate).sum()))
    for name in sorted(set(profiles)):
        d = dynamics[name]
        (folder / "profiles" / f"{name}.yaml").write_text(
            yaml.safe_dump(
                {
                    "name": name,
                    "description": "synthetic copy",
                    "emotions": {
                        e: {
                            "inc": d.inc[i],
                            "dec": d.dec[i],
                            "curve": [list(p) for p in d.curves[i]],
                        }
                        for i, e in enumerate(EMOTIONS)
                    },
                },
                sort_keys=False,
            )
        )
    return folder


def _write_meta(folder: Path, spec: StudySpec, pid: str, dropped: int) -> None:
    text = yaml.safe_dump(_protocol(spec), sort_keys=False)
    (folder / "protocol.yaml").write_text(text)
    meta = {
        "status": "complete",
        "participant": pid,
        "session": "1",
        "protocol": {"name": spec.protocol, "sha256": hashlib.sha256(text.encode()).hexdigest()},
        "seed": spec.seed,
        "start": "2026-01-05T09:00:00Z",
        "end": "2026-01-05T09:30:00Z",
        "versions": {"padlab": "synthetic", "psychopy": None, "python": "3"},
        "os": "synthetic",
        "screen": [1920, 1080],
        "refresh_rate": spec.rate,
        "dropped_frames": dropped,
        "input": {"device": "simulated", "calibration": None},
        "counterbalancing": {"cell": 0},
    }
    (folder / "session.json").write_text(json.dumps(meta, indent=2))


def write_study(root: str | Path, spec: StudySpec) -> list[Path]:
    """Write every session of ``spec`` under ``root`` and return their folders.

    Parameters
    ----------
    root : str or Path
        Data folder; sessions go to ``root/<protocol>/sub-NNN/ses-1``.
    spec : StudySpec
        What to generate.

    Returns
    -------
    list of Path
        The session folders, in participant order.
    """
    names = sorted(set(spec.profiles) | {"neutral"})
    dynamics = {n: load_dynamics(n) for n in names}
    return [write_session(Path(root), spec, i, dynamics) for i in range(spec.participants)]
