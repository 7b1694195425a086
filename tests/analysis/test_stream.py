"""Streaming the frames one session at a time gives the in-memory results."""

from __future__ import annotations

import os

import numpy as np
import pandas as pd
import pytest

import analysis
from analysis import aggregate, fitmerge, readers, stream
from analysis.aggregate import fit_parts
from analysis.bezier import bezier_eval
from analysis.contract import EMOTIONS
from analysis.fit import fit_arrays
from analysis.fitmerge import ProfileAccumulator
from analysis.segments import segment, take_rows
from analysis.sketch import RowSample, TopSet, top_of
from analysis.synthetic import Observer, StudySpec, write_study
from analysis.trialmetrics import frame_arrays
from tests.analysis.test_fit import TRUE, _log, _sweeps


def _in_memory(root) -> analysis.Results:
    return analysis.analyse(analysis.load(root, frame_columns=analysis.ANALYSIS_COLUMNS))


def _same_tables(a: analysis.Results, b: analysis.Results) -> None:
    assert sorted(a.tables) == sorted(b.tables)
    for name in a.tables:
        x, y = a.tables[name], b.tables[name]
        if name == "profile_fits":
            # rmse_c re-simulates other check trials (one per session instead of 40 spread
            # over all): on these clean logs both stay below the 1e-3 of test_fit.py
            # (measured: at most 8.8e-5 in memory, 1.2e-4 streamed).
            assert (x["rmse_c"] < 1e-3).all() and (y["rmse_c"] < 1e-3).all()
            x, y = x.drop(columns="rmse_c"), y.drop(columns="rmse_c")
        pd.testing.assert_frame_equal(x, y, check_exact=False, rtol=1e-9, obj=name)


def test_streamed_equals_in_memory(frames_study):
    # The study is small: every usable frame is in the sample and nothing is thinned,
    # so every table is the in-memory one to 1e-9 (rmse_c aside, see above).
    memory = _in_memory(frames_study)
    streamed = analysis.analyse(frames_study)  # a path: load(frames="stream")
    _same_tables(memory, streamed)
    assert sorted(memory.notes) == sorted(streamed.notes)
    as_text = {"participant": str, "session": str}  # categories: all sessions' or one's
    pd.testing.assert_frame_equal(memory.example.astype(as_text), streamed.example.astype(as_text))
    assert memory.example.attrs["title"] == streamed.example.attrs["title"]


def test_rerun_reads_the_aggregates_and_parses_nothing(frames_study, monkeypatch):
    first = analysis.analyse(frames_study)

    def fail(*args, **kwargs):
        raise AssertionError("a session was aggregated again although its cache is current")

    monkeypatch.setattr("analysis.stream._compute", fail)
    monkeypatch.setattr(readers, "_parse_frames", fail)
    again = analysis.analyse(frames_study)
    _same_tables(first, again)
    fits = list(frames_study.rglob("profile-fits-*.arrow"))
    assert len(fits) == 1


def test_the_cached_fits_are_keyed_by_the_fit_version(frames_study, monkeypatch):
    # A changed fit (issue #12's noise bands) must not be served the old fits from the cache.
    analysis.analyse(frames_study)  # every aggregate cached
    study = analysis.load(frames_study, frames="stream")
    path = stream.fits_cache_path(study)
    monkeypatch.setattr(stream, "FIT_VERSION", stream.FIT_VERSION + 1)
    other = stream.fits_cache_path(study)
    assert path is not None and other is not None
    assert path.parent == other.parent and path.name != other.name


def test_frames_out_of_order_give_the_in_memory_tables(tmp_path):
    # The streamed path orders each session's rows itself (segments.session_segments); the
    # in-memory path sorts all frames (segments.segment): the same tables either way.
    spec = StudySpec(participants=6, repeats=2, duration=3.0, observer=Observer(0.7), seed=11)
    write_study(tmp_path, spec)  # the frames_study fixture's spec, written afresh
    csv = sorted(tmp_path.rglob("frames.csv"))[1]
    header, *rows = csv.read_text().splitlines(keepends=True)
    np.random.default_rng(1).shuffle(rows)
    csv.write_text(header + "".join(rows))
    _same_tables(_in_memory(tmp_path), analysis.analyse(tmp_path))


def test_a_changed_session_is_aggregated_again(tmp_path):
    write_study(
        tmp_path,
        StudySpec(participants=2, repeats=1, duration=0.5, observer=Observer(0.5), seed=21),
    )
    analysis.analyse(tmp_path)
    frames = sorted(tmp_path.rglob("frames.csv"))[0]
    before = sorted(p.name for p in frames.parent.glob("analysis-cache/aggregates-*"))
    st = os.stat(frames)
    os.utime(frames, ns=(st.st_atime_ns, st.st_mtime_ns + 10**9))
    analysis.analyse(tmp_path)
    after = sorted(p.name for p in frames.parent.glob("analysis-cache/aggregates-*"))
    assert len(before) == len(after) == 1 and before != after


