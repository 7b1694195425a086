"""The self-contained HTML report: every table, every figure (embedded), and methods."""

from __future__ import annotations

import base64
import html
from pathlib import Path

import pandas as pd

from analysis.formatting import fmt
from analysis.pipeline import Results

_CSS = """
body { font: 14px/1.45 system-ui, sans-serif; max-width: 1100px; margin: 2em auto;
       padding: 0 1em; color: #222; }
h1 { font-size: 1.6em; } h2 { margin-top: 2em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.6em 0; font-size: 12px; }
th, td { border: 1px solid #ddd; padding: 2px 6px; text-align: right; }
th { background: #f3f3f3; } td:first-child, th:first-child { text-align: left; }
img { max-width: 100%; display: block; margin: 0.8em 0; }
.note { color: #8a4b00; }
.methods p { text-align: justify; }
.banner { background: #fff3cd; border: 2px solid #d39e00; padding: 0.6em; font-weight: bold; }
details summary { cursor: pointer; color: #0645ad; }
"""

#: (table name, section title, caption). Tables not listed are appended at the end.
_TABLES = (
    (
        "recognition",
        "Recognition per profile",
        "Pooled over participants: presentations n, hits, raw hit rate with Wilson 95 % interval, "
        "exact binomial p against 1/k, Wagner's Hu and its chance proportion pc (pooled: trials "
        "treated as independent); *_participants: 95 % percentile intervals from a bootstrap over "
        "participants.",
    ),
    ("confusion", "Confusion matrix (counts)", "Rows: profile presented; columns: answer."),
    ("confusion_percent", "Confusion matrix (row %)", ""),
    (
        "hu_tests",
        "Hu against chance across participants",
        "Paired t-test of asin(sqrt(Hu)) against asin(sqrt(pc)), radians, "
        "one pair per participant.",
    ),
    (
        "dimensions",
        "Recognition by dimension",
        "within: answered with either pole; d': pole b as signal, log-linear correction.",
    ),
    (
        "mixed_model",
        "Mixed-effects logistic regression (maximum likelihood)",
        "correct ~ profile + (1 | participant) on the logit scale: estimates, Wald SEs and 95 % "
        "intervals, z-test p; method says how each row was obtained (a separated level has no "
        "number); probability: predicted P(correct) for a typical participant.",
    ),
    (
        "sessions",
        "Sessions: how each was run",
        "Input kind, renderer and clock from session.json; simulated: run by the simulated "
        "participant; the protocol's name and the sha256 of its file.",
    ),
    ("recognition_by_participant", "Recognition per participant", ""),
    ("binomial_by_participant", "Binomial tests per participant", ""),
    ("ratings", "Ratings per profile", "Mean of participant means with a t 95 % interval."),
    (
        "rating_poles",
        "Ratings: the two poles of each dimension",
        "Paired t-test and Wilcoxon signed-rank test across participants (two-sided).",
    ),
    (
        "exploration_by_profile",
        "Exploration and dynamics by profile",
        "Means and SDs over trials of per-trial metrics.",
    ),
    (
        "amplitude_accuracy",
        "Recognition against gesture amplitude",
        "Accuracy per quartile of the mean distance from the centre (trials pooled).",
    ),
    (
        "profile_fits",
        "Profiles fitted from the logged N and C",
        "inc/dec: largest observed rate (a lower bound where *_reached* is false); curve: "
        "Bézier control points fitted on the frames where the rate limit was not active; "
        "curve_flag: the range of N the curve is identified on; noise_c: noise SD on C "
        "estimated from the log (tolerances scale with it).",
    ),
)
_LONG = 40  # tables longer than this are folded
_FIGURES = (
    ("confusion", "Confusion matrix, row percentages (fixed 0–100 % scale)."),
    ("hit_rates", "Raw hit rates with Wilson 95 % intervals; dashed line: chance 1/k."),
    ("hu", "Wagner's Hu: pooled (bars), per participant (points), chance pc (orange)."),
    ("ratings", "Ratings: participant means (points), mean ± 95 % CI."),
    ("amplitude", "Accuracy per quartile of gesture amplitude (Wilson 95 % CI)."),
    ("trajectory", "PAD trajectory of one trial in three projections."),
    ("timecourse", "Activation N (dashed) and displayed C (solid) during the same trial."),
)


