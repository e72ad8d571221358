"""Paper 1, Fig. 7: three selected demonstrations before and after DTW, their timing errors against
the generator's true warp, and their claims rows."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import pandas as pd

from repro._checks import as_int, check_sampling_rate
from repro._constraints import RATE_HZ, SEED, Instance, validate_params
from repro.align import align_demonstrations
from repro.experiments.fatigue_learning._common import _claim
from repro.experiments.fatigue_learning.learning import JOINT
from repro.experiments.selection import BAND, CHANNEL, WINDOW_S, select_trials
from repro.synthetic.demonstrations import make_demonstrations
from repro.synthetic.semg import BICEPS_CHANNEL
from repro.synthetic.session import make_session


@dataclass(frozen=True)
class DTWExample:
    """Three selected demonstrations before and after DTW (Fig. 7).

    Attributes
    ----------
    trials : numpy.ndarray
        (3,) trial numbers, the reference first.
    raw : list of numpy.ndarray
        Their (n_i, 7) joints, rad.
    alignment : object
        The multivariate DTW onto the first (:func:`repro.align.dtw`).
    data : pandas.DataFrame
        The figure's rows.
    table : pandas.DataFrame
        ``trial``, ``fatigue``, ``samples``, ``dtw_distance_rad``, ``touches_band`` (whether a
        band constrained the path).
    phase_s : tuple of numpy.ndarray
        The generator's truth: each shown trial's reference time per sample, s.

    Examples
    --------
    >>> example = dtw_example(0, fs=25.0)  # doctest: +SKIP
    >>> example.trials.tolist(), example.table.columns.tolist()[:3]  # doctest: +SKIP
    ([15, 16, 23], ['trial', 'fatigue', 'samples'])
    >>> import dataclasses
    >>> [f.name for f in dataclasses.fields(DTWExample)]
    ['trials', 'raw', 'alignment', 'data', 'table', 'phase_s']
    """

    trials: np.ndarray
    raw: list
    alignment: object
    data: pd.DataFrame
    table: pd.DataFrame
    phase_s: tuple = ()  # the generator's truth: each shown trial's reference time per sample, s


@validate_params(
    {"seed": SEED, "fs": RATE_HZ, "joint": JOINT, "channel": CHANNEL, "band": BAND, "window_s": WINDOW_S}
)
def dtw_example(
    seed: int = 0,
    *,
    fs: float = 50.0,
    joint: str = "S0",
    channel: int = BICEPS_CHANNEL,
    band: str = "low",
    window_s: float = 2.0,
) -> DTWExample:
    """Three of the six selected trials, exact multivariate DTW onto the first (paper 1 Sec. 5.3, Fig. 7).

    The three are drawn at random from the seed, at least one on each side of the onset.

    Parameters
    ----------
    seed : int, default 0
        Session seed.
    fs : float, default 50.0
        Joint-recording rate, Hz.
    joint : str, default "S0"
        The paper's name of the joint drawn (``"S0"`` ... ``"W3"``).
    channel : int, default 1
        0-based sEMG channel of the onset.
    band : str or int, default "low"
        Subband of the onset's AIE.
    window_s : float, default 2.0
        Feature window of the onset, s.

    Returns
    -------
    DTWExample

    Examples
    --------
    >>> example = dtw_example(0, fs=25.0)  # doctest: +SKIP
    >>> example.trials.tolist()  # doctest: +SKIP
    [15, 16, 23]
    >>> from repro.experiments.selection import select_trials
    >>> from repro.synthetic.session import make_session
    >>> select_trials(make_session(0), onset_from="truth").trials.tolist()   # the six it learns from
    [1, 8, 15, 16, 23, 30]
    """
    session = make_session(as_int(seed, "seed", minimum=0))
    demos = make_demonstrations(session, fs=check_sampling_rate(fs))
    selection = select_trials(session, channel=channel, band=band, window_s=window_s)
    if joint not in demos.paper_joint_names:
        raise ValueError(f"joint must be one of {list(demos.paper_joint_names)}, got {joint!r}")
    rng = np.random.default_rng(seed)
    chosen = selection.trials.astype(int)
    first = [rng.choice(chosen[:3]), rng.choice(chosen[3:])]
    shown = np.sort([*first, rng.choice([t for t in chosen if t not in first])])
    raw = [demos.joints[t - 1] for t in shown]
    alignment = align_demonstrations(raw, reference=0)
    j = demos.paper_joint_names.index(joint)
    rows = []
    for k, trial in enumerate(shown):
        t_raw = demos.times[trial - 1]
        rows.append(
            pd.DataFrame({"panel": "a_raw", "trial": trial, "t_s": t_raw, f"{joint}_rad": raw[k][:, j]})
        )
        t_ref = np.arange(alignment.aligned.shape[1]) / fs
        rows.append(
            pd.DataFrame(
                {"panel": "b_dtw", "trial": trial, "t_s": t_ref, f"{joint}_rad": alignment.aligned[k, :, j]}
            )
        )
    table = pd.DataFrame(
        {
            "trial": shown,
            "fatigue": session.fatigue[shown - 1],
            "samples": [len(r) for r in raw],
            "dtw_distance_rad": alignment.distances,
            "touches_band": [r.touches_band for r in alignment.results],
        }
    )
    phase = tuple(np.asarray(demos.phase_s[t - 1], dtype=float) for t in shown)
    return DTWExample(shown, raw, alignment, pd.concat(rows, ignore_index=True), table, phase)


@functools.cache
def _example_dtw() -> DTWExample:
    """:func:`dtw_example` at 25 Hz (about 2 s, once per process) for the parameter test."""
    return dtw_example(fs=25.0)


#: The DTW example of Fig. 7 as a parameter.
EXAMPLE = Instance(DTWExample, example=_example_dtw)


@validate_params({"example": EXAMPLE})
def timing_errors(example: DTWExample) -> pd.DataFrame:
    """How far the shown trials are from the reference trial in the generator's true time.

    True time is the generator's reference clock ``phase_s`` (s).  Per trial: on the raw clock
    (same sample index, over the shorter trial), after linear time normalisation (both stretched
    to the reference's length) and along the DTW path (mean ``abs(tau_ref(i) - tau_k(j))`` over
    the path's pairs).

    Parameters
    ----------
    example : DTWExample
        As :func:`dtw_example` returns.

    Returns
    -------
    pandas.DataFrame
        ``trial``, ``raw_s``, ``linear_s``, ``dtw_s`` (s), one row per trial after the first.

    Examples
    --------
    >>> example = dtw_example(0, fs=25.0)  # doctest: +SKIP
    >>> timing_errors(example).round(2).to_dict("list")  # doctest: +SKIP
    {'trial': [16, 23], 'raw_s': [0.97, 5.28], 'linear_s': [1.41, 0.6], 'dtw_s': [0.14, 0.26]}
    >>> from repro.experiments.fatigue_learning import DTW_GOAL
    >>> DTW_GOAL   # Fig. 7's goal: DTW removes at least half of the raw timing error
    0.5
    """
    if not isinstance(example, DTWExample) or len(example.phase_s) != len(example.trials):
        raise TypeError("example must be a DTWExample of dtw_example (with its phase_s truth)")
    ref = example.phase_s[0]
    rows = []
    for k in range(1, len(example.trials)):
        tau = example.phase_s[k]
        n = min(len(ref), len(tau))
        linear = np.interp(np.linspace(0, 1, len(ref)), np.linspace(0, 1, len(tau)), tau)
        path = example.alignment.results[k].path
        rows.append(
            dict(
                trial=int(example.trials[k]),
                raw_s=float(np.mean(np.abs(ref[:n] - tau[:n]))),
                linear_s=float(np.mean(np.abs(ref - linear))),
                dtw_s=float(np.mean(np.abs(ref[path[:, 0]] - tau[path[:, 1]]))),
            )
        )
    return pd.DataFrame(rows, columns=["trial", "raw_s", "linear_s", "dtw_s"])


#: Fig. 7's goal, stated before the numbers: DTW removes at least half of the timing error.
DTW_GOAL = 0.5


@validate_params({"example": EXAMPLE})
def dtw_claims(example: DTWExample) -> list:
    """Fig. 7: DTW aligns trials of different durations, measured against the generator's true warp.

    From :func:`timing_errors`: the worst DTW / raw-clock error ratio (``measured``, against
    :data:`DTW_GOAL`) and DTW against linear time normalisation (``finding``).

    Parameters
    ----------
    example : DTWExample
        As :func:`dtw_example` returns.

    Returns
    -------
    list of Claim
        Two rows.

    Examples
    --------
    >>> example = dtw_example(0, fs=25.0)  # doctest: +SKIP
    >>> [(c.kind, c.status) for c in dtw_claims(example)]  # doctest: +SKIP
    [('measured', 'holds'), ('finding', 'holds')]
    >>> from repro.experiments.fatigue_learning import DTW_GOAL
    >>> f"<= {DTW_GOAL:g}"   # the first row's tolerance
    '<= 0.5'
    """
    errors = timing_errors(example)
    trials = ", ".join(str(int(t)) for t in example.trials)
    return [
        _claim(
            "Fig. 7",
            f"worst timing error after DTW / on the raw clock, trials {trials} onto the first",
            "DTW is applied to align the data along the timeline (Sec. 5.3)",
            float((errors.dtw_s / errors.raw_s).max()),
            f"<= {DTW_GOAL:g}",
            "measured",
            "could fail: a joint-space DTW can match samples that are close in angle but not in time",
            f"goal: DTW removes at least half of the timing error (ratio <= {DTW_GOAL:g})",
        ),
        _claim(
            "Fig. 7",
            f"worst timing error after DTW / after linear time normalisation, trials {trials}",
            "",
            float((errors.dtw_s / errors.linear_s).max()),
            "< 1",
            "finding",
            "could fail: the trials' warps are smooth, so stretching them linearly may already align them",
            "goal: DTW aligns better than stretching the trials to one length (ratio < 1)",
        ),
    ]
