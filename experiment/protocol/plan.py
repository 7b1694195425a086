"""The trial plan: a pure function of (protocol, participant, session).

The seed used is derived from the protocol's seed, the participant ID and the
session number with SHA-256 (never Python's ``hash()``), and all randomness
comes from ``random.Random(seed).random()``, whose sequence Python guarantees
across versions and machines; shuffles are implemented here on top of it.

Latin-square rows are chosen by the participant *number*: the one group of
digits in the ID (``"007"`` -> 7, ``"P12"`` -> 12). Participant 1 gets row 1,
participant ``k`` row ``(k - 1) mod rows + 1``; the session does not change the
row, only the seed.
"""

from __future__ import annotations

import hashlib
import math
import random
import re
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass

from experiment.files.errors import UsageError
from experiment.protocol.latin import square_for
from experiment.protocol.schema import Block, Protocol

LATIN = ("latin_square", "balanced_latin_square")


@dataclass(frozen=True)
class PlannedTrial:
    """One trial of the plan (``index``, ``block_index``, ``trial_in_block`` are 1-based)."""

    index: int
    block: str
    block_index: int
    trial_in_block: int
    practice: bool
    agent: str
    profile: str
    face: str
    repetition: int  # 1-based repetition of the block's list this trial belongs to


@dataclass(frozen=True)
class PlannedBlock:
    """How one block was ordered: its Latin-square row (1-based) and row count, if any."""

    name: str
    index: int
    order: str
    n_trials: int
    row: int | None = None
    n_rows: int | None = None


@dataclass(frozen=True)
class Plan:
    """The ordered trials of one session, with what determined them."""

    protocol: str
    protocol_sha256: str
    participant: str
    session: int
    seed: int
    cell: int | None  # counterbalancing cell (1-based); None when no block uses a square
    n_cells: int | None  # participants in a complete counterbalancing set
    blocks: tuple[PlannedBlock, ...]
    trials: tuple[PlannedTrial, ...]
    break_every: int = 0

    def break_after(self, index: int) -> bool:
        """Whether a break follows trial ``index`` (1-based).

        Breaks come after every ``break_every``-th non-practice trial, never after the last.
        """
        if self.break_every <= 0 or not 1 <= index < len(self.trials):
            return False
        if self.trials[index - 1].practice:
            return False
        done = sum(1 for t in self.trials[:index] if not t.practice)
        return done % self.break_every == 0


def derive_seed(protocol_seed: int, participant: str, session: int) -> int:
    """The plan's seed: the first 32 bits of SHA-256 of the three inputs."""
    text = f"padlab-plan\0{protocol_seed}\0{participant}\0{session}".encode()
    return int.from_bytes(hashlib.sha256(text).digest()[:4], "big")


def participant_number(participant: str) -> int:
    """The number in a participant ID (its one group of digits); UsageError otherwise."""
    groups = re.findall(r"\d+", participant)
    if len(groups) != 1:
        found = "no digits" if not groups else f"{len(groups)} groups of digits"
        raise UsageError(
            f"participant ID '{participant}' has {found}; a Latin-square order picks the row "
            "from the participant number, so the ID needs exactly one number (like 7, 007 or P07)"
        )
    return int(groups[0])


def make_plan(protocol: Protocol, participant: str, session: int = 1) -> Plan:
    """The trial list for ``participant`` in ``session`` (same inputs, same plan)."""
    participant = str(participant)
    if not participant.strip():
        raise UsageError("the participant ID is empty")
    if isinstance(session, bool) or not isinstance(session, int) or session < 1:
        raise UsageError(f"the session must be a whole number >= 1, found {session!r}")
    seed = derive_seed(protocol.seed, participant, session)
    sizes = [len(_square(b)) for b in protocol.blocks if b.order in LATIN]
    n_cells = math.lcm(*sizes) if sizes else None
    cell = (participant_number(participant) - 1) % n_cells + 1 if n_cells else None
    planned: list[PlannedBlock] = []
    trials: list[PlannedTrial] = []
    for k, block in enumerate(protocol.blocks, start=1):
        order, row, n_rows = _order_block(block, seed, k, cell)
        planned.append(PlannedBlock(block.name, k, block.order, len(order), row, n_rows))
        for j, (label, rep) in enumerate(order, start=1):
            agent = protocol.agents[label]
            trials.append(
                PlannedTrial(
                    len(trials) + 1,
                    block.name,
                    k,
                    j,
                    block.practice,
                    label,
                    agent.profile,
                    agent.face,
                    rep,
                )
            )
    return Plan(
        protocol.name,
        protocol.sha256,
        participant,
        session,
        seed,
        cell,
        n_cells,
        tuple(planned),
        tuple(trials),
        protocol.instructions.break_every,
    )