def _table_html(df: pd.DataFrame, percent: bool = False) -> str:
    number = "{:.1f}".format if percent else fmt
    body = df.to_html(index=False, float_format=number, na_rep="–", border=0, escape=True)
    if len(df) > _LONG:
        return f"<details><summary>{len(df)} rows (click to show)</summary>{body}</details>"
    return body


def _img(path: Path, alt: str) -> str:
    data = base64.b64encode(Path(path).read_bytes()).decode("ascii")
    return f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{data}">'


def _boot(s: dict) -> str:
    b = s.get("bootstrap") or {}
    return f"{b['resamples']} resamples, seed {b['seed']}" if b else "not computed: one participant"


def methods(results: Results) -> str:
    """The methods paragraphs: how every number in the report was computed."""
    s = results.summary
    alt = "two-sided" if s["alternative"] == "two-sided" else "one-sided (above chance)"
    paras = [
        f"Recognition was analysed on the forced-choice question <b>{html.escape(s['question'])}"
        f"</b> ({html.escape(s['question_chosen'])}), {s['n_trials']} answered "
        f"trials from {s['n_participants']} participants, k = {s['k']} answer options. The "
        "confusion matrix counts, for each presented profile (rows), how often each option "
        "was answered (columns). A profile's raw hit rate is its hits over its presentations, "
        "with a 95 % Wilson score interval (statsmodels <code>proportion_confint</code>, "
        f"method 'wilson'), tested against chance 1/k = {s['chance']:.3f} with an exact "
        f"binomial test ({alt}; scipy <code>binomtest</code>), pooled over participants — "
        "which treats trials as independent — and per participant.",
        "Because a participant's trials are not independent, hit rates, overall accuracy, "
        "Hu and κ also have 95 % intervals from a participant-cluster bootstrap: participants "
        "were resampled with replacement (" + _boot(s) + "), each resample's pooled confusion "
        "matrix recomputed, and the 2.5 and 97.5 percentiles taken (percentile bootstrap); "
        "these columns end in <code>_participants</code>.",
        "Raw hit rates reward answering one option often. Wagner's (1993) unbiased hit rate "
        "Hu<sub>i</sub> = n<sub>ii</sub>² / (n<sub>i·</sub> n<sub>·i</sub>) — the hit rate "
        "times the precision of answer i — corrects for that bias; its chance value is "
        "p<sub>c,i</sub> = (n<sub>i·</sub>/N)(n<sub>·i</sub>/N). Hu is 0 for a profile whose "
        "answer was never given. Hu and p<sub>c</sub> were computed from each participant's "
        "own confusion matrix, arcsine-square-root transformed (asin √p, radians) and compared "
        f"with a paired t-test across participants (scipy <code>ttest_rel</code>, {alt}).",
        "Cohen's κ (statsmodels <code>cohens_kappa</code>) measures agreement between presented "
        "and answered category beyond chance, over the union of profiles and options. By "
        "dimension (expressivity, speed, valence), a dimension counts as recognised when the "
        "answer is either of its poles (chance = 2/k, binomial test as above); the pole within "
        "a dimension is scored as a yes/no task on the trials answered with one of its poles, "
        "with the second pole as signal: d′ = z(H) − z(F) with the log-linear correction "
        "(Hautus 1995: 0.5 added to each count, 1 to each total), pooled and per participant "
        "(one-sample t-test of the participants' d′ against 0).",
        "The mixed-effects logistic regression correct ~ profile + (1 | participant) was "
        "fitted by maximum likelihood, the participant intercept integrated out by adaptive "
        "Gauss–Hermite quadrature (15 points per participant), profiles coded against the "
        "first one; standard errors from the inverse Hessian, Wald 95 % intervals and z tests "
        "on the logit scale; the participant SD's interval is Wald on the log scale. A level "
        "answered all correctly (or all wrongly) has an infinite estimate (separation): it is "
        "reported as such and left out of the fit. When the SD is estimated at 0 the model is "
        "an ordinary logistic regression; when the fit does not converge, a GEE "
        "(exchangeable working correlation, cluster-robust SEs) is reported instead. It is "
        "skipped below five participants.",
        "Slider and Likert ratings were averaged within participant and profile; the table "
        "gives the mean of the participant means with a Student t 95 % interval; the two "
        "poles of each dimension were compared across participants with a paired t-test and "
        "a Wilcoxon signed-rank test (two-sided).",
        "From frames.csv, per trial: path length (summed distance between successive PAD "
        "points), mean and maximum distance from the centre, seconds within 0.1 of the centre "
        "and in each octant (named after its corner emotion), peak N and peak C per emotion, "
        "apex gain (peak C / peak N), response lag (the lag in [0, 3] s maximising the "
        "cross-correlation of mean-removed N and C) and attack and decay estimates (the "
        "largest rise and fall of C per frame divided by 6·dt, i.e. in the profile's inc/dec "
        "units; equal to them when the rate limit was reached, lower bounds otherwise). "
        "Recognition against gesture amplitude pools trials into quartiles of the mean "
        "distance; the Spearman correlation uses one point per participant.",
        "Each profile's dynamics were fitted from the logged N and C of its trials: inc and "
        "dec as the largest observed rates (flagged as reached when at least three frames "
        "sit on the bound); the curve as a cubic Bézier, least squares on the frames where "
        "the rate limit was not active (there C = B(N) exactly), identified for N up to the "
        "largest N observed (n_max); rmse_c compares C re-simulated from the logged N with "
        "the logged C. No correction for multiple comparisons was applied; all p values "
        "are unadjusted.",
    ]
    return "".join(f"<p>{p}</p>" for p in paras)


