"""The ``repro`` command line, run in-process on the shipped MYO session and on broken folders."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from repro.arbitration import simulate
from repro.cli import BANDS, main, trust_flags
from repro.emg import activation, aie_aif, linear_envelope
from repro.fatigue import FatigueModel, fatigue_onset, feature_by_trial
from repro.io import read_myo, read_myo_session

ROOT = Path(__file__).resolve().parents[1]
MYO = ROOT / "data" / "myo-readings-12345-1"
COMMANDS = ("features", "onset", "fatigue", "arbitrate")


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("command", ("", *COMMANDS))
def test_help_on_every_subcommand(capsys, command):
    code, out, _ = run(capsys, *filter(None, (command, "--help")))
    assert code == 0 and out.startswith("usage: repro")
    if not command:
        assert all(c in out for c in COMMANDS)


def test_python_dash_m_repro():
    done = subprocess.run([sys.executable, "-m", "repro", "onset", "--help"], capture_output=True, text=True)
    assert done.returncode == 0 and "SESSION_DIR" in done.stdout


def test_features_matches_the_library(capsys, tmp_path):
    out_csv = tmp_path / "f.csv"
    code, _, err = run(capsys, "features", MYO / "7.txt", MYO / "1.txt", "--channel", 2, "-o", out_csv)
    assert code == 0 and "wrote" in err
    table = pd.read_csv(out_csv)
    assert set(table.file) == {str(MYO / "7.txt"), str(MYO / "1.txt")} and set(table.channel) == {2}
    mine = table[(table.file == str(MYO / "7.txt")) & (table.band == "low")]
    ref = aie_aif(read_myo(MYO / "7.txt").emg[:, [1]], 200.0)
    ref = ref[ref.band == 0]
    np.testing.assert_allclose(mine.aie, ref.aie, rtol=1e-9)
    np.testing.assert_allclose(mine.aif_hz, ref.aif, rtol=1e-9)
    assert mine.band_high_hz.iloc[0] == 10.0


def test_features_to_stdout_every_channel_and_band(capsys):
    code, out, _ = run(capsys, "features", MYO / "0.txt", "--band", "high", "--window", 5)
    table = pd.read_csv(pd.io.common.StringIO(out))
    assert code == 0 and set(table.band) == {"high"} and sorted(set(table.channel)) == list(range(1, 9))
    assert len(table) == 8 * (11924 // 1000)


def _session_dir(tmp_path, empty=3):
    d = tmp_path / "session"
    d.mkdir()
    for f in MYO.glob("*.txt"):
        (d / f.name).write_bytes(b"" if int(f.stem) == empty else f.read_bytes())
    return d


def _onset_of(folder, skip=()):
    session = {k: v for k, v in sorted(read_myo_session(folder).items()) if k not in skip}
    feature = feature_by_trial([r.emg for r in session.values()], 200.0, channel=1, trials=list(session))
    return fatigue_onset(feature.trial, feature.value)


def test_onset_on_the_shipped_session(capsys, tmp_path):
    code, out, err = run(capsys, "onset", MYO, "-o", tmp_path)
    assert code == 0, err
    ref = _onset_of(MYO)
    assert f"onset of fatigue: trial {ref.onset:.3f}" in out
    flags = trust_flags(ref)
    assert {"ok", "in_range", "degenerate", "rising"} <= set(flags)
    assert "trust flags: " + ", ".join(f"{k}={v}" for k, v in flags.items()) in out
    assert "selected trials (weight):" in out
    for suffix in ("png", "pdf", "csv"):
        assert (tmp_path / f"onset.{suffix}").stat().st_size > 0
    table = pd.read_csv(tmp_path / "onset.csv")
    assert list(dict.fromkeys(table.panel)) == ["windows", "fit", "selected"]  # onset_sidecar's panels
    fit, selected = table[table.panel == "fit"], table[table.panel == "selected"]
    assert fit.trial.tolist() == list(range(8)) and len(selected) == 6
    np.testing.assert_allclose(fit.fitted_counts, ref.fitted, rtol=1e-9)
    assert fit.onset_trial.nunique() == 1 and fit.onset_trial.iloc[0] == pytest.approx(ref.onset, rel=1e-9)
    assert fit.truth_fatigue.isna().all() and fit.true_onset_trial.isna().all()  # real data: no truth
    assert set(selected.before_onset) == {0, 1} and selected.weight.between(0, 1).all()
    windows = table[table.panel == "windows"]
    session = read_myo_session(MYO)
    feature = feature_by_trial([r.emg for r in session.values()], 200.0, channel=1, trials=list(session))
    np.testing.assert_allclose(windows.aie_counts, feature.value, rtol=1e-9)
    np.testing.assert_allclose(windows.t_start_s, feature.t_start)


def test_onset_on_a_folder_with_an_empty_file(capsys, tmp_path):
    folder = _session_dir(tmp_path, empty=3)
    code, out, err = run(capsys, "onset", folder, "-o", tmp_path / "out")
    assert code == 0, err
    skipped = [line for line in err.splitlines() if "warning: skipped" in line]
    assert len(skipped) == 1 and "3.txt" in skipped[0] and "empty file" in skipped[0]
    assert "7 trials (0..7)" in out
    with pytest.warns(UserWarning):
        ref = _onset_of(folder)
    assert f"onset of fatigue: trial {ref.onset:.3f}" in out


def test_features_fatigue_on_an_empty_file_exit_2(capsys, tmp_path):
    folder = _session_dir(tmp_path, empty=3)
    code, out, err = run(capsys, "features", folder / "3.txt")
    assert code == 2 and out == "" and len(err.splitlines()) == 1 and "empty file" in err


def test_onset_without_a_selection_still_writes_and_says_why(capsys, tmp_path):
    # Five trials: whatever the cubic, three trials cannot lie on each side of its inflection.
    d = tmp_path / "s"
    d.mkdir()
    rng = np.random.default_rng(0)
    for k in range(1, 6):
        x = rng.normal(0, 2.0 * k**3, size=(2000, 8)).clip(-128, 127).astype(int)
        (d / f"{k}.txt").write_text("\n".join(",".join(map(str, r)) + ",0" for r in x) + "\n")
    code, out, _ = run(capsys, "onset", d, "-o", tmp_path)
    ref = _onset_of(d)
    assert code == 0 and f"ok={ref.ok}" in out
    assert "no trials selected: " in out and "selected trials (weight)" not in out
    table = pd.read_csv(tmp_path / "onset.csv")
    assert "selected" not in set(table.panel)
    fit = table.query("panel == 'fit'")
    assert fit.trial.tolist() == [1, 2, 3, 4, 5] and fit.factor.isna().all()


def test_fatigue_matches_the_model(capsys, tmp_path):
    fs = 1000.0
    rng = np.random.default_rng(1)
    t = np.arange(int(25 * fs)) / fs
    emg = rng.normal(0, 0.05 + 0.3 * (t > 5), size=t.size)
    p = tmp_path / "emg.csv"
    pd.DataFrame({"time": t, "triceps": emg}).to_csv(p, index=False)
    out_csv = tmp_path / "fatigue.csv"
    code, _, err = run(
        capsys, "fatigue", p, "--fs", fs, "--mvc", 0.25, "--t-end", 40, "--recovery-rate", 0.5, "-o", out_csv
    )
    assert code == 0, err
    got = pd.read_csv(out_csv)
    a = activation(linear_envelope(emg, fs), 0.25)
    v = FatigueModel.from_endurance(40, recovery_rate=0.5).simulate(a, fs)
    np.testing.assert_allclose(got.fatigue, v, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(got.activation, a, rtol=1e-9, atol=1e-12)
    assert got.t_s.iloc[-1] == pytest.approx(25.0) and "C_F = " in err


def test_fatigue_then_arbitrate_on_a_myo_channel(capsys, tmp_path):
    fat = tmp_path / "fatigue.csv"
    code, _, err = run(
        capsys, "fatigue", MYO / "7.txt", "--fs", 200, "--column", 2, "--mvc", 45, "--t-end", 40, "-o", fat
    )
    assert code == 0, err
    arb = tmp_path / "a.csv"
    code, _, err = run(capsys, "arbitrate", fat, "-o", arb)
    assert code == 0, err
    got = pd.read_csv(arb)
    f = pd.read_csv(fat).fatigue.to_numpy()
    np.testing.assert_allclose(got.a, simulate(np.full(f.size, np.nan), f, rate_hz=200.0), atol=1e-12)


def test_arbitrate_matches_simulate(capsys, tmp_path):
    rate = 100.0
    n = 3000
    m = np.clip(0.5 + 0.45 * np.sin(np.arange(n) / 300), 0, 1)
    f = np.linspace(0, 1, n)
    lines = ["m,f"] + [
        ("" if i % 97 == 0 else f"{mi:.6f}") + f",{fi:.6f}" for i, (mi, fi) in enumerate(zip(m, f))
    ]
    p = tmp_path / "metrics.csv"
    p.write_text("\n".join(lines) + "\n")
    code, out, err = run(capsys, "arbitrate", p, "--rate", rate)
    assert code == 0, err
    got = pd.read_csv(pd.io.common.StringIO(out))
    m_read = np.where(np.arange(n) % 97 == 0, np.nan, np.round(m, 6))
    np.testing.assert_allclose(got.a, simulate(m_read, np.round(f, 6), rate_hz=rate), atol=1e-12)
    assert got.state.iloc[-1] == "maximum assistance"


def _bad_files(tmp_path):
    (tmp_path / "x.csv").write_text("a,b\n1,2\n3,4\n")
    (tmp_path / "nan.csv").write_text("a\n1\nnan\n")
    (tmp_path / "metrics.csv").write_text("m,f\n0.5,2\n")
    (tmp_path / "metrics_text.csv").write_text("m,f\n0.5,high\n")
    (tmp_path / "nometrics.csv").write_text("x,y\n0.5,0.2\n")
    (tmp_path / "empty.csv").write_text("")
    (tmp_path / "bin.txt").write_bytes(b"\xff\xfe\x00")
    (tmp_path / "emptydir").mkdir()


BAD = [
    ("features",),
    ("features", "{tmp}/missing.txt"),
    ("features", "{tmp}/x.csv"),  # no --fs for a CSV
    ("features", "{tmp}/x.csv", "--fs", "0"),
    ("features", "{tmp}/x.csv", "--fs", "nan"),
    ("features", "{tmp}/bin.txt"),
    ("features", "{myo}/7.txt", "--channel", "9"),
    ("features", "{myo}/7.txt", "--band", "alpha"),
    ("features", "{myo}/7.txt", "--window", "-2"),
    ("features", "{myo}/7.txt", "--window", "100"),
    ("features", "{tmp}/nan.csv", "--fs", "100"),
    ("onset", "{tmp}/emptydir"),
    ("onset", "{tmp}/nowhere"),
    ("onset", "{myo}", "--channel", "0"),
    ("fatigue", "{tmp}/x.csv", "--fs", "100", "--t-end", "40"),  # no --mvc
    ("fatigue", "{tmp}/x.csv", "--fs", "100", "--mvc", "abc", "--t-end", "40"),
    ("fatigue", "{tmp}/x.csv", "--fs", "100", "--mvc", "-1", "--t-end", "40"),
    ("fatigue", "{tmp}/x.csv", "--fs", "100", "--mvc", "1,2,3", "--t-end", "40"),
    ("fatigue", "{tmp}/x.csv", "--fs", "100", "--mvc", "1", "--t-end", "0"),
    ("fatigue", "{tmp}/x.csv", "--fs", "100", "--mvc", "1", "--t-end", "40", "--column", "zz"),
    ("fatigue", "{tmp}/x.csv", "--fs", "30", "--mvc", "1", "--t-end", "40"),  # Nyquist below 20 Hz
    ("fatigue", "{tmp}/x.csv", "--fs", "100", "--mvc", "1", "--t-end", "40", "--activation-threshold", "2"),
    ("arbitrate", "{tmp}/metrics.csv"),
    ("arbitrate", "{tmp}/metrics_text.csv"),
    ("arbitrate", "{tmp}/nometrics.csv"),
    ("arbitrate", "{tmp}/empty.csv"),
    ("arbitrate", "{tmp}/x.csv", "--rate", "-5"),
    ("nonsense",),
]


@pytest.mark.parametrize("argv", BAD, ids=lambda a: " ".join(a).replace("{tmp}/", "").replace("{myo}/", ""))
def test_bad_input_exits_2_with_one_line(capsys, tmp_path, argv):
    _bad_files(tmp_path)
    args = [a.format(tmp=tmp_path, myo=MYO) for a in argv]
    code, out, err = run(capsys, *args)
    assert code == 2, (out, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("repro") and ": error: " in lines[0], err
    assert "Traceback" not in err


def test_bands_match_the_library_order():
    assert list(BANDS.values()) == [0, 1, 2]


def test_onset_on_a_csv_session_matches_the_myo_files(capsys, tmp_path):
    d = tmp_path / "csv"
    d.mkdir()
    for k in (1, 2, 4, 5, 7):
        rec = read_myo(MYO / f"{k}.txt")
        pd.DataFrame(rec.emg, columns=[f"EMG {c}" for c in range(1, 9)]).to_csv(d / f"{k}.csv", index=False)
    (d / "9.csv").write_text("")
    code, out, err = run(capsys, "onset", d, "-o", tmp_path)
    assert code == 2 and "--fs is required" in err  # the rate of a CSV is never guessed
    code, out, err = run(capsys, "onset", d, "--fs", 200, "-o", tmp_path)
    assert code == 0, err
    assert "skipped" in err and "9.csv" in err
    ref = _onset_of(MYO, skip=(0, 3, 6))
    assert f"onset of fatigue: trial {ref.onset:.3f}" in out and "5 trials (1..7)" in out
