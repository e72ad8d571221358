"""Paper 1 sEMG features: AIE/AIF of a 30-trial session and a median-frequency track.

Peers (neurokit2 is not installed): a plain per-window loop computing the same numbers, checked equal
in the same run.
"""

from __future__ import annotations

import numpy as np
from _timing import best_time, row
from scipy import signal

from repro.emg import aie_aif, energy_separation, median_frequency, subbands
from repro.experiments.fatigue_learning import onset_error_grid, onset_grid_axes


def _session(seed=0, n_trials=30, duration_s=60.0, fs=200.0, channels=8):
    rng = np.random.default_rng(seed)
    n = int(duration_s * fs)
    b, a = signal.butter(2, [20, 90], btype="band", fs=fs)
    return [
        np.round(signal.lfilter(b, a, rng.standard_normal((n, channels)) * 25, axis=0))
        for _ in range(n_trials)
    ]


def _aie_aif_loop(x, fs, window_s=2.0):
    """Per channel, per band, per window: the same AIE/AIF as repro.emg.aie_aif, in Python loops."""
    length = int(round(window_s * fs))
    out = []
    for ch in range(x.shape[1]):
        xc = x[:, ch] - x[:, ch].mean()
        for band, xb in enumerate(subbands(xc, fs)):
            est = energy_separation(xb, fs)
            for w in range(x.shape[0] // length):
                sl = slice(w * length, (w + 1) * length)
                v = est.valid[sl]
                out.append((w, band, ch, est.amplitude[sl][v].mean(), est.frequency[sl][v].mean()))
    return out


def _median_loop(x, fs, window_s=1.0, nperseg=256):
    length = int(round(window_s * fs))
    med = []
    for start in range(0, x.shape[0] - length + 1, length):
        f, p = signal.welch(x[start : start + length], fs=fs, nperseg=nperseg, axis=0)
        row_ = []
        for ch in range(x.shape[1]):
            c = np.cumsum(p[:, ch])
            row_.append(np.interp(c[-1] / 2, np.r_[0.0, c], np.r_[f[0], f]))
        med.append(row_)
    return np.array(med)


def run() -> list[dict]:
    rows = []
    fs = 200.0
    trials = _session()
    ours = lambda: [aie_aif(x, fs) for x in trials]  # noqa: E731
    peer = lambda: [_aie_aif_loop(x, fs) for x in trials]  # noqa: E731
    table = aie_aif(trials[0], fs).sort_values(["channel", "band", "t_start"])
    loop = np.array(_aie_aif_loop(trials[0], fs))
    np.testing.assert_allclose(table[["aie", "aif"]].to_numpy(), loop[:, 3:5], rtol=1e-10)
    t_ours = best_time(ours, repeat=2)
    t_peer = best_time(peer, repeat=2)
    rows.append(
        row(
            "AIE/AIF, 30 trials x 60 s x 8 ch @ 200 Hz (2 s windows, DESA-1)",
            t_ours,
            peer="per-channel/band/window loop",
            peer_s=t_peer,
            goal="<= peer",
            met=t_ours <= t_peer,
            note="results equal to 1e-10",
        )
    )

    fs = 1500.0
    rng = np.random.default_rng(1)
    x = signal.lfilter(
        *signal.butter(2, [20, 400], btype="band", fs=fs), rng.standard_normal((int(600 * fs), 8)), axis=0
    )
    np.testing.assert_allclose(
        median_frequency(x[: int(20 * fs)], fs).frequency, _median_loop(x[: int(20 * fs)], fs), rtol=1e-10
    )
    t_ours = best_time(lambda: median_frequency(x, fs, window_s=1.0), repeat=3)
    t_peer = best_time(lambda: _median_loop(x, fs), repeat=3)
    rows.append(
        row(
            "median frequency, 10 min x 8 ch @ 1500 Hz, 1 s windows",
            t_ours,
            peer="per-window welch loop",
            peer_s=t_peer,
            goal="<= peer (elsewhere: 377 ms vs 1.42 s)",
            met=t_ours <= t_peer,
            note="one vectorised welch call; results equal to 1e-10",
        )
    )

    grid = onset_grid_axes()
    t_grid = best_time(
        lambda: onset_error_grid(grid["onsets"], grid["widths"], grid["noises"], n_seeds=grid["n_seeds"]),
        repeat=1,
    )
    n_fits = len(grid["onsets"]) * len(grid["widths"]) * len(grid["noises"]) * grid["n_seeds"]
    rows.append(
        row(
            f"onset limits grid (App. 3), {n_fits} cubic fits with trust flags",
            t_grid,
            goal="< 10 s (a figure build)",
            met=t_grid < 10.0,
            note="feature model of onset_error_grid; 300 windows a fit",
        )
    )
    return rows
