"""The explorers' widget layer (repro.explore._widgets), driven without a front end."""

from types import SimpleNamespace

import matplotlib.pyplot as plt
import pytest

from repro.explore import Choice, Slider, explorer
from repro.explore._widgets import controls, defaults

KNOBS = {
    "n": Slider(1, 8, 1, 3),
    "x": Slider(0.0, 1.0, 0.1, 0.5),
    "kind": Choice(("a", "b"), "a"),
    "on": True,
}


def _draw(n, x, kind, on, scale=1.0):
    fig, ax = plt.subplots(figsize=(2, 2))
    ax.plot(range(n), [scale * x * i for i in range(n)], "-" if on else ":", label=kind)
    return SimpleNamespace(figure=fig, summary={"n": n, "x": x})


def test_knob_tables_become_the_matching_widgets():
    import ipywidgets as widgets

    made = controls(KNOBS, x=2.0)
    assert isinstance(made["n"], widgets.IntSlider) and made["n"].value == 3
    assert isinstance(made["x"], widgets.FloatSlider) and made["x"].max == 2.0  # the range holds the value
    assert isinstance(made["kind"], widgets.Dropdown) and made["kind"].options == ("a", "b")
    assert isinstance(made["on"], widgets.Checkbox) and made["on"].value is True
    assert not made["x"].continuous_update
    assert defaults(KNOBS) == {"n": 3, "x": 0.5, "kind": "a", "on": True}


def test_bad_knobs_and_values_are_refused():
    with pytest.raises(ValueError, match="unknown knob"):
        controls(KNOBS, y=1)
    with pytest.raises(ValueError, match="kind"):
        controls(KNOBS, kind="c")
    with pytest.raises(TypeError, match="knob"):
        defaults({"bad": (0, 1)})
    with pytest.raises(TypeError, match="callback"):
        explorer(None, KNOBS)


def test_a_change_redraws_and_closes_the_previous_figure(capsys):
    panel = explorer(_draw, KNOBS, scale=2.0)  # scale: a fixed argument
    assert panel.calls == 1 and panel.png.startswith(b"\x89PNG")
    assert "n = 3" in capsys.readouterr().out
    first = panel.png
    panel.controls["n"].value = 6
    assert panel.calls == 2 and panel.png != first
    assert not plt.fignum_exists(panel.last.figure.number)
    assert not panel.displayed  # no kernel here: nothing is displayed


def test_a_manual_panel_redraws_only_on_run():
    panel = explorer(_draw, KNOBS, manual=True)
    button = panel.widget.children[1]
    assert button.description == "Run" and panel.calls == 1
    panel.controls["x"].value = 0.9
    assert panel.calls == 1
    button.click()
    assert panel.calls == 2 and panel.last.summary["x"] == pytest.approx(0.9)
