"""The physics example of examples/mujoco_robot.py: the default Controller on a MuJoCo
differential-drive robot (wheel contact with friction, torque-limited velocity servos, a caster)
tracks a circle on a flat floor and on a tilted one, where gravity pulls it sideways (a slip the
estimator must take out), and never drives backwards."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest
import unicycle as uc

pytest.importorskip("mujoco")
spec = importlib.util.spec_from_file_location("mujoco_robot", Path(__file__).parents[2] / "examples" / "mujoco_robot.py")
mujoco_robot = importlib.util.module_from_spec(spec)
spec.loader.exec_module(mujoco_robot)


CIRCLE = uc.circle([0.0, 1.0], 1.0, 0.25)
START = (1.0, 1.0, 1.5707963267948966)  # on the circle, facing along it


def _rms(config=None, tilt=0.0):
    run = mujoco_robot.run(CIRCLE, duration=40.0, tilt_deg=tilt, config=config, start=START)
    assert run.speed.min() >= 0.0  # the default never drives backwards on a circle
    return run.rms_error(after=20.0)


def test_the_default_controller_tracks_a_circle_on_the_physics_robot():
    # The velocity servos fall short of their set-points under load, which the default's
    # estimates beyond the paper's (body slip, yaw bias) take out on a flat floor; a 3° tilt pulls
    # the robot downhill once a lap, which no constant estimate removes.
    assert _rms() < 0.5e-3
    assert _rms(tilt=3.0) < 4e-3


def test_the_estimates_take_out_what_the_physics_adds():
    # With the paper's estimator alone the servos' shortfall stays (about 2 mm on a flat floor);
    # without any estimate the tilt's pull stays in the error too.
    paper_estimator = uc.ControllerConfig(estimator_model=uc.EstimatorModel.paper())
    off = uc.ControllerConfig(estimator_model=uc.EstimatorModel.off())
    assert _rms(paper_estimator) > 5 * _rms()
    assert _rms(off, tilt=3.0) > 1.5 * _rms(tilt=3.0)


def test_wheel_speeds_are_the_drives_inverse_and_odometry_the_arc():
    drive = uc.DifferentialDrive(0.3, 0.05)
    left, right = drive.wheel_speeds(0.2, 0.5)
    assert np.allclose([left, right], [(0.2 - 0.5 * 0.15) / 0.05, (0.2 + 0.5 * 0.15) / 0.05])
    assert np.allclose(drive.body_rates(left, right), (0.2, 0.5))
    pose = drive.odometry(uc.Pose([0.0, 0.0], 0.0), left * 2.0, right * 2.0)
    exact = uc.Unicycle().exact_step(uc.Pose([0.0, 0.0], 0.0), 0.2, 0.5, 2.0)
    assert np.allclose(pose.position, exact.position, atol=1e-14)
