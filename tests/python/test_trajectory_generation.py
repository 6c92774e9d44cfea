"""Trajectories from poses (unicycle.Trajectory) against an independent NumPy implementation:
the same quintic Hermite geometry written with the Hermite basis, sampled densely, and timed by
its own forward-backward pass. Every constraint holds at every sample of the library's profile,
and its duration is within 1 % of the dense reference's time-optimal one."""

import numpy as np
import pytest
import unicycle as uc
from hypothesis import given
from hypothesis import strategies as st


def hermite_segment(p0, h0, p1, h1, u, k0=0.0, k1=0.0, scale=1.2):
    """p(u), p'(u), p''(u) of the quintic Hermite segment with tangents scale |p1 - p0| along the
    headings and second derivatives k |d|² along the left normals (zero curvature unless shaped
    for time), from the basis functions."""
    length = scale * np.linalg.norm(p1 - p0)
    t0, t1 = np.array([np.cos(h0), np.sin(h0)]), np.array([np.cos(h1), np.sin(h1)])
    d0, d1 = length * t0, length * t1
    a0, a1 = k0 * length**2 * np.array([-t0[1], t0[0]]), k1 * length**2 * np.array([-t1[1], t1[0]])
    u = u[:, None]
    H = [1 - 10 * u**3 + 15 * u**4 - 6 * u**5, u - 6 * u**3 + 8 * u**4 - 3 * u**5,
         -4 * u**3 + 7 * u**4 - 3 * u**5, 10 * u**3 - 15 * u**4 + 6 * u**5,
         u**2 / 2 - 3 * u**3 / 2 + 3 * u**4 / 2 - u**5 / 2, u**3 / 2 - u**4 + u**5 / 2]
    dH = [-30 * u**2 + 60 * u**3 - 30 * u**4, 1 - 18 * u**2 + 32 * u**3 - 15 * u**4,
          -12 * u**2 + 28 * u**3 - 15 * u**4, 30 * u**2 - 60 * u**3 + 30 * u**4,
          u - 9 * u**2 / 2 + 6 * u**3 - 5 * u**4 / 2, 3 * u**2 / 2 - 4 * u**3 + 5 * u**4 / 2]
    ddH = [-60 * u + 180 * u**2 - 120 * u**3, -36 * u + 96 * u**2 - 60 * u**3,
           -24 * u + 84 * u**2 - 60 * u**3, 60 * u - 180 * u**2 + 120 * u**3,
           1 - 9 * u + 18 * u**2 - 10 * u**3, 3 * u - 12 * u**2 + 10 * u**3]
    coef = [p0, d0, d1, p1, a0, a1]
    return [sum(b * c for b, c in zip(basis, coef)) for basis in (H, dH, ddH)]


def reference_duration(poses, c, per_segment=5000, curvatures=None, scales=None):
    """The time-optimal duration for the constraints on a dense sampling of the path."""
    n = len(poses)
    curvatures = np.zeros(n) if curvatures is None else curvatures
    scales = np.full(n - 1, 1.2) if scales is None else scales
    s_all, k_all = [0.0], [abs(curvatures[0])]
    for i, ((x0, y0, h0), (x1, y1, h1)) in enumerate(zip(poses[:-1], poses[1:])):
        u = np.linspace(0.0, 1.0, per_segment + 1)
        _, dp, ddp = hermite_segment(np.array([x0, y0]), h0, np.array([x1, y1]), h1, u, curvatures[i],
                                     curvatures[i + 1], scales[i])
        speed = np.linalg.norm(dp, axis=1)
        ds = 0.5 * (speed[1:] + speed[:-1]) * np.diff(u)
        s_all.extend(s_all[-1] + np.cumsum(ds))
        k_all.extend((dp[1:, 0] * ddp[1:, 1] - dp[1:, 1] * ddp[1:, 0]) / speed[1:] ** 3)
    s, k = np.array(s_all), np.abs(np.array(k_all))
    with np.errstate(divide="ignore"):
        v = np.minimum.reduce([np.full_like(k, c.max_speed), np.sqrt(limit(c.max_centripetal_acceleration) / k),
                               limit(c.max_yaw_rate) / k,
                               limit(c.max_wheel_speed) * c.wheel_radius / (1 + k * c.track_width / 2)])
    v[0], v[-1] = c.start_speed, c.end_speed
    ds = np.diff(s)
    for i in range(len(v) - 1):
        v[i + 1] = min(v[i + 1], np.sqrt(v[i] ** 2 + 2 * c.max_acceleration * ds[i]))
    for i in range(len(v) - 1, 0, -1):
        v[i - 1] = min(v[i - 1], np.sqrt(v[i] ** 2 + 2 * c.max_deceleration * ds[i - 1]))
    return float(np.sum(2 * ds / (v[1:] + v[:-1])))


