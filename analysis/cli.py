"""``padlab analyse PATH --out DIR [--question ID]``: the command's work, minus argparse."""

from __future__ import annotations

import sys
from pathlib import Path

from analysis.errors import DataError
from analysis.progress import Stages


def run(
    path: str,
    out: str,
    question: str | None = None,
    alternative: str = "two-sided",
    practice: bool = False,
    fit: bool = True,
    include_simulated: bool = False,
    by: tuple[str, ...] = (),
) -> int:
    """Load, analyse, write every output under ``out`` and print the recognition table.

    Returns the exit code: 0 on success, 2 on unusable input (message on stderr).
    """
    from analysis.load import load
    from analysis.outputs import recognition_text, write_outputs
    from analysis.pipeline import analyse

    stages = Stages(True)
    try:
        stages("loading")
        study = load(path, practice=practice, frames="stream", include_simulated=include_simulated)
        results = analyse(
            study, question=question, alternative=alternative, fit=fit, by=by, progress=True
        )
    except DataError as exc:
        print(f"padlab analyse: {exc}", file=sys.stderr)
        return 2
    stages("writing tables, figures and report.html")
    try:
        written = write_outputs(results, out)
    except OSError as exc:
        print(
            f"padlab analyse: {exc.filename or out}: cannot write the outputs "
            f"({exc.strerror or exc})",
            file=sys.stderr,
        )
        return 2
    print(recognition_text(results))
    print(f"\nwrote {len(written)} files to {Path(out)} (open {Path(out) / 'report.html'})")
    return 0
