"""repro.io.read_recording on every format: round trips through each format's own writer, real XDF
files, damaged files (one error naming the file), resampling, and the command line on each format."""

from __future__ import annotations

import datetime
import shutil
import warnings
from pathlib import Path

import edfio
import ezc3d
import numpy as np
import pandas as pd
import pytest
from scipy import signal
from scipy.io import wavfile

from repro.cli import main
from repro.emg import aie_aif
from repro.io import (
    MAX_CSV_COLUMNS,
    Recording,
    RecordingWarning,
    detect_format,
    read_emg_csv,
    read_recording,
    xdf_streams,
)

XDF = Path(__file__).resolve().parent / "data" / "xdf"
FS = 2000.0


@pytest.fixture(scope="module")
def truth():
    """3 channels of band-limited noise plus tones, 8 s at 2 kHz, in microvolts (about +-300)."""
    rng = np.random.default_rng(7)
    n = int(8 * FS)
    sos = signal.butter(4, [20, 400], btype="bandpass", fs=FS, output="sos")
    x = signal.sosfiltfilt(sos, rng.standard_normal((n, 3)), axis=0)
    x = 100 * x / x.std(axis=0) + 30 * np.sin(2 * np.pi * 4.0 * np.arange(n) / FS)[:, None]
    return np.clip(x, -900, 900)


def _edf(path, x, bdf=False):
    cls = edfio.BdfSignal if bdf else edfio.EdfSignal
    signals = [
        cls(x[:, c], FS, label=f"EMG{c + 1}", physical_dimension="uV", physical_range=(-1000, 1000))
        for c in range(3)
    ]
    edf = (edfio.Bdf if bdf else edfio.Edf)(
        signals,
        starttime=datetime.time(9, 30, 0),
        recording=edfio.Recording(startdate=datetime.date(2024, 5, 6)),
    )
    edf.write(path)
    return path