def limit(x):
    return np.inf if x is None else x


@st.composite
def paths(draw):
    n = draw(st.integers(2, 6))
    heading = draw(st.floats(-3.1, 3.1))
    p = np.array([draw(st.floats(-2, 2)), draw(st.floats(-2, 2))])
    poses = []
    for _ in range(n):
        poses.append([p[0], p[1], heading])
        turn = draw(st.floats(-1.4, 1.4))
        p = p + draw(st.floats(0.3, 3.0)) * np.array([np.cos(heading + turn), np.sin(heading + turn)])
        heading = heading + turn + draw(st.floats(-0.7, 0.7))
    c = uc.TrajectoryConstraints(
        max_speed=draw(st.floats(0.2, 3.0)), max_acceleration=draw(st.floats(0.2, 3.0)),
        max_deceleration=draw(st.floats(0.2, 3.0)),
        max_centripetal_acceleration=draw(st.one_of(st.none(), st.floats(0.1, 2.0))),
        max_yaw_rate=draw(st.one_of(st.none(), st.floats(0.3, 3.0))),
        max_wheel_speed=draw(st.one_of(st.none(), st.floats(5.0, 40.0))), step=draw(st.floats(0.002, 0.01)),
        optimize_shape=draw(st.booleans()))
    return np.array(poses), c


@given(paths())
def test_every_constraint_at_every_sample_and_the_duration_is_time_optimal(case):
    poses, c = case
    tr = uc.Trajectory(poses, c)
    s = tr.samples
    v, k, a = s["speed"], np.abs(s["curvature"]), s["acceleration"][:-1]
    tol = 1 + 1e-9
    assert np.all(v >= 0) and np.all(v <= c.max_speed * tol)
    assert np.all(v**2 * k <= limit(c.max_centripetal_acceleration) * tol)
    assert np.all(v * k <= limit(c.max_yaw_rate) * tol)
    assert np.all(v * (1 + k * c.track_width / 2) / c.wheel_radius <= limit(c.max_wheel_speed) * tol)
    assert np.all(a <= c.max_acceleration * tol) and np.all(a >= -c.max_deceleration * tol)
    assert np.all(np.diff(s["t"]) > 0) and v[0] == 0 and v[-1] == 0
    np.testing.assert_allclose(s["yaw_rate"], s["speed"] * s["curvature"], rtol=0, atol=1e-12)
    # the path from the first pose to the last, along their headings
    assert abs(np.angle(np.exp(1j * (s["heading"][0] - poses[0, 2])))) < 1e-12
    assert abs(np.angle(np.exp(1j * (s["heading"][-1] - poses[-1, 2])))) < 1e-12
    assert np.hypot(s["x"][0] - poses[0, 0], s["y"][0] - poses[0, 1]) < 1e-12
    assert np.hypot(s["x"][-1] - poses[-1, 0], s["y"][-1] - poses[-1, 1]) < 1e-12
    # within 1 % of the time-optimal profile on the same path (shaped for time or not) sampled
    # 5,000 times per segment
    if not c.optimize_shape:
        assert np.all(tr.pose_curvatures == 0) and np.all(tr.tangent_scales == 1.2)
    assert tr.duration == pytest.approx(reference_duration(poses, c, curvatures=tr.pose_curvatures,
                                                           scales=tr.tangent_scales), rel=0.01)


