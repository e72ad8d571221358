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
        fig = render_view(name, data, {"threshold": 0.05})
        lines = [ln for ln in fig.axes[0].get_lines() if len(ln.get_xdata()) == t.size]
        assert lines, name
    assert "in the band for 20.0 s" in render_view("tend", data).axes[0].get_title()
    with pytest.raises(ValueError, match="unknown view"):
        render_view("nope", data)


def test_cli_errors_are_one_line(tmp_path, capsys):
    assert main(["replay", str(tmp_path)]) == 2
    assert "repro replay: error:" in capsys.readouterr().err
    assert main(["live", "--fault", "soon:kill:robot"]) == 2
    assert "T must be seconds" in capsys.readouterr().err
