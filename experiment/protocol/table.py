"""A plan as a readable text table (``padlab plan``)."""

from __future__ import annotations

from experiment.protocol.plan import Plan, PlannedBlock

COLUMNS = ("#", "block", "practice", "agent", "profile", "face", "rep")


def format_plan(plan: Plan) -> str:
    """Header lines (what determined the plan), then one row per trial, breaks marked."""
    cell = f"cell {plan.cell} of {plan.n_cells}" if plan.cell else "none (no Latin-square block)"
    lines = [
        f"protocol:         {plan.protocol} (sha256 {plan.protocol_sha256[:12]})",
        f"participant:      {plan.participant}, session {plan.session}, seed {plan.seed}",
        f"counterbalancing: {cell}",
        *(_block_line(b, plan) for b in plan.blocks),
        "",
    ]
    rows = [COLUMNS] + [
        (
            str(t.index),
            t.block,
            "yes" if t.practice else "no",
            t.agent,
            t.profile,
            t.face,
            str(t.repetition),
        )
        for t in plan.trials
    ]
    widths = [max(len(r[i]) for r in rows) for i in range(len(COLUMNS))]
    for n, row in enumerate(rows):
        cells = [
            c.rjust(w) if i == 0 else c.ljust(w)
            for i, (c, w) in enumerate(zip(row, widths, strict=True))
        ]
        lines.append("  ".join(cells).rstrip())
        if n > 0 and plan.break_after(n):
            lines.append(" " * widths[0] + "  -- break --")
    return "\n".join(lines)


def _block_line(b: PlannedBlock, plan: Plan) -> str:
    practice = any(t.practice for t in plan.trials if t.block_index == b.index)
    how = f"{b.order} order" if b.row is None else f"{b.order}, row {b.row} of {b.n_rows}"
    plural = "" if b.n_trials == 1 else "s"
    return (
        f"block {b.index}:          '{b.name}'{' (practice)' if practice else ''}, "
        f"{b.n_trials} trial{plural}, {how}"
    )