def _c3d(path, x=None):
    c = ezc3d.c3d()
    c["parameters"]["POINT"]["RATE"]["value"] = [100]
    c["data"]["points"] = np.ones((4, 1, 160 if x is None else x.shape[0] // 20))  # 20 analog samples a frame
    c["parameters"]["POINT"]["LABELS"]["value"] = ["marker"]
    if x is not None:
        c["parameters"]["ANALOG"]["RATE"]["value"] = [FS]
        c["parameters"]["ANALOG"]["LABELS"]["value"] = ["EMG1", "EMG2", "EMG3"]
        c["parameters"]["ANALOG"]["UNITS"]["value"] = ["uV"] * 3
        c["data"]["analogs"] = x.T[None, :, :]
    c.write(str(path))
    return path


def _features(x, fs):
    return aie_aif(np.asarray(x, float), fs, window_s=2.0)


@pytest.mark.parametrize("kind", ["edf", "bdf"])
def test_edf_and_bdf_round_trip_within_their_quantisation(tmp_path, truth, kind):
    p = _edf(tmp_path / f"x.{kind}", truth, bdf=kind == "bdf")
    rec = read_recording(p)
    step = 2000 / (2**24 - 1 if kind == "bdf" else 2**16 - 1)  # physical range / digital range
    assert detect_format(p) == kind and rec.source_format == kind and rec.fs == FS
    assert rec.channels == ("EMG1", "EMG2", "EMG3") and rec.units == ("uV",) * 3
    assert np.abs(rec.emg - truth).max() <= step / 2 + 1e-9
    assert rec.start_time == datetime.datetime(2024, 5, 6, 9, 30) or kind == "bdf"
    a, b = _features(rec.emg, FS), _features(truth, FS)
    np.testing.assert_allclose(a.aie, b.aie, rtol=1e-2)  # DESA masks a few other samples
    np.testing.assert_allclose(a.aif, b.aif, rtol=1e-2)
    assert read_recording(p, channels=["EMG3", 0]).channels == ("EMG3", "EMG1")


def test_c3d_round_trip_within_float32(tmp_path, truth):
    rec = read_recording(_c3d(tmp_path / "x.c3d", truth))
    assert rec.source_format == "c3d" and rec.fs == FS and rec.channels == ("EMG1", "EMG2", "EMG3")
    np.testing.assert_allclose(rec.emg, truth, rtol=0, atol=1e-4)  # float32 of values below 1000
    np.testing.assert_allclose(_features(rec.emg, FS).aie, _features(truth, FS).aie, rtol=1e-5)


@pytest.mark.parametrize("dtype", [np.int16, np.int32, np.float32])
def test_wav_round_trip_int16_int32_float(tmp_path, truth, dtype):
    data = (
        truth.astype(dtype)
        if dtype == np.float32
        else np.round(truth * (1 if dtype == np.int16 else 1000)).astype(dtype)
    )
    p = tmp_path / "x.wav"
    wavfile.write(p, int(FS), data)
    rec = read_recording(p)
    assert rec.source_format == "wav" and rec.fs == FS and rec.emg.shape == (truth.shape[0], 3)
    np.testing.assert_array_equal(rec.emg, data.astype(float))  # PCM and float32 are stored exactly
    assert rec.units == (("full scale",) if dtype == np.float32 else ("counts",)) * 3
    scale = 1000 if dtype == np.int32 else 1
    np.testing.assert_allclose(_features(rec.emg / scale, FS).aie, _features(truth, FS).aie, rtol=2e-2)


def test_csv_round_trip_and_features(tmp_path, truth):
    p = tmp_path / "x.csv"
    t = np.arange(truth.shape[0]) / FS
    pd.DataFrame({"time_s": t, **{f"EMG{c + 1}": truth[:, c] for c in range(3)}}).to_csv(
        p, index=False, float_format="%.17g"
    )
    rec = read_recording(p, fs=FS)
    np.testing.assert_array_equal(rec.emg, truth)
    pd.testing.assert_frame_equal(aie_aif(rec, window_s=2.0), _features(truth, FS), rtol=1e-12)
    with pytest.raises(ValueError, match="fs is required"):
        read_recording(p)


def test_ragged_export_reads_each_sensor_and_checks_only_the_chosen(tmp_path):
    """A Delsys-like export: a time column per sensor, EMG at 1000 Hz, a goniometer at 50 Hz."""
    t_emg, t_gon = np.arange(4000) / 1000, np.arange(200) / 50
    emg, gon = np.sin(2 * np.pi * 60 * t_emg), np.cos(t_gon)
    col = lambda v, n: [f"{a:.9g}" for a in v] + [""] * (n - len(v))  # noqa: E731
    frame = {
        "X[s]": col(t_emg, 4000),
        "EMG 1": col(emg, 4000),
        "X[s].1": col(t_gon, 4000),
        "Gonio": col(gon, 4000),
    }
    p = tmp_path / "trigno.csv"
    lines = ["X[s],EMG 1,X[s],Gonio"] + [",".join(r) for r in zip(*frame.values())]
    p.write_text("\n".join(lines) + "\n")
    rec = read_recording(p, fs=1000, channels=[0])
    np.testing.assert_allclose(rec.emg[:, 0], emg, atol=1e-8)
    gonio = read_recording(p, fs=50, channels=["Gonio"])
    assert gonio.emg.shape == (200, 1)
    with pytest.raises(ValueError, match="different lengths"):
        read_recording(p, fs=1000)
    with pytest.raises(ValueError, match="does not match the time column 'X\\[s\\]'"):
        read_recording(p, fs=1000, channels=["Gonio"])  # its own time column says 50 Hz
    assert (
        main(
            [
                "features",
                str(p),
                "--fs",
                "1000",
                "--channel",
                "1",
                "--band",
                "low",
                "-o",
                str(tmp_path / "f.csv"),
            ]
        )
        == 0
    )


def test_csv_of_100000_columns_and_the_width_limit(tmp_path):
    x = np.random.default_rng(0).standard_normal((2, 100_000))
    p = tmp_path / "wide.csv"
    p.write_text(
        ",".join(f"c{i}" for i in range(100_000))
        + "\n"
        + "\n".join(",".join(map(repr, r.tolist())) for r in x)
    )
    rec = read_emg_csv(p, 100)
    np.testing.assert_array_equal(rec.emg, x)
    q = tmp_path / "wider.csv"
    q.write_text(",".join(["1"] * (MAX_CSV_COLUMNS + 1)) + "\n")
    with pytest.raises(ValueError, match="MAX_CSV_COLUMNS"):
        read_emg_csv(q, 100)


# --------------------------------------------------------------------------------------------
# XDF: real LabRecorder files
# --------------------------------------------------------------------------------------------


def test_xdf_minimal_values_and_timestamps():
    rec = read_recording(XDF / "minimal.xdf")
    assert rec.source_format == "xdf" and rec.fs == 10.0 and rec.emg.shape == (9, 3)
    np.testing.assert_array_equal(rec.emg[1:5, 0], [12, 13, 14, 15])  # the README's table
    np.testing.assert_allclose(np.diff(rec.timestamps), 0.1, atol=1e-9)


def test_xdf_empty_streams_are_skipped_by_default_and_refused_by_name():
    rows = {r["name"]: r["samples"] for r in xdf_streams(XDF / "empty_streams.xdf")}
    assert rows["Empty data stream: test stream 0 counter"] == 0
    rec = read_recording(XDF / "empty_streams.xdf")
    assert rec.channels == ("ch:00",) and rec.emg[:, 0].tolist() == list(range(10))
    assert rec.start_time == datetime.datetime(2025, 1, 31, 0, 21, 17, tzinfo=datetime.UTC)
    with pytest.raises(ValueError, match="holds no samples"):
        read_recording(XDF / "empty_streams.xdf", stream="Empty data stream: test stream 0 counter")
    with pytest.raises(ValueError, match="text markers"):
        read_recording(XDF / "empty_streams.xdf", stream="ctrl")


def test_xdf_clock_reset_gives_increasing_timestamps():
    with pytest.warns(RecordingWarning, match="gap"):
        rec = read_recording(XDF / "clock_resets.xdf", stream="EEG", fs=100)
    assert rec.emg.shape == (27815, 8) and np.all(np.diff(rec.timestamps) > 0)
    import pyxdf

    raw, _ = pyxdf.load_xdf(
        str(XDF / "clock_resets.xdf"), select_streams=[{"type": "EEG"}], synchronize_clocks=False
    )
    assert np.min(np.diff(raw[0]["time_stamps"])) < -600_000  # unsynchronised, the LSL clock runs backwards
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RecordingWarning)
        assert read_recording(XDF / "clock_resets.xdf").channels == rec.channels  # the only numeric stream


def test_xdf_truncated_last_chunk_is_read_and_a_broken_chunk_is_refused(tmp_path):
    raw = (XDF / "clock_resets.xdf").read_bytes()
    cut = tmp_path / "cut.xdf"
    cut.write_bytes(raw[: len(raw) - 20_000])
    with pytest.warns(RecordingWarning, match="cut short"):
        rec = read_recording(cut, stream="EEG", fs=100)
    assert 20_000 < rec.emg.shape[0] < 27815
    broken = bytearray(raw)
    broken[1371] = 7  # the length field of the fifth chunk (a samples chunk) now claims 7 bytes
    (tmp_path / "broken.xdf").write_bytes(bytes(broken))
    with pytest.raises(ValueError, match=r"broken.xdf: broken chunk at byte 1371"):
        read_recording(tmp_path / "broken.xdf", stream="EEG")


# --------------------------------------------------------------------------------------------
# damaged files
# --------------------------------------------------------------------------------------------


def _bad_files(tmp_path, truth) -> dict:
    good = _edf(tmp_path / "good.edf", truth)
    raw = good.read_bytes()
    (tmp_path / "short_header.edf").write_bytes(raw[:200])
    (tmp_path / "cut_header.edf").write_bytes(raw[:600])
    bdf = _edf(tmp_path / "good.bdf", truth, bdf=True).read_bytes()
    (tmp_path / "count.bdf").write_bytes(bdf[:236] + b"9       " + bdf[244:])
    (tmp_path / "short.bdf").write_bytes(bdf[:-100])
    wavfile.write(tmp_path / "empty.wav", 1000, np.zeros((0, 2), np.int16))
    _c3d(tmp_path / "points.c3d")
    t = np.arange(100) / 500.0
    pd.DataFrame({"time": t, "emg": np.sin(t)}).to_csv(tmp_path / "timed.csv", index=False)
    b = bytearray((XDF / "clock_resets.xdf").read_bytes())
    b[1371] = 7
    (tmp_path / "broken.xdf").write_bytes(bytes(b))
    return {
        "short_header.edf": "truncated header",
        "cut_header.edf": "truncated header",
        "count.bdf": "states 9 data records",
        "short.bdf": "states 8 data records",
        "empty.wav": "holds no frames",
        "points.c3d": "no analog channels",
        "timed.csv": "does not match the time column",
        "broken.xdf": "broken chunk",
    }


def test_bad_files_raise_one_error_naming_the_file(tmp_path, truth):
    for name, match in _bad_files(tmp_path, truth).items():
        with pytest.raises(ValueError, match=match) as info:
            read_recording(tmp_path / name, fs=1000 if name.endswith(".csv") else None)
        assert str(tmp_path / name) in str(info.value), name


def test_bad_files_exit_2_from_the_command_line_and_write_nothing(tmp_path, truth, capsys):
    for name in _bad_files(tmp_path, truth):
        out = tmp_path / f"{name}.out.csv"
        csv = name.endswith(".csv")
        files = [str(tmp_path / name)] if csv else [str(tmp_path / "good.edf"), str(tmp_path / name)]
        code = main(["features", *files, *(["--fs", "1000"] if csv else []), "-o", str(out)])
        err = capsys.readouterr().err.strip().splitlines()
        assert code == 2 and len(err) == 1 and ": error: " in err[0] and name in err[0], (name, err)
        assert not out.exists(), name


# --------------------------------------------------------------------------------------------
# resampling
# --------------------------------------------------------------------------------------------


def test_resample_keeps_a_tone_and_removes_what_would_alias():
    fs = 44100.0
    t = np.arange(int(4 * fs)) / fs
    x = np.sin(2 * np.pi * 30 * t) + np.sin(2 * np.pi * 160 * t)  # 160 Hz is above 200 Hz's Nyquist
    rec = Recording(x[:, None], np.zeros(t.size, int), fs, Path("tone.wav")).resample(200)
    assert rec.fs == 200.0 and rec.emg.shape == (800, 1)
    y = rec.emg[100:-100, 0]
    ref = np.sin(2 * np.pi * 30 * np.arange(800)[100:-100] / 200)
    assert np.abs(y - ref).max() < 0.02  # 30 Hz kept, the 160 Hz tone (alias at 40 Hz) filtered out
    with pytest.raises(ValueError, match="nearest rate"):
        rec.resample(200 * np.pi)


def test_resample_matches_scipy_and_keeps_timestamps():
    rng = np.random.default_rng(3)
    x = rng.standard_normal((1000, 2))
    rec = Recording(x, np.arange(1000), 1000.0, Path("x"), timestamps=np.arange(1000) / 1000 + 5.0)
    out = rec.resample(250)
    np.testing.assert_array_equal(out.emg, signal.resample_poly(x, 1, 4, axis=0))
    np.testing.assert_allclose(out.timestamps, 5.0 + np.arange(250) / 250)
    assert out.labels.tolist() == list(range(0, 1000, 4))


# --------------------------------------------------------------------------------------------
# the command line on every format
# --------------------------------------------------------------------------------------------


def _session(tmp_path, kind, truth) -> Path:
    d = tmp_path / kind
    d.mkdir()
    for k in range(1, 6):
        x = truth * (1 + 0.1 * k)
        if kind in ("edf", "bdf"):
            _edf(d / f"{k}.{kind}", np.clip(x, -999, 999), bdf=kind == "bdf")
        elif kind == "c3d":
            _c3d(d / f"{k}.c3d", x)
        elif kind == "wav":
            wavfile.write(d / f"{k}.wav", int(FS), np.round(x).astype(np.int16))
        elif kind == "csv":
            pd.DataFrame(x, columns=["a", "b", "c"]).assign(
                gonio=[*x[:100, 0], *[np.nan] * (len(x) - 100)]
            ).to_csv(d / f"{k}.csv", index=False, na_rep="")
        else:
            shutil.copy(XDF / "clock_resets.xdf", d / f"{k}.xdf")
    return d


@pytest.mark.parametrize("kind", ["edf", "bdf", "c3d", "wav", "csv", "xdf"])
def test_features_and_onset_run_on_every_format(tmp_path, truth, kind, capsys):
    d = _session(tmp_path, kind, truth)
    extra = {"csv": ["--fs", "2000"], "xdf": ["--stream", "EEG", "--fs", "100", "--resample", "200"]}.get(
        kind, []
    )
    first = sorted(d.iterdir())[0]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert (
            main(
                [
                    "features",
                    str(first),
                    "--channel",
                    "2",
                    "--band",
                    "low",
                    *extra,
                    "-o",
                    str(tmp_path / "f.csv"),
                ]
            )
            == 0
        )
        table = pd.read_csv(tmp_path / "f.csv")
        assert set(table.channel) == {2} and len(table) >= 3
        code = main(["onset", str(d), "--channel", "2", *extra, "-o", str(tmp_path / "onset")])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert "5 trials (1..5)" in out and "onset of fatigue: trial" in out
