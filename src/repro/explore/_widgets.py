"""The explorers' one widget layer: a knob table and a callback -> an ipywidgets panel.

Both explorers describe their controls the same way, as a table ``name -> knob``, where a knob is a
:class:`Slider` (an int or float range), a :class:`Choice` (a dropdown) or a bool (a checkbox), and
give it with a callback that returns something with a matplotlib ``figure`` (and, optionally, a
``summary`` mapping printed above it).  :func:`explorer` builds the controls, draws the callback
once at the knobs' values, redraws on every change (or on *Run* with ``manual=True``) and displays
the panel itself when it runs in a notebook kernel, so a cell ``if p.interactive: explorer(...)``
shows its widgets (the value of an expression inside an ``if`` block is never displayed).

The figure is shown as a PNG image (its bytes are kept as :attr:`Explorer.png`), then closed: only
the last drawing of a panel is kept in memory.
"""

from __future__ import annotations

import io
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, NamedTuple

__all__ = ["Slider", "Choice", "default", "defaults", "controls", "Explorer", "explorer"]


class Slider(NamedTuple):
    """A slider from ``lo`` to ``hi`` in steps of ``step``, at ``default``.

    An int slider when all four are ints.

    Parameters
    ----------
    lo, hi : float or int
        The slider's range.
    step : float or int
        Its step.
    default : float or int
        Its starting value.

    Examples
    --------
    >>> knob = Slider(0.0, 1.0, 0.05, 0.3)
    >>> knob.default, default(Slider(1, 5, 1, 3))
    (0.3, 3)
    """

    lo: float
    hi: float
    step: float
    default: float


class Choice(NamedTuple):
    """A dropdown of ``options`` at ``default``.

    Parameters
    ----------
    options : tuple
        The values offered.
    default : object
        The starting value, one of ``options``.

    Examples
    --------
    >>> band = Choice(("low", "mid", "high"), "low")
    >>> defaults({"band": band, "measure_m": True})
    {'band': 'low', 'measure_m': True}
    """

    options: tuple
    default: Any


def default(knob) -> Any:
    """The starting value of one knob.

    Parameters
    ----------
    knob : Slider, Choice or bool
        A knob of a knob table.

    Returns
    -------
    object
        ``knob.default``, or the bool itself (``TypeError`` for anything else).

    Examples
    --------
    >>> default(Slider(0.0, 1.0, 0.1, 0.5)), default(Choice(("a", "b"), "b")), default(False)
    (0.5, 'b', False)
    """
    if isinstance(knob, bool):
        return knob
    if isinstance(knob, (Slider, Choice)):
        return knob.default
    raise TypeError(f"a knob must be a Slider, a Choice or a bool, got {knob!r}")


def defaults(knobs: Mapping) -> dict:
    """``{name: starting value}`` of a knob table.

    Parameters
    ----------
    knobs : mapping
        ``name -> Slider | Choice | bool``.

    Returns
    -------
    dict

    Examples
    --------
    >>> from repro.explore.arbitration import ARM_KNOBS
    >>> defaults(ARM_KNOBS)   # the medium pose
    {'flexion_deg': 90.0, 'abduction_deg': 0.0, 'rotation_deg': 90.0, 'elbow_deg': 90.0}
    """
    return {name: default(knob) for name, knob in knobs.items()}


def _is_int_slider(knob: Slider) -> bool:
    return all(isinstance(v, int) and not isinstance(v, bool) for v in knob)


def controls(knobs: Mapping, **values) -> dict:
    """ipywidgets for a knob table.

    Each control starts at ``values`` where given (a slider's range grows to hold its value), else
    at the knob's default.  Sliders update on release: each update reruns a callback.

    Parameters
    ----------
    knobs : mapping
        ``name -> Slider | Choice | bool``.
    **values
        Starting values by name.

    Returns
    -------
    dict
        ``name -> ipywidgets`` widget (FloatSlider, IntSlider, Dropdown or Checkbox).

    Examples
    --------
    >>> widgets = controls({"gain": Slider(0.0, 2.0, 0.5, 1.0), "on": True}, gain=3.0)
    >>> [type(w).__name__ for w in widgets.values()], widgets["gain"].max
    (['FloatSlider', 'Checkbox'], 3.0)
    """
    import ipywidgets as widgets  # noqa: PLC0415 (only the explorers need the widgets)

    unknown = sorted(set(values) - set(knobs))
    if unknown:
        raise ValueError(f"values for unknown knob(s) {unknown}; the knobs are {sorted(knobs)}")
    out = {}
    for name, knob in knobs.items():
        value = values.get(name, default(knob))
        if isinstance(knob, bool):
            out[name] = widgets.Checkbox(value=bool(value), description=name)
        elif isinstance(knob, Choice):
            if value not in knob.options:
                raise ValueError(f"{name} must be one of {list(knob.options)}, got {value!r}")
            out[name] = widgets.Dropdown(options=list(knob.options), value=value, description=name)
        else:
            kind = widgets.IntSlider if _is_int_slider(knob) else widgets.FloatSlider
            out[name] = kind(
                min=min(knob.lo, value),
                max=max(knob.hi, value),
                step=knob.step,
                value=value,
                description=name,
                continuous_update=False,
            )
    return out


