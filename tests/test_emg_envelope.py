"""Paper 2 EMG chain: envelope against the plain scipy chain, streaming == batch, ground truth."""

import numpy as np
import pytest
from scipy import signal

from repro.emg import StreamingEnvelope, activation, envelope_filters, linear_envelope, remove_offset
from repro.synthetic.human import hold_profile, synthesize_emg

FS = 1500.0


def test_envelope_equals_plain_scipy_chain():
    x = np.random.default_rng(0).standard_normal((6000, 3))
    hp = signal.butter(2, 20.0, "highpass", fs=FS, output="sos")
    lp = signal.butter(2, 2.0, "lowpass", fs=FS, output="sos")
    ref = signal.sosfilt(lp, np.abs(signal.sosfilt(hp, x, axis=0)), axis=0)
    np.testing.assert_allclose(linear_envelope(x, FS), ref, rtol=0, atol=1e-14)
    # 1-D in, 1-D out; the 1 Hz reading of Sec. II-D is a parameter
    assert linear_envelope(x[:, 0], FS).shape == (6000,)
    lp1 = signal.butter(2, 1.0, "lowpass", fs=FS, output="sos")
    np.testing.assert_allclose(
        linear_envelope(x[:, 0], FS, lowpass_hz=1.0),
        signal.sosfilt(lp1, np.abs(signal.sosfilt(hp, x[:, 0]))),
        atol=1e-14,
    )


@pytest.mark.parametrize("sizes", [[1], [7, 8], [8], [50], [1, 300, 3, 1000, 7]])
def test_streaming_equals_batch(sizes):
    x = np.random.default_rng(1).standard_normal((9000, 4)) * 0.2
    batch = linear_envelope(x, FS)
    st = StreamingEnvelope(FS, n_channels=4)
    out, i, k = [], 0, 0
    while i < len(x):
        n = sizes[k % len(sizes)]
        out.append(st.process(x[i : i + n]))
        i, k = i + n, k + 1
    err = np.abs(np.vstack(out) - batch).max()
    assert err < 1e-12, err
    assert st.n_seen == len(x)
    np.testing.assert_allclose(st.last, batch[-1], atol=1e-12)


def test_streaming_single_channel_shapes_and_activation():
    x = np.random.default_rng(2).standard_normal(600) * 0.1
    batch = linear_envelope(x, FS)
    st = StreamingEnvelope(FS, mvc=0.05)
    scalars = [st.process(float(v)) for v in x[:10]]
    assert all(isinstance(v, float) for v in scalars)
    chunk = st.process(x[10:])
    np.testing.assert_allclose(np.r_[scalars, chunk], batch, atol=1e-12)
    st.reset()
    np.testing.assert_allclose(st.process_activation(x), activation(batch, 0.05), atol=1e-11)
    # one frame of every channel
    st8 = StreamingEnvelope(FS, n_channels=8)
    assert st8.process(np.zeros(8)).shape == (8,)


def test_activation_clips_and_uses_per_channel_mvc():
    env = np.array([[0.0, 0.1], [0.05, 0.4], [0.2, 0.1]])
    a = activation(env, np.array([0.1, 0.2]))
    np.testing.assert_allclose(a, [[0.0, 0.5], [0.5, 1.0], [1.0, 0.5]])
    assert activation(0.02, 0.04) == 0.5


def test_envelope_recovers_true_activation():
    a = hold_profile([(4, 0.02), (8, 0.5), (8, 0.05), (5, 0.8), (10, 0.02), (8, 0.3), (4, 0.02)], FS)
    rec = synthesize_emg(a, FS, "triceps", seed=3)
    est = activation(linear_envelope(rec.emg, FS), rec.mvc)
    # the causal 2 Hz low-pass delays the envelope; search the lag (0-0.4 s)
    best = max((np.corrcoef(est[lag:], a[: a.size - lag])[0, 1], lag) for lag in range(0, 600, 5))
    assert best[0] >= 0.95, best
    assert 0.05 < best[1] / FS < 0.3  # group delay of a 2 Hz 2nd-order Butterworth is ~0.11 s
    # steady-state level: the generator's scaling makes the mean envelope A * MVC
    hold = slice(int(6 * FS), int(12 * FS))
    assert abs(est[hold].mean() - 0.5) < 0.03


def test_bad_input():
    with pytest.raises(ValueError, match="fs"):
        linear_envelope(np.zeros(100), 30.0)  # Nyquist 15 Hz < 20 Hz high-pass
    with pytest.raises(ValueError, match="x contains|x=.*NaN or infinite"):
        linear_envelope(np.array([0.0, np.nan, 1.0]), FS)
    with pytest.raises(ValueError, match="mvc"):
        activation(np.ones(3), 0.0)
    with pytest.raises(ValueError, match="mvc"):
        activation(np.ones(3), -1.0)
    with pytest.raises(TypeError, match="x must|x=.*it must"):
        linear_envelope("emg", FS)
    st = StreamingEnvelope(FS, n_channels=2)
    with pytest.raises(ValueError, match="NaN"):
        st.process(np.array([[0.0, np.nan]]))
    with pytest.raises(ValueError, match="NaN"):
        st.process(np.array([[0.0, np.inf]]))
    with pytest.raises(ValueError, match="channels"):
        st.process(np.zeros((5, 3)))
    with pytest.raises(ValueError, match="mvc"):
        StreamingEnvelope(FS, mvc=0.0)
    with pytest.raises(ValueError, match="highpass_hz"):
        envelope_filters(FS, highpass_hz=0.0)


