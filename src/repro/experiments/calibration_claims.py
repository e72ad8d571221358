"""Paper 2's calibration statements (App. C.3, App. Figs. 4-5) checked on the synthetic exercises.

The protocol (three 3 s maximal pushes, their envelope maxima averaged into the MVC; three holds
at 0.3 MVC inside a +/-0.1 band, their durations averaged into T_end) is run on synthetic sessions
whose true MVC and hold times are known (:mod:`repro.synthetic.human`): whether it recovers them is
a ``finding`` of ours.  The paper's calibrated values (MVC 0.09 mV and T_end 40 s for the
latissimus dorsi of Sec. III-D; 0.17 mV and 94.6 s for the triceps of Sec. III-E) are set in our
experiments (:data:`repro.experiments.closed_loop.EXPERIMENTS`): ``consistency``.
"""

from __future__ import annotations

import numpy as np

from repro._constraints import Instance, Interval, validate_params
from repro.experiments.claims import Claim
from repro.experiments.closed_loop import EXPERIMENTS
from repro.fatigue.calibration import EnduranceCalibration, MvcCalibration

__all__ = ["CALIBRATION_GOAL", "mvc_claims", "endurance_claims", "sigmoid_centre_claim"]

#: The goal of both exercises, stated before running them: the protocol recovers the truth within 10 %.
CALIBRATION_GOAL = 0.10

_GOAL = f"{CALIBRATION_GOAL:.0%} (relative error <= {CALIBRATION_GOAL:g})"
_SET = "holds by: our experiments take the paper's value (repro.experiments.closed_loop.EXPERIMENTS)"


def _claim(fig, claim, paper_value, ours, tolerance, kind, because, source) -> Claim:
    return Claim("arbitration", fig, claim, paper_value, float(ours), tolerance, kind, because, source)


def _relative(estimate: float, truth: float, name: str) -> float:
    if not truth > 0:
        raise ValueError(f"{name} must be positive, got {truth!r}")
    return abs(float(estimate) - float(truth)) / float(truth)


def _example_mvc() -> MvcCalibration:
    # only the common parameter test's example: a real calibration of three noise takes
    from repro.fatigue import calibrate_mvc  # noqa: PLC0415

    rng = np.random.default_rng(0)
    return calibrate_mvc([rng.normal(0.0, 0.1, 1500) for _ in range(3)], 1500.0)


def _example_endurance() -> EnduranceCalibration:
    from repro.fatigue import calibrate_endurance  # noqa: PLC0415

    return calibrate_endurance(np.r_[np.zeros(50), np.full(400, 0.3), np.zeros(50)], 100.0, 1.0)


_POSITIVE = Interval(float, 0.0, 1e150, closed="neither")


@validate_params(
    {
        "cal": Instance(MvcCalibration, example=_example_mvc),
        "true_mvc": _POSITIVE,
        "muscle": Instance(str),
    }
)
def mvc_claims(cal: MvcCalibration, true_mvc: float, muscle: str) -> list[Claim]:
    """App. Fig. 4: the MVC protocol against the synthetic truth, and Sec. III-D/E's MVC values.

    Examples
    --------
    >>> from repro.fatigue import calibrate_mvc
    >>> from repro.synthetic.human import mvc_session
    >>> s = mvc_session("triceps", 1500.0, seed=0)
    >>> rows = mvc_claims(calibrate_mvc(s.trials, 1500.0), s.mvc, "triceps")
    >>> rows[0].status
    'holds'
    """
    if not isinstance(cal, MvcCalibration):
        raise TypeError(f"cal must be an MvcCalibration (calibrate_mvc), got {type(cal).__name__}")
    return [
        _claim(
            "App. Fig. 4",
            f"|MVC estimate - true MVC| / true MVC, three 3 s maximal pushes, {muscle}",
            "the maxima of the three 3 s envelopes averaged into the MVC (App. C.3)",
            _relative(cal.mvc, true_mvc, "true_mvc"),
            f"<= {CALIBRATION_GOAL:g}",
            "finding",
            "could fail: the maximum of a noisy envelope over-reads the contraction level",
            f"goal: the protocol recovers the synthetic MVC within {_GOAL}",
        ),
        _claim(
            "Sec. III-D, III-E",
            "MVC of the multi-metric (latissimus dorsi) and high-manipulability (triceps) runs, mV (sum)",
            "MVC = 0.09 mV (Sec. III-D) and 0.17 mV (Sec. III-E)",
            EXPERIMENTS["multi_metric"].mvc + EXPERIMENTS["high_manipulability"].mvc,
            "in [0.2599, 0.2601]",
            "consistency",
            _SET,
            "paper: 'tuned the fatigue model parameters to $MVC = 0.09mV$'",
        ),
    ]