def _png(figure) -> bytes:
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png")
    return buffer.getvalue()


def _summary_line(summary: Mapping) -> str:
    return ", ".join(f"{k} = {v:.3g}" if isinstance(v, float) else f"{k} = {v}" for k, v in summary.items())


def _kernel():
    try:
        from IPython import get_ipython  # noqa: PLC0415 (only inside a notebook)
    except ImportError:
        return None
    return get_ipython()


@dataclass
class Explorer:
    """A panel of :func:`explorer`.

    Attributes
    ----------
    widget : ipywidgets.VBox
        The controls, then the figure.
    controls : dict
        Name -> widget.
    last : object
        The callback's last result.
    png : bytes
        The PNG bytes of its figure.
    calls : int
        How often the callback ran.
    displayed : bool
        Whether the panel has been shown.

    Examples
    --------
    >>> empty = Explorer()
    >>> empty.calls, empty.png, empty.displayed
    (0, b'', False)
    """

    widget: Any = None
    controls: dict = field(default_factory=dict)
    last: Any = None
    png: bytes = b""
    calls: int = 0
    displayed: bool = False

    def show(self) -> Explorer:
        """Display the panel in the notebook (once; nothing outside a kernel)."""
        if not self.displayed and _kernel() is not None:
            from IPython.display import display  # noqa: PLC0415

            display(self.widget)
            self.displayed = True
        return self

    def _ipython_display_(self):
        self.show()


def explorer(
    callback: Callable,
    knobs: Mapping,
    *,
    manual: bool = False,
    show: bool = True,
    columns: int = 3,
    **values,
) -> Explorer:
    """Controls for ``knobs`` above the figure of ``callback(**knob values, **fixed)``.

    Parameters
    ----------
    callback : callable
        Called with every knob's value as a keyword argument (and the fixed ``values``); returns an
        object with a matplotlib ``figure`` and, optionally, a ``summary`` mapping (printed).
    knobs : mapping
        ``name -> Slider | Choice | bool``.
    manual : bool, default False
        Redraw only when *Run* is pressed (for a callback that takes seconds), not on every change.
    show : bool, default True
        Display the panel at once when running in a notebook kernel.
    columns : int, default 3
        Controls per row.
    **values
        Starting values of knobs (by name), and fixed keyword arguments of ``callback`` (any other
        name).

    Returns
    -------
    Explorer
        The panel, drawn once at the starting values.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from types import SimpleNamespace
    >>> def draw(gain=1.0):
    ...     fig, ax = plt.subplots(figsize=(2, 1.5))
    ...     ax.plot([0, 1], [0, gain])
    ...     return SimpleNamespace(figure=fig, summary={"gain": gain})
    >>> panel = explorer(draw, {"gain": Slider(0.0, 2.0, 0.5, 1.0)}, show=False)
    gain = 1
    >>> panel.calls, panel.last.summary, panel.png[:4]
    (1, {'gain': 1.0}, b'\x89PNG')
    >>> panel.controls["gain"].value = 2.0   # what moving the slider does
    gain = 2
    >>> panel.calls
    2
    """
    import ipywidgets as widgets  # noqa: PLC0415

    if not callable(callback):
        raise TypeError(f"callback must be callable, got {type(callback).__name__}")
    fixed = {k: v for k, v in values.items() if k not in knobs}
    panel = Explorer(controls=controls(knobs, **{k: v for k, v in values.items() if k in knobs}))
    output = widgets.Output()

    def redraw(*_):
        import matplotlib.pyplot as plt  # noqa: PLC0415

        in_kernel = _kernel() is not None
        with output:
            if in_kernel:  # outside a kernel clear_output prints terminal escapes
                output.clear_output(wait=True)
            result = callback(**{n: w.value for n, w in panel.controls.items()}, **fixed)
            panel.last, panel.png, panel.calls = result, _png(result.figure), panel.calls + 1
            plt.close(result.figure)
            if getattr(result, "summary", None):
                print(_summary_line(result.summary))
            if in_kernel:
                from IPython.display import Image, display  # noqa: PLC0415

                display(Image(data=panel.png, format="png"))

    grid = widgets.GridBox(
        list(panel.controls.values()),
        layout=widgets.Layout(grid_template_columns=f"repeat({columns}, {100 / columns:.0f}%)"),
    )
    rows = [grid]
    if manual:
        button = widgets.Button(description="Run", button_style="primary")
        button.on_click(redraw)
        rows.append(button)
    else:
        for control in panel.controls.values():
            control.observe(redraw, names="value")
    panel.widget = widgets.VBox([*rows, output])
    redraw()
    return panel.show() if show else panel
