"""save_figure writes PNG + PDF + CSV sidecar and refuses NaN where it does not belong."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from repro.plotting import figure_grid, save_figure, sidecar_frame


def _fig():
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    return fig


def test_writes_three_files_and_the_numbers(tmp_path):
    data = pd.DataFrame({"t": [0.0, 0.5, 1.0], "a": [0.1, 0.5, 0.9]})
    files = save_figure(_fig(), "demo_fig01_x", data, tmp_path)
    for path in (files.png, files.pdf, files.data):
        assert path.exists() and path.stat().st_size > 0
    back = pd.read_csv(files.data)
    np.testing.assert_allclose(back.to_numpy(), data.to_numpy())


def test_files_are_byte_stable(tmp_path):
    data = pd.DataFrame({"t": [0.0, 1.0], "a": [0.1, 0.9]})
    a = save_figure(_fig(), "s", data, tmp_path / "a")
    b = save_figure(_fig(), "s", data, tmp_path / "b")
    for pa, pb in zip((a.png, a.pdf, a.data), (b.png, b.pdf, b.data)):
        assert pa.read_bytes() == pb.read_bytes()


def test_mapping_of_panels_gets_a_panel_column():
    frame = sidecar_frame({"a": pd.DataFrame({"x": [1, 2]}), "b": pd.DataFrame({"x": [3]})})
    assert list(frame.columns) == ["panel", "x"]
    assert frame.panel.tolist() == ["a", "a", "b"]


def test_nan_is_refused_unless_allowed(tmp_path):
    data = pd.DataFrame({"t": [0.0, 1.0], "m": [np.nan, 0.5]})
    with pytest.raises(ValueError, match=r"NaN in column\(s\) \['m'\]"):
        save_figure(_fig(), "s", data, tmp_path)
    save_figure(_fig(), "s", data, tmp_path, allow_nan=["m"])


@pytest.mark.parametrize(
    "data,exc",
    [(pd.DataFrame({"x": []}), ValueError), ({}, ValueError), ([1, 2], TypeError), ({"a": [1]}, TypeError)],
)
def test_bad_data(tmp_path, data, exc):
    with pytest.raises(exc):
        save_figure(_fig(), "s", data, tmp_path)


def test_bad_stem(tmp_path):
    with pytest.raises(ValueError, match="stem"):
        save_figure(_fig(), "a/b", pd.DataFrame({"x": [1]}), tmp_path)


def test_panels_with_different_columns_are_not_nan(tmp_path):
    data = {"a": pd.DataFrame({"x": [1.0, 2.0]}), "b": pd.DataFrame({"y": [3.0]})}
    files = save_figure(_fig(), "s", data, tmp_path)  # blank cells of the long CSV are no NaN
    assert len(pd.read_csv(files.data)) == 3
    with pytest.raises(ValueError, match=r"panel 'b'.*\['y'\]"):
        save_figure(_fig(), "s", {"a": data["a"], "b": pd.DataFrame({"y": [np.nan]})}, tmp_path)


def test_figure_grid_grid_and_mosaic():
    from repro.plotting import figure_grid

    fig, axes = figure_grid((2, 3), figsize=(6, 4), sharex=True, height_ratios=[2, 1])
    assert axes.shape == (2, 3) and fig.get_size_inches().tolist() == [6, 4]
    assert axes[0, 0].get_position().height > axes[1, 0].get_position().height  # the ratios reach the grid
    fig, axes = figure_grid([["a", "a", "b"], ["c", ".", "b"]], projections={"b": "3d"})
    assert [ax.name for ax in axes] == ["rectilinear", "3d", "rectilinear"]  # a, b, c: first appearance
    assert axes[0].get_position().width > axes[2].get_position().width  # "a" spans two columns
    with pytest.raises(ValueError, match="projections"):
        figure_grid((1, 2), projections={"a": "3d"})
    with pytest.raises(ValueError, match=r"\['z'\]"):
        figure_grid([["a", "b"]], projections={"z": "3d"})
    with pytest.raises(TypeError, match="layout"):
        figure_grid("ab")
    plt.close("all")


@pytest.mark.parametrize(
    "call, error, match",
    [
        (lambda: figure_grid((10**6, 1)), ValueError, r"figure_grid: layout=\(1000000, 1\) is not allowed"),
        (lambda: figure_grid([["a"] * 100]), ValueError, "layout of 1 rows is not allowed"),
        (lambda: figure_grid((1, 1), figsize=(1e6, 1.0)), ValueError, "figure_grid: figsize="),
        (lambda: figure_grid((1, 1), engine="fast"), ValueError, "engine='fast'"),
        (lambda: sidecar_frame([1, 2]), TypeError, "sidecar_frame: data=\\[1, 2\\] is not allowed"),
    ],
)
def test_figure_helpers_refuse_huge_or_wrong_arguments_at_once(call, error, match):
    with pytest.raises(error, match=match):
        call()
    plt.close("all")


def test_save_figure_flags_are_bool(tmp_path):
    fig, _ = figure_grid((1, 1))
    data = pd.DataFrame({"x": [1.0]})
    with pytest.raises(TypeError, match="save_figure: show='yes' is not allowed"):
        save_figure(fig, "t", data, tmp_path, show="yes")
    with pytest.raises(TypeError, match="save_figure: allow_nan='x' is not allowed"):
        save_figure(fig, "t", data, tmp_path, allow_nan="x")
    plt.close(fig)