def test_load_refuses_an_unknown_frames_mode(frames_study):
    with pytest.raises(ValueError, match="frames must be True, False or 'stream'"):
        analysis.load(frames_study, frames="all")


def _split_fit(sd: float) -> tuple[pd.DataFrame, pd.DataFrame, ProfileAccumulator]:
    """12 trials of 30 s (noise of SD ``sd`` on C) fitted in memory, and as 6 "sessions" of
    2 trials merged."""
    rng = np.random.default_rng(5)
    df = _log(_sweeps(12, 1800, rng), np.full((12, 1800), 1 / 60), TRUE)
    for e in EMOTIONS:
        df[f"c_{e}"] = df[f"c_{e}"] + rng.normal(0, sd, len(df)) if sd else df[f"c_{e}"]
    frames, seg = segment(df)
    n, c, dt = frame_arrays(frames)
    acc = ProfileAccumulator()
    for k in range(6):
        rows, sub = take_rows(seg, (np.arange(len(seg.starts)) // 2) == k)
        acc.add(fit_parts(n[rows], c[rows], dt[rows], sub, np.full(2, "p"))["p"])
    return fit_arrays(n, c, dt, seg), acc.fit(), acc


@pytest.mark.parametrize("sd", [0.0, 1e-4])
def test_merged_fit_with_thinning_matches_the_in_memory_fit(monkeypatch, sd):
    # The limits are lowered so that each session is sampled (every 4th frame), the merged
    # sample thinned twice more and the extremes truncated: the approximate branches.
    monkeypatch.setattr(aggregate, "SAMPLE_ROWS", 1000)
    monkeypatch.setattr(aggregate, "TOP_ROWS", 64)
    monkeypatch.setattr(fitmerge, "SAMPLE_LIMIT", 2500)
    monkeypatch.setattr(fitmerge, "TOP_LIMIT", 128)
    memory, streamed, acc = _split_fit(sd)
    assert acc.sample.size() <= 2500 and acc.sample.step == 4
    # The rates agree within 1 % (the in-memory fit is within 3 % of the truth with noise,
    # tests/analysis/test_fit.py), "reached" decisions are equal, the noise SD within 10 %
    # (a median of ~1,300 instead of ~21,000 second differences), n_max exactly.
    assert streamed["inc"].to_numpy() == pytest.approx(memory["inc"].to_numpy(), rel=0.01)
    assert streamed["dec"].to_numpy() == pytest.approx(memory["dec"].to_numpy(), rel=0.01)
    assert streamed["inc_reached"].tolist() == memory["inc_reached"].tolist()
    assert streamed["dec_reached"].tolist() == memory["dec_reached"].tolist()
    assert streamed["noise_c"].to_numpy() == pytest.approx(
        memory["noise_c"].to_numpy(), rel=0.1, abs=1e-7
    )
    assert streamed["n_max"].tolist() == memory["n_max"].tolist()
    # The curves agree within 0.001 over the range of N explored (both are within 3e-4 of
    # the truth, measured, clean or with noise since the noise bands of issue #12), the
    # counts of curve frames within 1 % (clean; measured 0.8 %) or 2 % (noise: the steps
    # within the bounds' noise bands are counted from the sample; measured 1.2 %).
    for a, b, top in zip(memory["curve"], streamed["curve"], memory["n_max"], strict=True):
        pa_, pb = (
            np.array([[float(v) for v in p.strip("()").split(",")] for p in s.split(") (")])
            for s in (a, b)
        )
        grid = np.linspace(0, top, 201)
        assert np.abs(bezier_eval(pa_, grid) - bezier_eval(pb, grid)).max() < 1e-3
    assert streamed["n_curve_frames"].to_numpy() == pytest.approx(
        memory["n_curve_frames"].to_numpy(), rel=0.02 if sd else 0.01
    )


def test_row_sample_stays_bounded_and_evenly_spaced():
    sample = RowSample(limit=100)
    for k in range(50):
        sample.add({"i": np.arange(k * 40, (k + 1) * 40)}, 1.0)
    # 2,000 rows into at most 100: every 32nd row is kept (2,000 / 32 = 62.5 rows).
    assert sample.size() <= 100 and sample.step == 32
    assert np.all(np.diff(sample.column("i")) == 32)
    assert sample.column("weight").sum() == pytest.approx(2000, rel=0.03)


def test_top_set_is_exact_above_its_floor():
    rng = np.random.default_rng(1)
    values = [rng.normal(size=300) for _ in range(40)]
    top = TopSet(limit=50)
    for v in values:
        keep, rows, floor = top_of(v, {"v": v}, 20)
        top.add(keep, rows, floor)
    truth = np.sort(np.concatenate(values))[::-1]
    assert len(top.value) <= 50 and top.top == truth[0]
    threshold = truth[9]  # the ten largest values
    assert top.complete_above(threshold)
    assert np.sort(top.value[top.value >= threshold])[::-1].tolist() == truth[:10].tolist()
    assert not top.complete_above(truth[200])
