"""Waypoints as WPILib users give them: a start pose, points without headings, an end pose. The
library chooses the inner headings (WPILib's spline through the points) and the shape for time;
against robotpy-wpimath's TrajectoryGenerator on hundreds of random waypoint sets its trajectory
is never longer in time and never strays farther from the polyline through the points."""

import math

import numpy as np
import pytest
import unicycle as uc
from unicycle import paths, scenario_file

wpimath = pytest.importorskip("wpimath")
from wpimath.geometry import Pose2d, Rotation2d, Translation2d  # noqa: E402
from wpimath.kinematics import DifferentialDriveKinematics  # noqa: E402
from wpimath.trajectory import TrajectoryConfig, TrajectoryGenerator  # noqa: E402
from wpimath.trajectory.constraint import (  # noqa: E402
    CentripetalAccelerationConstraint,
    DifferentialDriveKinematicsConstraint,
)


def distance_from_polyline(xy, points):
    """The largest distance of the samples `xy` from the polyline through `points`."""
    best = np.full(len(xy), np.inf)
    for a, b in zip(points[:-1], points[1:]):
        ab = b - a
        t = np.clip(((xy - a) @ ab) / (ab @ ab), 0, 1)
        best = np.minimum(best, np.linalg.norm(xy - (a + t[:, None] * ab), axis=1))
    return best.max()


def random_case(rng):
    """A start pose, 1 to 6 points, an end pose (legs 0.5 to 2.5 m, turns up to 70° each) and
    limits, some with a centripetal and a wheel-speed limit."""
    k = int(rng.integers(1, 7))
    turns = np.cumsum(rng.uniform(-1.2, 1.2, k + 1))
    legs = rng.uniform(0.5, 2.5, (k + 1, 1)) * np.column_stack([np.cos(turns), np.sin(turns)])
    points = np.vstack([[0.0, 0.0], np.cumsum(legs, axis=0)])
    start, end = turns[0] + rng.uniform(-0.4, 0.4), turns[-1] + rng.uniform(-0.4, 0.4)
    limits = {"max_speed": rng.uniform(0.5, 3.0), "max_acceleration": rng.uniform(0.3, 2.0)}
    if rng.uniform() < 0.5:
        limits["max_centripetal_acceleration"] = rng.uniform(0.3, 1.5)
    if rng.uniform() < 0.3:
        limits.update(max_wheel_speed=rng.uniform(10, 40), track_width=0.6, wheel_radius=0.05)
    return points, start, end, limits


def wpilib(points, start, end, limits):
    config = TrajectoryConfig(limits["max_speed"], limits["max_acceleration"])
    if "max_centripetal_acceleration" in limits:
        config.addConstraint(CentripetalAccelerationConstraint(limits["max_centripetal_acceleration"]))
    if "max_wheel_speed" in limits:
        config.addConstraint(DifferentialDriveKinematicsConstraint(
            DifferentialDriveKinematics(limits["track_width"]), limits["max_wheel_speed"] * limits["wheel_radius"]))
    return TrajectoryGenerator.generateTrajectory(
        Pose2d(points[0][0], points[0][1], Rotation2d(start)), [Translation2d(*p) for p in points[1:-1]],
        Pose2d(points[-1][0], points[-1][1], Rotation2d(end)), config)


def ours(points, start, end, limits):
    poses = np.column_stack([points, np.full(len(points), math.nan)])
    poses[0, 2], poses[-1, 2] = start, end
    constraints = uc.TrajectoryConstraints(max_deceleration=limits["max_acceleration"], **limits)
    return uc.Trajectory(poses, constraints)


