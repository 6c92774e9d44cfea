"""Progress regulation from Python: the reference that waits for a robot held still
(``SampledSimulationConfig.stops``), ``Controller.pause``/``resume``, the reference time and lag
of ``ControlOutput``, and the settings' checks and pickles (docs/concepts/progress.md)."""

import pickle

import numpy as np
import pytest
import unicycle as uc
from unicycle import _core
from unicycle.study.falling_behind import distance_from_path, path_points

LIMITS = dict(max_speed=0.5, max_yaw_rate=2.0)


def _stop_run(config, stops, duration=70.0):
    reference = uc.square_path()
    run = uc.simulate(_core.SampledSimulationConfig(config, duration=duration, stops=stops), reference)
    return run, reference


def test_after_an_emergency_stop_the_default_rejoins_along_the_path():
    # 6 s held still at t = 20 s on the square path, the robot program telling the Controller
    # (pause, resume): the clock's default leaves the path by centimetres after the first
    # corner (2.0 cm: its estimates learn the held robot until traction monitoring tells it,
    # 1.5 s in); the default that waits keeps within 2 mm of it and within LTV's (on the clock,
    # told nothing: WPILib's controller has no clock of its own).
    limits = _core.CommandLimits(**LIMITS)
    clock = _core.ControllerConfig(limits=limits, progress=_core.ProgressRegulation.off())
    ltv = _core.ControllerConfig(limits=limits, law=_core.Law.LTV)
    default = _core.ControllerConfig(limits=limits)
    stops = [(20.0, 6.0, True)]
    runs = {name: _stop_run(c, stops) for name, c in (("clock", clock), ("ltv", ltv), ("default", default))}
    points = path_points(runs["default"][1], 130.0)
    after = runs["default"][0].t >= 20.0
    off = {name: distance_from_path(points, run.X[after]) for name, (run, _) in runs.items()}
    assert off["clock"] > 0.01
    assert off["default"] < 0.002
    assert off["default"] <= off["ltv"]
    d = runs["default"][0]
    assert np.abs(d.v).max() <= 0.5 and np.abs(d.r).max() <= 2.0
    # and it is back on schedule: the last samples track the clock's reference
    assert np.linalg.norm(d.X[-1] - d.X_d[-1]) < 1e-3


def test_a_slow_zone_slows_the_reference_within_the_limit():
    # 0.1 m/s over [20, 40) s on a 0.15 m/s path: the reference is slowed to 0.09 m/s and the
    # robot stays on the path within the limit, then catches up.
    config = _core.ControllerConfig(limits=_core.CommandLimits(**LIMITS))
    run = uc.simulate(_core.SampledSimulationConfig(config, duration=90.0, speed_zones=[(20.0, 40.0, 0.1)]),
                      uc.square_path())
    zone = (run.t >= 20.5) & (run.t < 40.0)
    assert np.abs(run.v[zone]).max() <= 0.1
    points = path_points(uc.square_path(), 130.0)
    assert distance_from_path(points, run.X[run.t >= 20.0]) < 0.002
    assert np.linalg.norm(run.X[-1] - run.X_d[-1]) < 1e-3


def test_pause_holds_the_clock_and_resume_catches_up():
    reference = uc.square_path()
    c = _core.Controller(_core.ControllerConfig(), reference)
    c.reset([0.0, 0.0], 0.0)
    plant = _core.Unicycle(_core.Disturbance.none())
    pose = _core.Pose([0.0, 0.0], 0.0)
    t = 0.0
    for k in range(1000):
        t = k * 0.01
        out = c.step(t, pose.position, pose.heading)
        assert out.reference_time == t and out.lag == 0.0
        pose = plant.exact_step(pose, out.command.speed, out.command.yaw_rate, 0.01, t)
    c.pause()
    assert c.paused
    frozen = None
    for k in range(1000, 1300):
        t = k * 0.01
        out = c.step(t, pose.position, pose.heading)
        frozen = out.reference_time if frozen is None else frozen
        assert out.reference_time == frozen
    assert out.lag == pytest.approx(t - frozen)
    c.resume()
    for k in range(1300, 5000):
        t = k * 0.01
        out = c.step(t, pose.position, pose.heading)
        pose = plant.exact_step(pose, out.command.speed, out.command.yaw_rate, 0.01, t)
    assert out.lag == 0.0 and c.reference_time == t


def test_settings_are_checked_and_pickled():
    with pytest.raises(ValueError, match="progress.tolerance"):
        _core.ProgressRegulation(tolerance=0.0)
    with pytest.raises(ValueError, match="progress.catch_up_speed"):
        _core.ProgressRegulation(catch_up_speed=-1.0)
    p = _core.ProgressRegulation(tolerance=0.02, catch_up_speed=0.3)
    with pytest.raises(ValueError, match="progress.catch_up_rate"):
        p.catch_up_rate = 0.0
    assert p.catch_up_rate == _core.ProgressRegulation().catch_up_rate  # the refused value changed nothing
    assert pickle.loads(pickle.dumps(p)).tolerance == 0.02
    config = _core.ControllerConfig(progress=p)
    assert pickle.loads(pickle.dumps(config)).progress.catch_up_speed == 0.3
    assert not _core.ControllerConfig.paper().progress.enabled
    # a configuration pickled before progress regulation tracks the clock, as it did
    old = config.__getstate__()[:23]
    restored = _core.ControllerConfig.__new__(_core.ControllerConfig)
    restored.__setstate__(old)
    assert not restored.progress.enabled


def test_the_controllers_state_carries_the_clock():
    reference = uc.square_path()
    c = _core.Controller(_core.ControllerConfig(progress=_core.ProgressRegulation(stall_detection=True)), reference)
    c.reset([-0.5, 0.0], 0.0)
    for k in range(100):  # behind the reference and held still: the stall detector waits
        out = c.step(k * 0.01, [-0.5, 0.0], 0.0)
    assert out.lag > 0.5
    c.pause()
    copy = pickle.loads(pickle.dumps(c))
    assert copy.paused and copy.reference_time == c.reference_time
    a, b = c.step(1.0, [-0.5, 0.0], 0.0), copy.step(1.0, [-0.5, 0.0], 0.0)
    assert (a.command.speed, a.reference_time) == (b.command.speed, b.reference_time)
    # a state of version 2 (before the clock) loads at rest on schedule
    version, fields = c.__getstate__()
    for name in ("progress_time", "progress_rate", "paused", "progress_position", "progress_commanded",
                 "progress_made", "progress_stalled"):
        del fields[name]
    for name in [n for n in fields if n.startswith("traction_")]:  # version 4's
        del fields[name]
    older = _core.Controller.__new__(_core.Controller)
    older.__setstate__((2, fields))
    assert not older.paused and np.isnan(older.reference_time)


def test_a_bank_pauses_one_robot():
    reference = uc.square_path()
    bank = _core.ControllerBank(_core.ControllerConfig(), 2, reference)
    bank.pause(1)
    with pytest.raises(ValueError, match="robot"):
        bank.pause(2)
