"""The EMG chain object (repro.fatigue.chain): block by block equals the batch chain."""

from __future__ import annotations

import numpy as np
import pytest

from repro.emg.envelope import StreamingEnvelope, linear_envelope
from repro.fatigue.chain import ChainBlock, EmgFatigueChain
from repro.fatigue.model import FatigueModel
from repro.synthetic import human


def _emg(seconds=20.0, fs=1500.0, seed=0):
    t = np.arange(int(seconds * fs)) / fs
    activation = np.clip(0.1 + 0.5 * (np.sin(2 * np.pi * t / 8.0) > 0), 0, 1)
    return human.synthesize_emg(activation, fs, "triceps", mvc=0.17, seed=seed).emg


def test_blocks_of_any_size_equal_the_batch_chain():
    fs, mvc, t_end, r, a_th = 1500.0, 0.17, 94.6, 0.5, 0.05
    raw = _emg(fs=fs)
    chain = EmgFatigueChain(fs, mvc, t_end, r, a_th)
    rng = np.random.default_rng(1)
    cuts = np.sort(rng.choice(np.arange(1, raw.size), 400, replace=False))
    blocks = [chain.process(b) for b in np.split(raw, cuts)]
    assert all(isinstance(b, ChainBlock) for b in blocks)
    activation = np.concatenate([b.activation for b in blocks])
    fatigue = np.concatenate([b.fatigue for b in blocks])
    expected_a = np.clip(linear_envelope(raw, fs) / mvc, 0.0, 1.0)
    np.testing.assert_allclose(activation, expected_a, atol=1e-9)
    model = FatigueModel.from_endurance(t_end, r, a_th)
    np.testing.assert_allclose(fatigue, model.simulate(activation, fs), atol=1e-12)
    assert chain.fatigue == fatigue[-1] and chain.n_seen == raw.size
    assert 0.05 < chain.fatigue < 1.0  # the profile does fatigue the muscle


def test_reset_and_bad_input():
    chain = EmgFatigueChain(1500.0, 0.17, 94.6)
    first = chain.process(_emg(2.0)).fatigue
    chain.reset()
    assert chain.fatigue == 0.0 and chain.n_seen == 0
    np.testing.assert_array_equal(chain.process(_emg(2.0)).fatigue, first)
    with pytest.raises(ValueError, match="raw"):
        chain.process([0.1, np.nan])
    with pytest.raises(ValueError, match="raw"):
        chain.process(np.zeros((10, 2)))
    with pytest.raises(ValueError, match="fs"):
        EmgFatigueChain(0.0, 0.17, 94.6)
    with pytest.raises(ValueError, match="mvc"):
        EmgFatigueChain(1500.0, -1.0, 94.6)
    with pytest.raises(ValueError, match="recovery_rate"):
        EmgFatigueChain(1500.0, 0.17, 94.6, recovery_rate=-0.1)


def test_per_block_path_is_the_validated_stages_number_for_number():
    """A float block takes the chain's one-check path; a list the validated stages: both give
    exactly what StreamingEnvelope.process_activation and FatigueModel.update_chunk give."""
    fs, mvc, t_end, r, a_th = 1500.0, 0.17, 40.0, 0.5, 0.05
    raw = _emg(6.0, fs=fs, seed=3) * 3.0  # saturates some of the time: activation 1 reached
    fast, slow = EmgFatigueChain(fs, mvc, t_end, r, a_th), EmgFatigueChain(fs, mvc, t_end, r, a_th)
    envelope = StreamingEnvelope(fs, mvc=mvc)
    model = FatigueModel.from_endurance(t_end, r, a_th)
    saw_one = False
    for block in np.split(raw, np.arange(50, raw.size, 50)):
        expected_a = envelope.process_activation(block)
        expected_v = model.update_chunk(expected_a, fs)
        for chain, given in ((fast, block), (slow, block.tolist())):
            out = chain.process(given)
            assert np.array_equal(out.activation, expected_a)
            assert np.array_equal(out.fatigue, expected_v)
            assert chain.fatigue == model.state and chain.n_seen == envelope.n_seen
        saw_one |= bool((expected_a == 1.0).any())
    assert saw_one and 0.0 < fast.fatigue < 1.0


def test_bad_blocks_raise_the_same_errors_on_the_fast_path():
    chain = EmgFatigueChain(1500.0, 0.17, 94.6)
    good = _emg(0.1)
    for bad, err, match in (
        (np.r_[good, np.nan], ValueError, "raw=.*NaN or infinite values"),
        (np.r_[good, -np.inf], ValueError, "raw=.*NaN or infinite values"),
        (np.r_[good, 1e200], ValueError, "raw=.*values beyond 1e\\+150"),
        (np.zeros(0), ValueError, "raw=.*0 rows, fewer than 1"),
        (np.zeros((10, 1)), ValueError, "raw=.*2 dimension"),
        (np.array(["a", "b"]), TypeError, "raw=.*is not allowed"),
    ):
        with pytest.raises(err, match=match):
            chain.process(bad)
    assert chain.n_seen == 0 and chain.fatigue == 0.0  # nothing bad reached the state
    assert chain.process(good.astype(np.float32)).fatigue.shape == good.shape  # other floats: public path
