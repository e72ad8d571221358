"""The causal moving average of repro.emg.smoothing: batch and streaming against the definition."""

import numpy as np
import pytest

from repro.emg import MovingAverage, moving_average

RNG = np.random.default_rng(0)


def test_moving_average_batch_and_stream():
    x = RNG.random(1000)
    ma = moving_average(x, 300)
    ref = np.array([x[max(0, i - 299) : i + 1].mean() for i in range(1000)])
    np.testing.assert_allclose(ma, ref, atol=1e-12)
    st = MovingAverage(300)
    np.testing.assert_allclose([st.update(v) for v in x], ref, atol=1e-12)


def test_moving_average_rejects_overflow():
    with pytest.raises(
        ValueError, match="too large|x has values up to|x=.*beyond 1e\\+150|x=1e\\+308 is not allowed"
    ):
        moving_average(np.full(4, 1e308), 2)
    st = MovingAverage(3)
    st.update(1e150)  # the declared bound, repro.limits.MAX_MAGNITUDE: sums of a window stay finite
    with pytest.raises(ValueError, match="MovingAverage.update: x=1e\\+308 is not allowed"):
        st.update(1e308)
    assert st.update(0.0) == pytest.approx(1e150 / 2)  # the state survived the refused value


def test_bad_window_is_refused():
    with pytest.raises(ValueError, match="window"):
        moving_average(np.ones(5), 0)
