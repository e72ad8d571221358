"""The figure of paper 1's features on real recordings (:mod:`repro.experiments.real_recordings`)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from repro._constraints import Instance, validate_params
from repro.experiments.real_recordings import RealStudy, real_recordings_study
from repro.plotting.core import _axes_param, sidecar_frame

__all__ = ["draw_real_recordings"]

_RATES = {"native": "tab:blue", "200 Hz": "tab:orange"}


@validate_params(
    {"axes": _axes_param(2), "study": Instance(RealStudy, example=lambda: real_recordings_study(quick=True))}
)
def draw_real_recordings(axes, study: RealStudy) -> pd.DataFrame:
    """One row of two axes per recording: the low band's AIF and the median frequency over the hold.

    The left axes shows the low band's AIF over the hold (native and 200 Hz, with the fitted
    lines), the right one the median frequency of the whole signal (with its line).

    Parameters
    ----------
    axes : array_like of matplotlib.axes.Axes
        An n x 2 grid, n the number of recordings of ``study``.
    study : RealStudy
        :func:`repro.experiments.real_recordings.real_recordings_study`.

    Returns
    -------
    pandas.DataFrame
        The study's tables the rows are drawn from, long (``panel``: ``windows``,
        ``median_frequency``, ``trends``).

    Examples
    --------
    >>> import pandas as pd
    >>> from matplotlib.figure import Figure
    >>> from repro.experiments.real_recordings import RealStudy
    >>> t = [1.0, 3.0, 5.0]   # three 2 s windows of one made-up recording
    >>> windows = pd.DataFrame({"recording": "rec.wav", "band": "low", "t_mid_s": t + t,
    ...                         "aif_hz": [8.0, 7.8, 7.5, 8.1, 7.9, 7.6], "fs_hz": [1000.0] * 3 + [200.0] * 3,
    ...                         "rate": ["native"] * 3 + ["200 Hz"] * 3})
    >>> mdf = pd.DataFrame({"recording": "rec.wav", "t_mid_s": t, "mdf_hz": [90.0, 85.0, 80.0]})
    >>> trends = pd.DataFrame({"recording": "rec.wav", "rate": ["native", "200 Hz", "native"],
    ...                        "band": ["low", "low", "median frequency"],
    ...                        "slope_hz_per_s": [-0.125, -0.125, -2.5],
    ...                        "ci_low_hz_per_s": [-0.3, -0.3, -3.0], "ci_high_hz_per_s": [0.05, 0.05, -2.0]})
    >>> drawn = draw_real_recordings(Figure().subplots(1, 2), RealStudy(windows, mdf, trends))
    >>> drawn.panel.unique().tolist()
    ['windows', 'median_frequency', 'trends']
    """
    if not isinstance(study, RealStudy):
        raise TypeError(f"study must be a RealStudy (real_recordings_study), got {type(study).__name__}")
    names = list(dict.fromkeys(study.windows.recording))
    if len(np.ravel(np.asarray(axes, dtype=object))) != 2 * len(names):
        raise TypeError(f"axes must be a {len(names)} x 2 grid of matplotlib axes, got {axes!r}")
    axes = np.reshape(np.asarray(axes, dtype=object), (len(names), 2))
    for row, name in zip(axes, names):
        w = study.windows[(study.windows.recording == name) & (study.windows.band == "low")]
        tr = study.trends[study.trends.recording == name]
        for rate, color in _RATES.items():
            part = w[w.rate == rate]
            fit = tr[(tr.rate == rate) & (tr.band == "low")].iloc[0]
            t = part.t_mid_s.to_numpy()
            centre = part.aif_hz.mean() + fit.slope_hz_per_s * (t - t.mean())
            row[0].plot(
                t,
                part.aif_hz,
                "o",
                ms=3,
                color=color,
                label=f"{'native, ' if rate == 'native' else 'resampled to '}{part.fs_hz.iloc[0]:g} Hz",
            )
            row[0].plot(t, centre, color=color, lw=1.2, label=f"slope {fit.slope_hz_per_s:+.3f} Hz/s")
        row[0].set_ylabel("AIF, band < 10 Hz (Hz)")
        row[0].set_title(name, fontsize=9)
        row[0].legend(fontsize=7, loc="best")
        m = study.median_frequency[study.median_frequency.recording == name]
        fit = tr[tr.band == "median frequency"].iloc[0]
        t = m.t_mid_s.to_numpy()
        row[1].plot(t, m.mdf_hz, "o", ms=3, color="0.3", label="median frequency (native)")
        row[1].plot(
            t,
            m.mdf_hz.mean() + fit.slope_hz_per_s * (t - t.mean()),
            color="tab:red",
            lw=1.2,
            label=f"slope {fit.slope_hz_per_s:+.3f} [{fit.ci_low_hz_per_s:+.3f}, {fit.ci_high_hz_per_s:+.3f}] Hz/s",
        )
        row[1].set_ylabel("median frequency (Hz)")
        row[1].legend(fontsize=7, loc="best")
    for ax in axes[-1]:
        ax.set_xlabel("time within the hold (s)")
    return sidecar_frame(
        {"windows": study.windows, "median_frequency": study.median_frequency, "trends": study.trends}
    )
