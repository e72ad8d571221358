"""Paper 1's subband features on the real WAV recordings of data/real/ (repro.experiments.real_recordings)."""

from __future__ import annotations

import hashlib
import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

from repro.emg import aie_aif
from repro.experiments.claims import KINDS, claims_frame
from repro.experiments.real_recordings import (
    REAL_RECORDINGS,
    find_hold,
    finding_sentence,
    real_recordings_claims,
    real_recordings_study,
    trend,
)
from repro.io import Recording, read_recording

REAL = Path(__file__).resolve().parents[1] / "data" / "real"


@pytest.fixture(scope="module")
def study():
    return real_recordings_study()


def test_the_files_are_the_ones_the_readme_names():
    readme = (REAL / "README.md").read_text()
    assert "CC0" in readme and "emckiernan/electrophys" in readme
    for name in REAL_RECORDINGS:
        digest = hashlib.sha256((REAL / name).read_bytes()).hexdigest()
        assert digest in readme, f"{name}: its SHA-256 is not the one data/real/README.md states"


def test_recordings_read_as_the_source_describes():
    for name, fs, seconds in (
        ("S10_EMG_bicep_sustainedMax.wav", 44100, 25.7),
        ("S10_EMG_calf_sustainedMax.wav", 44100, 32.4),
        ("S6_EMG_calf_sustained.wav", 10000, 102.4),
    ):
        rec = read_recording(REAL / name)
        assert rec.fs == fs and rec.n_channels == 1 and rec.source_format == "wav"
        assert rec.duration_s == pytest.approx(seconds, abs=0.05)


def test_trend_matches_scipy_and_its_interval_covers_the_truth():
    rng = np.random.default_rng(0)
    t = np.arange(40.0)
    covered = 0
    for _ in range(400):
        y = 3.0 - 0.05 * t + rng.normal(0, 0.5, t.size)
        fit = trend(t, y)
        covered += fit.low <= -0.05 <= fit.high
    assert 0.92 <= covered / 400 <= 0.98  # a 95 % interval
    ref = stats.linregress(t, y)
    assert fit.slope == pytest.approx(ref.slope) and fit.n == 40
    with pytest.raises(ValueError, match="at least 3"):
        trend([0, 1], [1, 2])


def test_find_hold_on_a_known_contraction():
    fs = 1000.0
    rng = np.random.default_rng(1)
    x = rng.normal(0, 0.01, 20_000)
    x[3000:17000] += rng.normal(0, 1.0, 14_000)
    rec = Recording(x[:, None], np.zeros(x.size, int), fs, Path("synthetic"))
    hold = find_hold(rec)
    assert abs(hold.start - 3500) <= 250 and abs(hold.stop - 16500) <= 250
    with pytest.raises(ValueError, match="no hold"):
        find_hold(replace(rec, emg=rng.normal(0, 1, (3000, 1))))


def test_resampled_features_are_close_to_the_native_ones(study):
    """The low band's AIF moves by less than 1 Hz between the native rate and 200 Hz."""
    low = study.trends[study.trends.band == "low"].pivot(index="recording", columns="rate", values="mean_hz")
    assert np.all(np.abs(low["native"] - low["200 Hz"]) < 1.0)
    assert set(study.windows.fs_hz) == {44100.0, 10000.0, 200.0}


def test_the_sentence_is_held_to_the_numbers(study):
    sentence = finding_sentence(study.trends)
    for r in study.trends[
        (study.trends.rate == "native") & study.trends.band.isin(["low", "median frequency"])
    ].itertuples():
        text = f"{r.slope_hz_per_s:+.3f} [{r.ci_low_hz_per_s:+.3f}, {r.ci_high_hz_per_s:+.3f}]"
        assert text in sentence
    low = study.trends[(study.trends.rate == "native") & (study.trends.band == "low")]
    mdf = study.trends[study.trends.band == "median frequency"]
    expect_low = (
        "falls in none" if not low.falls.any() else ("falls in all" if low.falls.all() else "falls in")
    )
    expect_mdf = (
        "falls in none" if not mdf.falls.any() else ("falls in all" if mdf.falls.all() else "falls in")
    )
    assert re.search(rf"AIF {expect_low}", sentence) and re.search(
        rf"median frequency {expect_mdf}", sentence
    )
    # what the notebook says in words: the median frequency falls in every recording, the low-band AIF in none
    assert mdf.falls.all() and not low.falls.any()
    assert np.all(mdf.slope_hz_per_s.between(-1.2, -0.5)) and np.all(low.slope_hz_per_s.abs() < 0.05)


def test_claims_status_is_the_data(study):
    frame = claims_frame(real_recordings_claims(study.trends))
    assert "finding" in KINDS and len(frame) == 6
    # the median frequency is measured against Sec. 1's cited index; the low band's AIF is ours
    assert (frame.kind == "measured").sum() == 3 and (frame.kind == "finding").sum() == 3
    falls = study.trends[study.trends.rate == "native"].set_index(["recording", "band"]).falls
    for row in frame.itertuples():
        band = "median frequency" if "median-frequency" in row.claim else "low"
        recording = row.claim.split(":")[0]
        assert (row.status == "holds") == bool(falls[(recording, band)])


def test_features_through_the_reader_equal_features_of_the_array():
    rec = read_recording(REAL / "S6_EMG_calf_sustained.wav").resample(200)
    a = aie_aif(rec, window_s=2.0)
    b = aie_aif(rec.emg, 200.0, window_s=2.0)
    assert a.equals(b)