def wpilib_path(points, start, end, per_spline=4001):
    """WPILib's own path, its clamped cubic through the points (robotpy's SplineHelper), sampled
    densely: arc length, |curvature| and the points."""
    from wpimath.spline import SplineHelper

    inner = [Translation2d(*p) for p in points[1:-1]]
    ends = SplineHelper.cubicControlVectorsFromWaypoints(Pose2d(points[0][0], points[0][1], Rotation2d(start)), inner,
                                                         Pose2d(points[-1][0], points[-1][1], Rotation2d(end)))
    u = np.linspace(0, 1, per_spline)[:, None]
    xy, dxy, ddxy = [], [], []
    for spline in SplineHelper.cubicSplinesFromControlVectors(ends[0], inner, ends[1]):
        a, b = spline.getInitialControlVector(), spline.getFinalControlVector()
        p0, d0 = np.array([a.x[0], a.y[0]]), np.array([a.x[1], a.y[1]])
        p1, d1 = np.array([b.x[0], b.y[0]]), np.array([b.x[1], b.y[1]])
        c2, c3 = 3 * (p1 - p0) - 2 * d0 - d1, 2 * (p0 - p1) + d0 + d1
        xy.append(p0 + u * (d0 + u * (c2 + u * c3)))
        dxy.append(d0 + u * (2 * c2 + 3 * u * c3))
        ddxy.append(2 * c2 + 6 * u * c3)
    xy, dxy, ddxy = np.vstack(xy), np.vstack(dxy), np.vstack(ddxy)
    speed = np.linalg.norm(dxy, axis=1)
    curvature = np.abs(dxy[:, 0] * ddxy[:, 1] - dxy[:, 1] * ddxy[:, 0]) / speed ** 3
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(xy, axis=0), axis=1))])
    return arc, curvature, xy


def timed_to_meet_the_limits_everywhere(arc, curvature, limits):
    """The forward-backward pass on a densely sampled path, at rest at both ends."""
    k = np.maximum(curvature, 1e-12)
    v2 = np.full(len(arc), limits["max_speed"] ** 2)
    if "max_centripetal_acceleration" in limits:
        v2 = np.minimum(v2, limits["max_centripetal_acceleration"] / k)
    if "max_wheel_speed" in limits:
        v2 = np.minimum(v2, (limits["max_wheel_speed"] * limits["wheel_radius"] / (1 + k * limits["track_width"] / 2)) ** 2)
    v2[0] = v2[-1] = 0.0
    ds, a = np.diff(arc), limits["max_acceleration"]
    for i in range(len(ds)):
        v2[i + 1] = min(v2[i + 1], v2[i] + 2 * a * ds[i])
    for i in range(len(ds) - 1, -1, -1):
        v2[i] = min(v2[i], v2[i + 1] + 2 * a * ds[i])
    v = np.sqrt(v2)
    return float(np.sum(2 * ds / np.maximum(v[:-1] + v[1:], 1e-12)))


def test_never_longer_in_time_nor_farther_from_the_points_than_wpilib():
    """Ours is never longer than WPILib's trajectory; where WPILib's reports a shorter time it is
    its own path timed only at the states it keeps, and that path timed to meet its limits
    everywhere is no shorter than ours. Ours never strays farther from the polyline through the
    points than WPILib's path does (both sampled densely)."""
    rng = np.random.default_rng(2026)
    times, strays, exact = [], [], []
    for _ in range(300):
        points, start, end, limits = random_case(rng)
        theirs, mine = wpilib(points, start, end, limits), ours(points, start, end, limits)
        arc, curvature, their_xy = wpilib_path(points, start, end)
        my_xy = np.column_stack([mine.samples["x"], mine.samples["y"]])
        times.append(mine.duration / theirs.totalTime())
        if times[-1] > 1:
            exact.append(mine.duration / timed_to_meet_the_limits_everywhere(arc, curvature, limits))
        strays.append(distance_from_polyline(my_xy, points) / max(distance_from_polyline(their_xy, points), 1e-9))
    times, strays = np.array(times), np.array(strays)
    # both timers sample the path (the library every centimetre, this one 4001 times a spline):
    # they agree to about a millionth, so "no shorter" holds to 1e-5
    assert len(exact) < 0.15 * len(times) and max(exact, default=0) <= 1 + 1e-5, (len(exact), max(exact, default=0))
    assert times.max() < 1.002, times.max()  # what WPILib's sparse check of its limits gains it
    assert strays.max() <= 1 + 1e-6, strays.max()  # where both are the cubic, to the samples' spacing
    assert np.median(times) < 0.995  # faster as a rule, not only as fast