@validate_params(
    {
        "cal": Instance(EnduranceCalibration, example=_example_endurance),
        "true_t_end_s": _POSITIVE,
        "muscle": Instance(str),
    }
)
def endurance_claims(cal: EnduranceCalibration, true_t_end_s: float, muscle: str) -> list[Claim]:
    """App. Fig. 5: the T_end protocol against the synthetic truth, and Sec. III-D/E's T_end values.

    Parameters
    ----------
    cal : EnduranceCalibration
        The protocol's estimate (:func:`repro.fatigue.calibrate_endurance`).
    true_t_end_s : float
        The synthetic person's endurance time, s (> 0).
    muscle : str
        Muscle named in the claim text (e.g. ``"triceps"``).

    Returns
    -------
    list of Claim
        Two rows: the relative error of ``cal.t_end_s`` (``finding``, within
        ``CALIBRATION_GOAL``) and the sum of the two experiments' T_end (``consistency``).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.fatigue import calibrate_endurance
    >>> hold = np.r_[np.zeros(50), np.full(400, 0.3), np.zeros(50)]   # 4 s at 0.3 MVC, 100 Hz
    >>> rows = endurance_claims(calibrate_endurance(hold, 100.0, 1.0), 4.0, "triceps")
    >>> [(r.kind, r.status) for r in rows]
    [('finding', 'holds'), ('consistency', 'holds')]
    """
    if not isinstance(cal, EnduranceCalibration):
        raise TypeError(
            f"cal must be an EnduranceCalibration (calibrate_endurance), got {type(cal).__name__}"
        )
    return [
        _claim(
            "App. Fig. 5",
            f"|T_end estimate - true T_end| / true T_end, three holds at 0.3 MVC +/- 0.1, {muscle}",
            "three 'official' takes averaged into T_end (App. C.3)",
            _relative(cal.t_end_s, true_t_end_s, "true_t_end_s"),
            f"<= {CALIBRATION_GOAL:g}",
            "finding",
            "could fail: the envelope's ripple leaves the band before the activation does",
            f"goal: the protocol recovers the synthetic T_end within {_GOAL}",
        ),
        _claim(
            "Sec. III-D, III-E",
            "T_end of the multi-metric and high-manipulability runs, s (sum)",
            "T_end = 40 s (Sec. III-D) and 94.6 s (Sec. III-E)",
            EXPERIMENTS["multi_metric"].t_end_s + EXPERIMENTS["high_manipulability"].t_end_s,
            "in [134.59, 134.61]",
            "consistency",
            _SET,
            "paper: 'The resulting $MVC = 0.17$ mV, and the resulting $T_{end} = 94.6$ seconds'",
        ),
    ]


def sigmoid_centre_claim() -> Claim:
    """Sec. II-C's sigmoid, 0.5 at m = 1.0283, against ours.

    The row is ``not comparable``: the paper's arm model and raw m scale are not published; our
    centre is calibrated on our arm model's medium pose.

    Returns
    -------
    Claim
        Our raw m (rad/m) at which the sigmoid is 0.5, tested against the paper's +/- 10 %.

    Examples
    --------
    >>> c = sigmoid_centre_claim()
    >>> c.kind, c.figure
    ('not comparable', 'Sec. II-C')
    """
    from repro.manipulability.normalization import MODEL_CENTER, PAPER_CENTER  # noqa: PLC0415

    return _claim(
        "Sec. II-C",
        "raw m at which our sigmoid is 0.5 (our arm model's medium pose), rad/m",
        f"the sigmoid is 0.5 at m = {PAPER_CENTER:g}",
        MODEL_CENTER,
        f"in [{0.9 * PAPER_CENTER:.4g}, {1.1 * PAPER_CENTER:.4g}]",
        "not comparable",
        "needs: the paper's arm model (segments, singular-value handling), which sets the raw m scale",
        f"paper: 'The m value is then normalized using a sigmoid function with 0.5 value on $m = {PAPER_CENTER:g}$' "
        "(read as +/- 10 %)",
    )
