"""The MYO reader on the real recording in data/ and on malformed files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from repro.io import MYO_GESTURES, read_myo, read_myo_session

ROOT = Path(__file__).resolve().parents[1]
MYO = ROOT / "data" / "myo-readings-12345-1"


def test_read_real_fist_recording():
    rec = read_myo(MYO / "7.txt")
    assert rec.emg.dtype == np.int8 and rec.emg.shape == (11935, 8)
    assert rec.fs == 200.0 and rec.duration_s == pytest.approx(59.675)
    assert set(np.unique(rec.labels)) == {0, 7}
    first = (MYO / "7.txt").read_text().splitlines()[0]
    assert rec.emg[0].tolist() + [int(rec.labels[0])] == [int(v) for v in first.split(",")]
    segs = rec.segments(7)
    assert len(segs) == 6  # six 5 s fist contractions
    assert all(4.5 < (s.stop - s.start) / rec.fs < 5.5 for s in segs)
    assert np.all(rec.labels[segs[0]] == 7)
    # contraction is louder than rest on the whole armband
    active = np.concatenate([rec.emg[s] for s in segs]).astype(float)
    assert active.std() > 2 * rec.emg[rec.labels == 0].astype(float).std()


def test_read_session_and_license_kept():
    session = read_myo_session(MYO)
    assert sorted(session) == list(range(8))
    assert set(MYO_GESTURES) == set(session)
    assert set(np.unique(session[0].labels)) == {0}
    assert "MIT License" in (MYO / "LICENSE").read_text()


def _write(tmp_path, text):
    p = tmp_path / "bad.txt"
    p.write_text(text)
    return p


GOOD = "1,2,3,4,5,6,7,8,0\n"


@pytest.mark.parametrize(
    "line,match",
    [
        ("1,2,3,4,5,6,7,0", "line 3: expected 9"),
        ("1,2,3,4,5,6,7,8,9,0", "line 3: expected 9"),
        ("1,2,x,4,5,6,7,8,0", "line 3: fields must be integers"),
        ("1,2,3.5,4,5,6,7,8,0", "line 3: fields must be integers"),
        ("1,2,300,4,5,6,7,8,0", r"line 3: EMG values must lie in \[-128, 127\]"),
        ("1,2,3,4,5,6,7,-129,0", r"line 3: EMG values"),
        ("1,2,3,4,5,6,7,8,-1", "line 3: the label"),
    ],
)
def test_malformed_line_names_the_line(tmp_path, line, match):
    path = _write(tmp_path, GOOD * 2 + line + "\n" + GOOD)
    with pytest.raises(ValueError, match=match):
        read_myo(path)


def test_empty_and_missing_files(tmp_path):
    with pytest.raises(ValueError, match="no samples"):
        read_myo(_write(tmp_path, ""))
    with pytest.raises(ValueError, match="line 2: empty line"):
        read_myo(_write(tmp_path, GOOD + "\n" + GOOD))
    with pytest.raises(FileNotFoundError):
        read_myo(tmp_path / "missing.txt")
    with pytest.raises(FileNotFoundError):
        read_myo_session(tmp_path / "nowhere")
    with pytest.raises(ValueError, match="fs"):
        read_myo(_write(tmp_path, GOOD), fs=0)


def test_trailing_newline_optional(tmp_path):
    a = read_myo(_write(tmp_path, GOOD * 3))
    b = read_myo(_write(tmp_path, (GOOD * 3).rstrip("\n")))
    np.testing.assert_array_equal(a.emg, b.emg)
    assert a.emg.shape == (3, 8)