def test_the_inner_headings_are_wpilibs_and_the_shape_is_searched():
    points = np.array([[0.0, 0.0], [1.5, 1.0], [3.0, -1.0], [4.5, 0.0]])
    trajectory = ours(points, 0.0, 0.0, {"max_speed": 2.0, "max_acceleration": 1.0})
    assert trajectory.constraints.optimize_shape
    theirs = wpilib(points, 0.0, 0.0, {"max_speed": 2.0, "max_acceleration": 1.0})
    route = uc.Route(np.column_stack([points, [0.0, math.nan, math.nan, 0.0]]), uc.TrajectoryConstraints())
    # each of WPILib's splines starts at its point: the state there carries the spline's heading
    for p, heading in zip(points[1:-1], route.poses[1:-1, 2]):
        state = min(theirs.states(), key=lambda s: math.hypot(s.pose.X() - p[0], s.pose.Y() - p[1]))
        assert math.hypot(state.pose.X() - p[0], state.pose.Y() - p[1]) < 1e-9
        assert abs(math.remainder(state.pose.rotation().radians() - heading, math.tau)) < 1e-9


def test_points_in_files_and_scenarios(tmp_path):
    csv = tmp_path / "points.csv"
    csv.write_text("x,y,heading\n0,0,0\n1.5,1,\n3,-1,\n4.5,0,0\n")
    poses = paths.read_poses(csv)
    assert poses.shape == (4, 3) and np.isnan(poses[1:3, 2]).all() and poses[0, 2] == poses[3, 2] == 0
    plain = tmp_path / "xy.csv"
    plain.write_text("x,y\n0,0\n1,0\n1,1\n")
    np.testing.assert_allclose(paths.read_poses(plain)[[0, 2], 2], [0.0, math.pi / 2])
    reference = scenario_file.build_path({"type": "path", "poses": [[0, 0, 0], [1.5, 1], [3, -1], [4.5, 0, 0]],
                                          "max_speed": 1.0})
    assert reference.duration > 0 and np.allclose(reference.poses[[0, -1], 2], 0.0)


def test_inner_headings_are_given_all_or_none():
    poses = np.array([[0, 0, 0], [1, 0.5, math.nan], [2, 0, 0.1], [3, 0, 0]])
    with pytest.raises(uc.InvalidArgument, match=r"poses\[1\].heading must be finite.*all of them"):
        uc.Trajectory(poses)
    with pytest.raises(uc.InvalidArgument, match=r"poses\[0\].heading must be finite"):
        uc.Trajectory(np.array([[0, 0, math.nan], [1, 0.5, math.nan], [2, 0, 0.0]]))


def test_a_route_through_points_and_pickles_keep_the_shape_chosen():
    """A Route through the same points drives the Trajectory's shape; both pickle with it (WPILib's
    cubic or the searched quintic, whichever was chosen)."""
    import pickle

    rng = np.random.default_rng(7)
    seen = set()
    while len(seen) < 2:
        points, start, end, limits = random_case(rng)
        trajectory = ours(points, start, end, limits)
        cubic = trajectory.__getstate__()[2]
        if cubic in seen:
            continue
        seen.add(cubic)
        poses = trajectory.poses.copy()
        poses[1:-1, 2] = math.nan
        constraints = uc.TrajectoryConstraints(max_deceleration=limits["max_acceleration"], **limits)
        route = uc.Route(poses, constraints)
        assert route.duration == trajectory.duration, cubic
        assert pickle.loads(pickle.dumps(trajectory)).duration == trajectory.duration, cubic
        assert pickle.loads(pickle.dumps(route)).duration == route.duration, cubic
