"""The library's contract, drawn by hypothesis: every public call of the signal, human-model and
learning layers returns finite, meaningful output or raises ``ValueError``/``TypeError`` naming the
argument it was given wrong.

Each case is one public callable with a small valid call; the arguments it perturbs are read from
the declarations of ``tests/test_param_validation.py``'s common test (``declared_kinds``; a case's
``kinds`` only refine a kind or add an argument the declaration leaves to another call), and
hypothesis replaces one argument by a bad or edge-case value (NaN, inf, huge and tiny magnitudes,
empty, wrong shapes and lengths, wrong types, strings, bad sampling rates) and checks the outcome.
Profiles: ``ci`` (default, few examples, derandomised so a run is reproducible) and ``thorough``
(``REPRO_HYPOTHESIS=thorough``).
"""

from __future__ import annotations

import dataclasses
import math
import os
import resource
import signal
import warnings
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from repro import align, dmp, emg, fatigue, io, manipulability, mixture
from repro.arbitration import fsm

settings.register_profile(
    "ci",
    max_examples=12,
    deadline=None,
    derandomize=True,
    database=None,
    phases=(Phase.explicit, Phase.generate),  # no shrinking: the first failing draw is reported
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
settings.register_profile(
    "thorough",
    max_examples=300,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
settings.load_profile(os.environ.get("REPRO_HYPOTHESIS", "ci"))

ROOT = Path(__file__).resolve().parents[1]
MYO = ROOT / "data" / "myo-readings-12345-1"
RNG = np.random.default_rng(7)
X1 = RNG.normal(size=400)
X2 = RNG.normal(size=(400, 2))
FS = 200.0

# --------------------------------------------------------------------------------------------
# bad values
# --------------------------------------------------------------------------------------------

JUNK = ["abc", "", None, b"1", {"a": 1}, [["a", "b"]], [[1.0, 2.0], [3.0]], object(), 1 + 2j, True]
SCALARS = [
    0,
    0.0,
    -1,
    -1e-300,
    1e-300,
    1e300,
    -1e300,
    math.nan,
    math.inf,
    -math.inf,
    "200",
    "1e3",
    [1.0],
    np.nan,
]


def _array_variants(v: np.ndarray):
    """Strategies of arrays built from a valid array ``v``: defects of content, shape and type."""
    v = np.asarray(v, dtype=float)
    n = v.shape[0] if v.ndim else 1

    def inject(value):
        return st.integers(0, max(v.size - 1, 0)).map(lambda i: _put(v, i, value))

    return st.one_of(
        inject(math.nan),
        inject(math.inf),
        inject(-math.inf),
        st.sampled_from([1e-300, 1e-30, 1e30, 1e200, -1e300]).map(lambda s: v * s),
        st.integers(0, min(3, n)).map(lambda k: v[:k]),
        st.just(np.zeros_like(v)),
        st.just(v[..., None]),
        st.just(v.ravel()[:1].reshape(()) if v.size else np.float64(1.0)),
        st.just(np.concatenate([v, v[..., :1]], axis=-1) if v.ndim else v),
        st.just(v.astype(complex) + 1j),
        st.just(v.tolist() + ["x"] if v.ndim == 1 else [["x"] * v.shape[-1]] * max(n, 1)),
        st.sampled_from(JUNK),
    )


def _put(v, i, value):
    out = np.array(v, dtype=float, copy=True)
    out.flat[i] = value
    return out


def bad(kind: str, valid):
    """A strategy of bad or edge-case values for an argument of ``kind`` whose valid value is ``valid``."""
    if kind == "array":
        return _array_variants(valid)
    if kind == "count":
        return st.sampled_from([0, -1, 2.5, "3", None, True, math.nan, [2]])
    if kind == "choice":
        return st.sampled_from(["bogus", "", None, 3, b"desa1", "DESA1", ["desa1"]])
    if kind == "bool":
        return st.sampled_from(["yes", 0.5, None, 2, "False"])
    if kind == "path":
        return st.sampled_from([None, 3.0, "", "/nonexistent/file.txt", ["a"], b"x", True])
    # scalars: rates, durations, gains, fractions
    return st.one_of(st.sampled_from(SCALARS + JUNK), st.floats(allow_nan=True, allow_infinity=True))


# --------------------------------------------------------------------------------------------
# outcome check
# --------------------------------------------------------------------------------------------


def assert_finite(obj, where="output", depth=0, allow=()):
    """Every number reachable from ``obj`` is finite (arrays, frames, dataclasses, containers)."""
    if depth > 4 or obj is None or isinstance(obj, (str, bytes, bool, np.bool_, Path, Callable)):
        return
    if isinstance(obj, (int, float, np.number)):
        assert np.isfinite(obj), f"{where} = {obj!r}"
    elif isinstance(obj, np.ndarray):
        if obj.dtype.kind in "fc":
            assert np.all(np.isfinite(obj)), f"{where} has {np.size(obj) - np.isfinite(obj).sum()} non-finite"
    elif isinstance(obj, pd.DataFrame):
        for c in obj.select_dtypes(include=[np.number]).columns:
            if c not in allow:
                assert np.all(np.isfinite(obj[c].to_numpy(dtype=float))), f"{where}[{c!r}] not finite"
    elif dataclasses.is_dataclass(obj):
        for f in dataclasses.fields(obj):
            if f.name not in allow:
                assert_finite(getattr(obj, f.name), f"{where}.{f.name}", depth + 1, allow)
    elif isinstance(obj, (list, tuple)):
        for i, item in enumerate(obj):
            assert_finite(item, f"{where}[{i}]", depth + 1, allow)
    elif isinstance(obj, dict):
        for k, item in obj.items():
            assert_finite(item, f"{where}[{k!r}]", depth + 1, allow)
    elif type(obj).__module__.startswith("repro"):
        for k, item in vars(obj).items():
            if not k.startswith("_") and k not in allow:
                assert_finite(item, f"{where}.{k}", depth + 1, allow)


def check_amfm(out, kwargs):
    v = out.valid
    assert np.all(np.isfinite(out.amplitude[v])) and np.all(np.isfinite(out.frequency[v]))
    assert np.all(np.isnan(out.amplitude[~v])) and np.all(np.isnan(out.frequency[~v]))


def check_aie(out, kwargs):
    assert_finite(out, allow=("aie", "aif"))
    nan = out.aie.isna() | out.aif.isna()
    assert np.all(out.invalid_fraction[nan] == 1.0), "NaN AIE/AIF in a window with valid samples"


def check_onset(out, kwargs):
    assert_finite(out, allow=("onset",))
    assert np.isfinite(out.onset) or out.degenerate


def check_kinect_points(out, kwargs):
    # NaN coordinates are the documented Kinect dropouts: they stay NaN, nothing else may.
    pts = np.asarray(kwargs["points"], dtype=float)
    assert np.array_equal(
        np.isnan(out), np.broadcast_to(np.isnan(pts).any(axis=-1, keepdims=True), out.shape)
    )


@dataclasses.dataclass
class Case:
    """One public callable: ``call(**kwargs)`` with valid ``kwargs``; ``kinds`` names the perturbable ones."""

    name: str
    call: Callable
    kwargs: dict
    kinds: dict
    check: Callable | None = None
    names: dict = dataclasses.field(default_factory=dict)  # argument -> words its errors may use

    def __str__(self):
        return self.name


#: A call that runs this long on a bad value is a runaway (e.g. a loop over 1e12 samples).
SECONDS = 10


class Runaway(Exception):
    pass


def _alarm(signum, frame):
    raise Runaway(f"still running after {SECONDS} s")


#: Extra address space a call may map, bytes: a bad size (1e12 samples) then fails as a
#: MemoryError in this process instead of driving the shared machine into swap.
HEADROOM = 2 << 30


def _vm_size() -> int:
    with open("/proc/self/status") as fh:
        kb = next(int(line.split()[1]) for line in fh if line.startswith("VmSize:"))
    return kb * 1024


#: Address space the examples of one test may reach, bytes (set per test by the fixture below):
#: hypothesis keeps the traceback of a failing example, and with it the arrays its frames held,
#: so without a ceiling every failing example of a runaway size could add another HEADROOM.
_CEILING = math.inf


@pytest.fixture(autouse=True)
def _address_space_ceiling():
    global _CEILING
    _CEILING = _vm_size() + 2 * HEADROOM
    yield
    _CEILING = math.inf


def _call(case: Case, kwargs: dict):
    old = signal.signal(signal.SIGALRM, _alarm)
    limits = resource.getrlimit(resource.RLIMIT_AS)
    hard = math.inf if limits[1] == resource.RLIM_INFINITY else limits[1]
    soft = int(min(_vm_size() + HEADROOM, _CEILING, hard))
    resource.setrlimit(resource.RLIMIT_AS, (soft, limits[1]))
    signal.alarm(SECONDS)
    try:
        return case.call(**kwargs)
    finally:
        signal.alarm(0)
        resource.setrlimit(resource.RLIMIT_AS, limits)
        signal.signal(signal.SIGALRM, old)


def run_case(case: Case, arg: str, value):
    kwargs = dict(case.kwargs, **{arg: value})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            out = _call(case, kwargs)
        except (ValueError, TypeError, OSError) as exc:
            # A missing file is a FileNotFoundError (an OSError), as Python's own readers raise;
            # only arguments that are paths may raise it.
            if (
                isinstance(exc, OSError)
                and (case.kinds.get(arg) or declared_kinds(case.call).get(arg)) != "path"
            ):
                raise
            words = case.names.get(arg, (arg,))
            msg = str(exc)
            assert any(w in msg for w in words), (
                f"{case.name}({arg}={_short(value)}): message does not name {arg}: {msg}"
            )
            return
        except Exception as exc:  # the contract allows only ValueError/TypeError
            pytest.fail(f"{case.name}({arg}={_short(value)}) raised {type(exc).__name__}: {exc}")
    try:
        if case.check is not None:
            case.check(out, kwargs)
        else:
            assert_finite(out)
    except AssertionError as exc:
        pytest.fail(f"{case.name}({arg}={_short(value)}) returned garbage: {exc}")


def _short(value):
    """A one-line description of a drawn value (arrays by shape, range and defects)."""
    if isinstance(value, np.ndarray) and value.dtype.kind in "fc" and value.size > 3:
        v = value.real
        ok = np.isfinite(v)
        rng = f"{v[ok].min():.3g}..{v[ok].max():.3g}" if ok.any() else "no finite value"
        return f"<array {value.shape} {value.dtype}, {rng}, {np.size(v) - ok.sum()} non-finite>"
    text = repr(value)
    return text if len(text) < 80 else text[:77] + "..."


# --------------------------------------------------------------------------------------------
# the cases: one small valid call per public callable
# --------------------------------------------------------------------------------------------

A = "array"
S = "scalar"
TRIALS = np.repeat(np.arange(1.0, 9.0), 3)
FEATURE = 1.0 + 0.02 * (TRIALS - 4.5) ** 3 + 0.1 * TRIALS + RNG.normal(0, 0.01, TRIALS.size)
ONSET = fatigue.fatigue_onset(TRIALS, FEATURE)
ACT = np.clip(0.3 + 0.2 * np.sin(np.arange(400) / 40), 0, 1)
ENV = np.concatenate([np.linspace(0, 0.3, 100), np.full(200, 0.3), np.linspace(0.3, 0, 100)])
Q = np.array([0.3, 0.2, 0.1, 1.2])
J = manipulability.arm_jacobian(Q)
SH, EL, WR = np.zeros(3), np.array([0.0, -0.05, -0.29]), np.array([0.2, -0.05, -0.45])
KIN = np.array([0.1, 1.3, 2.0])
FRAMES = 40
SKEL = {
    "shoulder_kinect": np.tile(KIN, (FRAMES, 1)),
    "elbow_kinect": np.tile(KIN + [0.05, -0.28, 0.05], (FRAMES, 1)) + RNG.normal(0, 0.005, (FRAMES, 3)),
    "wrist_kinect": np.tile(KIN + [0.25, -0.40, -0.1], (FRAMES, 1)) + RNG.normal(0, 0.005, (FRAMES, 3)),
}
T = np.linspace(0, 1, 101)
THETA = np.sin(np.pi * T) * 0.8 + 0.2 * T
DEMO_A = np.column_stack([np.sin(np.linspace(0, 3, 60)), np.cos(np.linspace(0, 3, 60))])
DEMO_B = np.column_stack([np.sin(np.linspace(0, 3, 75)), np.cos(np.linspace(0, 3, 75))])
PATH = align.dtw(DEMO_A, DEMO_B).path
GMM_X = np.column_stack([np.linspace(0, 1, 120), np.sin(np.linspace(0, 6, 120))]) + RNG.normal(
    0, 0.01, (120, 2)
)
GMM = mixture.WeightedGMM(n_components=3, random_state=0).fit(GMM_X)
DMP_FIT = dmp.DMP(n_basis=10).fit(THETA, 100.0)
#: A rate that leaves less than one window of samples: the error gives the window in samples.
WINDOWED = {"fs": ("fs", "shorter than one window")}
#: Positions that coincide make a zero-length limb: the error names the limb, not the argument.
LIMBS = {k: (k, "zero-length limb") for k in ("shoulder", "elbow", "wrist")}


def _method(factory, name):
    def call(**kwargs):
        return getattr(factory(), name)(**kwargs)

    call.declared = (factory() if not isinstance(factory, type) else factory, name, ())
    return call


def _ctor_then(cls, method, ctor_kwargs):
    def call(**kwargs):
        ctor = {k: kwargs.pop(k) for k in list(kwargs) if k in ctor_kwargs}
        return getattr(cls(**ctor), method)(**kwargs)

    call.declared = (cls, method, tuple(ctor_kwargs))
    return call


def _kind(constraints) -> str | None:
    """The hypothesis strategy for a parameter, read from its declaration (None: an object, a
    callable or a collection, which the common parameter test covers alone)."""
    from repro._constraints import Array, Boolean, Instance, Interval, Options, Pair, Vector

    cs = [c for c in constraints if c is not None]
    if any(isinstance(c, (Array, Vector)) for c in cs):
        return A
    if any(isinstance(c, Boolean) for c in cs):
        return "bool"
    if any(isinstance(c, Options) for c in cs):
        return "choice"
    if any(isinstance(c, (Interval, Pair)) for c in cs):
        ints = all(isinstance(c, Interval) and c.kind is int for c in cs if isinstance(c, (Interval, Pair)))
        return "count" if ints else S
    if any(isinstance(c, Instance) and str in c.types and os.PathLike in c.types for c in cs):
        return "path"
    return None


def _base_value(case, arg: str, kind: str):
    """The valid value a bad one is made from: the case's own, else the signature's default."""
    import inspect

    if arg in case.kwargs:
        return case.kwargs[arg]
    owner, method, _ = getattr(case.call, "declared", (None, None, ()))
    target = (
        case.call if owner is None else getattr(owner if isinstance(owner, type) else type(owner), method)
    )
    try:
        default = inspect.signature(target).parameters[arg].default
    except (KeyError, TypeError, ValueError):
        default = None
    if default is None or default is inspect.Parameter.empty:
        return np.linspace(0.1, 1.0, 3) if kind == A else 1.0
    return np.atleast_1d(np.asarray(default, dtype=float)) if kind == A else default


def declared_kinds(call) -> dict:
    """``{argument: kind}`` of a case's callable, from the declarations the common parameter test
    reads (``validate_params``/``declare_params``; a method case's constructor arguments too)."""
    from repro._constraints import constraints_of

    owner, method, ctor_args = getattr(call, "declared", (None, None, ()))
    if owner is None:
        targets = [(call, None)]
    else:
        cls = owner if isinstance(owner, type) else type(owner)
        targets = [(getattr(cls, method), None), (cls, set(ctor_args))]
    kinds = {}
    for target, only in targets:
        for name, constraints in (constraints_of(target) or {}).items():
            kind = _kind(constraints)
            if kind is not None and (only is None or name in only):
                kinds[name] = kind
    return kinds


def _signal_cases():
    return [
        Case(
            "subbands",
            emg.subbands,
            {"x": X2, "fs": FS, "edges": (10.0, 50.0), "order": 4},
            {},
        ),
        Case("band_limits", emg.band_limits, {"fs": FS, "edges": (10.0, 50.0)}, {}),
        Case("teager_kaiser", emg.teager_kaiser, {"x": X2}, {}),
        Case(
            "energy_separation",
            emg.energy_separation,
            {"x": X1, "fs": FS, "method": "desa1"},
            {},
            check=check_amfm,
        ),
        Case("hilbert_am_fm", emg.hilbert_am_fm, {"x": X1, "fs": FS}, {}),
        Case(
            "aie_aif",
            emg.aie_aif,
            {"x": X2, "fs": FS, "window_s": 0.5, "method": "desa1", "order": 4},
            {},
            check=check_aie,
            names=WINDOWED,
        ),
        Case(
            "median_frequency",
            emg.median_frequency,
            {"x": X2, "fs": FS, "window_s": 0.5, "step_s": 0.25},
            {},
            names=WINDOWED,
        ),
        Case(
            "mean_frequency",
            emg.mean_frequency,
            {"x": X1, "fs": FS, "window_s": 0.5},
            {},
            names=WINDOWED,
        ),
        Case(
            "envelope_filters",
            emg.envelope_filters,
            {"fs": 1000.0, "highpass_hz": 20.0, "lowpass_hz": 2.0, "order": 2},
            {},
        ),
        Case(
            "linear_envelope",
            emg.linear_envelope,
            {"x": X2, "fs": FS, "highpass_hz": 20.0, "lowpass_hz": 2.0},
            {},
        ),
        Case("activation", emg.activation, {"envelope": np.abs(X2), "mvc": 2.0}, {"mvc": S}),
        Case(
            "StreamingEnvelope.process",
            _ctor_then(emg.StreamingEnvelope, "process", ("fs", "n_channels")),
            {"fs": FS, "n_channels": 2, "chunk": X2[:10]},
            {},
        ),
    ]


def _human_cases():
    return [
        Case(
            "fatigue_onset",
            fatigue.fatigue_onset,
            {"trial": TRIALS, "value": FEATURE},
            {},
            check=check_onset,
        ),
        Case(
            "trial_weights",
            fatigue.trial_weights,
            {"onset": ONSET, "n_before": 3, "n_after": 3, "floor": 0.1},
            {"onset": "path", "preset": "choice"},
        ),
        Case(
            "feature_by_trial",
            fatigue.feature_by_trial,
            {"recordings": [X2] * 4, "fs": FS, "channel": 1, "band": 0, "window_s": 0.5},
            {},
        ),
        Case(
            "fatigue_capacity",
            fatigue.fatigue_capacity,
            {"t_end_s": 40.0, "g_ref": 0.3, "v_max": 0.993},
            {},
        ),
        Case(
            "FatigueModel",
            fatigue.FatigueModel,
            {"capacity": 2.4, "recovery_rate": 0.1, "activation_threshold": 0.05},
            {},
        ),
        Case(
            "FatigueModel.simulate",
            _method(lambda: fatigue.FatigueModel(2.4), "simulate"),
            {"activation": ACT, "fs": FS, "v0": 0.0},
            {"v0": S},
        ),
        Case(
            "FatigueModel.update_chunk",
            _method(lambda: fatigue.FatigueModel(2.4), "update_chunk"),
            {"activation": ACT[:20], "fs": FS},
            {},
        ),
        Case(
            "FatigueModel.update",
            _method(lambda: fatigue.FatigueModel(2.4), "update"),
            {"activation": 0.3, "rate_hz": 200.0},
            {"activation": S},
        ),
        Case(
            "calibrate_mvc",
            fatigue.calibrate_mvc,
            {"recordings": [X1, X1 * 2], "fs": FS},
            {},
            names={"recordings": ("recording",)},
        ),
        Case(
            "calibrate_endurance",
            fatigue.calibrate_endurance,
            {"envelope": ENV, "fs": FS, "mvc": 1.0},
            {},
            names={k: (k, "never enters the band") for k in ("mvc", "target", "band")},
        ),
        Case(
            "torso_yaw",
            manipulability.torso_yaw,
            {"right_shoulder": SH, "left_shoulder": SH + [0, 0.35, 0]},
            {},
            names={k: (k, "shoulders coincide") for k in ("right_shoulder", "left_shoulder")},
        ),
        Case(
            "arm_positions",
            manipulability.arm_positions,
            {"q": Q, "upper_arm_m": 0.3, "forearm_m": 0.25},
            {},
        ),
        Case(
            "arm_joint_angles",
            manipulability.arm_joint_angles,
            {"shoulder": SH, "elbow": EL, "wrist": WR},
            {},
            names=LIMBS,
        ),
        Case("arm_jacobian", manipulability.arm_jacobian, {"q": Q}, {}),
        Case("force_manipulability", manipulability.force_manipulability, {"J": J}, {}),
        Case(
            "directional_manipulability",
            manipulability.directional_manipulability,
            {"J": J, "direction": (0.0, 0.0, 1.0), "floor": 0.1},
            {},
        ),
        Case(
            "normalize_manipulability",
            manipulability.normalize_manipulability,
            {"m": np.array([0.5, 1.0, 2.0]), "center": 1.0283, "slope": 4.0},
            {},
        ),
        Case(
            "moving_average",
            manipulability.moving_average,
            {"x": X1, "window": 30},
            {},
        ),
        Case(
            "MovingAverage.update",
            _ctor_then(manipulability.MovingAverage, "update", ("window",)),
            {"window": 5, "x": 0.3},
            {},
        ),
        Case(
            "kinect_to_robot_transform",
            manipulability.kinect_to_robot_transform,
            {"shoulder_kinect": KIN},
            {},
        ),
        Case(
            "kinect_to_robot",
            manipulability.kinect_to_robot,
            {"points": SKEL["wrist_kinect"], "shoulder_kinect": SKEL["shoulder_kinect"]},
            {},
            check=check_kinect_points,
        ),
        Case(
            "manipulability_from_positions",
            manipulability.manipulability_from_positions,
            {"shoulder": SH, "elbow": EL, "wrist": WR},
            {},
            names=LIMBS,
        ),
        Case(
            "skeleton_manipulability",
            manipulability.skeleton_manipulability,
            dict(SKEL, window=10),
            {},
        ),
    ]


def _learning_cases():
    return [
        Case("dtw", align.dtw, {"a": DEMO_A, "b": DEMO_B, "window": None}, {}),
        Case(
            "warp_to_reference",
            align.warp_to_reference,
            {"series": DEMO_B, "path": PATH, "n_reference": 60},
            {},
        ),
        Case(
            "align_demonstrations",
            align.align_demonstrations,
            {"demonstrations": [DEMO_A, DEMO_B], "reference": 0},
            {},
        ),
        Case(
            "DMP",
            dmp.DMP,
            {"k": 100.0, "alpha_s": 1.0, "n_basis": 10, "scaling": "auto"},
            {},
        ),
        Case(
            "DMP.fit",
            _method(lambda: dmp.DMP(n_basis=10), "fit"),
            {"theta": THETA, "fs": 100.0},
            {"goal": S, "theta0": S, "amplitude": S},
        ),
        Case(
            "DMP.rollout",
            DMP_FIT.rollout,
            {"goal": 0.5, "tau": 1.0},
            {},
        ),
        Case("DMP.forcing", DMP_FIT.forcing, {"s": np.linspace(0.01, 1, 20)}, {}),
        Case(
            "canonical_phase",
            dmp.canonical_phase,
            {"t": T, "tau": 1.0, "alpha_s": 1.0},
            {},
        ),
        Case(
            # a scikit-learn estimator: its constructor only stores (sklearn's check_estimator
            # requires that it never raises), fit validates, so the contract is on fit
            "WeightedGMM",
            _ctor_then(mixture.WeightedGMM, "fit", ("n_components", "reg_covar", "max_iter", "tol")),
            {"n_components": 3, "max_iter": 30, "X": GMM_X},
            {},
        ),
        Case(
            "WeightedGMM.fit",
            _method(lambda: mixture.WeightedGMM(n_components=3, max_iter=30), "fit"),
            {"X": GMM_X, "sample_weight": np.linspace(0.1, 1, 120)},
            {},
        ),
        Case("WeightedGMM.score_samples", GMM.score_samples, {"X": GMM_X[:10]}, {}),
        Case("WeightedGMM.predict_proba", GMM.predict_proba, {"X": GMM_X[:10]}, {}),
        Case(
            "gmr",
            mixture.gmr,
            {"model": GMM, "x": np.linspace(0, 1, 9), "in_dims": [0], "out_dims": [1]},
            {"in_dims": A, "out_dims": A, "model": "path"},
        ),
    ]


def _fsm_io_cases():
    m = np.linspace(0, 1, 50)
    return [
        Case(
            "Arbiter",
            fsm.Arbiter,
            {"rate_hz": 200.0},
            {},
            names={"low": ("low", "threshold"), "high": ("high", "threshold")},
        ),
        Case("Arbiter.step", _method(fsm.Arbiter, "step"), {"m": 0.5, "f": 0.2}, {}),
        Case("simulate", fsm.simulate, {"m": m, "f": m[::-1], "rate_hz": 200.0}, {}),
        Case("interval", fsm.interval, {"value": 0.5}, {}),
        Case("target_level", fsm.target_level, {"m": 0.5, "f": 0.5}, {}),
        Case(
            "pre_experiment",
            fsm.pre_experiment,
            {"rate_hz": 20.0, "ramp_s": 2.0, "hold_s": 1.0},
            {},
            check=lambda o, k: assert_finite(o, allow=("m", "f")),
        ),
        Case("read_myo", io.read_myo, {"path": MYO / "0.txt", "fs": FS}, {}),
        Case(
            "read_myo_session",
            io.read_myo_session,
            {"directory": MYO, "fs": FS, "strict": True},
            {},
        ),
        Case(
            "read_emg_csv",
            io.read_emg_csv,
            {"path": MYO / "1.txt", "fs": FS, "label_column": 8},
            {"columns": "choice", "label_column": "choice", "delimiter": "choice"},
        ),
        Case("Recording.segments", io.read_myo(MYO / "7.txt").segments, {"label": 7}, {}),
    ]


CASES = _signal_cases() + _human_cases() + _learning_cases() + _fsm_io_cases()
#: The pairs (callable, argument) come from the declarations, not from a hand-written list: every
#: declared argument whose kind has a strategy; a case's own ``kinds`` only refine the kind
#: (e.g. "count" for an int the declaration bounds as a float).
PAIRS = [(case, arg) for case in CASES for arg in {**declared_kinds(case.call), **case.kinds}]


@pytest.mark.parametrize(("case", "arg"), [pytest.param(c, a, id=f"{c.name}-{a}") for c, a in PAIRS])
@given(data=st.data())
def test_contract(case, arg, data):
    kind = case.kinds.get(arg) or declared_kinds(case.call)[arg]
    value = data.draw(bad(kind, _base_value(case, arg, kind)), label=arg)
    run_case(case, arg, value)


def test_every_valid_call_is_clean():
    """The unperturbed calls are valid (so the contract's failures come from the bad value)."""
    for case in CASES:
        out = case.call(**case.kwargs)
        (case.check or (lambda o, k: assert_finite(o)))(out, case.kwargs)


# --------------------------------------------------------------------------------------------
# the shared checks themselves (the root of most of the contract)
# --------------------------------------------------------------------------------------------


def test_shared_array_check_refuses_text_complex_and_overflowing_values():
    from repro._checks import MAX_MAGNITUDE, as_float_array

    with pytest.raises(TypeError, match="x must hold numbers, not text"):
        as_float_array(["1.5", "2"], "x")  # numpy would parse these silently
    with pytest.raises(TypeError, match="x must hold numbers, not text"):
        as_float_array(np.array([1.0, "a"], dtype=object), "x")
    with pytest.raises(TypeError, match="x must hold real numbers"):
        as_float_array(np.array([1 + 2j]), "x")  # numpy would drop the imaginary part
    with pytest.raises(TypeError, match="x must be array-like"):
        as_float_array([[1.0, 2.0], [3.0]], "x")
    with pytest.raises(ValueError, match="x has values up to 1e\\+200"):
        as_float_array([1.0, 1e200], "x")
    assert as_float_array([MAX_MAGNITUDE, -1e-300], "x").tolist() == [MAX_MAGNITUDE, -1e-300]
    assert np.isnan(as_float_array([np.nan, 1.0], "x", finite=False)[0])
    assert as_float_array([True, False], "x").tolist() == [1.0, 0.0]


def test_shared_scalar_checks_name_the_argument():
    from repro._checks import as_float, as_float_sequence, check_sampling_rate

    for bad in ("abc", "", None, [1.0], 1 + 2j, True):
        with pytest.raises(TypeError, match="^goal must be a real number"):
            as_float(bad, "goal")
    with pytest.raises(ValueError, match="goal must be finite"):
        as_float(math.inf, "goal")
    assert math.isnan(as_float(math.nan, "goal", finite=False))
    assert as_float(np.float32(2.5), "goal") == 2.5
    assert as_float_sequence([10, 50.0], "edges") == (10.0, 50.0)
    with pytest.raises(TypeError, match=r"edges\[2\] must be a real number"):
        as_float_sequence([10, 50, "x"], "edges")
    with pytest.raises(TypeError, match="edges must be a sequence"):
        as_float_sequence("10,50", "edges")
    with pytest.raises(ValueError, match="fs=1e\\+07 Hz is outside"):
        check_sampling_rate(1e7)
    with pytest.raises(ValueError, match="must exceed highpass_hz=20 Hz"):
        check_sampling_rate(30.0, above_hz=20.0, above_name="highpass_hz")
    with pytest.raises(ValueError, match="must exceed 20 Hz"):
        check_sampling_rate(30.0, above_hz=20.0)
    with pytest.raises(ValueError, match="fs=2e-313 Hz is outside"):
        check_sampling_rate(2e-313)
    from repro._checks import as_positive_float

    with pytest.raises(ValueError, match="window_s=9e\\+305 is beyond 1e\\+150"):
        as_positive_float(9e305, "window_s")  # int(round(9e305 * fs)) would overflow


def test_shared_size_and_magnitude_checks_name_the_argument():
    from repro._checks import (
        MAX_SAMPLES,
        as_bounded_float,
        as_float_sequence,
        as_index_vector,
        check_count,
        sample_count,
    )

    assert sample_count(2.5, 200.0, "ramp_s") == 500
    assert sample_count(MAX_SAMPLES / 200.0, 200.0, "ramp_s") == MAX_SAMPLES
    with pytest.raises(ValueError, match=r"ramp_s=1e\+09 s at rate_hz=200 Hz gives 2e\+11 samples"):
        sample_count(1e9, 200.0, "ramp_s", fs_name="rate_hz")
    for bad in (math.inf, math.nan, MAX_SAMPLES + 1):
        with pytest.raises(ValueError, match="^the grid of tau gives"):
            check_count(bad, "the grid of tau")
    assert as_bounded_float(-2, "goal") == -2.0
    with pytest.raises(ValueError, match=r"goal=1e\+200 is beyond 1e\+150"):
        as_bounded_float(1e200, "goal")
    with pytest.raises(ValueError, match="amplitude must be non-zero"):
        as_bounded_float(1e-300, "amplitude", nonzero=True)
    with pytest.raises(TypeError, match="^amplitude must be a real number"):
        as_bounded_float("1", "amplitude")
    assert as_index_vector(1, "in_dims").tolist() == [1]
    assert as_index_vector(np.array([0, 2]), "in_dims").tolist() == [0, 2]
    for bad in ([[1, 2], [3]], [], [0.5], [True], "0", None):
        with pytest.raises(TypeError, match="^in_dims must be"):
            as_index_vector(bad, "in_dims")
    with pytest.raises(TypeError, match="^edges must be a sequence"):
        as_float_sequence(np.array(10.0), "edges")
