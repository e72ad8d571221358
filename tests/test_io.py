"""The MYO reader on the real recording in data/ and on malformed files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from repro.io import MYO_GESTURES, Recording, SkippedFileWarning, read_emg_csv, read_myo, read_myo_session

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


# --------------------------------------------------------------------------------------------
# defects of real folders: BOM, labels, underscores, overflow; empty files in a session
# --------------------------------------------------------------------------------------------


def test_utf8_bom_is_accepted(tmp_path):
    p = tmp_path / "bom.txt"
    p.write_bytes(b"\xef\xbb\xbf" + (GOOD * 3).encode())
    rec = read_myo(p)
    assert rec.emg.shape == (3, 8) and rec.emg[0].tolist() == [1, 2, 3, 4, 5, 6, 7, 8]


def test_spaces_around_fields_are_accepted(tmp_path):
    rec = read_myo(_write(tmp_path, "1, 2, 3, 4, 5, 6, 7, 8, 7\n" * 2))
    assert rec.emg[1].tolist() == [1, 2, 3, 4, 5, 6, 7, 8] and rec.labels.tolist() == [7, 7]


@pytest.mark.parametrize(
    "line,match",
    [
        ("1,2,3,4,5,6,7,8,8", "line 3: the label must be a MYO gesture 0-7, got 8"),
        ("1,2,3,4,5,6,7,8,99", "line 3: the label must be a MYO gesture 0-7, got 99"),
        ("1,2,3,4,5,6,7,8," + "1" + "0" * 30, "line 3: the label must be a MYO gesture 0-7, got 1e[+]30"),
        ("1,2,3,4,5,6,7,8,1e30", "line 3: fields must be integers"),
        ("1,2,3,4,5,6,7,8,1_0", "line 3: fields must be integers"),
        ("1_0,2,3,4,5,6,7,8,0", "line 3: fields must be integers"),
        ("1,2,3,4,5,6,7,8,\u0661", "line 3: fields must be integers"),
        ("1,2,3,4,5,6,7," + "9" * 40 + ",0", r"line 3: EMG values must lie in \[-128, 127\]"),
    ],
)
def test_bad_labels_and_digits_are_rejected(tmp_path, line, match):
    path = _write(tmp_path, GOOD * 2 + line + "\n" + GOOD)
    with pytest.raises(ValueError, match=match):
        read_myo(path)


def test_not_text_and_bad_path_types(tmp_path):
    p = tmp_path / "0.txt"
    p.write_bytes(b"\xff\xfe\x00\x01garbage")
    with pytest.raises(ValueError, match="not a text file"):
        read_myo(p)
    with pytest.raises(TypeError, match="path"):
        read_myo(3.0)
    with pytest.raises(TypeError, match="directory"):
        read_myo_session(None)
    with pytest.raises(TypeError, match="strict"):
        read_myo_session(MYO, strict="yes")


def _session_copy(tmp_path, *, empty=(), extra=None):
    d = tmp_path / "session"
    d.mkdir()
    for f in MYO.glob("*.txt"):
        (d / f.name).write_bytes(b"" if int(f.stem) in empty else f.read_bytes())
    for name, data in (extra or {}).items():
        (d / name).write_bytes(data)
    return d


def test_session_skips_an_empty_file_with_a_warning_naming_it(tmp_path):
    d = _session_copy(tmp_path, empty=(3,))
    with pytest.warns(SkippedFileWarning, match=r"skipped .*3\.txt: .*empty file") as caught:
        session = read_myo_session(d)
    assert len(caught) == 1
    assert sorted(session) == [0, 1, 2, 4, 5, 6, 7]
    np.testing.assert_array_equal(session[7].emg, read_myo(MYO / "7.txt").emg)
    with pytest.raises(ValueError, match=r"3\.txt holds no samples"):
        read_myo_session(d, strict=True)


def test_session_skips_each_unreadable_file(tmp_path):
    d = _session_copy(
        tmp_path, extra={"8.txt": b"", "9.txt": b"\xff\xfe\x00", "10.txt": b"1,2\n", "notes.txt": b"x"}
    )
    with pytest.warns(SkippedFileWarning) as caught:
        session = read_myo_session(d)
    skipped = sorted(str(w.message).split(":")[0].rsplit("/", 1)[-1] for w in caught)
    assert skipped == ["10.txt", "8.txt", "9.txt"]
    assert sorted(session) == list(range(8))


def test_session_of_only_bad_files_raises(tmp_path):
    d = tmp_path / "bad"
    d.mkdir()
    (d / "1.txt").write_text("")
    with pytest.warns(SkippedFileWarning), pytest.raises(ValueError, match="none of its"):
        read_myo_session(d)
    (d / "1.txt").unlink()
    with pytest.raises(ValueError, match="no <number>.txt"):
        read_myo_session(d)


# --------------------------------------------------------------------------------------------
# read_emg_csv: exports of other amplifiers
# --------------------------------------------------------------------------------------------


def test_csv_with_header_and_time_column(tmp_path):
    t = np.arange(500) / 1000.0
    x = np.column_stack([np.sin(2 * np.pi * 80 * t), 0.5 * np.cos(2 * np.pi * 60 * t)])
    p = tmp_path / "delsys.csv"
    lines = ["X[s],EMG 1 (mV),EMG 2 (mV)"] + [f"{a:.6f},{b:.9f},{c:.9f}" for a, (b, c) in zip(t, x)]
    p.write_text("\n".join(lines) + "\n")
    rec = read_emg_csv(p, fs=1000)
    assert isinstance(rec, Recording) and rec.channels == ("EMG 1 (mV)", "EMG 2 (mV)")
    np.testing.assert_allclose(rec.emg, x, atol=1e-9)
    assert rec.fs == 1000.0 and rec.labels.tolist() == [0] * 500
    assert read_emg_csv(p, 1000, columns=["EMG 2 (mV)"]).emg.shape == (500, 1)
    assert read_emg_csv(p, 1000, columns=2).channels == ("EMG 2 (mV)",)
    with pytest.raises(ValueError, match="fs=2000 Hz does not match the time column 'X\\[s\\]'"):
        read_emg_csv(p, fs=2000)
    with pytest.raises(ValueError, match="columns: .* no column 'EMG 3'"):
        read_emg_csv(p, 1000, columns=["EMG 3"])
    with pytest.raises(ValueError, match="columns: index 5"):
        read_emg_csv(p, 1000, columns=[5])


def test_tsv_without_header_bom_and_semicolons(tmp_path):
    p = tmp_path / "amp.tsv"
    p.write_bytes(b"\xef\xbb\xbf" + b"1\t2\n3\t4\n5\t6\n")
    rec = read_emg_csv(p, fs=500)
    assert rec.channels == ("1", "2") and rec.emg.tolist() == [[1, 2], [3, 4], [5, 6]]
    q = tmp_path / "amp.csv"
    q.write_text("a;b;label\n1,5;2;0\n3;4;1\n")
    with pytest.raises(ValueError, match="line 2: column 'a' must be a finite number, got '1,5'"):
        read_emg_csv(q, fs=500)
    q.write_text("a;b;label\n1.5;2;0\n3;4;1\n")
    rec = read_emg_csv(q, fs=500, label_column="label")
    assert rec.channels == ("a", "b") and rec.labels.tolist() == [0, 1]


def test_myo_file_as_csv_reads_the_same(tmp_path):
    p = tmp_path / "myo.csv"
    p.write_bytes((MYO / "2.txt").read_bytes())
    rec = read_emg_csv(p, fs=200, label_column=8)
    myo = read_myo(MYO / "2.txt")
    np.testing.assert_array_equal(rec.emg, myo.emg.astype(float))
    np.testing.assert_array_equal(rec.labels, myo.labels)


@pytest.mark.parametrize(
    "text,match",
    [
        ("", "no samples"),
        ("a,b\n", "header but no samples"),
        ("a,b\n1,2\n3\n", "line 3: expected 2"),
        ("a,b\n1,nan\n", "line 2: column 'b' must be a finite number"),
        ("a,b\n1,inf\n", "line 2: column 'b' must be a finite number"),
        ("a,b\n1,\n", "line 2: column 'b' must be a finite number"),
        ("a,b\n1,1_0\n", "line 2: column 'b' must be a finite number"),
        ("t,a\n0,1\n0,2\n", "does not match the time column 't'"),
    ],
)
def test_csv_bad_content_names_line_and_column(tmp_path, text, match):
    p = tmp_path / "x.csv"
    p.write_text(text)
    with pytest.raises(ValueError, match=match):
        read_emg_csv(p, fs=100)


def test_csv_fs_is_required_and_checked(tmp_path):
    p = tmp_path / "x.csv"
    p.write_text("1,2\n3,4\n")
    with pytest.raises(TypeError):
        read_emg_csv(p)  # no default: the rate is stated, never guessed
    for bad in (0, -1, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="fs"):
            read_emg_csv(p, fs=bad)
    with pytest.raises(TypeError, match="fs"):
        read_emg_csv(p, fs="200")
    with pytest.raises(ValueError, match="delimiter"):
        read_emg_csv(p, fs=1, delimiter="ab")
