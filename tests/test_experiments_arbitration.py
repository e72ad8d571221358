"""Paper 2's figure helpers: configurations (full and quick), runs, summaries, sidecars."""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd
import pytest

from repro.arbitration import pre_experiment
from repro.experiments.arbitration import (
    control_frame,
    figure_config,
    levels_visited,
    pre_experiment_frame,
    run_summary,
)
from repro.experiments.closed_loop import ClosedLoopResult, experiment
from repro.notebook import check_parameters


def _result(name="multi_metric", seconds=240.0, poses=None, pushes=True):
    """A hand-made 200 Hz control log around a configuration (no physics)."""
    n = int(seconds * 200)
    t = np.arange(n) / 200.0
    if poses is None:
        poses = ["D_LMP", "D_MMP", "D_MMP_SIDEWAYS", "D_HMP"]
    pose = np.array([poses[int(ti // 20) % len(poses)] for ti in t], dtype=object)
    a = np.clip(t / seconds, 0, 0.9)
    control = pd.DataFrame(
        {
            "t_s": t,
            "pose": pose,
            "a": a,
            "level": 0.9,
            "m": 0.5,
            "f": np.linspace(0, 1, n),
            "desired_force_N": 50.0,
            "robot_force_N": 50.0 * a,
            "measured_force_N": 50.0 * a + 0.1,
            "human_force_N": 50.0 * (1 - a) if pushes else 0.0,
            "activation_true": 0.1,
        }
    )
    cfg = experiment(name, duration_s=seconds, human_pushes=pushes)
    return ClosedLoopResult(cfg, 0, control, pd.DataFrame(), pd.DataFrame(), {"total": 2.0})


def test_figure_config_full_and_quick():
    assert figure_config("multi_metric") == experiment("multi_metric")
    full = figure_config("fatigue", recovery_rate=0.5, activation_threshold=0.1, mvc=0.3, t_end_s=50.0)
    assert (full.recovery_rate, full.activation_threshold, full.mvc, full.t_end_s) == (0.5, 0.1, 0.3, 50.0)
    quick = figure_config("fatigue", quick=True, quick_duration_s=10.0, quick_lift=(1.0, 7.0))
    assert quick.duration_s == 10.0 and quick.lifts == ((1.0, 7.0),) and quick.lift_period_s == 0.0
    man = figure_config("manipulability", quick=True, quick_duration_s=24.0)
    assert sum(d for _, d in man.poses) == pytest.approx(24.0) and man.duration_s == 24.0
    long = figure_config("manipulability", repetitions=2)
    assert long.duration_s == 240.0 and long.poses == experiment("manipulability").poses
    long_quick = figure_config("manipulability", repetitions=2, quick=True, quick_duration_s=16.0)
    assert sum(d for _, d in long_quick.poses) == pytest.approx(16.0)  # one pass of the schedule
    assert figure_config("high_manipulability", quick=True).duration_s == 20.0
    with pytest.raises(ValueError, match="repetitions"):
        figure_config("fatigue", repetitions=0)
    with pytest.raises(ValueError, match="recovery_rate"):
        figure_config("fatigue", recovery_rate=-1.0)
    with pytest.raises(ValueError, match="name=.yoga. is not allowed"):
        figure_config("yoga")


def test_levels_visited_and_run_summary():
    assert levels_visited([0.0, 0.1, 0.1, 0.5, 0.1, 0.1]) == [0.0, 0.1, 0.5, 0.1]
    assert levels_visited([]) == []
    r = _result(seconds=10.0)
    assert levels_visited(r) == [0.9]
    assert run_summary(r) == "simulated 10 s in 2.0 s (real-time factor 5.0)"
    with pytest.raises(ValueError, match="levels"):
        levels_visited([0.1, np.nan])
    with pytest.raises(TypeError, match="result"):
        run_summary(r.control)


def test_run_summary_of_an_untimed_run():
    from repro.experiments.ideal_loop import run_ideal_loop

    line = run_summary(run_ideal_loop("high_manipulability", seed=0, duration_s=2.0))
    assert "nan" not in line
    assert line.startswith("simulated 2 s (wall time and real-time factor n/a: the run was not timed")
    assert "n/a" in run_summary(dataclasses.replace(_result(seconds=10.0), timing={}))


def test_pre_experiment_frame_keeps_every_tenth_sample_per_panel():
    data = pre_experiment(ramp_s=10.0)
    shown = pre_experiment_frame(data, every=10)
    assert "t_s" in shown.columns and "t" not in shown.columns
    assert shown.groupby("panel").size().tolist() == (-(-data.groupby("panel").size() // 10)).tolist()
    np.testing.assert_allclose(shown.groupby("panel")["t_s"].diff().dropna(), 10 / 200.0)
    with pytest.raises(ValueError, match="every"):
        pre_experiment_frame(data, every=0)
    with pytest.raises(TypeError, match="pre_experiment"):
        pre_experiment_frame(data[["t", "m"]])


def test_new_notebook_parameters_have_rules():
    p = check_parameters(duration_s=10.0, quick_duration_s=2.0, repetitions=2, rate_hz=200.0, ramp_s=5.0)
    assert p.repetitions == 2
    assert check_parameters(recovery_rates=[0.1, 0.5]).recovery_rates == (0.1, 0.5)
    with pytest.raises(TypeError, match="recovery_rates"):
        check_parameters(recovery_rates=0.1)
    with pytest.raises(ValueError, match="recovery_rates"):
        check_parameters(recovery_rates=[0.1, -0.5])
    with pytest.raises(ValueError, match="duration_s"):
        check_parameters(duration_s=0.0)


def test_figure_run_is_cached_and_equal_to_a_fresh_run(tmp_path, monkeypatch):
    """Figures drawing the same run share one cached result, equal to a run without the cache."""
    import pandas as pd

    from repro.experiments.arbitration import cached_run, figure_config

    monkeypatch.setenv("REPRO_CACHE", str(tmp_path))
    config = figure_config("multi_metric", duration_s=4.0)
    first = cached_run(config, seed=0)
    assert any(tmp_path.rglob("*.pkl")) or any(tmp_path.rglob("output*")), "nothing was cached"
    again = cached_run(config, seed=0)
    fresh = cached_run(config, seed=0, cache=False)
    for frame in ("control", "emg"):
        pd.testing.assert_frame_equal(getattr(again, frame), getattr(fresh, frame))
        pd.testing.assert_frame_equal(getattr(first, frame), getattr(fresh, frame))
    other = cached_run(config, seed=1)
    assert not other.emg.equals(first.emg), "another seed must not read the same entry"


def _frames_equal(a, b) -> None:
    import pandas as pd

    for frame in ("control", "frames", "emg"):
        pd.testing.assert_frame_equal(
            getattr(a, frame).reset_index(drop=True),
            getattr(b, frame).reset_index(drop=True),
            check_exact=True,
        )


@pytest.mark.parametrize("name", ["high_manipulability", "fatigue", "manipulability"])
def test_a_run_is_the_start_of_a_longer_run_number_for_number(name):
    """The loop is causal and its open-loop streams are drawn on a fixed horizon, so the first
    30 s of a 34 s run are the 30 s run exactly (every column of control, frames and emg)."""
    from repro.experiments.arbitration import figure_config
    from repro.experiments.closed_loop import SHARED_FROM_S, run_experiment

    config = figure_config(name)
    short = run_experiment(config.replace(duration_s=SHARED_FROM_S), seed=2)
    longer = run_experiment(config.replace(duration_s=SHARED_FROM_S + 4.0), seed=2)
    head = longer.first(SHARED_FROM_S)
    assert head.config == short.config
    _frames_equal(head, short)
    with pytest.raises(ValueError, match="longer than the run"):
        short.first(SHARED_FROM_S + 1.0)
    with pytest.raises(ValueError, match="SHARED_FROM_S"):
        longer.first(SHARED_FROM_S - 1.0)


def test_figure_run_reads_a_shorter_run_from_a_longer_cached_one(tmp_path, monkeypatch):
    """figure_run(D) after figure_run(D + 4) reads the longer entry (no new simulation) and gives
    the uncached D-second run; fsm=None and the defaults spelled out share it."""
    import repro.sim.iiwa
    from repro.experiments.arbitration import cached_run, figure_config
    from repro.experiments.closed_loop import SHARED_FROM_S

    monkeypatch.setenv("REPRO_CACHE", str(tmp_path))
    config = figure_config("high_manipulability")
    cached_run(config.replace(duration_s=SHARED_FROM_S + 4.0), seed=1)
    fresh = cached_run(config.replace(duration_s=SHARED_FROM_S), seed=1, cache=False)
    # a simulation would need a scene: none may be made from here on
    monkeypatch.setattr(repro.sim.iiwa, "IiwaScene", None)
    defaults = dict(low=0.3, high=0.7, dwell_s=5.0, transition_s=5.0)
    for fsm in (None, defaults):
        shared = cached_run(config.replace(duration_s=SHARED_FROM_S), seed=1, fsm=fsm)
        _frames_equal(shared, fresh)
        assert shared.config.duration_s == SHARED_FROM_S
    with pytest.raises(TypeError):  # the spy works: an uncached run needs the scene
        cached_run(config.replace(duration_s=SHARED_FROM_S), seed=1, cache=False)
    with pytest.raises(TypeError, match="fsm"):
        cached_run(config, fsm=[0.3, 0.7])


def test_figure_run_is_the_notebooks_set_up_in_one_call():
    """figure_run(name, parameters) runs figure_config of the run parameters with the FSM setting
    of the FSM parameters (other parameters, e.g. output_dir, are not read); changes override."""
    from repro.experiments.arbitration import cached_run, figure_run

    p = check_parameters(seed=2, quick=True, output_dir="", quick_duration_s=1.0, low=0.25, high=0.7)
    run = figure_run("fatigue", p, quick_lift=(0.2, 0.5), cache=False)
    config = figure_config("fatigue", quick=True, quick_duration_s=1.0, quick_lift=(0.2, 0.5))
    assert run.config == config and run.result.seed == 2
    assert run.fsm == {"low": 0.25, "high": 0.7, "dwell_s": 5.0, "transition_s": 5.0}
    fresh = cached_run(config, 2, {"low": 0.25, "high": 0.7}, cache=False)
    pd.testing.assert_frame_equal(run.result.control, fresh.control)
    pd.testing.assert_frame_equal(run.control_frame(), control_frame(fresh))
    assert run.summary.startswith("simulated 1 s in")
    assert figure_run(config, {"seed": 2}, recovery_rate=0.5, cache=False).config.recovery_rate == 0.5
    with pytest.raises(TypeError, match="parameters"):
        figure_run("fatigue", [("seed", 1)])
    with pytest.raises(TypeError, match="experiment"):
        figure_run(3, p)
    with pytest.raises(ValueError, match="experiment=.lifting. is not allowed"):
        figure_run("lifting", p)
