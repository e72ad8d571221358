"""Arbitration-metric profiles of paper 2's pre-experiment (Sec. III-A, Fig. 6).

The pre-experiment feeds the FSM pre-designed metric values, so the "data" are the profiles
themselves; the truth beside them is the interval each sample lies in (``repro.arbitration``).
"""

from __future__ import annotations

from pathlib import Path

from repro._constraints import DURATION_S, PATH, RATE_HZ, SEED, validate_params
from repro.arbitration import pre_experiment

__all__ = ["pre_experiment_profiles", "write_cache"]


@validate_params({"rate_hz": RATE_HZ, "ramp_s": DURATION_S})
def pre_experiment_profiles(rate_hz: float = 200.0, ramp_s: float = 50.0):
    """The eight (m, f) profiles of Fig. 6 (Sec. III-A): a DataFrame (panel, row, column, t, m, f).

    ``rate_hz`` : the FSM's update rate, Hz; ``ramp_s`` : duration of each sweep, s.

    Examples
    --------
    >>> from repro.synthetic.metrics import pre_experiment_profiles
    >>> df = pre_experiment_profiles(rate_hz=10.0, ramp_s=5.0)
    >>> list(df.columns), df.panel.nunique()
    (['panel', 'row', 'column', 't', 'm', 'f'], 8)
    """
    data = pre_experiment(rate_hz=rate_hz, ramp_s=ramp_s)
    return data[["panel", "row", "column", "t", "m", "f"]]


@validate_params({"data_dir": PATH, "seed": SEED})
def write_cache(data_dir: Path, seed: int = 0) -> list[Path]:
    """Write ``<data_dir>/pre_experiment.csv``; returns the paths written.

    The profiles are deterministic: ``seed`` is accepted for the uniform cache interface only.

    Examples
    --------
    >>> import tempfile
    >>> from repro.synthetic.metrics import write_cache
    >>> d = tempfile.TemporaryDirectory()
    >>> [p.name for p in write_cache(d.name)]
    ['pre_experiment.csv']
    >>> d.cleanup()
    """
    path = Path(data_dir) / "pre_experiment.csv"
    pre_experiment_profiles().to_csv(path, index=False, float_format="%.10g")
    return [path]