def test_huge_chunk_is_rejected_before_it_touches_the_state():
    rng = np.random.default_rng(3)
    x = rng.standard_normal((64, 2))
    ref = StreamingEnvelope(FS, n_channels=2)
    expected = ref.process(x)
    st = StreamingEnvelope(FS, n_channels=2)
    with pytest.raises(ValueError, match="chunk"):
        st.process(np.full((8, 2), 1e308))  # finite, but its filtering overflows
    with pytest.raises(ValueError, match="chunk"):
        st.process(np.full((8, 2), -1e200))
    # the state is untouched: later chunks give the numbers of a fresh filter
    np.testing.assert_allclose(st.process(x), expected, rtol=0, atol=0)
    assert st.n_seen == 64
    with pytest.raises(ValueError, match=r"x (holds|has values up to)|x=.*beyond 1e\+150"):
        linear_envelope(np.full(100, 1e308), FS)
    with pytest.raises(ValueError, match=r"x (holds|has values up to)|x=.*beyond 1e\+150"):
        linear_envelope(np.r_[np.zeros(6000), -1e308], FS)  # the large-array path of the check


def test_remove_offset():
    x = np.random.default_rng(4).standard_normal((500, 3))
    np.testing.assert_allclose(remove_offset(x + [5.0, -2.0, 1e3]), remove_offset(x), atol=1e-12)
    np.testing.assert_allclose(remove_offset(x).mean(axis=0), 0.0, atol=1e-15)
    assert remove_offset(x[:, 0]).shape == (500,)
    with pytest.raises(ValueError, match="x contains|x=.*NaN or infinite"):
        remove_offset(np.array([0.0, np.nan]))


def test_per_block_activation_path_is_process_activation_number_for_number():
    """The EMG chain's private per-block path (input checked by the chain) gives exactly the
    validated process_activation's activation, state, last value and sample count."""
    rng = np.random.default_rng(4)
    public, fast = StreamingEnvelope(FS, mvc=0.05), StreamingEnvelope(FS, mvc=0.05)
    for n in (50, 1, 7, 50, 300, 50, 2):
        x = rng.standard_normal(n) * rng.choice([0.01, 0.1, 1.0])
        expected = public.process_activation(x)
        got = fast._activation_1d(x)
        assert np.array_equal(got, expected) and got.shape == (n,)
        assert np.array_equal(fast.last, public.last) and fast.n_seen == public.n_seen
        assert np.array_equal(fast._z, public._z)
    assert 0.0 < got.max() <= 1.0


def test_streaming_is_the_same_recursion_for_any_chunking_and_memory_layout():
    """The compiled chunk recursion (repro.emg._kernel) is sosfilt's sample by sample: chunkings
    agree number for number with one whole chunk (a consistency check of our recursion), strided
    and Fortran-ordered chunks give the numbers of contiguous ones, and scipy's batch chain agrees
    to 1e-12 (the peer check)."""
    rng = np.random.default_rng(5)
    x = rng.standard_normal((3001, 3)) * 0.3
    whole = StreamingEnvelope(FS, n_channels=3, mvc=[0.1, 0.2, 0.3])
    a_whole = whole.process_activation(x)
    pieces = StreamingEnvelope(FS, n_channels=3, mvc=[0.1, 0.2, 0.3])
    edges = np.r_[0, np.sort(rng.choice(np.arange(1, 3001), 40, replace=False)), 3001]
    a_pieces = np.vstack([pieces.process_activation(x[a:b]) for a, b in zip(edges[:-1], edges[1:])])
    assert np.array_equal(a_pieces, a_whole) and np.array_equal(pieces.last, whole.last)
    strided = StreamingEnvelope(FS, n_channels=3, mvc=[0.1, 0.2, 0.3])
    wide = np.repeat(x, 2, axis=0)[::2]  # a non-contiguous view with the same values
    assert not wide.flags.c_contiguous
    assert np.array_equal(strided.process_activation(wide[:1500]), a_whole[:1500])
    assert np.array_equal(strided.process_activation(np.asfortranarray(x[1500:])), a_whole[1500:])
    ref = activation(linear_envelope(x, FS), np.array([0.1, 0.2, 0.3]))
    np.testing.assert_allclose(a_whole, ref, rtol=0, atol=1e-12)


def test_a_nan_inside_a_chunk_moves_no_state():
    x = np.random.default_rng(6).standard_normal((40, 2))
    st, ref = StreamingEnvelope(FS, n_channels=2), StreamingEnvelope(FS, n_channels=2)
    st.process(x[:20])
    ref.process(x[:20])
    bad = x[20:].copy()
    bad[13, 1] = np.nan  # late in the chunk: the earlier samples must not have been filtered
    with pytest.raises(ValueError, match="chunk"):
        st.process(bad)
    assert st.n_seen == 20 and np.array_equal(st.last, ref.last)
    assert np.array_equal(st.process(x[20:]), ref.process(x[20:]))
