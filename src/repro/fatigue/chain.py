"""Paper 2's EMG chain as one object: raw EMG blocks in, activation and fatigue out.

Paper 2 (``arbitration``), Sec. II-D, Eq. (10)-(12), Appendix C: raw EMG (mV) -> 20 Hz high-pass,
rectification, 2 Hz low-pass, divided by the MVC and clipped to [0, 1] (the activation of
Eq. 11, :class:`repro.emg.envelope.StreamingEnvelope`) -> fatigue index V of Eq. (10) with the
capacity of Eq. (12) (:class:`repro.fatigue.model.FatigueModel`).  Blocks are processed in time
order and the filter and fatigue states carry over between them, so the concatenated outputs
equal the batch chain on the concatenated input (tested).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro import limits
from repro._checks import MAX_MAGNITUDE, as_float_array, check_sampling_rate
from repro._constraints import (
    DURATION_S,
    RATE_HZ,
    Array,
    Interval,
    check_declared,
    declare_params,
    validate_params,
)
from repro.emg.envelope import StreamingEnvelope
from repro.fatigue.model import DEFAULT_THRESHOLD, FatigueModel

__all__ = ["EmgFatigueChain", "ChainBlock"]


@dataclass(frozen=True)
class ChainBlock:
    """The chain's output for one block (:meth:`EmgFatigueChain.process`).

    Attributes
    ----------
    activation : ndarray, shape (samples,)
        Activation of Eq. (11), fraction of MVC in [0, 1].
    fatigue : ndarray, shape (samples,)
        V of Eq. (10) after each sample.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.fatigue.chain import EmgFatigueChain
    >>> chain = EmgFatigueChain(fs=1500.0, mvc=0.17, t_end_s=94.6)
    >>> block = chain.process(np.random.default_rng(0).normal(0.0, 0.05, 50))
    >>> block.activation.shape, block.fatigue.shape
    ((50,), (50,))
    """

    activation: np.ndarray
    fatigue: np.ndarray


class EmgFatigueChain:
    """Streaming EMG -> activation (Eq. 11) -> fatigue (Eq. 10, 12) for one muscle.

    Parameters
    ----------
    fs : float
        EMG sampling rate, Hz (paper: 1500).
    mvc : float
        Maximum voluntary contraction, linear-envelope mV (Eq. 11).
    t_end_s : float
        Endurance time at 0.3 MVC, s (Eq. 12).
    recovery_rate : float, default 0.1
        R of Eq. (10), >= 0.
    activation_threshold : float, default :data:`repro.fatigue.model.DEFAULT_THRESHOLD` (0.05)
        Activation threshold A_th of Eq. (10), in [0, 1].

    ``fatigue`` is the latest V (0 before the first block); ``n_seen`` the samples processed.

    Examples
    --------
    Ten seconds of synthetic triceps EMG at 0.5 MVC, fed in 50-sample blocks (the paper's 30 Hz):

    >>> import numpy as np
    >>> from repro.fatigue.chain import EmgFatigueChain
    >>> from repro.synthetic.human import synthesize_emg
    >>> emg = synthesize_emg(np.full(15000, 0.5), 1500.0, "triceps", seed=0).emg
    >>> chain = EmgFatigueChain(fs=1500.0, mvc=0.17, t_end_s=94.6, recovery_rate=0.1)
    >>> blocks = [chain.process(emg[i : i + 50]) for i in range(0, emg.size, 50)]
    >>> activation = np.concatenate([b.activation for b in blocks])
    >>> chain.n_seen, round(float(activation[1500:].mean()), 3), round(chain.fatigue, 3)
    (15000, 0.496, 0.575)

    Eq. (10) on the true activation gives nearly the same fatigue:

    >>> round(float(chain.model.simulate(np.full(15000, 0.5), fs=1500.0)[-1]), 3)
    0.583
    """

    @validate_params(
        {
            "fs": RATE_HZ,
            "mvc": Interval(float, 0.0, MAX_MAGNITUDE, closed="neither"),
            "t_end_s": DURATION_S,
            "recovery_rate": Interval(float, 0.0, 100.0),
            "activation_threshold": Interval(float, 0.0, 1.0),
        }
    )
    def __init__(
        self,
        fs: float,
        mvc: float,
        t_end_s: float,
        recovery_rate: float = 0.1,
        activation_threshold: float = DEFAULT_THRESHOLD,
    ):
        self.fs = check_sampling_rate(fs, "fs")
        self.envelope = StreamingEnvelope(self.fs, mvc=mvc)
        self.model = FatigueModel.from_endurance(t_end_s, recovery_rate, activation_threshold)
        self._dt = 1.0 / self.fs

    @property
    def fatigue(self) -> float:
        """The latest fatigue index V in [0, 1]."""
        return float(self.model.state)

    @property
    def n_seen(self) -> int:
        """Number of EMG samples processed since construction or :meth:`reset`."""
        return self.envelope.n_seen

    @declare_params({"raw": Array(1)})
    def process(self, raw) -> ChainBlock:
        """Run the next block of raw EMG, (samples,) mV, through the chain (Eq. 11, then Eq. 10)."""
        activation = None
        if (
            type(raw) is np.ndarray
            and raw.dtype == np.float64
            and raw.ndim == 1
            and 0 < raw.size <= limits.MAX_ARRAY_VALUES
        ):
            # a float block (the 200 Hz loop's case): the compiled envelope checks every sample
            # before it moves a state, and gives None for a bad one
            activation = self.envelope._activation_1d(raw)
        if activation is None:  # anything else, and bad samples: the declared checks word it
            check_declared(EmgFatigueChain.process, raw=raw)
            activation = self.envelope.process_activation(as_float_array(raw, "raw", ndim=1))
        model = self.model
        if type(model.state) is float:
            fatigue = model._chunk_1d(activation, self._dt)
        else:
            fatigue = model.update_chunk(activation, self.fs)
        return ChainBlock(activation=activation, fatigue=fatigue)

    def reset(self) -> None:
        """Back to rest: filters at rest, V = 0."""
        self.envelope.reset()
        self.model.reset(0.0)
