"""The columnar cache of parsed frames: used when current, renewed when the CSV changes."""

from __future__ import annotations

import hashlib
import os

import pytest

import analysis
from analysis import readers
from analysis.load import ANALYSIS_COLUMNS
from analysis.synthetic import Observer, StudySpec, write_study


@pytest.fixture()
def study(tmp_path):
    write_study(
        tmp_path,
        StudySpec(participants=2, repeats=1, duration=0.5, observer=Observer(0.5), seed=21),
    )
    return tmp_path


def _no_parsing(monkeypatch):
    def fail(*args, **kwargs):
        raise AssertionError("frames.csv was parsed although the cache is current")

    monkeypatch.setattr(readers, "_parse_frames", fail)


def test_second_load_reads_the_cache(study, monkeypatch):
    csv = sorted(study.rglob("frames.csv"))[0]
    digest = hashlib.sha256(csv.read_bytes()).hexdigest()
    first = analysis.load(study, frame_columns=ANALYSIS_COLUMNS)
    st = os.stat(csv)
    cached = csv.parent / "analysis-cache" / f"frames-{st.st_size}-{st.st_mtime_ns}.arrow"
    assert cached.exists()
    _no_parsing(monkeypatch)
    second = analysis.load(study, frame_columns=ANALYSIS_COLUMNS)
    assert second.frames.equals(first.frames)
    assert hashlib.sha256(csv.read_bytes()).hexdigest() == digest  # the CSV is untouched


def test_a_changed_csv_is_parsed_again(study):
    analysis.load(study)
    csv = sorted(study.rglob("frames.csv"))[0]
    lines = csv.read_text().splitlines(keepends=True)
    csv.write_text("".join(lines[:-1]))  # one frame fewer: another size
    study2 = analysis.load(study)
    assert len(list((csv.parent / "analysis-cache").glob("frames-*.arrow"))) == 1
    assert len(study2.frames) == len(analysis.load(study, cache=False).frames)


def test_missing_columns_are_parsed(study, monkeypatch):
    analysis.load(study, frame_columns=ANALYSIS_COLUMNS)  # caches 23 columns
    full = analysis.load(study)  # needs all 36: parses again
    assert full.frames.shape[1] == 2 + 36
    _no_parsing(monkeypatch)
    assert analysis.load(study, frame_columns=ANALYSIS_COLUMNS).frames.shape[1] == 2 + 23


def test_truncated_last_line_note_survives_the_cache(study):
    csv = sorted(study.rglob("frames.csv"))[0]
    with open(csv, "a") as fh:
        fh.write("3,0,1.5")  # a crash mid-line
    first = analysis.load(study)
    second = analysis.load(study)
    note = f"{csv}: dropped a truncated last line"
    assert note in first.notes and note in second.notes
