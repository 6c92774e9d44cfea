"""WPILib's types both ways (robotpy-wpimath, imported only when a function here is called):
a wpimath ``Trajectory`` as a reference, ``Pose2d`` in, ``ChassisSpeeds`` and
``DifferentialDriveWheelSpeeds`` out, and ``UnicycleController``, the library's ``Controller``
with the calling convention of WPILib's ``LTVUnicycleController``, so that a robot program swaps
one for the other in one line::

    from unicycle.wpilib import UnicycleController
    controller = UnicycleController(0.02)          # was LTVUnicycleController(0.02)
    speeds = controller.calculate(robot_pose, trajectory.sample(t))

Install the extra with ``pip install unicycle[wpilib]``.
"""

from __future__ import annotations

import copy
import math
from typing import Optional, Tuple, Union

import numpy as np

from . import _core
from .paths import _reference

__all__ = ["UnicycleController", "from_pose2d", "reference_from_trajectory", "to_chassis_speeds", "to_pose2d",
           "to_wheel_speeds"]


def _wpimath(module: str):
    import importlib

    try:
        return importlib.import_module(f"wpimath.{module}")
    except ImportError as e:
        raise ImportError("unicycle.wpilib needs robotpy-wpimath: pip install unicycle[wpilib]") from e


def reference_from_trajectory(trajectory) -> _core.PiecewisePolynomial:
    """A wpimath ``Trajectory`` as a reference: the quintic Hermite through its states, as
    ``unicycle.paths.read_wpilib_json`` reads the same states from WPILib's JSON (a reversed
    trajectory, v < 0 throughout, is driven backwards)."""
    states = trajectory.states()
    if len(states) < 2:
        raise _core.InvalidArgument(f"trajectory: needs at least 2 states, got {len(states)}")
    f = np.array([(s.t, s.pose.X(), s.pose.Y(), s.pose.rotation().radians(), s.velocity, s.curvature, s.acceleration)
                  for s in states])
    return _reference(f[:, 0], f[:, 1], f[:, 2], f[:, 3], f[:, 4], f[:, 5], f[:, 6], "trajectory")


def from_pose2d(pose) -> Tuple[np.ndarray, float]:
    """A wpimath ``Pose2d`` as (position [m], heading [rad])."""
    return np.array([pose.X(), pose.Y()]), pose.rotation().radians()


def to_pose2d(position, heading: float):
    """(position, heading) as a wpimath ``Pose2d``."""
    geometry = _wpimath("geometry")
    x, y = np.asarray(position, float)
    return geometry.Pose2d(float(x), float(y), geometry.Rotation2d(float(heading)))


def _speed_and_yaw_rate(command) -> Tuple[float, float]:
    if hasattr(command, "command"):  # a ControlOutput
        command = command.command
    if hasattr(command, "speed"):
        return float(command.speed), float(command.yaw_rate)
    v, r = command
    return float(v), float(r)


def to_chassis_speeds(command):
    """A command (``Command``, ``ControlOutput`` or (v, r)) as a wpimath ``ChassisSpeeds``
    (vx = v, vy = 0, omega = r)."""
    v, r = _speed_and_yaw_rate(command)
    return _wpimath("kinematics").ChassisSpeeds(v, 0.0, r)


def to_wheel_speeds(command, drive: Union[_core.DifferentialDrive, object]):
    """A command as wpimath ``DifferentialDriveWheelSpeeds`` [m/s at the wheel's rim]: through
    WPILib's ``DifferentialDriveKinematics``, or through the library's ``DifferentialDrive``
    (its wheel speeds [rad/s] times the wheels' radii)."""
    kinematics = _wpimath("kinematics")
    v, r = _speed_and_yaw_rate(command)
    if isinstance(drive, _core.DifferentialDrive):
        left, right = drive.wheel_speeds(v, r)
        return kinematics.DifferentialDriveWheelSpeeds(left * drive.left_radius, right * drive.right_radius)
    return drive.toWheelSpeeds(kinematics.ChassisSpeeds(v, 0.0, r))


