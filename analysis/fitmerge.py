"""The profile fit of :mod:`analysis.fit`, from session aggregates instead of all frames.

:class:`ProfileAccumulator` merges the :class:`~analysis.aggregate.ProfilePart` of each
session (memory bounded whatever the number of sessions) and :meth:`ProfileAccumulator.fit`
follows :func:`analysis.fit.fit_emotion` step by step:

* ``n_max``, the largest rate and the number of usable steps are exact;
* the frames on a rate bound come from the per-emotion extremes, exact whenever the bound's
  tolerance lies above their floor (else counted from the weighted sample);
* the noise SD (a median of second differences), the median dt, and the curve (medians in
  64 bins of N over the frames off the bounds) come from the evenly spaced frame sample —
  which is every usable frame while a study is small, so then the fit is the in-memory
  fit's exactly (on large studies the in-memory fit samples 50,000 frames too);
* ``rmse_c`` re-simulates one check trial per session (at most 40, evenly spread) instead
  of 40 trials evenly spread over all of them.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from analysis.aggregate import Extremes, ProfilePart
from analysis.contract import EMOTIONS
from analysis.dynamics import padded
from analysis.fit import (
    EmotionFit,
    _basis,
    band_threshold,
    clean_tolerance,
    curve_on,
    fit_curve,
    fit_table,
    no_curve_note,
    noisy,
    simulate_c,
)
from analysis.segments import Segments
from analysis.sketch import RowSample, TopSet

SAMPLE_LIMIT = 65_536
TOP_LIMIT = 4_096
CHECK_TRIALS = 40
FIT_VERSION = 2  # bump when the fit changes: cached profile fits are then computed again


@dataclass
class CheckTrials:
    """At most ``2 * CHECK_TRIALS`` trials, evenly spread over those offered."""

    trials: list[tuple[int, dict[str, np.ndarray]]] = field(default_factory=list)
    offered: int = 0
    stride: int = 1

    def add(self, trial: dict[str, np.ndarray]) -> None:
        if self.offered % self.stride == 0:
            self.trials.append((self.offered, trial))
        self.offered += 1
        if len(self.trials) > 2 * CHECK_TRIALS:
            self.stride *= 2
            self.trials = [(i, t) for i, t in self.trials if i % self.stride == 0]

    def chosen(self) -> list[dict[str, np.ndarray]]:
        """Up to CHECK_TRIALS of the kept trials, evenly spread."""
        which = np.unique(np.linspace(0, len(self.trials) - 1, CHECK_TRIALS).astype(int))
        return [self.trials[i][1] for i in which]


@dataclass(frozen=True)
class Bound:
    """A rate bound: its estimate, the threshold above which a step sits on it, and how
    many steps do; the threshold above which a step is no curve sample (``band``, lower on
    a noisy log: :func:`analysis.fit.band_threshold`), and how many steps are."""

    rate: float
    threshold: float
    count: int
    band: float
    band_count: int


def _noise(d2: np.ndarray) -> float:
    values = d2[np.isfinite(d2)]
    return float(1.4826 * np.median(values) / np.sqrt(6.0)) if len(values) else 0.0


def _bound(top: TopSet, r: np.ndarray, w: np.ndarray, rate_noise: float) -> Bound:
    """:func:`analysis.fit._rate_bound` on the extremes ``top`` and the sampled rates ``r``."""
    peak = top.top
    if not peak > 0:
        return Bound(np.nan, np.inf, 0, np.inf, 0)
    is_noisy = noisy(peak, rate_noise)
    threshold = peak - 4.0 * rate_noise if is_noisy else peak - clean_tolerance(peak)
    if top.complete_above(threshold):
        on = top.value[top.value >= threshold]
        rate = float(np.median(on)) if is_noisy else peak
    else:
        on_s = r >= threshold
        rate = peak
        if is_noisy:
            rate = float(np.median(r[on_s] if on_s.any() else top.value[top.value >= threshold]))
    band = band_threshold(rate, peak, rate_noise)
    return Bound(rate, threshold, _count(top, r, w, threshold), band, _count(top, r, w, band))


def _count(top: TopSet, r: np.ndarray, w: np.ndarray, threshold: float) -> int:
    """How many steps have a rate at or above ``threshold``: exact from the extremes when
    they are complete there, else from the weighted sample."""
    if top.complete_above(threshold):
        return int((top.value >= threshold).sum())
    return int(round(w[r >= threshold].sum()))


def _lagging(
    top: TopSet,
    bound: Bound,
    lags: np.ndarray,
    sample_on: np.ndarray,
    sample_lags: np.ndarray,
    w: np.ndarray,
) -> bool:
    """At least three steps on the bound lag the fitted curve."""
    on = top.value >= bound.threshold
    k = int(lags[on].sum())
    if k >= 3 or top.complete_above(bound.threshold):
        return k >= 3
    return float(w[sample_on & sample_lags].sum()) >= 3


@dataclass
class ProfileAccumulator:
    """The merged fit parts of one profile over the sessions streamed so far."""

    sample: RowSample = field(default_factory=lambda: RowSample(SAMPLE_LIMIT))
    up: list[TopSet] = field(default_factory=lambda: [TopSet(TOP_LIMIT) for _ in EMOTIONS])
    down: list[TopSet] = field(default_factory=lambda: [TopSet(TOP_LIMIT) for _ in EMOTIONS])
    count: int = 0
    n_max: np.ndarray = field(default_factory=lambda: np.full(len(EMOTIONS), -np.inf))
    checks: CheckTrials = field(default_factory=CheckTrials)

    def add(self, part: ProfilePart) -> None:
        """Merge one session's part."""
        self.sample.add(part.sample, float(part.stride))
        for sets, ext in ((self.up, part.up), (self.down, part.down)):
            for i, top in enumerate(sets):
                top.add(_column(ext, i)[0], _column(ext, i)[1], float(ext.floor[i]))
        self.count += part.count
        self.n_max = np.maximum(self.n_max, part.n_max)
        self.checks.add(part.check)

    def fit(self, degree: int = 3) -> pd.DataFrame:
        """The profile's fit table (as :func:`analysis.fit.fit_arrays` writes it)."""
        cols = {k: self.sample.column(k) for k in ("n", "c", "r", "d2", "dt", "weight")}
        fits = [self._emotion(cols, i, e, degree) for i, e in enumerate(EMOTIONS)]
        sim = logged = None
        if degree <= 3:
            sim, logged = self._check(fits)
        return fit_table(fits, sim, logged)

    def _emotion(self, cols: dict[str, np.ndarray], i: int, name: str, degree: int) -> EmotionFit:
        n, c = (cols[k][:, i].astype(np.float64) for k in ("n", "c"))
        r, w, dt = cols["r"][:, i], cols["weight"], cols["dt"]
        noise = _noise(cols["d2"][:, i])
        step = 6.0 * float(np.median(dt)) if len(dt) else 0.1
        rate_noise = noise * np.sqrt(2.0) / step
        up = _bound(self.up[i], r, w, rate_noise)
        down = _bound(self.down[i], -r, w, rate_noise)
        on_up, on_down = r >= up.threshold, -r >= down.threshold
        band_up, band_down = r >= up.band, -r >= down.band
        free = ~band_up & ~band_down
        n_max = float(self.n_max[i])
        if self.count - up.band_count - down.band_count < 2 or free.sum() < 2:
            note = no_curve_note((self.up[i].top, self.down[i].top), noise, rate_noise)
            return EmotionFit(
                name, up.rate, False, down.rate, False, (), n_max, 0, np.nan, noise, note
            )
        pts, rmse = fit_curve(n[free], c[free], degree)
        lag = max(5e-4, 3.0 * noise)
        basis = _basis(degree)
        top_u, top_d = self.up[i], self.down[i]
        inc_ok = _lagging(
            top_u,
            up,
            curve_on(pts, top_u.rows["n"], basis) - top_u.rows["c"] > lag,
            on_up,
            curve_on(pts, n, basis) - c > lag,
            w,
        )
        dec_ok = _lagging(
            top_d,
            down,
            top_d.rows["c"] - curve_on(pts, top_d.rows["n"], basis) > lag,
            on_down,
            c - curve_on(pts, n, basis) > lag,
            w,
        )
        n_free = self.count - up.band_count - down.band_count
        if not (inc_ok and dec_ok):
            free = ~(band_up & inc_ok) & ~(band_down & dec_ok)
            n_free = self.count - up.band_count * inc_ok - down.band_count * dec_ok
            pts, rmse = fit_curve(n[free], c[free], degree)
        curve = tuple((round(float(x), 4), round(float(y), 4)) for x, y in pts)
        return EmotionFit(
            name, up.rate, inc_ok, down.rate, dec_ok, curve, n_max, int(n_free), rmse, noise
        )

    def _check(self, fits: list[EmotionFit]) -> tuple[np.ndarray, np.ndarray]:
        trials = self.checks.chosen()
        lengths = np.array([len(t["dt"]) for t in trials], dtype=np.int64)
        starts = np.cumsum(lengths) - lengths
        seg = Segments(starts, lengths, pd.DataFrame(index=range(len(trials))))
        n, c, dt = (np.concatenate([t[k] for t in trials]) for k in ("n", "c", "dt"))
        return simulate_c(fits, n, dt, c, seg), padded(c, starts, lengths)


def _column(ext: Extremes, i: int) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    return ext.value[:, i], {"n": ext.n[:, i], "c": ext.c[:, i]}
