"""Writing results: CSV tables, summary.json, figures, the report; the terminal table."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from analysis import plots
from analysis.formatting import fmt
from analysis.pipeline import Results
from analysis.report import render_report


def recognition_text(results: Results) -> str:
    """The recognition table as plain text (what ``padlab analyse`` prints).

    Parameters
    ----------
    results : Results
        From :func:`analysis.analyse`.

    Returns
    -------
    str
        Header, one line per profile (n, hits, hit rate, Wilson CI, binomial p, Hu,
        pc), accuracy and kappa, then the notes.
    """
    s = results.summary
    rec = results.tables["recognition"]
    head = (
        f"{'profile':<20} {'n':>5} {'hits':>5} {'hit rate':>8}  {'95% CI (Wilson)':<15} "
        f"{'p binom':>9} {'Hu':>6} {'pc':>6}"
    )
    banner = (
        ["SIMULATED DATA (every session was run by the simulated participant)"]
        if s.get("simulated_only")
        else []
    )
    lines = [
        *banner,
        f"Recognition: question {s['question']!r}, {s['n_trials']} trials, "
        f"{s['n_participants']} participant(s), k = {s['k']} (chance {s['chance']:.3f})",
        head,
        "-" * len(head),
    ]
    for r in rec.itertuples(index=False):
        ci = f"[{r.ci_low:.3f}, {r.ci_high:.3f}]"
        lines.append(
            f"{plots.label(r.profile):<20} {r.n:>5} {r.hits:>5} {r.hit_rate:>8.3f}  "
            f"{ci:<15} {fmt(r.p_binom):>9} {r.hu:>6.3f} {r.pc:>6.3f}"
        )
    kap = s["kappa"]
    lines.append(
        f"overall accuracy {s['accuracy']:.3f}; Cohen's kappa {kap['kappa']:.3f} "
        f"[{kap['ci_low']:.3f}, {kap['ci_high']:.3f}]; binomial tests {s['alternative']}"
    )
    if "ci_low_participants" in kap:
        acc = s["accuracy_participants"]
        lines.append(
            f"resampling participants: accuracy [{fmt(acc['ci_low_participants'])}, "
            f"{fmt(acc['ci_high_participants'])}], kappa "
            f"[{fmt(kap['ci_low_participants'])}, {fmt(kap['ci_high_participants'])}]"
        )
    lines += [f"note: {n}" for n in s["notes"]]
    return "\n".join(lines)


def _jsonable(obj: object) -> object:
    if isinstance(obj, dict):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, (np.integer,)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return None if math.isnan(obj) else float(obj)
    return obj


def figures(results: Results) -> dict[str, Figure]:
    """The report's figures by file stem (Figure objects)."""
    t = results.tables
    figs = {
        "confusion": plots.confusion_heatmap(t["confusion"].set_index("profile")),
        "hit_rates": plots.hit_rates(t["recognition"], results.summary["k"]),
        "hu": plots.hu_plot(t["recognition"], t["recognition_by_participant"]),
    }
    if "ratings" in t:
        s = results.summary
        figs["ratings"] = plots.ratings_plot(
            t["ratings"],
            results.rating_means,
            s.get("scales"),
            s.get("prompts"),
            s.get("question_types"),
        )
    if results.example is not None:
        title = results.example.attrs.get("title", "")
        figs["trajectory"] = plots.trajectory_plot(results.example, f"PAD trajectory: {title}")
        figs["timecourse"] = plots.timecourse_plot(results.example, f"N(t) and C(t): {title}")
    if "amplitude_accuracy" in t and len(t["amplitude_accuracy"]):
        figs["amplitude"] = plots.amplitude_plot(t["amplitude_accuracy"])
    return figs


def write_outputs(results: Results, out: str | Path) -> list[Path]:
    """Write every table (CSV), ``summary.json``, the figures (PNG) and ``report.html``.

    Parameters
    ----------
    results : Results
        From :func:`analysis.analyse`.
    out : str or Path
        Output folder (created if needed; existing files of the same names are replaced).

    Returns
    -------
    list of Path
        The files written.
    """
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name, table in results.tables.items():
        path = out / f"{name}.csv"
        table.to_csv(path, index=False)
        written.append(path)
    path = out / "summary.json"
    path.write_text(json.dumps(_jsonable(results.summary), indent=2) + "\n")
    written.append(path)
    pngs = {}
    for stem, fig in figures(results).items():
        pngs[stem] = plots.save(fig, out / f"{stem}.png")
        written.append(pngs[stem])
    path = out / "report.html"
    path.write_text(render_report(results, pngs), encoding="utf-8")
    written.append(path)
    return written


def recognition_report(path: str | Path, question: str | None = None) -> str:
    """Load the session folder(s) at ``path`` and return the recognition table as text.

    Only ``session.json``, ``protocol.yaml`` and ``trials.csv`` are read (no frames),
    so it is quick enough to call at the end of a session.

    Parameters
    ----------
    path : str or Path
        A session folder or a folder of them.
    question : str, optional
        The choice question (default: the one whose options are the profiles).

    Returns
    -------
    str
        As :func:`recognition_text`.

    Raises
    ------
    DataError
        For unusable input.
    """
    from analysis.load import load
    from analysis.pipeline import analyse

    study = load(path, frames=False, progress=False)
    return recognition_text(analyse(study, question=question, fit=False))
