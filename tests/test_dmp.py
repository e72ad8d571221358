"""DMP (repro.dmp): canonical system, forcing targets, rollout, temporal scaling, return-to-start."""

from __future__ import annotations

import numpy as np
import pytest

from repro.dmp import DMP, canonical_phase

DT = 0.01
FS = 100.0  # Hz, = 1 / DT
T = np.arange(0.0, 20.0 + DT / 2, DT)
X = T / T[-1]
# Returns to its start (g = theta0) and starts and ends at rest, like the paper's task.
RETURN = 0.3 + 0.5 * np.sin(np.pi * X) ** 2 * np.sin(3 * np.pi * X)
# A point-to-point movement (g != theta0).
REACH = 0.2 + 0.8 * (10 * X**3 - 15 * X**4 + 6 * X**5) + 0.1 * np.sin(2 * np.pi * X) ** 2


def interp_forcing(targets):
    return lambda s: np.interp(s, targets.s[::-1], targets.f[::-1])


def test_canonical_phase_solves_eq3():
    tau, alpha = 20.0, 3.0
    s = canonical_phase(T, tau, alpha)
    assert s[0] == 1.0
    # tau s' = -alpha s, checked by finite differences.
    ds = np.gradient(s, DT, edge_order=2)
    np.testing.assert_allclose(tau * ds, -alpha * s, rtol=1e-4)
    assert s[-1] == pytest.approx(np.exp(-alpha))


def test_critical_damping_default():
    d = DMP(k=64.0)
    assert d.c == 16.0


@pytest.mark.parametrize("demo", [RETURN, REACH], ids=["return", "reach"])
def test_rollout_of_targets_reproduces_demonstration(demo):
    d = DMP(alpha_s=2.0)
    targets = d.forcing_targets(demo, FS)
    roll = d.rollout(
        interp_forcing(targets),
        theta0=demo[0],
        goal=demo[-1],
        tau=targets.tau,
        fs=FS,
        amplitude=targets.amplitude,
    )
    assert roll.theta.shape == demo.shape
    # Euler error O(dt / tau): 1e-3 rad on a 0.7 rad movement.
    assert np.max(np.abs(roll.theta - demo)) < 2e-3


def test_rbf_fit_eq4_reproduces_demonstration():
    d = DMP(alpha_s=2.0, n_basis=60).fit(REACH, FS)
    roll = d.rollout()
    assert np.max(np.abs(roll.theta - REACH)) < 5e-3


def test_temporal_scaling_keeps_the_path():
    d = DMP(alpha_s=2.0)
    targets = d.forcing_targets(RETURN, FS)
    base = d.rollout(
        interp_forcing(targets),
        tau=20.0,
        fs=FS,
        theta0=RETURN[0],
        goal=RETURN[-1],
        amplitude=targets.amplitude,
    )
    fast = d.rollout(
        interp_forcing(targets),
        tau=10.0,
        fs=FS,
        theta0=RETURN[0],
        goal=RETURN[-1],
        amplitude=targets.amplitude,
    )
    assert fast.t[-1] == pytest.approx(10.0)
    # Same path in t / tau: compare fast at t with base at 2t (O(dt / tau) Euler difference).
    np.testing.assert_allclose(fast.theta, np.interp(2 * fast.t, base.t, base.theta), atol=2e-3)


def test_return_to_start_uses_safe_scaling():
    # A literal (g - theta0) would be ~1e-17 here and the targets ~1e19.
    demo = RETURN.copy()
    demo[-1] = demo[0] + 1e-17
    d = DMP(alpha_s=2.0)
    targets = d.forcing_targets(demo, FS)
    assert targets.amplitude == pytest.approx(np.ptp(demo))
    assert np.max(np.abs(targets.f)) < 1e4
    roll = d.rollout(
        interp_forcing(targets),
        theta0=demo[0],
        goal=demo[-1],
        tau=targets.tau,
        fs=FS,
        amplitude=targets.amplitude,
    )
    assert np.max(np.abs(roll.theta - demo)) < 2e-3
    with pytest.raises(ValueError, match="returns to its"):
        DMP(scaling="goal").forcing_targets(RETURN, FS)
    # A point-to-point demonstration keeps the paper's (g - theta0) scaling.
    assert DMP().forcing_targets(REACH, FS).amplitude == pytest.approx(REACH[-1] - REACH[0])


def test_goal_scaling_scales_the_movement():
    d = DMP(alpha_s=2.0, scaling="goal")
    targets = d.forcing_targets(REACH, FS)
    g2 = REACH[0] + 2 * (REACH[-1] - REACH[0])
    roll = d.rollout(
        interp_forcing(targets), theta0=REACH[0], goal=g2, tau=targets.tau, fs=FS, amplitude=g2 - REACH[0]
    )
    np.testing.assert_allclose(roll.theta - REACH[0], 2 * (REACH - REACH[0]), atol=4e-3)


def test_bad_input_raises():
    with pytest.raises(ValueError, match="NaN"):
        DMP().forcing_targets([0.0, np.nan, 1.0, 2.0], FS)
    with pytest.raises(ValueError, match="fs"):
        DMP().forcing_targets(RETURN, 0.0)
    with pytest.raises(ValueError, match="k"):
        DMP(k=-1.0)
    with pytest.raises(ValueError, match="scaling"):
        DMP(scaling="nope")
    from sklearn.exceptions import NotFittedError

    with pytest.raises(NotFittedError, match="not fitted"):
        DMP().rollout(theta0=0.0, goal=0.0, tau=1.0, fs=100.0, amplitude=1.0)
    with pytest.raises(ValueError, match="forcing"):
        DMP().rollout(
            lambda s: np.full_like(s, np.nan), theta0=0.0, goal=0.0, tau=1.0, fs=100.0, amplitude=1.0
        )


def test_nan_start_or_goal_is_refused():
    # A NaN goal used to give NaN forcing targets and NaN weights.
    for key in ("goal", "theta0", "amplitude"):
        with pytest.raises(ValueError, match=key):
            DMP().fit(REACH, FS, **{key: np.nan})
        with pytest.raises(ValueError, match=key):
            DMP().fit(REACH, FS).rollout(**{key: np.inf})
    with pytest.raises(ValueError, match="goal"):
        DMP().amplitude_for(REACH, goal=np.nan)
    with pytest.raises(TypeError, match="goal"):
        DMP().fit(REACH, FS, goal="1.0")
    assert np.all(np.isfinite(DMP().fit(REACH, FS, goal=1.0).weights_))
