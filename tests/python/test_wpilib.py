"""unicycle.wpilib against robotpy-wpimath: a wpimath Trajectory as a reference, Pose2d in,
ChassisSpeeds and wheel speeds out, and the adapter with LTVUnicycleController's calling
convention commanding exactly what the Controller commands."""

import json
import math

import numpy as np
import pytest
import unicycle as uc

pytest.importorskip("wpimath")
from unicycle import paths  # noqa: E402
from unicycle import wpilib as wp  # noqa: E402
from wpimath.geometry import Pose2d, Rotation2d, Translation2d, Twist2d  # noqa: E402
from wpimath.kinematics import DifferentialDriveKinematics  # noqa: E402
from wpimath.trajectory import TrajectoryConfig, TrajectoryGenerator, TrajectoryUtil  # noqa: E402


def s_curve(reversed_=False):
    config = TrajectoryConfig(2.0, 1.0)
    config.setReversed(reversed_)
    if reversed_:
        return TrajectoryGenerator.generateTrajectory(Pose2d(4.5, 0, 0), [Translation2d(3.0, -1.0),
                                                                          Translation2d(1.5, 1.0)], Pose2d(0, 0, 0),
                                                      config)
    return TrajectoryGenerator.generateTrajectory(Pose2d(0, 0, 0), [Translation2d(1.5, 1.0), Translation2d(3.0, -1.0)],
                                                  Pose2d(4.5, 0, 0), config)


def test_a_trajectory_is_the_reference_its_json_file_is(tmp_path):
    trajectory = s_curve()
    path = tmp_path / "s.json"
    path.write_text(TrajectoryUtil.serializeTrajectory(trajectory))
    from_file, direct = paths.read_wpilib_json(path), wp.reference_from_trajectory(trajectory)
    for t in np.linspace(0, trajectory.totalTime(), 97):
        a, b = from_file.evaluate(t), direct.evaluate(t)
        np.testing.assert_array_equal(a.position, b.position)
        np.testing.assert_array_equal(a.velocity, b.velocity)
    # it passes through every state of the trajectory, with its velocity
    for state in trajectory.states():
        r = direct.evaluate(state.t)
        np.testing.assert_allclose(r.position, [state.pose.X(), state.pose.Y()], atol=1e-12)
        heading = state.pose.rotation().radians()
        np.testing.assert_allclose(r.velocity, state.velocity * np.array([math.cos(heading), math.sin(heading)]),
                                   atol=1e-12)
    assert len(json.loads(path.read_text())) == len(trajectory.states())


def test_poses_and_speeds_both_ways():
    position, heading = wp.from_pose2d(Pose2d(1.5, -2.0, Rotation2d(0.7)))
    np.testing.assert_array_equal(position, [1.5, -2.0])
    assert heading == pytest.approx(0.7, abs=1e-15)
    back = wp.to_pose2d(position, heading)
    assert (back.X(), back.Y(), back.rotation().radians()) == pytest.approx((1.5, -2.0, 0.7), abs=1e-15)
    speeds = wp.to_chassis_speeds(uc.Command(0.4, -0.3))
    assert (speeds.vx, speeds.vy, speeds.omega) == (0.4, 0.0, -0.3)
    # wheel speeds through WPILib's kinematics and through the library's drive agree
    drive = uc.DifferentialDrive(0.6, 0.05)
    ours, theirs = wp.to_wheel_speeds((0.4, -0.3), drive), wp.to_wheel_speeds((0.4, -0.3), DifferentialDriveKinematics(0.6))
    assert (ours.left, ours.right) == pytest.approx((theirs.left, theirs.right), abs=1e-15)
    assert (ours.left, ours.right) == pytest.approx((0.4 + 0.09, 0.4 - 0.09), abs=1e-15)


def _wpilib_loop(trajectory, controller, start, period):
    pose, commands = start, []
    for i in range(int(math.ceil(trajectory.totalTime() / period))):
        state = trajectory.sample(period * i)
        speeds = controller(pose, state)
        commands.append((pose, state, speeds.vx, speeds.omega))
        pose = pose.exp(Twist2d(speeds.vx * period, 0.0, speeds.omega * period))
    return pose, commands


