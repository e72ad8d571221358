"""Closed-loop runs (repro.experiments.closed_loop): steady states per FSM level, determinism,
EMG chain, bad configs."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from repro.arbitration.control import ImpedanceGains
from repro.emg.envelope import linear_envelope
from repro.experiments.closed_loop import (
    EXPERIMENTS,
    ExperimentConfig,
    PersonConfig,
    SimulatedPerson,
    experiment,
    run_experiment,
    steady_states,
)
from repro.fatigue.model import FatigueModel
from repro.synthetic import human

#: FSM level -> metrics (m, f) that select it (None: not measured); see repro.arbitration.
LEVEL_METRICS = {0.1: (0.9, 0.1), 0.3: (0.9, 0.5), 0.5: (0.5, None), 0.6: (0.5, 0.5), 0.9: (0.1, 0.1)}
HOLD_S = 9.0


@pytest.fixture(scope="module")
def level_run():
    """One multi-metric run whose FSM is driven through every level, HOLD_S seconds each."""
    levels = list(LEVEL_METRICS)

    def metrics(t):
        return LEVEL_METRICS[levels[min(int(t // HOLD_S), len(levels) - 1)]]

    cfg = experiment("multi_metric")
    return run_experiment(cfg, seed=1, duration_s=HOLD_S * len(levels), metrics=metrics)


def test_one_steady_state_per_arbitration_level(level_run):
    """Each level: combined force tracks 50 N (RMS <= 5 N), load cell minus push = robot force (5 %)."""
    ss = steady_states(level_run, settle_s=1.5, min_duration_s=1.0)
    assert sorted(ss["level"].round(2).unique()) == sorted(LEVEL_METRICS)
    for _, row in ss.iterrows():
        assert row["combined_rms_error_N"] <= 5.0, row.to_dict()
        assert abs(row["combined_mean_N"] - 50.0) <= 2.0, row.to_dict()
        assert row["robot_force_N"] == pytest.approx(50.0 * row["level"], rel=0.05)
        assert row["robot_measured_N"] == pytest.approx(row["robot_force_N"], rel=0.05), row.to_dict()
    # the person takes the rest of the task force
    c = level_run.control
    for level, seg in c[np.isclose(c["a"], c["level"]) & (c["level"] > 0)].groupby("level"):
        assert seg["human_force_N"].tail(200).mean() == pytest.approx(50.0 * (1 - level), abs=2.5)


def test_emg_chain_is_the_library_chain(level_run):
    """The online EMG equals synthesize_emg of the logged activation; envelope and fatigue equal
    the batch functions on the logged signals."""
    r = level_run
    cfg = r.config
    e = r.emg
    assert len(e) == int(cfg.duration_s * cfg.emg_hz)
    done = e
    assert not e.isna().any().any()
    ref = human.synthesize_emg(np.ones(len(e) + 50), cfg.emg_hz, cfg.muscle, mvc=1.0, seed=r.seeds["emg"]).emg
    np.testing.assert_allclose(
        done["emg_mV"], cfg.mvc * done["activation_true"] * ref[: len(done)], rtol=1e-12
    )
    env = np.clip(linear_envelope(done["emg_mV"].to_numpy(), cfg.emg_hz) / cfg.mvc, 0, 1)
    np.testing.assert_allclose(done["activation"], env, atol=1e-9)
    model = FatigueModel.from_endurance(cfg.t_end_s, cfg.recovery_rate, cfg.activation_threshold)
    np.testing.assert_allclose(
        done["fatigue"], model.simulate(done["activation"].to_numpy(), cfg.emg_hz), atol=1e-12
    )
    # f reaches the FSM at 30 Hz (one value every 50 EMG samples)
    assert r.frames["f"].notna().sum() == len(done) // 50 - 1  # frame 0 has no EMG yet


def test_runs_are_deterministic_from_the_seed():
    a = run_experiment("multi_metric", seed=3, duration_s=3.0)
    b = run_experiment("multi_metric", seed=3, duration_s=3.0)
    c = run_experiment("multi_metric", seed=4, duration_s=3.0)
    pd.testing.assert_frame_equal(a.control, b.control)
    pd.testing.assert_frame_equal(a.emg, b.emg)
    pd.testing.assert_frame_equal(a.frames, b.frames)
    assert not np.allclose(a.emg["emg_mV"].dropna(), c.emg["emg_mV"].dropna())
    assert not a.control["human_force_N"].equals(c.control["human_force_N"])


def test_person_reacts_after_the_delay_and_closes_the_gap():
    cfg = PersonConfig(force_noise_n=0.0)
    p = SimulatedPerson(cfg, 50.0, 200.0, np.random.default_rng(0))
    forces = []
    for i in range(3000):
        robot = 20.0 if i < 1500 else 40.0  # the robot takes more of the task at i = 1500
        forces.append(p.step(robot + p.force))
    forces = np.array(forces)
    delay = int(cfg.reaction_delay_s * 200)
    assert forces[1499] == pytest.approx(30.0, abs=1e-3)
    # the step reaches the person through the display after the reaction delay
    assert np.abs(forces[1500 : 1500 + delay] - forces[1499]).max() < 1e-6
    assert forces[1500 + delay] < forces[1499] - 0.1
    assert forces[-1] == pytest.approx(10.0, abs=1e-3)
    # lower manipulability -> more activation for the same force
    assert p.activation(30.0, 0.2) > p.activation(30.0, 0.9) > p.activation(0.0, 0.9)


def test_experiments_match_section_iii():
    man = experiment("manipulability")
    assert [p for p, _ in man.poses] == ["HMP", "MMP", "LMP", "MMP", "HMP", "LMP", "HMP"]
    assert sum(d for _, d in man.poses) == pytest.approx(120.0) and not man.use_fatigue
    fat = experiment("fatigue")
    assert fat.muscle == "anterior_deltoid" and fat.duration_s == 300 and not fat.use_manipulability
    assert sorted(d for _, d in fat.lifts) == [5.0, 10.0]
    mm = experiment("multi_metric")
    assert (mm.muscle, mm.mvc, mm.t_end_s, mm.duration_s) == ("latissimus_dorsi", 0.09, 40.0, 240.0)
    hm = experiment("high_manipulability")
    assert (hm.muscle, hm.mvc, hm.t_end_s, hm.recovery_rate, hm.duration_s) == (
        "triceps",
        0.17,
        94.6,
        0.5,
        180.0,
    )
    assert set(EXPERIMENTS) == {"manipulability", "fatigue", "multi_metric", "high_manipulability"}


@pytest.mark.parametrize(
    "changes, match",
    [
        ({"muscle": "biceps_femoris"}, "unknown muscle"),
        ({"poses": (("YOGA", 10.0),)}, "unknown pose"),
        ({"control_hz": 170.0}, "does not divide physics_hz"),
        ({"skeleton_hz": 35.0}, "does not divide physics_hz"),
        ({"emg_hz": 1000.0}, "multiple of skeleton_hz"),
        ({"physics_hz": 600.0}, "physics_hz"),
        ({"recovery_rate": -0.1}, "recovery_rate"),
        ({"duration_s": 0.0}, "duration_s"),
        ({"muscle": None}, "needs a muscle"),
    ],
)
def test_bad_configurations_raise_clear_errors(changes, match):
    with pytest.raises(ValueError, match=match):
        experiment("multi_metric", **changes)


def test_negative_gains_and_bad_types_are_rejected():
    with pytest.raises(ValueError, match="k_rot"):
        experiment("multi_metric", gains=ImpedanceGains(k_rot=-20.0))
    with pytest.raises(ValueError, match="time_constant_s"):
        PersonConfig(time_constant_s=-0.4)
    with pytest.raises(TypeError, match="gains"):
        experiment("multi_metric", gains={"k_z": 250.0})
    with pytest.raises(ValueError, match="name=.polishing. is not allowed"):
        experiment("polishing")
    with pytest.raises(TypeError, match="config"):
        run_experiment(42)
    with pytest.raises(TypeError, match="metrics"):
        run_experiment("multi_metric", duration_s=0.1, metrics=0.5)
    with pytest.raises(ValueError, match="too short"):
        run_experiment("multi_metric", duration_s=0.04)
    assert isinstance(experiment("fatigue"), ExperimentConfig)


def _fake_result(f, level, a=None, m=None):
    """A ClosedLoopResult around a hand-made control log (200 Hz) for the figure helpers."""
    from repro.experiments.closed_loop import ClosedLoopResult

    n = len(f)
    control = pd.DataFrame(
        {
            "t_s": np.arange(n) / 200.0,
            "pose": "D_HMP",
            "a": level if a is None else a,
            "level": level,
            "m": np.full(n, np.nan) if m is None else m,
            "f": f,
            "desired_force_N": 50.0,
            "robot_force_N": 50.0 * np.asarray(level),
            "measured_force_N": 50.0,
            "human_force_N": 50.0 * (1 - np.asarray(level)),
            "activation_true": 0.1,
        }
    )
    return ClosedLoopResult(
        config=experiment("high_manipulability"),
        seed=0,
        control=control,
        frames=pd.DataFrame(),
        emg=pd.DataFrame(),
        timing={"total": 1.0},
    )


def test_fatigue_episodes_and_claims_detect_hysteresis():
    from repro.experiments.arbitration import claims, fatigue_episodes

    f = np.r_[
        np.linspace(0.0, 0.8, 400), np.linspace(0.8, 0.2, 600), np.linspace(0.2, 0.75, 400), np.full(200, 0.5)
    ]
    held = np.r_[
        np.full(400, 0.3), np.full(500, 0.9), np.full(100, 0.1), np.full(400, 0.3), np.full(200, 0.9)
    ]
    ep = fatigue_episodes(_fake_result(f, held))
    assert len(ep) == 2
    assert ep["peak_f"].iloc[0] == pytest.approx(0.8)
    assert ep["held_max"].iloc[0] and np.isnan(ep["recovered_at_s"].iloc[1])
    broken = held.copy()
    broken[700:750] = 0.6  # the FSM leaves 0.9 before f < 0.3: no hysteresis
    ep2 = fatigue_episodes(_fake_result(f, broken))
    assert not ep2["held_max"].iloc[0]
    rows = [row for row in claims(_fake_result(f, broken)) if "high-fatigue episodes" in row.claim]
    assert len(rows) == 1 and rows[0].kind == "consistency"
    assert rows[0].ours == 0.5 and rows[0].status == "fails"
    (kept,) = [row for row in claims(_fake_result(f, held)) if "high-fatigue episodes" in row.claim]
    assert kept.ours == 1.0 and kept.status == "holds"


def test_figure_helpers_downsample_and_validate(level_run):
    from repro.experiments.arbitration import control_frame, emg_frame

    cf = control_frame(level_run, every_s=0.05)
    assert len(cf) == len(level_run.control) // 10 and cf["t_s"].diff().dropna().round(6).eq(0.05).all()
    assert {"t_s", "desired_force_N", "robot_force_N", "measured_force_N", "human_force_N"} <= set(cf.columns)
    ef = emg_frame(level_run, every_s=0.01)
    assert len(ef) == len(level_run.emg) // 15 and list(ef.columns) == [
        "t_s",
        "emg_mV",
        "activation",
        "fatigue",
    ]
    with pytest.raises(TypeError, match="result"):
        control_frame(level_run.control)
    with pytest.raises(ValueError, match="no EMG"):
        emg_frame(_fake_result(np.zeros(10), np.zeros(10)))


def test_person_rejects_a_nan_reading_instead_of_pushing_zero_for_ever():
    p = SimulatedPerson(PersonConfig(force_noise_n=0.0), 50.0, 200.0, np.random.default_rng(0))
    for _ in range(100):
        p.step(20.0 + p.force)
    before = p.force
    with pytest.raises(ValueError, match="measured_force"):
        p.step(float("nan"))
    with pytest.raises(TypeError, match="measured_force"):
        p.step("40 N")
    assert p.force == before and p.step(20.0 + p.force) > 0  # the state is untouched
    with pytest.raises(ValueError, match="m_pose"):
        p.activation(10.0, float("nan"))
    with pytest.raises(ValueError, match="force"):
        p.activation(-1.0, 0.5)
    with pytest.raises(ValueError, match="rate_hz"):
        SimulatedPerson(PersonConfig(), 50.0, 0.0, np.random.default_rng(0))
    with pytest.raises(TypeError, match="rng"):
        SimulatedPerson(PersonConfig(), 50.0, 200.0, 0)


def test_control_recorder_names_every_column():
    from repro.experiments.closed_loop.result import ControlRecorder, ControlSample

    rec = ControlRecorder()
    for i in range(3):
        rec.record(
            ControlSample(*(float(i * 100 + k) for k in range(len(ControlSample._fields)))),
            "initial",
            np.arange(7.0) + i,
        )
    df = rec.frame(np.array(["HMP"] * 3, dtype=object))
    assert len(rec) == 3
    assert list(df.columns[:5]) == ["t_s", "pose", "a", "level", "state"]
    assert list(df.columns[-7:]) == [f"tau_{j}_Nm" for j in range(1, 8)]
    for k, name in enumerate(ControlSample._fields):
        np.testing.assert_array_equal(df[name], [k, 100 + k, 200 + k])
    np.testing.assert_array_equal(df["tau_7_Nm"], [6.0, 7.0, 8.0])


def test_run_columns_and_timing_parts():
    r = run_experiment("multi_metric", seed=0, duration_s=0.5)
    assert list(r.control.columns) == [
        "t_s", "pose", "a", "level", "state", "m", "f", "desired_force_N", "robot_force_N",
        "robot_force_nominal_N", "measured_force_N", "human_force_N", "activation_true", "tcp_z_m",
        *[f"tau_{j}_Nm" for j in range(1, 8)],
    ]  # fmt: skip
    parts = {"precompute", "physics", "control", "person", "arbitration", "emg_chain", "logging", "total"}
    assert set(r.timing) == parts
    assert sum(r.timing[k] for k in parts - {"total"}) <= r.timing["total"] * 1.01
    np.testing.assert_allclose(r.control["robot_force_nominal_N"], 50.0 * r.control["a"], rtol=1e-12)


_KERNEL_RUN = """
import sys
import numpy as np
from repro.experiments.arbitration import figure_config
from repro.experiments.closed_loop import run_experiment
r = run_experiment(figure_config("high_manipulability").replace(duration_s=4.0), seed=0)
e = r.emg[["activation", "fatigue"]].to_numpy(float)
np.save(sys.argv[1], np.concatenate([r.control.select_dtypes("number").to_numpy(float).ravel(), e.ravel()]))
"""


def test_closed_loop_is_the_same_number_for_number_under_another_blas_kernel(tmp_path):
    """A run does not depend on the BLAS kernel OpenBLAS picks for the CPU: the same loop under
    OpenBLAS's SandyBridge kernels and numpy's AVX-512 loops switched off gives identical numbers
    (the committed Fig. 11 PNG once differed from a fresh build for this reason: controller and
    envelope products went through BLAS)."""
    import os
    import subprocess
    import sys

    script = tmp_path / "run.py"
    script.write_text(_KERNEL_RUN)
    other = {
        "OPENBLAS_CORETYPE": "SandyBridge",
        "NPY_DISABLE_CPU_FEATURES": "AVX512F AVX512CD AVX512_SKX AVX512_CLX AVX512_CNL AVX512_ICL",
    }
    runs = []
    for name, extra in (("default", {}), ("other", other)):
        out = tmp_path / f"{name}.npy"
        env = {k: v for k, v in os.environ.items() if k not in other} | extra
        runs.append((subprocess.Popen([sys.executable, str(script), str(out)], env=env), out))
    for proc, _ in runs:
        assert proc.wait(timeout=300) == 0
    a, b = (np.load(out) for _, out in runs)
    assert a.shape == b.shape and a.size > 1000
    np.testing.assert_array_equal(a, b)
