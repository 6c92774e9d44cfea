"""Batch simulation: the same numbers as single runs, on any number of threads."""

import numpy as np
import pytest
import unicycle as uc


def test_batch_equals_single_runs_and_is_thread_independent(rng):
    base = uc.SampledSimulationConfig(disturbance=uc.Disturbance.paper(), duration=40.0)
    n = 6
    X0 = rng.uniform(-0.5, 0.5, (n, 2))
    th = rng.uniform(-np.pi, np.pi, n)
    kp = rng.uniform(0.4, 1.2, n)
    one = uc.batch_simulate(base, uc.square(), initial_positions=X0, initial_headings=th, kp=kp, threads=1,
                            settle_after=30.0, record_every=50)
    two = uc.batch_simulate(base, uc.square(), initial_positions=X0, initial_headings=th, kp=kp, threads=2,
                            settle_after=30.0, record_every=50)
    for key in one:
        np.testing.assert_array_equal(one[key], two[key], err_msg=key)
    assert one["X"].shape == (n, 81, 2)
    for i in range(n):
        robot = uc.TrackerGains.robot()  # the default config's k_r and transient, which the batch keeps
        gains = uc.TrackerGains(kp[i], robot.kr, robot.transient_gain, robot.transient_error)
        cfg = uc.SampledSimulationConfig(controller=uc.ControllerConfig(tracker=gains),
                                         disturbance=uc.Disturbance.paper(), initial_position=X0[i],
                                         initial_heading=float(th[i]), duration=40.0)
        r = uc.simulate(cfg, uc.square())
        err = np.linalg.norm(r.error, axis=1)
        assert one["final_position_error"][i] == err[-1]
        assert one["max_position_error"][i] == err[r.t >= 30.0].max()
        np.testing.assert_array_equal(one["X"][i], r.X[::50])
        assert one["max_abs_speed"][i] == np.abs(r.v).max()


def test_batch_rejects_bad_input_naming_it():
    base = uc.SampledSimulationConfig(duration=1.0)
    with pytest.raises(ValueError, match="initial_headings must have 3 rows"):
        uc.batch_simulate(base, uc.square(), initial_positions=np.zeros((3, 2)), initial_headings=np.zeros(4))
    with pytest.raises(ValueError, match="run 1: unicycle: kr must be > 0"):
        uc.batch_simulate(base, uc.square(), kr=np.array([1.0, -1.0]))
    with pytest.raises(ValueError, match="give at least one array"):
        uc.batch_simulate(base, uc.square())
