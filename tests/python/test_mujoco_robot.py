"""The physics example of examples/mujoco_robot.py: the default Controller on a MuJoCo
differential-drive robot (wheel contact with friction, torque-limited velocity servos, a skid
caster) tracks a circle on a flat floor and across a slope, where gravity pulls it sideways (a slip
the estimator must take out), and drives through a wet tile on the uphill side of a square path,
telling the wheel that spins from the motion its commands predict."""

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest
import unicycle as uc

pytest.importorskip("mujoco")
spec = importlib.util.spec_from_file_location("mujoco_robot", Path(__file__).parents[2] / "examples" / "mujoco_robot.py")
mujoco_robot = importlib.util.module_from_spec(spec)
sys.modules["mujoco_robot"] = mujoco_robot  # its dataclasses look their module up
spec.loader.exec_module(mujoco_robot)


def _config(**fields):
    config = uc.ControllerConfig(limits=uc.CommandLimits(**mujoco_robot.LIMITS))
    for name, value in fields.items():
        setattr(config, name, value)
    return config


def test_the_default_controller_tracks_a_circle_on_the_physics_robot():
    # The velocity servos fall short of their set-points under load, which the default's
    # estimates beyond the paper's (body slip, yaw bias) take out on a flat floor.
    run = mujoco_robot.run_scenario("circle")
    assert run.speed.min() >= 0.0  # the default never drives backwards on a circle
    assert run.rms_error(after=20.0) < 0.5e-3
    assert not run.traction_lost.any()
    # With the paper's estimator alone the servos' shortfall stays.
    paper_estimator = mujoco_robot.run_scenario("circle", _config(estimator_model=uc.EstimatorModel.paper()))
    assert paper_estimator.rms_error(after=20.0) > 5 * run.rms_error(after=20.0)


def test_across_a_slope_the_estimates_take_out_most_of_the_pull():
    # A 6° side slope pulls the robot downhill once a lap, by a slip that turns with the heading:
    # the default settles below 2 mm (0.94 mm); the paper's estimator alone leaves three times
    # that, and without any estimate the pull stays in the error.
    run = mujoco_robot.run_scenario("slope_circle")
    paper = mujoco_robot.run_scenario("slope_circle", _config(estimator_model=uc.EstimatorModel.paper()))
    off = mujoco_robot.run_scenario("slope_circle", _config(estimator_model=uc.EstimatorModel.off()))
    assert run.rms_error(after=20.0) < 2e-3
    assert paper.rms_error(after=20.0) > 2 * run.rms_error(after=20.0)
    assert off.rms_error(after=20.0) > 2 * run.rms_error(after=20.0)
    assert not run.traction_lost.any()
    # The chassis rests on its caster all the way round: it never rocks onto its nose.
    assert np.abs(run.pitch).max() < np.radians(1.0)


def test_the_default_drives_through_a_wet_tile_and_rejoins_the_reference():
    # Uphill with the left wheel on the tile, the gripping wheel's push turns the robot towards
    # the tile and the law's steering only spins the slipping wheel. The default tells the loss of
    # traction, holds its estimates, keeps |r| within 0.3 rad/s, and so drives on through it.
    run = mujoco_robot.run_scenario("wet_tile")
    enter, leave = run.patch_times()
    assert leave - enter < 15.0                       # 8.5 s on the tile
    assert not run.traction_lost[run.time < enter].any()  # never before it
    assert run.traction_lost[(run.time >= enter) & (run.time <= leave)].mean() > 0.5
    after = run.time >= leave + 15.0
    assert run.error[after].max() < 0.05              # back within 5 cm 15 s after leaving it
    assert run.error[-1] < 0.01
    # Without traction monitoring its estimates learn the spinning wheel: it stays on the tile for
    # more than twice as long (22 s) and takes far longer to rejoin (14.1 s against 1.5 s).
    blind = mujoco_robot.run_scenario("wet_tile", _config(traction=uc.TractionMonitoring.off()))
    blind_enter, blind_leave = blind.patch_times()
    assert blind_leave - blind_enter > 2 * (leave - enter)
    back, blind_back = run.back_within(0.05, leave), blind.back_within(0.05, blind_leave)
    assert blind_back - blind_leave > 3 * (back - leave)


def test_the_default_backs_out_of_an_icy_tile_and_rejoins_the_reference():
    # At μ = 0.05 no heading the slipping wheel can hold gets the robot up through the tile: lost
    # for 3 s, the default drives either way (the paper's law (11)) and backs out; with traction
    # back the direction of travel takes it round the tile to the reference that ran on.
    run = mujoco_robot.run_scenario("icy_tile")
    enter, leave = run.patch_times()
    assert leave - enter < 45.0                       # 16 s on the tile
    assert (run.speed < -0.05).any()                  # it backed out
    back = run.back_within(0.05, leave)
    assert back - leave < 15.0                        # back within 5 cm 13.9 s after leaving it
    assert run.error[-1] < 0.01
    # Without backing out it stays on the tile for more than twice as long (73 s) and never
    # rejoins; without monitoring it never leaves the tile.
    config = _config()
    traction = uc.TractionMonitoring()
    traction.back_out_after = float("inf")
    config.traction = traction
    stuck = mujoco_robot.run_scenario("icy_tile", config)
    stuck_enter, stuck_leave = stuck.patch_times()
    assert stuck_leave - stuck_enter > 2 * (leave - enter)
    assert stuck.back_within(0.05, stuck_leave) == float("inf")
    assert mujoco_robot.run_scenario("icy_tile", _config(traction=uc.TractionMonitoring.off())).on_patch[-1]


def test_wheel_speeds_are_the_drives_inverse_and_odometry_the_arc():
    drive = uc.DifferentialDrive(0.3, 0.05)
    left, right = drive.wheel_speeds(0.2, 0.5)
    assert np.allclose([left, right], [(0.2 - 0.5 * 0.15) / 0.05, (0.2 + 0.5 * 0.15) / 0.05])
    assert np.allclose(drive.body_rates(left, right), (0.2, 0.5))
    pose = drive.odometry(uc.Pose([0.0, 0.0], 0.0), left * 2.0, right * 2.0)
    exact = uc.Unicycle().exact_step(uc.Pose([0.0, 0.0], 0.0), 0.2, 0.5, 2.0)
    assert np.allclose(pose.position, exact.position, atol=1e-14)