def _square(block: Block) -> tuple[tuple[int, ...], ...]:
    return square_for(block.order, len(block.agents))


def _order_block(
    block: Block, seed: int, k: int, cell: int | None
) -> tuple[list[tuple[str, int]], int | None, int | None]:
    """[(agent label, repetition)] in order, and the Latin row used (1-based) and row count."""
    reps = range(1, block.repetitions + 1)
    if block.order in LATIN:
        assert cell is not None  # a protocol with a Latin block always has cells
        square = _square(block)
        row = (cell - 1) % len(square)
        sequence = [block.agents[i] for i in square[row]]
        return [(label, r) for r in reps for label in sequence], row + 1, len(square)
    if block.order == "fixed":
        return [(label, r) for r in reps for label in block.agents], None, None
    rng = random.Random(_block_seed(seed, k, block.name))
    if block.constraints.no_immediate_repeat:
        labels = spread_shuffle(list(block.agents) * block.repetitions, rng)
    else:
        labels = shuffle(list(block.agents) * block.repetitions, rng)
    return _number_repetitions(labels), None, None


def _block_seed(seed: int, k: int, name: str) -> int:
    text = f"padlab-block\0{seed}\0{k}\0{name}".encode()
    return int.from_bytes(hashlib.sha256(text).digest()[:8], "big")


def _number_repetitions(labels: Sequence[str]) -> list[tuple[str, int]]:
    """Pair each label with its occurrence count so far (1 for the first time, ...)."""
    seen: Counter[str] = Counter()
    out = []
    for label in labels:
        seen[label] += 1
        out.append((label, seen[label]))
    return out


def _below(rng: random.Random, n: int) -> int:
    """A uniform integer in ``range(n)`` from ``rng.random()`` only (stable across Pythons)."""
    return min(int(rng.random() * n), n - 1)


def shuffle(items: list[str], rng: random.Random) -> list[str]:
    """Fisher-Yates shuffle (a new list)."""
    out = list(items)
    for i in range(len(out) - 1, 0, -1):
        j = _below(rng, i + 1)
        out[i], out[j] = out[j], out[i]
    return out


def spread_shuffle(items: list[str], rng: random.Random) -> list[str]:
    """A random order with no item twice in a row (the loader has checked it is possible).

    Each step draws among the items that keep the rest arrangeable, weighted by how many
    of each remain.
    """
    counts = Counter(items)
    names = sorted(counts)  # a stable order, whatever the input order
    out: list[str] = []
    last = None
    for _ in range(len(items)):
        options = [n for n in names if counts[n] and n != last and _feasible(counts, n)]
        if not options:
            raise ValueError("no order without immediate repetition exists")
        name = _weighted(rng, options, [counts[n] for n in options])
        counts[name] -= 1
        out.append(name)
        last = name
    return out


def _weighted(rng: random.Random, options: list[str], weights: list[int]) -> str:
    pick = _below(rng, sum(weights))
    for name, w in zip(options, weights, strict=True):
        if pick < w:
            return name
        pick -= w
    return options[-1]


def _feasible(counts: Counter[str], first: str) -> bool:
    """Whether, after placing ``first``, the remaining items can avoid repeats."""
    rest = counts.copy()
    rest[first] -= 1
    total = sum(rest.values())
    if total == 0:
        return True
    most = max(rest.values())
    if most > (total + 1) // 2:
        return False
    # With an odd total and one item at the limit, that item must come next.
    return not (total % 2 == 1 and most == (total + 1) // 2 and rest[first] == most)