def test_the_trajectory_is_a_reference_the_controller_tracks():
    poses = np.array([[0, 0, 0], [1.5, 0, np.pi / 2], [1.5, 1.5, np.pi], [0, 1.5, -np.pi / 2], [0, 0, 0]])
    tr = uc.Trajectory(poses, uc.TrajectoryConstraints(max_speed=0.3, max_acceleration=0.3, max_deceleration=0.3,
                                                        max_centripetal_acceleration=0.2))
    run = uc.simulate(uc.SampledSimulationConfig(duration=tr.duration + 5), tr.reference())
    moving = run.t < tr.duration - 0.1
    assert run.v[moving].min() >= 0  # never backwards on a forward trajectory
    settled = run.t > 2
    assert np.abs(run.error[settled]).max() < 1.2e-3  # the 100 Hz loop's own first-order error
    ref = tr.evaluate(tr.duration / 2)
    np.testing.assert_allclose(ref.position, tr.reference().evaluate(tr.duration / 2).position, atol=1e-6)


@pytest.mark.parametrize("make,exc,needle", [
    (lambda: uc.Trajectory(np.zeros((1, 3))), uc.InvalidArgument, "poses"),
    (lambda: uc.Trajectory(np.zeros((2, 2))), ValueError, "poses must have shape (n, 3)"),
    (lambda: uc.Trajectory(np.array([[0, 0, 0], [0, 0, 1.0]])), uc.InvalidArgument, "poses[1]"),
    (lambda: uc.Trajectory(np.array([[0, 0, 0], [1, 0, np.nan]])), uc.InvalidArgument, "poses[1].heading"),
    (lambda: uc.TrajectoryConstraints(max_speed=0), uc.InvalidArgument, "max_speed"),
    (lambda: uc.TrajectoryConstraints(max_centripetal_acceleration=-1), uc.InvalidArgument, "max_centripetal"),
    (lambda: uc.TrajectoryConstraints(start_speed=5), uc.InvalidArgument, "start_speed"),
    (lambda: uc.TrajectoryConstraints(step=10), uc.InvalidArgument, "step"),
])
def test_bad_input_names_the_argument(make, exc, needle):
    with pytest.raises(exc, match=needle.replace("(", r"\(").replace(")", r"\)").replace("[", r"\[").replace("]", r"\]")):
        make()


def test_constraints_are_read_write_validated_and_pickle():
    import pickle

    c = uc.TrajectoryConstraints()
    c.max_speed = 0.5
    c.max_yaw_rate = 1.0
    assert (c.max_speed, c.max_yaw_rate, c.max_wheel_speed) == (0.5, 1.0, None)
    with pytest.raises(uc.InvalidArgument, match="max_acceleration"):
        c.max_acceleration = -1.0
    assert c.max_acceleration == 1.0
    d = pickle.loads(pickle.dumps(c))
    assert (d.max_speed, d.max_yaw_rate) == (0.5, 1.0)