class UnicycleController:
    """The library's ``Controller`` behind WPILib's ``LTVUnicycleController`` calling convention:
    ``calculate(current_pose, desired_state)`` or ``calculate(current_pose, pose_ref,
    linear_velocity_ref, angular_velocity_ref)`` returns ``ChassisSpeeds``; ``setTolerance``,
    ``atReference`` and ``setEnabled`` as WPILib's.

    ``dt`` is the period [s] the robot program calls it at; ``config`` is the Controller's
    configuration (the default ``ControllerConfig()`` when None; its period is set to ``dt``).
    The Controller starts at the pose of the first call. Its estimates assume that the speeds
    it returned were applied until the next call."""

    def __init__(self, *args, config: Optional[_core.ControllerConfig] = None):
        """``UnicycleController(dt, config=None)``, or as WPILib's LTV controller is made,
        ``UnicycleController(Qelems, Relems, dt)``: its first tolerance and first effort set the
        default's transient (``ControllerConfig.with_tolerances(Qelems[0], Relems[0])``)."""
        if len(args) in (3, 4) and not isinstance(args[0], (int, float)):
            tolerances, efforts, dt = args[:3]  # a fourth, LTV's gain-table speed, has no use here
            config = (_core.ControllerConfig() if config is None else config).with_tolerances(
                float(tolerances[0]), float(efforts[0]))
        elif len(args) in (1, 2):
            dt = args[0]
            config = args[1] if len(args) == 2 else config
        else:
            raise TypeError("UnicycleController(dt, config=None) or UnicycleController(Qelems, Relems, dt)")
        if not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
            raise _core.InvalidArgument(f"dt: must be a finite period > 0 s, got {dt!r}")
        config = _core.ControllerConfig() if config is None else copy.deepcopy(config)
        config.period = float(dt)
        self._controller = _core.Controller(config)
        self._started = False
        self._enabled = True
        self._tolerance = (0.0, 0.0, 0.0)
        self._error = (math.inf, math.inf, math.inf)
        self._direction = _core.Direction.ANY

    @property
    def controller(self) -> _core.Controller:
        """The Controller that computes the commands (its estimates, status and state)."""
        return self._controller

    def reset(self) -> None:
        """Starts again at the pose of the next call (estimates cleared)."""
        self._started = False
        self._direction = _core.Direction.ANY

    def setTolerance(self, pose_tolerance) -> None:  # noqa: N802 (WPILib's name)
        """The pose error (x, y along and across the reference's heading, heading) within which
        ``atReference`` is true."""
        self._tolerance = (abs(pose_tolerance.X()), abs(pose_tolerance.Y()),
                           abs(pose_tolerance.rotation().radians()))

    def atReference(self) -> bool:  # noqa: N802 (WPILib's name)
        """The last call's pose error is within the tolerance."""
        return all(e <= tol for e, tol in zip(self._error, self._tolerance))

    def setEnabled(self, enabled: bool) -> None:  # noqa: N802 (WPILib's name)
        """Disabled, ``calculate`` returns the reference's own speeds (feedforward only)."""
        self._enabled = bool(enabled)

    def calculate(self, current_pose, pose_ref, linear_velocity_ref: Optional[float] = None,
                  angular_velocity_ref: Optional[float] = None):
        """One period: the ``ChassisSpeeds`` (vx, 0, omega) that track ``pose_ref`` (a
        ``Trajectory.State``, or a ``Pose2d`` with its linear and angular velocity)."""
        if linear_velocity_ref is None:  # a Trajectory.State
            state = pose_ref
            pose_ref, speed, acceleration, curvature = state.pose, state.velocity, state.acceleration, state.curvature
            yaw_rate = speed * curvature
        else:
            if angular_velocity_ref is None:
                raise TypeError("calculate(current_pose, pose_ref, linear_velocity_ref, angular_velocity_ref): "
                                "angular_velocity_ref is missing")
            speed, acceleration, yaw_rate = float(linear_velocity_ref), 0.0, float(angular_velocity_ref)
        position, heading = from_pose2d(current_pose)
        reference, theta_ref = from_pose2d(pose_ref)
        along = np.array([math.cos(theta_ref), math.sin(theta_ref)])
        across = np.array([-along[1], along[0]])
        dx, dy = reference - position
        self._error = (abs(dx * along[0] + dy * along[1]), abs(dx * across[0] + dy * across[1]),
                       abs(math.remainder(theta_ref - heading, math.tau)))
        if not self._enabled:
            return to_chassis_speeds((speed, yaw_rate))
        if speed != 0:  # at rest the reference keeps the way it was driven
            self._direction = _core.Direction.FORWARD if speed > 0 else _core.Direction.BACKWARD
        if not self._started:
            self._controller.reset(position, heading)
            self._started = True
        out = self._controller.step_with(position, heading, reference, speed * along,
                                         acceleration * along + speed * yaw_rate * across, self._direction)
        return to_chassis_speeds(out)
