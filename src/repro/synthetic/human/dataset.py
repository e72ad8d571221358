"""The cached human dataset of ``make data``: a skeleton stream and triceps EMG, as CSV."""

from __future__ import annotations

from pathlib import Path

from repro.synthetic.human.emg import hold_profile, synthesize_emg
from repro.synthetic.human.skeleton import skeleton_stream

__all__ = ["write_cache"]


def write_cache(data_dir: Path, seed: int = 0) -> list[Path]:
    """Write a small human dataset: a 2-min manipulability-experiment skeleton (Sec. III-B
    schedule, 3600 frames) and 30 s of 1500 Hz triceps EMG with its true activation, as CSV.

    Parameters
    ----------
    data_dir : folder to write into (created if missing).
    seed : random seed.

    Returns
    -------
    The paths written.

    Examples
    --------
    >>> import tempfile
    >>> from repro.synthetic.human import write_cache
    >>> d = tempfile.TemporaryDirectory()
    >>> [p.name for p in write_cache(d.name, seed=0)]
    ['human_skeleton.csv', 'human_emg_triceps.csv']
    >>> d.cleanup()
    """
    import pandas as pd  # noqa: PLC0415

    data_dir = Path(data_dir)
    data_dir.mkdir(parents=True, exist_ok=True)
    sched = [("HMP", 17), ("MMP", 17), ("LMP", 17), ("MMP", 17), ("HMP", 17), ("LMP", 17), ("HMP", 18)]
    sk = skeleton_stream(sched, seed=seed)
    cols = {"t": sk.t, "pose": sk.pose, "dropout": sk.dropout}
    for name in ("shoulder_right", "elbow_right", "wrist_right", "shoulder_left"):
        for k, ax in enumerate("xyz"):
            cols[f"{name}_{ax}"] = sk.joints[name][:, k]
    for k in range(4):
        cols[f"q{k + 1}_true"] = sk.q_true[:, k]
    p1 = data_dir / "human_skeleton.csv"
    pd.DataFrame(cols).to_csv(p1, index=False, float_format="%.6g")
    a = hold_profile([(3, 0.02), (6, 0.5), (6, 0.02), (4, 0.7), (6, 0.02), (5, 0.3)], 1500.0)
    rec = synthesize_emg(a, 1500.0, "triceps", seed=seed)
    p2 = data_dir / "human_emg_triceps.csv"
    pd.DataFrame({"t": rec.t, "emg_mv": rec.emg, "activation_true": rec.activation}).to_csv(
        p2, index=False, float_format="%.6g"
    )
    return [p1, p2]
