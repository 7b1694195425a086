"""The simulated participant: explores with a synthetic gesture, answers like an observer.

It is at once the stick (``sample(t)``, read through :class:`SimulatedStick`),
the participant driver the runner asks (continue, end the trial, answer) and
a session observer (it watches the frames to judge the face). All randomness
is seeded by (seed, trial), so a simulated session is the same every time in
fast-forward.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from experiment.devices.sample import ClockDrivenSource, Outages, Sample
from experiment.devices.synthetic import SyntheticGesture
from experiment.protocol.kinds import kind_of
from experiment.record import SessionObserver
from experiment.simulate.decide import Judgement, feature_of, judge
from experiment.simulate.features import observe, replay


@dataclass(frozen=True)
class SimSettings:
    """Timing of the simulated participant (seconds) and its decision noise."""

    noise: float = 0.5  # decision noise, in units of the spread between candidate profiles
    read_time: float = 0.6  # time spent on an instruction screen
    think_time: float = 0.9  # median time to answer a question
    think_spread: float = 0.3  # log-normal sigma of that time
    end_after: float = 3.0  # button-ended trials: explore this long past min_duration


class SimulatedParticipant(SessionObserver):
    """Gesture, judgement and answers of a simulated participant.

    ``models(profile_name)`` must give models of its own (not the ones the
    session displays with): they are used to replay the gesture.
    """

    def __init__(
        self,
        protocol: Any,
        models: Callable[[str], Any],
        clock: Callable[[], float],
        seed: int = 0,
        noise: float | None = None,
        settings: SimSettings | None = None,
    ):
        s = settings or SimSettings()
        self.settings = (
            s
            if noise is None
            else SimSettings(noise, s.read_time, s.think_time, s.think_spread, s.end_after)
        )
        self.protocol = protocol
        self.models = models
        self.clock = clock
        self.seed = int(seed)
        self._gesture: SyntheticGesture | None = None
        self._t0 = 0.0
        self._frames: list[Any] = []
        self._trial: Any = None
        self._judgement: Judgement | None = None
        self._plan: tuple[Any, float] | None = None

    # -- the stick ----------------------------------------------------------------------
    def sample(self, t: float) -> Sample:
        """The stick at session time ``t``: the gesture while exploring, else at rest."""
        if self._gesture is None:
            return Sample(t, 0.0, 0.0, 0.0, 0, True)
        x, y, z = self._gesture.xyz(t - self._t0)
        return Sample(t, x, y, z, 0, True)

    # -- as an observer -----------------------------------------------------------------
    def trial_started(self, trial: Any, profile_name: str) -> None:
        self._trial = trial
        self._frames = []
        self._judgement = None
        self._gesture = SyntheticGesture(_mix(self.seed, trial.index))
        self._t0 = self.clock()

    def frame(self, record: Any) -> None:
        self._frames.append(record)

    def event(self, time: float, trial: int, kind: str, detail: str) -> None:
        if kind == "exploration_end":
            self._gesture = None  # let go of the stick

    # -- as the participant driver ------------------------------------------------------
    def continue_screen(self, inputs: Any, elapsed: float) -> bool:
        return elapsed >= self.settings.read_time

    def end_trial(self, inputs: Any, explored: float) -> bool:
        return explored >= self.protocol.trial.min_duration + self.settings.end_after

    def begin_question(self, state: Any, trial: Any) -> None:
        rng = np.random.default_rng([self.seed, trial.index, hash_text(state.question.id)])
        if self._judgement is None:
            self._judgement = self._judge(rng)
        value = self._decide(state.question, self._judgement, rng)
        s = self.settings
        rt = float(s.think_time * np.exp(s.think_spread * rng.standard_normal()))
        self._plan = (value, max(0.2, rt))

    def respond(self, state: Any, inputs: Any, elapsed: float) -> bool:
        assert self._plan is not None, "respond() before begin_question()"
        value, rt = self._plan
        if elapsed < 0.6 * rt:
            return False
        kind_of(state.question).enter(state, value)
        return elapsed >= rt

    # -- judging ------------------------------------------------------------------------
    def candidates(self) -> dict[str, str]:
        """Profile name of each choice option id (options that name no profile are left out)."""
        out: dict[str, str] = {}
        for q in self.protocol.questions:
            for opt in q.options:
                agent = self.protocol.agents.get(opt.id)
                if agent is not None:
                    out[opt.id] = agent.profile
                elif opt.id in self.protocol.profiles_used:
                    out[opt.id] = opt.id
        if not out:
            out = {p: p for p in self.protocol.profiles_used}
        return out

    def _judge(self, rng: np.random.Generator) -> Judgement:
        frames = self._frames
        m = np.array([(r.pleasure, r.arousal, r.dominance) for r in frames]).reshape(-1, 3)
        dt = np.array([r.dt for r in frames])
        n = np.array([r.n for r in frames]).reshape(-1, 8)
        c = np.array([r.c for r in frames]).reshape(-1, 8)
        protos = {}
        for profile in sorted(set(self.candidates().values())):
            pn, pc = replay(self.models(profile), m, dt)
            protos[profile] = observe(pn, pc)
        return judge(observe(n, c), protos, self.settings.noise, rng)

    def _decide(self, question: Any, j: Judgement, rng: np.random.Generator) -> Any:
        return kind_of(question).simulate(self, question, j, rng)

    # -- the answers of each kind (experiment.protocol.kinds.base.Responder) ---------------------
    def rate(self, question: Any, j: Judgement, rng: np.random.Generator) -> float:
        """A scale answer as a fraction: the judged feature, or around the middle."""
        feature = feature_of(question)
        if feature is None or not j.names:
            return float(np.clip(0.5 + 0.15 * rng.standard_normal(), 0, 1))
        return j.fraction(feature)

    def describe(self, question: Any, j: Judgement) -> str:
        """A text answer: the judgement in words, cut to the question's length."""
        return j.describe()[: question.max_length]

    def choose(self, question: Any, j: Judgement, rng: np.random.Generator) -> int:
        """The option index of the profile judged closest (at random if none is known)."""
        to_profile = self.candidates()
        ids = [o.id for o in question.options]
        mapped = [i for i, oid in enumerate(ids) if oid in to_profile]
        if not mapped or not j.names:
            return int(rng.integers(len(ids)))
        sub = Judgement(
            j.seen,
            tuple(to_profile[ids[i]] for i in mapped),
            np.array([j.prototypes[j.names.index(to_profile[ids[i]])] for i in mapped]),
        )
        best = sub.closest()
        return next(i for i in mapped if to_profile[ids[i]] == best)


class SimulatedStick(ClockDrivenSource):
    """The simulated participant's stick as an AxisSource (evaluated at ``clock()``)."""

    def __init__(
        self,
        participant: SimulatedParticipant,
        clock: Callable[[], float],
        outages: Outages | None = None,
    ):
        super().__init__(clock, outages=outages or Outages())
        self.participant = participant

    def evaluate(self, t: float) -> Sample:
        return self.participant.sample(t)

    def describe(self) -> dict[str, Any]:
        return {
            "kind": "simulated",
            "name": "simulated participant",
            "vid_pid": None,
            "seed": self.participant.seed,
            "calibration": None,
        }


def hash_text(text: str) -> int:
    """A stable small integer for a string (Python's hash() changes between runs)."""
    return int.from_bytes(text.encode("utf-8")[:8].ljust(8, b"\0"), "little") % (2**31)


def _mix(a: int, b: int) -> int:
    return (a * 1_000_003 + b) % (2**31 - 1)
