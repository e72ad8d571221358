"""repro.live without a live session: stream specs, LSL configuration, clock, recording format,
views, command-line errors (the live session itself: tests/test_live.py)."""

from __future__ import annotations

import json
import time

import numpy as np
import pytest

from repro.cli import main
from repro.live.record import FORMAT, read_session
from repro.live.streams import STATE_NAMES, STREAMS, Ticker, check_stream, write_lsl_config
from repro.live.views import VIEWS, render_view


def test_lsl_config_confines_discovery(tmp_path):
    text = write_lsl_config(tmp_path, "repro-abc123").read_text()
    for line in (
        "ResolveScope = machine",
        "ListenAddress = 127.0.0.1",
        "IPv6 = disable",
        "SessionID = repro-abc123",
    ):
        assert line in text
    with pytest.raises(ValueError, match="session_id"):
        write_lsl_config(tmp_path, "bad id; rm")


def test_state_names_are_the_fsm_states():
    from repro.arbitration import STATES

    assert set(STATE_NAMES) == set(STATES)


def test_check_stream_names_the_stream_and_what_is_wrong():
    check_stream("emg", 1, 1500.0, "double64")
    with pytest.raises(ValueError, match=r"'repro-skeleton' refused: it has 3 channel\(s\) instead of 12"):
        check_stream("skeleton", 3, 30.0, "double64")
    with pytest.raises(ValueError, match="60 Hz instead of 30 Hz; channel format float32"):
        check_stream("manipulability", 5, 60.0, "float32")


def test_every_stream_has_one_unit_per_channel():
    for spec in STREAMS.values():
        assert len(spec.units) == spec.n_channels, spec.name
        assert spec.name.startswith("repro-")


def test_ticker_counts_an_overrun_and_skips_a_stall():
    t = Ticker(1000.0, max_behind=5)
    t.start()
    t.wait()
    end = time.perf_counter() + 0.003  # a period whose work takes 3 periods
    while time.perf_counter() < end:
        pass
    t.wait()
    assert t.overruns >= 1
    time.sleep(0.05)  # 50 periods: a stalled loop
    before = t.tick
    t.wait()
    assert t.skipped >= 30 and t.tick - before > 30


def test_ticker_early_period_never_starts_before_its_window():
    import threading

    t = Ticker(50.0)  # 20 ms periods
    early = threading.Event()
    early.set()  # a sample is waiting already: each period starts as soon as its window opens
    t0 = t.start()
    for k in range(1, 6):
        t.wait(early=early)
        assert time.perf_counter() >= t0 + (k - 1) * t.period  # at most one period ahead
        assert t.tick == k


def test_ticker_with_lead_two_serves_two_arrivals_of_one_window_at_once():
    """Two metric samples of one instant each start a period (the arbitration module's case):
    with lead=2 the second does not wait for the window's end, but no period runs more than two
    periods ahead, and later periods fall back onto the clock."""
    import threading

    t = Ticker(50.0, lead=2)  # 20 ms periods
    early = threading.Event()
    t0 = t.start()
    early.set()
    t.wait(early=early)  # period 1: its window is open since t0
    t.wait(early=early)  # period 2: two periods ahead, still allowed
    assert time.perf_counter() - t0 < 0.015  # neither waited for a 20 ms window's end
    t.wait(early=early)  # period 3 may not start before t0 + 1 period
    assert time.perf_counter() >= t0 + t.period and t.tick == 3
    early.clear()
    t.wait(early=early)  # nothing arrives: period 4 runs at its time
    assert time.perf_counter() >= t0 + 4 * t.period


def _recording(tmp_path, emg_text: str):
    header = {
        "format": FORMAT,
        "config": {},
        "streams": {"emg": {"name": "repro-emg", "channels": ["emg"], "file": "emg.csv"}},
    }
    (tmp_path / "session.json").write_text(json.dumps(header))
    (tmp_path / "emg.csv").write_text(emg_text)


def test_recording_cut_short_reads_up_to_the_cut(tmp_path):
    _recording(tmp_path, "timestamp,emg\n1.0,0.5\n1.000666,nan\n1.00133,0.2")  # last row cut
    rec = read_session(tmp_path)
    frame = rec.streams["emg"]
    assert len(frame) == 2 and np.isnan(frame["emg"].iloc[1])
    assert frame["timestamp"].iloc[1] == 1.000666


def test_not_a_recording_is_refused_by_name(tmp_path):
    with pytest.raises(ValueError, match="no session.json"):
        read_session(tmp_path)
    (tmp_path / "session.json").write_text('{"format": "other"}')
    with pytest.raises(ValueError, match="format 'other'"):
        read_session(tmp_path)