def test_the_square_path_as_a_trajectory_is_tracked_under_the_papers_slip():
    """The paper's square turned into a feasible trajectory (0.3 m/s, 0.3 m/s², 0.2 m/s²
    centripetal): with the estimates beyond the paper's model the settled RMS error under the
    paper's slip is below 1 mm and the robot never drives backwards; the paper's estimator alone
    lags the slip in every turn (about 18 mm)."""
    poses = np.array([[0, 0, 0], [4.5, 0, np.pi / 2], [4.5, 4.5, np.pi], [0, 4.5, -np.pi / 2], [0, 0, 0]], float)
    trajectory = uc.Trajectory(poses, uc.TrajectoryConstraints(max_speed=0.3, max_acceleration=0.3,
                                                               max_deceleration=0.3,
                                                               max_centripetal_acceleration=0.2))
    errors = {}
    for name, model in (("paper", uc.EstimatorModel.paper()), ("extended", uc.EstimatorModel.extended())):
        config = uc.SampledSimulationConfig(uc.ControllerConfig(estimator_model=model), uc.Disturbance.paper(),
                                            [0.0, 0.0], 0.0, duration=trajectory.duration)
        run = uc.simulate(config, trajectory.reference())
        settled = run.t >= 20
        errors[name] = float(np.sqrt(np.mean(np.sum(run.error[settled] ** 2, axis=1))))
        assert run.v.min() >= 0, name
    assert errors["extended"] < 1e-3
    assert errors["paper"] > 0.01


def test_durations_against_wpilibs_trajectory_generator():
    """The same poses and limits through WPILib's TrajectoryGenerator (robotpy-wpimath).

    On one segment both build the same quintic Hermite curve, and the durations agree within
    0.2 % (0.9983 to 1.0003 of WPILib's: it checks its limits at samples up to 5° of heading or
    12.7 cm apart, this library every `step` of arc length). Through more poses WPILib sets the
    second derivative at the inner poses from cubic splines (its curvature optimisation, which
    leaves the curvature discontinuous there) where this library keeps it zero, and the
    durations differ either way: 0.979 to 1.044 of WPILib's over these paths, 1.006 on average.
    Shaped for time (optimize_shape: each inner pose's curvature and each segment's tangent length
    chosen for time, the curvature still continuous) every path is shorter than WPILib's.
    """
    geometry = pytest.importorskip("wpimath.geometry")
    trajectory = pytest.importorskip("wpimath.trajectory")
    constraint = pytest.importorskip("wpimath.trajectory.constraint")
    rng = np.random.default_rng(3)
    one, many = [], []
    for _ in range(40):
        n = int(rng.integers(2, 6))
        turns = rng.uniform(-1, 1, n)
        points = np.cumsum(rng.uniform(0.5, 2.0, (n, 1)) * np.column_stack([np.cos(turns), np.sin(turns)]), axis=0)
        poses = np.column_stack([points, np.concatenate([[0.0], rng.uniform(-0.8, 0.8, n - 1)])])
        config = trajectory.TrajectoryConfig(1.5, 1.0)
        config.addConstraint(constraint.CentripetalAccelerationConstraint(1.2))
        theirs = trajectory.TrajectoryGenerator.generateTrajectory(
            [geometry.Pose2d(x, y, geometry.Rotation2d(h)) for x, y, h in poses], config).totalTime()
        limits = dict(max_speed=1.5, max_acceleration=1.0, max_deceleration=1.0, max_centripetal_acceleration=1.2)
        ours = uc.Trajectory(poses, uc.TrajectoryConstraints(**limits)).duration
        shaped = uc.Trajectory(poses, uc.TrajectoryConstraints(**limits, optimize_shape=True)).duration
        (one if n == 2 else many).append((ours / theirs, shaped / theirs))
    one, many = np.array(one), np.array(many)
    assert len(one) >= 5 and len(many) >= 20
    assert one[:, 0].max() < 1.0005 and one[:, 0].min() > 0.998
    assert many[:, 0].max() < 1.045 and many[:, 0].min() > 0.975 and abs(many[:, 0].mean() - 1) < 0.01
    # shaped for time: shorter than WPILib's on every path
    print(f"shaped/WPILib: one segment {one[:, 1].min():.3f}..{one[:, 1].max():.3f} (mean {one[:, 1].mean():.3f}), "
          f"more poses {many[:, 1].min():.3f}..{many[:, 1].max():.3f} (mean {many[:, 1].mean():.3f})")
    assert one[:, 1].max() < 1 and many[:, 1].max() < 1
