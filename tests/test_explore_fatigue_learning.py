"""The paper 1 explorer's callbacks, driven without a front end: figures and the numbers they drew."""

from __future__ import annotations

import matplotlib
import numpy as np
import pytest

from repro.experiments import fatigue_learning as fl
from repro.explore import fatigue_learning as ex
from repro.fatigue import fatigue_onset

matplotlib.use("Agg")


@pytest.mark.parametrize(
    "knobs",
    [
        dict(),
        dict(seed=3),
        dict(severity=0.0),
        dict(severity=2.0),
        dict(channel=0),
        dict(band="mid"),
        dict(band="high", window_s=1.0),
    ],
    ids=["defaults", "seed3", "no-fatigue", "severity2", "channel0", "mid", "high-1s"],
)
def test_onset_view_draws_the_library_numbers(knobs):
    view = ex.onset_view(quick=True, **knobs)
    windows = view.data["windows"]
    ref = fatigue_onset(windows.trial, windows.aie_counts, warn=False)
    assert view.summary["onset_trial"] == pytest.approx(ref.onset)
    assert view.summary["trusted"] == ref.trusted
    assert view.summary["reasons"] == "; ".join(ref.reasons)
    trials = fl.onset_trials(seed=knobs.get("seed", 0), severity=knobs.get("severity", 1.0), quick=True)
    assert view.summary["true_onset_trial"] == trials.true_onset
    # the cubic drawn is the one fitted
    ax = view.figure.axes[0]
    cubic = next(line for line in ax.get_lines() if line.get_label() == "cubic fit")
    np.testing.assert_allclose(cubic.get_ydata(), ref.polynomial(cubic.get_xdata()), rtol=1e-9)
    matplotlib.pyplot.close(view.figure)


def test_onset_view_severity_zero_weakens_the_trend():
    strong = ex.onset_view(quick=True)
    none = ex.onset_view(quick=True, severity=0.0)
    assert none.summary["r_squared"] < strong.summary["r_squared"]
    assert strong.summary["trusted"]
    matplotlib.pyplot.close("all")


def test_onset_view_bad_knobs_name_the_argument():
    with pytest.raises(ValueError, match="band"):
        ex.onset_view(band="ultra", quick=True)
    with pytest.raises(ValueError, match="severity"):
        ex.onset_view(severity=-1.0, quick=True)
    with pytest.raises(ValueError, match="window_s"):
        ex.onset_view(window_s=0.0, quick=True)


def test_onset_panel_prints_the_summary_and_redraws(capsys):
    from repro.explore import explorer

    panel = explorer(ex.onset_view, ex.ONSET_KNOBS, quick=True)
    assert "onset_trial" in capsys.readouterr().out
    assert set(panel.controls) == set(ex.ONSET_KNOBS) and panel.calls == 1
    first, low = panel.png, panel.last.data["windows"]
    panel.controls["band"].value = "mid"
    assert panel.calls == 2 and panel.png != first
    mid = ex.onset_view(band="mid", quick=True).data["windows"]
    assert not mid.equals(low) and panel.last.data["windows"].equals(mid)


@pytest.fixture(scope="module")
def weighting_views():
    return {s: ex.weighting_view(scheme=s) for s in ("paper", "equal")} | {
        "paper-K8": ex.weighting_view(scheme="paper", n_components=8)
    }


def test_weighting_view_ratio_is_the_drawn_errors(weighting_views):
    view = weighting_views["paper"]
    errors = view.data["errors"].set_index("model")
    assert view.summary["ratio_pen"] == pytest.approx(
        errors.pen_rmse_m["weighted"] / errors.pen_rmse_m["equal"]
    )
    lines = {line.get_label(): line for line in view.figure.axes[0].get_lines()}
    assert set(lines) == {"reference", "weighted", "equal"}
    paths = view.data["paths"]
    np.testing.assert_allclose(lines["weighted"].get_xdata(), paths[paths.model == "weighted"].x_m)
    np.testing.assert_array_equal(view.data["selection"].weight, [0.9, 0.8, 0.7, 0.4, 0.3, 0.2])
    assert view.data["selection"].trial.size == 6


def test_weighting_view_equal_scheme_is_its_own_baseline(weighting_views):
    assert weighting_views["equal"].summary["ratio_pen"] == pytest.approx(1.0)
    assert weighting_views["equal"].summary["ratio_joint"] == pytest.approx(1.0)


def test_weighting_view_k_changes_the_model(weighting_views):
    a = weighting_views["paper"].data["errors"].pen_rmse_m.to_numpy()
    b = weighting_views["paper-K8"].data["errors"].pen_rmse_m.to_numpy()
    assert not np.allclose(a, b)
    matplotlib.pyplot.close("all")


def test_weighting_view_bad_knobs():
    with pytest.raises(ValueError, match="scheme"):
        ex.weighting_view(scheme="oracle")
    with pytest.raises(ValueError, match="n_components"):
        ex.weighting_view(n_components=0)
