"""Discrete dynamic movement primitive of one joint, paper 1 Eq. (2)-(5).

Transformation system (Eq. 2) and canonical system (Eq. 3)::

    tau * omega' = k (g - theta) - c omega + A s f(s),    tau * theta' = omega,
    tau * s'     = -alpha_s s,  s(0) = 1   =>   s(t) = exp(-alpha_s t / tau)

``f(s)`` is either the normalised-RBF expansion of Eq. (4)-(5) (:meth:`DMP.fit`) or any callable
of ``s``, e.g. the GMR of the weighted GMM (Eq. 13), passed to :meth:`DMP.rollout`.
Damping defaults to critical, ``c = 2 sqrt(k)``.  ``tau`` is the duration of the movement in
seconds, so the same learned ``f(s)`` replayed with another ``tau`` gives the same path in
``t / tau`` (temporal scaling).

**Return-to-start demonstrations (safe scaling, ours).**  Eq. (2) scales the forcing term by
``A = g - theta0``.  A demonstration that returns to where it started (paper 1's task: the pen
starts and ends on the obstacle) has ``g - theta0 ~ 0``: the forcing targets
``f = (...) / ((g - theta0) s)`` blow up (a peer library produced weights of 2e18) and any goal
change flips or explodes the movement.  With ``scaling="auto"`` (default) we use
``A = g - theta0`` only when ``|g - theta0| >= 0.1 * range(theta)`` and otherwise the
demonstration's range ``A = max(theta) - min(theta)`` (> 0), which keeps the targets of the order
of the accelerations and loses only spatial scaling with the goal, meaningless for a movement that
returns to its start.  ``scaling="goal"`` is the paper's literal choice, ``"range"`` always uses the
range, and an explicit ``amplitude`` overrides all (the learning pipeline passes one amplitude per
joint so that the six demonstrations' targets share one scale).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from sklearn.exceptions import NotFittedError

from repro import limits
from repro._checks import (
    MAX_MAGNITUDE,
    as_bounded_float,
    as_float_array,
    as_int,
    as_positive_float,
    check_count,
    check_sampling_rate,
    sample_count,
)
from repro._constraints import DURATION_S, RATE_HZ, Array, Interval, IsCallable, Options, validate_params

#: A finite real within the library's magnitude bound (angles, goals, amplitudes).
_REAL = Interval(float, -limits.MAX_MAGNITUDE, limits.MAX_MAGNITUDE)

__all__ = ["DMP", "ForcingTargets", "Rollout", "canonical_phase"]

_SCALINGS = ("auto", "goal", "range")


@validate_params(
    {
        "t": Array((0, 1)),
        "tau": Interval(float, 0.0, limits.MAX_DURATION_S, closed="right"),
        "alpha_s": Interval(float, 0.0, 1e4, closed="right"),
    }
)
def canonical_phase(t, tau: float, alpha_s: float) -> np.ndarray:
    """Phase ``s(t) = exp(-alpha_s t / tau)`` of the canonical system, Eq. (3) with ``s0 = 1``.

    Parameters
    ----------
    t : times, s (array-like, >= 0).
    tau : temporal scaling factor (movement duration), s.
    alpha_s : time constant of the canonical system (dimensionless).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.dmp import canonical_phase
    >>> canonical_phase(np.array([0.0, 1.0, 2.0]), tau=2.0, alpha_s=1.0).round(4)
    array([1.    , 0.6065, 0.3679])
    """
    t = as_float_array(t, "t")
    tau = as_positive_float(tau, "tau")
    alpha_s = as_positive_float(alpha_s, "alpha_s")
    return np.exp(-alpha_s * t / tau)


@dataclass(frozen=True)
class ForcingTargets:
    """Forcing-term targets of one demonstration (:meth:`DMP.forcing_targets`).

    Attributes
    ----------
    t : ndarray, shape (n,)
        Time, s.
    s : ndarray, shape (n,)
        Phase.
    f : ndarray, shape (n,)
        Target values of f(s).
    theta0 : float
        Start angle, rad.
    goal : float
        Goal angle, rad.
    amplitude : float
        The scaling ``A`` used.
    tau : float
        Duration of the demonstration, s.
    fs : float
        Sampling rate, Hz.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.dmp import DMP
    >>> theta = 0.5 * (1 - np.cos(np.pi * np.linspace(0.0, 1.0, 101)))  # 0 -> 1 rad in 1 s
    >>> ft = DMP().forcing_targets(theta, fs=100.0)
    >>> ft.t.shape, ft.theta0, ft.goal, ft.tau, ft.fs
    ((101,), 0.0, 1.0, 1.0, 100.0)
    """

    t: np.ndarray
    s: np.ndarray
    f: np.ndarray
    theta0: float
    goal: float
    amplitude: float
    tau: float
    fs: float


@dataclass(frozen=True)
class Rollout:
    """An integrated DMP trajectory (:meth:`DMP.rollout`).

    Attributes
    ----------
    t : ndarray, shape (n,)
        Time, s.
    s : ndarray, shape (n,)
        Phase of the canonical system.
    theta : ndarray, shape (n,)
        Joint angle, rad.
    omega : ndarray, shape (n,)
        Scaled velocity ``tau * dtheta/dt``, rad.

    Examples
    --------
    >>> import numpy as np
    >>> from repro.dmp import DMP
    >>> theta = 0.5 * (1 - np.cos(np.pi * np.linspace(0.0, 1.0, 101)))
    >>> r = DMP().fit(theta, fs=100.0).rollout()
    >>> r.t.shape, r.theta.shape, r.omega.shape
    ((101,), (101,), (101,))
    >>> print(f"{r.s[0]:.3f} -> {r.s[-1]:.3f}")
    1.000 -> 0.368
    """

    t: np.ndarray
    s: np.ndarray
    theta: np.ndarray
    omega: np.ndarray


class DMP:
    """Discrete DMP of one joint, Eq. (2)-(5).

    Parameters
    ----------
    k : float, default 100.0
        Spring constant (> 0, in units of the normalised time ``t / tau``).
    c : float or None, default None
        Damping; None gives critical damping ``2 sqrt(k)``.
    alpha_s : float, default 1.0
        Canonical-system time constant, Eq. (3); ``s`` falls to ``exp(-alpha_s)`` at ``t = tau``.
    n_basis : int, default 30
        Number of normalised RBFs for :meth:`fit` (Eq. 4-5).
    scaling : {"auto", "goal", "range"}, default "auto"
        How ``A`` is chosen (see the module docstring).

    Not a scikit-learn estimator, by design: :meth:`fit` learns from one time series and its
    sampling rate, not from a (samples, features) data matrix, and a DMP is mostly used unfitted, as
    the holder of the gains of Eq. (2) that :meth:`rollout` integrates with an external forcing term
    (the GMR of the W-GMM).  So the constructor validates its gains at once (``c`` is the damping
    actually used).  It follows the other conventions: :meth:`fit` returns ``self`` and sets
    attributes ending in ``_`` (``weights_``, ``targets_``); an unfitted DMP asked for its RBF
    forcing term raises scikit-learn's ``NotFittedError`` (a ``ValueError``).

    Examples
    --------
    >>> import numpy as np
    >>> from repro.dmp import DMP
    >>> t = np.linspace(0.0, 2.0, 201)
    >>> theta = 0.3 + 0.8 * np.sin(0.25 * np.pi * t) ** 2  # 0.3 -> 1.1 rad over 2 s at 100 Hz
    >>> dmp = DMP(k=100.0, n_basis=30).fit(theta, fs=100.0)
    >>> float(dmp.c), dmp.weights_.shape
    (20.0, (30,))
    >>> r = dmp.rollout()
    >>> print(f"max error {np.abs(r.theta - theta).max():.4f} rad, end {r.theta[-1]:.3f} rad")
    max error 0.0003 rad, end 1.100 rad
    >>> new = dmp.rollout(goal=1.5, tau=1.0)  # the same movement to a new goal, twice as fast
    >>> print(f"{new.t[-1]:.1f} s, end {new.theta[-1]:.2f} rad")
    1.0 s, end 1.50 rad
    >>> DMP().forcing(np.array([1.0]))
    Traceback (most recent call last):
        ...
    sklearn.exceptions.NotFittedError: this DMP is not fitted; call fit() or pass a forcing callable to rollout()
    """

    @validate_params(
        {
            "k": Interval(float, 0.0, 1e8, closed="right"),
            "c": [Interval(float, 0.0, 1e8, closed="right"), None],
            "alpha_s": Interval(float, 0.0, 1e4, closed="right"),
            "n_basis": Interval(int, 1, limits.MAX_BASIS),
            "scaling": Options(_SCALINGS),
        }
    )
    def __init__(
        self,
        k: float = 100.0,
        c: float | None = None,
        alpha_s: float = 1.0,
        n_basis: int = 30,
        scaling: str = "auto",
    ):
        self.k = as_positive_float(k, "k")
        self.c = 2.0 * np.sqrt(self.k) if c is None else as_positive_float(c, "c")
        self.alpha_s = as_positive_float(alpha_s, "alpha_s")
        self.n_basis = as_int(n_basis, "n_basis", minimum=1)
        if scaling not in _SCALINGS:
            raise ValueError(f"scaling must be one of {_SCALINGS}, got {scaling!r}")
        self.scaling = scaling

    # -- scaling -------------------------------------------------------------------------------
    @validate_params({"theta": Array(1, min_samples=2), "theta0": [_REAL, None], "goal": [_REAL, None]})
    def amplitude_for(self, theta, theta0: float | None = None, goal: float | None = None) -> float:
        """The forcing-term scale ``A`` for a demonstration ``theta`` (see the module docstring)."""
        theta = as_float_array(theta, "theta", ndim=1, min_samples=2)
        theta0 = float(theta[0]) if theta0 is None else as_bounded_float(theta0, "theta0")
        goal = float(theta[-1]) if goal is None else as_bounded_float(goal, "goal")
        span = float(np.ptp(theta))
        offset = goal - theta0
        if self.scaling == "goal":
            if offset == 0.0:
                raise ValueError(
                    "scaling='goal' needs goal != theta0 (this demonstration returns to its "
                    "start); use scaling='auto' or 'range'"
                )
            return offset
        if self.scaling == "auto" and abs(offset) >= 0.1 * span and offset != 0.0:
            return offset
        if span <= 0.0:
            return 1.0  # a constant demonstration: f = 0 whatever the scale
        return span

    # -- learning ------------------------------------------------------------------------------
    @validate_params(
        {
            "theta": Array(1, min_samples=2),
            "fs": RATE_HZ,
            "theta0": [_REAL, None],
            "goal": [_REAL, None],
            "amplitude": [_REAL, None],
        }
    )
    def forcing_targets(
        self,
        theta,
        fs: float,
        *,
        theta0: float | None = None,
        goal: float | None = None,
        amplitude: float | None = None,
    ) -> ForcingTargets:
        """Targets of ``f(s)`` that make Eq. (2) reproduce the demonstration ``theta`` exactly.

        ``f = (tau^2 theta'' - k (g - theta) + c tau theta') / (A s)`` (Eq. 2 solved for f) with
        ``tau`` the duration ``(n - 1) / fs``, derivatives by second-order finite differences.

        Parameters
        ----------
        theta : (n,) joint angle, rad, sampled at ``fs`` (n >= 3).
        fs : sampling rate, Hz.
        theta0, goal : start and goal (default: first and last sample), rad.
        amplitude : override for ``A`` (must be non-zero).
        """
        theta = as_float_array(theta, "theta", ndim=1, min_samples=3)
        fs = check_sampling_rate(fs)
        dt = 1.0 / fs
        theta0 = float(theta[0]) if theta0 is None else as_bounded_float(theta0, "theta0")
        goal = float(theta[-1]) if goal is None else as_bounded_float(goal, "goal")
        amp = (
            self.amplitude_for(theta, theta0, goal)
            if amplitude is None
            else as_bounded_float(amplitude, "amplitude", nonzero=True)
        )
        if not abs(amp) >= 1.0 / MAX_MAGNITUDE:  # only a computed A: a given one is checked above
            raise ValueError(
                f"the forcing scale A={amp:g} taken from theta (its range or goal - theta0) is below "
                f"{1.0 / MAX_MAGNITUDE:g}: the targets f / A would overflow (check the units of theta)"
            )
        n = theta.size
        tau = (n - 1) * dt
        t = np.arange(n) * dt
        s = np.exp(-self.alpha_s * t / tau)
        d1 = np.gradient(theta, dt, edge_order=2)
        d2 = np.gradient(d1, dt, edge_order=2)
        f = (tau**2 * d2 - self.k * (goal - theta) + self.c * tau * d1) / (amp * s)
        return ForcingTargets(t=t, s=s, f=f, theta0=theta0, goal=goal, amplitude=amp, tau=tau, fs=fs)

    def _basis(self, s: np.ndarray) -> np.ndarray:
        """Normalised RBFs of Eq. (5), centres spread evenly in time (so geometrically in s)."""
        centres = np.exp(-self.alpha_s * np.linspace(0.0, 1.0, self.n_basis))
        if self.n_basis > 1:
            widths = 1.0 / np.diff(centres) ** 2
            widths = np.append(widths, widths[-1])
        else:
            widths = np.ones(1)
        psi = np.exp(-widths * (s[:, None] - centres) ** 2)
        total = psi.sum(axis=1, keepdims=True)
        if not np.all(total > 0.0):
            far = s[np.flatnonzero(~(total[:, 0] > 0.0))[0]]
            raise ValueError(
                f"s holds phases too far from (0, 1] (e.g. {far:g}): every basis function underflows to 0"
            )
        return psi / total

    @validate_params({"theta": Array(1, min_samples=2), "fs": RATE_HZ})
    def fit(self, theta, fs: float, **kwargs) -> DMP:
        """Learn the RBF weights ``gamma`` of Eq. (4)-(5) by least squares on the forcing targets.

        ``theta`` (n,) rad sampled at ``fs`` (Hz); keyword arguments (``theta0``, ``goal``,
        ``amplitude``) go to :meth:`forcing_targets`.  Sets ``targets_``, ``weights_``.
        """
        targets = self.forcing_targets(theta, fs, **kwargs)
        phi = self._basis(targets.s)
        self.weights_, *_ = np.linalg.lstsq(phi, targets.f, rcond=None)
        self.targets_ = targets
        return self

    @validate_params({"s": [Array((0, 1)), _REAL]})
    def forcing(self, s) -> np.ndarray:
        """``f(s)`` of Eq. (4) with the fitted weights."""
        if not hasattr(self, "weights_"):
            raise NotFittedError("this DMP is not fitted; call fit() or pass a forcing callable to rollout()")
        s = as_float_array(s, "s", ndim=1)
        return self._basis(s) @ self.weights_

    # -- reproduction --------------------------------------------------------------------------
    def _grid(self, tau: float, fs: float, n_steps, max_step: float) -> tuple[int, int]:
        """Output samples ``n`` and sub-steps per output interval of :meth:`rollout`, both bounded."""
        if n_steps is None:
            n = sample_count(tau, fs, "tau") + 1
        else:
            n = as_int(n_steps, "n_steps", minimum=2)
            check_count(n, f"n_steps={n}")
        sub_steps = np.ceil(np.sqrt(self.k) * (1.0 / fs / tau) / max_step)  # inf for a tiny tau
        check_count(
            (n - 1) * max(sub_steps, 1.0),
            f"the integration grid of tau={tau:g} s, fs={fs:g} Hz, max_step={max_step:g}",
        )
        return n, max(1, int(sub_steps))

    @validate_params(
        {
            "forcing": [IsCallable(), Array(1), None],
            "theta0": [_REAL, None],
            "goal": [_REAL, None],
            "tau": [DURATION_S, None],
            "fs": [RATE_HZ, None],
            "amplitude": [_REAL, None],
            "n_steps": [Interval(int, 1, limits.MAX_STEPS), None],
            "max_step": Interval(float, 0.0, 1.0, closed="right"),
        }
    )
    def rollout(
        self,
        forcing=None,
        *,
        theta0: float | None = None,
        goal: float | None = None,
        tau: float | None = None,
        fs: float | None = None,
        amplitude: float | None = None,
        n_steps: int | None = None,
        max_step: float = 0.01,
    ) -> Rollout:
        """Integrate Eq. (2)-(3) from ``theta(0) = theta0``, ``omega(0) = 0``.

        Parameters
        ----------
        forcing : callable mapping an array of phases to ``f(s)`` (vectorised), or an (n,) array of
            ``f`` at the output samples (linearly interpolated between them); ``None`` uses the
            RBF weights of :meth:`fit`.
        theta0, goal, amplitude : start, goal (rad) and ``A``; default: those of the fitted demo.
        tau : duration, s (temporal scaling); default: the fitted demo's.
        fs : output sampling rate, Hz; default: the fitted demo's.
        n_steps : number of samples returned; default ``round(tau * fs) + 1`` (ends at ``t = tau``).
        max_step : largest ``sqrt(k) * h`` of the integration sub-step ``h`` (normalised time):
            each output interval is split into enough semi-implicit Euler sub-steps, so the
            result does not depend on the sampling rate (stiff springs need small steps).
        """
        fitted = getattr(self, "targets_", None)

        def pick(value, attr, name):
            if value is not None:
                return as_bounded_float(value, name)
            if fitted is None:
                raise ValueError(f"{name} is required (no fitted demonstration to take it from)")
            return float(getattr(fitted, attr))

        theta0 = pick(theta0, "theta0", "theta0")
        goal = pick(goal, "goal", "goal")
        amplitude = pick(amplitude, "amplitude", "amplitude")
        tau = as_positive_float(pick(tau, "tau", "tau"), "tau")
        fs = check_sampling_rate(pick(fs, "fs", "fs"))
        dt = 1.0 / fs
        max_step = as_positive_float(max_step, "max_step")
        n, sub = self._grid(tau, fs, n_steps, max_step)
        dx = dt / tau
        t = np.arange(n) * dt
        s = np.exp(-self.alpha_s * t / tau)
        # integration grid: `sub` sub-steps per output interval
        x_fine = np.arange((n - 1) * sub + 1) * (dx / sub)
        s_fine = np.exp(-self.alpha_s * x_fine)
        if forcing is None:
            f = self.forcing(s_fine)
        elif callable(forcing):
            f = np.asarray(forcing(s_fine), dtype=float).reshape(-1)
            if f.shape != s_fine.shape:
                raise ValueError(f"forcing must return one value per phase, got shape {f.shape}")
        else:
            f_out = as_float_array(forcing, "forcing", ndim=1)
            if f_out.shape != (n,):
                raise ValueError(f"forcing must give {n} values (one per step), got shape {f_out.shape}")
            f = np.interp(x_fine, t / tau, f_out)
        if not np.all(np.isfinite(f)):
            raise ValueError("forcing returned NaN or infinite values")
        h = dx / sub
        drive = amplitude * s_fine * f
        theta = np.empty(n)
        omega = np.empty(n)
        th, om = theta0, 0.0
        k, c = self.k, self.c
        for i in range(n):
            theta[i], omega[i] = th, om
            if i == n - 1:
                break
            for m in range(i * sub, (i + 1) * sub):
                om += h * (k * (goal - th) - c * om + drive[m])
                th += h * om
        return Rollout(t=t, s=s, theta=theta, omega=omega)
