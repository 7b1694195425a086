"""A plan as a readable text table (``padlab plan``)."""

from __future__ import annotations

from experiment.protocol.plan import Plan

COLUMNS = ("#", "block", "practice", "agent", "profile", "face", "rep")


def format_plan(plan: Plan) -> str:
    """Header lines (what determined the plan), then one row per trial, breaks marked."""
    lines = [
        f"protocol {plan.protocol} (sha256 {plan.protocol_sha256[:12]})  "
        f"participant {plan.participant}  session {plan.session}",
        f"seed {plan.seed}  " + (f"counterbalancing cell {plan.cell} of {plan.n_cells}"
                                 if plan.cell else "no counterbalancing square"),
    ]
    for b in plan.blocks:
        how = b.order if b.row is None else f"{b.order}, row {b.row} of {b.n_rows}"
        lines.append(f"block {b.index} '{b.name}': {b.n_trials} trial(s), {how}")
    rows = [COLUMNS] + [
        (str(t.index), t.block, "yes" if t.practice else "no", t.agent, t.profile, t.face,
         str(t.repetition))
        for t in plan.trials
    ]
    widths = [max(len(r[i]) for r in rows) for i in range(len(COLUMNS))]
    lines.append("")
    for n, row in enumerate(rows):
        cells = [c.rjust(w) if i == 0 else c.ljust(w)
                 for i, (c, w) in enumerate(zip(row, widths, strict=True))]
        lines.append("  ".join(cells).rstrip())
        if n > 0 and plan.break_after(n):
            lines.append(" " * widths[0] + "  -- break --")
    return "\n".join(lines)
