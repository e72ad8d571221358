"""Figure output: every figure is written as PNG + PDF + a CSV data sidecar with the plotted numbers.

Tests check the sidecars, never the pixels.  A notebook calls :func:`save_figure` once per figure
with the same stem as the notebook (``<output_dir>/<stem>.png``, ``.pdf``, ``.csv``); inside a
Jupyter kernel the saved PNG is also displayed in the cell, so every notebook shows its figure
inline, in Jupyter and in the copies papermill executes.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from repro._constraints import PATH, Boolean, Collection, Instance, Options, Vector, validate_params

__all__ = ["FigureFiles", "STYLE", "use_style", "figure_grid", "sidecar_frame", "save_figure", "show_png"]

STYLE = {
    "figure.dpi": 100,
    "savefig.dpi": 150,
    "font.size": 9,
    "axes.titlesize": 9,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
}


@dataclass(frozen=True)
class FigureFiles:
    """Paths written by :func:`save_figure`.

    Attributes
    ----------
    png : Path
        The figure as PNG.
    pdf : Path
        The figure as PDF.
    data : Path
        The CSV data sidecar.

    Examples
    --------
    >>> from pathlib import Path
    >>> from repro.plotting.core import FigureFiles
    >>> files = FigureFiles(Path("out/a.png"), Path("out/a.pdf"), Path("out/a.csv"))
    >>> files.data.name
    'a.csv'
    """

    png: Path
    pdf: Path
    data: Path


def use_style() -> None:
    """Apply the project's plot style (small fonts, light grid) to matplotlib's rcParams.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from repro.plotting.core import STYLE, use_style
    >>> with plt.rc_context():
    ...     use_style()
    ...     print(plt.rcParams["font.size"] == STYLE["font.size"], plt.rcParams["axes.grid"])
    True True
    """
    plt.rcParams.update(STYLE)


#: Most rows or columns of axes in one figure, and the largest figure side, inches (about 30,000
#: pixels at the sidecar's 150 dpi: beyond it the PNG alone needs gigabytes).
MAX_AXES_SIDE = 64
MAX_FIGURE_INCHES = 200.0


@validate_params(
    {
        "layout": Instance(tuple, list),
        "figsize": [Vector(2, 0.1, MAX_FIGURE_INCHES), None],
        "projections": [Instance(Mapping), None],
        "engine": Options(("tight", "constrained", "none")),
    }
)
def figure_grid(layout=(1, 1), *, figsize=None, projections=None, engine: str = "tight", **kwargs):
    """A new figure and its axes, for the ``draw_*(axes, data, ...) -> DataFrame`` plot helpers.

    Parameters
    ----------
    layout : tuple of (int, int) or list of list of str, default (1, 1)
        ``(rows, columns)`` of a plain grid, or a mosaic (a list of rows of labels, as in
        matplotlib's ``Figure.subplot_mosaic``) for axes that span several cells.
    figsize : tuple of (float, float), optional
        ``(width, height)`` of the figure, inches (None: matplotlib's default).
    projections : mapping of str to str, optional
        Label -> projection (e.g. ``{"path": "3d"}``) of some axes of a mosaic.
    engine : {"tight", "constrained", "none"}, default "tight"
        Matplotlib's layout engine, run when the figure is drawn or saved, so the helpers' titles
        and legends are laid out after they are drawn.
    **kwargs
        Passed to ``Figure.subplots`` (``sharex``, ``height_ratios``, ...) or to
        ``Figure.subplot_mosaic``.

    Returns
    -------
    figure : matplotlib.figure.Figure
        The new figure.
    axes : numpy.ndarray or list of matplotlib.axes.Axes
        A (rows, columns) array of axes for a grid; for a mosaic, a list of its axes in the order
        in which their labels first appear (row by row).

    Examples
    --------
    >>> fig, axes = figure_grid((2, 3), figsize=(9, 5), sharex=True)
    >>> axes.shape
    (2, 3)
    >>> fig, (ax3, ax2) = figure_grid([["path", "top"]], projections={"path": "3d"})
    >>> ax3.name, ax2.name
    ('3d', 'rectilinear')
    >>> plt.close("all")
    """
    fig = plt.figure(figsize=figsize, layout=None if engine == "none" else engine)
    if isinstance(layout, tuple) and len(layout) == 2 and all(isinstance(n, int) for n in layout):
        if not all(1 <= n <= MAX_AXES_SIDE for n in layout):
            raise ValueError(
                f"figure_grid: layout={layout!r} is not allowed; it must be (rows, columns), each in "
                f"[1, {MAX_AXES_SIDE}]"
            )
        if projections:
            raise ValueError("projections name axes of a mosaic; a (rows, columns) grid has no labels")
        return fig, fig.subplots(*layout, squeeze=False, **kwargs)
    if isinstance(layout, str) or not all(isinstance(row, (list, tuple)) for row in layout):
        raise TypeError(f"layout must be (rows, columns) or a list of rows of labels, got {layout!r}")
    if len(layout) > MAX_AXES_SIDE or any(len(row) > MAX_AXES_SIDE for row in layout):
        raise ValueError(
            f"figure_grid: layout of {len(layout)} rows is not allowed; it must have at most "
            f"{MAX_AXES_SIDE} rows and columns"
        )
    labels = list(dict.fromkeys(label for row in layout for label in row if label != "."))
    unknown = sorted(set(projections or {}) - set(labels))
    if unknown:
        raise ValueError(f"projections names {unknown}, which are not labels of the layout {labels}")
    per_axes = {label: {"projection": name} for label, name in (projections or {}).items()}
    mosaic = fig.subplot_mosaic([list(row) for row in layout], per_subplot_kw=per_axes, **kwargs)
    return fig, [mosaic[label] for label in labels]


def _new_axes(n: int):
    """``n`` axes of a new (unregistered) figure: one Axes for 1, else a list."""
    axes = list(Figure().subplots(1, n, squeeze=False).ravel())
    return axes[0] if n == 1 else axes


def _axes_param(n: int = 1) -> Instance:
    """The ``axes`` parameter of a ``draw_*`` helper: one Axes, or a sequence or grid of them (the
    helper checks their number); the example holds ``n``."""
    return Instance(Axes, np.ndarray, list, tuple, example=lambda: _new_axes(n))


def _example_data() -> pd.DataFrame:
    return pd.DataFrame({"t_s": [0.0, 1.0], "value": [1.0, 2.0]})


_DATA = Instance(pd.DataFrame, Mapping, example=_example_data)


@validate_params({"data": _DATA})
def sidecar_frame(data) -> pd.DataFrame:
    """Turn a DataFrame, or a mapping panel -> DataFrame, into one long DataFrame.

    With a mapping, the rows of each frame get a leading ``panel`` column holding its key.

    Examples
    --------
    >>> import pandas as pd
    >>> from repro.plotting.core import sidecar_frame
    >>> long = sidecar_frame({"force": pd.DataFrame({"t_s": [0.0, 0.5], "force_N": [0.0, 49.6]}),
    ...                       "level": pd.DataFrame({"t_s": [0.0], "a": [0.1]})})
    >>> print(long.to_string(index=False))
    panel  t_s  force_N   a
    force  0.0      0.0 NaN
    force  0.5     49.6 NaN
    level  0.0      NaN 0.1
    """
    if isinstance(data, pd.DataFrame):
        return data.reset_index(drop=True)
    if isinstance(data, Mapping):
        if not data:
            raise ValueError("data must not be an empty mapping")
        frames = []
        for key, frame in data.items():
            if not isinstance(frame, pd.DataFrame):
                raise TypeError(f"data[{key!r}] must be a pandas DataFrame, got {type(frame).__name__}")
            frames.append(frame.assign(panel=str(key))[["panel", *frame.columns]])
        return pd.concat(frames, ignore_index=True)
    raise TypeError(f"data must be a DataFrame or a mapping of DataFrames, got {type(data).__name__}")


def _in_kernel() -> bool:
    """True inside a Jupyter (IPython) kernel, where a cell can show an image."""
    try:
        from IPython import get_ipython  # noqa: PLC0415 (IPython is optional for the library)
    except ImportError:
        return False
    shell = get_ipython()
    return shell is not None and getattr(shell, "kernel", None) is not None


@validate_params({"path": PATH})
def show_png(path) -> bool:
    """Display the PNG file ``path`` as an ``image/png`` cell output when running in a kernel.

    Returns True when it was displayed; outside a kernel (scripts, tests) it does nothing.

    Examples
    --------
    >>> from repro.plotting.core import show_png
    >>> show_png("figures/any.png")  # not in a Jupyter kernel: nothing shown, nothing read
    False
    """
    if not _in_kernel():
        return False
    from IPython.display import Image, display  # noqa: PLC0415

    display(Image(data=Path(path).read_bytes(), format="png"))
    return True


@validate_params(
    {
        "fig": Instance(Figure, example=Figure),
        "stem": Instance(str),
        "data": _DATA,
        "output_dir": PATH,
        "allow_nan": Collection(),
        "close": Boolean(),
        "show": [Boolean(), None],
    }
)
def save_figure(
    fig,
    stem: str,
    data,
    output_dir,
    *,
    allow_nan: Iterable[str] = (),
    close: bool = True,
    show: bool | None = None,
) -> FigureFiles:
    """Write ``fig`` as ``<output_dir>/<stem>.png`` and ``.pdf`` and ``data`` as ``<stem>.csv``.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    stem : str
        File stem, the notebook's name (e.g. ``"arbitration_fig06_pre_experiment"``).
    data : DataFrame or mapping of str to DataFrame
        The plotted numbers, one frame or one per panel (see :func:`sidecar_frame`).
    output_dir : str or Path
        Folder, created if missing (notebooks pass the validated ``output_dir`` parameter, see
        :func:`repro.notebook.check_parameters`).
    allow_nan : iterable of str, default ()
        Columns in which NaN is meaningful (e.g. a metric that is "not measured"); NaN in any
        other numeric column raises ``ValueError``, so a broken computation never reaches a figure.
        Infinite values raise in every column.  With a mapping, each panel is checked on its own
        columns (columns of other panels are blank in the long CSV, not NaN).
    close : bool, default True
        Close the figure after writing (a notebook then shows the saved PNG).
    show : bool, optional
        Display the saved PNG in the notebook cell; None (the default) shows it whenever the call
        runs inside a Jupyter kernel.

    Returns
    -------
    FigureFiles

    Examples
    --------
    >>> import tempfile
    >>> import pandas as pd
    >>> from repro.plotting.core import figure_grid, save_figure
    >>> fig, axes = figure_grid((1, 1), figsize=(3, 2))
    >>> data = pd.DataFrame({"t_s": [0.0, 1.0, 2.0], "f": [0.0, 0.2, float("nan")]})
    >>> _ = axes[0, 0].plot(data.t_s, data.f)
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     files = save_figure(fig, "example", data, folder, allow_nan=["f"])
    ...     print([p.name for p in (files.png, files.pdf, files.data)], files.data.read_text().splitlines())
    ['example.png', 'example.pdf', 'example.csv'] ['t_s,f', '0,0', '1,0.2', '2,']
    """
    if not isinstance(stem, str) or not stem or "/" in stem:
        raise ValueError(f"stem must be a non-empty file stem without '/', got {stem!r}")
    frame = sidecar_frame(data)
    if frame.empty:
        raise ValueError("data has no rows: a figure's sidecar must hold the plotted numbers")
    allowed = set(allow_nan)
    # Panels are checked one by one: a column that a panel does not have is blank in the long
    # sidecar, which is not a NaN of that panel's numbers.
    panels = data.items() if isinstance(data, Mapping) else [(None, frame)]
    for key, panel in panels:
        numeric = panel.select_dtypes(include=[np.number])
        where = "" if key is None else f" (panel {key!r})"
        bad = [c for c in numeric.columns if c not in allowed and numeric[c].isna().any()]
        if bad:
            raise ValueError(f"figure data for {stem!r}{where} has NaN in column(s) {bad}")
        infinite = [c for c in numeric.columns if np.isinf(numeric[c].to_numpy(dtype=float)).any()]
        if infinite:
            raise ValueError(f"figure data for {stem!r}{where} has inf in column(s) {infinite}")
    if isinstance(output_dir, bool) or not isinstance(output_dir, (str, Path)) or not str(output_dir):
        raise TypeError(f"output_dir must be a non-empty path, got {output_dir!r}")
    out = Path(output_dir).expanduser().resolve()
    out.mkdir(parents=True, exist_ok=True)
    files = FigureFiles(out / f"{stem}.png", out / f"{stem}.pdf", out / f"{stem}.csv")
    # Fixed metadata keeps the files byte-stable across runs (no creation date, no version stamp).
    fig.savefig(files.png, metadata={"Software": None})
    fig.savefig(files.pdf, metadata={"CreationDate": None, "Producer": None, "Creator": None})
    frame.to_csv(files.data, index=False, float_format="%.10g")
    if close:
        plt.close(fig)
    if show is None or show:
        show_png(files.png)
    return files
