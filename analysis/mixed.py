"""Mixed-effects logistic regression ``correct ~ profile + (1 | participant)``.

Fitted with statsmodels' ``BinomialBayesMixedGLM.fit_vb`` — variational Bayes,
so the results are approximate posterior means and standard deviations, not
maximum-likelihood estimates. Profiles are treatment-coded against the first
presented profile.
"""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
from scipy.special import expit

MIN_PARTICIPANTS = 5


def mixed_model(answers: pd.DataFrame, presented: tuple[str, ...]
                ) -> tuple[pd.DataFrame | None, str]:
    """Fit the model; returns (table, note). The table is None when it was skipped.

    Table columns: ``term, post_mean, post_sd, ci_low, ci_high, probability``,
    where the interval is mean ± 1.96 sd on the logit scale and ``probability``
    the predicted P(correct) for a typical participant (random effect 0). The last
    row is the participants' standard deviation (logit scale).
    """
    n_part = answers["participant"].nunique()
    if n_part < MIN_PARTICIPANTS:
        return None, (f"mixed model skipped: {n_part} participant(s), at least "
                      f"{MIN_PARTICIPANTS} needed")
    if answers["correct"].nunique() < 2:
        return None, "mixed model skipped: every answer was correct (or every one wrong)"
    from statsmodels.genmod.bayes_mixed_glm import BinomialBayesMixedGLM

    data = pd.DataFrame({
        "correct": answers["correct"].astype(float).to_numpy(),
        "profile": pd.Categorical(answers["profile"], categories=list(presented)),
        "participant": answers["participant"].astype(str).to_numpy(),
    })
    model = BinomialBayesMixedGLM.from_formula(
        "correct ~ C(profile)", {"participant": "0 + C(participant)"}, data)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fit = model.fit_vb()
    names = [n.replace("C(profile)[T.", "").rstrip("]") for n in model.exog_names]
    mean, sd = np.asarray(fit.fe_mean), np.asarray(fit.fe_sd)
    prob = expit(mean[0] + np.concatenate([[0.0], mean[1:]]))
    rows = [(("(intercept: " + presented[0] + ")") if i == 0 else name, mean[i], sd[i],
             mean[i] - 1.96 * sd[i], mean[i] + 1.96 * sd[i], prob[i])
            for i, name in enumerate(names)]
    vm, vs = float(fit.vcp_mean[0]), float(fit.vcp_sd[0])
    rows.append(("participant SD", np.exp(vm), np.nan, np.exp(vm - 1.96 * vs),
                 np.exp(vm + 1.96 * vs), np.nan))
    cols = ["term", "post_mean", "post_sd", "ci_low", "ci_high", "probability"]
    note = (f"mixed model fitted by variational Bayes on {len(data)} trials from "
            f"{n_part} participants")
    return pd.DataFrame(rows, columns=cols), note