def test_the_adapter_commands_what_the_controller_commands():
    trajectory, period = s_curve(), 0.02
    adapter = wp.UnicycleController(period)
    _, commands = _wpilib_loop(trajectory, adapter.calculate, Pose2d(0.0, 0.3, Rotation2d(0.4)), period)
    config = uc.ControllerConfig()
    config.period = period
    controller = uc.Controller(config)
    controller.reset([0.0, 0.3], 0.4)
    direction = None  # at rest the way the reference was last driven
    for pose, state, v, w in commands:
        if state.velocity != 0:
            direction = uc.Direction.FORWARD if state.velocity > 0 else uc.Direction.BACKWARD
        theta = state.pose.rotation().radians()
        along, across = np.array([math.cos(theta), math.sin(theta)]), np.array([-math.sin(theta), math.cos(theta)])
        out = controller.step_with([pose.X(), pose.Y()], pose.rotation().radians(), [state.pose.X(), state.pose.Y()],
                                   state.velocity * along,
                                   state.acceleration * along + state.velocity * (state.velocity * state.curvature) * across,
                                   direction)
        assert (v, w) == (out.command.speed, out.command.yaw_rate)
    assert adapter.controller.config.period == period


def test_a_reversed_trajectory_is_driven_backwards_to_its_end():
    trajectory, period = s_curve(reversed_=True), 0.02
    adapter = wp.UnicycleController(period)
    end, commands = _wpilib_loop(trajectory, adapter.calculate, Pose2d(4.5, 0.2, Rotation2d(0.2)), period)
    moving = [v for _, state, v, _ in commands if abs(state.velocity) > 0.05]
    assert max(moving) < 0
    goal = trajectory.states()[-1].pose
    assert math.hypot(end.X() - goal.X(), end.Y() - goal.Y()) < 1 / 12
    assert abs(math.remainder(end.rotation().radians() - goal.rotation().radians(), math.tau)) < math.radians(2)


def test_tolerance_enabled_and_the_four_argument_call():
    adapter = wp.UnicycleController(0.02)
    adapter.setTolerance(Pose2d(0.05, 0.05, Rotation2d(0.1)))
    adapter.calculate(Pose2d(0.0, 0.04, Rotation2d(0.05)), Pose2d(0.0, 0.0, Rotation2d(0.0)), 0.5, 0.0)
    assert adapter.atReference()
    adapter.calculate(Pose2d(0.0, 0.06, Rotation2d(0.05)), Pose2d(0.0, 0.0, Rotation2d(0.0)), 0.5, 0.0)
    assert not adapter.atReference()
    adapter.setEnabled(False)
    speeds = adapter.calculate(Pose2d(0.0, 0.3, Rotation2d(0.0)), Pose2d(0.0, 0.0, Rotation2d(0.0)), 0.5, 0.2)
    assert (speeds.vx, speeds.omega) == (0.5, 0.2)
    with pytest.raises(TypeError, match="angular_velocity_ref"):
        adapter.calculate(Pose2d(), Pose2d(), 0.5)


def test_bad_periods_are_refused_by_name():
    for dt in (0.0, -0.02, math.nan, math.inf):
        with pytest.raises(uc.InvalidArgument, match="dt"):
            wp.UnicycleController(dt)


def test_made_as_wpilibs_ltv_controller_is_made():
    """UnicycleController(Qelems, Relems, dt): the default with the transient of those costs."""
    costs = ((0.0625, 0.125, 2.5), (4.0, 4.0))
    adapter = wp.UnicycleController(*costs, 0.02)
    expected = uc.ControllerConfig().with_tolerances(0.0625, 4.0)
    assert adapter.controller.config.tracker.transient_gain == expected.tracker.transient_gain
    assert adapter.controller.config.tracker.transient_error == 0.0625
    assert adapter.controller.config.period == 0.02
    with pytest.raises(TypeError, match="Qelems, Relems, dt"):
        wp.UnicycleController()