def render_report(results: Results, pngs: dict[str, Path]) -> str:
    """The report as one HTML string; ``pngs`` maps figure stems to PNG files to embed."""
    s = results.summary
    kap = s["kappa"]
    parts = [
        f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>"
        f"<title>PADlab analysis</title><style>{_CSS}</style></head><body>",
        "<h1>PADlab analysis report</h1>",
        *(
            [
                "<p class='banner'>SIMULATED DATA: every session was run by the simulated "
                "participant (a demo or pilot). These numbers are not from people.</p>"
            ]
            if s.get("simulated_only")
            else []
        ),
        f"<p>{s['n_sessions']} session(s), {s['n_participants']} participants, "
        f"{s['n_trials']} answered trials. Overall accuracy <b>{s['accuracy']:.3f}</b> "
        f"(chance {s['chance']:.3f}); Cohen's κ = <b>{kap['kappa']:.3f}</b> "
        f"[{kap['ci_low']:.3f}, {kap['ci_high']:.3f}].</p>",
    ]
    if s["notes"]:
        parts.append(
            "<h2>Notes</h2><ul>"
            + "".join(f"<li class='note'>{html.escape(n)}</li>" for n in s["notes"])
            + "</ul>"
        )
    parts.append("<h2>Figures</h2>")
    for stem, caption in _FIGURES:
        if stem in pngs:
            parts.append(
                f"<figure>{_img(pngs[stem], caption)}<figcaption>{html.escape(caption)}"
                "</figcaption></figure>"
            )
    shown = set()
    for name, title, caption in _TABLES:
        if name in results.tables:
            shown.add(name)
            parts.append(
                f"<h2>{html.escape(title)}</h2><p>{html.escape(caption)}</p>"
                f"{_table_html(results.tables[name], name.endswith('percent'))}"
            )
    for name, table in results.tables.items():
        if name not in shown and name != "trial_metrics":
            parts.append(f"<h2>{html.escape(name)}</h2>{_table_html(table)}")
    if "trial_metrics" in results.tables:
        n = len(results.tables["trial_metrics"])
        parts.append(
            f"<h2>Per-trial metrics</h2><p>{n} rows × "
            f"{results.tables['trial_metrics'].shape[1]} columns, in "
            "<code>trial_metrics.csv</code> (too wide to show here).</p>"
        )
    parts.append(f"<h2>Methods</h2><div class='methods'>{methods(results)}</div>")
    parts.append("</body></html>")
    return "\n".join(parts)