def test_views_draw_the_data_they_get():
    t = np.linspace(0, 20, 400)
    data = {k: (t, 0.3 + 0.05 * np.sin(t)) for k in ("envelope", "activation", "f", "m", "a")}
    data["force"] = (t, 50 + np.sin(t))
    data["state"] = (t, np.full(t.size, 2.0))
    for name in VIEWS:
        fig = render_view(name, data, {"activation_threshold": 0.05})
        lines = [ln for ln in fig.axes[0].get_lines() if len(ln.get_xdata()) == t.size]
        assert lines, name
    assert "in the band for 20.0 s" in render_view("tend", data).axes[0].get_title()
    with pytest.raises(ValueError, match="name=.nope. is not allowed; it must be one of .tend."):
        render_view("nope", data)


def test_cli_errors_are_one_line(tmp_path, capsys):
    assert main(["replay", str(tmp_path)]) == 2
    assert "repro replay: error:" in capsys.readouterr().err
    assert main(["live", "--fault", "soon:kill:robot"]) == 2
    assert "T must be seconds" in capsys.readouterr().err


def _hand_recording(tmp_path):
    """A LiveRecording made by hand: 2 s of EMG at 1500 Hz, 60 skeleton frames (one lost), events."""
    import pandas as pd

    from repro.live.record import LiveRecording

    rng = np.random.default_rng(3)
    t0 = 1234.5
    n = np.arange(3000)
    emg = pd.DataFrame({"timestamp": t0 + n / 1500.0, "emg": rng.normal(0, 0.05, n.size)})
    frames = rng.normal(0, 0.3, (60, 12))
    frames[17] = np.nan  # a lost frame
    sk = pd.DataFrame(frames, columns=list(STREAMS["skeleton"].channels))
    sk.insert(0, "timestamp", t0 + np.arange(60) / 30.0)
    events = pd.DataFrame({"timestamp": [t0 + 0.5, t0 + 1.5], "event": ["fatigue lost, x", "fatigue back"]})
    streams = {"emg": emg, "skeleton": sk, "events": events}
    return LiveRecording(tmp_path, {"format": FORMAT, "config": {}}, streams, {})


def test_xdf_of_a_recording_reads_back_through_pyxdf(tmp_path):
    import pyxdf

    from repro.io import read_recording, xdf_streams
    from repro.live.source import replay_streams
    from repro.live.xdf import write_xdf

    rec = _hand_recording(tmp_path)
    path = write_xdf(rec, tmp_path / "s.xdf")
    rows = {r["name"]: r for r in xdf_streams(path)}
    assert rows["repro-emg"]["samples"] == 3000 and rows["repro-skeleton"]["nominal_srate"] == 30.0
    emg = read_recording(path, stream="repro-emg")
    assert emg.fs == 1500.0 and emg.channels == ("emg",) and emg.units == ("mV",)
    np.testing.assert_array_equal(emg.emg[:, 0], rec.streams["emg"]["emg"].to_numpy())
    np.testing.assert_allclose(emg.timestamps, rec.streams["emg"]["timestamp"], rtol=0, atol=1e-9)
    raw, _ = pyxdf.load_xdf(str(path), synchronize_clocks=False, dejitter_timestamps=False)
    by_name = {s["info"]["name"][0]: s for s in raw}
    assert [v[0] for v in by_name["repro-events"]["time_series"]] == ["fatigue lost, x", "fatigue back"]
    sk = by_name["repro-skeleton"]["time_series"]
    assert np.isnan(sk[17]).all() and np.array_equal(sk[18], rec.streams["skeleton"].iloc[18, 1:].to_numpy())
    data = replay_streams(path)  # what `repro live --source s.xdf` publishes
    assert sorted(data) == ["emg", "skeleton"]
    np.testing.assert_array_equal(data["emg"][1][:, 0], rec.streams["emg"]["emg"].to_numpy())
    short = write_xdf(rec, tmp_path / "short.xdf", keys=["emg"], duration_s=1.0)
    assert read_recording(short).emg.shape == (1501, 1)
    with pytest.raises(ValueError, match="no stream"):
        write_xdf(rec, tmp_path / "x.xdf", keys=["robot"])


def test_replay_streams_of_a_csv_resample_and_pick_a_channel(tmp_path):
    from repro.io import read_recording
    from repro.live.source import replay_keys, replay_streams

    rng = np.random.default_rng(4)
    x = rng.normal(0, 0.05, (2000, 2))
    path = tmp_path / "trigno.csv"
    path.write_text("EMG 1,EMG 2\n" + "".join(f"{float(a)!r},{float(b)!r}\n" for a, b in x))
    with pytest.raises(ValueError, match=r"2 EMG channels \(EMG 1, EMG 2\).*channel="):
        replay_streams(path, fs=1000.0)
    data = replay_streams(path, channel="EMG 2", fs=1000.0)
    t, v = data["emg"]
    expected = read_recording(path, fs=1000.0, channels=["EMG 2"]).resample(1500.0).emg[:, 0]
    assert v.shape == (3000, 1) and np.array_equal(v[:, 0], expected)
    np.testing.assert_allclose(np.diff(t), 1 / 1500.0)
    assert replay_keys(path) == ("emg",)
    with pytest.raises(ValueError, match="fs"):
        replay_streams(path, channel=0)  # a CSV's rate is never guessed
